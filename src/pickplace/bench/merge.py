"""Merge benchmark output folders made on different machines or days into one.

A sweep split over machines (or run on different days, or with different seeds) gives several
``bench planners`` or ``bench mbm`` folders; :func:`merge_bench_outputs` joins their ``runs.csv`` rows
and writes one folder with the same files as a single run (runs.csv, summary.md/json, box plots, the
OMPL logs for Planner Arena, saved paths). It refuses to mix what must not be mixed: another benchmark
kind, other settings (planners, time limit, ranges, resolution, simplification, query counts, workcell)
or other package versions — unless ``force`` — and always refuses a task that two folders both hold.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pickplace.errors import InputError

__all__ = ["BenchOutput", "read_bench_output", "merge_bench_outputs", "MERGE_FREE_OPTIONS"]

MERGE_FREE_OPTIONS = frozenset(
    {"seed", "jobs", "max_problems", "save_paths", "runs", "pairs", "executor", "address"}
)
"""Options in which merged runs may differ: they choose which tasks ran and where, not how."""


class BenchOutput:
    """One benchmark output folder, read back: its kind, ``summary.json`` and ``runs.csv`` rows."""

    def __init__(self, folder: Path, kind: str, summary: dict[str, Any], runs: list) -> None:
        self.folder, self.kind, self.summary, self.runs = folder, kind, summary, runs

    @property
    def options(self) -> dict[str, Any]:
        """The options the run was made with (``summary.json``)."""
        return dict(self.summary.get("options") or {})

    @property
    def versions(self) -> dict[str, str]:
        """Package versions recorded in the run's provenance."""
        return dict((self.summary.get("provenance") or {}).get("versions") or {})


def read_bench_output(folder: str | Path) -> BenchOutput:
    """Read a ``bench planners`` or ``bench mbm`` output folder.

    Raises
    ------
    InputError
        When the folder lacks ``runs.csv`` or ``summary.json``, or they cannot be read.
    """
    from pickplace.bench.records import MbmRun, QueryRun, read_runs_csv

    folder = Path(folder)
    runs_csv, summary_json = folder / "runs.csv", folder / "summary.json"
    if not runs_csv.is_file() or not summary_json.is_file():
        raise InputError(f"{folder}: not a benchmark output folder (needs runs.csv and summary.json)")
    try:
        summary = json.loads(summary_json.read_text(encoding="utf-8"))
        header = runs_csv.read_text(encoding="utf-8").split("\n", 1)[0].split(",")
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{summary_json}: cannot read ({type(e).__name__})") from None
    if header[:1] == ["point"]:
        raise InputError(
            f"{folder}: a bench sweep's folder; use its point folders ({folder}/<point>/) instead"
        )
    kind = "mbm" if header[:1] == ["set"] else "planners"
    return BenchOutput(folder, kind, summary, read_runs_csv(runs_csv, MbmRun if kind == "mbm" else QueryRun))


def _task_key(kind: str, r: Any) -> tuple:
    if kind == "mbm":
        return (r.set, r.problem, r.planner, r.seed)
    return (r.planner, r.run, r.query, r.seed)


def _check_compatible(outs: Sequence[BenchOutput], force: bool) -> list[str]:
    """Refuse mixing kinds and duplicate tasks; refuse other settings/versions unless ``force``.

    Returns the differences that ``force`` let through (for the record).
    """
    first = outs[0]
    kinds = {o.kind for o in outs}
    if len(kinds) > 1:
        raise InputError(f"{first.folder}: cannot merge a bench planners and a bench mbm output")
    seen: dict[tuple, Path] = {}
    for o in outs:
        for r in o.runs:
            k = _task_key(o.kind, r)
            if k in seen and seen[k] != o.folder:
                raise InputError(
                    f"{o.folder}: task {k} is also in {seen[k]} (the same run merged twice?); merge each "
                    "task once"
                )
            seen[k] = o.folder
    diffs = []
    for o in outs[1:]:
        a = {k: v for k, v in first.options.items() if k not in MERGE_FREE_OPTIONS}
        b = {k: v for k, v in o.options.items() if k not in MERGE_FREE_OPTIONS}
        for k in sorted(set(a) | set(b)):
            if a.get(k) != b.get(k):
                diffs.append(f"{o.folder}: option {k} = {b.get(k)!r}, but {a.get(k)!r} in {first.folder}")
        for k in sorted(set(first.versions) | set(o.versions)):
            if first.versions.get(k) != o.versions.get(k):
                diffs.append(
                    f"{o.folder}: {k} {o.versions.get(k)}, but {first.versions.get(k)} in {first.folder}"
                )
        if first.kind == "planners" and first.summary.get("workcell_hash") != o.summary.get("workcell_hash"):
            diffs.append(f"{o.folder}: made on another workcell (hash {o.summary.get('workcell_hash')})")
    if diffs and not force:
        raise InputError(
            f"{diffs[0]} — these runs are not comparable; merge them with `force` if you mean it"
        )
    return diffs


def _mbm_result(outs: Sequence[BenchOutput]) -> Any:
    from pickplace.bench.mbm import MbmBenchOptions, MbmBenchResult

    opts = {k: v for k, v in outs[0].options.items() if k in MbmBenchOptions.__dataclass_fields__}
    opts["planners"] = tuple(opts.get("planners", ("rrtconnect",)))
    runs = [r for o in outs for r in o.runs]
    paths: dict[tuple[str, str, str], tuple[list[str], list[list[float]]]] = {}
    for o in outs:
        for p in sorted((o.folder / "paths").glob("*/*.json")):
            d = json.loads(p.read_text(encoding="utf-8"))
            paths[(d["set"], d["problem"], d["planner"])] = (d["joint_names"], d["waypoints"])
    return MbmBenchResult(
        runs,
        MbmBenchOptions(**opts),
        len({(r.set, r.problem) for r in runs}),
        float(sum(o.summary.get("total_s", 0.0) for o in outs)),
        paths,
    )


def _planners_result(outs: Sequence[BenchOutput]) -> Any:
    import numpy as np

    from pickplace.bench.planners import PlannersBenchOptions, PlannersBenchResult, QueryPair

    opts = {k: v for k, v in outs[0].options.items() if k in PlannersBenchOptions.__dataclass_fields__}
    opts["planners"] = tuple(opts.get("planners", ()))
    queries, labels = [], set()
    for o in outs:
        q = o.folder / "queries.json"
        if q.is_file():
            for d in json.loads(q.read_text(encoding="utf-8")).get("queries", []):
                key = (d["label"], tuple(d["start"]), tuple(d["goal"]))
                if key not in labels:
                    labels.add(key)
                    queries.append(
                        QueryPair(
                            d["label"], np.array(d["start"]), np.array(d["goal"]), bool(d["direct_free"])
                        )
                    )
    s = outs[0].summary
    return PlannersBenchResult(
        [r for o in outs for r in o.runs],
        queries,
        PlannersBenchOptions(**opts),
        str(s.get("workcell", "")),
        str(s.get("workcell_hash", "")),
        float(sum(o.summary.get("total_s", 0.0) for o in outs)),
        dict(s.get("query_pairs") or {}),
    )


def merge_bench_outputs(folders: Sequence[str | Path], out: str | Path, force: bool = False) -> Path:
    """Merge benchmark output folders into ``out`` (written like one run's folder).

    Parameters
    ----------
    folders : sequence of path
        Two or more ``bench planners`` (or two or more ``bench mbm``) output folders.
    out : path
        The merged folder: never one of the inputs or inside one; replaced only if pickplace wrote it.
    force : bool
        Merge runs made with other settings or package versions (the differences are recorded in
        ``merge_differences.json`` in ``out``; the summary takes the first folder's settings).

    Returns
    -------
    Path
        ``out``.

    Raises
    ------
    InputError
        Fewer than two folders, a folder that is not a benchmark output, mixed kinds, a task in two
        folders, or (without ``force``) other settings or versions.
    """
    from pickplace.bench.output import write_mbm_output, write_planners_output
    from pickplace.io import check_output_path

    if len(folders) < 2:
        raise InputError("bench merge: give at least two output folders")
    check_output_path(out, list(folders), folder=True)
    outs = [read_bench_output(f) for f in folders]
    diffs = _check_compatible(outs, force)
    inputs = {f"merged_{i}": str(o.folder) for i, o in enumerate(outs)}
    if outs[0].kind == "mbm":
        path = write_mbm_output(out, _mbm_result(outs), inputs)
    else:
        path = write_planners_output(out, _planners_result(outs), inputs)
    if diffs:  # recorded beside the summary (the folder is complete: an extra file, written atomically)
        from pickplace.io import atomic_write_json

        atomic_write_json(Path(path) / "merge_differences.json", {"forced": True, "differences": diffs})
    return Path(path)
