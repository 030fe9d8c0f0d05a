fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.7436069356597634, -2.8012554507083482, -2.105729027267846, 0.6848818398144715, -1.2102117339128888, -0.507518977270053]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.29646798195104723, 0.6023700536399489, 0.023963364332336368]
    primitive_poses:
    - position: [-0.25407352980295994, 0.6744633243204148, 1.1996747516272241]
      orientation: [0.0, 0.0, 0.8995289291747925, 0.4368611971526553]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.023963364332336368, 0.6023700536399489, 0.2502381712444388]
    primitive_poses:
    - position: [-0.33831895758046926, 0.7815492690305607, 1.0625739838388366]
      orientation: [0.0, 0.0, 0.8995289291747925, 0.4368611971526553]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.43855732757297106, 0.8865487448837965, 0.04289190555998909]
    primitive_poses:
    - position: [-0.21014628259097204, 0.6186265757833309, 0.9160089454366227]
      orientation: [0.0, 0.0, 0.8995289291747925, 0.4368611971526553]
