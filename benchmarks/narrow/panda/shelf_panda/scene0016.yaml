fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.3549273651989066, 1.096918220953709, 2.9671, -1.97085474812813, -0.4650582867677918, 1.3336438832461681,
      2.285532246792431]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.24831069510814144, 0.5787867847691696, 0.033075911724773144]
    primitive_poses:
    - position: [-0.4413016925313907, -0.37948722926575074, 0.3870650903355805]
      orientation: [-0.0, -0.0, -0.9719236614176462, 0.2352964011125474]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.033075911724773144, 0.5787867847691696, 0.3136240726887815]
    primitive_poses:
    - position: [-0.5370027403618243, -0.42870930194334556, 0.21371509812880318]
      orientation: [-0.0, -0.0, -0.9719236614176462, 0.2352964011125474]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.34824273041572834, 0.7786508553843434, 0.02446858016087719]
    primitive_poses:
    - position: [-0.39686835169107854, -0.3566337581519823, 0.04466877170397382]
      orientation: [-0.0, -0.0, -0.9719236614176462, 0.2352964011125474]
