fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.454553015434824, 0.2390319203111369, -2.0234862293313216, 1.479775910715316, -1.0406460818552594, -2.8718455315955698]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03155993571741139, 0.24828217515826428, 0.27308680541870983]
    primitive_poses:
    - position: [0.8939282867913141, -0.3235316011256146, 1.0852333518215087]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.27308563827488386, 0.24828217515826428, 0.03155993571741139]
    primitive_poses:
    - position: [0.7508900749805791, -0.27116461343049225, 0.9644699169708595]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.27308563827488386, 0.24828217515826428, 0.03155993571741139]
    primitive_poses:
    - position: [0.7508900749805791, -0.27116461343049225, 1.205996786672158]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.27308563827488386, 0.03155993571741139, 0.20996693398388705]
    primitive_poses:
    - position: [0.7881434993364029, -0.1694084605903347, 1.0852333518215087]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.27308563827488386, 0.03155993571741139, 0.20996693398388705]
    primitive_poses:
    - position: [0.7136366506247553, -0.37292076627064985, 1.0852333518215087]
      orientation: [0.0, 0.0, -0.17457561564495014, 0.9846437703160401]
