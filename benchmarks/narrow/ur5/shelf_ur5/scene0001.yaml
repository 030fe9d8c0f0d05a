fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.3696732855896872, 1.7311628121148446, -1.9017636880437663, -2.7957576529218833, 0.6982104741380407, -1.3505146098140768]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2746238861371126, 0.5863484084940629, 0.021304710714278946]
    primitive_poses:
    - position: [-0.5520338119489815, -0.25014871431288876, 1.159280215348249]
      orientation: [-0.0, -0.0, -0.9976826948582924, 0.06803852129709514]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02130471071427892, 0.5863484084940629, 0.21092106685405515]
    primitive_poses:
    - position: [-0.6775207243044279, -0.26734423659988604, 1.043167326564082]
      orientation: [-0.0, -0.0, -0.9976826948582924, 0.06803852129709514]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4209529328015734, 0.8790065018229846, 0.04611062604475444]
    primitive_poses:
    - position: [-0.47954668094838027, -0.2402157734727261, 0.9146514801146772]
      orientation: [-0.0, -0.0, -0.9976826948582924, 0.06803852129709514]
