fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.1279694614791658, -1.318150898210503, -0.4314246021796022, -2.165666564123145, 2.2873278783345943, 0.733504308431362,
      -0.2785741437172415]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.6974524509211442, 1.4412536405957943]
    primitive_poses:
    - position: [-0.6093354255160699, -0.4854761531581722, 0.3969227136647465]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.6974524509211442, 1.4412536405957943]
    primitive_poses:
    - position: [-0.23378476656440444, 0.40513089989190054, 0.3969227136647465]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.26909771352018763, 0.4791769918640114]
    primitive_poses:
    - position: [-0.42156009604023714, -0.04017262663313584, 0.877961038030638]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04242512706800047, 0.26909771352018763, 0.4791769918640114]
    primitive_poses:
    - position: [-0.42156009604023714, -0.04017262663313584, -0.08411561070114493]
      orientation: [0.0, 0.0, 0.9801603673000335, 0.19820609065884734]
