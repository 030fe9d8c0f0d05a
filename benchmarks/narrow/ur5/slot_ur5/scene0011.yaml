fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.7122536481501764, 2.7451436288880586, 1.3952331254049983, 1.8487544248834586, -1.8612332537956728, -0.6895092435556857]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.5870113730624207, 1.2821322423848747]
    primitive_poses:
    - position: [0.3573633170476778, -0.5579605758517024, 1.006953796045112]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.5870113730624207, 1.2821322423848747]
    primitive_poses:
    - position: [-0.43245961003446604, -0.333667337280404, 1.006953796045112]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.23404143462622426, 0.47275791974596226]
    primitive_poses:
    - position: [-0.037548146493394094, -0.4458139565660532, 1.4116409573645683]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05145773132622594, 0.23404143462622426, 0.47275791974596226]
    primitive_poses:
    - position: [-0.037548146493394094, -0.4458139565660532, 0.6022666347256558]
      orientation: [-0.0, -0.0, -0.7978651526943353, 0.6028359628589233]
