kind: shelf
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
  kind: shelf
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
    position: [-0.415993, -0.231507, 1.043167]
    orientation: [-0.0, -0.0, -0.997682695, 0.068038521]
  dims: {half_width: 0.097, half_height: 0.10546, thickness: 0.0213, depth: 0.02, inner_depth: 0.25332, shelf_half_width: 0.29317,
    table_front: 0.14633, table_thickness: 0.04611, offset_y: 0.0353, offset_z: 0.00573}
- problem: '0002'
  tries: 3
  frame:
    position: [0.3747, 0.452543, 1.035995]
    orientation: [0.0, 0.0, 0.247917158, 0.968781236]
  dims: {half_width: 0.12605, half_height: 0.12332, thickness: 0.03897, depth: 0.02671, inner_depth: 0.26586, shelf_half_width: 0.32466,
    table_front: 0.08747, table_thickness: 0.04309, offset_y: -0.03203, offset_z: -0.00128}
- problem: '0003'
  tries: 1
  frame:
    position: [-0.345728, -0.116658, 0.773453]
    orientation: [-0.0, -0.0, -0.976535834, 0.215354976]
  dims: {half_width: 0.11097, half_height: 0.1242, thickness: 0.01667, depth: 0.02, inner_depth: 0.25105, shelf_half_width: 0.31625,
    table_front: 0.22419, table_thickness: 0.03835, offset_y: 0.02705, offset_z: 0.00752}
- problem: '0004'
  tries: 5
  frame:
    position: [0.348423, -0.15401, 0.788258]
    orientation: [-0.0, 0.0, -0.115631297, 0.993292204]
  dims: {half_width: 0.09906, half_height: 0.12551, thickness: 0.01935, depth: 0.03156, inner_depth: 0.26505, shelf_half_width: 0.36302,
    table_front: 0.23808, table_thickness: 0.02963, offset_y: 0.0049, offset_z: -0.0264}
- problem: '0005'
  tries: 1
  frame:
    position: [-0.090013, 0.55761, 0.696091]
    orientation: [0.0, 0.0, 0.857247462, 0.514904641]
  dims: {half_width: 0.10075, half_height: 0.09873, thickness: 0.03798, depth: 0.02, inner_depth: 0.25899, shelf_half_width: 0.40076,
    table_front: 0.15188, table_thickness: 0.03832, offset_y: 0.03529, offset_z: 0.00076}
- problem: '0006'
  tries: 2
  frame:
    position: [-0.17978, -0.326967, 1.159423]
    orientation: [-0.0, -0.0, -0.917694512, 0.397286776]
  dims: {half_width: 0.11379, half_height: 0.13063, thickness: 0.01077, depth: 0.02, inner_depth: 0.24294, shelf_half_width: 0.31831,
    table_front: 0.05413, table_thickness: 0.04241, offset_y: -0.0861, offset_z: -0.02426}
- problem: '0007'
  tries: 4
  frame:
    position: [-0.494193, -0.13712, 0.796944]
    orientation: [-0.0, -0.0, -0.960377565, 0.278702231]
  dims: {half_width: 0.12043, half_height: 0.10427, thickness: 0.0201, depth: 0.03837, inner_depth: 0.26302, shelf_half_width: 0.39245,
    table_front: 0.13784, table_thickness: 0.04552, offset_y: 0.1551, offset_z: -0.00143}
- problem: 0008
  tries: 1
  frame:
    position: [0.070974, 0.607205, 1.031291]
    orientation: [0.0, 0.0, 0.676128682, 0.736783554]
  dims: {half_width: 0.10392, half_height: 0.11014, thickness: 0.02553, depth: 0.02, inner_depth: 0.27291, shelf_half_width: 0.33227,
    table_front: 0.08723, table_thickness: 0.04738, offset_y: 0.01345, offset_z: -0.01836}
- problem: 0009
  tries: 2
  frame:
    position: [0.197048, 0.526498, 0.956428]
    orientation: [0.0, 0.0, 0.41255021, 0.910934863]
  dims: {half_width: 0.1038, half_height: 0.12977, thickness: 0.01206, depth: 0.02, inner_depth: 0.25357, shelf_half_width: 0.4055,
    table_front: 0.07932, table_thickness: 0.02512, offset_y: 0.11439, offset_z: -0.01841}
- problem: '0010'
  tries: 1
  frame:
    position: [0.3076, -0.519094, 1.185186]
    orientation: [-0.0, 0.0, -0.529990836, 0.848003369]
  dims: {half_width: 0.13081, half_height: 0.12791, thickness: 0.01417, depth: 0.02, inner_depth: 0.25508, shelf_half_width: 0.35741,
    table_front: 0.20445, table_thickness: 0.03301, offset_y: 0.02748, offset_z: 0.00338}
- problem: '0011'
  tries: 1
  frame:
    position: [-0.43597, -0.124063, 1.214662]
    orientation: [-0.0, -0.0, -0.950962875, 0.309305045]
  dims: {half_width: 0.11492, half_height: 0.10974, thickness: 0.01599, depth: 0.04249, inner_depth: 0.28477, shelf_half_width: 0.25093,
    table_front: 0.1759, table_thickness: 0.04086, offset_y: -0.03961, offset_z: -0.0151}
- problem: '0012'
  tries: 1
  frame:
    position: [0.427583, 0.425718, 0.794062]
    orientation: [0.0, 0.0, 0.493957068, 0.869486294]
  dims: {half_width: 0.11365, half_height: 0.11393, thickness: 0.0284, depth: 0.03729, inner_depth: 0.281, shelf_half_width: 0.38068,
    table_front: 0.12006, table_thickness: 0.0257, offset_y: 0.15171, offset_z: 0.01992}
- problem: '0013'
  tries: 1
  frame:
    position: [-0.57628, 0.253835, 0.997966]
    orientation: [0.0, 0.0, 0.934143443, 0.356897784]
  dims: {half_width: 0.12158, half_height: 0.11571, thickness: 0.01296, depth: 0.02829, inner_depth: 0.24654, shelf_half_width: 0.40762,
    table_front: 0.12752, table_thickness: 0.02778, offset_y: -0.03534, offset_z: -0.01669}
- problem: '0014'
  tries: 1
  frame:
    position: [-0.605329, -0.224125, 0.923689]
    orientation: [-0.0, -0.0, -0.961232293, 0.275739876]
  dims: {half_width: 0.10196, half_height: 0.11635, thickness: 0.01145, depth: 0.02, inner_depth: 0.26077, shelf_half_width: 0.43367,
    table_front: 0.12337, table_thickness: 0.04096, offset_y: 0.17064, offset_z: -0.00342}
- problem: '0015'
  tries: 2
  frame:
    position: [0.362324, 0.193927, 0.96629]
    orientation: [0.0, 0.0, 0.280017462, 0.959994907]
  dims: {half_width: 0.12917, half_height: 0.1321, thickness: 0.01599, depth: 0.03195, inner_depth: 0.27983, shelf_half_width: 0.41225,
    table_front: 0.17498, table_thickness: 0.02576, offset_y: -0.12906, offset_z: 0.00433}
- problem: '0016'
  tries: 1
  frame:
    position: [-0.331248, -0.323046, 0.884147]
    orientation: [-0.0, -0.0, -0.971923661, 0.235296401]
  dims: {half_width: 0.09564, half_height: 0.12521, thickness: 0.03308, depth: 0.03141, inner_depth: 0.2619, shelf_half_width: 0.2897,
    table_front: 0.09993, table_thickness: 0.02447, offset_y: 0.05869, offset_z: -0.02054}
- problem: '0017'
  tries: 2
  frame:
    position: [-0.25055, -0.426077, 1.219801]
    orientation: [-0.0, -0.0, -0.925462351, 0.378839592]
  dims: {half_width: 0.10847, half_height: 0.12311, thickness: 0.01667, depth: 0.02, inner_depth: 0.24955, shelf_half_width: 0.29213,
    table_front: 0.16935, table_thickness: 0.03891, offset_y: 0.03925, offset_z: 0.02208}
- problem: 0018
  tries: 1
  frame:
    position: [0.146239, -0.599433, 0.812853]
    orientation: [-0.0, 0.0, -0.572602098, 0.819833421]
  dims: {half_width: 0.09732, half_height: 0.12242, thickness: 0.03422, depth: 0.02635, inner_depth: 0.25765, shelf_half_width: 0.35172,
    table_front: 0.15955, table_thickness: 0.03473, offset_y: 0.15201, offset_z: 0.02466}
- problem: 0019
  tries: 1
  frame:
    position: [0.603972, 0.014062, 0.935407]
    orientation: [-0.0, 0.0, -0.075825816, 0.997121079]
  dims: {half_width: 0.12755, half_height: 0.13209, thickness: 0.0265, depth: 0.02, inner_depth: 0.23827, shelf_half_width: 0.31028,
    table_front: 0.20812, table_thickness: 0.02329, offset_y: -0.06842, offset_z: 0.02253}
- problem: '0020'
  tries: 1
  frame:
    position: [-0.561244, -0.000581, 1.042603]
    orientation: [0.0, 0.0, 0.978728195, 0.205161205]
  dims: {half_width: 0.10128, half_height: 0.13022, thickness: 0.01616, depth: 0.02, inner_depth: 0.26923, shelf_half_width: 0.31181,
    table_front: 0.11046, table_thickness: 0.02986, offset_y: -0.03671, offset_z: -0.02246}
- problem: '0021'
  tries: 1
  frame:
    position: [-0.16242, 0.557961, 1.062574]
    orientation: [0.0, 0.0, 0.899528929, 0.436861197]
  dims: {half_width: 0.1203, half_height: 0.12512, thickness: 0.02396, depth: 0.02, inner_depth: 0.2725, shelf_half_width: 0.30119,
    table_front: 0.14209, table_thickness: 0.04289, offset_y: -0.04808, offset_z: 0.001}
- problem: '0022'
  tries: 2
  frame:
    position: [-0.343401, 0.510401, 0.941143]
    orientation: [0.0, 0.0, 0.968572755, 0.248730413]
  dims: {half_width: 0.09649, half_height: 0.11156, thickness: 0.02801, depth: 0.02, inner_depth: 0.26662, shelf_half_width: 0.30481,
    table_front: 0.12746, table_thickness: 0.02891, offset_y: -0.07256, offset_z: 0.00803}
- problem: '0023'
  tries: 1
  frame:
    position: [0.336677, 0.325098, 1.172331]
    orientation: [0.0, 0.0, 0.195650676, 0.980673653]
  dims: {half_width: 0.09394, half_height: 0.13095, thickness: 0.03441, depth: 0.05727, inner_depth: 0.3047, shelf_half_width: 0.26894,
    table_front: 0.23468, table_thickness: 0.02705, offset_y: -0.03761, offset_z: -0.02741}
- problem: '0024'
  tries: 4
  frame:
    position: [-0.655046, -0.170137, 1.100814]
    orientation: [-0.0, -0.0, -0.978841892, 0.204618062]
  dims: {half_width: 0.0928, half_height: 0.11976, thickness: 0.01413, depth: 0.02, inner_depth: 0.23523, shelf_half_width: 0.39041,
    table_front: 0.16166, table_thickness: 0.02449, offset_y: 0.08921, offset_z: -0.00083}
- problem: '0025'
  tries: 1
  frame:
    position: [-0.158208, -0.576591, 0.844447]
    orientation: [-0.0, -0.0, -0.859516082, 0.511108701]
  dims: {half_width: 0.13077, half_height: 0.13036, thickness: 0.0287, depth: 0.02, inner_depth: 0.23552, shelf_half_width: 0.42559,
    table_front: 0.05571, table_thickness: 0.02385, offset_y: -0.01484, offset_z: 0.02646}
provenance:
  created: '2026-12-17T14:12:28+00:00'
  command: .venv/bin/pickplace bench narrow --robot-dir /work/shared/data/mbm/robots/ur5 --kind all --count 25 --seed 0 --out
    benchmarks/narrow/ur5
  versions: {pickplace: 0.1.0, python: 3.11.7, numpy: 2.4.6, opencv: 5.1.0, pinocchio: 4.1.0, ompl: '?', scipy: 1.17.1}
  inputs:
    urdf: {path: /work/shared/data/mbm/robots/ur5/ur5.urdf, sha256: eed1d28c2856f8b7c399477343da474231fac8eb43e3094253884f01dc800325}
