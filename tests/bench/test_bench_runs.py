"""bench planners / bench mbm end to end on tiny runs: outputs, --jobs independence, the dense re-check."""

import json
import math
import sqlite3

import numpy as np
import pytest

from conftest import shared_data
from pickplace.bench import PLANNER_COLUMNS, MbmRun, QueryRun, read_runs_csv
from pickplace.bench.planners import PlannersBenchOptions, make_queries, run_planners_bench
from pickplace.bench.validate import dense_check
from pickplace.cli import main


def test_dense_check_interpolates(ur5_table):
    r = ur5_table.robot
    rng = np.random.default_rng(3)
    # two free configurations whose straight line crosses a collision between the endpoints
    for _ in range(2000):
        a, b = r.random_q(rng), r.random_q(rng)
        if r.in_collision(a) or r.in_collision(b):
            continue
        mids = [a + (b - a) * t for t in np.linspace(0, 1, 60)[1:-1]]
        if any(r.in_collision(m) for m in mids):
            break
    else:
        pytest.fail("no blocked pair found")
    coarse = dense_check(r, [a, b], max_step_rad=10.0)  # endpoints only
    assert coarse.valid and coarse.states_checked == 2
    fine = dense_check(r, [a, b])
    assert not fine.valid and fine.reason == "in collision" and r.in_collision(fine.first_bad)
    assert not dense_check(r, [a, r.upper + 0.1]).valid
    assert dense_check(r, [ur5_table.home]).valid


def test_queries_are_free_blocked_and_seeded(ur5_table):
    q1 = make_queries(ur5_table, 4, seed=5, home_query=False)
    q2 = make_queries(ur5_table, 4, seed=5, home_query=False)
    assert all(
        np.array_equal(a.start, b.start) and np.array_equal(a.goal, b.goal)
        for a, b in zip(q1, q2, strict=True)
    )
    r = ur5_table.robot
    for q in q1:
        assert r.is_collision_free(q.start) and r.is_collision_free(q.goal) and not q.direct_free
        assert not dense_check(r, [q.start, q.goal]).valid  # the straight line really is blocked


def test_results_do_not_depend_on_jobs():
    # RRTConnect is deterministic for a seed when it finishes inside its time limit: solved, states on
    # the raw path and the number of validity checks must agree between 1 and 2 processes
    opt = dict(
        planners=("rrtconnect",), runs=2, queries=1, time_s=20.0, seed=11, simplify=False, home_query=False
    )
    one = run_planners_bench("ur5_table", PlannersBenchOptions(jobs=1, **opt), progress=False)
    two = run_planners_bench("ur5_table", PlannersBenchOptions(jobs=2, **opt), progress=False)
    key = [
        (r.planner, r.run, r.query, r.seed, r.solved, r.states_before, r.collision_checks) for r in one.runs
    ]
    assert key == [
        (r.planner, r.run, r.query, r.seed, r.solved, r.states_before, r.collision_checks) for r in two.runs
    ]
    assert len(key) == 4 and all(k[4] for k in key)
    assert len({k[3] for k in key}) == 2  # one seed per run


def test_rrt_results_do_not_depend_on_jobs():
    # plain RRT is deterministic for a seed as well when it finishes inside its limit
    opt = dict(planners=("rrt",), runs=2, queries=1, time_s=30.0, seed=5, simplify=False, home_query=False)
    one = run_planners_bench("ur5_table", PlannersBenchOptions(jobs=1, **opt), progress=False)
    two = run_planners_bench("ur5_table", PlannersBenchOptions(jobs=2, **opt), progress=False)
    key = [(r.run, r.query, r.seed, r.solved, r.states_before, r.collision_checks) for r in one.runs]
    assert key == [(r.run, r.query, r.seed, r.solved, r.states_before, r.collision_checks) for r in two.runs]
    assert len(key) == 4 and all(k[3] for k in key)


def test_mbm_results_do_not_depend_on_jobs():
    # each problem seeds its own planner: which worker solves it, after which other problems, must
    # not change the outcome (solved, raw path states, checks, the path itself)
    from pickplace.bench.mbm import MbmBenchOptions, run_mbm_bench

    sd = shared_data("mbm", "problems", "panda", "table_pick_panda")
    rd = shared_data("mbm", "robots")
    opt = dict(planners=("rrtconnect",), time_s=30.0, seed=3, simplify=False, max_problems=4, save_paths=True)
    one = run_mbm_bench([sd], rd, MbmBenchOptions(jobs=1, **opt), progress=False)
    two = run_mbm_bench([sd], rd, MbmBenchOptions(jobs=2, **opt), progress=False)
    key = [(r.problem, r.seed, r.solved, r.states_before, r.collision_checks) for r in one.runs]
    assert key == [(r.problem, r.seed, r.solved, r.states_before, r.collision_checks) for r in two.runs]
    assert len(key) == 4 and all(k[2] for k in key)
    assert sum(k[3] > 2 for k in key) >= 2  # planned, not answered by the direct edge
    assert one.paths.keys() == two.paths.keys()
    for k in one.paths:
        assert np.array_equal(np.array(one.paths[k][1]), np.array(two.paths[k][1]))


def test_cli_bench_planners_writes_everything(tmp_path, capsys):
    out = tmp_path / "bp"
    rc = main(
        [
            "bench",
            "planners",
            "--planners",
            "prm,rrtconnect",
            "--runs",
            "1",
            "--queries",
            "1",
            "--time",
            "0.5",
            "--seed",
            "2",
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    assert rc == 0
    for f in ("runs.csv", "summary.md", "summary.json", "boxplots.png", "queries.json", "ompl/ur5_table.log"):
        assert (out / f).is_file(), f
    assert not (tmp_path / "bp.partial.csv").exists()  # the partial CSV goes once the run completes
    runs = read_runs_csv(out / "runs.csv", QueryRun)
    assert (out / "runs.csv").read_text().splitlines()[0] == ",".join(PLANNER_COLUMNS)
    assert [(r.planner, r.run, r.query) for r in runs] == [
        ("prm", 0, 0),
        ("prm", 0, 1),
        ("rrtconnect", 0, 0),
        ("rrtconnect", 0, 1),
    ]
    prm = runs[0]
    # a fixed-time construction lasts at least its time (it may overrun by an edge check on a busy
    # machine); the roadmap is whatever that time gave (possibly nothing on a heavily loaded machine)
    assert 0.45 <= prm.construct_s < 30 and prm.milestones >= 0 and prm.construct_checks >= 0
    assert runs[2].construct_s == runs[2].query_s  # a tree planner's construction is its first solve
    md = (out / "summary.md").read_text()
    assert "| prm | 1 | 2 |" in md and "| rrtconnect | 1 | 2 |" in md and "## Interpretation" in md
    stats = pytest.importorskip("ompl._benchmark_statistics")
    stats.readBenchmarkLog(str(tmp_path / "b.db"), [str(out / "ompl/ur5_table.log")], False)
    con = sqlite3.connect(tmp_path / "b.db")
    assert con.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 4


def test_cli_bench_mbm_saves_rechecked_paths(tmp_path):
    sd = shared_data("mbm", "problems", "panda", "table_pick_panda")
    rd = shared_data("mbm", "robots")
    out = tmp_path / "mbm"
    rc = main(
        [
            "bench",
            "mbm",
            "--robot-dir",
            str(rd),
            "--problems",
            str(sd),
            "--max-problems",
            "2",
            "--time",
            "5",
            "--save-paths",
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    assert rc == 0
    runs = read_runs_csv(out / "runs.csv", MbmRun)
    assert [r.problem for r in runs] == ["0001", "0002"] and all(r.set == "table_pick_panda" for r in runs)
    assert "| table_pick_panda | rrtconnect | 2 |" in (out / "summary.md").read_text()
    from pickplace.robot import Robot, resolve_robot
    from pickplace.workcell import load_moveit_request, load_moveit_scene, make_workcell

    solved = [r for r in runs if r.solved]
    assert solved, "the Panda's table_pick problems are easy: at least one of two must be solved"
    robot = Robot(resolve_robot(str(rd / "panda" / "panda.urdf")))
    for r in solved:
        d = json.loads((out / "paths" / r.set / f"{r.problem}_{r.planner}.json").read_text())
        assert d["joint_names"] == robot.joint_names
        wc = make_workcell(
            Robot(resolve_robot(str(rd / "panda" / "panda.urdf"))),
            load_moveit_scene(sd / f"scene{r.problem}.yaml"),
        )
        s, g = load_moveit_request(sd / f"request{r.problem}.yaml", wc.robot.joint_names)
        W = np.array(d["waypoints"])
        assert np.allclose(W[0], s) and np.allclose(W[-1], g)
        assert dense_check(wc.robot, W).valid == r.valid
        assert math.isfinite(r.length) and r.length == pytest.approx(
            float(np.sum(np.linalg.norm(np.diff(W, axis=0), axis=1)))
        )


def test_cli_bench_bad_input_exit_2(tmp_path, capsys):
    assert main(["bench", "planners", "--planners", "nosuch", "--out", str(tmp_path / "x")]) == 2
    assert "nosuch" in capsys.readouterr().err
    assert (
        main(
            [
                "bench",
                "mbm",
                "--robot-dir",
                str(tmp_path),
                "--problems",
                str(tmp_path / "none"),
                "--out",
                str(tmp_path / "y"),
            ]
        )
        == 2
    )
    assert not (tmp_path / "x").exists() and not (tmp_path / "y").exists()


def test_bad_simplifier_is_refused_before_anything_runs(tmp_path, capsys):
    """`--simplifier` outside shortcut|ompl: argparse exit 2 on both bench verbs, nothing written; the
    library options refuse it in one line naming the parameter."""
    from pickplace.bench.mbm import MbmBenchOptions
    from pickplace.errors import InputError
    from pickplace.planning.planners import PlannerOptions

    for verb in (["planners"], ["mbm", "--robot-dir", str(tmp_path), "--problems", str(tmp_path)]):
        with pytest.raises(SystemExit) as e:
            main(["bench", *verb, "--simplifier", "bspline", "--out", str(tmp_path / "o")])
        assert e.value.code == 2 and "--simplifier" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
    for make in (PlannerOptions, PlannersBenchOptions, MbmBenchOptions):
        with pytest.raises(InputError, match="`simplifier`.*bspline") as e:
            make(simplifier="bspline")
        assert "\n" not in str(e.value)
