fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.8418422219783483, 1.24643260832634, -0.8666973811974086, -1.5390195230247044, 2.317951370657913, 3.466100292806985,
      0.9937816343906682]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.18187349324490634, 0.7146164423450562, 0.03591549270242708]
    primitive_poses:
    - position: [0.05763227017613708, -0.4760052804710286, 0.29097075065868405]
      orientation: [0.0, 0.0, -0.6421757187419644, 0.7665574644201448]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03591549270242708, 0.7146164423450562, 0.3082972287834349]
    primitive_poses:
    - position: [0.0704197011428243, -0.5478552358632333, 0.11886438991575304]
      orientation: [0.0, 0.0, -0.6421757187419644, 0.7665574644201448]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.35217691262121054, 1.0552232810976645, 0.049493742783797756]
    primitive_poses:
    - position: [0.04271192863561656, -0.3921709374418764, -0.06003109586786329]
      orientation: [0.0, 0.0, -0.6421757187419644, 0.7665574644201448]
