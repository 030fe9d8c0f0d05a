"""Inverse kinematics: numerical solver against FK ground truth and lab6r's closed form.

Tolerances: the solver's own (0.1 mm / 0.01 deg), checked here by an independent FK. The success
rates asserted (>= 99 % on 100 poses) sit below the measured 100 % of scripts/bench_ik.py on 1000
poses (UR5, Panda, lab6r) to leave room for a loaded machine hitting the 30 ms time cap.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

from pickplace.dh import LAB6R_DH, dh_fk
from pickplace.errors import InputError
from pickplace.geometry import make_T, pose_to_T, rpy_to_R
from pickplace.ik import (
    IKOptions,
    ik_lab6r,
    lab6r_branches,
    pose_errors,
    reach_bound,
    solve_ik,
    solve_ik_all,
    solve_ik_lab6r,
)
from pickplace.robot import Robot, resolve_robot


@pytest.fixture(scope="module")
def robots():
    return {n: Robot(resolve_robot(n)) for n in ("ur5", "panda", "lab6r")}


def _targets(r, n, rng, free=True):
    out = []
    while len(out) < n:
        q = r.random_q(rng)
        if not free or not r.in_collision(q):
            out.append((q, r.fk_tool(q)))
    return out


@pytest.mark.parametrize("name", ["ur5", "panda", "lab6r"])
def test_random_reachable_poses_solved_within_tolerance(robots, name):
    r = robots[name]
    rng = np.random.default_rng(11)
    opts = IKOptions(time_limit_s=0.2)  # the rate, not the speed, is under test here
    ok = 0
    for _, T in _targets(r, 100, rng):
        res = solve_ik(r, T, options=opts, rng=rng)
        if not res.success:
            continue
        pe, re = pose_errors(r, res.q, T)
        assert pe <= 1e-4 and re <= 0.01, (pe, re)
        assert r.within_limits(res.q)
        assert not r.in_collision(res.q)
        assert res.pos_err_m == pytest.approx(pe, abs=1e-9)
        ok += 1
    assert ok >= 99


def test_looser_tolerance_is_met_not_exceeded(robots):
    r = robots["panda"]
    rng = np.random.default_rng(3)
    opts = IKOptions(pos_tol_m=2e-3, rot_tol_deg=0.5, check_collision=False)
    for _, T in _targets(r, 30, rng, free=False):
        res = solve_ik(r, T, options=opts, rng=rng)
        assert res.success
        pe, re = pose_errors(r, res.q, T)
        assert pe <= 2e-3 and re <= 0.5


def test_seeded_solution_is_the_nearby_branch(robots):
    r = robots["ur5"]
    rng = np.random.default_rng(5)
    for q, T in _targets(r, 20, rng):
        seed = q + rng.normal(0, 0.05, r.nq)
        res = solve_ik(r, T, q_seed=np.clip(seed, r.lower, r.upper), options=IKOptions(check_collision=False))
        assert res.success and res.restarts_used == 0
        assert np.abs(res.q - q).max() < 1e-3


def test_full_turn_joints_shift_to_the_copy_nearest_the_seed(robots):
    r = robots["ur5"]  # every UR5 joint spans [-2pi, 2pi]
    q = np.array([0.3, -1.2, 1.1, -1.4, -1.6, -0.2])
    T = r.fk_tool(q)
    seed = q.copy()
    seed[5] += 2 * np.pi - 0.02  # near the 2pi-shifted copy of joint 6
    res = solve_ik(r, T, q_seed=seed, options=IKOptions(check_collision=False))
    assert res.success
    assert res.q[5] == pytest.approx(q[5] + 2 * np.pi, abs=1e-3)


def test_position_only_mode(robots):
    r = robots["panda"]
    rng = np.random.default_rng(8)
    for _, T in _targets(r, 20, rng):
        T2 = T.copy()
        T2[:3, :3] = rpy_to_R(rng.uniform(-np.pi, np.pi, 3))  # an orientation it may not reach
        res = solve_ik(r, T2, options=IKOptions(position_only=True), rng=rng)
        assert res.success
        assert np.linalg.norm(r.fk_tool(res.q)[:3, 3] - T[:3, 3]) <= 1e-4


def test_unreachable_pose_is_reported_quickly(robots):
    for name in ("ur5", "panda", "lab6r"):
        r = robots[name]
        c, bound = reach_bound(r)
        T = make_T(t=c + np.array([3.0, 0.0, 0.0]))
        times = []
        for _ in range(7):
            t = time.perf_counter()
            res = solve_ik(r, T)
            times.append(time.perf_counter() - t)
        assert not res.success and res.reason == "out_of_reach"
        assert "reach" in res.message
        assert np.median(times) < 0.05
        assert solve_ik_all(r, T) == []


def test_unreachable_inside_the_bound_stops_at_the_time_cap(robots):
    r = robots["ur5"]
    c, hard = reach_bound(r)
    _, est = reach_bound(r, estimated=True)
    # beyond the estimated reach (0.97 m) but inside the loose hard bound (1.24 m): rejected at once
    res = solve_ik(r, make_T(t=c + [1.1, 0.0, 0.0]))
    assert res.reason == "out_of_reach" and res.iterations == 0
    # between the largest reach found (0.95 m) and the 2 % margin: tried, and capped in time
    T = make_T(t=c + np.array([0.99 * est, 0.0, 0.0]))
    cpu, wall = [], []
    for _ in range(5):
        t, tc = time.perf_counter(), time.thread_time()
        res = solve_ik(r, T)
        wall.append(time.perf_counter() - t)
        cpu.append(time.thread_time() - tc)
    assert not res.success and res.reason == "no_convergence"
    # the cap is 30 ms of CPU time, with a wall-clock backstop at 90 ms for a loaded machine
    assert np.median(cpu) < 0.05 and np.median(wall) < 0.1


def test_reach_bound_is_an_upper_bound(robots):
    rng = np.random.default_rng(2)
    for r in robots.values():
        c, bound = reach_bound(r)
        _, est = reach_bound(r, estimated=True)
        d = [np.linalg.norm(r.fk_tool(r.random_q(rng))[:3, 3] - c) for _ in range(3000)]
        assert max(d) <= est <= bound
        assert max(d) > 0.7 * bound  # and not uselessly loose (UR5: 0.95 m sampled, bound 1.24 m)
        assert max(d) > est / 1.03


def test_joint_limits_reason():
    r = Robot(resolve_robot("ur5"), limits={"shoulder_pan_joint": (-0.1, 0.1)})
    q = np.array([1.57, -1.0, 1.0, -1.5, -1.5, 0.0])
    res = solve_ik(r, r.fk_tool(q), options=IKOptions(time_limit_s=0.3))
    assert not res.success and res.reason == "joint_limits"
    assert "shoulder_pan_joint" in res.message


def test_in_collision_reason(ur5_table):
    r = ur5_table.robot
    T = pose_to_T([0.4, 0.1, -0.1], [np.pi, 0, 0])  # below the table top
    res = solve_ik(r, T, options=IKOptions(time_limit_s=0.3))
    assert not res.success and res.reason == "in_collision"
    assert "table" in res.message
    res2 = solve_ik(r, T, options=IKOptions(check_collision=False))
    assert res2.success and r.in_collision(res2.q)


def test_bad_input(robots):
    r = robots["ur5"]
    with pytest.raises(InputError):
        solve_ik(r, np.eye(3))
    with pytest.raises(InputError):
        solve_ik(r, np.eye(4), q_seed=np.zeros(5))
    bad = np.eye(4)
    bad[0, 0] = 2.0
    with pytest.raises(InputError):
        solve_ik(r, bad)
    with pytest.raises(InputError):
        IKOptions(pos_tol_m=0.0)


# ------------------------------------------------------------------------------ lab6r closed form
def _dh_limits():
    return np.array([r.lower for r in LAB6R_DH]), np.array([r.upper for r in LAB6R_DH])


def test_lab6r_closed_form_branches_reproduce_the_pose():
    lo, hi = _dh_limits()
    rng = np.random.default_rng(0)
    counts = []
    for _ in range(300):
        q = rng.uniform(lo, hi)
        T = dh_fk(LAB6R_DH, q)
        branches = lab6r_branches(T)
        counts.append(len(branches))
        for b in branches:
            assert np.abs(dh_fk(LAB6R_DH, b) - T).max() < 1e-9
        inlim = ik_lab6r(T)
        assert any(np.abs(b - q).max() < 1e-7 for b in inlim), "the generating q is a branch"
        for b in inlim:
            assert np.all(b >= lo - 1e-9) and np.all(b <= hi + 1e-9)
    assert max(counts) == 8 and min(counts) >= 1


def test_lab6r_closed_form_unreachable_is_empty():
    assert lab6r_branches(make_T(t=[2.0, 0.0, 0.5])) == []


def test_lab6r_numerical_agrees_with_closed_form(robots):
    """The default-run version (200 poses); scripts/bench_ik.py runs the 1000."""
    r = robots["lab6r"]
    lo, hi = _dh_limits()
    rng = np.random.default_rng(21)
    opts = IKOptions(check_collision=False, time_limit_s=0.2)
    near = 0
    n = 200
    for _ in range(n):
        q = rng.uniform(lo, hi)
        T = r.fk_tool(q)
        an = ik_lab6r(T)
        res = solve_ik(r, T, options=opts, rng=rng)
        assert res.success
        pe, re = pose_errors(r, res.q, T)
        assert pe <= 1e-4 and re <= 0.01
        # exactly a closed-form branch of the pose it reaches ...
        own = ik_lab6r(r.fk_tool(res.q))
        assert any(np.abs(res.q - b).max() < 1e-7 for b in own)
        # ... and, away from singularities, within 1e-3 rad of a branch of the target itself
        near += min(np.abs(res.q - b).max() for b in an) < 1e-3
    assert near >= 0.95 * n  # measured 98.4 % on 1000 (the rest: elbow straight or theta5 ~ 0)


def _min_singular_value(r, q) -> float:
    """Smallest singular value of the tool Jacobian (6 x nq, LOCAL) at q."""
    import pinocchio as pin

    J = pin.computeFrameJacobian(
        r.model, r.model.createData(), np.asarray(q, float), r.tool_frame_id, pin.LOCAL
    )
    return float(np.linalg.svd(J, compute_uv=False).min())


def test_lab6r_solve_ik_all_finds_the_closed_form_branches(robots):
    r = robots["lab6r"]
    rng = np.random.default_rng(4)
    opts = IKOptions(check_collision=False)
    done = 0
    while done < 6:
        q = r.random_q(rng)
        T = r.fk_tool(q)
        an = ik_lab6r(T)
        # away from singularities, where branches merge and a numerical solver meets a valley of
        # near-solutions within its tolerance: elbow straight (q3 = 0), wrist (q5 = 0), and any other
        # (wrist centre over the base axis: seen under load as 16 "distinct" solutions for 4 branches)
        if any(min(abs(b[2]), abs(b[4])) < 0.05 or _min_singular_value(r, b) < 0.05 for b in an):
            continue
        done += 1
        sols = solve_ik_all(r, T, options=opts, rng=rng, time_s=0.4)
        for s in sols:
            assert any(np.abs(s - b).max() < 1e-7 for b in ik_lab6r(r.fk_tool(s)))
        assert len(sols) == len(an)


def test_solve_ik_lab6r_uses_the_robots_tool_offset(ur5_table):
    from pickplace.workcell import load_workcell

    wc = load_workcell("lab6r_bench")
    r = wc.robot
    assert np.abs(r.T_link_tool[:3, 3]).max() > 0
    T = r.fk_tool(wc.home)
    sols = solve_ik_lab6r(r, T, q_seed=wc.home)
    assert np.abs(sols[0] - wc.home).max() < 1e-9
    for s in sols:
        assert np.abs(r.fk_tool(s) - T).max() < 1e-9


def test_collect_returns_the_solution_nearest_the_seed(robots):
    r = robots["lab6r"]
    rng = np.random.default_rng(9)
    checked = 0
    while checked < 3:
        q = r.random_q(rng)
        T = r.fk_tool(q)
        an = ik_lab6r(T)
        if len(an) < 4 or any(min(abs(b[2]), abs(b[4])) < 0.05 for b in an):
            continue
        checked += 1
        seed = np.clip(q + rng.normal(0, 0.6, 6), r.lower, r.upper)
        nearest = min(an, key=lambda b: np.abs(b - seed).sum())
        opts = IKOptions(check_collision=False, collect=40, time_limit_s=0.5)
        res = solve_ik(r, T, q_seed=seed, options=opts, rng=rng)
        assert res.success
        assert np.abs(res.q - nearest).max() < 1e-3


def test_collision_filter_does_not_depend_on_the_previous_check(robots):
    """IK trusts robot.in_collision for every solution it returns; with coal's cached GJK guess it
    missed about 3 % of lab6r penetrations depending on the configuration checked before (robot.py now
    disables the cache). Reference: a fresh coal.collide per pair."""
    import coal
    import pinocchio as pin

    r = robots["lab6r"]
    ref = Robot(resolve_robot("lab6r"))
    cm, gd = ref.collision_model, ref.geom_data
    rng = np.random.default_rng(5)
    mismatches = 0
    for _ in range(1500):
        q = r.random_q(rng)
        pin.updateGeometryPlacements(ref.model, ref.data, cm, gd, q)
        truth = False
        for cp in cm.collisionPairs:
            a, b = gd.oMg[cp.first], gd.oMg[cp.second]
            truth |= (
                coal.collide(
                    cm.geometryObjects[cp.first].geometry,
                    coal.Transform3s(a.rotation, a.translation),
                    cm.geometryObjects[cp.second].geometry,
                    coal.Transform3s(b.rotation, b.translation),
                    coal.CollisionRequest(),
                    coal.CollisionResult(),
                )
                > 0
            )
        mismatches += r.in_collision(q) != truth
    assert mismatches == 0


@pytest.mark.slow
@pytest.mark.parametrize("name", ["ur5", "panda", "lab6r"])
def test_issue_targets_on_1000_poses(robots, name):
    """The issue's numbers (>= 99.5 % within 0.1 mm / 0.01 deg; lab6r: agreement on 1000 poses),
    without the timing, which scripts/bench_ik.py reports."""
    r = robots[name]
    rng = np.random.default_rng(1000)
    ok = 0
    for q, T in _targets(r, 1000, rng):
        res = solve_ik(r, T, options=IKOptions(time_limit_s=0.2), rng=rng)
        if res.success:
            pe, re = pose_errors(r, res.q, T)
            ok += pe <= 1e-4 and re <= 0.01 and r.within_limits(res.q) and not r.in_collision(res.q)
        if name == "lab6r":
            assert any(np.abs(b - q).max() < 1e-7 for b in ik_lab6r(T))
            if res.success:
                assert any(np.abs(res.q - b).max() < 1e-7 for b in ik_lab6r(r.fk_tool(res.q)))
    assert ok >= 995
