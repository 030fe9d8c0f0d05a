fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.3826814249072263, 1.4165060869688524, -1.0599017886774045, -2.447641649068705, 2.1326312339497817, 0.803966648262466,
      -2.5343734123831827]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03155993571741139, 0.3114962275389434, 0.33630085779938895]
    primitive_poses:
    - position: [0.8406637214012296, -0.3040351763846031, 0.4145871568647929]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.21707159036338733, 0.3114962275389434, 0.03155993571741139]
    primitive_poses:
    - position: [0.7239254132606655, -0.2612967118263687, 0.26221669582380414]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.21707159036338733, 0.3114962275389434, 0.03155993571741139]
    primitive_poses:
    - position: [0.7239254132606655, -0.2612967118263687, 0.5669576179057817]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.21707159036338733, 0.03155993571741139, 0.27318098636456617]
    primitive_poses:
    - position: [0.7720450040268425, -0.1298600850658149, 0.4145871568647929]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.21707159036338733, 0.03155993571741139, 0.27318098636456617]
    primitive_poses:
    - position: [0.6758058224944886, -0.3927333385869226, 0.4145871568647929]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
