# pickplace workcell: a UR5 on a table, watched by a stereo rig on a stand about 1 m away.
# Every pose is in the WORLD frame, as {xyz: [m], rpy_deg: [roll, pitch, yaw]} (URDF convention,
# R = Rz(yaw) Ry(pitch) Rx(roll)), {xyz, quat_xyzw}, {look_at: {eye, target, up}} or {matrix: 16 numbers}.
# pickplace converts everything into the robot BASE frame on loading.
name: ur5_table

robot:
  name: ur5                      # example-robot-data name (ur5, ur10, ur3, panda), or lab6r;
                                 # or `urdf: path/to/robot.urdf` + `srdf:` + `package_dirs: [...]`
  base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}   # robot base in the world frame
  tool:
    link: tool0                  # link the tool (TCP) frame hangs from
    offset: {xyz: [0, 0, 0.15]}  # TCP 15 cm beyond the flange, z along the approach direction
    collision:                   # gripper geometry, poses in the TCP frame (checked against the world)
      - {type: cylinder, radius: 0.045, height: 0.10, pose: {xyz: [0, 0, -0.10]}}
      - {type: box, size: [0.012, 0.02, 0.045], pose: {xyz: [0.047, 0, -0.0275]}}
      - {type: box, size: [0.012, 0.02, 0.045], pose: {xyz: [-0.047, 0, -0.0275]}}
  gripper: {max_opening_m: 0.085, finger_depth_m: 0.03}
  limits_deg:                    # narrower than the URDF's +-360 deg (as a cell is usually configured)
    shoulder_pan_joint: [-180, 180]
    shoulder_lift_joint: [-180, 0]
    wrist_1_joint: [-270, 90]
    wrist_2_joint: [-180, 180]
    wrist_3_joint: [-180, 180]
  home: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]   # radians, in the model's joint order

obstacles:                       # box: size [x, y, z]; cylinder: radius, height (axis z);
                                 # sphere: radius; mesh: file (relative to this YAML), scale
  - {name: table, type: box, size: [1.4, 1.4, 0.05], pose: {xyz: [0.35, 0.0, -0.0255]},
     color_bgr: [150, 160, 170]}
  - {name: floor_guard, type: box, size: [3.0, 3.0, 0.02], pose: {xyz: [0.5, 0.0, -0.80]}}
  - {name: camera_stand, type: cylinder, radius: 0.03, height: 1.5, pose: {xyz: [1.25, -0.45, -0.05]}}
  # bin A: 24 x 20 cm, 8 cm walls
  - {name: bin_a_floor, type: box, size: [0.24, 0.20, 0.01], pose: {xyz: [0.30, 0.45, 0.005]}, color_bgr: [60, 60, 60]}
  - {name: bin_a_wall_n, type: box, size: [0.24, 0.01, 0.08], pose: {xyz: [0.30, 0.545, 0.04]}, color_bgr: [60, 60, 60]}
  - {name: bin_a_wall_s, type: box, size: [0.24, 0.01, 0.08], pose: {xyz: [0.30, 0.355, 0.04]}, color_bgr: [60, 60, 60]}
  - {name: bin_a_wall_e, type: box, size: [0.01, 0.20, 0.08], pose: {xyz: [0.415, 0.45, 0.04]}, color_bgr: [60, 60, 60]}
  - {name: bin_a_wall_w, type: box, size: [0.01, 0.20, 0.08], pose: {xyz: [0.185, 0.45, 0.04]}, color_bgr: [60, 60, 60]}
  # bin B
  - {name: bin_b_floor, type: box, size: [0.24, 0.20, 0.01], pose: {xyz: [-0.10, 0.50, 0.005]}, color_bgr: [60, 60, 60]}
  - {name: bin_b_wall_n, type: box, size: [0.24, 0.01, 0.08], pose: {xyz: [-0.10, 0.595, 0.04]}, color_bgr: [60, 60, 60]}
  - {name: bin_b_wall_s, type: box, size: [0.24, 0.01, 0.08], pose: {xyz: [-0.10, 0.405, 0.04]}, color_bgr: [60, 60, 60]}
  - {name: bin_b_wall_e, type: box, size: [0.01, 0.20, 0.08], pose: {xyz: [0.015, 0.50, 0.04]}, color_bgr: [60, 60, 60]}
  - {name: bin_b_wall_w, type: box, size: [0.01, 0.20, 0.08], pose: {xyz: [-0.215, 0.50, 0.04]}, color_bgr: [60, 60, 60]}

stereo:                          # nominal rig model, used by the simulator and calibration-pose planning
  image_size: [1280, 720]
  left:  {fx: 1100.0, fy: 1100.0, cx: 642.0, cy: 358.0, dist: [-0.12, 0.09, 0.0004, -0.0003, -0.02]}
  right: {fx: 1104.0, fy: 1103.0, cx: 636.0, cy: 362.0, dist: [-0.11, 0.08, -0.0003, 0.0002, -0.015]}
  baseline_m: 0.12               # right camera centre along +x of the left camera
  right_rpy_deg: [0.3, -0.8, 0.2]   # small rotation of the right camera relative to the left
  pose:                          # left camera optical frame (x right, y down, z forward)
    look_at: {eye: [1.20, -0.35, 0.75], target: [0.42, 0.0, 0.0], up: [0, 0, 1]}

marker:                          # calibration chessboard on the tool (inner corners cols x rows)
  cols: 8                        # one odd and one even count of squares: no 180-degree ambiguity
  rows: 5
  square_m: 0.02
  margin_m: 0.02                 # white border around the squares
  # board frame: origin at the first inner corner, x along columns, y along rows, z into the board.
  # The printed face looks along the tool's +z; the board centre sits on the tool axis.
  T_tool_board: {xyz: [-0.07, 0.04, 0.005], rpy_deg: [180, 0, 0]}

table:                           # objects rest on the top face of this box obstacle
  obstacle: table
  region_x: [0.30, 0.62]         # base-frame region where objects may appear
  region_y: [-0.40, 0.10]

objects:                         # object frame: origin at the centre, z up; hsv in OpenCV units
  - name: red_box
    shape: box
    size: [0.08, 0.06, 0.04]
    color_bgr: [40, 40, 200]
    hsv: {lower: [170, 120, 50], upper: [8, 255, 255]}   # lower hue > upper hue: wraps through 0
    texture: {image: textures/red_box.png, size_m: [0.08, 0.06]}  # on the top face
    grasp: {top: true, side: false}
  - name: green_box
    shape: box
    size: [0.07, 0.05, 0.05]
    color_bgr: [60, 180, 40]
    hsv: {lower: [50, 120, 50], upper: [70, 255, 255]}
    texture: {image: textures/green_box.png, size_m: [0.07, 0.05]}
    grasp: {top: true, side: true}
  - name: blue_can
    shape: cylinder
    radius: 0.03
    height: 0.10
    color_bgr: [200, 90, 20]
    hsv: {lower: [100, 150, 60], upper: [120, 255, 255]}
    grasp: {top: true, side: true}

places:                          # pose of the placed object's frame (centre) in the world
  - {name: bin_a, pose: {xyz: [0.30, 0.45, 0.06], rpy_deg: [0, 0, 0]}}
  - {name: bin_b, pose: {xyz: [-0.10, 0.50, 0.06], rpy_deg: [0, 0, 90]}}
