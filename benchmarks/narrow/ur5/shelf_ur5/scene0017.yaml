fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.5618463378661978, -0.3558978339982416, 1.5869160557041857, 3.107607857653944, -1.4927552983352854, -0.9534934595007901]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2662289001768883, 0.5842593928623935, 0.016674205812646295]
    primitive_poses:
    - position: [-0.3454552348203668, -0.519417653709662, 1.3512445567291473]
      orientation: [-0.0, -0.0, -0.9254623513052461, 0.37883959180181415]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01667420581264628, 0.5842593928623935, 0.24621194623542034]
    primitive_poses:
    - position: [-0.434416632937179, -0.6069119736104965, 1.219801480705114]
      orientation: [-0.0, -0.0, -0.9254623513052461, 0.37883959180181415]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4355789918823346, 0.9229595762732863, 0.03891030722447179]
    primitive_poses:
    - position: [-0.28508521866936787, -0.4600432102167844, 1.077240353975168]
      orientation: [-0.0, -0.0, -0.9254623513052461, 0.37883959180181415]
