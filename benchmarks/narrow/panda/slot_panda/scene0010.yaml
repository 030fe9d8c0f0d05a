fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.48684900316761043, -1.772018259390649, 0.03811994998839545, -2.256008139248132, 0.41024268980935014, 1.4440964180857787,
      1.756621197847272]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.0508214607043231, 0.414125634038779, 1.2669392243692472]
    primitive_poses:
    - position: [0.12456881291210281, 0.6519505062565607, 0.5561029227597614]
      orientation: [0.0, 0.0, 0.45032056607849924, 0.8928669485241012]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.0508214607043231, 0.414125634038779, 1.2669392243692472]
    primitive_poses:
    - position: [0.7779841282180507, 0.16895151166557984, 0.5561029227597614]
      orientation: [0.0, 0.0, 0.45032056607849924, 0.8928669485241012]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.0508214607043231, 0.3984256585282009, 0.47210762195946715]
    primitive_poses:
    - position: [0.4512764705650768, 0.4104510089610703, 0.9535187239646514]
      orientation: [0.0, 0.0, 0.45032056607849924, 0.8928669485241012]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.0508214607043231, 0.3984256585282009, 0.47210762195946715]
    primitive_poses:
    - position: [0.4512764705650768, 0.4104510089610703, 0.1586871215548713]
      orientation: [0.0, 0.0, 0.45032056607849924, 0.8928669485241012]
