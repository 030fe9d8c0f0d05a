"""bench planners --resume after an interruption, and bad tasks skipped and reported (planners and mbm)."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import shared_data
from pickplace.bench.records import QueryRun, read_runs_csv
from pickplace.cli import main

DETERMINISTIC = ("planner", "run", "query", "seed", "solved", "states_before", "collision_checks")
# RRT-Connect finishes far inside its 20 s limit, without simplification: deterministic for a seed
ARGV = ["bench", "planners", "--planners", "rrtconnect", "--runs", "4", "--queries", "1", "--time", "20"]
ARGV += ["--no-simplify", "--seed", "5", "--no-progress"]


def _rows(folder):
    return [tuple(getattr(r, c) for c in DETERMINISTIC) for r in read_runs_csv(folder / "runs.csv", QueryRun)]


def _interrupt_after(monkeypatch, k: int, calls: list[int]):
    import pickplace.bench.planners as planners

    real = planners._run_task

    def task(t):
        if len(calls) == k:
            raise KeyboardInterrupt
        calls.append(t["run"])
        return real(t)

    monkeypatch.setattr(planners, "_run_task", task)
    return real


def _count_calls(monkeypatch, real, calls: list[int]):
    import pickplace.bench.planners as planners

    monkeypatch.setattr(planners, "_run_task", lambda t: calls.append(t["run"]) or real(t))


def test_planners_resume_redoes_only_the_unfinished_tasks(tmp_path, monkeypatch, capsys):
    out, partial = tmp_path / "out", tmp_path / "out.partial.csv"
    calls: list[int] = []
    real = _interrupt_after(monkeypatch, 2, calls)
    assert main([*ARGV, "--out", str(out)]) == 130
    assert not out.exists() and (tmp_path / "out.partial.json").is_file()
    kept = partial.read_text().splitlines()
    assert len(kept) == 1 + 2 * 2  # header + runs 0 and 1, two queries each
    calls.clear()
    _count_calls(monkeypatch, real, calls)
    assert main([*ARGV, "--resume", str(out)]) == 0
    assert sorted(calls) == [2, 3]  # runs 0 and 1 were not planned again
    assert not partial.exists() and not (tmp_path / "out.partial.json").exists()
    # the kept rows are the interrupted run's rows, byte for byte
    assert (out / "runs.csv").read_text().splitlines()[: len(kept)] == kept
    monkeypatch.setattr("pickplace.bench.planners._run_task", real)
    assert main([*ARGV, "--out", str(tmp_path / "whole")]) == 0
    assert _rows(out) == _rows(tmp_path / "whole")
    assert len(_rows(out)) == 8 and all(r[4] for r in _rows(out))


def test_planners_resume_drops_a_cut_line_and_refuses_other_settings(tmp_path, monkeypatch, capsys):
    out, partial = tmp_path / "out", tmp_path / "out.partial.csv"
    calls: list[int] = []
    real = _interrupt_after(monkeypatch, 2, calls)
    assert main([*ARGV, "--out", str(out)]) == 130
    # a write cut by the interruption: run 1's last row lost its end (and its newline)
    text = partial.read_text()
    partial.write_text(text[: len(text) - 20])
    capsys.readouterr()
    assert main([*ARGV[:9], "10", *ARGV[10:], "--resume", str(out)]) == 2  # --time 10 instead of 20
    err = capsys.readouterr().err.strip()
    assert "--time" in err and "20.0" in err and "10.0" in err and "\n" not in err
    calls.clear()
    _count_calls(monkeypatch, real, calls)
    assert main([*ARGV, "--resume", str(out)]) == 0
    assert sorted(calls) == [1, 2, 3]  # run 1 was cut: done again
    assert [r[1] for r in _rows(out)] == [0, 0, 1, 1, 2, 2, 3, 3]
    assert main([*ARGV, "--resume", str(tmp_path / "never")]) == 2
    assert "nothing to resume" in capsys.readouterr().err


def test_a_task_that_raises_is_skipped_and_reported(tmp_path, monkeypatch, capsys):
    import pickplace.bench.planners as planners

    real = planners._tree_run

    def tree(task):
        if task["run"] == 1:
            raise RuntimeError("boom in the worker")
        return real(task)

    monkeypatch.setattr(planners, "_tree_run", tree)
    out = tmp_path / "out"
    assert main([*ARGV[:5], "3", *ARGV[6:], "--out", str(out)]) == 0
    runs = read_runs_csv(out / "runs.csv", QueryRun)
    assert [(r.run, r.message) for r in runs if r.run == 1] == [
        (1, "skipped: RuntimeError: boom in the worker")
    ] * 2
    assert all(r.solved for r in runs if r.run != 1)
    md = (out / "summary.md").read_text()
    assert "## Tasks skipped (1;" in md and "- rrtconnect run 1: RuntimeError: boom in the worker" in md
    assert "| rrtconnect | 2 | 4 |" in md  # the skipped run is left out of the table
    assert "warning: skipped rrtconnect run 1: RuntimeError: boom" in capsys.readouterr().err


def test_a_query_whose_start_is_in_collision_is_skipped(monkeypatch):
    import pickplace.bench.planners as planners
    from pickplace.bench.planners import PlannersBenchOptions, QueryPair, run_planners_bench

    real = planners.make_queries

    def queries(wc, n, seed, checker=None, home_query=True, **kw):
        out = real(wc, n, seed, checker, home_query, **kw)
        rng = np.random.default_rng(0)
        q = next(q for q in (wc.robot.random_q(rng) for _ in range(1000)) if wc.robot.in_collision(q))
        out[1] = QueryPair("bad", q, out[1].goal, False)
        return out

    monkeypatch.setattr(planners, "make_queries", queries)
    opt = PlannersBenchOptions(
        planners=("prm", "rrtconnect"), runs=1, queries=1, time_s=0.5, seed=2, home_query=False
    )
    res = run_planners_bench("ur5_table", opt, progress=False)
    assert [(r.planner, r.query, r.message) for r in res.runs if r.message.startswith("skipped")] == [
        ("prm", 1, "skipped: query bad: the start is in collision"),
        ("rrtconnect", 1, "skipped: query bad: the start is in collision"),
    ]
    assert [r.query for r in res.runs if not r.message.startswith("skipped")] == [0, 0]


def test_mbm_a_problem_whose_solve_raises_is_skipped(monkeypatch):
    import pickplace.planning.planners as pl
    from pickplace.bench.mbm import MbmBenchOptions, run_mbm_bench

    real = pl.plan_joint_path
    calls = []

    def plan(*a, **kw):
        calls.append(1)
        if len(calls) == 2:
            raise ValueError("a scene the planner chokes on")
        return real(*a, **kw)

    monkeypatch.setattr(pl, "plan_joint_path", plan)
    sd = shared_data("mbm", "problems", "panda", "table_pick_panda")
    opt = MbmBenchOptions(time_s=10.0, seed=3, simplify=False, max_problems=3)
    res = run_mbm_bench([sd], shared_data("mbm", "robots"), opt, progress=False)
    assert [r.problem for r in res.runs] == ["0001", "0002", "0003"]
    assert res.runs[1].message == "skipped: ValueError: a scene the planner chokes on"
    assert res.runs[0].solved and res.runs[2].solved and not res.runs[1].solved
    assert not any(r.message.startswith("skipped") for r in (res.runs[0], res.runs[2]))


def _fails_on_odd(x):
    if x % 2:
        raise ValueError(f"odd {x}")
    return x


def _as_row(task, e):
    return f"skipped {task}: {e}"


def test_map_tasks_on_error_catches_per_task_in_process():
    from pickplace.bench.parallel import map_tasks

    assert map_tasks(_fails_on_odd, [0, 1, 2], on_error=_as_row) == [0, "skipped 1: odd 1", 2]
    with pytest.raises(ValueError, match="odd 1"):
        map_tasks(_fails_on_odd, [0, 1, 2])


def test_map_tasks_on_error_catches_in_the_dask_worker():
    pytest.importorskip(
        "distributed", reason="Dask distributed is not installed (pip install 'pickplace[dask]')"
    )
    from pickplace.bench.parallel import map_tasks

    out = map_tasks(_fails_on_odd, list(range(6)), jobs=2, executor="dask", on_error=_as_row)
    assert out == [0, "skipped 1: odd 1", 2, "skipped 3: odd 3", 4, "skipped 5: odd 5"]
