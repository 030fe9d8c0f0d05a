fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.7201079869826229, -1.6973675663662784, -1.3729310284105178, -1.2407686374737843, 0.2027119141838773, 1.5022032923296194,
      -0.0795854461041101]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.013224717774554084, 0.287455989455662, 0.2891177843341135]
    primitive_poses:
    - position: [0.597646442458674, -0.23753629437677345, 0.3572501331314377]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.16789788954399454, 0.287455989455662, 0.013224717774554084]
    primitive_poses:
    - position: [0.5199422833907759, -0.19102378655341412, 0.219303599851658]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.16789788954399454, 0.287455989455662, 0.013224717774554084]
    primitive_poses:
    - position: [0.5199422833907759, -0.19102378655341412, 0.4951966664112174]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.16789788954399454, 0.013224717774554084, 0.26266834878500533]
    primitive_poses:
    - position: [0.5903652104804029, -0.07337469419784826, 0.3572501331314377]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.16789788954399454, 0.013224717774554084, 0.26266834878500533]
    primitive_poses:
    - position: [0.44951935630114875, -0.30867287890898, 0.3572501331314377]
      orientation: [0.0, 0.0, -0.26643172298239365, 0.9638537944048533]
