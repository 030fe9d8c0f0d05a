fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.3664980280592214, 0.01964849225619047, 1.936738990141878, -3.1120113744202125, 1.844617589413415, 0.16308267775173196]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05585957349673801, 0.709073534413973, 1.2632892906815452]
    primitive_poses:
    - position: [0.30496664479217506, -0.46327619163549555, 1.2941190016247948]
      orientation: [0.0, 0.0, -0.6393530613558018, 0.7689133000117533]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05585957349673801, 0.709073534413973, 1.2632892906815452]
    primitive_poses:
    - position: [-0.6284689463051345, -0.6364940973121544, 1.2941190016247948]
      orientation: [0.0, 0.0, -0.6393530613558018, 0.7689133000117533]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05585957349673801, 0.24029807121481947, 0.39958152141877434]
    primitive_poses:
    - position: [-0.16175115075647967, -0.549885144473825, 1.72597288625618]
      orientation: [0.0, 0.0, -0.6393530613558018, 0.7689133000117533]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05585957349673801, 0.24029807121481947, 0.39958152141877434]
    primitive_poses:
    - position: [-0.16175115075647967, -0.549885144473825, 0.8622651169934094]
      orientation: [0.0, 0.0, -0.6393530613558018, 0.7689133000117533]
