fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.1871831200513787, -0.45450383146152273, 2.316946951494873, 2.860576397912152, -2.6572538151358813, -1.1298664018961415]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.713782216399421, 1.3211223293716718]
    primitive_poses:
    - position: [-0.6007667797039018, -0.4692113178141263, 1.269946729286155]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.713782216399421, 1.3211223293716718]
    primitive_poses:
    - position: [-0.3482129948113988, 0.4294142379450586, 1.269946729286155]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.21965835681723148, 0.4954294949392673]
    primitive_poses:
    - position: [-0.4744898872576503, -0.019898539934533797, 1.6827931465023573]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.21965835681723148, 0.4954294949392673]
    primitive_poses:
    - position: [-0.4744898872576503, -0.019898539934533797, 0.8571003120699527]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
