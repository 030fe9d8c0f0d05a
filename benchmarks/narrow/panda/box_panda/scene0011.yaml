fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.4221088547214396, -1.5506871368220647, -1.095693327039014, -1.9534140749413338, -2.902390453079794, 3.8223,
      1.740161356541729]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03447922044487581, 0.3468476057052361, 0.37693584809828906]
    primitive_poses:
    - position: [0.7746373934544843, -0.2720975882497335, 0.2177316383519648]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.24593689927115328, 0.3468476057052361, 0.03447922044487578]
    primitive_poses:
    - position: [0.6491023091278066, -0.20965367219506498, 0.046503324525258155]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.24593689927115328, 0.3468476057052361, 0.03447922044487578]
    primitive_poses:
    - position: [0.6491023091278066, -0.20965367219506498, 0.3889599521786714]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.24593689927115328, 0.03447922044487578, 0.3079774072085375]
    primitive_poses:
    - position: [0.7186614530425113, -0.06981438041555604, 0.2177316383519648]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.24593689927115328, 0.03447922044487578, 0.3079774072085375]
    primitive_poses:
    - position: [0.579543165213102, -0.34949296397457386, 0.2177316383519648]
      orientation: [0.0, 0.0, -0.22874815976887183, 0.9734856338962351]
