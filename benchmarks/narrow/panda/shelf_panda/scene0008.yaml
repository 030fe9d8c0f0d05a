fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.2175045732201872, 1.7747500532852916, -1.159970158075573, -3.095950187364765, 0.3375278715318772, 2.748126714490336,
      2.9314181442424405]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2234921497995985, 0.8496436671004014, 0.01109880472858718]
    primitive_poses:
    - position: [-0.5384020745841244, 0.28827674674731113, 0.5893878522647455]
      orientation: [0.0, 0.0, 0.9063225633124672, 0.42258657246855214]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01109880472858718, 0.8496436671004014, 0.2950637467639905]
    primitive_poses:
    - position: [-0.6066696686075259, 0.3696233438726332, 0.4363065765184567]
      orientation: [0.0, 0.0, 0.9063225633124672, 0.42258657246855214]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3485145248667104, 1.0996884172346253, 0.022882949356343024]
    primitive_poses:
    - position: [-0.4982173091807194, 0.2403932089046589, 0.27733322845828995]
      orientation: [0.0, 0.0, 0.9063225633124672, 0.42258657246855214]
