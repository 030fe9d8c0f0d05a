fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.1620357251666873, 1.150158857895249, -2.242536474652158, -0.13398535858439317, -1.542627024282573, 2.4305388776430927]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.02173073484405516, 0.29015996992825427, 0.2781212993448454]
    primitive_poses:
    - position: [-0.5075872022569423, -0.6159592188542939, 0.6827547607178118]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.24788723796398446, 0.29015996992825427, 0.02173073484405519]
    primitive_poses:
    - position: [-0.430392100662895, -0.5054405366998096, 0.5545594784674167]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.24788723796398446, 0.29015996992825427, 0.02173073484405519]
    primitive_poses:
    - position: [-0.430392100662895, -0.5054405366998096, 0.8109500429682069]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.24788723796398446, 0.021730734844055175, 0.23465982965673504]
    primitive_poses:
    - position: [-0.32036069213226415, -0.5822952873580316, 0.6827547607178118]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.24788723796398446, 0.021730734844055175, 0.23465982965673504]
    primitive_poses:
    - position: [-0.5404235091935259, -0.4285857860415877, 0.6827547607178118]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
