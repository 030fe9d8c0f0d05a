goal_constraints:
- joint_constraints:
  - {joint_name: panda_joint1, position: 1.612618693701337, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint2, position: -1.437634349981136, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint3, position: 1.4534196671580544, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint4, position: -2.2897660661657606, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint5, position: 2.9646590721656705, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint6, position: 2.855673423860571, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: panda_joint7, position: 0.7512073686454837, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: panda_arm
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.1279694614791658, -1.318150898210503, -0.4314246021796022, -2.165666564123145, 2.2873278783345943, 0.733504308431362,
      -0.2785741437172415]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.069, -1.069, -0.736]
  max_corner: [1.069, 1.069, 1.402]
