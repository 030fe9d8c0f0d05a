fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.8306632456068506, -1.8324258872282222, 1.0136610394350114, -2.527238077799251, -0.4018349739249028, 2.0124723589102183,
      -1.7731188540205984]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.26332253768046254, 0.5599301761493655, 0.02100611869942881]
    primitive_poses:
    - position: [0.5828238984242944, 0.09272738636517135, 0.2646910398065905]
      orientation: [0.0, 0.0, 0.05034805507009108, 0.9987317324240075]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02100611869942881, 0.5599301761493655, 0.2659856265824601]
    primitive_poses:
    - position: [0.7033678535667633, 0.10491207370454927, 0.12119516716564602]
      orientation: [0.0, 0.0, 0.05034805507009108, 0.9987317324240075]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.41476101455507575, 0.8628071298985919, 0.0481308334578148]
    primitive_poses:
    - position: [0.5074885454177529, 0.08511242366628297, -0.03586306285449145]
      orientation: [0.0, 0.0, 0.05034805507009108, 0.9987317324240075]
