fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.8290229300151104, 1.7703538381279298, 1.094866978741412, -2.9705711560028067, -2.382584560589843, 1.9414898901820745,
      -0.812412426720594]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04998902240474397, 0.5797792270435888, 1.2601724392939353]
    primitive_poses:
    - position: [-0.02432123740675221, 0.8752542370069046, 0.5475596722108013]
      orientation: [0.0, 0.0, 0.2734142035101064, 0.9618963942748378]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04998902240474397, 0.5797792270435888, 1.2601724392939353]
    primitive_poses:
    - position: [0.5288307156234134, -0.0191502386350193, 0.5475596722108013]
      orientation: [0.0, 0.0, 0.2734142035101064, 0.9618963942748378]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04998902240474397, 0.4718559041637094, 0.4796174170032982]
    primitive_poses:
    - position: [0.25225473910833063, 0.42805199918594267, 0.9378371833561199]
      orientation: [0.0, 0.0, 0.2734142035101064, 0.9618963942748378]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04998902240474397, 0.4718559041637094, 0.4796174170032982]
    primitive_poses:
    - position: [0.25225473910833063, 0.42805199918594267, 0.1572821610654827]
      orientation: [0.0, 0.0, 0.2734142035101064, 0.9618963942748378]
