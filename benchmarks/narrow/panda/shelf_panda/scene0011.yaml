fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.5012382216228866, -1.747093886392901, -1.0110654443609581, -1.8648954425232018, 0.566104915709182, 2.660455325508434,
      -0.6821054385847697]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.25179933023149403, 0.50131961255997, 0.015988173103182957]
    primitive_poses:
    - position: [-0.5373146175503576, -0.19799412815655276, 0.6932202957690324]
      orientation: [-0.0, -0.0, -0.9509628747920741, 0.30930504484601296]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.015988173103182957, 0.50131961255997, 0.28269649428420807]
    primitive_poses:
    - position: [-0.632660234497486, -0.26735505941846505, 0.5438779620753369]
      orientation: [-0.0, -0.0, -0.9509628747920741, 0.30930504484601296]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.42770331078843665, 0.8531275736738553, 0.040855942542439294]
    primitive_poses:
    - position: [-0.46619129262416914, -0.14625415091082794, 0.3821017436620132]
      orientation: [-0.0, -0.0, -0.9509628747920741, 0.30930504484601296]
