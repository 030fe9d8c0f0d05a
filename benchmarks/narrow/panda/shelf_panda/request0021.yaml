goal_constraints:
- joint_constraints:
  - {joint_name: panda_joint1, position: 0.9284924004061406, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: 0.31890937241541634, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: 0.9412111263225712, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -1.9724836766129934, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 2.4385247979650484, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 2.5323344373487138, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 1.616402221263199, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: panda_arm
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.8683780913625694, 0.9381596076712522, 1.7716502671337317, -2.3558009263057094, 2.9645704466958365, 2.0946677210261004,
      0.8010904172054022]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.069, -1.069, -0.736]
  max_corner: [1.069, 1.069, 1.402]
