fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.3694198096640702, 2.652659708401128, 2.2725384099201555, -2.641376585185939, -1.3779430247672413, 2.9515223509464223]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.026155735272038138, 0.6822462518644836, 1.4734992321624054]
    primitive_poses:
    - position: [-0.539128870468139, 0.6438345704862309, 0.9115716157806334]
      orientation: [0.0, 0.0, 0.6970567476375273, 0.7170159625649853]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.026155735272038138, 0.6822462518644836, 1.4734992321624054]
    primitive_poses:
    - position: [0.33723714260054943, 0.6190903505682658, 0.9115716157806334]
      orientation: [0.0, 0.0, 0.6970567476375273, 0.7170159625649853]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.026155735272038138, 0.19446901849486015, 0.5488600081076025]
    primitive_poses:
    - position: [-0.10094586393379476, 0.6314624605272484, 1.3738912278080349]
      orientation: [0.0, 0.0, 0.6970567476375273, 0.7170159625649853]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.026155735272038138, 0.19446901849486015, 0.5488600081076025]
    primitive_poses:
    - position: [-0.10094586393379476, 0.6314624605272484, 0.44925200375323193]
      orientation: [0.0, 0.0, 0.6970567476375273, 0.7170159625649853]
