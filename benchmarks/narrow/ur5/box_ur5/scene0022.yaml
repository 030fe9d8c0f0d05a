fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.584370088904907, -2.474005400155266, -1.5691430198771044, -0.36797259527978343, -0.6806775255001919, -2.3332709411375694]
name: narrow_box
world:
  collision_objects:
  - id: box_back
    primitives:
    - type: box
      dimensions: [0.026750384953470818, 0.2751079274363709, 0.25468824847600036]
    primitive_poses:
    - position: [-0.026495494782138772, -0.8280111164199674, 0.7369472186145682]
      orientation: [0.0, 0.0, -0.6991678481361939, 0.7149575652670613]
  - id: box_bottom
    primitives:
    - type: box
      dimensions: [0.2754335875631547, 0.2751079274363709, 0.026750384953470832]
    primitive_poses:
    - position: [-0.029869173390256434, -0.676956799685452, 0.6229782868533035]
      orientation: [0.0, 0.0, -0.6991678481361939, 0.7149575652670613]
  - id: box_top
    primitives:
    - type: box
      dimensions: [0.2754335875631547, 0.2751079274363709, 0.026750384953470832]
    primitive_poses:
    - position: [-0.029869173390256434, -0.676956799685452, 0.850916150375833]
      orientation: [0.0, 0.0, -0.6991678481361939, 0.7149575652670613]
  - id: box_left
    primitives:
    - type: box
      dimensions: [0.2754335875631547, 0.026750384953470818, 0.2011874785690587]
    primitive_poses:
    - position: [0.09427863820009463, -0.6741840565738261, 0.7369472186145682]
      orientation: [0.0, 0.0, -0.6991678481361939, 0.7149575652670613]
  - id: box_right
    primitives:
    - type: box
      dimensions: [0.2754335875631547, 0.026750384953470818, 0.2011874785690587]
    primitive_poses:
    - position: [-0.1540169849806075, -0.679729542797078, 0.7369472186145682]
      orientation: [0.0, 0.0, -0.6991678481361939, 0.7149575652670613]
