fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.294977753598544, -1.015716049288307, -0.12887946447527684, 1.8562580628391212, 1.5923832684934198, -0.18647882273166128]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04184839358351117, 0.5942568932268066, 1.2059961151024936]
    primitive_poses:
    - position: [-0.2718019023270596, 0.5502535106807336, 0.8313145190102487]
      orientation: [0.0, 0.0, 0.5548475793102265, 0.8319520200910518]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04184839358351117, 0.5942568932268066, 1.2059961151024936]
    primitive_poses:
    - position: [0.49394247275721814, 0.231511699113034, 0.8313145190102487]
      orientation: [0.0, 0.0, 0.5548475793102265, 0.8319520200910518]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04184839358351117, 0.2351771248931821, 0.3727534462589776]
    primitive_poses:
    - position: [0.11107028521507928, 0.3908826048968838, 1.2479358534320066]
      orientation: [0.0, 0.0, 0.5548475793102265, 0.8319520200910518]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04184839358351117, 0.2351771248931821, 0.3727534462589776]
    primitive_poses:
    - position: [0.11107028521507928, 0.3908826048968838, 0.4146931845884907]
      orientation: [0.0, 0.0, 0.5548475793102265, 0.8319520200910518]
