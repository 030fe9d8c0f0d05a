fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.4963619364399456, 0.8406186042932338, -1.8136307522503254, -3.009471041986977, -0.8769979290570413, -1.8039227412945402]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.28538639832068896, 0.6236238022862621, 0.016155832426009015]
    primitive_poses:
    - position: [-0.6919250697084748, 0.05672368240708863, 1.1809004549003177]
      orientation: [0.0, 0.0, 0.9787281950823477, 0.2051612052773378]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.016155832426009042, 0.6236238022862621, 0.2604389919549141]
    primitive_poses:
    - position: [-0.8152081365584605, 0.11078438746218722, 1.0426030427098563]
      orientation: [0.0, 0.0, 0.9787281950823477, 0.2051612052773378]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.395848067221947, 0.8445471400887781, 0.02986083266298112]
    primitive_poses:
    - position: [-0.641343690635632, 0.03454330447518284, 0.8974531304009087]
      orientation: [0.0, 0.0, 0.9787281950823477, 0.2051612052773378]
