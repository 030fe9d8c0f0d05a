fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.45439546613741, 1.0868146333437303, -2.1865867707407465, -2.733840614282289, 0.08445098928540878, 2.4834002318281194,
      0.668952763354803]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04475066645030942, 0.4561553498162003, 1.0318131837788427]
    primitive_poses:
    - position: [-0.503677772777153, -0.004262601070523564, 0.498277038956525]
      orientation: [0.0, 0.0, 0.9942418348661983, 0.10715957167652027]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04475066645030942, 0.4561553498162003, 1.0318131837788427]
    primitive_poses:
    - position: [-0.35263784456468183, 0.6882828728950359, 0.498277038956525]
      orientation: [0.0, 0.0, 0.9942418348661983, 0.10715957167652027]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04475066645030942, 0.25266923597679386, 0.3168943602146416]
    primitive_poses:
    - position: [-0.4281578086709174, 0.34201013591225615, 0.8557364507386255]
      orientation: [0.0, 0.0, 0.9942418348661983, 0.10715957167652027]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04475066645030942, 0.25266923597679386, 0.3168943602146416]
    primitive_poses:
    - position: [-0.4281578086709174, 0.34201013591225615, 0.14081762717442448]
      orientation: [0.0, 0.0, 0.9942418348661983, 0.10715957167652027]
