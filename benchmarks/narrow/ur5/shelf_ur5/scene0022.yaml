fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.5717647963017929, -0.012953648899495464, -1.8437198068891891, -2.7517891576272864, -0.7503140959214356,
      1.408825478650933]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.29462634984923636, 0.6096101297935514, 0.02800836110372497]
    primitive_poses:
    - position: [-0.47248614089074414, 0.5813799702606308, 1.066707794483734]
      orientation: [0.0, 0.0, 0.9685727550538108, 0.24873041263076498]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.028008361103724955, 0.6096101297935514, 0.2231206900760537]
    primitive_poses:
    - position: [-0.5893003286336046, 0.6456118433662096, 0.9411432688938446]
      orientation: [0.0, 0.0, 0.9685727550538108, 0.24873041263076498]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.42208419134021447, 0.8645258127755077, 0.028910362957248706]
    primitive_poses:
    - position: [-0.41664263124879575, 0.5506736554336373, 0.8151277423771934]
      orientation: [0.0, 0.0, 0.9685727550538108, 0.24873041263076498]
