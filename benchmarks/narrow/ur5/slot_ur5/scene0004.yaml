fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.6660820730879011, 1.1374224379851139, -2.4740212423866788, -0.2731800478473932, 1.976222601401851, 1.4524824922309827]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.7460331719986776, 1.2324359769974293]
    primitive_poses:
    - position: [-0.5686796667016768, -0.09673863070833977, 0.7776420620734426]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.7460331719986776, 1.2324359769974293]
    primitive_poses:
    - position: [-0.32551131398934297, 0.8203962875056305, 0.7776420620734426]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.20279099820788712, 0.3963355056690183]
    primitive_poses:
    - position: [-0.4470954903455099, 0.3618288283986454, 1.195692297737648]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.02202956839832128, 0.20279099820788712, 0.3963355056690183]
    primitive_poses:
    - position: [-0.4470954903455099, 0.3618288283986454, 0.35959182640923704]
      orientation: [0.0, 0.0, 0.9916152365871924, 0.12922547182396474]
