fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.5281478383237315, 0.9457376267535074, 2.0332731231727172, -2.5647037514525457, -2.114759016531516, 0.10077473298788346,
      -1.823023216420272]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.031751527182867965, 0.3171595923084646, 1.1408013566749224]
    primitive_poses:
    - position: [-0.10966114482098002, -0.7650786913240579, 0.3464523280813819]
      orientation: [-0.0, -0.0, -0.9653268486484071, 0.2610442017715299]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.031751527182867965, 0.3171595923084646, 1.1408013566749224]
    primitive_poses:
    - position: [-0.5485503849492612, -0.01292709899572575, 0.3464523280813819]
      orientation: [-0.0, -0.0, -0.9653268486484071, 0.2610442017715299]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.031751527182867965, 0.5536766626456029, 0.44473541424132246]
    primitive_poses:
    - position: [-0.32910576488512067, -0.38900289515989184, 0.6944852992981818]
      orientation: [-0.0, -0.0, -0.9653268486484071, 0.2610442017715299]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.031751527182867965, 0.5536766626456029, 0.44473541424132246]
    primitive_poses:
    - position: [-0.32910576488512067, -0.38900289515989184, -0.0015806431354181139]
      orientation: [-0.0, -0.0, -0.9653268486484071, 0.2610442017715299]
