fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.445930758043884, -1.0143295114970599, -0.3256982160140827, -0.7115016022912337, -0.767802787481975, 1.3552249081739371,
      -2.352452083835788]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.031913175993944054, 0.36791061616511633, 0.31892903693002633]
    primitive_poses:
    - position: [0.43998720870813063, -0.301820062796615, 0.15620274222357025]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.1418479224390922, 0.36791061616511633, 0.031913175993944054]
    primitive_poses:
    - position: [0.3892759487149698, -0.23127505629672257, 0.012694811755529112]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.1418479224390922, 0.36791061616511633, 0.031913175993944054]
    primitive_poses:
    - position: [0.3892759487149698, -0.23127505629672257, 0.2997106726916114]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.1418479224390922, 0.031913175993944054, 0.2551026849421382]
    primitive_poses:
    - position: [0.5256870431116663, -0.13321597575906569, 0.15620274222357025]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.1418479224390922, 0.031913175993944054, 0.2551026849421382]
    primitive_poses:
    - position: [0.25286485431827327, -0.32933413683437945, 0.15620274222357025]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
