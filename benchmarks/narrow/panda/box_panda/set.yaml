kind: box
robot:
  name: panda
  urdf: /work/shared/data/mbm/robots/panda/panda.urdf
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
hand:
  axis_tool: [0.0, 0.0, 1.0]
  tip_m: 0.0072
  length_m: 0.2192
  radius_m: 0.104
  center: [0.0, 0.0, 0.333]
  reach_m: 0.9689
options:
  kind: box
  count: 25
  seed: 0
  clearance_m: [0.02, 0.06]
  depth_hand: [0.5, 1.0]
  distance_reach: [0.35, 0.7]
  height_reach: [-0.35, 0.3]
  yaw_deg: 30.0
  max_tries: 300
  starts_per_goal: 6
  ik_restarts: 20
  check_step_rad: 0.008726646259971648
frame_note: 'obstacle frame O: origin at the opening''s centre, x away from the robot, z up'
problems:
- problem: '0001'
  tries: 2
  frame:
    position: [-0.435916, -0.170896, 0.264554]
    orientation: [-0.0, -0.0, -0.983668891, 0.179987534]
  dims: {half_width: 0.16305, half_height: 0.15502, thickness: 0.0181, depth: 0.13623, inner_depth: 0.19801, offset_y: 0.02252,
    offset_z: 0.00055}
- problem: '0002'
  tries: 1
  frame:
    position: [0.447912, -0.147907, 0.35725]
    orientation: [-0.0, 0.0, -0.266431723, 0.963853794]
  dims: {half_width: 0.1305, half_height: 0.13133, thickness: 0.01322, depth: 0.1146, inner_depth: 0.1679, offset_y: -0.0036,
    offset_z: 0.01065}
- problem: '0003'
  tries: 1
  frame:
    position: [0.347479, 0.336912, 0.440751]
    orientation: [0.0, 0.0, 0.552991513, 0.833186886]
  dims: {half_width: 0.15045, half_height: 0.13237, thickness: 0.02538, depth: 0.17443, inner_depth: 0.22162, offset_y: 0.00953,
    offset_z: 0.00802}
- problem: '0004'
  tries: 1
  frame:
    position: [-0.044517, 0.487117, 0.251669]
    orientation: [0.0, 0.0, 0.879715389, 0.475500614]
  dims: {half_width: 0.14136, half_height: 0.15702, thickness: 0.0367, depth: 0.131, inner_depth: 0.19355, offset_y: 0.01612,
    offset_z: -0.02183}
- problem: '0005'
  tries: 1
  frame:
    position: [-0.491366, 0.024385, 0.517124]
    orientation: [0.0, 0.0, 0.998966753, 0.045446954]
  dims: {half_width: 0.13841, half_height: 0.13211, thickness: 0.03426, depth: 0.13692, inner_depth: 0.20269, offset_y: 0.01507,
    offset_z: 0.00339}
- problem: '0006'
  tries: 1
  frame:
    position: [-0.393463, 0.099101, 0.46233]
    orientation: [-0.0, -0.0, -0.990539781, 0.137225878]
  dims: {half_width: 0.14071, half_height: 0.13434, thickness: 0.0187, depth: 0.17831, inner_depth: 0.23679, offset_y: 0.00047,
    offset_z: -0.01224}
- problem: '0007'
  tries: 1
  frame:
    position: [0.272456, 0.444923, 0.024469]
    orientation: [0.0, 0.0, 0.363123838, 0.931740886]
  dims: {half_width: 0.12943, half_height: 0.1356, thickness: 0.03116, depth: 0.14778, inner_depth: 0.20601, offset_y: 0.00718,
    offset_z: 0.01207}
- problem: 0008
  tries: 1
  frame:
    position: [-0.378945, -0.401593, 0.511104]
    orientation: [-0.0, -0.0, -0.969205181, 0.246254579]
  dims: {half_width: 0.15296, half_height: 0.14795, thickness: 0.02004, depth: 0.16383, inner_depth: 0.22184, offset_y: 0.01859,
    offset_z: -0.01789}
- problem: 0009
  tries: 1
  frame:
    position: [-0.331408, -0.365847, 0.260148]
    orientation: [-0.0, -0.0, -0.811048938, 0.584978307]
  dims: {half_width: 0.14829, half_height: 0.15904, thickness: 0.03125, depth: 0.18088, inner_depth: 0.23769, offset_y: -0.00023,
    offset_z: -0.02611}
- problem: '0010'
  tries: 1
  frame:
    position: [-0.257244, 0.317296, 0.42672]
    orientation: [0.0, 0.0, 0.863982328, 0.503522132]
  dims: {half_width: 0.14222, half_height: 0.1408, thickness: 0.01849, depth: 0.20718, inner_depth: 0.26219, offset_y: 0.00775,
    offset_z: -0.0105}
- problem: '0011'
  tries: 1
  frame:
    position: [0.539003, -0.154888, 0.217732]
    orientation: [-0.0, 0.0, -0.22874816, 0.973485634]
  dims: {half_width: 0.13894, half_height: 0.15399, thickness: 0.03448, depth: 0.17872, inner_depth: 0.24594, offset_y: -0.00679,
    offset_z: 0.02349}
- problem: '0012'
  tries: 1
  frame:
    position: [0.233682, 0.370674, 0.072471]
    orientation: [0.0, 0.0, 0.391545466, 0.920158762]
  dims: {half_width: 0.12419, half_height: 0.16035, thickness: 0.01091, depth: 0.10526, inner_depth: 0.15593, offset_y: 0.00977,
    offset_z: 0.02218}
- problem: '0013'
  tries: 2
  frame:
    position: [-0.40637, 0.333121, 0.540265]
    orientation: [0.0, 0.0, 0.88762444, 0.460567968]
  dims: {half_width: 0.13778, half_height: 0.15345, thickness: 0.02675, depth: 0.17238, inner_depth: 0.20664, offset_y: -0.00188,
    offset_z: 0.00529}
- problem: '0014'
  tries: 1
  frame:
    position: [-0.343282, -0.363045, 0.126397]
    orientation: [-0.0, -0.0, -0.94328141, 0.331994249]
  dims: {half_width: 0.16369, half_height: 0.14231, thickness: 0.01964, depth: 0.16655, inner_depth: 0.22483, offset_y: 0.01906,
    offset_z: 0.00559}
- problem: '0015'
  tries: 1
  frame:
    position: [0.622005, -0.223983, 0.414587]
    orientation: [-0.0, 0.0, -0.174575616, 0.98464377]
  dims: {half_width: 0.12419, half_height: 0.13659, thickness: 0.03156, depth: 0.15088, inner_depth: 0.21707, offset_y: -0.00628,
    offset_z: 0.01385}
- problem: '0016'
  tries: 3
  frame:
    position: [0.25613, -0.622014, 0.46911]
    orientation: [-0.0, 0.0, -0.539787558, 0.841801278]
  dims: {half_width: 0.13552, half_height: 0.13678, thickness: 0.02411, depth: 0.17189, inner_depth: 0.20734, offset_y: 0.01477,
    offset_z: 0.01396}
- problem: '0017'
  tries: 1
  frame:
    position: [-0.359035, -0.403398, 0.012538]
    orientation: [-0.0, -0.0, -0.886742856, 0.462263029]
  dims: {half_width: 0.15496, half_height: 0.14894, thickness: 0.02173, depth: 0.11032, inner_depth: 0.15131, offset_y: -0.00778,
    offset_z: -0.01497}
- problem: 0018
  tries: 1
  frame:
    position: [-0.245752, -0.411229, 0.589762]
    orientation: [-0.0, -0.0, -0.791256469, 0.611484424]
  dims: {half_width: 0.15532, half_height: 0.12616, thickness: 0.01014, depth: 0.13324, inner_depth: 0.19366, offset_y: 0.01184,
    offset_z: -0.00444}
- problem: 0019
  tries: 1
  frame:
    position: [-0.363699, 0.511858, 0.579254]
    orientation: [0.0, 0.0, 0.772286549, 0.635274339]
  dims: {half_width: 0.14211, half_height: 0.1503, thickness: 0.02881, depth: 0.16126, inner_depth: 0.18863, offset_y: 0.01279,
    offset_z: 0.00046}
- problem: '0020'
  tries: 1
  frame:
    position: [-0.473697, 0.292002, 0.440452]
    orientation: [0.0, 0.0, 0.881355307, 0.472454043]
  dims: {half_width: 0.13608, half_height: 0.15532, thickness: 0.01508, depth: 0.16373, inner_depth: 0.21369, offset_y: 0.0071,
    offset_z: 0.01529}
- problem: '0021'
  tries: 1
  frame:
    position: [-0.395017, 0.468251, 0.043301]
    orientation: [0.0, 0.0, 0.906785354, 0.421592601]
  dims: {half_width: 0.13891, half_height: 0.16019, thickness: 0.01525, depth: 0.15551, inner_depth: 0.19774, offset_y: 0.01183,
    offset_z: 0.00939}
- problem: '0022'
  tries: 3
  frame:
    position: [0.001499, -0.465755, 0.557576]
    orientation: [-0.0, 0.0, -0.522716577, 0.852506528]
  dims: {half_width: 0.15969, half_height: 0.13716, thickness: 0.03043, depth: 0.12287, inner_depth: 0.17254, offset_y: -0.00646,
    offset_z: 0.00314}
- problem: '0023'
  tries: 2
  frame:
    position: [-0.318928, -0.465998, 0.623406]
    orientation: [-0.0, -0.0, -0.831984693, 0.554798586]
  dims: {half_width: 0.14319, half_height: 0.16149, thickness: 0.03645, depth: 0.18197, inner_depth: 0.23013, offset_y: 0.0089,
    offset_z: 0.00745}
- problem: '0024'
  tries: 1
  frame:
    position: [0.347878, -0.173686, 0.156203]
    orientation: [-0.0, 0.0, -0.45624037, 0.889856576]
  dims: {half_width: 0.15204, half_height: 0.12755, thickness: 0.03191, depth: 0.11014, inner_depth: 0.14185, offset_y: 0.00699,
    offset_z: -0.00627}
- problem: '0025'
  tries: 1
  frame:
    position: [0.402454, 0.205608, 0.062156]
    orientation: [0.0, 0.0, 0.030166644, 0.999544883]
  dims: {half_width: 0.1553, half_height: 0.14799, thickness: 0.02373, depth: 0.16189, inner_depth: 0.22799, offset_y: 0.01821,
    offset_z: -0.00733}
provenance:
  created: '2026-12-17T14:12:30+00:00'
  command: .venv/bin/pickplace bench narrow --robot-dir /work/shared/data/mbm/robots/panda --kind all --count 25 --seed 0
    --out benchmarks/narrow/panda
  versions: {pickplace: 0.1.0, python: 3.11.7, numpy: 2.4.6, opencv: 5.1.0, pinocchio: 4.1.0, ompl: '?', scipy: 1.17.1}
  inputs:
    urdf: {path: /work/shared/data/mbm/robots/panda/panda.urdf, sha256: f5853b4ff48619cc6980a470f5793d45b03afd45e32207b4e2f8cf6809ff7d17}
