fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.34914887159741864, -2.4464459209292113, -0.9276972305904134, 1.3926709990520472, -1.1709803515035324, -2.224144364930796]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2969646624148143, 0.8015229212396238, 0.037976859393989426]
    primitive_poses:
    - position: [-0.15976191176353516, 0.6886907839132383, 0.8138057067970971]
      orientation: [0.0, 0.0, 0.8572474617692726, 0.5149046409677615]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.037976859393989426, 0.8015229212396238, 0.19745169052036482]
    primitive_poses:
    - position: [-0.22059120859372922, 0.8030081805575485, 0.69609143183992]
      orientation: [0.0, 0.0, 0.8572474617692726, 0.5149046409677615]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4488461886308103, 1.1052859736716159, 0.03831570156826236]
    primitive_poses:
    - position: [-0.12408901005367029, 0.6216501724525468, 0.5782077357956064]
      orientation: [0.0, 0.0, 0.8572474617692726, 0.5149046409677615]
