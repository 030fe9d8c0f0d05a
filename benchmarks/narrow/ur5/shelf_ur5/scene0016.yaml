fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.5208964304238504, -1.630965856143072, 1.9617558685103296, -1.011626037935817, 3.0125206265205984, 1.6759741623926876]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2949714889079381, 0.5794053538011706, 0.033075911724773144]
    primitive_poses:
    - position: [-0.4624023802794993, -0.39050297422487834, 1.0258895803321608]
      orientation: [-0.0, -0.0, -0.9719236614176462, 0.2352964011125474]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.033075911724773144, 0.5794053538011706, 0.2504100203081024]
    primitive_poses:
    - position: [-0.5788504783266564, -0.4503959103544877, 0.8841466143157231]
      orientation: [-0.0, -0.0, -0.9719236614176462, 0.2352964011125474]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.394903524215525, 0.7792694244163445, 0.02446858016087719]
    primitive_poses:
    - position: [-0.41796903943918723, -0.3676495031111099, 0.7467073140812333]
      orientation: [-0.0, -0.0, -0.9719236614176462, 0.2352964011125474]
