goal_constraints:
- joint_constraints:
  - {joint_name: panda_joint1, position: -0.188227237713886, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: -1.0199489502710957, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: -2.1877994841519772, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -2.1935318467992584, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 2.966744482923714, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 1.9192781013819966, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 2.048628763233854, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: panda_arm
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.404322909685067, 0.10079835505577352, -0.3455554300943384, -2.6765226089917746, 2.0234623827973324, 0.4253994799873801,
      -2.2952533580220265]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.069, -1.069, -0.736]
  max_corner: [1.069, 1.069, 1.402]
