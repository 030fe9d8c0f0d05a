fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.5298723153011942, 1.242546301758859, -1.4735849391123377, -0.3222501831066979, 2.004289079677413, -0.43813611428654153]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.012541649212013617, 0.2400839194498428, 0.2343411869549109]
    primitive_poses:
    - position: [-0.5787736992350707, -0.5760750518035946, 1.1594984216223032]
      orientation: [-0.0, -0.0, -0.9606251920077343, 0.27784751299967275]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2492368951461605, 0.2400839194498428, 0.012541649212013645]
    primitive_poses:
    - position: [-0.46809353185442176, -0.5062044419582337, 1.0485986527508546]
      orientation: [-0.0, -0.0, -0.9606251920077343, 0.27784751299967275]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2492368951461605, 0.2400839194498428, 0.012541649212013645]
    primitive_poses:
    - position: [-0.46809353185442176, -0.5062044419582337, 1.2703981904937518]
      orientation: [-0.0, -0.0, -0.9606251920077343, 0.27784751299967275]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2492368951461605, 0.01254164921201363, 0.20925788853088362]
    primitive_poses:
    - position: [-0.4073608341992534, -0.6024094866376695, 1.1594984216223032]
      orientation: [-0.0, -0.0, -0.9606251920077343, 0.27784751299967275]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2492368951461605, 0.01254164921201363, 0.20925788853088362]
    primitive_poses:
    - position: [-0.5288262295095901, -0.4099993972787979, 1.1594984216223032]
      orientation: [-0.0, -0.0, -0.9606251920077343, 0.27784751299967275]
