fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [3.093113850084467, -2.090593139252168, -1.3283283149535037, 1.7862387111685487, 1.8818143801386538, 1.3191498605572884]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.036699264920658725, 0.29289504816280804, 0.3242271644945218]
    primitive_poses:
    - position: [-0.20221245839154023, 0.7284012441609325, 0.9221413230936742]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.26943478923497965, 0.29289504816280804, 0.036699264920658725]
    primitive_poses:
    - position: [-0.11836259624817039, 0.6003437750426507, 0.7783773733067427]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.26943478923497965, 0.29289504816280804, 0.036699264920658725]
    primitive_poses:
    - position: [-0.11836259624817039, 0.6003437750426507, 1.0659052728806058]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.26943478923497965, 0.036699264920658725, 0.2508286346532044]
    primitive_poses:
    - position: [-0.22553062657806666, 0.5301719636581993, 0.9221413230936742]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.26943478923497965, 0.036699264920658725, 0.2508286346532044]
    primitive_poses:
    - position: [-0.011194565918274092, 0.670515586427102, 0.9221413230936742]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
