fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.930613521786093, 0.6320693126080315, -1.647874583872172, -2.3002272484136133, 1.8109950232313066, 3.5226610424951814,
      -0.9434872305660188]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.7135214369903492, 1.2311202371198235]
    primitive_poses:
    - position: [-0.5721479720207883, -0.11196035672483651, 0.10732424938848725]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.7135214369903492, 1.2311202371198235]
    primitive_poses:
    - position: [-0.3211111098687546, 0.8348514691991684, 0.10732424938848725]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.2660050505885662, 0.3258331683058931]
    primitive_poses:
    - position: [-0.4466295409447714, 0.36144555623716595, 0.5599677837954525]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.2660050505885662, 0.3258331683058931]
    primitive_poses:
    - position: [-0.4466295409447714, 0.36144555623716595, -0.345319285018478]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
