fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.5273604751628285, 0.5062026487591355, -1.3395640320013749, 2.0940466364955497, 1.5952922668478382, 0.2655341157479994]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.637872048719061, 1.14524689626036]
    primitive_poses:
    - position: [0.7878509185389355, 0.245954627733112, 1.2371106209712788]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.637872048719061, 1.14524689626036]
    primitive_poses:
    - position: [0.2481946657088041, -0.463191893855095, 1.2371106209712788]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.25326074738896687, 0.4181011317303063]
    primitive_poses:
    - position: [0.5180227921238698, -0.10861863306099151, 1.6006835032363056]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03610118003303994, 0.25326074738896687, 0.4181011317303063]
    primitive_poses:
    - position: [0.5180227921238698, -0.10861863306099151, 0.873537738706252]
      orientation: [0.0, 0.0, -0.3195457942233189, 0.9475708339718928]
