fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.3455885031963628, 1.2181343989372109, -1.3947894788992619, 0.7206386906584048, -1.0036850480128896, -1.6478480319318234]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.30483781336587495, 0.6493249829508815, 0.03897331601980142]
    primitive_poses:
    - position: [0.5083825255293067, 0.5257585531112209, 1.1788030038823476]
      orientation: [0.0, 0.0, 0.2479171579035348, 0.9687812357890887]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03897331601980142, 0.6493249829508815, 0.24664259142525014]
    primitive_poses:
    - position: [0.6249739666200709, 0.5896132209253202, 1.0359950501598219]
      orientation: [0.0, 0.0, 0.2479171579035348, 0.9687812357890887]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.392303290973539, 0.8242559381662096, 0.0430943843385414]
    primitive_poses:
    - position: [0.47002567013204316, 0.5047513141846602, 0.8911265622779261]
      orientation: [0.0, 0.0, 0.2479171579035348, 0.9687812357890887]
