fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.061213404071892, 0.863899545640406, 2.4209512472616095, -2.1265029222933687, 0.5870542003162592, -0.09713126510948279]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.01603764684865913, 0.26508399768935803, 0.24608457483675597]
    primitive_poses:
    - position: [-0.6121815846265546, -0.09512193219262433, 0.8921271983711226]
      orientation: [-0.0, -0.0, -0.9990043898711055, 0.044611982899890795]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.24559583977365843, 0.26508399768935803, 0.016037646848659146]
    primitive_poses:
    - position: [-0.48188555187262017, -0.08346156431149629, 0.7771037343770743]
      orientation: [-0.0, -0.0, -0.9990043898711055, 0.044611982899890795]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.24559583977365843, 0.26508399768935803, 0.016037646848659146]
    primitive_poses:
    - position: [-0.48188555187262017, -0.08346156431149629, 1.0071506623651711]
      orientation: [-0.0, -0.0, -0.9990043898711055, 0.044611982899890795]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.24559583977365843, 0.016037646848659146, 0.21400928113943768]
    primitive_poses:
    - position: [-0.47078616200572954, -0.20748908045751077, 0.8921271983711226]
      orientation: [-0.0, -0.0, -0.9990043898711055, 0.044611982899890795]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.24559583977365843, 0.016037646848659146, 0.21400928113943768]
    primitive_poses:
    - position: [-0.4929849417395109, 0.040565951834518194, 0.8921271983711226]
      orientation: [-0.0, -0.0, -0.9990043898711055, 0.044611982899890795]
