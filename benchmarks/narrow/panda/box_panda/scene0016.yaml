fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.25768417521996634, 1.7505930525296287, 1.1977127438753112, -2.5252759300465812, 0.7372949251579378, 1.686775172626644,
      0.24866347481296758]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.02411183460237082, 0.3192555122821641, 0.32179228322074627]
    primitive_poses:
    - position: [0.34767627057197326, -0.8214016405865076, 0.4691098021982769]
      orientation: [0.0, 0.0, -0.5397875584836628, 0.8418012780379027]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.20734340424291509, 0.3192555122821641, 0.02411183460237082]
    primitive_poses:
    - position: [0.2993879048844573, -0.7162298019772068, 0.32026957788908916]
      orientation: [0.0, 0.0, -0.5397875584836628, 0.8418012780379027]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.20734340424291509, 0.3192555122821641, 0.02411183460237082]
    primitive_poses:
    - position: [0.2993879048844573, -0.7162298019772068, 0.6179500265074647]
      orientation: [0.0, 0.0, -0.5397875584836628, 0.8418012780379027]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.20734340424291509, 0.02411183460237082, 0.27356861401600463]
    primitive_poses:
    - position: [0.4334993788366354, -0.654654156036927, 0.4691098021982769]
      orientation: [0.0, 0.0, -0.5397875584836628, 0.8418012780379027]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.20734340424291509, 0.02411183460237082, 0.27356861401600463]
    primitive_poses:
    - position: [0.16527643093227923, -0.7778054479174864, 0.4691098021982769]
      orientation: [0.0, 0.0, -0.5397875584836628, 0.8418012780379027]
