"""bench sweep: a tiny grid gives the expected points and the rows of the individual runs; spec errors are
one line (exit 2); an interrupted sweep resumes without redoing finished points or tasks."""

from __future__ import annotations

import csv

import pytest

from pickplace.bench.records import QueryRun, read_runs_csv
from pickplace.cli import main
from pickplace.errors import InputError

DETERMINISTIC = ("planner", "run", "query", "seed", "solved", "states_before", "collision_checks")
# RRT-Connect finishes far inside both time limits without simplification: deterministic for a seed
SPEC = """\
bench: planners
workcell: ur5_table
planners: [rrtconnect]
time_s: {start: 10, stop: 20, num: 2}
seed: 5
runs: 2
queries: 1
simplify: false
home_query: false
"""


def _spec(tmp_path, text=SPEC, name="sweep.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def _key(rows):
    return [tuple(getattr(r, c) for c in DETERMINISTIC) for r in rows]


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    t = tmp_path_factory.mktemp("sweep")
    assert main(["bench", "sweep", str(_spec(t)), "--out", str(t / "out"), "--no-progress"]) == 0
    return t, t / "out"


def test_sweep_runs_the_grid_and_merges_it(swept):
    t, out = swept
    assert sorted(p.name for p in out.iterdir() if p.is_dir()) == ["time_s-10", "time_s-20"]
    assert not (t / "out.partial").exists()
    with open(out / "runs.csv", newline="") as f:
        merged = list(csv.DictReader(f))
    assert list(merged[0])[:2] == ["point", "time_s"]
    for point, limit in (("time_s-10", "10.0"), ("time_s-20", "20.0")):
        mine = [r for r in merged if r["point"] == point]
        assert {r["time_s"] for r in mine} == {limit}
        # the merged rows are the point's own rows, value for value
        own = (out / point / "runs.csv").read_text().splitlines()[1:]
        assert [",".join(list(r.values())[2:]) for r in mine] == own
    md = (out / "summary.md").read_text()
    assert "| point | time_s | planner |" in md and "| time_s-10 | 10 | rrtconnect | 2 | 4 |" in md
    # the points are ordinary bench folders (bench merge takes them); the sweep's own folder is not one
    from pickplace.bench.merge import read_bench_output

    assert read_bench_output(out / "time_s-10").kind == "planners"
    with pytest.raises(InputError, match="sweep"):
        read_bench_output(out)


def test_sweep_points_equal_the_individual_runs(swept, tmp_path):
    _, out = swept
    # home_query is off in the spec and the CLI has no flag for it: the library runs the reference
    from pickplace.bench.planners import PlannersBenchOptions, run_planners_bench

    for limit in (10.0, 20.0):
        opt = PlannersBenchOptions(
            planners=("rrtconnect",),
            runs=2,
            queries=1,
            time_s=limit,
            seed=5,
            simplify=False,
            home_query=False,
        )
        alone = run_planners_bench("ur5_table", opt, progress=False)
        point = read_runs_csv(out / f"time_s-{limit:g}" / "runs.csv", QueryRun)
        assert _key(point) == _key(alone.runs)
        assert len(point) == 4 and all(r.solved for r in point)


def test_sweep_spec_expansion(tmp_path):
    from pickplace.bench.sweep import load_sweep_spec

    spec = load_sweep_spec(
        _spec(
            tmp_path,
            "bench: planners\nplanners: prm,rrt\ntime_s: {start: 0.5, stop: 2, step: 0.5}\nseed: [1, 2]\n"
            "runs: {start: 1, stop: 3, num: 2}\nconstruct: first\n",
        ),
        jobs=2,
    )
    assert spec.axes == {"time_s": [0.5, 1.0, 1.5, 2.0], "seed": [1, 2], "runs": [1, 3]}
    assert len(spec.points) == 16 and spec.points[0].name == "time_s-0.5__seed-1__runs-1"
    p = spec.points[-1]
    assert p.params == {"time_s": 2.0, "seed": 2, "runs": 3}
    assert (p.options.time_s, p.options.seed, p.options.runs, p.options.jobs) == (2.0, 2, 3, 2)
    assert p.options.planners == ("prm", "rrt") and p.options.construct == "first"
    from pickplace.bench.sweep import _column

    assert _column("seed", ("planner", "seed")) == "sweep_seed" and _column("time_s", ("seed",)) == "time_s"


@pytest.mark.parametrize(
    "text, expected",
    [
        ("bench: planners\nseeds: [1, 2]\n", "unknown key 'seeds' (did you mean 'seed'?)"),
        ("bench: planner\n", "key 'bench' must be one of planners, mbm"),
        ("bench: planners\ntime_s: fast\n", "key 'time_s' must be a number"),
        ("bench: planners\ntime_s: {start: 2, stop: 1, num: 2}\n", "range stop 1 is below its start 2"),
        (
            "bench: planners\ntime_s: {start: 1, stop: 2, nmu: 2}\n",
            "unknown key 'nmu' in the range of 'time_s'",
        ),
        ("bench: planners\ntime_s: {start: 1, stop: 2}\n", "a range is {start, stop, num} or"),
        ("bench: planners\nruns: {start: 1, stop: 2, num: 3}\n", "key 'runs' takes integers"),
        ("bench: planners\ntime_s: []\n", "an empty list sweeps nothing"),
        ("bench: planners\ntime_s: [1, 1]\n", "repeats a value"),
        ("bench: planners\njobs: [1, 2]\n", "key 'jobs' cannot be swept"),
        ("bench: planners\nplanners: [rrt, nosuch]\n", "unknown planner 'nosuch'"),
        ("bench: planners\ntime_s: [0, 1]\n", "point time_s-0: 'time_s': must be positive"),
        ("bench: mbm\nrobot_dir: r\n", "key 'sets' is missing"),
        ("bench: mbm\nsets: [a]\nrobot_dir: r\nworkcell: ur5_table\n", "unknown key 'workcell'"),
        ("- bench\n", "a sweep file is a mapping"),
    ],
)
def test_sweep_spec_errors_are_one_line(tmp_path, capsys, text, expected):
    spec = _spec(tmp_path, text)
    assert main(["bench", "sweep", str(spec), "--out", str(tmp_path / "o"), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"pickplace: error: {spec}: ") and expected in err and "\n" not in err
    assert not (tmp_path / "o").exists() and not (tmp_path / "o.partial").exists()


def test_sweep_without_an_output_folder_is_refused(tmp_path):
    from pickplace.bench.sweep import load_sweep_spec, run_sweep

    with pytest.raises(InputError, match="give the output folder"):
        run_sweep(load_sweep_spec(_spec(tmp_path)))


def test_sweep_resume_redoes_only_unfinished_points_and_tasks(swept, tmp_path, monkeypatch, capsys):
    import pickplace.bench.planners as planners

    spec, out = _spec(tmp_path), tmp_path / "out"
    argv = ["bench", "sweep", str(spec), "--out", str(out), "--no-progress"]
    real = planners._run_task
    calls: list[tuple[float, int]] = []

    def interrupted(t):
        if len(calls) == 3:  # point 1 done, point 2 has run 0
            raise KeyboardInterrupt
        calls.append((t["options"].time_s, t["run"]))
        return real(t)

    monkeypatch.setattr(planners, "_run_task", interrupted)
    assert main(argv) == 130
    staging = tmp_path / "out.partial"
    assert not out.exists() and (staging / "time_s-10" / "summary.json").is_file()
    assert len((staging / "time_s-20.partial.csv").read_text().splitlines()) == 1 + 2
    capsys.readouterr()
    assert main(argv) == 2  # a fresh sweep does not throw the interrupted one away
    assert "--resume" in capsys.readouterr().err
    other = _spec(tmp_path, SPEC.replace("runs: 2", "runs: 3"), "other.yaml")
    assert main(["bench", "sweep", str(other), "--out", str(out), "--resume", "--no-progress"]) == 2
    assert "'runs' = 2, this spec gives 3" in capsys.readouterr().err
    calls.clear()
    monkeypatch.setattr(
        planners, "_run_task", lambda t: calls.append((t["options"].time_s, t["run"])) or real(t)
    )
    assert main([*argv, "--resume"]) == 0
    assert calls == [(20.0, 1)]  # only the task the interruption left
    assert "2 points (1 run, 1 kept from the interrupted sweep)" in capsys.readouterr().out
    assert not staging.exists()
    _, whole = swept
    for point in ("time_s-10", "time_s-20"):
        assert _key(read_runs_csv(out / point / "runs.csv", QueryRun)) == _key(
            read_runs_csv(whole / point / "runs.csv", QueryRun)
        )
    assert main([*argv, "--resume"]) == 2  # nothing left to resume


def test_sweep_workcell_axis_names_points_by_the_workcell(tmp_path):
    from pickplace.bench.sweep import load_sweep_spec

    (tmp_path / "cells").mkdir()
    (tmp_path / "cells" / "mine.yaml").write_text("not read before the run\n")
    spec = load_sweep_spec(
        _spec(tmp_path, "bench: planners\nworkcell: [ur5_table, cells/mine.yaml]\nconstruct: [time, first]\n")
    )
    assert [p.name for p in spec.points] == [
        "workcell-ur5_table__construct-time",
        "workcell-ur5_table__construct-first",
        "workcell-mine__construct-time",
        "workcell-mine__construct-first",
    ]
    # a file beside the sweep file is taken from there; a shipped name stays a name
    assert [p.workcell for p in spec.points[::2]] == ["ur5_table", str(tmp_path / "cells" / "mine.yaml")]
