fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.48413662706799365, 1.131289546362065, 2.2296483462020835, -1.8032975967146296, 1.842843073156942, 2.1625492035931746]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2918658555077205, 0.7034434206289746, 0.034217017954184914]
    primitive_poses:
    - position: [0.19647713012285567, -0.7364459161225536, 0.9523811524290119]
      orientation: [0.0, 0.0, -0.5726020979933293, 0.8198334205029932]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.034217017954184914, 0.7034434206289746, 0.24484021230749609]
    primitive_poses:
    - position: [0.24082540968393987, -0.85739615784676, 0.8128525372981714]
      orientation: [0.0, 0.0, -0.5726020979933293, 0.8198334205029932]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.45141137657226105, 1.0225344627580557, 0.03472865353097021]
    primitive_poses:
    - position: [0.16901506416488718, -0.6615491321044189, 0.6730681043789383]
      orientation: [0.0, 0.0, -0.5726020979933293, 0.8198334205029932]
