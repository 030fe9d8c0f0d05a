fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.0924223147056438, 1.2217097262162513, 2.142549703827465, -0.36291144925600344, -0.9818883671734123, -1.1859114012391059]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.031913175993944054, 0.3046965637844372, 0.2557149845493472]
    primitive_poses:
    - position: [0.49683191264293525, -0.38056579656618994, 0.8265727930086244]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2385995675575348, 0.3046965637844372, 0.03191317599394404]
    primitive_poses:
    - position: [0.4178841953839486, -0.27074073546658417, 0.7146718887309228]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2385995675575348, 0.3046965637844372, 0.03191317599394404]
    primitive_poses:
    - position: [0.4178841953839486, -0.27074073546658417, 0.938473697286326]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2385995675575348, 0.03191317599394404, 0.19188863256145913]
    primitive_poses:
    - position: [0.5286311119163568, -0.19113034266402065, 0.8265727930086244]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2385995675575348, 0.03191317599394404, 0.19188863256145913]
    primitive_poses:
    - position: [0.3071372788515404, -0.3503511282691477, 0.8265727930086244]
      orientation: [0.0, 0.0, -0.4562403697281194, 0.8898565755391983]
