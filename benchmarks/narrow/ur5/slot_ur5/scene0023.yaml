fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.28573640329273414, -1.3078453686066445, -2.566283088870154, 0.25231045680088027, 0.6003072704832948, 2.199798016555226]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.029378338016505322, 0.7650732022242651, 1.4097139005921484]
    primitive_poses:
    - position: [-0.5119285783772074, -0.6376990692066704, 0.8129667412531592]
      orientation: [-0.0, -0.0, -0.9984230603082589, 0.05613726609562259]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.029378338016505322, 0.7650732022242651, 1.4097139005921484]
    primitive_poses:
    - position: [-0.6201420793155428, 0.32156828037097984, 0.8129667412531592]
      orientation: [-0.0, -0.0, -0.9984230603082589, 0.05613726609562259]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.029378338016505322, 0.20027855219018711, 0.546080849398459]
    primitive_poses:
    - position: [-0.5660353288463751, -0.15806539441784528, 1.2447832668500038]
      orientation: [-0.0, -0.0, -0.9984230603082589, 0.05613726609562259]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.029378338016505322, 0.20027855219018711, 0.546080849398459]
    primitive_poses:
    - position: [-0.5660353288463751, -0.15806539441784528, 0.38115021565631446]
      orientation: [-0.0, -0.0, -0.9984230603082589, 0.05613726609562259]
