fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.8233006429415971, -0.36932158203844645, 2.380115642256471, -2.3238588665903235, -1.0233001075263326, 1.3490051316836809,
      -2.614689468998793]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.19141541646754123, 0.7140597370271166, 0.014169297260141822]
    primitive_poses:
    - position: [0.34921268623589957, -0.6045687084456589, 0.6810391841815557]
      orientation: [0.0, 0.0, -0.5299908364170356, 0.8480033686925842]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.014169297260141822, 0.7140597370271166, 0.3190437672688051]
    primitive_poses:
    - position: [0.3880490326014468, -0.6842291433835637, 0.5144326519170823]
      orientation: [0.0, 0.0, -0.5299908364170356, 0.8480033686925842]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3958654525706696, 1.1229598092333732, 0.033007579457422775]
    primitive_poses:
    - position: [0.30441569743831215, -0.5126819079228883, 0.3384069785539684]
      orientation: [0.0, 0.0, -0.5299908364170356, 0.8480033686925842]
