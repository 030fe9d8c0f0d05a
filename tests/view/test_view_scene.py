"""The viewer's scene against ground truth: the URDF read by yourdfpy (an FK of its own), the workcell,
the camera model and the input files.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

from pickplace.geometry import invert
from pickplace.view import OBSTACLE_RGB, PATH_RGB, ROBOT_RGB, build_scene, simplify_mesh
from view._view_inputs import write_inputs


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, ur5_table):
    return write_inputs(tmp_path_factory.mktemp("view"), ur5_table)


@pytest.fixture(scope="module")
def scene(inputs):
    from pickplace.stages import view_stage

    return view_stage("ur5_table", **inputs).result


def _urdf_fk(wc, q):
    """yourdfpy's FK: ``T_root_link`` of every link at ``q`` (robot joint order)."""
    import yourdfpy

    u = yourdfpy.URDF.load(str(wc.robot.source.urdf), load_meshes=False, build_collision_scene_graph=False)
    u.update_cfg(dict(zip(wc.robot.joint_names, q, strict=True)))
    return u, {name: u.get_transform(name, u.base_link) for name in u.link_map}


def _origin(u, link):
    o = u.link_map[link].visuals[0].origin
    return np.eye(4) if o is None else o


def test_robot_meshes_follow_the_urdf_at_trajectory_samples(scene, inputs, ur5_table):
    wc = ur5_table
    root = ET.parse(wc.robot.source.urdf).getroot()
    visuals = [(link.get("name"), v) for link in root.iter("link") for v in link.findall("visual")]
    robot = scene.of_kind("robot")
    # every <visual> of the URDF, plus the workcell's tool geometry (gripper body and fingers)
    assert len(robot) == len(visuals) + len(wc.robot.attached_geometry_names()) == 10
    assert all(m.color_rgb == ROBOT_RGB for m in robot)
    plan = json.loads(inputs["plan"].read_text())
    t, q = np.array(plan["trajectory"]["t"]), np.array(plan["trajectory"]["q"])
    a = scene.animation
    assert np.array_equal(a.t, t) and np.allclose(a.q, q)
    for k in (0, 77, 150, 300):
        u, T_link = _urdf_fk(wc, q[k])
        for link, _ in visuals:
            T_vis = T_link[link] @ _origin(u, link)
            assert np.abs(a.poses[f"/robot/{link}_0"][k] - T_vis).max() < 1e-9, (link, k)
        T_tool = T_link[wc.robot.tool_link] @ wc.robot.T_link_tool
        assert np.abs(a.tool_path[k] - T_tool[:3, 3]).max() < 1e-9
        # the gripper body rides on the tool: its pose is the tool's times its offset in the workcell
        assert np.abs(a.poses["/robot/tool_0"][k][:3, 3] - (T_tool @ [0, 0, -0.10, 1])[:3]).max() < 1e-9
    # the drawn meshes start where the animation starts
    for m in robot:
        assert np.abs(m.T_base_item - a.poses[m.name][0]).max() < 1e-12
    # the mesh is the file's, simplified: same extent within a few millimetres
    import trimesh

    go = [g for g in robot if g.name == "/robot/upper_arm_link_0"][0]
    fname = [v for n, v in visuals if n == "upper_arm_link"][0].find("geometry/mesh").get("filename")
    share = wc.robot.source.package_dirs[0]
    full = trimesh.load(str(share / fname.removeprefix("package://")), force="mesh")
    assert len(go.faces) <= 5000 < len(full.faces)
    assert np.abs(go.vertices.min(0) - full.vertices.min(0)).max() < 0.005
    assert np.abs(go.vertices.max(0) - full.vertices.max(0)).max() < 0.005
    path = [ln for ln in scene.lines if ln.kind == "path"][0]
    assert path.color_rgb == PATH_RGB and len(path.segments) == len(t) - 1
    assert np.allclose(path.segments[:, 0], a.tool_path[:-1]) and np.allclose(
        path.segments[:, 1], a.tool_path[1:]
    )


def test_obstacles_are_the_workcell_s(scene, ur5_table):
    obs = scene.of_kind("obstacle")
    assert [m.name for m in obs] == [f"/obstacles/{o.name}" for o in ur5_table.obstacles] and len(obs) == 13
    for m, o in zip(obs, ur5_table.obstacles, strict=True):
        assert m.color_rgb == OBSTACLE_RGB and np.array_equal(m.T_base_item, o.T_base_obs)
        ext = m.vertices.max(0) - m.vertices.min(0)
        want = o.size if o.type == "box" else (2 * o.size[0], 2 * o.size[0], o.size[1])
        assert np.allclose(ext, want, atol=1e-6 if o.type == "box" else 2e-3), o.name


def test_camera_frames_and_frustum_corners(scene, inputs, ur5_table):
    T_left = np.array(yaml.safe_load(inputs["handeye"].read_text())["T_base_cam"])
    left, right = scene.cameras
    assert np.array_equal(left.T_base_cam, T_left)  # handeye.yaml's, not the workcell's nominal pose
    rig = ur5_table.stereo
    assert np.allclose(right.T_base_cam, T_left @ invert(rig.T_right_left))
    # right centre at the baseline along the left camera's x axis
    assert np.allclose(
        invert(T_left)[:3] @ np.append(right.T_base_cam[:3, 3], 1), [rig.baseline, 0, 0], atol=1e-9
    )
    for cam, model in ((left, rig.left), (right, rig.right)):
        w, h = model.image_size
        c_cam = (invert(cam.T_base_cam) @ np.c_[cam.corners_base(), np.ones(4)].T)[:3].T
        assert np.allclose(c_cam[:, 2], 0.3)
        uv = (model.K @ c_cam.T).T
        assert np.allclose(uv[:, :2] / uv[:, 2:], [[0, 0], [w, 0], [w, h], [0, h]], atol=1e-9)
        seg = cam.segments()
        assert seg.shape == (8, 2, 3) and np.allclose(seg[:4, 0], cam.T_base_cam[:3, 3])


def test_detections_and_board_poses(scene, inputs, ur5_table):
    dets = json.loads(inputs["detections"].read_text())
    objs = scene.of_kind("object")
    assert len(objs) == 1 and np.allclose(objs[0].T_base_item, dets[0]["T_base_obj"])
    spec = ur5_table.object("red_box")
    assert objs[0].color_rgb == tuple(reversed(spec.color_bgr))
    assert np.allclose(objs[0].vertices.max(0) - objs[0].vertices.min(0), spec.size)
    names = {f.label for f in scene.frames if f.name.startswith("/object_frames/")}
    assert names == {"red_box", "mystery"} and any("mystery" in n for n in scene.notes)
    # boards: FK of each sample's joints (stored in reverse order in samples.csv) times the mount
    from pickplace.calibration.session import read_session

    sess = read_session(inputs["session"], check_images=False)
    T_tb = np.array(yaml.safe_load(inputs["handeye"].read_text())["T_tool_board"])
    boards = [f for f in scene.frames if f.name.startswith("/session/")]
    assert len(boards) == len(sess.samples) == 5
    for f, smp in zip(boards, sess.samples, strict=True):
        u, T_link = _urdf_fk(ur5_table, np.asarray(smp.q)[::-1])
        T_want = T_link[ur5_table.robot.tool_link] @ ur5_table.robot.T_link_tool @ T_tb
        assert np.abs(f.T_base_frame - T_want).max() < 1e-9
    rims = [ln for ln in scene.lines if ln.kind == "board"][0].segments
    assert rims.shape == (4 * 5, 2, 3)


def test_without_results_and_frame_cap(ur5_table, inputs):
    bare = build_scene(ur5_table)
    assert bare.animation is None and not bare.of_kind("object") and len(bare.cameras) == 2
    home = {m.name: m.T_base_item for m in bare.of_kind("robot")}
    u, T_link = _urdf_fk(ur5_table, ur5_table.home)
    assert np.allclose(home["/robot/wrist_3_link_0"], T_link["wrist_3_link"] @ _origin(u, "wrist_3_link"))
    plan = json.loads(inputs["plan"].read_text())
    few = build_scene(ur5_table, plan, max_frames=40)
    t = np.array(plan["trajectory"]["t"])
    assert len(few.animation.t) == 40 and few.animation.t[0] == t[0] and few.animation.t[-1] == t[-1]
    assert few.animation.frame_at(1.5) == int(np.searchsorted(few.animation.t, 1.5, side="right") - 1)


def test_simplify_mesh_keeps_the_shape():
    import trimesh

    m = trimesh.creation.icosphere(subdivisions=6, radius=0.1)  # 81920 faces
    V, F = simplify_mesh(m.vertices, m.faces, 3000)
    assert len(F) <= 3000 and F.max() < len(V)
    r = np.linalg.norm(V, axis=1)
    assert r.max() <= 0.1 + 1e-12 and r.min() > 0.095
    V2, F2 = simplify_mesh(m.vertices, m.faces, 10**6)
    assert len(F2) == len(m.faces)


def test_session_without_a_mount_is_refused(ur5_table, inputs):
    from pickplace.calibration.session import read_session
    from pickplace.errors import InputError

    wc = ur5_table
    sess = read_session(inputs["session"], check_images=False)
    marker = wc.marker
    try:
        wc.marker = None
        with pytest.raises(InputError, match="no board mount"):
            build_scene(wc, session=sess)
    finally:
        wc.marker = marker


def test_a_urdf_without_visuals_is_drawn_by_its_collision_geometry():
    from pickplace.workcell import load_workcell

    wc = load_workcell("lab6r_bench")  # lab6r.urdf has collision cylinders only
    scene = build_scene(wc)
    r = wc.robot
    drawn = {m.name.removeprefix("/robot/") for m in scene.of_kind("robot")}
    assert drawn == {g.name for g in r.collision_model.geometryObjects} - set(r.world_geometry_names())
    assert "robot lab6r: collision geometry" in scene.notes
    for m in scene.of_kind("robot"):
        g = r.collision_model.geometryObjects[r.collision_model.getGeometryId(m.name.removeprefix("/robot/"))]
        if hasattr(g.geometry, "radius") and hasattr(g.geometry, "halfLength"):  # a cylinder: its size
            ext = m.vertices.max(0) - m.vertices.min(0)
            assert np.allclose(ext, [2 * g.geometry.radius] * 2 + [2 * g.geometry.halfLength], atol=2e-3)
