fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.30024456936471905, -1.3150633400495726, -1.2959524984124338, -1.9433487212463905, -2.1375551425704646, 2.8053661579541314,
      1.8348602729594037]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.018490890224503176, 0.3214234416660653, 0.3185874729066789]
    primitive_poses:
    - position: [-0.39104145219338343, 0.5534612608464694, 0.4267195279968329]
      orientation: [0.0, 0.0, 0.8639823276958868, 0.5035221320152644]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2621872290508478, 0.3214234416660653, 0.018490890224503176]
    primitive_poses:
    - position: [-0.32186398969268115, 0.4313566731277807, 0.276671236655745]
      orientation: [0.0, 0.0, 0.8639823276958868, 0.5035221320152644]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2621872290508478, 0.3214234416660653, 0.018490890224503176]
    primitive_poses:
    - position: [-0.32186398969268115, 0.4313566731277807, 0.5767678193379208]
      orientation: [0.0, 0.0, 0.8639823276958868, 0.5035221320152644]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2621872290508478, 0.018490890224503176, 0.28160569245767253]
    primitive_poses:
    - position: [-0.4536500170319018, 0.3566942617089826, 0.4267195279968329]
      orientation: [0.0, 0.0, 0.8639823276958868, 0.5035221320152644]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2621872290508478, 0.018490890224503176, 0.28160569245767253]
    primitive_poses:
    - position: [-0.19007796235346056, 0.5060190845465787, 0.4267195279968329]
      orientation: [0.0, 0.0, 0.8639823276958868, 0.5035221320152644]
