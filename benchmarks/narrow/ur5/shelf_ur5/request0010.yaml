goal_constraints:
- joint_constraints:
  - {joint_name: shoulder_pan_joint, position: -2.748050126897326, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: -1.18900061888064, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: elbow_joint, position: 1.4858686048646188, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: -0.2968679823942058, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: 1.5099257183720762, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_3_joint, position: 2.2228784997151876, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: manipulator
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.982091499182845, 0.9352801245281723, 2.051454127138688, -0.17571873477012695, -2.5566653612342214, 1.984044621871133]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.07, -1.07, -0.066]
  max_corner: [1.07, 1.07, 2.073]
