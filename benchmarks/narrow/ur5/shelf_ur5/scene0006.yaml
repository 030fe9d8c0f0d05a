fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.684537458510092, -2.151811729076843, -1.7267571438097022, -0.14639607768120172, -2.125071480038935, 0.7652379622898365]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2537050271706818, 0.636611400157022, 0.010766586663570998]
    primitive_poses:
    - position: [-0.2665884349245019, -0.41946468934800685, 1.2954312850833178]
      orientation: [-0.0, -0.0, -0.9176945122987009, 0.39728677563801407]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01076658666357097, 0.636611400157022, 0.26125094815252614]
    primitive_poses:
    - position: [-0.34971303348078797, -0.5080371036984299, 1.1594225176752693]
      orientation: [-0.0, -0.0, -0.9176945122987009, 0.39728677563801407]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.30783247574647943, 0.7448662973086173, 0.04240836948693977]
    primitive_poses:
    - position: [-0.24806801294291966, -0.39973047687434754, 1.0075928588555363]
      orientation: [-0.0, -0.0, -0.9176945122987009, 0.39728677563801407]
