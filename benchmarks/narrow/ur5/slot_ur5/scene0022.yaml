fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.24939745920779582, -1.1153272687667104, -1.9579152170246932, -2.3770691933272494, 1.9419932215190663, 1.1440687204145124]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03906559439752573, 0.541800424326179, 0.9724490444101643]
    primitive_poses:
    - position: [0.7290098351557356, 0.19882068208388506, 1.1250456604538628]
      orientation: [0.0, 0.0, -0.1606061816633219, 0.9870185684228682]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03906559439752573, 0.541800424326179, 0.9724490444101643]
    primitive_poses:
    - position: [0.4791277758894034, -0.5486845286987914, 1.1250456604538628]
      orientation: [0.0, 0.0, -0.1606061816633219, 0.9870185684228682]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03906559439752573, 0.24636522050391388, 0.311805638517179]
    primitive_poses:
    - position: [0.6040688055225695, -0.17493192330745316, 1.4553673634003554]
      orientation: [0.0, 0.0, -0.1606061816633219, 0.9870185684228682]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03906559439752573, 0.24636522050391388, 0.311805638517179]
    primitive_poses:
    - position: [0.6040688055225695, -0.17493192330745316, 0.7947239575073701]
      orientation: [0.0, 0.0, -0.1606061816633219, 0.9870185684228682]
