fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.8500017308833567, 0.28414014257352604, 0.7586852216456671, -2.7317588180212855, 0.4562554585442641, 1.8251620099784853,
      -0.43802934103819036]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.25820476726725716, 0.7148092986124547, 0.03174626660036514]
    primitive_poses:
    - position: [-0.6558740798587956, 0.05313194697486159, 0.39886213539729776]
      orientation: [-0.0, -0.0, -0.999999500201312, 0.0009997985427994125]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.03174626660036517, 0.7148092986124547, 0.268810328867238]
    primitive_poses:
    - position: [-0.7691031038249752, 0.05290553420905115, 0.24858383766349618]
      orientation: [-0.0, -0.0, -0.999999500201312, 0.0009997985427994125]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.4788897134800006, 1.1561791910379415, 0.02980560263920079]
    primitive_poses:
    - position: [-0.545531827348462, 0.053352587352227025, 0.09927587191027679]
      orientation: [-0.0, -0.0, -0.999999500201312, 0.0009997985427994125]
