fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.8521092044981866, -1.2937575016257388, 0.9796712507710139, 0.10572254410007466, -1.6274182056762347, -1.3533842384354742]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.02880917627930027, 0.27863174591946327, 0.2949972106063644]
    primitive_poses:
    - position: [-0.41204408854711266, 0.7564038753649815, 1.2500766220743282]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.23426216092206684, 0.27863174591946327, 0.028809176279300283]
    primitive_poses:
    - position: [-0.3866770366574337, 0.6273374397875813, 1.1169826049107963]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.23426216092206684, 0.27863174591946327, 0.028809176279300283]
    primitive_poses:
    - position: [-0.3866770366574337, 0.6273374397875813, 1.3831706392378602]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.23426216092206684, 0.028809176279300297, 0.23737885804776385]
    primitive_poses:
    - position: [-0.5092434436756251, 0.6032479203640946, 1.2500766220743282]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.23426216092206684, 0.028809176279300297, 0.23737885804776385]
    primitive_poses:
    - position: [-0.2641106296392422, 0.6514269592110681, 1.2500766220743282]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
