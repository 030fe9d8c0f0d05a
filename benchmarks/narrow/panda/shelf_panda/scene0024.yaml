fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.27032777890191667, -1.3685474742494423, -2.699734410574821, -2.418698877573964, 1.2857722206277553, 1.719004884729092,
      -1.069712018834295]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.23690084078984963, 0.48551921456325114, 0.03168852591084276]
    primitive_poses:
    - position: [0.13244188056990727, -0.458049439075909, 0.7019150005095994]
      orientation: [0.0, 0.0, -0.4338712642521414, 0.9009748753745846]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03168852591084276, 0.48551921456325114, 0.2942623128733832]
    primitive_poses:
    - position: [0.19641799479069555, -0.5382683916601257, 0.5389395811174864]
      orientation: [0.0, 0.0, -0.4338712642521414, 0.9009748753745846]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4165531219414717, 0.8448237768664952, 0.02764924099183627]
    primitive_poses:
    - position: [0.07643425322182204, -0.3878220853625347, 0.37798380418487665]
      orientation: [0.0, 0.0, -0.4338712642521414, 0.9009748753745846]
