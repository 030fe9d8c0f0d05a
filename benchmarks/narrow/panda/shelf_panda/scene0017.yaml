fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.8262235519704504, -1.819015958881566, 1.2637725050872137, -1.3667713910856893, -1.210397564042407, 0.9677416156305337,
      0.14905336128737534]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.20098827704082983, 0.55913521990837, 0.02171161296958246]
    primitive_poses:
    - position: [0.2233244954476948, -0.38479847044779036, 0.4403179174868877]
      orientation: [0.0, 0.0, -0.5743873193128407, 0.8185836593852877]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02171161296958246, 0.55913521990837, 0.2927547118006969]
    primitive_poses:
    - position: [0.25381572838050903, -0.4690915026886914, 0.283084755101748]
      orientation: [0.0, 0.0, -0.5743873193128407, 0.8185836593852877]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3146691121658739, 0.7864968901584581, 0.04498217679807531]
    primitive_poses:
    - position: [0.20398974911162387, -0.3313475522816667, 0.11421631080236191]
      orientation: [0.0, 0.0, -0.5743873193128407, 0.8185836593852877]
