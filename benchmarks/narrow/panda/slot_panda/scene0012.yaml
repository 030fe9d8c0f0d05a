fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [2.091036935415955, 0.9681257373709583, 1.3707704787952897, -1.6100229205033607, -0.7717528430469746, 1.056329288638212,
      -2.0290756237839185]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.04606594971623079, 0.35867494920726, 1.1575029418809926]
    primitive_poses:
    - position: [-0.8139885653262751, 0.39277688888838924, 0.3924929127174779]
      orientation: [0.0, 0.0, 0.7997250194222385, 0.600366465844071]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.04606594971623079, 0.35867494920726, 1.1575029418809926]
    primitive_poses:
    - position: [-0.006170524456003357, 0.6275875067854225, 0.3924929127174779]
      orientation: [0.0, 0.0, 0.7997250194222385, 0.600366465844071]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.04606594971623079, 0.4825776962166165, 0.4476788949924748]
    primitive_poses:
    - position: [-0.4100795448911392, 0.5101821978369059, 0.7474049361617368]
      orientation: [0.0, 0.0, 0.7997250194222385, 0.600366465844071]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.04606594971623079, 0.4825776962166165, 0.4476788949924748]
    primitive_poses:
    - position: [-0.4100795448911392, 0.5101821978369059, 0.03758088927321901]
      orientation: [0.0, 0.0, 0.7997250194222385, 0.600366465844071]
