fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.3963586700805781, -1.8326, -2.3862981826446164, -1.8768867562762923, -0.04396596776562115, 0.17997909101090892,
      1.4307217741351426]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.0512332267897311, 0.3782678922007169, 1.359636220129594]
    primitive_poses:
    - position: [0.4781608665793081, -0.33761091366545704, 0.11099266374932384]
      orientation: [0.0, 0.0, -0.43786850856795084, 0.8990390254068388]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.0512332267897311, 0.3782678922007169, 1.359636220129594]
    primitive_poses:
    - position: [-0.27200295765685145, -0.9250553171770609, 0.11099266374932384]
      orientation: [0.0, 0.0, -0.43786850856795084, 0.8990390254068388]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.0512332267897311, 0.574536752209523, 0.5187821155592358]
    primitive_poses:
    - position: [0.10307895446122833, -0.631333115421259, 0.5314197160345029]
      orientation: [0.0, 0.0, -0.43786850856795084, 0.8990390254068388]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.0512332267897311, 0.574536752209523, 0.5187821155592358]
    primitive_poses:
    - position: [0.10307895446122833, -0.631333115421259, -0.30943438853585525]
      orientation: [0.0, 0.0, -0.43786850856795084, 0.8990390254068388]
