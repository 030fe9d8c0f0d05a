goal_constraints:
- joint_constraints:
  - {joint_name: shoulder_pan_joint, position: 2.0077586434118513, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: 0.7526673905392931, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: elbow_joint, position: -1.6309012974570471, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: 0.8782339105063656, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: 1.448243649622443, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_3_joint, position: -0.8758500119201059, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: manipulator
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.697313358257355, -0.6770124435693846, 1.9201472202722158, -2.0170053647728383, 2.191606682807124, -0.526129131898]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.07, -1.07, -0.066]
  max_corner: [1.07, 1.07, 2.073]
