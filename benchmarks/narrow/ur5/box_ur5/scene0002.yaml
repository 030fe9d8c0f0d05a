fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-1.4477553279981954, 0.05027092139741785, -2.1494683797771215, -1.0386251153460313, 2.895636247058403, -2.6558577287460103]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.013224717774554084, 0.22424193707498286, 0.22590373195343438]
    primitive_poses:
    - position: [0.6773096616488768, -0.2850929974713511, 1.0278350500697158]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2601844996446583, 0.22424193707498286, 0.013224717774554098]
    primitive_poses:
    - position: [0.5600132421930359, -0.21488117492495967, 0.9214955429802756]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2601844996446583, 0.22424193707498286, 0.013224717774554098]
    primitive_poses:
    - position: [0.5600132421930359, -0.21488117492495967, 1.134174557159156]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2601844996446583, 0.013224717774554084, 0.1994542964043262]
    primitive_poses:
    - position: [0.6142027230584076, -0.12435180469704508, 1.0278350500697158]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2601844996446583, 0.013224717774554084, 0.1994542964043262]
    primitive_poses:
    - position: [0.5058237613276642, -0.30541054515287425, 1.0278350500697158]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
