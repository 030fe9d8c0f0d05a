fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.3248628032245238, 1.7514876773145092, -0.88282866182122, -2.8927480717012224, -2.7451944170692197, 1.911119983241906,
      1.8434513377764783]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.020039844031169707, 0.34599973607108736, 0.33598855018803164]
    primitive_poses:
    - position: [-0.5826888889662063, -0.5122721472979399, 0.5111044001689896]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.22184494066560118, 0.34599973607108736, 0.020039844031169707]
    primitive_poses:
    - position: [-0.47641470873383074, -0.45454121206484877, 0.3531300470905586]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.22184494066560118, 0.34599973607108736, 0.020039844031169707]
    primitive_poses:
    - position: [-0.47641470873383074, -0.45454121206484877, 0.6690787532474206]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.22184494066560118, 0.020039844031169707, 0.29590886212569223]
    primitive_poses:
    - position: [-0.39861746555653765, -0.5977545206596921, 0.5111044001689896]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.22184494066560118, 0.020039844031169707, 0.29590886212569223]
    primitive_poses:
    - position: [-0.5542119519111237, -0.31132790347000544, 0.5111044001689896]
      orientation: [-0.0, -0.0, -0.9692051806160079, 0.2462545793829865]
