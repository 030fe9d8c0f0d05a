fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-2.463269487885673, -2.479613705558445, -2.4590589949366546, 1.1995829186117108, 2.5847487776549536, 1.0818814638036753]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.035930973348975145, 0.5740540913376135, 1.1661957063485973]
    primitive_poses:
    - position: [-0.6930187627697771, -0.05746064838440229, 1.0378043042402039]
      orientation: [0.0, 0.0, 0.9847419994811358, 0.1740206725015583]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.035930973348975145, 0.5740540913376135, 1.1661957063485973]
    primitive_poses:
    - position: [-0.33724131957691394, 0.917733764970768, 1.0378043042402039]
      orientation: [0.0, 0.0, 0.9847419994811358, 0.1740206725015583]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.035930973348975145, 0.4640122518813474, 0.4522253161582808]
    primitive_poses:
    - position: [-0.5151300411733455, 0.4301365582931828, 1.3947894993353622]
      orientation: [0.0, 0.0, 0.9847419994811358, 0.1740206725015583]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.035930973348975145, 0.4640122518813474, 0.4522253161582808]
    primitive_poses:
    - position: [-0.5151300411733455, 0.4301365582931828, 0.6808191091450456]
      orientation: [0.0, 0.0, 0.9847419994811358, 0.1740206725015583]
