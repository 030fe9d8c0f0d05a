fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.6732116062647091, -3.0270107048419463, -1.5467466071826486, -1.003479192870914, 1.3328110110925537, 1.398740223852032]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2831148895425922, 0.7848992155560861, 0.020096050061790535]
    primitive_poses:
    - position: [-0.6137594817058075, -0.212898581859514, 0.9112583459900682]
      orientation: [-0.0, -0.0, -0.9603775645492374, 0.27870223090329854]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.02009605006179055, 0.7848992155560861, 0.20853179829363305]
    primitive_poses:
    - position: [-0.7248389305775347, -0.28329803866715053, 0.7969444218123564]
      orientation: [-0.0, -0.0, -0.9603775645492374, 0.27870223090329854]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.42095510292200256, 1.0605796423149068, 0.04551741621786834]
    primitive_poses:
    - position: [-0.5555461044254177, -0.17600435722026522, 0.6699198145566057]
      orientation: [-0.0, -0.0, -0.9603775645492374, 0.27870223090329854]
