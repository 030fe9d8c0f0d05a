fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.93710703355606, -1.400796285278348, 0.8735697271282556, -1.2572749733692423, 0.2842704006202277, 0.6329688155273938,
      -0.0102407174609049]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.02173073484405519, 0.35337402230893344, 0.34133535172552454]
    primitive_poses:
    - position: [-0.45190364404032324, -0.5363564115473567, 0.01253824904045625]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.15131483976763543, 0.35337402230893344, 0.02173073484405519]
    primitive_poses:
    - position: [-0.40235846508424356, -0.4654235703143807, -0.14726405940027842]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.15131483976763543, 0.35337402230893344, 0.02173073484405519]
    primitive_poses:
    - position: [-0.40235846508424356, -0.4654235703143807, 0.17234055748119093]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.15131483976763543, 0.02173073484405519, 0.29787388203741416]
    primitive_poses:
    - position: [-0.26641508306758965, -0.5603773191398066, 0.01253824904045625]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.15131483976763543, 0.02173073484405519, 0.29787388203741416]
    primitive_poses:
    - position: [-0.5383018471008975, -0.3704698214889548, 0.01253824904045625]
      orientation: [-0.0, -0.0, -0.8867428557581476, 0.4622630287638034]
