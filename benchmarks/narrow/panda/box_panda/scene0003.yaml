fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.09690782477704132, -1.0781356013447463, -1.6028748907457764, -1.8654718033875004, 2.116354967839957, 0.5556893749492239,
      1.7861725525977172]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.025384755025135652, 0.35166467341196345, 0.31550376170580596]
    primitive_poses:
    - position: [0.43848514823920215, 0.5528273203565228, 0.4407510013998445]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2216185162481072, 0.35166467341196345, 0.025384755025135652]
    primitive_poses:
    - position: [0.39051701748011935, 0.43902172982424564, 0.29569149805950934]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2216185162481072, 0.35166467341196345, 0.025384755025135652]
    primitive_poses:
    - position: [0.39051701748011935, 0.43902172982424564, 0.5858105047401797]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2216185162481072, 0.025384755025135652, 0.26473425165553466]
    primitive_poses:
    - position: [0.2401850862493017, 0.5023854160967587, 0.4407510013998445]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2216185162481072, 0.025384755025135652, 0.26473425165553466]
    primitive_poses:
    - position: [0.5408489487109369, 0.3756580435517325, 0.4407510013998445]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
