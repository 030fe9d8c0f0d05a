fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.2686535470168814, -1.118186425307788, 1.1417728041129858, 2.4026665197762416, 1.3490275158857072, 1.3681239853684946]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2595002834278457, 0.8152411525087719, 0.012963410774868192]
    primitive_poses:
    - position: [-0.6729761162154348, 0.3403505899699474, 1.1201545806602606]
      orientation: [0.0, 0.0, 0.9341434426697163, 0.3568977844105656]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.012963410774868206, 0.8152411525087719, 0.2314140287591688]
    primitive_poses:
    - position: [-0.7648416648203439, 0.4225444362961579, 0.997965860893242]
      orientation: [0.0, 0.0, 0.9341434426697163, 0.3568977844105656]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3870161046781585, 1.0702727950093975, 0.027780813676773555]
    primitive_poses:
    - position: [-0.6254606644742488, 0.2978376153255351, 0.8683684396752709]
      orientation: [0.0, 0.0, 0.9341434426697163, 0.3568977844105656]
