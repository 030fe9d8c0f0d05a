# pickplace workcell: the 6R arm of the stereo-localization paper (robots/lab6r, built from its DH
# table) on a bench, with a stereo rig in front of it. Same format as ur5_table.yaml.
name: lab6r_bench

robot:
  name: lab6r
  base_pose: {xyz: [0, 0, 0]}
  tool:
    link: tool0
    offset: {xyz: [0, 0, 0.10]}
    collision:
      - {type: cylinder, radius: 0.035, height: 0.06, pose: {xyz: [0, 0, -0.07]}}
  gripper: {max_opening_m: 0.07, finger_depth_m: 0.025}
  home: [0.0, -0.85, 0.77, 1.42, -1.51, 0.0]

obstacles:
  - {name: bench, type: box, size: [1.2, 1.0, 0.04], pose: {xyz: [0.25, 0.0, -0.021]}, color_bgr: [120, 150, 170]}
  - {name: tray, type: box, size: [0.16, 0.16, 0.01], pose: {xyz: [0.05, 0.38, 0.005]}, color_bgr: [60, 60, 60]}

stereo:
  image_size: [1280, 720]
  left:  {fx: 1050.0, fy: 1050.0, cx: 640.0, cy: 360.0, dist: [-0.08, 0.05, 0.0, 0.0, 0.0]}
  baseline_m: 0.10
  pose:
    look_at: {eye: [1.05, -0.30, 0.70], target: [0.35, 0.0, 0.05], up: [0, 0, 1]}

marker:
  cols: 7
  rows: 4
  square_m: 0.02
  margin_m: 0.015
  T_tool_board: {xyz: [-0.06, 0.03, 0.005], rpy_deg: [180, 0, 0]}

table:
  obstacle: bench
  region_x: [0.30, 0.50]
  region_y: [-0.25, 0.15]

objects:
  - name: red_box
    shape: box
    size: [0.06, 0.045, 0.03]
    color_bgr: [40, 40, 200]
    hsv: {lower: [170, 120, 50], upper: [8, 255, 255]}
    texture: {image: textures/red_box.png, size_m: [0.06, 0.045]}
  - name: blue_box
    shape: box
    size: [0.05, 0.04, 0.04]
    color_bgr: [200, 90, 20]
    hsv: {lower: [100, 150, 60], upper: [120, 255, 255]}
    texture: {image: textures/blue_box.png, size_m: [0.05, 0.04]}

places:
  - {name: tray, pose: {xyz: [0.05, 0.38, 0.035]}}
