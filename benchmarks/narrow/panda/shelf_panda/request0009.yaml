goal_constraints:
- joint_constraints:
  - {joint_name: panda_joint1, position: -0.8428831778114158, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: 1.744707238827061, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: 1.500820565747615, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -1.894472954369906, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 2.943380542525487, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 2.398506500728465, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: -0.15053834102518907, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: panda_arm
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.2146559290600439, -1.7602267171058354, -1.553859039624315, -2.4416012388850206, 1.8150471722118637, 2.1151674898650965,
      -2.6085138648340886]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.069, -1.069, -0.736]
  max_corner: [1.069, 1.069, 1.402]
