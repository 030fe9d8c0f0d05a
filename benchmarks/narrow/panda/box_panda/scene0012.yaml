fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.842990954486518, -0.7637590975941866, -2.2792914211349595, -2.763038259818254, 0.4247545420070447, 2.732528188547906,
      1.2800321440306128]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.0109077645993447, 0.27020195788471624, 0.34251737502045904]
    primitive_poses:
    - position: [0.34558590070448947, 0.48696571787679455, 0.07247059408255618]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.15593473817004005, 0.27020195788471624, 0.0109077645993447]
    primitive_poses:
    - position: [0.2877429150189919, 0.4268550350527294, -0.093334211128001]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.15593473817004005, 0.27020195788471624, 0.0109077645993447]
    primitive_poses:
    - position: [0.2877429150189919, 0.4268550350527294, 0.23827539929311337]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.15593473817004005, 0.0109077645993447, 0.32070184582176964]
    primitive_poses:
    - position: [0.19432336812905593, 0.5167502959220153, 0.07247059408255618]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.15593473817004005, 0.0109077645993447, 0.32070184582176964]
    primitive_poses:
    - position: [0.38116246190892783, 0.3369597741834436, 0.07247059408255618]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
