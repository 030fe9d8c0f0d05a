fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.51938971439389, -2.3040417310058605, -1.2747655987459008, -1.1385920118292152, -3.0032598381798676, 0.5472582481803336]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.2677197659078082, 0.6324943573974688, 0.016669310121839795]
    primitive_poses:
    - position: [-0.46717129356701403, -0.17296032246450893, 0.9059857971490071]
      orientation: [-0.0, -0.0, -0.9765358336894134, 0.21535497561125067]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.01666931012183981, 0.6324943573974688, 0.248396651991365]
    primitive_poses:
    - position: [-0.5810533622877363, -0.22575669792224567, 0.7734528160924047]
      orientation: [-0.0, -0.0, -0.9765358336894134, 0.21535497561125067]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4919053626905971, 1.0808655509630465, 0.038348088716572956]
    primitive_poses:
    - position: [-0.36547572221629016, -0.1258136765725303, 0.6300804457384357]
      orientation: [-0.0, -0.0, -0.9765358336894134, 0.21535497561125067]
