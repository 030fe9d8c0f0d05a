fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.784927636364188, -1.3382862619438083, -0.14588878055407317, -1.7250213561159708, 0.39173669712181225, 0.9268131628586488,
      -1.2008925391452374]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.554652727223101, 1.2807634471280371]
    primitive_poses:
    - position: [0.37223678876296123, -0.561725554227926, 0.3363911717850155]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.554652727223101, 1.2807634471280371]
    primitive_poses:
    - position: [-0.4472679167414635, -0.3290033096343743, 0.3363911717850155]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.2972554870069034, 0.4111991702512469]
    primitive_poses:
    - position: [-0.03751556398925111, -0.44536443193115016, 0.7711733102234106]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.2972554870069034, 0.4111991702512469]
    primitive_poses:
    - position: [-0.03751556398925111, -0.44536443193115016, -0.0983909666533796]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
