fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.8859171568531236, -2.635157812583074, -1.83505806754998, 1.7981767485772726, 1.8242667023521102, -0.757892988750723]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.26563162752345054, 0.8109900328108193, 0.012064074392910823]
    primitive_poses:
    - position: [0.2846534957648714, 0.6263243123150535, 1.0922309263081553]
      orientation: [0.0, 0.0, 0.41255021006528647, 0.9109348627509477]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.012064074392910795, 0.8109900328108193, 0.2595416122534534]
    primitive_poses:
    - position: [0.36828066412271354, 0.7216166137491221, 0.9564280829849732]
      orientation: [0.0, 0.0, 0.41255021006528647, 0.9109348627509477]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3449535307959364, 0.969633839355791, 0.025123594405136784]
    primitive_poses:
    - position: [0.2584929477076141, 0.5965146358653446, 0.8140954796556781]
      orientation: [0.0, 0.0, 0.41255021006528647, 0.9109348627509477]
