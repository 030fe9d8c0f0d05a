fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.6035543105907942, 0.3951012215127867, 2.2353909022627585, -2.328866964574575, 0.6674736941508539, 2.0330588155007008,
      2.38049387250033]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.018095103565024, 0.36228721604977704, 0.34622552534303974]
    primitive_poses:
    - position: [-0.6295555521020575, -0.24421322816633131, 0.2645535124221911]
      orientation: [-0.0, -0.0, -0.9836688912590644, 0.17998753392711098]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.19800764244357105, 0.36228721604977704, 0.018095103565024]
    primitive_poses:
    - position: [-0.5285049382790915, -0.2059526393821055, 0.10048830153318322]
      orientation: [-0.0, -0.0, -0.9836688912590644, 0.17998753392711098]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.19800764244357105, 0.36228721604977704, 0.018095103565024]
    primitive_poses:
    - position: [-0.5285049382790915, -0.2059526393821055, 0.428618723311199]
      orientation: [-0.0, -0.0, -0.9836688912590644, 0.17998753392711098]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.19800764244357105, 0.018095103565024, 0.31003531821299174]
    primitive_poses:
    - position: [-0.46756636567053533, -0.3668984157871139, 0.2645535124221911]
      orientation: [-0.0, -0.0, -0.9836688912590644, 0.17998753392711098]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.19800764244357105, 0.018095103565024, 0.31003531821299174]
    primitive_poses:
    - position: [-0.5894435108876476, -0.045006862977097134, 0.2645535124221911]
      orientation: [-0.0, -0.0, -0.9836688912590644, 0.17998753392711098]
