fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.888627126958154, -2.91957095111504, 1.7657369346002585, 1.0610880978691781, 1.392092172593395, 0.6871160843444477]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.022474578125974847, 0.5500088068420945, 1.0139119543817214]
    primitive_poses:
    - position: [-0.29057475616293427, 0.6637587509446815, 1.0139525417899153]
      orientation: [0.0, 0.0, 0.6861882062408652, 0.7274240480049748]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.022474578125974847, 0.5500088068420945, 1.0139119543817214]
    primitive_poses:
    - position: [0.4528922283023517, 0.6203471348589591, 1.0139525417899153]
      orientation: [0.0, 0.0, 0.6861882062408652, 0.7274240480049748]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.022474578125974847, 0.19472451818175576, 0.36095456864170705]
    primitive_poses:
    - position: [0.0811587360697087, 0.6420529429018204, 1.3404312346599225]
      orientation: [0.0, 0.0, 0.6861882062408652, 0.7274240480049748]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.022474578125974847, 0.19472451818175576, 0.36095456864170705]
    primitive_poses:
    - position: [0.0811587360697087, 0.6420529429018204, 0.6874738489199081]
      orientation: [0.0, 0.0, 0.6861882062408652, 0.7274240480049748]
