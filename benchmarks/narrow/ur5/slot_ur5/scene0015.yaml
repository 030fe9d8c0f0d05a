fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.451235765342569, -1.347191101597727, -2.5276983687528087, -1.248110788055229, -1.0166699118539742, -2.0077952137480537]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.054888348677623836, 0.6366855139587119, 1.2427263669691448]
    primitive_poses:
    - position: [-0.08338709827141971, 0.5095791227734768, 0.6650867025108055]
      orientation: [0.0, 0.0, 0.5504376471276703, 0.8348762762377154]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.054888348677623836, 0.6366855139587119, 1.2427263669691448]
    primitive_poses:
    - position: [0.7247116857584646, 0.16312878944720494, 0.6650867025108055]
      orientation: [0.0, 0.0, 0.5504376471276703, 0.8348762762377154]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.054888348677623836, 0.24254794662639492, 0.4364775090386673]
    primitive_poses:
    - position: [0.32066229374352245, 0.3363539561103409, 1.0682111314760443]
      orientation: [0.0, 0.0, 0.5504376471276703, 0.8348762762377154]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.054888348677623836, 0.24254794662639492, 0.4364775090386673]
    primitive_poses:
    - position: [0.32066229374352245, 0.3363539561103409, 0.26196227354556667]
      orientation: [0.0, 0.0, 0.5504376471276703, 0.8348762762377154]
