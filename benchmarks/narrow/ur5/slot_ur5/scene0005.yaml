fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.5266119942310336, -2.590035747349819, -2.6137098456570316, 0.028006008687417455, 2.4778341534253525, -2.778894894994305]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.6697384352229392, 1.404803878999467]
    primitive_poses:
    - position: [0.3560993160521789, -0.5472058487943365, 0.9272939962298226]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.6697384352229392, 1.404803878999467]
    primitive_poses:
    - position: [-0.5112663701437823, -0.42894535446674464, 0.9272939962298226]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.20565220792376315, 0.4978843770196008]
    primitive_poses:
    - position: [-0.07758352704580167, -0.4880756016305406, 1.3807537472197557]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.20565220792376315, 0.4978843770196008]
    primitive_poses:
    - position: [-0.07758352704580167, -0.4880756016305406, 0.4738342452398895]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
