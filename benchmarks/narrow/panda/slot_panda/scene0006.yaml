fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.107236604976852, -0.7827165686233732, 2.2889211530652793, -1.586478720249396, 0.6543825082625604, 0.15381629191393367,
      1.2116551152613475]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05421124507352901, 0.3451664211385229, 1.3837657384527]
    primitive_poses:
    - position: [0.6557167354014872, 0.03328179165081541, 0.30776880678426954]
      orientation: [0.0, 0.0, -0.41812596364317645, 0.908389056807415]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05421124507352901, 0.3451664211385229, 1.3837657384527]
    primitive_poses:
    - position: [-0.06098019880072236, -0.5802935448196069, 0.30776880678426954]
      orientation: [0.0, 0.0, -0.41812596364317645, 0.908389056807415]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05421124507352901, 0.5983001596260733, 0.5309516998003398]
    primitive_poses:
    - position: [0.29736826830038243, -0.2735058765843958, 0.7341758261104496]
      orientation: [0.0, 0.0, -0.41812596364317645, 0.908389056807415]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05421124507352901, 0.5983001596260733, 0.5309516998003398]
    primitive_poses:
    - position: [0.29736826830038243, -0.2735058765843958, -0.11863821254191054]
      orientation: [0.0, 0.0, -0.41812596364317645, 0.908389056807415]
