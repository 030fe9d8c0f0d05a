goal_constraints:
- joint_constraints:
  - {joint_name: shoulder_pan_joint, position: -2.8365551712561756, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: -0.6498473560008253, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: elbow_joint, position: 1.6427371494679754, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: -0.9928897898773695, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: 1.5235937261781436, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_3_joint, position: -2.494173183420724, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: manipulator
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.48413662706799365, 1.131289546362065, 2.2296483462020835, -1.8032975967146296, 1.842843073156942, 2.1625492035931746]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.07, -1.07, -0.066]
  max_corner: [1.07, 1.07, 2.073]
