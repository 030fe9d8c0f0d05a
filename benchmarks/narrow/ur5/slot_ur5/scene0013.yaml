fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.2685060649561486, 1.0885941102248151, 2.1244769664481584, 1.9443411330371156, -2.074241382920079, -0.7735089930216903]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.5534053100933141, 1.0336953037719376]
    primitive_poses:
    - position: [-0.23419820711491562, -0.7426952969970424, 0.7394605883273542]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.5534053100933141, 1.0336953037719376]
    primitive_poses:
    - position: [-0.4824671548340055, 0.2370977077619557, 0.7394605883273542]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.4573527235508465, 0.4070223821932429]
    primitive_poses:
    - position: [-0.3583326809744606, -0.25279879461754334, 1.0527970491167016]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.021341019753800934, 0.4573527235508465, 0.4070223821932429]
    primitive_poses:
    - position: [-0.3583326809744606, -0.25279879461754334, 0.4261241275380068]
      orientation: [-0.0, -0.0, -0.9923115811917541, 0.12376480045926162]
