goal_constraints:
- joint_constraints:
  - {joint_name: shoulder_pan_joint, position: -0.8240495370861203, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: -2.7587381448023014, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: elbow_joint, position: -1.467768341216546, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: -2.056678817570736, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: -1.6124299562915552, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_3_joint, position: -0.21101482497060556, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: manipulator
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.33633702718453, -2.834130307464205, -1.4102576285721724, 2.9581366449475404, -2.6443718810786585, -2.5100587574381183]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.07, -1.07, -0.066]
  max_corner: [1.07, 1.07, 2.073]
