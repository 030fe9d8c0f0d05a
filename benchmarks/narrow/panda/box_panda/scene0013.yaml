fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.4348292702851677, 1.7671019663435943, 1.0283969905032504, -2.278494882857485, 0.4992384410031882, 2.5912890617107838,
      -0.25490212800509776]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.02674980819446282, 0.32906697037766236, 0.3604045789767638]
    primitive_poses:
    - position: [-0.5330476465306121, 0.5130142330380838, 0.5402654508283313]
      orientation: [0.0, 0.0, 0.8876244403042906, 0.4605679678120209]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.20664474621685963, 0.32906697037766236, 0.02674980819446282]
    primitive_poses:
    - position: [-0.4658586880753916, 0.4175998820791343, 0.37343806543718083]
      orientation: [0.0, 0.0, 0.8876244403042906, 0.4605679678120209]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.20664474621685963, 0.32906697037766236, 0.02674980819446282]
    primitive_poses:
    - position: [-0.4658586880753916, 0.4175998820791343, 0.7070928362194818]
      orientation: [0.0, 0.0, 0.8876244403042906, 0.4605679678120209]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.20664474621685963, 0.02674980819446282, 0.30690496258783817]
    primitive_poses:
    - position: [-0.5894493857513358, 0.33056967993298786, 0.5402654508283313]
      orientation: [0.0, 0.0, 0.8876244403042906, 0.4605679678120209]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.20664474621685963, 0.02674980819446282, 0.30690496258783817]
    primitive_poses:
    - position: [-0.34226799039944744, 0.5046300842252807, 0.5402654508283313]
      orientation: [0.0, 0.0, 0.8876244403042906, 0.4605679678120209]
