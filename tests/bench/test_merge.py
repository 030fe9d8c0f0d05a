"""bench merge: two halves of a MotionBenchMaker run merge into the whole; what must not mix is refused."""

from __future__ import annotations

import json
import shutil

import pytest

from conftest import shared_data
from pickplace.cli import main
from pickplace.errors import InputError

DETERMINISTIC = ("set", "problem", "planner", "seed", "solved", "valid", "states_before", "collision_checks")


def _set(root, problems):
    src = shared_data("mbm", "problems", "panda", "table_pick_panda")
    d = root / "table_pick_panda"
    d.mkdir(parents=True)
    for k in problems:
        for kind in ("scene", "request"):
            shutil.copy(src / f"{kind}{k:04d}.yaml", d / f"{kind}{k:04d}.yaml")
    return d


def _bench(tmp_path, name, problems, *extra):
    out = tmp_path / f"out_{name}"
    argv = ["bench", "mbm", "--robot-dir", str(shared_data("mbm", "robots")), "--problems"]
    argv += [str(_set(tmp_path / name, problems)), "--time", "30", "--no-simplify", "--seed", "3"]
    assert main([*argv, *extra, "--save-paths", "--out", str(out), "--no-progress"]) == 0
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    t = tmp_path_factory.mktemp("merge")
    return t, _bench(t, "a", [1, 2]), _bench(t, "b", [3, 4]), _bench(t, "whole", [1, 2, 3, 4])


def _rows(folder):
    from pickplace.bench.merge import read_bench_output

    return sorted(tuple(getattr(r, c) for c in DETERMINISTIC) for r in read_bench_output(folder).runs)


def test_merge_of_two_halves_equals_the_whole(runs, capsys):
    t, a, b, whole = runs
    out = t / "merged"
    assert main(["bench", "merge", str(a), str(b), "--out", str(out)]) == 0
    assert "4 rows from 2 folders" in capsys.readouterr().out
    assert _rows(out) == _rows(whole)
    assert len(_rows(out)) == 4 and all(r[4] for r in _rows(out))
    merged = json.loads((out / "summary.json").read_text())["summaries"]
    full = json.loads((whole / "summary.json").read_text())["summaries"]
    assert [(s["problems"], s["solved_pct"], s["valid_pct"]) for s in merged] == [
        (s["problems"], s["solved_pct"], s["valid_pct"]) for s in full
    ]
    assert sorted(p.name for p in (out / "paths" / "table_pick_panda").iterdir()) == sorted(
        p.name for p in (whole / "paths" / "table_pick_panda").iterdir()
    )
    log = (out / "ompl" / "table_pick_panda.log").read_text()
    assert log.count("rrtconnect") >= 1 and (out / "boxplots.png").stat().st_size > 1000


def test_merge_refuses_what_must_not_mix(runs, tmp_path, capsys):
    from pickplace.bench.merge import merge_bench_outputs

    t, a, b, whole = runs
    with pytest.raises(InputError, match="also in"):  # the same task twice
        merge_bench_outputs([a, whole], tmp_path / "m1")
    other = tmp_path / "other"
    shutil.copytree(b, other)
    s = json.loads((other / "summary.json").read_text())
    s["options"]["time_s"] = 5.0
    s["provenance"]["versions"]["ompl"] = "0.0.1"
    (other / "summary.json").write_text(json.dumps(s))
    with pytest.raises(InputError, match="time_s"):
        merge_bench_outputs([a, other], tmp_path / "m2")
    out = merge_bench_outputs([a, other], tmp_path / "m3", force=True)
    diffs = json.loads((out / "merge_differences.json").read_text())["differences"]
    assert any("time_s" in d for d in diffs) and any("ompl" in d for d in diffs)
    assert main(["bench", "merge", str(a), str(b), "--out", str(a)]) == 2  # the output is an input
    assert "input" in capsys.readouterr().err
    (tmp_path / "notes").mkdir()
    with pytest.raises(InputError, match="not a benchmark output"):
        merge_bench_outputs([a, tmp_path / "notes"], tmp_path / "m4")


def test_resume_redoes_only_the_unfinished_problems(tmp_path, capsys, monkeypatch):
    """An interrupted run (2 of 4 problems in OUT.partial.csv) resumed: the 2 finished problems are not
    solved again, and the result equals an uninterrupted run on the deterministic columns and paths."""
    import pickplace.bench.mbm as mbm

    sets = _set(tmp_path / "s", [1, 2, 3, 4])
    out = tmp_path / "out"
    argv = ["bench", "mbm", "--robot-dir", str(shared_data("mbm", "robots")), "--problems", str(sets)]
    argv += ["--time", "30", "--no-simplify", "--seed", "3", "--save-paths", "--no-progress"]
    real = mbm._solve_problem
    calls: list[str] = []

    def interrupted(task):
        if len(calls) == 2:
            raise KeyboardInterrupt
        calls.append(task["problem"].problem)
        return real(task)

    monkeypatch.setattr(mbm, "_solve_problem", interrupted)
    assert main([*argv, "--out", str(out)]) == 130
    assert not out.exists() and len((tmp_path / "out.partial.csv").read_text().splitlines()) == 3
    calls.clear()
    monkeypatch.setattr(
        mbm, "_solve_problem", lambda task: calls.append(task["problem"].problem) or real(task)
    )
    assert main([*argv, "--resume", str(out)]) == 0
    assert sorted(calls) == ["0003", "0004"]
    whole = tmp_path / "whole"
    monkeypatch.setattr(mbm, "_solve_problem", real)
    assert main([*argv, "--out", str(whole)]) == 0
    assert _rows(out) == _rows(whole)
    assert sorted(p.name for p in (out / "paths" / "table_pick_panda").iterdir()) == sorted(
        p.name for p in (whole / "paths" / "table_pick_panda").iterdir()
    )
    assert not (tmp_path / "out.partial.csv").exists()
    # rows of another seed are not this run's
    (tmp_path / "again.partial.csv").write_text((tmp_path / "whole" / "runs.csv").read_text())
    capsys.readouterr()
    assert main([*argv[:-5], "--seed", "4", "--no-progress", "--resume", str(tmp_path / "again")]) == 2
    assert "seed" in capsys.readouterr().err
