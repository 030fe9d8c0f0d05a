fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.2146559290600439, -1.7602267171058354, -1.553859039624315, -2.4416012388850206, 1.8150471722118637, 2.1151674898650965,
      -2.6085138648340886]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.28073072946948313, 0.7182196678634292, 0.02995493107345934]
    primitive_poses:
    - position: [0.65902581509808, 0.17272374217598854, 0.4124975628619315]
      orientation: [0.0, 0.0, 0.15715839143539242, 0.9875734099303403]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.029954931073459368, 0.7182196678634292, 0.3001539841048657]
    primitive_poses:
    - position: [0.7782198630380612, 0.21164551244626592, 0.24744310527276897]
      orientation: [0.0, 0.0, 0.15715839143539242, 0.9875734099303403]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.33785845774513257, 0.832475124414728, 0.04128367007452155]
    primitive_poses:
    - position: [0.6318729350101985, 0.16385720748552252, 0.07672427818307534]
      orientation: [0.0, 0.0, 0.15715839143539242, 0.9875734099303403]
