fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.7156923018273579, 2.399748848646511, 1.6108635056911607, 0.03052667394495889, 2.7877284228015284, -1.6238958182440286]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.03188489682951995, 0.31359738357922806, 0.321556210625424]
    primitive_poses:
    - position: [0.5434302165471595, 0.4238665373860198, 0.6899285814522599]
      orientation: [0.0, 0.0, 0.1762074653471253, 0.9843530510726025]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2638127230406805, 0.31359738357922806, 0.03188489682951995]
    primitive_poses:
    - position: [0.4047625429598286, 0.3725776799109031, 0.5450929245543079]
      orientation: [0.0, 0.0, 0.1762074653471253, 0.9843530510726025]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2638127230406805, 0.31359738357922806, 0.03188489682951995]
    primitive_poses:
    - position: [0.4047625429598286, 0.3725776799109031, 0.8347642383502119]
      orientation: [0.0, 0.0, 0.1762074653471253, 0.9843530510726025]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2638127230406805, 0.03188489682951996, 0.2577864169663841]
    primitive_poses:
    - position: [0.3558994118050736, 0.5046870123270096, 0.6899285814522599]
      orientation: [0.0, 0.0, 0.1762074653471253, 0.9843530510726025]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2638127230406805, 0.03188489682951996, 0.2577864169663841]
    primitive_poses:
    - position: [0.45362567411458354, 0.24046834749479662, 0.6899285814522599]
      orientation: [0.0, 0.0, 0.1762074653471253, 0.9843530510726025]
