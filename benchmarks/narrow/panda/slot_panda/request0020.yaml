goal_constraints:
- joint_constraints:
  - {joint_name: panda_joint1, position: 0.6672042404321928, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: -0.9768672183398779, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: -2.011496935157847, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -2.2711137377080863, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 2.9670961583230806, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 2.049151756253875, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: -0.5223703411557614, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: panda_arm
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.1879237589378155, 1.346004145325784, 0.06317325805091505, -1.3688162952869705, -0.9372930473077169, 0.2546155748831054,
      0.6429606718753538]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.069, -1.069, -0.736]
  max_corner: [1.069, 1.069, 1.402]
