fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.9212339167613548, -1.3202338649599583, 0.2903701124961517, -1.9187707917760146, 2.929667798237329, 0.5662241645831901,
      1.8910090518068736]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.6373066246290265, 1.4033041203764527]
    primitive_poses:
    - position: [0.3714299288515095, -0.5487804746865599, 0.25681641620505774]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.6373066246290265, 1.4033041203764527]
    primitive_poses:
    - position: [-0.5264358094972302, -0.4263614676324339, 0.25681641620505774]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.2688662603044423, 0.4204331318398914]
    primitive_poses:
    - position: [-0.07750294032286038, -0.4875709711594969, 0.7482519104733384]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03107482521410237, 0.2688662603044423, 0.4204331318398914]
    primitive_poses:
    - position: [-0.07750294032286038, -0.4875709711594969, -0.2346190780632229]
      orientation: [-0.0, -0.0, -0.7533573314824947, 0.6576113830383218]
