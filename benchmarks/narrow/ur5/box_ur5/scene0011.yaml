fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.21288574178835515, -2.981657015916419, 1.7588151740889955, 1.238226712599396, -1.0694692746155068, -1.4743244952750232]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03447922044487578, 0.283633553324557, 0.31372179571760994]
    primitive_poses:
    - position: [0.8186464177340624, -0.2938676398516289, 0.8881674471514032]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2944464695774126, 0.283633553324557, 0.03447922044487578]
    primitive_poses:
    - position: [0.6713948464764121, -0.22062146485721168, 0.7485461595150361]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2944464695774126, 0.283633553324557, 0.03447922044487578]
    primitive_poses:
    - position: [0.6713948464764121, -0.22062146485721168, 1.0277887347877703]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2944464695774126, 0.034479220444875794, 0.24476335482785838]
    primitive_poses:
    - position: [0.7268772925738447, -0.109081478425326, 0.8881674471514032]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2944464695774126, 0.034479220444875794, 0.24476335482785838]
    primitive_poses:
    - position: [0.6159124003789797, -0.33216145128909735, 0.8881674471514032]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
