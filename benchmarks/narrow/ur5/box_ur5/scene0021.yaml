fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.8090454363366342, -0.4172943502779415, -1.417745172855023, -0.1571149660063775, -1.5494651786722626, 1.092811523617343]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.015250142351274781, 0.24510433462957693, 0.28767164832207004]
    primitive_poses:
    - position: [-0.560913024804671, 0.665051279099089, 0.7135499395781352]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.24911425198080425, 0.24510433462957693, 0.015250142351274809]
    primitive_poses:
    - position: [-0.4757190400486246, 0.5639863583351153, 0.5773391865927375]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.24911425198080425, 0.24510433462957693, 0.015250142351274809]
    primitive_poses:
    - position: [-0.4757190400486246, 0.5639863583351153, 0.8497606925635328]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.24911425198080425, 0.015250142351274809, 0.2571713636195204]
    primitive_poses:
    - position: [-0.5635909177595593, 0.4899136202020329, 0.7135499395781352]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.24911425198080425, 0.015250142351274809, 0.2571713636195204]
    primitive_poses:
    - position: [-0.3878471623376899, 0.6380590964681978, 0.7135499395781352]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
