fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.5449530087146415, -1.5251257653518997, 1.5730680879418524, -3.02463047926669, 1.426234068972072, 1.9999281738697785,
      2.8550581649035567]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.03494301954246097, 0.5819343433854871, 1.2760212764670504]
    primitive_poses:
    - position: [-0.7009458566846241, -0.25662144101309364, 0.5287052096604402]
      orientation: [0.0, 0.0, 0.9530389057901024, 0.30284788929494644]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.03494301954246097, 0.5819343433854871, 1.2760212764670504]
    primitive_poses:
    - position: [-0.1197747940527289, 0.5654891891012139, 0.5287052096604402]
      orientation: [0.0, 0.0, 0.9530389057901024, 0.30284788929494644]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.03494301954246097, 0.4248554520473181, 0.485878639972138]
    primitive_poses:
    - position: [-0.41036032536867645, 0.15443387404406012, 0.9237765279078964]
      orientation: [0.0, 0.0, 0.9530389057901024, 0.30284788929494644]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.03494301954246097, 0.4248554520473181, 0.485878639972138]
    primitive_poses:
    - position: [-0.41036032536867645, 0.15443387404406012, 0.13363389141298398]
      orientation: [0.0, 0.0, 0.9530389057901024, 0.30284788929494644]
