fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.2207615138545587, 1.0838791659805893, 0.8249883666259872, -2.5714905087365563, -1.578318185165653, 0.41604329110326793,
      0.36583972378281415]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03043319671173686, 0.38025564082159263, 0.3351891337009562]
    primitive_poses:
    - position: [0.08665133037375307, -0.6330871999351604, 0.5575759083982451]
      orientation: [0.0, 0.0, -0.5227165773513541, 0.8525065276947067]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.1725362660387888, 0.38025564082159263, 0.03043319671173686]
    primitive_poses:
    - position: [0.04062447713409811, -0.5426400911744901, 0.40519793990363545]
      orientation: [0.0, 0.0, -0.5227165773513541, 0.8525065276947067]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.1725362660387888, 0.38025564082159263, 0.03043319671173686]
    primitive_poses:
    - position: [0.04062447713409811, -0.5426400911744901, 0.7099538768928548]
      orientation: [0.0, 0.0, -0.5227165773513541, 0.8525065276947067]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.1725362660387888, 0.03043319671173686, 0.2743227402774825]
    primitive_poses:
    - position: [0.19651210781782114, -0.46331177214172936, 0.5575759083982451]
      orientation: [0.0, 0.0, -0.5227165773513541, 0.8525065276947067]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.1725362660387888, 0.03043319671173686, 0.2743227402774825]
    primitive_poses:
    - position: [-0.11526315354962491, -0.6219684102072507, 0.5575759083982451]
      orientation: [0.0, 0.0, -0.5227165773513541, 0.8525065276947067]
