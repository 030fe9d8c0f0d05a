fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.540181978648703, 2.0383025815473386, -2.201445185153472, -1.9277095862125329, 0.980562422487703, 1.8075857310925123]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.022285020991232467, 0.4069520295294632, 1.3785395465219483]
    primitive_poses:
    - position: [-0.3315305613074282, 0.4423229745762828, 1.010319104854193]
      orientation: [0.0, 0.0, 0.6990457757963097, 0.7150769212758412]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.022285020991232467, 0.4069520295294632, 1.3785395465219483]
    primitive_poses:
    - position: [0.45543950085328266, 0.4244777718333077, 1.010319104854193]
      orientation: [0.0, 0.0, 0.6990457757963097, 0.7150769212758412]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.022285020991232467, 0.3802203340594594, 0.5917950980282769]
    primitive_poses:
    - position: [0.06195446977292725, 0.43340037320479524, 1.403691329101029]
      orientation: [0.0, 0.0, 0.6990457757963097, 0.7150769212758412]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.022285020991232467, 0.3802203340594594, 0.5917950980282769]
    primitive_poses:
    - position: [0.06195446977292725, 0.43340037320479524, 0.6169468806073574]
      orientation: [0.0, 0.0, 0.6990457757963097, 0.7150769212758412]
