kind: shelf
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
    position: [-0.415549, -0.23126, 0.372566]
    orientation: [-0.0, -0.0, -0.997682695, 0.068038521]
  dims: {half_width: 0.1286, half_height: 0.13707, thickness: 0.0213, depth: 0.11535, inner_depth: 0.16178, shelf_half_width: 0.29286,
    table_front: 0.14633, table_thickness: 0.04611, offset_y: 0.02956, offset_z: 0.00573}
- problem: '0002'
  tries: 1
  frame:
    position: [0.616782, 0.073957, 0.52214]
    orientation: [-0.0, 0.0, -0.128744468, 0.991677801]
  dims: {half_width: 0.13351, half_height: 0.16317, thickness: 0.03607, depth: 0.19074, inner_depth: 0.24575, shelf_half_width: 0.2577,
    table_front: 0.19051, table_thickness: 0.03074, offset_y: 0.00833, offset_z: -0.01345}
- problem: '0003'
  tries: 1
  frame:
    position: [-0.345359, -0.116534, 0.103139]
    orientation: [-0.0, -0.0, -0.976535834, 0.215354976]
  dims: {half_width: 0.14258, half_height: 0.15581, thickness: 0.01667, depth: 0.12216, inner_depth: 0.16632, shelf_half_width: 0.31591,
    table_front: 0.22419, table_thickness: 0.03835, offset_y: 0.02284, offset_z: 0.00752}
- problem: '0004'
  tries: 1
  frame:
    position: [0.45183, 0.079486, 0.121195]
    orientation: [0.0, 0.0, 0.050348055, 0.998731732]
  dims: {half_width: 0.12607, half_height: 0.13299, thickness: 0.02101, depth: 0.20373, inner_depth: 0.24232, shelf_half_width: 0.27997,
    table_front: 0.15144, table_thickness: 0.04813, offset_y: 0.07734, offset_z: -0.00414}
- problem: '0005'
  tries: 1
  frame:
    position: [-0.089917, 0.557015, 0.025861]
    orientation: [0.0, 0.0, 0.857247462, 0.514904641]
  dims: {half_width: 0.13236, half_height: 0.13033, thickness: 0.03798, depth: 0.12284, inner_depth: 0.17494, shelf_half_width: 0.40033,
    table_front: 0.15188, table_thickness: 0.03832, offset_y: 0.03152, offset_z: 0.00076}
- problem: '0006'
  tries: 2
  frame:
    position: [0.041698, -0.386475, 0.118864]
    orientation: [-0.0, 0.0, -0.642175719, 0.766557464]
  dims: {half_width: 0.15626, half_height: 0.15415, thickness: 0.03592, depth: 0.11697, inner_depth: 0.14596, shelf_half_width: 0.35731,
    table_front: 0.1703, table_thickness: 0.04949, offset_y: 0.01225, offset_z: 0.00831}
- problem: '0007'
  tries: 1
  frame:
    position: [-0.446986, -0.232523, 0.485761]
    orientation: [-0.0, -0.0, -0.981760364, 0.190122562]
  dims: {half_width: 0.12551, half_height: 0.15379, thickness: 0.01039, depth: 0.20943, inner_depth: 0.24443, shelf_half_width: 0.31176,
    table_front: 0.08809, table_thickness: 0.04414, offset_y: -0.06578, offset_z: -0.0072}
- problem: 0008
  tries: 2
  frame:
    position: [-0.466567, 0.202679, 0.436307]
    orientation: [0.0, 0.0, 0.906322563, 0.422586572]
  dims: {half_width: 0.1266, half_height: 0.14753, thickness: 0.0111, depth: 0.18264, inner_depth: 0.21239, shelf_half_width: 0.42482,
    table_front: 0.12502, table_thickness: 0.02288, offset_y: 0.139, offset_z: -0.01409}
- problem: 0009
  tries: 1
  frame:
    position: [0.525594, 0.129153, 0.247443]
    orientation: [0.0, 0.0, 0.157158391, 0.98757341]
  dims: {half_width: 0.15057, half_height: 0.15008, thickness: 0.02995, depth: 0.20949, inner_depth: 0.25078, shelf_half_width: 0.35911,
    table_front: 0.05713, table_thickness: 0.04128, offset_y: 0.07707, offset_z: 0.00458}
- problem: '0010'
  tries: 1
  frame:
    position: [0.307272, -0.51854, 0.514433]
    orientation: [-0.0, 0.0, -0.529990836, 0.848003369]
  dims: {half_width: 0.16242, half_height: 0.15952, thickness: 0.01417, depth: 0.12906, inner_depth: 0.17725, shelf_half_width: 0.35703,
    table_front: 0.20445, table_thickness: 0.03301, offset_y: 0.0236, offset_z: 0.00338}
- problem: '0011'
  tries: 1
  frame:
    position: [-0.435504, -0.12393, 0.543878]
    orientation: [-0.0, -0.0, -0.950962875, 0.309305045]
  dims: {half_width: 0.14653, half_height: 0.14135, thickness: 0.01599, depth: 0.18043, inner_depth: 0.23581, shelf_half_width: 0.25066,
    table_front: 0.1759, table_thickness: 0.04086, offset_y: -0.03033, offset_z: -0.0151}
- problem: '0012'
  tries: 1
  frame:
    position: [0.427127, 0.425264, 0.123727]
    orientation: [0.0, 0.0, 0.493957068, 0.869486294]
  dims: {half_width: 0.14526, half_height: 0.14554, thickness: 0.0284, depth: 0.1763, inner_depth: 0.23312, shelf_half_width: 0.38027,
    table_front: 0.12006, table_thickness: 0.0257, offset_y: 0.13353, offset_z: 0.01992}
- problem: '0013'
  tries: 1
  frame:
    position: [-0.575665, 0.253564, 0.327413]
    orientation: [0.0, 0.0, 0.934143443, 0.356897784]
  dims: {half_width: 0.15319, half_height: 0.14731, thickness: 0.01296, depth: 0.16917, inner_depth: 0.20052, shelf_half_width: 0.40719,
    table_front: 0.12752, table_thickness: 0.02778, offset_y: -0.03138, offset_z: -0.01669}
- problem: '0014'
  tries: 1
  frame:
    position: [-0.604683, -0.223885, 0.253215]
    orientation: [-0.0, -0.0, -0.961232293, 0.275739876]
  dims: {half_width: 0.13357, half_height: 0.14796, thickness: 0.01145, depth: 0.13813, inner_depth: 0.19201, shelf_half_width: 0.43321,
    table_front: 0.12337, table_thickness: 0.04096, offset_y: 0.15414, offset_z: -0.00342}
- problem: '0015'
  tries: 1
  frame:
    position: [-0.526772, 0.05339, 0.248584]
    orientation: [-0.0, -0.0, -0.9999995, 0.000999799]
  dims: {half_width: 0.12578, half_height: 0.13441, thickness: 0.03175, depth: 0.18187, inner_depth: 0.22646, shelf_half_width: 0.3574,
    table_front: 0.22068, table_thickness: 0.02981, offset_y: 0.06009, offset_z: -0.00373}
- problem: '0016'
  tries: 1
  frame:
    position: [-0.330894, -0.322701, 0.213715]
    orientation: [-0.0, -0.0, -0.971923661, 0.235296401]
  dims: {half_width: 0.12724, half_height: 0.15681, thickness: 0.03308, depth: 0.17164, inner_depth: 0.21523, shelf_half_width: 0.28939,
    table_front: 0.09993, table_thickness: 0.02447, offset_y: 0.04903, offset_z: -0.02054}
- problem: '0017'
  tries: 1
  frame:
    position: [0.189141, -0.290297, 0.283085]
    orientation: [-0.0, 0.0, -0.574387319, 0.818583659]
  dims: {half_width: 0.15899, half_height: 0.14638, thickness: 0.02171, depth: 0.12308, inner_depth: 0.17928, shelf_half_width: 0.27957,
    table_front: 0.11368, table_thickness: 0.04498, offset_y: -0.00371, offset_z: -0.0041}
- problem: 0018
  tries: 1
  frame:
    position: [0.146083, -0.598793, 0.142497]
    orientation: [-0.0, 0.0, -0.572602098, 0.819833421]
  dims: {half_width: 0.12892, half_height: 0.15403, thickness: 0.03422, depth: 0.16762, inner_depth: 0.21204, shelf_half_width: 0.35135,
    table_front: 0.15955, table_thickness: 0.03473, offset_y: 0.1329, offset_z: 0.02466}
- problem: 0019
  tries: 2
  frame:
    position: [-0.337049, 0.051576, 0.26637]
    orientation: [-0.0, -0.0, -0.987804961, 0.155696366]
  dims: {half_width: 0.1501, half_height: 0.14184, thickness: 0.02291, depth: 0.14277, inner_depth: 0.19853, shelf_half_width: 0.40034,
    table_front: 0.08462, table_thickness: 0.04719, offset_y: -0.11525, offset_z: 0.01272}
- problem: '0020'
  tries: 1
  frame:
    position: [-0.560645, -0.00058, 0.372002]
    orientation: [0.0, 0.0, 0.978728195, 0.205161205]
  dims: {half_width: 0.13288, half_height: 0.16183, thickness: 0.01616, depth: 0.11489, inner_depth: 0.17723, shelf_half_width: 0.31148,
    table_front: 0.11046, table_thickness: 0.02986, offset_y: -0.03114, offset_z: -0.02246}
- problem: '0021'
  tries: 1
  frame:
    position: [-0.162246, 0.557365, 0.391952]
    orientation: [0.0, 0.0, 0.899528929, 0.436861197]
  dims: {half_width: 0.15191, half_height: 0.15673, thickness: 0.02396, depth: 0.12656, inner_depth: 0.19217, shelf_half_width: 0.30086,
    table_front: 0.14209, table_thickness: 0.04289, offset_y: -0.03959, offset_z: 0.001}
- problem: '0022'
  tries: 1
  frame:
    position: [0.542978, 0.34027, 0.578994]
    orientation: [0.0, 0.0, 0.173338496, 0.984862308]
  dims: {half_width: 0.15497, half_height: 0.15356, thickness: 0.02942, depth: 0.17068, inner_depth: 0.21105, shelf_half_width: 0.29579,
    table_front: 0.13515, table_thickness: 0.04356, offset_y: -0.05184, offset_z: 0.00211}
- problem: '0023'
  tries: 1
  frame:
    position: [0.336317, 0.324751, 0.501592]
    orientation: [0.0, 0.0, 0.195650676, 0.980673653]
  dims: {half_width: 0.12554, half_height: 0.16255, thickness: 0.03441, depth: 0.19215, inner_depth: 0.25269, shelf_half_width: 0.26865,
    table_front: 0.23468, table_thickness: 0.02705, offset_y: -0.03075, offset_z: -0.02741}
- problem: '0024'
  tries: 1
  frame:
    position: [0.058587, -0.365443, 0.53894]
    orientation: [-0.0, 0.0, -0.433871264, 0.900974875]
  dims: {half_width: 0.1566, half_height: 0.14713, thickness: 0.03169, depth: 0.14218, inner_depth: 0.20521, shelf_half_width: 0.24276,
    table_front: 0.17965, table_thickness: 0.02765, offset_y: -0.04782, offset_z: 0.00292}
- problem: '0025'
  tries: 1
  frame:
    position: [-0.158039, -0.575975, 0.174058]
    orientation: [-0.0, -0.0, -0.859516082, 0.511108701]
  dims: {half_width: 0.16237, half_height: 0.16197, thickness: 0.0287, depth: 0.12252, inner_depth: 0.15115, shelf_half_width: 0.42514,
    table_front: 0.05571, table_thickness: 0.02385, offset_y: -0.01322, offset_z: 0.02646}
provenance:
  created: '2026-12-17T14:12:33+00:00'
  command: .venv/bin/pickplace bench narrow --robot-dir /work/shared/data/mbm/robots/panda --kind all --count 25 --seed 0
    --out benchmarks/narrow/panda
  versions: {pickplace: 0.1.0, python: 3.11.7, numpy: 2.4.6, opencv: 5.1.0, pinocchio: 4.1.0, ompl: '?', scipy: 1.17.1}
  inputs:
    urdf: {path: /work/shared/data/mbm/robots/panda/panda.urdf, sha256: f5853b4ff48619cc6980a470f5793d45b03afd45e32207b4e2f8cf6809ff7d17}
