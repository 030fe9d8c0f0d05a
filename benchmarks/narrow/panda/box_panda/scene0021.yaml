fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.4980930827232541, 1.074536825186225, 1.0085548555266972, -2.295934998643941, 1.71740277569401, 1.7490647500892083,
      -2.0101930423944108]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.015250142351274809, 0.30831838701025605, 0.35088570070274916]
    primitive_poses:
    - position: [-0.5273782326777618, 0.6252696112796277, 0.04330055118700232]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.19773856668332082, 0.30831838701025605, 0.015250142351274809]
    primitive_poses:
    - position: [-0.45874055975456857, 0.5438453065558866, -0.12451722798873485]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.19773856668332082, 0.30831838701025605, 0.015250142351274809]
    primitive_poses:
    - position: [-0.45874055975456857, 0.5438453065558866, 0.2111183303627395]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.19773856668332082, 0.015250142351274809, 0.32038541600019954]
    primitive_poses:
    - position: [-0.5707787901665327, 0.44940122821833395, 0.04330055118700232]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.19773856668332082, 0.015250142351274809, 0.32038541600019954]
    primitive_poses:
    - position: [-0.3467023293426046, 0.6382893848934392, 0.04330055118700232]
      orientation: [0.0, 0.0, 0.90678535421569, 0.4215926011921053]
