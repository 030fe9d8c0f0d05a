fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.631098382044796, 1.6457042891602456, 1.434592533819207, -1.1902523423217055, 0.19144349060432525, 0.41864081423925975,
      1.042575844829773]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2548195289414703, 0.623519045044367, 0.010385146771390963]
    primitive_poses:
    - position: [-0.5651847225315438, -0.28008636570314427, 0.6447402736448563]
      orientation: [-0.0, -0.0, -0.9817603635773072, 0.1901225618083075]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.010385146771390963, 0.623519045044367, 0.30757359484445745]
    primitive_poses:
    - position: [-0.678566444586939, -0.3257112152970903, 0.4857609028369321]
      orientation: [-0.0, -0.0, -0.9817603635773072, 0.1901225618083075]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3429119783808579, 0.7997039439231421, 0.04414394579055406]
    primitive_poses:
    - position: [-0.5243227393324461, -0.26364348757629485, 0.30990213251942633]
      orientation: [-0.0, -0.0, -0.9817603635773072, 0.1901225618083075]
