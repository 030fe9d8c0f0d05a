fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.29305751965508386, -2.46631894269668, -1.927225107373604, -1.4194994709712692, -1.8783592585427844, -0.16056188448779848]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04767766749671842, 0.4783320088885086, 1.4970682679820158]
    primitive_poses:
    - position: [-0.47949923134437417, 0.4640898342600441, 0.9199846157360327]
      orientation: [0.0, 0.0, 0.7073096994962245, 0.7069038046287207]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04767766749671842, 0.4783320088885086, 1.4970682679820158]
    primitive_poses:
    - position: [0.25476535934328004, 0.46451131836047355, 0.9199846157360327]
      orientation: [0.0, 0.0, 0.7073096994962245, 0.7069038046287207]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04767766749671842, 0.25593270276972935, 0.553964358249545]
    primitive_poses:
    - position: [-0.11236693600054706, 0.46430057631025884, 1.391536570602268]
      orientation: [0.0, 0.0, 0.7073096994962245, 0.7069038046287207]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04767766749671842, 0.25593270276972935, 0.553964358249545]
    primitive_poses:
    - position: [-0.11236693600054706, 0.46430057631025884, 0.4484326608697974]
      orientation: [0.0, 0.0, 0.7073096994962245, 0.7069038046287207]
