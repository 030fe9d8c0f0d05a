"""bench: run records, runs.csv, summary arithmetic, the OMPL log round trip, seeds, the task pool."""

import math
import sqlite3

import numpy as np
import pytest

from pickplace.bench import (
    MBM_COLUMNS,
    PLANNER_COLUMNS,
    MbmRun,
    QueryRun,
    describe,
    map_tasks,
    read_runs_csv,
    summarize_mbm,
    summarize_planners,
    task_seed,
    write_runs_csv,
)
from pickplace.bench.ompl_log import mbm_experiment, planners_experiment, write_ompl_log
from pickplace.bench.summary import interpret_planners, mbm_table_md, planners_table_md

NAN = math.nan


def q(
    planner,
    run,
    query,
    construct,
    qs,
    solved=True,
    states=(4, 3),
    length=1.5,
    checks=100,
    milestones=-1,
    valid=True,
):
    return QueryRun(
        planner,
        run,
        query,
        7,
        construct,
        qs,
        0.001 if solved else NAN,
        solved,
        valid and solved,
        states[0] if solved else -1,
        states[1] if solved else -1,
        length if solved else NAN,
        checks,
        5000,
        milestones,
        "" if solved else "timeout",
    )


def tiny_runs():
    # PRM: 2 runs (construction 1 s and 3 s), queries 1..2 of run 0 and 1..3 of run 1, one unsolved
    runs = [
        q("prm", 0, 0, 1.0, 0.005, milestones=100),
        q("prm", 0, 1, 1.0, 0.01),
        q("prm", 0, 2, 1.0, 0.02),
        q("prm", 1, 0, 3.0, 0.006, milestones=300),
        q("prm", 1, 1, 3.0, 0.03),
        q("prm", 1, 2, 3.0, 0.04),
        q("prm", 1, 3, 3.0, 1.0, solved=False),
    ]
    # RRT: one run, each query a new solve; construct_s is the query-0 solve
    runs += [
        q("rrt", 0, 0, 0.2, 0.2, states=(30, 5)),
        q("rrt", 0, 1, 0.2, 0.1, states=(20, 4)),
        q("rrt", 0, 2, 0.2, 0.3, states=(40, 6), valid=False),
    ]
    return runs


def test_describe_exact_numbers():
    s = describe([0.04, 0.01, NAN, 0.03, 0.02])
    assert s.n == 4
    # numpy's linear percentiles by hand: positions (n-1)p = 0.75, 1.5, 2.25, 2.85
    assert s.median == pytest.approx(0.025)
    assert s.q25 == pytest.approx(0.0175) and s.q75 == pytest.approx(0.0325)
    assert s.iqr == pytest.approx(0.015) and s.p95 == pytest.approx(0.0385)
    assert math.isnan(describe([]).median) and describe([]).n == 0


def test_summary_arithmetic_on_hand_made_runs():
    prm, rrt = summarize_planners(tiny_runs())
    assert (prm.planner, prm.runs, prm.queries) == ("prm", 2, 7)
    assert prm.construct.median == pytest.approx(2.0) and prm.construct.iqr == pytest.approx(1.0)
    # reused-roadmap queries: 1..K only, solved only -> [0.01, 0.02, 0.03, 0.04]
    assert prm.query.n == 4 and prm.query.median == pytest.approx(0.025)
    assert prm.query.iqr == pytest.approx(0.015)
    assert prm.solved_pct == pytest.approx(600 / 7) and prm.valid_pct == pytest.approx(100.0)
    assert prm.milestones.median == pytest.approx(200.0)
    assert prm.states_before.median == 4
    assert rrt.runs == 1 and rrt.construct.median == pytest.approx(0.2)
    assert rrt.query.n == 2 and rrt.query.median == pytest.approx(0.2)  # queries 1, 2: 0.1 and 0.3
    assert rrt.states_before.median == 30 and rrt.states_before.iqr == pytest.approx(10.0)
    assert rrt.solved_pct == 100.0 and rrt.valid_pct == pytest.approx(200 / 3)
    md = planners_table_md([prm, rrt])
    assert "| prm | 2 | 7 | 2 (1) | 25 (15) |" in md
    assert "| rrt | 1 | 3 | 0.2 (0) | 200 (100) | 30 (10) |" in md
    text = "\n".join(interpret_planners([prm, rrt]))
    # break-even: 2 s of construction / (200 - 25) ms saved per query = 11 queries
    assert "about 11 queries" in text


def test_mbm_summary_p95_and_rates():
    # problem i: plan 10 (i + 1) ms, length 1 + i rad, 100 (i + 1) checks; 3 unsolved, 3 and 4 invalid
    runs = [
        MbmRun(
            "box",
            f"{i:04d}",
            "rrtconnect",
            i != 3,
            i not in (3, 4),
            0.01 * (i + 1),
            0.001,
            1.0 + i,
            10,
            3,
            100 * (i + 1),
            1,
        )
        for i in range(10)
    ]
    (s,) = summarize_mbm(runs)
    assert (s.set, s.planner) == ("box", "rrtconnect")
    assert s.problems == 10 and s.solved_pct == 90.0
    assert s.valid_pct == pytest.approx(800 / 9)  # of the 9 solved, problem 4 is invalid
    # solved only (problem 3 left out): [.01 .02 .03 .05 .06 .07 .08 .09 .10], n = 9
    assert s.plan.n == 9
    assert s.plan.median == pytest.approx(0.06)  # position 4
    assert s.plan.q25 == pytest.approx(0.03) and s.plan.q75 == pytest.approx(0.08)  # positions 2, 6
    assert s.plan.p95 == pytest.approx(0.096)  # position 7.6 -> 0.09 + 0.6 * 0.01
    assert s.simplify.n == 9 and s.simplify.median == pytest.approx(0.001) and s.simplify.iqr == 0
    # lengths [1 2 3 5 6 7 8 9 10], checks [100 200 300 500 ...]: 5.5 and 550 if problem 3 counted
    assert s.length.median == pytest.approx(6.0) and s.length.iqr == pytest.approx(5.0)
    assert s.checks.median == pytest.approx(600.0) and s.checks.n == 9
    assert "| box | rrtconnect | 10 | 90.0 | 88.9 | 60 | 96 |" in mbm_table_md([s])


def test_csv_columns_and_round_trip(tmp_path):
    runs = tiny_runs()
    p = write_runs_csv(tmp_path / "runs.csv", runs)
    header = p.read_text().splitlines()[0].split(",")
    assert header == list(PLANNER_COLUMNS)
    for col in (
        "planner",
        "run",
        "query",
        "construct_s",
        "query_s",
        "solved",
        "states_before",
        "states_after",
        "length_rad",
        "collision_checks",
    ):
        assert col in header
    back = read_runs_csv(p, QueryRun)
    assert len(back) == len(runs)
    for a, b in zip(runs, back, strict=True):
        for f in PLANNER_COLUMNS:
            va, vb = getattr(a, f), getattr(b, f)
            assert (isinstance(va, float) and math.isnan(va) and math.isnan(vb)) or va == vb
    m = [MbmRun("table_pick_ur5", "0001", "rrtconnect", True, True, 0.05, 0.01, 3.2, 9, 4, 800, 3)]
    pm = write_runs_csv(tmp_path / "mbm.csv", m)
    assert pm.read_text().splitlines()[0].split(",")[:8] == [
        "set",
        "problem",
        "planner",
        "solved",
        "valid",
        "plan_s",
        "simplify_s",
        "length",
    ]
    assert list(MBM_COLUMNS[:8]) == pm.read_text().splitlines()[0].split(",")[:8]
    assert read_runs_csv(pm, MbmRun) == m


def test_ompl_log_parses_with_ompl_benchmark_statistics(tmp_path, capsys):
    stats = pytest.importorskip("ompl._benchmark_statistics")
    runs = tiny_runs()
    log = write_ompl_log(
        tmp_path / "planners.log",
        planners_experiment(
            runs,
            "ur5_table",
            5.0,
            42,
            12.5,
            {"time_limit": 5.0, "simplify": True},
            setup="workcell ur5_table\nK=3",
            properties={"queries": ("INTEGER", 3)},
        ),
    )
    mruns = [
        MbmRun("box_ur5", f"{i:04d}", p, i != 1, i != 1, 0.02 * (i + 1), 0.003, 1.0 + i, 7, 3, 400, 9)
        for i in range(3)
        for p in ("rrtconnect", "prm")
    ]
    log2 = write_ompl_log(tmp_path / "box.log", mbm_experiment(mruns, "box_ur5", 2.0, 1, 3.0, {"t": 2}))
    db = tmp_path / "bench.db"
    # what ompl_benchmark_statistics.py does: parse every log, then compute Planner Arena's views
    stats.readBenchmarkLog(str(db), [str(log), str(log2)], False)
    stats.computeViews(str(db), False)
    con = sqlite3.connect(db)
    exps = con.execute(
        "SELECT name, timelimit, runcount, seed, queries FROM experiments ORDER BY id"
    ).fetchall()
    assert exps[0] == ("ur5_table", 5.0, 7, "42", 3) and exps[1][:3] == ("box_ur5", 2.0, 3)
    rows = con.execute(
        "SELECT p.name, r.time, r.solved, r.construction_time, r.solution_segments, r.query, r.graph_states "
        "FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE r.experimentid = 1 ORDER BY r.id"
    ).fetchall()
    assert len(rows) == len(runs)
    for r, (name, t, solved, ct, seg, query, gs) in zip(runs, rows, strict=True):
        assert name == {"prm": "geometric_PRM", "rrt": "geometric_RRT"}[r.planner]
        assert t == pytest.approx(r.query_s) and ct == pytest.approx(r.construct_s)
        assert solved == int(r.solved) and query == r.query
        assert seg == (r.states_before - 1 if r.solved else None)
        assert gs == (r.milestones if r.milestones >= 0 else None)
    best = con.execute("SELECT COUNT(*) FROM bestPlannerConfigs").fetchone()[0]
    assert best == 3  # Planner Arena's view: one best configuration per planner name
    assert con.execute("SELECT COUNT(*) FROM plannerConfigs").fetchone()[0] == 4  # PRM twice (settings)
    names = {n for (n,) in con.execute("SELECT name FROM plannerConfigs")}
    assert names == {"geometric_PRM", "geometric_RRT", "geometric_RRTConnect"}
    t = con.execute("SELECT time FROM runs WHERE experimentid = 2 AND solved = 0").fetchall()
    assert [x for (x,) in t] == [pytest.approx(0.04)] * 2


def test_task_seed_is_stable_and_distinct():
    s = [task_seed(3, i) for i in range(50)]
    assert len(set(s)) == 50 and all(0 < x < 2**31 for x in s)
    assert s == [task_seed(3, i) for i in range(50)]
    assert task_seed(3, 0) != task_seed(4, 0)


def _square(x):
    return x * x + int(np.random.default_rng(task_seed(0, x)).integers(1000))


def test_map_tasks_same_results_for_any_job_count():
    tasks = list(range(7))
    expected = [x * x + int(np.random.default_rng(task_seed(0, x)).integers(1000)) for x in tasks]
    assert map_tasks(_square, tasks, jobs=1, progress=False) == expected
    assert map_tasks(_square, tasks, jobs=2, progress=False) == expected  # in task order, not finish order


def test_boxplots_write_png(tmp_path):
    from pickplace.bench.plots import mbm_boxplots, planners_boxplots

    p = planners_boxplots(tmp_path / "boxplots.png", tiny_runs())
    one = [MbmRun("box", "0001", "rrt", True, True, 0.1, 0.0, 1.0, 3, 2, 10, 1)]
    m = mbm_boxplots(tmp_path / "m.png", one)
    for f in (p, m):
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f.stat().st_size > 5000
