fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.5123791581637396, 0.05777443388074123, 0.33175529886951977, -2.8839807407640867, -1.8406650819764345, 2.7342269911064845,
      2.753049501217016]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2818126371721506, 0.5153970030102691, 0.03606589802652169]
    primitive_poses:
    - position: [0.7530169116771858, 0.03797718841919234, 0.7033457213594818]
      orientation: [0.0, 0.0, -0.1287444681323903, 0.9916778014684547]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03606589802652166, 0.5153970030102691, 0.3263452267065043]
    primitive_poses:
    - position: [0.8718169951172561, 0.006601957347377535, 0.5221401589929688]
      orientation: [0.0, 0.0, -0.1287444681323903, 0.9916778014684547]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4723216001205552, 0.8964149289070783, 0.03074273566252811]
    primitive_poses:
    - position: [0.6609201425683197, 0.06230004517220053, 0.34359617780845264]
      orientation: [0.0, 0.0, -0.1287444681323903, 0.9916778014684547]
