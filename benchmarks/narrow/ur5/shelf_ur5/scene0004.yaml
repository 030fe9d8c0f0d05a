fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: ur5_robotiq85
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [-0.7504951562357891, 0.47437965678089233, -1.9801236744794595, -1.0992721469850477, 2.4017239693013677, 2.6363450347539237]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.28439925130320903, 0.7260499180661438, 0.019347994756285902]
    primitive_poses:
    - position: [0.48682011314478024, -0.18667461018980802, 0.9234463715433519]
      orientation: [0.0, 0.0, -0.1156312969224025, 0.9932922043246102]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.019347994756285902, 0.7260499180661438, 0.2510289830203628]
    primitive_poses:
    - position: [0.6158018479282095, -0.21711724873400812, 0.7882578826550275]
      orientation: [0.0, 0.0, -0.1156312969224025, 0.9932922043246102]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.5224797359075957, 1.202210887274917, 0.02962605243176869]
    primitive_poses:
    - position: [0.37096314901483673, -0.15932971761444975, 0.6479303649289617]
      orientation: [0.0, 0.0, -0.1156312969224025, 0.9932922043246102]
