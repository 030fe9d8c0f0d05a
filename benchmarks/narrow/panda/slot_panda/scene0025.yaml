fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.32121013766771367, -1.3855455437994173, -1.8755647088536869, -1.7582598272131686, 0.5945199101320076, 0.9395639491666461,
      0.7865059768114355]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.6144791075188437, 1.4452832481035605]
    primitive_poses:
    - position: [-0.7027275266124755, -0.20998022900969604, 0.3632864361184595]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.6144791075188437, 1.4452832481035605]
    primitive_poses:
    - position: [-0.09131347528009465, 0.4488662592614522, 0.3632864361184595]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.2843567157959035, 0.4458808547768142]
    primitive_poses:
    - position: [-0.39702050094628505, 0.11944301512587804, 0.8629876327818327]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03263694193090857, 0.2843567157959035, 0.4458808547768142]
    primitive_poses:
    - position: [-0.39702050094628505, 0.11944301512587804, -0.13641476054491358]
      orientation: [0.0, 0.0, 0.9308597667273253, 0.3653766477052819]
