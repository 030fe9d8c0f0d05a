fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.26577623440997356, -1.7935655548289602, -1.0221445388373807, -1.7539766081333592, -0.6624374992554551, 2.5488421393113225,
      -1.6282361832155288]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03115894167194072, 0.3211864636017613, 0.33351905905048485]
    primitive_poses:
    - position: [0.4356057222896712, 0.5948641535165076, 0.024469040209660897]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.20600585102933294, 0.3211864636017613, 0.03115894167194072]
    primitive_poses:
    - position: [0.3482956198276502, 0.5146224515634026, -0.12671101847961116]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.20600585102933294, 0.3211864636017613, 0.03115894167194072]
    primitive_poses:
    - position: [0.3482956198276502, 0.5146224515634026, 0.17564909889893296]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.20600585102933294, 0.03115894167194075, 0.2712011757066034]
    primitive_poses:
    - position: [0.25016848338458036, 0.6213934961526135, 0.024469040209660897]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.20600585102933294, 0.03115894167194075, 0.2712011757066034]
    primitive_poses:
    - position: [0.44642275627072014, 0.40785140697419164, 0.024469040209660897]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
