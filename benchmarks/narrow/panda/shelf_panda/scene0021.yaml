fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.8683780913625694, 0.9381596076712522, 1.7716502671337317, -2.3558009263057094, 2.9645704466958365, 2.0946677210261004,
      0.8010904172054022]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2161354283964157, 0.6017269676578433, 0.023963364332336368]
    primitive_poses:
    - position: [-0.22906513836109377, 0.6422994235249648, 0.5606597738408361]
      orientation: [0.0, 0.0, 0.8995289291747925, 0.4368611971526553]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.023963364332336368, 0.6017269676578433, 0.31345222362511793]
    primitive_poses:
    - position: [-0.2884755728903825, 0.7178171421127456, 0.391951979862109]
      orientation: [0.0, 0.0, 0.8995289291747925, 0.4368611971526553]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3582247740183395, 0.8859056589016909, 0.04289190555998909]
    primitive_poses:
    - position: [-0.1851378911491059, 0.586462674987881, 0.21377991526955548]
      orientation: [0.0, 0.0, 0.8995289291747925, 0.4368611971526553]
