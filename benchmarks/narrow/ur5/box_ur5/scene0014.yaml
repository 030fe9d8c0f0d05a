fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.548906991179109, 0.5890397668082469, -2.433943709354404, -2.3241011682320796, -1.3743170272554033, -1.0367453138899476]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.019644880173961154, 0.3034539532575366, 0.2606930745717222]
    primitive_poses:
    - position: [-0.5619146434053964, -0.5387957571713688, 0.7967355113574955]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2701636336302612, 0.3034539532575366, 0.01964488017396114]
    primitive_poses:
    - position: [-0.4489531335299781, -0.4480381626956512, 0.6762114141586151]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2701636336302612, 0.3034539532575366, 0.01964488017396114]
    primitive_poses:
    - position: [-0.4489531335299781, -0.4480381626956512, 0.917259608556376]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2701636336302612, 0.019644880173961154, 0.2214033142237999]
    primitive_poses:
    - position: [-0.36007434793001836, -0.5586612116565977, 0.7967355113574955]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2701636336302612, 0.019644880173961154, 0.2214033142237999]
    primitive_poses:
    - position: [-0.5378319191299378, -0.33741511373470473, 0.7967355113574955]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
