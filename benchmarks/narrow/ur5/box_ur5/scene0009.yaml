fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [2.33633702718453, -2.834130307464205, -1.4102576285721724, 2.9581366449475404, -2.6443718810786585, -2.5100587574381183]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.02082863187239825, 0.27997411446200554, 0.26965512476615866]
    primitive_poses:
    - position: [-0.7199888820598644, -0.5287941796451978, 0.7318146924391291]
      orientation: [-0.0, -0.0, -0.923460721365745, 0.38369297113011863]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.23764710204053374, 0.27997411446200554, 0.020828631872398223]
    primitive_poses:
    - position: [-0.6288038891833444, -0.43720966496304103, 0.6074014459922489]
      orientation: [-0.0, -0.0, -0.923460721365745, 0.38369297113011863]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.23764710204053374, 0.27997411446200554, 0.020828631872398223]
    primitive_poses:
    - position: [-0.6288038891833444, -0.43720966496304103, 0.8562279388860093]
      orientation: [-0.0, -0.0, -0.923460721365745, 0.38369297113011863]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.23764710204053374, 0.020828631872398223, 0.2279978610213622]
    primitive_poses:
    - position: [-0.5369820655415273, -0.5286309315794097, 0.7318146924391291]
      orientation: [-0.0, -0.0, -0.923460721365745, 0.38369297113011863]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.23764710204053374, 0.020828631872398223, 0.2279978610213622]
    primitive_poses:
    - position: [-0.7206257128251615, -0.34578839834667247, 0.7318146924391291]
      orientation: [-0.0, -0.0, -0.923460721365745, 0.38369297113011863]
