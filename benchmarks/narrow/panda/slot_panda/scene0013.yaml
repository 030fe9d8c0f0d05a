fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.447173228573297, 1.4615616198018007, -1.8210915353427106, -2.2164071845813025, -2.121242629835635, 0.6163306554351177,
      -2.062025113983079]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.4754405750563683, 1.0325917380225993]
    primitive_poses:
    - position: [-0.22445667893760013, -0.7794069680889814, 0.0691835379120268]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.4754405750563683, 1.0325917380225993]
    primitive_poses:
    - position: [-0.4914656617088736, 0.274343555005509, 0.0691835379120268]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.6116123039713552, 0.37486357312823415]
    primitive_poses:
    - position: [-0.3579611703232369, -0.2525317065417361, 0.3980476203592094]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.6116123039713552, 0.37486357312823415]
    primitive_poses:
    - position: [-0.3579611703232369, -0.2525317065417361, -0.25968054453515577]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
