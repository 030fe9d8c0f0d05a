fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.240835231549137, -0.4649436779641591, -1.8690219349317247, -2.7946507061166828, -1.756967491430187, 1.8012231932089053,
      -2.881361336492247]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.02190512389070045, 0.3783679768145467, 1.0603348669855377]
    primitive_poses:
    - position: [-0.5221925652637116, 0.36123340201779397, 0.476429709656887]
      orientation: [0.0, 0.0, 0.758489910126183, 0.6516847828795566]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.02190512389070045, 0.3783679768145467, 1.0603348669855377]
    primitive_poses:
    - position: [0.3880682890609429, 0.4999132959876482, 0.476429709656887]
      orientation: [0.0, 0.0, 0.758489910126183, 0.6516847828795566]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.02190512389070045, 0.5423963447723292, 0.38271404616776417]
    primitive_poses:
    - position: [-0.0670621381013844, 0.4305733490027211, 0.8152401200657737]
      orientation: [0.0, 0.0, 0.758489910126183, 0.6516847828795566]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.02190512389070045, 0.5423963447723292, 0.38271404616776417]
    primitive_poses:
    - position: [-0.0670621381013844, 0.4305733490027211, 0.13761929924800026]
      orientation: [0.0, 0.0, 0.758489910126183, 0.6516847828795566]
