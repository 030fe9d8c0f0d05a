fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.369348073172871, 1.71621824188432, -1.7569031205758276, -1.4650268108147257, -1.0820671013250631, 0.7605961422036011,
      -1.4262907046282336]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.036699264920658725, 0.35610910054348716, 0.38744121687520094]
    primitive_poses:
    - position: [-0.1605945995895807, 0.6643935394338277, 0.25166924402607727]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.19354868393560262, 0.35610910054348716, 0.036699264920658725]
    primitive_poses:
    - position: [-0.09752987840512897, 0.5680796233569894, 0.07629826804880616]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.19354868393560262, 0.35610910054348716, 0.036699264920658725]
    primitive_poses:
    - position: [-0.09752987840512897, 0.5680796233569894, 0.4270402200033484]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.19354868393560262, 0.036699264920658725, 0.3140426870338835]
    primitive_poses:
    - position: [-0.23114067604788605, 0.480593535740633, 0.25166924402607727]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.19354868393560262, 0.036699264920658725, 0.3140426870338835]
    primitive_poses:
    - position: [0.03608091923762811, 0.6555657109733458, 0.25166924402607727]
      orientation: [0.0, 0.0, 0.87971538925083, 0.47550061400092913]
