fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.9867311320275587, -1.7206467001357697, -0.7259724894226477, -2.6092986137953553, 0.24125894685776356, 2.106564918750121,
      -0.21501648353373476]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.028809176279300297, 0.3418457983001424, 0.35821126298704353]
    primitive_poses:
    - position: [-0.4028557142870558, 0.7110844709983313, 0.5792544416155055]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.18863323471354448, 0.3418457983001424, 0.028809176279300297]
    primitive_poses:
    - position: [-0.3818885006736233, 0.6044042175402333, 0.41455339826163395]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.18863323471354448, 0.3418457983001424, 0.028809176279300297]
    primitive_poses:
    - position: [-0.3818885006736233, 0.6044042175402333, 0.7439554849693771]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.18863323471354448, 0.028809176279300297, 0.30059291042844294]
    primitive_poses:
    - position: [-0.5354685958646627, 0.5742191874314828, 0.5792544416155055]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.18863323471354448, 0.028809176279300297, 0.30059291042844294]
    primitive_poses:
    - position: [-0.22830840548258394, 0.634589247648984, 0.5792544416155055]
      orientation: [0.0, 0.0, 0.7722865489298719, 0.6352743394329637]
