fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.7787990340176629, 1.802474274626066, -2.374367941233425, -2.298238483354954, -0.2840337504293016, 2.1805408345702504,
      2.7275171603185844]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.24046933419713495, 0.5915754910447388, 0.029422895911996594]
    primitive_poses:
    - position: [0.6559878942442776, 0.3813217549570814, 0.7472673149265167]
      orientation: [0.0, 0.0, 0.1733384964410544, 0.9848623079657148]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02942289591199662, 0.5915754910447388, 0.3071230695662712]
    primitive_poses:
    - position: [0.7551699626437268, 0.4173504530492643, 0.5789943321873827]
      orientation: [0.0, 0.0, 0.1733384964410544, 0.9848623079657148]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.37561962038876423, 0.8618760634279974, 0.04355884933216331]
    primitive_poses:
    - position: [0.5924735083196362, 0.35824963444258323, 0.4036533727381655]
      orientation: [0.0, 0.0, 0.1733384964410544, 0.9848623079657148]
