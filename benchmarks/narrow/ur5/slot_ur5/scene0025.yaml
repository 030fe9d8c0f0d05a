fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.6921144515035778, 2.9040032158819007, 1.1878477591705596, -0.4480554051485455, -2.029743686914814, -2.571467912669128]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.646894799159494, 1.4468278712416014]
    primitive_poses:
    - position: [-0.6926640856390152, -0.19857684318130833, 1.0338778042581018]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.646894799159494, 1.4468278712416014]
    primitive_poses:
    - position: [-0.10219996757143635, 0.4376944524998906, 1.0338778042581018]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.22114266341522437, 0.5213628234296571]
    primitive_poses:
    - position: [-0.39743202660522575, 0.11955880465929111, 1.496610328164074]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.22114266341522437, 0.5213628234296571]
    primitive_poses:
    - position: [-0.39743202660522575, 0.11955880465929111, 0.5711452803521297]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
