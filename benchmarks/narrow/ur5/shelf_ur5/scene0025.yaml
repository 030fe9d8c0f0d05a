fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.2197839461542264, -0.9674077511438259, 1.2584447545087605, -0.7443548360442712, 1.1078475909720968, -1.913897133422851]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2642238417408932, 0.8511860421148609, 0.028699320478510315]
    primitive_poses:
    - position: [-0.22129637154727422, -0.6926659514754028, 0.9891555483684853]
      orientation: [-0.0, -0.0, -0.8595160823714255, 0.5111087009089915]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.028699320478510287, 0.8511860421148609, 0.2607169033707867]
    primitive_poses:
    - position: [-0.2775320659113785, -0.7961333217346092, 0.8444474364438368]
      orientation: [-0.0, -0.0, -0.8595160823714255, 0.5111087009089915]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.31993589601282424, 0.962610150658723, 0.023853994936422762]
    primitive_poses:
    - position: [-0.2079941215749988, -0.6681913035009222, 0.702161987290232]
      orientation: [-0.0, -0.0, -0.8595160823714255, 0.5111087009089915]
