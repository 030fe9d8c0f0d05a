fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.18182346902374205, 1.834267074236942, 1.5088405180151814, -0.014349448229986305, -0.8900633007902351, 1.1393091683332361]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.24936615682464616, 0.7808174213863585, 0.014134489255877764]
    primitive_poses:
    - position: [-0.7692885603588395, -0.22008258638379474, 1.2276460591801968]
      orientation: [-0.0, -0.0, -0.9788418916285436, 0.2046180617468904]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.014134489255877764, 0.7808174213863585, 0.23952866540732476]
    primitive_poses:
    - position: [-0.8770555850273932, -0.2671968384831673, 1.1008144818485954]
      orientation: [-0.0, -0.0, -0.9788418916285436, 0.2046180617468904]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.41102641335560963, 1.1041379344482856, 0.024487788967185592]
    primitive_poses:
    - position: [-0.6952269128198066, -0.18770385881123092, 0.9688062546613403]
      orientation: [-0.0, -0.0, -0.9788418916285436, 0.2046180617468904]
