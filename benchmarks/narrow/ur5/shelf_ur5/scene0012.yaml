fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.19253769153803357, 1.8871222563164234, 2.0135147925945502, -1.2123063058896644, -2.283734645602488, 0.6140773637228191]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.3093945409908401, 0.7613610817234426, 0.02839879170345798]
    primitive_poses:
    - position: [0.50679011847458, 0.5585995521249202, 0.9221940059418515]
      orientation: [0.0, 0.0, 0.4939570682763938, 0.8694862935663735]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.028398791703457993, 0.7613610817234426, 0.2278644115669183]
    primitive_poses:
    - position: [0.5787268327955237, 0.6792841075249433, 0.7940624043066634]
      orientation: [0.0, 0.0, 0.4939570682763938, 0.8694862935663735]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4294517701629205, 1.0014755400676036, 0.02570035918332901]
    primitive_poses:
    - position: [0.4760546976754447, 0.5070363047735417, 0.6672800189315398]
      orientation: [0.0, 0.0, 0.4939570682763938, 0.8694862935663735]
