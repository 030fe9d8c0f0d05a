fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.9670862226840433, 0.6595564845931572, 0.7084574827713236, -2.797784518900808, 2.590373933349397, 0.5204578259359114,
      -2.2186834650365217]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.0437801846407561, 0.5301371715343249, 1.356860213621494]
    primitive_poses:
    - position: [-0.8011568321343059, 0.09730670766037156, 0.5424404918978946]
      orientation: [0.0, 0.0, 0.8430030839694465, 0.5379087287059047]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.0437801846407561, 0.5301371715343249, 1.356860213621494]
    primitive_poses:
    - position: [0.13899282939875646, 0.5340531344650201, 0.5424404918978946]
      orientation: [0.0, 0.0, 0.8430030839694465, 0.5379087287059047]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.0437801846407561, 0.5065058853600721, 0.54174306845087]
    primitive_poses:
    - position: [-0.3310820013677747, 0.3156799210626959, 0.9499990644832066]
      orientation: [0.0, 0.0, 0.8430030839694465, 0.5379087287059047]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.0437801846407561, 0.5065058853600721, 0.54174306845087]
    primitive_poses:
    - position: [-0.3310820013677747, 0.3156799210626959, 0.13488191931258253]
      orientation: [0.0, 0.0, 0.8430030839694465, 0.5379087287059047]
