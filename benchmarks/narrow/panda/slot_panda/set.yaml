kind: slot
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
  kind: slot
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
    position: [-0.406296, 0.337242, 0.498277]
    orientation: [0.0, 0.0, 0.994241835, 0.107159572]
  dims: {half_width: 0.12633, half_height: 0.13345, thickness: 0.04475, depth: 0.23349, wall_half_width: 0.58249, wall_half_height: 0.51591,
    offset_y: 0.01025, offset_z: -0.01097}
- problem: '0002'
  tries: 2
  frame:
    position: [-0.315394, -0.381002, 0.346452]
    orientation: [-0.0, -0.0, -0.965326849, 0.261044202]
  dims: {half_width: 0.14171, half_height: 0.12567, thickness: 0.03175, depth: 0.14951, wall_half_width: 0.594, wall_half_height: 0.5704,
    offset_y: -0.01552, offset_z: -0.00023}
- problem: '0003'
  tries: 1
  frame:
    position: [-0.32186, 0.295827, 0.54244]
    orientation: [0.0, 0.0, 0.843003084, 0.537908729]
  dims: {half_width: 0.13104, half_height: 0.13669, thickness: 0.04378, depth: 0.16864, wall_half_width: 0.78339, wall_half_height: 0.67843,
    offset_y: -0.0089, offset_z: -0.00137}
- problem: '0004'
  tries: 1
  frame:
    position: [-0.435983, 0.358623, 0.107324]
    orientation: [0.0, 0.0, 0.991615237, 0.129225472]
  dims: {half_width: 0.133, half_height: 0.16392, thickness: 0.02203, depth: 0.13417, wall_half_width: 0.84652, wall_half_height: 0.61556,
    offset_y: 0.00024, offset_z: 0.02408}
- problem: '0005'
  tries: 1
  frame:
    position: [-0.075404, -0.472176, 0.256816]
    orientation: [-0.0, -0.0, -0.753357331, 0.657611383]
  dims: {half_width: 0.13443, half_height: 0.13285, thickness: 0.03107, depth: 0.13631, wall_half_width: 0.77174, wall_half_height: 0.70165,
    offset_y: -0.0029, offset_z: 0.00388}
- problem: '0006'
  tries: 1
  frame:
    position: [0.27974, -0.252915, 0.307769]
    orientation: [-0.0, 0.0, -0.418125964, 0.908389057]
  dims: {half_width: 0.149, half_height: 0.16093, thickness: 0.05421, depth: 0.17004, wall_half_width: 0.64432, wall_half_height: 0.69188,
    offset_y: 0.0217, offset_z: 0.02014}
- problem: '0007'
  tries: 2
  frame:
    position: [0.087285, -0.611165, 0.110993]
    orientation: [-0.0, 0.0, -0.437868509, 0.899039025]
  dims: {half_width: 0.13656, half_height: 0.16104, thickness: 0.05123, depth: 0.19143, wall_half_width: 0.66554, wall_half_height: 0.67982,
    offset_y: 0.00071, offset_z: 0.01246}
- problem: 0008
  tries: 1
  frame:
    position: [0.503121, -0.097583, 0.566302]
    orientation: [-0.0, 0.0, -0.319545794, 0.947570834]
  dims: {half_width: 0.15824, half_height: 0.12916, thickness: 0.0361, depth: 0.23162, wall_half_width: 0.76369, wall_half_height: 0.57201,
    offset_y: -0.0196, offset_z: 0.004}
- problem: 0009
  tries: 1
  frame:
    position: [0.02282, 0.508781, 0.257949]
    orientation: [0.0, 0.0, 0.606398288, 0.795161063]
  dims: {half_width: 0.13957, half_height: 0.12732, thickness: 0.04685, depth: 0.15772, wall_half_width: 0.7531, wall_half_height: 0.56791,
    offset_y: 0.01459, offset_z: 0.00513}
- problem: '0010'
  tries: 1
  frame:
    position: [0.436172, 0.390017, 0.556103]
    orientation: [0.0, 0.0, 0.450320566, 0.892866949]
  dims: {half_width: 0.12778, half_height: 0.16136, thickness: 0.05082, depth: 0.19823, wall_half_width: 0.61334, wall_half_height: 0.63347,
    offset_y: 0.00346, offset_z: 0.02139}
- problem: '0011'
  tries: 1
  frame:
    position: [-0.030487, -0.420614, 0.336391]
    orientation: [-0.0, -0.0, -0.797865153, 0.602835963]
  dims: {half_width: 0.14863, half_height: 0.13289, thickness: 0.05146, depth: 0.19415, wall_half_width: 0.70328, wall_half_height: 0.64038,
    offset_y: 0.00781, offset_z: -0.00901}
- problem: '0012'
  tries: 1
  frame:
    position: [-0.403651, 0.488065, 0.392493]
    orientation: [0.0, 0.0, 0.799725019, 0.600366466]
  dims: {half_width: 0.155, half_height: 0.13107, thickness: 0.04607, depth: 0.24089, wall_half_width: 0.59996, wall_half_height: 0.57875,
    offset_y: 0.00046, offset_z: 0.00914}
- problem: '0013'
  tries: 1
  frame:
    position: [-0.347618, -0.249911, 0.069184]
    orientation: [-0.0, -0.0, -0.992311581, 0.1237648]
  dims: {half_width: 0.15603, half_height: 0.14143, thickness: 0.02134, depth: 0.15214, wall_half_width: 0.78125, wall_half_height: 0.5163,
    offset_y: -0.01898, offset_z: 0.00706}
- problem: '0014'
  tries: 1
  frame:
    position: [-0.402014, -0.048415, 0.396923]
    orientation: [0.0, 0.0, 0.980160367, 0.198206091]
  dims: {half_width: 0.13455, half_height: 0.13043, thickness: 0.04243, depth: 0.19269, wall_half_width: 0.832, wall_half_height: 0.72063,
    offset_y: -0.00215, offset_z: 0.00209}
- problem: '0015'
  tries: 2
  frame:
    position: [-0.396094, 0.144348, 0.528705]
    orientation: [0.0, 0.0, 0.953038906, 0.302847889]
  dims: {half_width: 0.12752, half_height: 0.15213, thickness: 0.03494, depth: 0.14245, wall_half_width: 0.79436, wall_half_height: 0.63801,
    offset_y: 0.00242, offset_z: 0.00239}
- problem: '0016'
  tries: 1
  frame:
    position: [-0.032612, -0.344371, 0.253707]
    orientation: [-0.0, -0.0, -0.807226628, 0.59024162]
  dims: {half_width: 0.15091, half_height: 0.13913, thickness: 0.04696, depth: 0.16958, wall_half_width: 0.79311, wall_half_height: 0.50975,
    offset_y: 0.01876, offset_z: 0.00639}
- problem: '0017'
  tries: 1
  frame:
    position: [-0.065413, 0.419746, 0.47643]
    orientation: [0.0, 0.0, 0.75848991, 0.651684783]
  dims: {half_width: 0.15959, half_height: 0.14745, thickness: 0.02191, depth: 0.22068, wall_half_width: 0.64957, wall_half_height: 0.53017,
    offset_y: -0.02689, offset_z: -0.00902}
- problem: 0018
  tries: 3
  frame:
    position: [-0.473744, 0.063609, 0.25678]
    orientation: [-0.0, -0.0, -0.987895478, 0.155120999]
  dims: {half_width: 0.16097, half_height: 0.12671, thickness: 0.05915, depth: 0.22989, wall_half_width: 0.70276, wall_half_height: 0.60877,
    offset_y: -0.02239, offset_z: 0.00544}
- problem: 0019
  tries: 1
  frame:
    position: [-0.463068, -0.022945, 0.599103]
    orientation: [0.0, 0.0, 0.990631738, 0.136560461]
  dims: {half_width: 0.14144, half_height: 0.12797, thickness: 0.0227, depth: 0.22246, wall_half_width: 0.82273, wall_half_height: 0.65986,
    offset_y: -0.00748, offset_z: -0.00779}
- problem: '0020'
  tries: 3
  frame:
    position: [0.154176, -0.457675, 0.182455]
    orientation: [-0.0, 0.0, -0.632239428, 0.774773067]
  dims: {half_width: 0.13179, half_height: 0.12825, thickness: 0.04133, depth: 0.17462, wall_half_width: 0.7257, wall_half_height: 0.76565,
    offset_y: -0.01221, offset_z: 0.00989}
- problem: '0021'
  tries: 1
  frame:
    position: [0.230997, 0.414905, 0.54756]
    orientation: [0.0, 0.0, 0.273414204, 0.961896394]
  dims: {half_width: 0.14366, half_height: 0.15047, thickness: 0.04999, depth: 0.18996, wall_half_width: 0.81571, wall_half_height: 0.63009,
    offset_y: 0.01474, offset_z: 0.0054}
- problem: '0022'
  tries: 1
  frame:
    position: [-0.088099, 0.424723, 0.444687]
    orientation: [0.0, 0.0, 0.765908695, 0.642949354]
  dims: {half_width: 0.15896, half_height: 0.14824, thickness: 0.05108, depth: 0.22904, wall_half_width: 0.72447, wall_half_height: 0.55405,
    offset_y: 0.00862, offset_z: 0.00311}
- problem: '0023'
  tries: 1
  frame:
    position: [0.396209, -0.299298, 0.021348]
    orientation: [-0.0, 0.0, -0.128232386, 0.991744148]
  dims: {half_width: 0.12587, half_height: 0.14717, thickness: 0.05864, depth: 0.1826, wall_half_width: 0.70319, wall_half_height: 0.61192,
    offset_y: -0.00174, offset_z: 0.00673}
- problem: '0024'
  tries: 1
  frame:
    position: [0.209693, 0.311098, 0.123668]
    orientation: [0.0, 0.0, 0.442002124, 0.897014004]
  dims: {half_width: 0.13526, half_height: 0.1334, thickness: 0.02394, depth: 0.12866, wall_half_width: 0.58243, wall_half_height: 0.61993,
    offset_y: 0.00651, offset_z: 0.01323}
- problem: '0025'
  tries: 1
  frame:
    position: [-0.385059, 0.108343, 0.363286]
    orientation: [0.0, 0.0, 0.930859767, 0.365376648]
  dims: {half_width: 0.14218, half_height: 0.13495, thickness: 0.03264, depth: 0.17615, wall_half_width: 0.75666, wall_half_height: 0.72264,
    offset_y: 0.00441, offset_z: -0.00109}
provenance:
  created: '2026-12-17T14:12:32+00:00'
  command: .venv/bin/pickplace bench narrow --robot-dir /work/shared/data/mbm/robots/panda --kind all --count 25 --seed 0
    --out benchmarks/narrow/panda
  versions: {pickplace: 0.1.0, python: 3.11.7, numpy: 2.4.6, opencv: 5.1.0, pinocchio: 4.1.0, ompl: '?', scipy: 1.17.1}
  inputs:
    urdf: {path: /work/shared/data/mbm/robots/panda/panda.urdf, sha256: f5853b4ff48619cc6980a470f5793d45b03afd45e32207b4e2f8cf6809ff7d17}
