fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.327555017950691, 3.103343440238851, 1.634958622349858, -0.6360941060057762, -0.8862546877509743, 2.1093866871979765]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.010907764599344727, 0.20698790550403715, 0.2793033226397799]
    primitive_poses:
    - position: [0.4163070796750704, 0.5605960929751171, 0.742751157486098]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.25756876124907185, 0.20698790550403715, 0.0109077645993447]
    primitive_poses:
    - position: [0.32322837620460376, 0.4638682986594924, 0.6085533784658803]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.25756876124907185, 0.20698790550403715, 0.0109077645993447]
    primitive_poses:
    - position: [0.32322837620460376, 0.4638682986594924, 0.8769489365063157]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.25756876124907185, 0.010907764599344713, 0.2574877934410905]
    primitive_poses:
    - position: [0.25258384041559273, 0.5318477439165417, 0.742751157486098]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.25756876124907185, 0.010907764599344713, 0.2574877934410905]
    primitive_poses:
    - position: [0.39387291199361474, 0.3958888534024432, 0.742751157486098]
      orientation: [0.0, 0.0, 0.3915454658964161, 0.9201587624621951]
