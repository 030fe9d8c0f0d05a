goal_constraints:
- joint_constraints:
  - {joint_name: shoulder_pan_joint, position: 2.6429683061995872, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: shoulder_lift_joint, position: -2.078809267093774, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: elbow_joint, position: -1.7391252948085978, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_1_joint, position: -2.465250741679163, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_2_joint, position: -1.000480075158675, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
  - {joint_name: wrist_3_joint, position: 0.29357953675317694, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
group_name: manipulator
max_acceleration_scaling_factor: 1.0
allowed_planning_time: 2.0
start_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.3455885031963628, 1.2181343989372109, -1.3947894788992619, 0.7206386906584048, -1.0036850480128896, -1.6478480319318234]
num_planning_attempts: 1
planner_id: RRTConnect
max_velocity_scaling_factor: 1.0
workspace_parameters:
  header: {frame_id: ''}
  min_corner: [-1.07, -1.07, -0.066]
  max_corner: [1.07, 1.07, 2.073]
