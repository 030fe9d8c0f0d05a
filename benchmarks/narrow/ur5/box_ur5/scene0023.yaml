fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.8115710531036338, -1.813403143500774, -1.9052677954119404, 2.042577533423137, 1.6059085680794236, 0.21404175412110654]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.031345254504102915, 0.27625729548502387, 0.26712963008660606]
    primitive_poses:
    - position: [-0.6584939229460429, -0.21441052411301892, 1.01666452050617]
      orientation: [-0.0, -0.0, -0.9842581259713982, 0.17673692726555873]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.26539504687378934, 0.27625729548502387, 0.03134525450410289]
    primitive_poses:
    - position: [-0.5193927349395432, -0.16279113714803262, 0.8987723327149184]
      orientation: [-0.0, -0.0, -0.9842581259713982, 0.17673692726555873]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.26539504687378934, 0.27625729548502387, 0.03134525450410289]
    primitive_poses:
    - position: [-0.5193927349395432, -0.16279113714803262, 1.1345567082974215]
      orientation: [-0.0, -0.0, -0.9842581259713982, 0.17673692726555873]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.26539504687378934, 0.0313452545041029, 0.2044391210784003]
    primitive_poses:
    - position: [-0.47678912040833343, -0.2775970994637424, 1.01666452050617]
      orientation: [-0.0, -0.0, -0.9842581259713982, 0.17673692726555873]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.26539504687378934, 0.0313452545041029, 0.2044391210784003]
    primitive_poses:
    - position: [-0.5619963494707529, -0.04798517483232287, 1.01666452050617]
      orientation: [-0.0, -0.0, -0.9842581259713982, 0.17673692726555873]
