fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.4694425684401158, 0.17953136045243262, -2.0261321385800035, 1.273461064594977, -0.6569879579541714, 1.7582536719010065]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05640956746534609, 0.5084460348961027, 1.2871464384496027]
    primitive_poses:
    - position: [-0.22489536254995646, 0.46409600589322897, 1.1287201625932348]
      orientation: [0.0, 0.0, 0.7637904586014345, 0.645464278910468]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05640956746534609, 0.5084460348961027, 1.2871464384496027]
    primitive_poses:
    - position: [0.5292875515716118, 0.5916431088367425, 1.1287201625932348]
      orientation: [0.0, 0.0, 0.7637904586014345, 0.645464278910468]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05640956746534609, 0.2564462002731293, 0.4397769963365831]
    primitive_poses:
    - position: [0.15219609451082763, 0.5278695573649858, 1.5524048836497446]
      orientation: [0.0, 0.0, 0.7637904586014345, 0.645464278910468]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05640956746534609, 0.2564462002731293, 0.4397769963365831]
    primitive_poses:
    - position: [0.15219609451082763, 0.5278695573649858, 0.705035441536725]
      orientation: [0.0, 0.0, 0.7637904586014345, 0.645464278910468]
