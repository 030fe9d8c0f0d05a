fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.0865434881038286, -0.11491192278280692, 2.9599444281468603, -1.8065454256608902, 2.8470424131022027, 2.724744063394716,
      -1.7503334622083178]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.0101444141139794, 0.3309254219594497, 0.2726057433779371]
    primitive_poses:
    - position: [-0.2958683660912843, -0.6035423588858094, 0.5897615297472112]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.19366361378131705, 0.3309254219594497, 0.0101444141139794]
    primitive_poses:
    - position: [-0.27017086419470054, -0.5049316776442849, 0.45853086511523233]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.19366361378131705, 0.3309254219594497, 0.0101444141139794]
    primitive_poses:
    - position: [-0.27017086419470054, -0.5049316776442849, 0.72099219437919]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.19366361378131705, 0.0101444141139794, 0.2523169151499783]
    primitive_poses:
    - position: [-0.11496385866283124, -0.5453779281802642, 0.5897615297472112]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.19366361378131705, 0.0101444141139794, 0.2523169151499783]
    primitive_poses:
    - position: [-0.4253778697265699, -0.4644854271083056, 0.5897615297472112]
      orientation: [-0.0, -0.0, -0.7912564686871507, 0.6114844239723036]
