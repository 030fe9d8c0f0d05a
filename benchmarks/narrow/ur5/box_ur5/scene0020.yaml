fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.1434155782189048, 0.07404041391610133, 1.830069465594092, -0.11763544090882251, 1.6739089132411444, 0.8213826300551766]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.015076997347488408, 0.23909138797782467, 0.27758004189524493]
    primitive_poses:
    - position: [-0.6213584301223227, 0.5136942797081587, 1.1111255565810854]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.25828814275774314, 0.23909138797782467, 0.015076997347488436]
    primitive_poses:
    - position: [-0.5456944646730053, 0.3998650686563696, 0.9798740343072071]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.25828814275774314, 0.23909138797782467, 0.015076997347488436]
    primitive_poses:
    - position: [-0.5456944646730053, 0.3998650686563696, 1.2423770788549637]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.25828814275774314, 0.015076997347488436, 0.24742604720026806]
    primitive_poses:
    - position: [-0.638974029652953, 0.3378607578423469, 1.1111255565810854]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.25828814275774314, 0.015076997347488436, 0.24742604720026806]
    primitive_poses:
    - position: [-0.45241489969305765, 0.4618693794703923, 1.1111255565810854]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
