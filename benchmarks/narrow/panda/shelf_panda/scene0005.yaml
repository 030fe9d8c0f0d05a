fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.2094690752770192, 1.2905924045459503, 2.493632316296508, -2.3870514908871603, -1.3205796897431175, 1.4764241063776553,
      -1.8427115516431]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.21291557700059988, 0.8006672210734703, 0.037976859393989426]
    primitive_poses:
    - position: [-0.1399249361177928, 0.6509961582014598, 0.17518198317491024]
      orientation: [0.0, 0.0, 0.8572474617692726, 0.5149046409677615]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.037976859393989426, 0.8006672210734703, 0.26066574290104394]
    primitive_poses:
    - position: [-0.181013354399523, 0.7282142300018287, 0.025860682027393556]
      orientation: [0.0, 0.0, 0.8572474617692726, 0.5149046409677615]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3647971032165959, 1.1044302735054625, 0.03831570156826236]
    primitive_poses:
    - position: [-0.10425203440792793, 0.5839555467407684, -0.1236300402072596]
      orientation: [0.0, 0.0, 0.8572474617692726, 0.5149046409677615]
