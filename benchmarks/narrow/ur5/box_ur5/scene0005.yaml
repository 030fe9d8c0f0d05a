fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.4438335380345566, 1.8277034045089522, 1.96924675420192, -0.9055433356920365, -0.932299293726966, -0.8990319579843481]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.034259461966933746, 0.2821170543129741, 0.26951669245306253]
    primitive_poses:
    - position: [-0.7804816781107102, 0.05072399527817108, 1.1878802712838668]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2726580344541776, 0.2821170543129741, 0.03425946196693373]
    primitive_poses:
    - position: [-0.6276568451585381, 0.03678994218901514, 1.0702516560408024]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2726580344541776, 0.2821170543129741, 0.03425946196693373]
    primitive_poses:
    - position: [-0.6276568451585381, 0.03678994218901514, 1.305508886526931]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2726580344541776, 0.034259461966933746, 0.20099776851919507]
    primitive_poses:
    - position: [-0.6389095788429073, -0.08662692256423747, 1.1878802712838668]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2726580344541776, 0.034259461966933746, 0.20099776851919507]
    primitive_poses:
    - position: [-0.616404111474169, 0.16020680694226777, 1.1878802712838668]
      orientation: [0.0, 0.0, 0.9989667533939036, 0.045446953843395574]
