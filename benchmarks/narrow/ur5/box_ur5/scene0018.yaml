fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.982664789912623, 1.9822338116903597, -1.6842474570810613, -1.8683885411153902, 2.2357493330629272, -0.8745180569241401]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.010144414113979372, 0.26771136957877056, 0.20939169099725796]
    primitive_poses:
    - position: [-0.31470296408256176, -0.6752492104681743, 1.2605949394868432]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.26731110960044546, 0.26771136957877056, 0.0101444141139794]
    primitive_poses:
    - position: [-0.27971948516615736, -0.5410048507623866, 1.1609713010452039]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.26731110960044546, 0.26771136957877056, 0.0101444141139794]
    primitive_poses:
    - position: [-0.27971948516615736, -0.5410048507623866, 1.3602185779284826]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.26731110960044546, 0.0101444141139794, 0.18910286276929916]
    primitive_poses:
    - position: [-0.15509803032956587, -0.5734806437667431, 1.2605949394868432]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.26731110960044546, 0.0101444141139794, 0.18910286276929916]
    primitive_poses:
    - position: [-0.40434094000274884, -0.50852905775803, 1.2605949394868432]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
