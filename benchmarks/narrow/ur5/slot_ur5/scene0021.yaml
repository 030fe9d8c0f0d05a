fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.3933580868750495, 0.25939225623371537, 2.1962138326737435, 2.591899536651769, 1.4548932033719242, 0.27148714253012907]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05225879568526323, 0.4664623541453211, 1.5085666532227724]
    primitive_poses:
    - position: [-0.20733910062680544, -0.5112910353776899, 0.7010553612391311]
      orientation: [-0.0, -0.0, -0.877457303990045, 0.4796547504971904]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05225879568526323, 0.4664623541453211, 1.5085666532227724]
    primitive_poses:
    - position: [-0.8159052820423716, -0.12098402657467341, 0.7010553612391311]
      orientation: [-0.0, -0.0, -0.877457303990045, 0.4796547504971904]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05225879568526323, 0.256512305357681, 0.5813931824429937]
    primitive_poses:
    - position: [-0.5116221913345885, -0.3161375309761817, 1.1646420966290205]
      orientation: [-0.0, -0.0, -0.877457303990045, 0.4796547504971904]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05225879568526323, 0.256512305357681, 0.5813931824429937]
    primitive_poses:
    - position: [-0.5116221913345885, -0.3161375309761817, 0.23746862584924178]
      orientation: [-0.0, -0.0, -0.877457303990045, 0.4796547504971904]
