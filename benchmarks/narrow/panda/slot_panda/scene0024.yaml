fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.6283767457736196, 0.8920428583359905, -0.6659897787920286, -1.6779695487238218, 1.1732059736269018, 1.6197099421132692,
      -0.15579195259955292]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.023937240585100106, 0.3547009451544059, 1.239856979483353]
    primitive_poses:
    - position: [-0.10422734820759358, 0.567390396686927, 0.12366841735543621]
      orientation: [0.0, 0.0, 0.44200212375351733, 0.8970140035681607]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.023937240585100106, 0.3547009451544059, 1.239856979483353]
    primitive_poses:
    - position: [0.5381975494275546, 0.07378791706817331, 0.12366841735543621]
      orientation: [0.0, 0.0, 0.44200212375351733, 0.8970140035681607]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.023937240585100106, 0.4554553095195383, 0.4865329883154297]
    primitive_poses:
    - position: [0.2169851006099805, 0.3205891568775502, 0.5003304129393978]
      orientation: [0.0, 0.0, 0.44200212375351733, 0.8970140035681607]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.023937240585100106, 0.4554553095195383, 0.4865329883154297]
    primitive_poses:
    - position: [0.2169851006099805, 0.3205891568775502, -0.2529935782285254]
      orientation: [0.0, 0.0, 0.44200212375351733, 0.8970140035681607]
