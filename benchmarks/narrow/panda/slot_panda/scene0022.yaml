fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-1.0037351436384438, -1.1121107848192053, -1.6109986555528086, -2.0455064447376152, -2.9259644180901643, 3.7113766155802357,
      -1.8219025823447104]
name: narrow_slot
world:
  collision_objects:
  - id: wall_left
    primitives:
    - type: box
      dimensions: [0.05108118010192307, 0.49083579833569607, 1.1081026647936023]
    primitive_poses:
    - position: [-0.564332795359604, 0.3668904033872321, 0.44468702455793974]
      orientation: [0.0, 0.0, 0.7659086948118727, 0.6429493535353881]
  - id: wall_right
    primitives:
    - type: box
      dimensions: [0.05108118010192307, 0.49083579833569607, 1.1081026647936023]
    primitive_poses:
    - position: [0.37928508009468664, 0.5328648254642312, 0.44468702455793974]
      orientation: [0.0, 0.0, 0.7659086948118727, 0.6429493535353881]
  - id: wall_top
    primitives:
    - type: box
      dimensions: [0.05108118010192307, 0.4672676426667163, 0.40580942049476054]
    primitive_poses:
    - position: [-0.0925238576324587, 0.44987761442573165, 0.7958336467073606]
      orientation: [0.0, 0.0, 0.7659086948118727, 0.6429493535353881]
  - id: wall_bottom
    primitives:
    - type: box
      dimensions: [0.05108118010192307, 0.4672676426667163, 0.40580942049476054]
    primitive_poses:
    - position: [-0.0925238576324587, 0.44987761442573165, 0.09354040240851885]
      orientation: [0.0, 0.0, 0.7659086948118727, 0.6429493535353881]
