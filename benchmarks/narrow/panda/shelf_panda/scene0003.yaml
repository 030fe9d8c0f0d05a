fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.2562483906814317, -1.657875690225461, -1.6983451634128908, -2.6113326237456063, -0.09667357338616443, 1.9760545460693906,
      2.9630033799955666]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.18299109441686548, 0.631819110923071, 0.01666931012183981]
    primitive_poses:
    - position: [-0.4283673878967827, -0.15501718241192722, 0.2672794830635852]
      orientation: [-0.0, -0.0, -0.9765358336894134, 0.21535497561125067]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01666931012183981, 0.631819110923071, 0.3116107043720441]
    primitive_poses:
    - position: [-0.5038146473313059, -0.18999496145219802, 0.1031394758166432]
      orientation: [-0.0, -0.0, -0.9765358336894134, 0.21535497561125067]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4071766911996544, 1.0801903044886487, 0.03834808871657297]
    primitive_poses:
    - position: [-0.3266718165460588, -0.10787053651994857, -0.07183992072766532]
      orientation: [-0.0, -0.0, -0.9765358336894134, 0.21535497561125067]
