fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.2611779957366958, 1.80004740889805, 1.2748632494682537, -2.5374751299254448, -1.124363635140585, 2.531839600500911,
      0.8309178315908203]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.28709903953825633, 0.53729593156572, 0.03440622075510852]
    primitive_poses:
    - position: [0.4688768029880017, 0.37983683098733717, 0.6813492190065364]
      orientation: [0.0, 0.0, 0.19565067594066093, 0.9806736526510552]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03440622075510852, 0.53729593156572, 0.32510865872149197]
    primitive_poses:
    - position: [0.5855503367168197, 0.4283208664358595, 0.5015917792682362]
      orientation: [0.0, 0.0, 0.19565067594066093, 0.9806736526510552]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.5217779428985798, 1.006653738286367, 0.027053459990699524]
    primitive_poses:
    - position: [0.3605206689335948, 0.33480911581785056, 0.3255107199121404]
      orientation: [0.0, 0.0, 0.19565067594066093, 0.9806736526510552]
