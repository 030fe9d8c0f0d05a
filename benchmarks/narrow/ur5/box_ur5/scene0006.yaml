fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.6044056534347922, -3.1393674047051685, 1.5108906484013758, 0.7205595760580086, 0.9144768845189523, 0.08273546433177618]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.018701572605474004, 0.25561087743241695, 0.24286043453015588]
    primitive_poses:
    - position: [-0.6773305140964485, 0.019134356615609166, 1.133027392928133]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2851886715236217, 0.25561087743241695, 0.018701572605474018]
    primitive_poses:
    - position: [-0.5311079314735688, 0.0604414558880765, 1.020947961965792]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2851886715236217, 0.25561087743241695, 0.018701572605474018]
    primitive_poses:
    - position: [-0.5311079314735688, 0.0604414558880765, 1.245106823890474]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2851886715236217, 0.018701572605474004, 0.20545728931920784]
    primitive_poses:
    - position: [-0.4989053966370094, -0.05355197124040542, 1.133027392928133]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2851886715236217, 0.018701572605474004, 0.20545728931920784]
    primitive_poses:
    - position: [-0.5633104663101283, 0.1744348830165584, 1.133027392928133]
      orientation: [-0.0, -0.0, -0.9905397813286079, 0.13722587804592024]
