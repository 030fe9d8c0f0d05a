fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.0531536976573936, -0.6246465123930738, 1.1558304215223902, 1.8260544641024663, 1.587247738122632, 0.26695035073704054]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.02291922208985041, 0.5871777345323016, 1.137989532505397]
    primitive_poses:
    - position: [-0.3594776989202525, 0.3299355941298524, 0.8041152201161044]
      orientation: [0.0, 0.0, 0.8420240306474299, 0.5394400168807058]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.02291922208985041, 0.5871777345323016, 1.137989532505397]
    primitive_poses:
    - position: [0.3464221875117376, 0.6547468243883597, 0.8041152201161044]
      orientation: [0.0, 0.0, 0.8420240306474299, 0.5394400168807058]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.02291922208985041, 0.18986601260600566, 0.3786048139287725]
    primitive_poses:
    - position: [-0.006527755704257408, 0.49234120925910607, 1.1838075794044167]
      orientation: [0.0, 0.0, 0.8420240306474299, 0.5394400168807058]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.02291922208985041, 0.18986601260600566, 0.3786048139287725]
    primitive_poses:
    - position: [-0.006527755704257408, 0.49234120925910607, 0.4244228608277921]
      orientation: [0.0, 0.0, 0.8420240306474299, 0.5394400168807058]
