fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.2596392004618397, -0.6115381425629978, 1.1586867670101426, -1.8462282337475895, -1.7542927443665366, 0.7980911514255945]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.023733195199866552, 0.29485230530827045, 0.2802297837935885]
    primitive_poses:
    - position: [0.6872234448549397, 0.22300664495921232, 0.7324251327929877]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.27299091943635423, 0.29485230530827045, 0.023733195199866552]
    primitive_poses:
    - position: [0.5391314143089035, 0.21405954820025463, 0.6041768384961268]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.27299091943635423, 0.29485230530827045, 0.023733195199866552]
    primitive_poses:
    - position: [0.5391314143089035, 0.21405954820025463, 0.8606734270898486]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.27299091943635423, 0.02373319519986654, 0.23276339339385538]
    primitive_poses:
    - position: [0.530956383053637, 0.34937237771197766, 0.7324251327929877]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.27299091943635423, 0.02373319519986654, 0.23276339339385538]
    primitive_poses:
    - position: [0.5473064455641701, 0.07874671868853161, 0.7324251327929877]
      orientation: [0.0, 0.0, 0.03016664350873812, 0.9995448832440776]
