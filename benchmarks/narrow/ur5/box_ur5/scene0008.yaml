fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.4715299878853454, -1.4316252453751297, -2.448542812128844, 0.27946463493223594, 2.468913676740954, 0.7604285071788005]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.020039844031169707, 0.28278568369040824, 0.2727744978073525]
    primitive_poses:
    - position: [-0.622305912097435, -0.5340023524138713, 1.1818537463712644]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2664691089735278, 0.28278568369040824, 0.020039844031169693]
    primitive_poses:
    - position: [-0.4964257160860117, -0.4656209127530419, 1.055486419483173]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2664691089735278, 0.28278568369040824, 0.020039844031169693]
    primitive_poses:
    - position: [-0.4964257160860117, -0.4656209127530419, 1.3082210732593558]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2664691089735278, 0.02003984403116972, 0.23269480974501314]
    primitive_poses:
    - position: [-0.4337158475378635, -0.5810605786016294, 1.1818537463712644]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2664691089735278, 0.02003984403116972, 0.23269480974501314]
    primitive_poses:
    - position: [-0.55913558463416, -0.3501812469044544, 1.1818537463712644]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
