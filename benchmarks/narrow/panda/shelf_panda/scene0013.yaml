fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.0163232381457803, -0.510430331204061, -0.051258270993236835, -0.763173210161425, -0.1383925361422494, 0.42236063118745965,
      0.43307420806022495]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.21348382486036238, 0.8143708068565503, 0.012963410774868206]
    primitive_poses:
    - position: [-0.6552140481478302, 0.3247379991849972, 0.4812085780461032]
      orientation: [0.0, 0.0, 0.9341434426697163, 0.3568977844105656]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.012963410774868206, 0.8143708068565503, 0.29462808113984795]
    primitive_poses:
    - position: [-0.7299327612077486, 0.39159024697760403, 0.3274128320887451]
      orientation: [0.0, 0.0, 0.9341434426697163, 0.3568977844105656]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3409996461106752, 1.0694024493571759, 0.02778081367677357]
    primitive_poses:
    - position: [-0.6076985964066441, 0.2822250245405849, 0.16620838468043436]
      orientation: [0.0, 0.0, 0.9341434426697163, 0.3568977844105656]
