fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-2.404322909685067, 0.10079835505577352, -0.3455554300943384, -2.6765226089917746, 2.0234623827973324, 0.4253994799873801,
      -2.2952533580220265]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.019644880173961154, 0.3666680056382157, 0.3239071269524013]
    primitive_poses:
    - position: [-0.5262074516463755, -0.5100139994851312, 0.12639731464197557]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2248299438418885, 0.3666680056382157, 0.019644880173961154]
    primitive_poses:
    - position: [-0.43091609914313783, -0.43345328480391304, -0.025733808747244513]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2248299438418885, 0.3666680056382157, 0.019644880173961154]
    primitive_poses:
    - position: [-0.43091609914313783, -0.43345328480391304, 0.27852843803119565]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2248299438418885, 0.019644880173961154, 0.284617366604479]
    primitive_poses:
    - position: [-0.3222409478125008, -0.5687158956208276, 0.12639731464197557]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2248299438418885, 0.019644880173961154, 0.284617366604479]
    primitive_poses:
    - position: [-0.539591250473775, -0.29819067398699856, 0.12639731464197557]
      orientation: [-0.0, -0.0, -0.9432814099617443, 0.33199424937878647]
