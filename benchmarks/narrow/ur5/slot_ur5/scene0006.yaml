fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.9104412313451151, -2.3929278884822764, -1.997106982087291, -2.5314732620547633, 1.7827633112645274, -1.5060760475462296]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.040350326226003166, 0.7465639963767139, 1.2721819284406564]
    primitive_poses:
    - position: [0.6637310328878172, -0.49799190115940006, 0.7474351042547602]
      orientation: [0.0, 0.0, -0.6344376259401496, 0.7729740608787767]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.040350326226003166, 0.7465639963767139, 1.2721819284406564]
    primitive_poses:
    - position: [-0.2907561269260137, -0.6877373655898993, 0.7474351042547602]
      orientation: [0.0, 0.0, -0.6344376259401496, 0.7729740608787767]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.040350326226003166, 0.22660047046402507, 0.4840590399506467]
    primitive_poses:
    - position: [0.18648745298090175, -0.5928646333746497, 1.141496548499765]
      orientation: [0.0, 0.0, -0.6344376259401496, 0.7729740608787767]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.040350326226003166, 0.22660047046402507, 0.4840590399506467]
    primitive_poses:
    - position: [0.18648745298090175, -0.5928646333746497, 0.3533736600097554]
      orientation: [0.0, 0.0, -0.6344376259401496, 0.7729740608787767]
