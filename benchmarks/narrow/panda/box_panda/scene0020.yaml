fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.8699156420033217, 1.740413127963809, -1.1979749851811292, -2.097161340343292, 0.8036682260247785, 1.4603072732012696,
      -1.7040099319229034]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.015076997347488436, 0.30230544035850376, 0.34079409427592405]
    primitive_poses:
    - position: [-0.5961639177327357, 0.47624108374771673, 0.440451719290847]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2136902386221881, 0.30230544035850376, 0.015076997347488436]
    primitive_poses:
    - position: [-0.5328440802740085, 0.3809824345472279, 0.27759317082662915]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2136902386221881, 0.30230544035850376, 0.015076997347488436]
    primitive_poses:
    - position: [-0.5328440802740085, 0.3809824345472279, 0.6033102677550648]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2136902386221881, 0.015076997347488436, 0.3106400995809472]
    primitive_poses:
    - position: [-0.6524459689676134, 0.30148128462123275, 0.440451719290847]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2136902386221881, 0.015076997347488436, 0.3106400995809472]
    primitive_poses:
    - position: [-0.41324219158040354, 0.460483584473223, 0.440451719290847]
      orientation: [0.0, 0.0, 0.8813553069605233, 0.4724540431539576]
