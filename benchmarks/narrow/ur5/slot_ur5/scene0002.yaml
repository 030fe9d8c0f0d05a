fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.502896244672528, -0.6334301014563414, 1.9623805511888293, -0.576803338923213, -1.6588381786380644, 2.9856650613419244]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.020441210376879355, 0.619488056361348, 1.0205979227455875]
    primitive_poses:
    - position: [0.40156583889768976, -0.3338988521724995, 1.0373760102185126]
      orientation: [0.0, 0.0, -0.49270847076965757, 0.8701944396695636]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.020441210376879355, 0.619488056361348, 1.0205979227455875]
    primitive_poses:
    - position: [-0.33722823516638695, -0.77715299909458, 1.0373760102185126]
      orientation: [0.0, 0.0, -0.49270847076965757, 0.8701944396695636]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.020441210376879355, 0.2420750130861638, 0.2915048498298561]
    primitive_poses:
    - position: [0.03216880186565142, -0.5555259256335398, 1.4019225466763783]
      orientation: [0.0, 0.0, -0.49270847076965757, 0.8701944396695636]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.020441210376879355, 0.2420750130861638, 0.2915048498298561]
    primitive_poses:
    - position: [0.03216880186565142, -0.5555259256335398, 0.6728294737606468]
      orientation: [0.0, 0.0, -0.49270847076965757, 0.8701944396695636]
