fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.1879237589378155, 1.346004145325784, 0.06317325805091505, -1.3688162952869705, -0.9372930473077169, 0.2546155748831054,
      0.6429606718753538]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04133014858521848, 0.48616824614799986, 1.5312982062824787]
    primitive_poses:
    - position: [0.6311279372798462, -0.3811340555768881, 0.1824552143718486]
      orientation: [0.0, 0.0, -0.6322394277052544, 0.7747730674558406]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04133014858521848, 0.48616824614799986, 1.5312982062824787]
    primitive_poses:
    - position: [-0.3144882042113806, -0.5747067609215092, 0.1824552143718486]
      orientation: [0.0, 0.0, -0.6322394277052544, 0.7747730674558406]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04133014858521848, 0.4790572608208076, 0.637397690011999]
    primitive_poses:
    - position: [0.15831986653423283, -0.4779204082491987, 0.6294054725070884]
      orientation: [0.0, 0.0, -0.6322394277052544, 0.7747730674558406]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04133014858521848, 0.4790572608208076, 0.637397690011999]
    primitive_poses:
    - position: [0.15831986653423283, -0.4779204082491987, -0.2644950437633913]
      orientation: [0.0, 0.0, -0.6322394277052544, 0.7747730674558406]
