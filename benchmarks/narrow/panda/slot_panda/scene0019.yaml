fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.1757776176229358, 1.8159089919990157, 0.9084929221542919, -2.647391993341686, -1.2219356666273866, 3.688397891096594,
      1.9938636044462814]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.6812959085457535, 1.3197119085754656]
    primitive_poses:
    - position: [-0.6044287672662959, -0.48397763364347685, 0.5991033356422915]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.6812959085457535, 1.3197119085754656]
    primitive_poses:
    - position: [-0.34356121457305955, 0.44422959800928746, 0.5991033356422915]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.28287240919791057, 0.4330885658806568]
    primitive_poses:
    - position: [-0.47399499091967773, -0.01987401781709471, 1.0424150069896958]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.022700875965135946, 0.28287240919791057, 0.4330885658806568]
    primitive_poses:
    - position: [-0.47399499091967773, -0.01987401781709471, 0.15579166429488706]
      orientation: [0.0, 0.0, 0.9906317380998723, 0.13656046085608364]
