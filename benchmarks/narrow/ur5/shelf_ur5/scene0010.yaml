fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.982091499182845, 0.9352801245281723, 2.051454127138688, -0.17571873477012695, -2.5566653612342214, 1.984044621871133]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.26924942649451356, 0.7148228768429296, 0.014169297260141822]
    primitive_poses:
    - position: [0.3665952655374573, -0.6401041414193048, 1.320185061208814]
      orientation: [0.0, 0.0, -0.5299908364170356, 0.8480033686925842]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.014169297260141822, 0.7148228768429296, 0.255829714888126]
    primitive_poses:
    - position: [0.42248579952609117, -0.7547458279605508, 1.1851855551346802]
      orientation: [0.0, 0.0, -0.5299908364170356, 0.8480033686925842]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4736994625976419, 1.1237229490491862, 0.033007579457422775]
    primitive_poses:
    - position: [0.3217982767398699, -0.5482173408965342, 1.0407669079619057]
      orientation: [0.0, 0.0, -0.5299908364170356, 0.8480033686925842]
