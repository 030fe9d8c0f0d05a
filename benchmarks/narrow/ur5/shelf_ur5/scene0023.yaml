fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.2807864969115257, -2.91735611500471, 1.3822207571397382, 1.1253456162290654, 1.1165396227466997, 2.4059637826775058]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.33911090348209255, 0.5378701579182087, 0.03440622075510852]
    primitive_poses:
    - position: [0.4932511966729407, 0.390163392093673, 1.3204813725584605]
      orientation: [0.0, 0.0, 0.19565067594066093, 0.9806736526510552]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03440622075510852, 0.5378701579182087, 0.26189460634081285]
    primitive_poses:
    - position: [0.6339396905077583, 0.44862691594768406, 1.1723309590104998]
      orientation: [0.0, 0.0, 0.19565067594066093, 0.9806736526510552]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.5737898068424161, 1.0072279646388558, 0.027053459990699524]
    primitive_poses:
    - position: [0.3848950626185338, 0.3451356769241864, 1.0278569258447436]
      orientation: [0.0, 0.0, 0.19565067594066093, 0.9806736526510552]
