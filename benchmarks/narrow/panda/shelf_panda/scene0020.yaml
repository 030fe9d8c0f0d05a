fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.4022403650429116, -1.8326, 2.247155664406156, -2.332196138282405, -2.831132728656432, 1.423265160246934,
      -2.1677182287972228]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.1933857732604781, 0.6229580259533679, 0.016155832426009015]
    primitive_poses:
    - position: [-0.6491979863310514, 0.03825084807395453, 0.5419067979485426]
      orientation: [0.0, 0.0, 0.9787281950823477, 0.2051612052773378]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.016155832426009015, 0.6229580259533679, 0.3236530443355932]
    primitive_poses:
    - position: [-0.7303531500142944, 0.07383809845373815, 0.3720023595677415]
      orientation: [0.0, 0.0, 0.9787281950823477, 0.2051612052773378]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3038474421617361, 0.843881363755884, 0.02986083266298112]
    primitive_poses:
    - position: [-0.5986166072582086, 0.016070470142048737, 0.19524542106845436]
      orientation: [0.0, 0.0, 0.9787281950823477, 0.2051612052773378]
