kind: box
robot:
  name: ur5
  urdf: /work/shared/data/mbm/robots/ur5/ur5.urdf
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
hand:
  axis_tool: [0.0, 0.0, 1.0]
  tip_m: 0.1941
  length_m: 0.2764
  radius_m: 0.0724
  center: [0.0, 0.0, 1.0036]
  reach_m: 0.9699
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
  tries: 1
  frame:
    position: [0.281047, 0.326819, 0.689929]
    orientation: [0.0, 0.0, 0.176207465, 0.984353051]
  dims: {half_width: 0.12491, half_height: 0.12889, thickness: 0.03188, depth: 0.02793, inner_depth: 0.26381, offset_y: 0.02285,
    offset_z: 0.01785}
- problem: '0002'
  tries: 1
  frame:
    position: [0.44839, -0.148065, 1.027835]
    orientation: [-0.0, 0.0, -0.266431723, 0.963853794]
  dims: {half_width: 0.0989, half_height: 0.09973, thickness: 0.01322, depth: 0.02, inner_depth: 0.26018, offset_y: -0.0036,
    offset_z: 0.01065}
- problem: '0003'
  tries: 1
  frame:
    position: [0.34785, 0.337272, 1.111425]
    orientation: [0.0, 0.0, 0.552991513, 0.833186886]
  dims: {half_width: 0.11884, half_height: 0.10076, thickness: 0.02538, depth: 0.03493, inner_depth: 0.26901, offset_y: 0.00953,
    offset_z: 0.00802}
- problem: '0004'
  tries: 1
  frame:
    position: [-0.044565, 0.487638, 0.922141]
    orientation: [0.0, 0.0, 0.879715389, 0.475500614]
  dims: {half_width: 0.10975, half_height: 0.12541, thickness: 0.0367, depth: 0.02, inner_depth: 0.26943, offset_y: 0.01612,
    offset_z: -0.02183}
- problem: '0005'
  tries: 1
  frame:
    position: [-0.491891, 0.024411, 1.18788]
    orientation: [0.0, 0.0, 0.998966753, 0.045446954]
  dims: {half_width: 0.1068, half_height: 0.1005, thickness: 0.03426, depth: 0.02, inner_depth: 0.27266, offset_y: 0.01507,
    offset_z: 0.00339}
- problem: '0006'
  tries: 1
  frame:
    position: [-0.393884, 0.099206, 1.133027]
    orientation: [-0.0, -0.0, -0.990539781, 0.137225878]
  dims: {half_width: 0.1091, half_height: 0.10273, thickness: 0.0187, depth: 0.03982, inner_depth: 0.28519, offset_y: 0.00047,
    offset_z: -0.01224}
- problem: '0007'
  tries: 1
  frame:
    position: [0.272748, 0.445398, 0.694698]
    orientation: [0.0, 0.0, 0.363123838, 0.931740886]
  dims: {half_width: 0.09783, half_height: 0.10399, thickness: 0.03116, depth: 0.02, inner_depth: 0.26512, offset_y: 0.00718,
    offset_z: 0.01207}
- problem: 0008
  tries: 1
  frame:
    position: [-0.37935, -0.402022, 1.181854]
    orientation: [-0.0, -0.0, -0.969205181, 0.246254579]
  dims: {half_width: 0.12135, half_height: 0.11635, thickness: 0.02004, depth: 0.02156, inner_depth: 0.26647, offset_y: 0.01859,
    offset_z: -0.01789}
- problem: 0009
  tries: 2
  frame:
    position: [-0.544967, -0.353005, 0.731815]
    orientation: [-0.0, -0.0, -0.923460721, 0.383692971]
  dims: {half_width: 0.11916, half_height: 0.114, thickness: 0.02083, depth: 0.02, inner_depth: 0.23765, offset_y: 0.00404,
    offset_z: -0.01099}
- problem: '0010'
  tries: 2
  frame:
    position: [-0.359576, -0.072516, 0.892127]
    orientation: [-0.0, -0.0, -0.99900439, 0.044611983]
  dims: {half_width: 0.1165, half_height: 0.107, thickness: 0.01604, depth: 0.02616, inner_depth: 0.2456, offset_y: 0.01601,
    offset_z: 0.01336}
- problem: '0011'
  tries: 1
  frame:
    position: [0.539579, -0.155053, 0.888167]
    orientation: [-0.0, 0.0, -0.22874816, 0.973485634]
  dims: {half_width: 0.10734, half_height: 0.12238, thickness: 0.03448, depth: 0.04035, inner_depth: 0.29445, offset_y: -0.00679,
    offset_z: 0.02349}
- problem: '0012'
  tries: 1
  frame:
    position: [0.233931, 0.37107, 0.742751]
    orientation: [0.0, 0.0, 0.391545466, 0.920158762]
  dims: {half_width: 0.09259, half_height: 0.12874, thickness: 0.01091, depth: 0.02, inner_depth: 0.25757, offset_y: 0.00977,
    offset_z: 0.02218}
- problem: '0013'
  tries: 2
  frame:
    position: [-0.362716, -0.439681, 1.159498]
    orientation: [-0.0, -0.0, -0.960625192, 0.277847513]
  dims: {half_width: 0.1075, half_height: 0.10463, thickness: 0.01254, depth: 0.02, inner_depth: 0.24924, offset_y: -0.00653,
    offset_z: -0.01376}
- problem: '0014'
  tries: 1
  frame:
    position: [-0.343649, -0.363433, 0.796736]
    orientation: [-0.0, -0.0, -0.94328141, 0.331994249]
  dims: {half_width: 0.13208, half_height: 0.1107, thickness: 0.01964, depth: 0.02499, inner_depth: 0.27016, offset_y: 0.01906,
    offset_z: 0.00559}
- problem: '0015'
  tries: 1
  frame:
    position: [0.62267, -0.224223, 1.085233]
    orientation: [-0.0, 0.0, -0.174575616, 0.98464377]
  dims: {half_width: 0.09258, half_height: 0.10498, thickness: 0.03156, depth: 0.02, inner_depth: 0.27309, offset_y: -0.00628,
    offset_z: 0.01385}
- problem: '0016'
  tries: 2
  frame:
    position: [0.212726, 0.53414, 0.876744]
    orientation: [0.0, 0.0, 0.654060388, 0.756442337]
  dims: {half_width: 0.0938, half_height: 0.11177, thickness: 0.01888, depth: 0.02, inner_depth: 0.25931, offset_y: -0.00035,
    offset_z: -0.00501}
- problem: '0017'
  tries: 1
  frame:
    position: [-0.359419, -0.403829, 0.682755]
    orientation: [-0.0, -0.0, -0.886742856, 0.462263029]
  dims: {half_width: 0.12335, half_height: 0.11733, thickness: 0.02173, depth: 0.02, inner_depth: 0.24789, offset_y: -0.00778,
    offset_z: -0.01497}
- problem: 0018
  tries: 1
  frame:
    position: [-0.246015, -0.411669, 1.260595]
    orientation: [-0.0, -0.0, -0.791256469, 0.611484424]
  dims: {half_width: 0.12371, half_height: 0.09455, thickness: 0.01014, depth: 0.02, inner_depth: 0.26731, offset_y: 0.01184,
    offset_z: -0.00444}
- problem: 0019
  tries: 1
  frame:
    position: [-0.364088, 0.512405, 1.250077]
    orientation: [0.0, 0.0, 0.772286549, 0.635274339]
  dims: {half_width: 0.11051, half_height: 0.11869, thickness: 0.02881, depth: 0.02, inner_depth: 0.23426, offset_y: 0.01279,
    offset_z: 0.00046}
- problem: '0020'
  tries: 1
  frame:
    position: [-0.474204, 0.292314, 1.111126]
    orientation: [0.0, 0.0, 0.881355307, 0.472454043]
  dims: {half_width: 0.10447, half_height: 0.12371, thickness: 0.01508, depth: 0.02144, inner_depth: 0.25829, offset_y: 0.0071,
    offset_z: 0.01529}
- problem: '0021'
  tries: 1
  frame:
    position: [-0.39544, 0.468751, 0.71355]
    orientation: [0.0, 0.0, 0.906785354, 0.421592601]
  dims: {half_width: 0.1073, half_height: 0.12859, thickness: 0.01525, depth: 0.02, inner_depth: 0.24911, offset_y: 0.01183,
    offset_z: 0.00939}
- problem: '0022'
  tries: 2
  frame:
    position: [-0.032944, -0.539274, 0.736947]
    orientation: [-0.0, 0.0, -0.699167848, 0.714957565]
  dims: {half_width: 0.1108, half_height: 0.10059, thickness: 0.02675, depth: 0.02245, inner_depth: 0.27543, offset_y: 0.00104,
    offset_z: 0.00608}
- problem: '0023'
  tries: 1
  frame:
    position: [-0.394985, -0.116624, 1.016665]
    orientation: [-0.0, -0.0, -0.984258126, 0.176736927]
  dims: {half_width: 0.10678, half_height: 0.10222, thickness: 0.03135, depth: 0.02, inner_depth: 0.2654, offset_y: -0.01611,
    offset_z: 0.00953}
- problem: '0024'
  tries: 1
  frame:
    position: [0.34825, -0.173872, 0.826573]
    orientation: [-0.0, 0.0, -0.45624037, 0.889856576]
  dims: {half_width: 0.12044, half_height: 0.09594, thickness: 0.03191, depth: 0.02, inner_depth: 0.2386, offset_y: 0.00699,
    offset_z: -0.00627}
- problem: '0025'
  tries: 1
  frame:
    position: [0.402884, 0.205828, 0.732425]
    orientation: [0.0, 0.0, 0.030166644, 0.999544883]
  dims: {half_width: 0.12369, half_height: 0.11638, thickness: 0.02373, depth: 0.02, inner_depth: 0.27299, offset_y: 0.01821,
    offset_z: -0.00733}
provenance:
  created: '2026-12-17T14:12:23+00:00'
  command: .venv/bin/pickplace bench narrow --robot-dir /work/shared/data/mbm/robots/ur5 --kind all --count 25 --seed 0 --out
    benchmarks/narrow/ur5
  versions: {pickplace: 0.1.0, python: 3.11.7, numpy: 2.4.6, opencv: 5.1.0, pinocchio: 4.1.0, ompl: '?', scipy: 1.17.1}
  inputs:
    urdf: {path: /work/shared/data/mbm/robots/ur5/ur5.urdf, sha256: eed1d28c2856f8b7c399477343da474231fac8eb43e3094253884f01dc800325}
