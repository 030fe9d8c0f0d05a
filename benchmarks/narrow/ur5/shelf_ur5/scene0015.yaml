fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.9169298722692452, -1.8940371215589746, -1.9252792331811206, -0.13065581972674845, -0.5221020082525628, 3.0545025248801014]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.295827982566159, 0.8244973198172109, 0.01599474975162235]
    primitive_poses:
    - position: [0.48704222535366626, 0.27344990853023565, 1.106383456854643]
      orientation: [0.0, 0.0, 0.28001746246478604, 0.9599949066087705]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01599474975162235, 0.8244973198172109, 0.2641931190552248]
    primitive_poses:
    - position: [0.6050171797392778, 0.34867337351671146, 0.9662895224512194]
      orientation: [0.0, 0.0, 0.28001746246478604, 0.9599949066087705]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4708045583603798, 1.1744504714056525, 0.025761483261794754]
    primitive_poses:
    - position: [0.4132738121446639, 0.2264135212136744, 0.8213122212927095]
      orientation: [0.0, 0.0, 0.28001746246478604, 0.9599949066087705]
