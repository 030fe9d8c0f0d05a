fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [0.03920832384995669, 0.021549588609558277, -1.3241777638928496, -2.7690112059010654, 2.0028291409287475, -0.4321634090011423]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03115894167194072, 0.25797241122108217, 0.2703050066698057]
    primitive_poses:
    - position: [0.47941874565052467, 0.635338081933875, 0.6946983027274619]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2651161250142699, 0.25797241122108217, 0.031158941671940735]
    primitive_poses:
    - position: [0.3703477231994919, 0.5350971678994052, 0.5751252702285294]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2651161250142699, 0.25797241122108217, 0.031158941671940735]
    primitive_poses:
    - position: [0.3703477231994919, 0.5350971678994052, 0.8142713352263944]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2651161250142699, 0.03115894167194075, 0.20798712332592426]
    primitive_poses:
    - position: [0.29360826024962666, 0.6185965230968922, 0.6946983027274619]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2651161250142699, 0.03115894167194075, 0.20798712332592426]
    primitive_poses:
    - position: [0.44708718614935705, 0.45159781270191823, 0.6946983027274619]
      orientation: [0.0, 0.0, 0.36312383830286415, 0.9317408856845315]
