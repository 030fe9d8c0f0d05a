fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.10241169038526328, 2.6528996315625726, 2.1751088718040195, -0.16799991504073036, 0.7694400726933162, 0.19333810499620627]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.7299486650768261, 1.4427939571558672]
    primitive_poses:
    - position: [-0.6037974019697261, -0.47137574686671413, 1.0675500300329759]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.7299486650768261, 1.4427939571558672]
    primitive_poses:
    - position: [-0.2401820825496992, 0.3909270087096251, 1.0675500300329759]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.2058836611395085, 0.5452974434808777]
    primitive_poses:
    - position: [-0.42198974225971264, -0.0402243690785445, 1.5162982868704706]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.2058836611395085, 0.5452974434808777]
    primitive_poses:
    - position: [-0.42198974225971264, -0.0402243690785445, 0.6188017731954811]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
