fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.125276380935199, -0.4383020152135771, 1.9340936805889026, 1.3289540939054616, 1.5247520299882293, 0.7961974614459241]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.29843254817749554, 0.6645486682612423, 0.025525317402875003]
    primitive_poses:
    - position: [0.08376182374259253, 0.7558728015417863, 1.154189115848289]
      orientation: [0.0, 0.0, 0.6761286820710612, 0.7367835538886911]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.025525317402875003, 0.6645486682612423, 0.22027027921810488]
    primitive_poses:
    - position: [0.09545590002246711, 0.891824402239345, 1.0312913175377991]
      orientation: [0.0, 0.0, 0.6761286820710612, 0.7367835538886911]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3856627291383303, 0.8390090301829117, 0.04737572197302112]
    primitive_poses:
    - position: [0.08002401002777128, 0.712418171566969, 0.8974683169422362]
      orientation: [0.0, 0.0, 0.6761286820710612, 0.7367835538886911]
