"""Grasp candidates and grasp/place selection: geometry of the candidates, and no configuration that
selection returns is in collision, checked on an independently loaded workcell with
``robot.colliding_pairs`` (with the held object attached where it is held), densely: the waypoints of
every straight line and the joint-space interpolation between them at <= 0.5 deg."""

from __future__ import annotations

import numpy as np
import pytest

from pickplace.geometry import make_T, rpy_to_R
from pickplace.grasp import (
    GraspOptions,
    attached_object,
    grasp_candidates,
    place_alternatives,
    select_grasps,
    select_grasps_report,
    select_places,
)
from pickplace.workcell import ObjectSpec, Obstacle, load_workcell, obstacle_geometry

TOL_POS = 1e-4  # the IK tolerance (0.1 mm / 0.01 deg)
TOL_ROT_DEG = 0.01


def _obj(shape, size, top=True, side=False):
    return ObjectSpec("o", shape, tuple(size), (0, 0, 0), (0, 0, 0), (1, 1, 1), None, top, side)


def _rot_err_deg(A, B):
    c = np.clip((np.trace(A[:3, :3].T @ B[:3, :3]) - 1) / 2, -1, 1)
    return np.degrees(np.arccos(c))


# ----------------------------------------------------------------------------------- candidates
def test_box_top_grasps_across_the_narrow_side_with_yaw_alternatives():
    box = _obj("box", (0.08, 0.06, 0.04))
    g = grasp_candidates(box, {"max_opening_m": 0.085, "finger_depth_m": 0.03})
    assert [c.name for c in g] == ["top_y_yaw0", "top_y_yaw180"]  # 80 mm + clearance does not fit
    for c in g:
        R = c.T_obj_tool[:3, :3]
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0)
        np.testing.assert_allclose(R[:, 2], [0, 0, -1], atol=1e-12)  # approach down
        assert abs(R[:, 0] @ [0, 1, 0]) == pytest.approx(1.0)  # fingers open across y
        assert c.width_m == pytest.approx(0.06)
        assert c.T_obj_tool[2, 3] == pytest.approx(0.02 - 0.03)  # finger depth below the top face
    # the two differ by 180 deg about the approach axis
    assert _rot_err_deg(g[0].T_obj_tool, g[1].T_obj_tool) == pytest.approx(180.0)
    np.testing.assert_allclose(g[0].T_obj_tool[:3, 0], -g[1].T_obj_tool[:3, 0], atol=1e-12)
    # both sides fit with a wider gripper, the narrow one first
    g2 = grasp_candidates(box, {"max_opening_m": 0.12, "finger_depth_m": 0.03})
    assert [c.name for c in g2][:2] == ["top_y_yaw0", "top_y_yaw180"] and len(g2) == 4
    assert grasp_candidates(box, {"max_opening_m": 0.05, "finger_depth_m": 0.03}) == []


def test_box_side_grasps_close_across_a_horizontal_side():
    box = _obj("box", (0.07, 0.05, 0.05), top=False, side=True)
    g = grasp_candidates(box, {"max_opening_m": 0.085, "finger_depth_m": 0.02})
    assert g and all(c.kind == "side" for c in g)
    for c in g:
        R = c.T_obj_tool[:3, :3]
        assert abs(R[2, 2]) < 1e-12 and abs(R[2, 0]) < 1e-12  # approach and fingers horizontal
        p = c.T_obj_tool[:3, 3]
        # the TCP sits finger_depth inside the face it enters
        half = 0.035 if abs(R[0, 2]) > 0.5 else 0.025
        assert np.linalg.norm(p) == pytest.approx(half - 0.02)
        assert p @ R[:, 2] < 0  # on the approach side


def test_cylinder_top_and_side_grasps():
    can = _obj("cylinder", (0.03, 0.10), top=True, side=True)
    g = grasp_candidates(can, {"max_opening_m": 0.085, "finger_depth_m": 0.03}, n_yaw=8, n_side=6)
    top = [c for c in g if c.kind == "top"]
    side = [c for c in g if c.kind == "side"]
    assert len(top) == 8 and len(side) == 12
    yaws = sorted(np.degrees(np.arctan2(c.T_obj_tool[1, 0], c.T_obj_tool[0, 0])) % 360 for c in top)
    np.testing.assert_allclose(np.diff(yaws), 45.0, atol=1e-9)
    for c in side:
        z = c.T_obj_tool[:3, 2]
        p = c.T_obj_tool[:3, 3]
        assert abs(z[2]) < 1e-12
        # approach points at the axis: the TCP lies on the line through the axis along z
        assert np.linalg.norm(np.cross(p, z)) < 1e-12
        assert np.linalg.norm(p) == pytest.approx(0.0)  # finger depth 3 cm >= radius: at the axis
    assert grasp_candidates(_obj("cylinder", (0.05, 0.1)), {"max_opening_m": 0.085}) == []


def test_place_alternatives():
    T = make_T(rpy_to_R([0, 0, 0.3]), [0.3, 0.4, 0.05])
    box = place_alternatives(_obj("box", (0.08, 0.06, 0.04)), T)
    assert len(box) == 2 and _rot_err_deg(box[0], box[1]) == pytest.approx(180.0)
    assert len(place_alternatives(_obj("box", (0.05, 0.05, 0.04)), T)) == 4
    cyl = place_alternatives(_obj("cylinder", (0.03, 0.1)), T, n_yaw=6)
    assert len(cyl) == 6
    for A in box + cyl:
        np.testing.assert_allclose(A[:3, 3], T[:3, 3])
        np.testing.assert_allclose(A[:3, 2], T[:3, 2], atol=1e-12)


# ------------------------------------------------------------------------------------ selection
@pytest.fixture(scope="module")
def wc():
    return load_workcell("ur5_table")


@pytest.fixture(scope="module")
def checker():
    """An independently loaded copy of the workcell: the reference collision check."""
    return load_workcell("ur5_table")


def _dense(qs, step=0.5 * np.pi / 180):
    """The waypoints and the joint-space interpolation between them at <= 0.5 deg per joint."""
    qs = np.atleast_2d(qs)
    out = [qs[0]]
    for a, b in zip(qs[:-1], qs[1:], strict=True):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        out += [a + (b - a) * k / n for k in range(1, n + 1)]
    return np.array(out)


def _assert_free(robot, qs, what):
    for q in _dense(qs):
        assert robot.within_limits(q), what
        pairs = robot.colliding_pairs(q)
        assert not pairs, f"{what}: {pairs}"


def _check_plan(p, wc_ref, obj, extra, contact_m=0.01):
    r = wc_ref.robot
    for T, q in ((p.T_base_pregrasp, p.q_pregrasp), (p.T_base_grasp, p.q_grasp), (p.T_base_lift, p.q_lift)):
        F = r.fk_tool(q)
        assert np.linalg.norm(F[:3, 3] - T[:3, 3]) <= TOL_POS and _rot_err_deg(F, T) <= TOL_ROT_DEG
    added = []
    try:
        for o in extra:
            r.add_geometry(o.name, obstacle_geometry(o), o.T_base_obs)
            added.append(o.name)
        _assert_free(r, p.approach_path, f"{p.grasp.name} approach")
        np.testing.assert_allclose(p.approach_path[0], p.q_pregrasp)
        np.testing.assert_allclose(p.approach_path[-1], p.q_grasp)
        np.testing.assert_allclose(p.lift_path[0], p.q_grasp)
        np.testing.assert_allclose(p.lift_path[-1], p.q_lift)
        # one IK branch: small joint steps along the straight lines
        assert np.abs(np.diff(p.approach_path, axis=0)).max() <= 0.2
        assert np.abs(np.diff(p.lift_path, axis=0)).max() <= 0.2
        heights = np.array([r.fk_tool(q)[2, 3] for q in p.lift_path]) - p.T_base_grasp[2, 3]
        _assert_free(r, p.lift_path[heights <= contact_m + 1e-9], f"{p.grasp.name} lift (contact)")
        with attached_object(r, obj, p.grasp.T_obj_tool):
            _assert_free(r, p.lift_path[heights > contact_m + 1e-9], f"{p.grasp.name} lift (held)")
            _assert_free(r, p.q_lift, f"{p.grasp.name} lift end (held)")
    finally:
        for n in added:
            r.remove_geometry(n)


def test_selected_grasps_are_collision_free_on_random_table_poses(wc, checker):
    rng = np.random.default_rng(7)
    t = wc.table
    n_plans = 0
    for obj in wc.objects:
        for _ in range(3):
            xy = [rng.uniform(*t.x_range), rng.uniform(*t.y_range)]
            T_obj = make_T(rpy_to_R([0, 0, rng.uniform(-np.pi, np.pi)]), [*xy, t.z_top + obj.height / 2])
            plans = select_grasps(wc, obj, T_obj, wc.home, options=GraspOptions(n_yaw=4, n_side=4))
            costs = [p.cost for p in plans]
            assert costs == sorted(costs)
            for p in plans:
                _check_plan(p, checker, obj, ())
            n_plans += len(plans)
    assert n_plans >= 10  # the table region is reachable: most poses give grasps
    assert wc.robot.world_geometry_names() == checker.robot.world_geometry_names()  # world restored
    assert wc.robot.attached_geometry_names() == checker.robot.attached_geometry_names()


def test_extra_obstacles_are_avoided_and_removed_after(wc, checker):
    obj = wc.object("blue_can")
    T_obj = make_T(t=[0.45, -0.15, wc.table.z_top + obj.height / 2])
    free_plans = select_grasps(wc, obj, T_obj, wc.home, options=GraspOptions(n_yaw=4, n_side=4))
    assert any(p.grasp.kind == "top" for p in free_plans)
    # a plate 6 cm above the can blocks every top approach
    lid = Obstacle("lid", "box", (0.3, 0.3, 0.01), make_T(t=T_obj[:3, 3] + [0, 0, 0.11]))
    plans, rejected = select_grasps_report(
        wc, obj, T_obj, wc.home, obstacles_extra=[lid], options=GraspOptions(n_yaw=4, n_side=4)
    )
    assert not any(p.grasp.kind == "top" for p in plans)
    assert any(name.startswith("top") for name, _ in rejected)
    for p in plans:
        _check_plan(p, checker, obj, [lid])
    assert "lid" not in wc.robot.world_geometry_names()


def test_selected_places_are_collision_free_with_the_object_attached(wc, checker):
    r = checker.robot
    for obj in (wc.object("red_box"), wc.object("blue_can")):
        T_obj = make_T(t=[0.42, -0.2, wc.table.z_top + obj.height / 2])
        grasps = select_grasps(wc, obj, T_obj, wc.home, options=GraspOptions(n_yaw=4, n_side=4))
        assert grasps
        g = grasps[0]
        for place in wc.places:
            plans = select_places(wc, obj, g.grasp, place, g.q_lift, options=GraspOptions(n_yaw=4))
            assert plans, f"{obj.name} -> {place.name}"
            for p in plans:
                F = r.fk_tool(p.q_place)
                assert np.linalg.norm(F[:3, 3] - p.T_base_place[:3, 3]) <= TOL_POS
                # the object ends where the place target (or its symmetric alternative) says
                T_obj_placed = F @ np.linalg.inv(g.grasp.T_obj_tool)
                np.testing.assert_allclose(T_obj_placed[:3, 3], place.T_base_place[:3, 3], atol=2e-4)
                assert abs(T_obj_placed[:3, 2] @ place.T_base_place[:3, 2] - 1) < 1e-6
                heights = np.array([r.fk_tool(q)[2, 3] for q in p.descent_path]) - p.T_base_place[2, 3]
                with attached_object(r, obj, g.grasp.T_obj_tool):
                    _assert_free(r, p.descent_path[heights > 0.01 + 1e-9], "descent (held)")
                _assert_free(r, p.descent_path, "descent (robot)")
                _assert_free(r, p.retreat_path, "retreat")
                assert np.abs(np.diff(p.descent_path, axis=0)).max() <= 0.2
    assert wc.robot.attached_geometry_names() == checker.robot.attached_geometry_names()


def test_unreachable_object_gives_no_plans_with_reasons(wc):
    obj = wc.object("red_box")
    plans, rejected = select_grasps_report(wc, obj, make_T(t=[2.5, 0, 0.02]), wc.home)
    assert plans == [] and rejected
    assert all("out_of_reach" in why for _, why in rejected)


def test_lab6r_workcell_grasps():
    wc6 = load_workcell("lab6r_bench")
    ref = load_workcell("lab6r_bench")
    obj = wc6.object("red_box")
    T_obj = make_T(t=[0.38, -0.05, wc6.table.z_top + obj.height / 2])
    plans = select_grasps(wc6, obj, T_obj, wc6.home)
    assert plans
    for p in plans:
        _check_plan(p, ref, obj, ())
    pl = select_places(wc6, obj, plans[0].grasp, wc6.places[0], plans[0].q_lift)
    assert pl, "no place plan for the lab6r bench"
    for p in pl:
        _assert_free(ref.robot, p.retreat_path, "lab6r retreat")
