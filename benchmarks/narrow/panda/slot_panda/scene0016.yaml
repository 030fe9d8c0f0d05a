fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.870780561069604, 1.7974328714642362, 2.466416492728197, -2.6007359010792745, 1.0208863621587858, 0.9495496162818357,
      1.6081212281640962]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04695928405015294, 0.5035978572918697, 1.0194910245933704]
    primitive_poses:
    - position: [0.4760933291455512, -0.5308869775761346, 0.2537068286138363]
      orientation: [-0.0, -0.0, -0.8072266284627868, 0.5902416202713953]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04695928405015294, 0.5035978572918697, 1.0194910245933704]
    primitive_poses:
    - position: [-0.5555572809664958, -0.20260351013970537, 0.2537068286138363]
      orientation: [-0.0, -0.0, -0.8072266284627868, 0.5902416202713953]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04695928405015294, 0.5790253534036351, 0.3706170384527362]
    primitive_poses:
    - position: [-0.03973197591047229, -0.36674524385791996, 0.5781438216841535]
      orientation: [-0.0, -0.0, -0.8072266284627868, 0.5902416202713953]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04695928405015294, 0.5790253534036351, 0.3706170384527362]
    primitive_poses:
    - position: [-0.03973197591047229, -0.36674524385791996, -0.07073016445648078]
      orientation: [-0.0, -0.0, -0.8072266284627868, 0.5902416202713953]
