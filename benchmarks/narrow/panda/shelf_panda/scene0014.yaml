fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.7518325555374805, 1.8326, 0.6770930311668646, -2.021788066016258, 2.1145933116205544, 1.7150265481781888,
      -2.7919279910714514]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.20345898596003112, 0.8664158547521941, 0.01145176201848877]
    primitive_poses:
    - position: [-0.6909427879065574, -0.2778121700480128, 0.4068967460397055]
      orientation: [-0.0, -0.0, -0.9612322928711717, 0.2757398758642461]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01145176201848877, 0.8664158547521941, 0.2959112757211702]
    primitive_poses:
    - position: [-0.772347614627951, -0.32870369879194306, 0.253215227169876]
      orientation: [-0.0, -0.0, -0.9612322928711717, 0.2757398758642461]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.32682406773434436, 1.1131460183008206, 0.04095587740139289]
    primitive_poses:
    - position: [-0.6386400000262117, -0.24511424610413962, 0.08478165060859444]
      orientation: [-0.0, -0.0, -0.9612322928711717, 0.2757398758642461]
