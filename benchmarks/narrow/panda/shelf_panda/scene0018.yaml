fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.38848392628294043, -1.5938958109515247, -0.7737505397380817, -2.3558818049036074, -0.2392278153608702, 1.5412237360902534,
      -0.1551637305316663]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.24625203500569331, 0.7026924294396262, 0.034217017954184914]
    primitive_poses:
    - position: [0.1884696435478397, -0.7143930898089798, 0.3136327754816446]
      orientation: [0.0, 0.0, -0.5726020979933293, 0.8198334205029932]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.034217017954184914, 0.7026924294396262, 0.3080542646881752]
    primitive_poses:
    - position: [0.22496656044538121, -0.813930455511425, 0.14249713416046456]
      orientation: [0.0, 0.0, -0.5726020979933293, 0.8198334205029932]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.40579755607023393, 1.0217834715687073, 0.03472865353097021]
    primitive_poses:
    - position: [0.16100757758987125, -0.6394963057908449, -0.028894324949108152]
      orientation: [0.0, 0.0, -0.5726020979933293, 0.8198334205029932]
