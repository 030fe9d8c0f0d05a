fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.697313358257355, -0.6770124435693846, 1.9201472202722158, -2.0170053647728383, 2.191606682807124, -0.526129131898]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.27222301340514266, 0.8673418227091131, 0.01145176201848877]
    primitive_poses:
    - position: [-0.7207427471119718, -0.296277354404189, 1.0457634511614888]
      orientation: [-0.0, -0.0, -0.9612322928711717, 0.2757398758642461]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.011451762018488743, 0.8673418227091131, 0.2326972233404911]
    primitive_poses:
    - position: [-0.8313012880735062, -0.36539479364999056, 0.9236889584819988]
      orientation: [-0.0, -0.0, -0.9612322928711717, 0.2757398758642461]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3955880951794559, 1.1140719862577395, 0.04095587740139289]
    primitive_poses:
    - position: [-0.6684399592316261, -0.2635794304603159, 0.7868624081110569]
      orientation: [-0.0, -0.0, -0.9612322928711717, 0.2757398758642461]
