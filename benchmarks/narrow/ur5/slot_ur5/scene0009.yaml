fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.070635781215286, -2.33483449177277, -1.841151217474264, -0.19092555927823576, 2.1864525012271283, -2.123788282011753]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.051508843997096584, 0.6172097275320716, 1.289920463556555]
    primitive_poses:
    - position: [0.051187301328351476, 0.6633193707065221, 1.1798324910567883]
      orientation: [0.0, 0.0, 0.5323341169657048, 0.846534339477344]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.051508843997096584, 0.6172097275320716, 1.289920463556555]
    primitive_poses:
    - position: [0.838354642124679, 0.2849312306182118, 1.1798324910567883]
      orientation: [0.0, 0.0, 0.5323341169657048, 0.846534339477344]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.051508843997096584, 0.2561802237358902, 0.481338367056269]
    primitive_poses:
    - position: [0.44477097172651525, 0.47412530066236697, 1.5841235393069315]
      orientation: [0.0, 0.0, 0.5323341169657048, 0.846534339477344]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.051508843997096584, 0.2561802237358902, 0.481338367056269]
    primitive_poses:
    - position: [0.44477097172651525, 0.47412530066236697, 0.7755414428066453]
      orientation: [0.0, 0.0, 0.5323341169657048, 0.846534339477344]
