fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.7715321629070397, 0.6433592975091903, 1.8826279951811367, -1.4480455487054102, 0.37295345940922014, 1.6324644153050696,
      -2.8358480014955743]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.018701572605474004, 0.31882492981309607, 0.30607448691083494]
    primitive_poses:
    - position: [-0.6303319114206891, 0.03218650772966625, 0.4623301733932893]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.23678770501986435, 0.31882492981309607, 0.018701572605474004]
    primitive_poses:
    - position: [-0.5073983762758074, 0.06691457537186925, 0.31864371624060883]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.23678770501986435, 0.31882492981309607, 0.018701572605474004]
    primitive_poses:
    - position: [-0.5073983762758074, 0.06691457537186925, 0.6060166305459698]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.23678770501986435, 0.018701572605474004, 0.26867134169988693]
    primitive_poses:
    - position: [-0.46660330124570887, -0.07749549781792632, 0.4623301733932893]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.23678770501986435, 0.018701572605474004, 0.26867134169988693]
    primitive_poses:
    - position: [-0.5481934513059059, 0.2113246485616648, 0.4623301733932893]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
