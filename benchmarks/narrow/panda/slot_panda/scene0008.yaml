fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.3933975176923035, 1.1290724843124074, -1.559177380977697, -1.903865569091211, 2.797289521193449, 0.8865048563602225,
      1.453876429576036]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.6054488451836342, 1.1440242388248107]
    primitive_poses:
    - position: [0.7966364474970395, 0.25831030397851584, 0.5663022829229527]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.6054488451836342, 1.1440242388248107]
    primitive_poses:
    - position: [0.23833373234180982, -0.47533898919516415, 0.5663022829229527]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.316474799769646, 0.3610050055960173]
    primitive_poses:
    - position: [0.5174850899194247, -0.10851434260832418, 0.9578118995373495]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.316474799769646, 0.3610050055960173]
    primitive_poses:
    - position: [0.5174850899194247, -0.10851434260832418, 0.17479266630855594]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
