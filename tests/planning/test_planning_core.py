"""Planning core: the sphere-accelerated checker equals the exact check; planned paths pass an
independent dense check at 0.5 deg; a small MotionBenchMaker smoke run."""

import warnings

import numpy as np
import pytest
from ompl import util as ou

from conftest import shared_data
from pickplace.errors import InputError
from pickplace.planning.collision import CollisionChecker, bisection_order, interpolate_edge
from pickplace.planning.planners import PlannerOptions, check_path, plan_joint_path
from pickplace.robot import Robot, resolve_robot
from pickplace.workcell import load_moveit_request, load_moveit_scene, load_workcell, make_workcell

warnings.filterwarnings("ignore")
ou.setLogLevel(ou.LOG_WARN)
STEP = np.radians(0.5)


@pytest.fixture(scope="module")
def wc():
    return load_workcell()


def free_pairs(robot, rng, n):
    out = []
    while len(out) < n:
        q = robot.random_q(rng)
        if not robot.in_collision(q):
            out.append(q)
    return out


def test_bisection_order_is_a_permutation_middle_first():
    o = bisection_order(9)
    assert sorted(o.tolist()) == list(range(9)) and o[0] == 4


def test_checker_equals_exact_check(wc):
    r = wc.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(0)
    Q = np.array([r.random_q(rng) for _ in range(400)])
    exact = np.array([r.in_collision(q) for q in Q])
    assert 0.1 < exact.mean() < 0.9  # both outcomes exercised
    assert np.array_equal(ch.states_in_collision(Q), exact)


def test_single_state_check_equals_exact_check(wc, mbm_ur5):
    """The broad-phase single-state check gives Robot.in_collision's answer (default cell with its
    tool, and the MBM UR5 in a table_pick scene)."""
    for w, seed in ((wc, 6), (mbm_ur5, 7)):
        r = w.robot
        ch = CollisionChecker(r)
        rng = np.random.default_rng(seed)
        Q = [r.random_q(rng) for _ in range(300)]
        exact = [r.in_collision(q) for q in Q]
        assert 0.05 < np.mean(exact) < 0.95
        assert [ch.in_collision_exact(q) for q in Q] == exact


def test_edge_check_never_misses_a_dense_collision(wc):
    r = wc.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(1)
    blocked, free = [], []
    while len(blocked) < 3 or len(free) < 3:  # edges between free ends, half of them blocked inside
        a, b = free_pairs(r, rng, 2)
        dense_free = not any(r.in_collision(q) for q in interpolate_edge(a, b, STEP))
        (free if dense_free else blocked).append((a, b))
    for a, b in blocked[:3]:
        assert not ch.edge_free(a, b, STEP)
    n_ok = sum(ch.edge_free(a, b, STEP) for a, b in free[:3])
    assert n_ok == 3  # free at 0.5 deg samples; the continuous check may only refuse true grazes


def test_prepare_follows_the_world_and_changes_no_answer(wc):
    """``prepare`` (what a planner calls before its clock) re-reads a world changed since the checker
    was built and leaves every answer as a fresh checker's."""
    import coal

    r = wc.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(11)
    a, b = free_pairs(r, rng, 2)
    q_mid = (a + b) / 2
    T = r.fk(q_mid, r.tool_link)
    r.add_geometry("prepare_blocker", coal.Sphere(0.05), T.copy())
    try:
        assert r.in_collision(q_mid)
        ch.prepare()
        ch.prepare()  # a second call only checks the world
        assert ch._version is r.geom_data
        fresh = CollisionChecker(r)
        edges = [(a, b)] + [tuple(free_pairs(r, rng, 2)) for _ in range(6)]
        mine = [ch.edge_free(p, q, STEP) for p, q in edges]
        assert mine == [fresh.edge_free(p, q, STEP) for p, q in edges]
        assert not mine[0]  # the edge through the new sphere
    finally:
        r.remove_geometry("prepare_blocker")


def test_rrtconnect_path_passes_dense_check(wc):
    r = wc.robot
    # from home to a free configuration that the straight edge cannot reach
    q0 = wc.home
    ch = CollisionChecker(r)
    rng = np.random.default_rng(5)
    while True:
        q1 = free_pairs(r, rng, 1)[0]
        if not ch.edge_free(q0, q1, STEP):
            break
    res = plan_joint_path(wc, q0, q1, PlannerOptions("rrtconnect", 2.0, seed=3))
    assert res.solved and res.valid
    assert np.allclose(res.waypoints[0], q0) and np.allclose(res.waypoints[-1], q1)
    assert check_path(r, res.waypoints, STEP)[0]


def test_start_in_collision_is_reported(wc):
    r = wc.robot
    bad = np.array([0.0, -0.2, 1.0, 0.0, 0.0, 0.0])  # forearm down through the table
    assert r.in_collision(bad)
    res = plan_joint_path(wc, bad, wc.home, PlannerOptions(time_s=0.2))
    assert not res.solved and "start in collision" in res.message


def test_unknown_planner_is_input_error():
    with pytest.raises(InputError):
        PlannerOptions("nosuch")


def test_check_path_finds_the_bad_segment(wc):
    r = wc.robot
    bad = np.array([0.0, -0.2, 1.0, 0.0, 0.0, 0.0])
    ok, i = check_path(r, np.vstack([wc.home, wc.home + 0.01, bad]), STEP)
    assert not ok and i == 1


@pytest.mark.parametrize("robot_name", ["panda", "ur5"])
def test_mbm_smoke(robot_name):
    root = shared_data("mbm")
    rd = root / "robots" / robot_name
    robot = Robot(resolve_robot(str(rd / f"{robot_name}.urdf")))
    sd = root / "problems" / robot_name / f"table_pick_{robot_name}"
    solved = 0
    for i in (1, 3, 5):
        wc = make_workcell(robot, load_moveit_scene(sd / f"scene{i:04d}.yaml"))
        q0, q1 = load_moveit_request(sd / f"request{i:04d}.yaml", robot.joint_names)
        res = plan_joint_path(wc, q0, q1, PlannerOptions("rrtconnect", 5.0, seed=i))
        solved += res.solved
        if res.solved:
            assert res.valid and check_path(robot, res.waypoints, STEP)[0]
        for o in list(wc.obstacles):
            robot.remove_geometry(o.name)
    assert solved >= 2


@pytest.fixture(scope="module")
def mbm_ur5():
    """The MotionBenchMaker UR5 (concave Robotiq gripper meshes) in a table_pick scene."""
    root = shared_data("mbm")
    robot = Robot(resolve_robot(str(root / "robots" / "ur5" / "ur5.urdf")))
    sd = root / "problems" / "ur5" / "table_pick_ur5"
    wc = make_workcell(robot, load_moveit_scene(sd / "scene0002.yaml"))
    yield wc
    for o in list(wc.obstacles):
        robot.remove_geometry(o.name)


def test_hull_bound_never_exceeds_mesh_distance(mbm_ur5):
    import pinocchio as pin

    r = mbm_ur5.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(2)
    cm, gd = r.collision_model, r.collision_model.createData()
    tight = 0
    for _ in range(40):
        q = r.random_q(rng)
        lb = ch.distance_lower_bounds(q)
        pin.updateGeometryPlacements(r.model, r.model.createData(), cm, gd, q)
        exact = np.array([pin.computeDistance(cm, gd, k).min_distance for k in range(ch.n_pairs)])
        free = exact > 0
        assert np.all(lb[free] <= exact[free] + 1e-9)
        tight += np.count_nonzero(np.abs(lb[free] - exact[free]) < 0.01)
    assert tight > 0.5 * 40 * ch.n_pairs * 0.5  # the bound is useful, not just safe


def test_edge_check_on_meshes_never_misses_a_dense_collision(mbm_ur5):
    r = mbm_ur5.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(4)
    blocked, free = 0, 0
    for _ in range(200):
        a = free_pairs(r, rng, 1)[0]
        b = np.clip(a + rng.uniform(-2.0, 2.0, len(a)), r.lower, r.upper)  # edges of up to 2 rad
        if r.in_collision(b):
            continue
        dense_free = not any(r.in_collision(q) for q in interpolate_edge(a, b, STEP))
        got = ch.edge_free(a, b, STEP)
        assert dense_free or not got, "edge_free passed an edge with a collision at 0.5 deg"
        blocked += not dense_free
        free += got
        if blocked >= 4 and free >= 4:
            break
    assert blocked >= 4 and free >= 4  # both outcomes exercised


def test_convex_pieces_bound_where_the_hulls_touch(mbm_ur5):
    """Concave meshes: where two hulls touch but the meshes are apart, the pieces' bound is used; it
    must stay below the mesh distance and mostly be positive (else it is useless)."""
    import pinocchio as pin

    r = mbm_ur5.robot
    ch = CollisionChecker(r)
    cm, gd, hd = r.collision_model, r.collision_model.createData(), ch.hmodel.createData()
    data = r.model.createData()
    rng = np.random.default_rng(3)
    cases, positive = 0, 0
    for _ in range(3000):
        q = r.random_q(rng)
        pin.updateGeometryPlacements(r.model, data, cm, gd, q)
        pin.updateGeometryPlacements(r.model, data, ch.hmodel, hd)
        touch = [
            k
            for k in ch._piece_order
            if pin.computeDistance(ch.hmodel, hd, k).min_distance <= 0
            and pin.computeDistance(cm, gd, k).min_distance > 0
        ]
        if not touch:
            continue
        lb = ch.distance_lower_bounds(q)
        for k in touch:
            exact = pin.computeDistance(cm, gd, k).min_distance
            assert lb[k] <= exact + 1e-9
            cases += 1
            positive += lb[k] > 0
        if cases >= 30:
            break
    assert cases >= 30 and positive >= cases // 2


_AUTO_RUN = """
import json, sys, warnings
warnings.filterwarnings("ignore")
from pathlib import Path
from ompl import util as ou
ou.setLogLevel(ou.LOG_ERROR)
from pickplace.planning.planners import InterleavedPlanner, PlannerOptions, plan_joint_path
from pickplace.robot import Robot, resolve_robot
from pickplace.workcell import load_moveit_request, load_moveit_scene, make_workcell
InterleavedPlanner.FIRST_TURN_STATES = 40  # many short turns: their ends decide what each tree holds
urdf, scene, request = sys.argv[1:4]
robot = Robot(resolve_robot(urdf))
wc = make_workcell(robot, load_moveit_scene(Path(scene)))
q0, q1 = load_moveit_request(Path(request), robot.joint_names)
res = plan_joint_path(wc, q0, q1, PlannerOptions("auto", 20.0, seed=11, simplify=False))
print(json.dumps({"solved": res.solved, "valid": res.valid, "message": res.message,
                  "waypoints": res.waypoints.tolist()}))
"""


def test_auto_planner_solves_a_narrow_box_the_same_way_every_run():
    """``auto`` (RRT-Connect and LBKPIECE1 taking turns) on a hand-in-a-box problem that RRT-Connect
    alone needs about 2 s for: solved, valid by the independent dense check, and, its turns being
    counted in the states checked, the same path from the same seed in two fresh processes.
    """
    import json
    import subprocess
    import sys
    from pathlib import Path

    urdf = shared_data("mbm", "robots", "ur5") / "ur5.urdf"
    sd = Path(__file__).resolve().parents[2] / "benchmarks" / "narrow" / "ur5" / "box_ur5"
    args = [
        sys.executable,
        "-c",
        _AUTO_RUN,
        str(urdf),
        str(sd / "scene0001.yaml"),
        str(sd / "request0001.yaml"),
    ]
    procs = [subprocess.Popen(args, stdout=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [json.loads(p.communicate(timeout=300)[0].strip().splitlines()[-1]) for p in procs]
    a, b = outs
    assert a["solved"] and a["valid"] and a["message"] in ("solved by rrtconnect", "solved by lbkpiece1")
    W = np.array(a["waypoints"])
    robot = Robot(resolve_robot(str(urdf)))
    wc = make_workcell(robot, load_moveit_scene(sd / "scene0001.yaml"))
    try:
        q0, q1 = load_moveit_request(sd / "request0001.yaml", robot.joint_names)
        assert np.array_equal(W[0], q0) and np.array_equal(W[-1], q1)
        assert check_path(robot, W, STEP)[0]
    finally:
        for o in list(wc.obstacles):
            robot.remove_geometry(o.name)
    assert b == a  # same turns, same trees, same path


def test_auto_planner_without_a_checker_takes_timed_turns(wc):
    """``make_planner("auto", si)`` with no checker to count in: turns are time, and it still plans
    through OMPL's interface (setProblemDefinition, setup, solve) to an exact, dense-valid path."""
    from ompl import base as ob

    from pickplace.planning.planners import InterleavedPlanner, make_planner
    from pickplace.planning.space import from_state, make_space_information, to_state

    r = wc.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(7)
    while True:
        q1 = free_pairs(r, rng, 1)[0]
        if not ch.edge_free(wc.home, q1, STEP):
            break
    _, si = make_space_information(r, ch, STEP)
    p = make_planner("auto", si, 0.5)
    assert isinstance(p, InterleavedPlanner) and p.getName() == "auto"
    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(to_state(si, wc.home), to_state(si, q1))
    p.setProblemDefinition(pdef)
    p.setup()
    p.solve(10.0)
    assert pdef.hasExactSolution() and p.solved_by in InterleavedPlanner.MEMBERS
    W = np.array([from_state(s, r.nq) for s in pdef.getSolutionPath().getStates()])
    assert np.allclose(W[0], wc.home) and np.allclose(W[-1], q1)
    assert check_path(r, W, STEP)[0]


def test_a_grazing_self_contact_is_not_cleared():
    """An MBM UR5 state where the forearm's face slides along the wrist_2 link's: coal.distance puts
    the meshes 5.5e-7 m apart, coal.collide (``Robot.in_collision``) calls it a collision. The
    compiled pass once cleared the pair (its pieces' GJK gap was just above 0), so an RRT-Connect
    path on narrow shelf_ur5 0008 (seed 2) passed the planner's checks and failed the benchmark's
    re-check; a pair is now cleared only by a bound above ``CLEAR_TOL_M``. The edge the path took
    through that state must be found blocked too."""
    import math

    robot = Robot(resolve_robot(str(shared_data("mbm", "robots", "ur5") / "ur5.urdf")))
    a = np.array([1.3627456210656181, -0.0259230454512564, 1.4723907917778178, 1.0353960544667695,
                  0.735532686703212, 0.3480052983478416])  # fmt: skip
    b = np.array([-0.6476966463938337, 1.3542728408767735, 1.2341192897477045, 1.1516986522450259,
                  -0.5494719494136704, -0.20661279157601525])  # fmt: skip
    n = math.ceil(np.abs(b - a).max() / STEP)
    assert n == 231
    q = a + (b - a) * (154 / n)  # the dense check's sample 154 of that edge
    assert robot.in_collision(q) and ("forearm_link_0", "wrist_2_link_0") in robot.colliding_pairs(q)
    assert not robot.in_collision(a) and not robot.in_collision(b)
    ch = CollisionChecker(robot)
    assert ch.in_collision(q)
    assert not ch.edge_free(a, b, STEP)
    assert not ch.path_free(np.vstack([a, b]), STEP)[0]
