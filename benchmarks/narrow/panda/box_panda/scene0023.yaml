fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.2546792530525663, -1.2883405406994803, -0.6116470548512406, -1.6458302086767445, 2.1127311640934554, 0.8838953945883359,
      0.4700133248120345]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03645431354590453, 0.35928955549914693, 0.39588825599292515]
    primitive_poses:
    - position: [-0.4143962967170143, -0.6952743088148323, 0.6234063739290154]
      orientation: [-0.0, -0.0, -0.8319846930664818, 0.5547985855272812]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.23013088440494564, 0.35928955549914693, 0.03645431354590453]
    primitive_poses:
    - position: [-0.36315901368521347, -0.5722228652266216, 0.4436894027055051]
      orientation: [-0.0, -0.0, -0.8319846930664818, 0.5547985855272812]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.23013088440494564, 0.35928955549914693, 0.03645431354590453]
    primitive_poses:
    - position: [-0.36315901368521347, -0.5722228652266216, 0.8031233451525257]
      orientation: [-0.0, -0.0, -0.8319846930664818, 0.5547985855272812]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.23013088440494564, 0.03645431354590453, 0.3229796289011161]
    primitive_poses:
    - position: [-0.2141434536734386, -0.6342713239998197, 0.6234063739290154]
      orientation: [-0.0, -0.0, -0.8319846930664818, 0.5547985855272812]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.23013088440494564, 0.03645431354590453, 0.3229796289011161]
    primitive_poses:
    - position: [-0.5121745736969883, -0.5101744064534235, 0.6234063739290154]
      orientation: [-0.0, -0.0, -0.8319846930664818, 0.5547985855272812]
