fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.588580730871092, -0.32836991781631775, -0.24701398336065875, -1.8151816727453702, -0.503376576269554, 1.4192367784894135,
      -2.9668236605493696]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.22144050024950687, 0.8006890401300212, 0.02291432260583698]
    primitive_poses:
    - position: [-0.4424008545103028, 0.017519249333062717, 0.41966300417076857]
      orientation: [-0.0, -0.0, -0.987804961295955, 0.15569636617178]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02291432260583698, 0.8006890401300212, 0.2836721340582434]
    primitive_poses:
    - position: [-0.5368513991003337, -0.0130136088544388, 0.2663697758387284]
      orientation: [-0.0, -0.0, -0.987804961295955, 0.15569636617178]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.30605796404635716, 0.9699239677237217, 0.047190999284285357]
    primitive_poses:
    - position: [-0.40214336488198443, 0.030533215818291392, 0.10093820916746404]
      orientation: [-0.0, -0.0, -0.987804961295955, 0.15569636617178]
