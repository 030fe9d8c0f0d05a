fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.36626173331513745, 1.6938875957326118, -0.13576523700107254, -1.1429377305678203, 1.8371266073404764, 0.5751256880448943,
      0.0618556693728643]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.023733195199866552, 0.35806635768894957, 0.3434438361742676]
    primitive_poses:
    - position: [0.6418777294377368, 0.22007329305644796, 0.062155593379916385]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.22799342270143874, 0.35806635768894957, 0.023733195199866552]
    primitive_poses:
    - position: [0.5162434983500693, 0.21248300195412437, -0.09769972710728414]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.22799342270143874, 0.35806635768894957, 0.023733195199866552]
    primitive_poses:
    - position: [0.5162434983500693, 0.21248300195412437, 0.2220109138671169]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.22799342270143874, 0.023733195199866552, 0.2959774457745345]
    primitive_poses:
    - position: [0.5061623791994218, 0.379345331200897, 0.062155593379916385]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.22799342270143874, 0.023733195199866552, 0.2959774457745345]
    primitive_poses:
    - position: [0.5263246175007169, 0.04562067270735176, 0.062155593379916385]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
