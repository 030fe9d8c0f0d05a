fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.0018835320715128068, -1.0721846885122654, -2.3265037261178856, -1.593593141781629, -0.07709669117504024,
      0.8743687788380622, -0.5950225054171063]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04685107580054659, 0.5069929435066729, 1.1358245611701396]
    primitive_poses:
    - position: [-0.452782947159372, 0.6635479700839861, 0.2579485358293706]
      orientation: [0.0, 0.0, 0.6063982876990217, 0.7951610633548994]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04685107580054659, 0.5069929435066729, 1.1358245611701396]
    primitive_poses:
    - position: [0.5108177220286874, 0.399196412744673, 0.2579485358293706]
      orientation: [0.0, 0.0, 0.6063982876990217, 0.7951610633548994]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04685107580054659, 0.4922107371948127, 0.44058995900432446]
    primitive_poses:
    - position: [0.029017387434657687, 0.5313721914143296, 0.6055658369122782]
      orientation: [0.0, 0.0, 0.6063982876990217, 0.7951610633548994]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04685107580054659, 0.4922107371948127, 0.44058995900432446]
    primitive_poses:
    - position: [0.029017387434657687, 0.5313721914143296, -0.08966876525353695]
      orientation: [0.0, 0.0, 0.6063982876990217, 0.7951610633548994]
