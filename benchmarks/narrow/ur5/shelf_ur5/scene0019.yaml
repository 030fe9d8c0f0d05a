fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.2142029255406994, -2.96634400485531, -2.0043134191728496, 2.259477332208068, 1.6263818625015085, -2.1297392357404985]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2647726286011399, 0.6205596830512266, 0.02650497854152259]
    primitive_poses:
    - position: [0.7348355165345108, -0.005956660346280356, 1.0807447890539161]
      orientation: [0.0, 0.0, -0.07582581563917695, 0.9971210787475377]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02650497854152259, 0.6205596830512266, 0.26417065123601113]
    primitive_poses:
    - position: [0.8525994087682353, -0.02397148624598896, 0.9354069741651493]
      orientation: [0.0, 0.0, -0.07582581563917695, 0.9971210787475377]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4728881248825398, 1.0367906756140264, 0.023290461072072444]
    primitive_poses:
    - position: [0.6319743397439623, 0.009778436011126063, 0.7916764180111076]
      orientation: [0.0, 0.0, -0.07582581563917695, 0.9971210787475377]
