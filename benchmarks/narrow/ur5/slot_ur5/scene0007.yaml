fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.14430611718113695, -1.0900467836513492, 1.6485288294986002, -1.6002488322950066, -0.35264143367619316, -2.706790177697297]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.031097020425702716, 0.672985479114337, 1.1506651976944777]
    primitive_poses:
    - position: [0.7324353960387426, 0.13182180355783085, 0.7523285012763162]
      orientation: [0.0, 0.0, -0.16618360320340297, 0.9860948281105291]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.031097020425702716, 0.672985479114337, 1.1506651976944777]
    primitive_poses:
    - position: [0.4369824879709505, -0.7198567004882106, 0.7523285012763162]
      orientation: [0.0, 0.0, -0.16618360320340297, 0.9860948281105291]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.031097020425702716, 0.22848481720153066, 0.3666284253361197]
    primitive_poses:
    - position: [0.5847089420048466, -0.29401744846518985, 1.1443468874554952]
      orientation: [0.0, 0.0, -0.16618360320340297, 0.9860948281105291]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.031097020425702716, 0.22848481720153066, 0.3666284253361197]
    primitive_poses:
    - position: [0.5847089420048466, -0.29401744846518985, 0.36031011509713723]
      orientation: [0.0, 0.0, -0.16618360320340297, 0.9860948281105291]
