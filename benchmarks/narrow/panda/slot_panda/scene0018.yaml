fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.18997045724095168, -0.555359742046626, -0.9986253612452876, -2.9028071731996277, 2.1920395333740847, 1.4495111665217664,
      2.171094093149775]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05915170591993722, 0.48249972398144425, 1.2175408706690336]
    primitive_poses:
    - position: [-0.3604504031813861, -0.3847519998730703, 0.2567801623716647]
      orientation: [-0.0, -0.0, -0.987895478159051, 0.15512099868457485]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05915170591993722, 0.48249972398144425, 1.2175408706690336]
    primitive_poses:
    - position: [-0.6433416967862721, 0.49384131581256974, 0.2567801623716647]
      orientation: [-0.0, -0.0, -0.987895478159051, 0.15512099868457485]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05915170591993722, 0.4405136553175411, 0.48206474302560354]
    primitive_poses:
    - position: [-0.5018960499838291, 0.05454465796974974, 0.6245182261933797]
      orientation: [-0.0, -0.0, -0.987895478159051, 0.15512099868457485]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05915170591993722, 0.4405136553175411, 0.48206474302560354]
    primitive_poses:
    - position: [-0.5018960499838291, 0.05454465796974974, -0.11095790145005036]
      orientation: [-0.0, -0.0, -0.987895478159051, 0.15512099868457485]
