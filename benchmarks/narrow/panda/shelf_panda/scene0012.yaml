fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.5565649791169374, -1.4746660294082699, -2.967088055830036, -2.350648094825317, 1.471757596339514, 0.45704716130452083,
      0.34743025283060763]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.26151630402315384, 0.7605482580513188, 0.028398791703457993]
    primitive_poses:
    - position: [0.4940764979785265, 0.5375818872330234, 0.28346568920673376]
      orientation: [0.0, 0.0, 0.4939570682763938, 0.8694862935663735]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.028398791703457965, 0.7605482580513188, 0.2910784639475974]
    primitive_poses:
    - position: [0.5537560765112259, 0.637703271281039, 0.12372706138120604]
      orientation: [0.0, 0.0, 0.4939570682763938, 0.8694862935663735]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3815735331952343, 1.0006627163954798, 0.025700359183328997]
    primitive_poses:
    - position: [0.46334107717939116, 0.48601863988164484, -0.034662350184257174]
      orientation: [0.0, 0.0, 0.4939570682763938, 0.8694862935663735]
