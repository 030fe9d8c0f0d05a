fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.5275352677231107, -1.3687490085169427, 1.2472130655443137, -1.617979581767131, -0.030106404442163368, 0.9120117583353878,
      0.09879274810225037]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.034259461966933746, 0.34533110669365324, 0.33273074483374165]
    primitive_poses:
    - position: [-0.710276115547444, 0.044344707885466586, 0.517124491206487]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.20268857778736082, 0.34533110669365324, 0.034259461966933746]
    primitive_poses:
    - position: [-0.5922914942207078, 0.03358726784438893, 0.367888849773083]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.20268857778736082, 0.34533110669365324, 0.034259461966933746]
    primitive_poses:
    - position: [-0.5922914942207078, 0.03358726784438893, 0.6663601326398909]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.20268857778736082, 0.034259461966933746, 0.26421182089987416]
    primitive_poses:
    - position: [-0.6064141456260417, -0.12130605917627399, 0.517124491206487]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.20268857778736082, 0.034259461966933746, 0.26421182089987416]
    primitive_poses:
    - position: [-0.578168842815374, 0.18848059486505184, 0.517124491206487]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
