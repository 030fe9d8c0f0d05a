fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.4274298994544579, -1.3571030278459846, 1.4473476516691641, -0.8067426231150763, -2.1045336189950445, -1.5132244587876136]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.01888139810454137, 0.22536046526713172, 0.26129739889079323]
    primitive_poses:
    - position: [0.251536351075465, 0.8000716736792229, 0.8767443100037475]
      orientation: [0.0, 0.0, 0.6540603882469126, 0.7564423365507102]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.25930809585843884, 0.22536046526713172, 0.01888139810454134]
    primitive_poses:
    - position: [0.23144967629194152, 0.6624349266456429, 0.7555363096106216]
      orientation: [0.0, 0.0, 0.6540603882469126, 0.7564423365507102]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.25930809585843884, 0.22536046526713172, 0.01888139810454134]
    primitive_poses:
    - position: [0.23144967629194152, 0.6624349266456429, 0.9979523103968735]
      orientation: [0.0, 0.0, 0.6540603882469126, 0.7564423365507102]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.25930809585843884, 0.01888139810454134, 0.22353460268171055]
    primitive_poses:
    - position: [0.12929230604068076, 0.6773437494506197, 0.8767443100037475]
      orientation: [0.0, 0.0, 0.6540603882469126, 0.7564423365507102]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.25930809585843884, 0.01888139810454134, 0.22353460268171055]
    primitive_poses:
    - position: [0.3336070465432023, 0.647526103840666, 0.8767443100037475]
      orientation: [0.0, 0.0, 0.6540603882469126, 0.7564423365507102]
