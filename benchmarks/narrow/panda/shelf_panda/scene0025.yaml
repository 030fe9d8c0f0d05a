fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.4192974885418199, -1.0561966172115125, -0.5869719157537882, -1.8159644741658747, -0.5157024449796892, 1.7887604538560398,
      0.9362761038194203]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.1798503802073036, 0.8502773219543212, 0.028699320478510315]
    primitive_poses:
    - position: [-0.20098179572168245, -0.6549846068455505, 0.3503734409316559]
      orientation: [-0.0, -0.0, -0.8595160823714255, 0.5111087009089915]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.028699320478510315, 0.8502773219543212, 0.3239309557514658]
    primitive_poses:
    - position: [-0.23707181620939846, -0.7213861967021236, 0.17405830281666781]
      orientation: [-0.0, -0.0, -0.8595160823714255, 0.5111087009089915]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.23556243447923464, 0.9617014304981832, 0.023853994936422762]
    primitive_poses:
    - position: [-0.18767954574940707, -0.6305099588710699, 0.00016582747272353426]
      orientation: [-0.0, -0.0, -0.8595160823714255, 0.5111087009089915]
