fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.5556505017600326, -0.10281560492518595, 1.4330875227846327, -0.8056547101900718, 2.580224242372389, 2.332747722426638]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.30075331684016154, 0.501855389802341, 0.015988173103182943]
    primitive_poses:
    - position: [-0.5575736404098104, -0.21252578569754743, 1.3323976419961425]
      orientation: [-0.0, -0.0, -0.9509628747920741, 0.30930504484601296]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.015988173103182957, 0.501855389802341, 0.21948244190352897]
    primitive_poses:
    - position: [-0.6727128418169189, -0.2962859258073803, 1.2146623344927865]
      orientation: [-0.0, -0.0, -0.9509628747920741, 0.30930504484601296]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.47665729739710416, 0.8536633509162262, 0.04085594254243931]
    primitive_poses:
    - position: [-0.4864503154836219, -0.1607858084518226, 1.0844931422698023]
      orientation: [-0.0, -0.0, -0.9509628747920741, 0.30930504484601296]
