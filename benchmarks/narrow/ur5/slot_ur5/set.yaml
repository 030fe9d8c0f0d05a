kind: slot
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
  tries: 5
  frame:
    position: [-0.101315, 0.61839, 0.911572]
    orientation: [0.0, 0.0, 0.697056748, 0.717015963]
  dims: {half_width: 0.09723, half_height: 0.1264, thickness: 0.02616, depth: 0.04616, wall_half_width: 0.77948, wall_half_height: 0.73675,
    offset_y: 0.00537, offset_z: -0.02332}
- problem: '0002'
  tries: 2
  frame:
    position: [0.026911, -0.546762, 1.037376]
    orientation: [-0.0, 0.0, -0.492708471, 0.87019444]
  dims: {half_width: 0.12104, half_height: 0.12006, thickness: 0.02044, depth: 0.0954, wall_half_width: 0.74053, wall_half_height: 0.5103,
    offset_y: 0.02008, offset_z: 0.0165}
- problem: '0003'
  tries: 3
  frame:
    position: [-0.001738, 0.481931, 0.804115]
    orientation: [0.0, 0.0, 0.842024031, 0.539440017]
  dims: {half_width: 0.09493, half_height: 0.11624, thickness: 0.02292, depth: 0.04292, wall_half_width: 0.68211, wall_half_height: 0.56899,
    offset_y: 0.00864, offset_z: 0.00949}
- problem: '0004'
  tries: 1
  frame:
    position: [-0.436449, 0.359006, 0.777642]
    orientation: [0.0, 0.0, 0.991615237, 0.129225472]
  dims: {half_width: 0.1014, half_height: 0.13232, thickness: 0.02203, depth: 0.04203, wall_half_width: 0.84743, wall_half_height: 0.61622,
    offset_y: 0.00024, offset_z: 0.02408}
- problem: '0005'
  tries: 1
  frame:
    position: [-0.075485, -0.472681, 0.927294]
    orientation: [-0.0, -0.0, -0.753357331, 0.657611383]
  dims: {half_width: 0.10283, half_height: 0.10125, thickness: 0.03107, depth: 0.05107, wall_half_width: 0.77256, wall_half_height: 0.7024,
    offset_y: -0.0029, offset_z: 0.00388}
- problem: '0006'
  tries: 2
  frame:
    position: [0.182554, -0.573077, 0.747435]
    orientation: [-0.0, 0.0, -0.634437626, 0.772974061]
  dims: {half_width: 0.1133, half_height: 0.09465, thickness: 0.04035, depth: 0.06035, wall_half_width: 0.85986, wall_half_height: 0.63609,
    offset_y: -0.00087, offset_z: -9.0e-05}
- problem: '0007'
  tries: 2
  frame:
    position: [0.570019, -0.288921, 0.752329]
    orientation: [-0.0, 0.0, -0.166183603, 0.986094828]
  dims: {half_width: 0.11424, half_height: 0.10492, thickness: 0.0311, depth: 0.0511, wall_half_width: 0.78723, wall_half_height: 0.57533,
    offset_y: -0.00558, offset_z: -0.00973}
- problem: 0008
  tries: 1
  frame:
    position: [0.503658, -0.097687, 1.237111]
    orientation: [-0.0, 0.0, -0.319545794, 0.947570834]
  dims: {half_width: 0.12663, half_height: 0.09755, thickness: 0.0361, depth: 0.09762, wall_half_width: 0.7645, wall_half_height: 0.57262,
    offset_y: -0.0196, offset_z: 0.004}
- problem: 0009
  tries: 2
  frame:
    position: [0.433613, 0.450913, 1.179832]
    orientation: [0.0, 0.0, 0.532334117, 0.846534339]
  dims: {half_width: 0.12809, half_height: 0.10537, thickness: 0.05151, depth: 0.09871, wall_half_width: 0.7453, wall_half_height: 0.64496,
    offset_y: -0.02747, offset_z: -0.00217}
- problem: '0010'
  tries: 9
  frame:
    position: [0.061702, 0.422261, 1.010319]
    orientation: [0.0, 0.0, 0.699045776, 0.715076921]
  dims: {half_width: 0.11875, half_height: 0.09747, thickness: 0.02229, depth: 0.04229, wall_half_width: 0.59706, wall_half_height: 0.68927,
    offset_y: -0.00702, offset_z: 0.00278}
- problem: '0011'
  tries: 1
  frame:
    position: [-0.03052, -0.421064, 1.006954]
    orientation: [-0.0, -0.0, -0.797865153, 0.602835963]
  dims: {half_width: 0.11702, half_height: 0.10128, thickness: 0.05146, depth: 0.07146, wall_half_width: 0.70403, wall_half_height: 0.64107,
    offset_y: 0.00781, offset_z: -0.00901}
- problem: '0012'
  tries: 2
  frame:
    position: [-0.498253, 0.423979, 1.037804]
    orientation: [0.0, 0.0, 0.984741999, 0.174020673]
  dims: {half_width: 0.13094, half_height: 0.13087, thickness: 0.03593, depth: 0.05593, wall_half_width: 0.80606, wall_half_height: 0.5831,
    offset_y: -0.01659, offset_z: 0.02749}
- problem: '0013'
  tries: 1
  frame:
    position: [-0.347989, -0.250178, 0.739461]
    orientation: [-0.0, -0.0, -0.992311581, 0.1237648]
  dims: {half_width: 0.12443, half_height: 0.10983, thickness: 0.02134, depth: 0.04134, wall_half_width: 0.78208, wall_half_height: 0.51685,
    offset_y: -0.01898, offset_z: 0.00706}
- problem: '0014'
  tries: 1
  frame:
    position: [-0.402444, -0.048466, 1.06755]
    orientation: [0.0, 0.0, 0.980160367, 0.198206091]
  dims: {half_width: 0.10294, half_height: 0.09882, thickness: 0.04243, depth: 0.06243, wall_half_width: 0.83289, wall_half_height: 0.7214,
    offset_y: -0.00215, offset_z: 0.00209}
- problem: '0015'
  tries: 1
  frame:
    position: [0.309848, 0.31113, 0.665087]
    orientation: [0.0, 0.0, 0.550437647, 0.834876276]
  dims: {half_width: 0.12127, half_height: 0.11936, thickness: 0.05489, depth: 0.07489, wall_half_width: 0.75796, wall_half_height: 0.62136,
    offset_y: -0.00926, offset_z: -0.00681}
- problem: '0016'
  tries: 8
  frame:
    position: [0.103029, 0.371565, 0.831315]
    orientation: [0.0, 0.0, 0.554847579, 0.83195202]
  dims: {half_width: 0.11759, half_height: 0.12428, thickness: 0.04185, depth: 0.06185, wall_half_width: 0.71185, wall_half_height: 0.603,
    offset_y: -0.01788, offset_z: 0.00698}
- problem: '0017'
  tries: 2
  frame:
    position: [-0.166847, -0.522424, 1.294119]
    orientation: [-0.0, 0.0, -0.639353061, 0.7689133]
  dims: {half_width: 0.12015, half_height: 0.13082, thickness: 0.05586, depth: 0.07586, wall_half_width: 0.82922, wall_half_height: 0.63164,
    offset_y: -0.02035, offset_z: 0.01864}
- problem: 0018
  tries: 1
  frame:
    position: [0.080504, 0.630835, 1.013953]
    orientation: [0.0, 0.0, 0.686188206, 0.727424048]
  dims: {half_width: 0.09736, half_height: 0.09478, thickness: 0.02247, depth: 0.04247, wall_half_width: 0.64737, wall_half_height: 0.50696,
    offset_y: 0.00362, offset_z: 0.0053}
- problem: 0019
  tries: 1
  frame:
    position: [-0.463563, -0.02297, 1.269947]
    orientation: [0.0, 0.0, 0.990631738, 0.136560461]
  dims: {half_width: 0.10983, half_height: 0.09636, thickness: 0.0227, depth: 0.08957, wall_half_width: 0.82361, wall_half_height: 0.66056,
    offset_y: -0.00748, offset_z: -0.00779}
- problem: '0020'
  tries: 7
  frame:
    position: [-0.112353, 0.440462, 0.919985]
    orientation: [0.0, 0.0, 0.707309699, 0.706903805]
  dims: {half_width: 0.12797, half_height: 0.11759, thickness: 0.04768, depth: 0.06768, wall_half_width: 0.6063, wall_half_height: 0.74853,
    offset_y: 0.01704, offset_z: 0.00017}
- problem: '0021'
  tries: 4
  frame:
    position: [-0.497516, -0.294143, 0.701055]
    orientation: [-0.0, -0.0, -0.877457304, 0.47965475]
  dims: {half_width: 0.12826, half_height: 0.11726, thickness: 0.05226, depth: 0.07226, wall_half_width: 0.59472, wall_half_height: 0.75428,
    offset_y: 0.01894, offset_z: -0.01268}
- problem: '0022'
  tries: 3
  frame:
    position: [0.585544, -0.168739, 1.125046]
    orientation: [-0.0, 0.0, -0.160606182, 0.987018568]
  dims: {half_width: 0.12318, half_height: 0.12411, thickness: 0.03907, depth: 0.05907, wall_half_width: 0.66498, wall_half_height: 0.48622,
    offset_y: 0.01404, offset_z: -0.01046}
- problem: '0023'
  tries: 3
  frame:
    position: [-0.551439, -0.156419, 0.812967]
    orientation: [-0.0, -0.0, -0.99842306, 0.056137266]
  dims: {half_width: 0.10014, half_height: 0.10476, thickness: 0.02938, depth: 0.05412, wall_half_width: 0.86521, wall_half_height: 0.70486,
    offset_y: 0.01314, offset_z: -0.00353}
- problem: '0024'
  tries: 4
  frame:
    position: [0.156899, 0.50006, 1.12872]
    orientation: [0.0, 0.0, 0.763790459, 0.645464279]
  dims: {half_width: 0.12822, half_height: 0.10079, thickness: 0.05641, depth: 0.10078, wall_half_width: 0.63667, wall_half_height: 0.64357,
    offset_y: -0.00367, offset_z: 0.00202}
- problem: '0025'
  tries: 1
  frame:
    position: [-0.385471, 0.108459, 1.033878]
    orientation: [0.0, 0.0, 0.930859767, 0.365376648]
  dims: {half_width: 0.11057, half_height: 0.10334, thickness: 0.03264, depth: 0.05264, wall_half_width: 0.75747, wall_half_height: 0.72341,
    offset_y: 0.00441, offset_z: -0.00109}
provenance:
  created: '2026-12-17T14:12:26+00:00'
  command: .venv/bin/pickplace bench narrow --robot-dir /work/shared/data/mbm/robots/ur5 --kind all --count 25 --seed 0 --out
    benchmarks/narrow/ur5
  versions: {pickplace: 0.1.0, python: 3.11.7, numpy: 2.4.6, opencv: 5.1.0, pinocchio: 4.1.0, ompl: '?', scipy: 1.17.1}
  inputs:
    urdf: {path: /work/shared/data/mbm/robots/ur5/ur5.urdf, sha256: eed1d28c2856f8b7c399477343da474231fac8eb43e3094253884f01dc800325}
