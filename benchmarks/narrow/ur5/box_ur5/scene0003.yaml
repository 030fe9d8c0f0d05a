fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.19405509291036227, -2.304591572145463, -1.7887367795804119, 1.7900558276967482, -2.3042343196297215, -2.654592816735844]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.025384755025135652, 0.2884506210312843, 0.25228970932512684]
    primitive_poses:
    - position: [0.457262292146967, 0.5968555674277762, 1.111425158543005]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.26900714938706305, 0.2884506210312843, 0.025384755025135652]
    primitive_poses:
    - position: [0.4000912705144714, 0.4612158880144239, 0.9979726813930094]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.26900714938706305, 0.2884506210312843, 0.025384755025135652]
    primitive_poses:
    - position: [0.4000912705144714, 0.4612158880144239, 1.2248776356930007]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.26900714938706305, 0.025384755025135652, 0.20152019927485554]
    primitive_poses:
    - position: [0.27888491532982335, 0.5123033808795487, 1.111425158543005]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.26900714938706305, 0.025384755025135652, 0.20152019927485554]
    primitive_poses:
    - position: [0.5212976256991195, 0.4101283951492991, 1.111425158543005]
      orientation: [0.0, 0.0, 0.5529915130047159, 0.8331868857253787]
