fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [1.5661086565007887, -0.6443543236308917, 0.9038496280297197, -1.4044951695094778, -0.8393320712137537, 0.3717783503694197,
      1.4292612247426024]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.031249680235041433, 0.35908591646340726, 0.380584894897471]
    primitive_poses:
    - position: [-0.4113545021326265, -0.6062166072394815, 0.26014828291282494]
      orientation: [-0.0, -0.0, -0.8110489380004194, 0.5849783074340379]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.23769135353407322, 0.35908591646340726, 0.031249680235041433]
    primitive_poses:
    - position: [-0.3689155048515548, -0.47861860011955343, 0.08548067558161015]
      orientation: [-0.0, -0.0, -0.8110489380004194, 0.5849783074340379]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.23769135353407322, 0.35908591646340726, 0.031249680235041433]
    primitive_poses:
    - position: [-0.3689155048515548, -0.47861860011955343, 0.4348158902440397]
      orientation: [-0.0, -0.0, -0.8110489380004194, 0.5849783074340379]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.23769135353407322, 0.031249680235041433, 0.31808553442738813]
    primitive_poses:
    - position: [-0.21337490244445065, -0.5303512827189544, 0.26014828291282494]
      orientation: [-0.0, -0.0, -0.8110489380004194, 0.5849783074340379]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.23769135353407322, 0.031249680235041433, 0.31808553442738813]
    primitive_poses:
    - position: [-0.524456107258659, -0.4268859175201525, 0.26014828291282494]
      orientation: [-0.0, -0.0, -0.8110489380004194, 0.5849783074340379]
