fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.394287196054457, 1.427495592430673, -1.7625161752252023, -2.058657845823166, -0.44012465760554803, 1.245353052422442,
      -2.1500300976817175]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.058638019651466464, 0.44379558376630535, 1.2238320673127887]
    primitive_poses:
    - position: [0.5469785895002697, 0.1587048859531104, 0.021347590920799964]
      orientation: [0.0, 0.0, -0.1282323859632056, 0.9917441480493764]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.058638019651466464, 0.44379558376630535, 1.2238320673127887]
    primitive_poses:
    - position: [0.3021495689478794, -0.7722158642139907, 0.021347590920799964]
      orientation: [0.0, 0.0, -0.1282323859632056, 0.9917441480493764]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.058638019651466464, 0.5187815260780546, 0.4647482871576631]
    primitive_poses:
    - position: [0.4245640792240746, -0.30675548913044015, 0.40088948099836275]
      orientation: [0.0, 0.0, -0.1282323859632056, 0.9917441480493764]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.058638019651466464, 0.5187815260780546, 0.4647482871576631]
    primitive_poses:
    - position: [0.4245640792240746, -0.30675548913044015, -0.3581942991567628]
      orientation: [0.0, 0.0, -0.1282323859632056, 0.9917441480493764]
