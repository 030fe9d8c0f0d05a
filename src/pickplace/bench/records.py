"""Run records of the planner benchmarks and their CSV form (``runs.csv``).

One row per answered query. Booleans are written as ``1``/``0``, missing numbers (no path) as an
empty cell, so spreadsheets, pandas and :func:`read_runs_csv` read the file back unchanged.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

from pickplace.errors import InputError
from pickplace.io import atomic_write_text

__all__ = [
    "QueryRun",
    "MbmRun",
    "PLANNER_COLUMNS",
    "MBM_COLUMNS",
    "runs_to_csv",
    "write_runs_csv",
    "read_runs_csv",
    "parse_run_row",
    "SKIPPED",
    "is_skipped",
]

SKIPPED = "skipped: "
"""Message prefix of the rows of a task or problem that could not be run (a query whose start is in
collision, a problem file that cannot be read, a task that raised): summaries leave them out and list
them, and the run goes on."""


def is_skipped(run: Any) -> bool:
    """True for a row of a skipped task (its ``message`` starts with :data:`SKIPPED`)."""
    return run.message.startswith(SKIPPED)


@dataclass(frozen=True)
class QueryRun:
    """One query of one run of ``bench planners``.

    Query 0 of a run is the construction query: PRM-family planners build their roadmap (for a fixed
    time, or until it answers query 0) and then answer it on that roadmap; tree planners (RRT family)
    solve it from scratch, so their ``construct_s`` is that solve. Queries 1..K are answered on the
    reused roadmap (PRM) or from scratch again (RRT).

    Attributes
    ----------
    construct_s : float
        Time of this run's construction phase (the same value on every row of the run).
    query_s : float
        Time to answer this query (PRM: graph search on the roadmap incl. connecting start and goal;
        RRT: the whole solve), without simplification.
    states_before, states_after : int
        Configurations on the path before and after simplification (-1 without a path).
    length_rad : float
        Joint-space length of the returned (simplified) path, radians (NaN without a path).
    collision_checks : int
        State validity checks spent on this query (-1 when the planner does not report them).
    construct_checks : int
        Checks spent on construction (-1 when not reported).
    milestones : int
        Roadmap vertices after construction (PRM family; -1 otherwise).
    valid : bool
        The returned path passed the benchmark's own dense re-check (exact meshes, small steps).
    """

    planner: str
    run: int
    query: int
    seed: int
    construct_s: float
    query_s: float
    simplify_s: float
    solved: bool
    valid: bool
    states_before: int
    states_after: int
    length_rad: float
    collision_checks: int
    construct_checks: int
    milestones: int
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The run as a dict keyed by :data:`PLANNER_COLUMNS` (one ``runs.csv`` row)."""
        return asdict(self)


@dataclass(frozen=True)
class MbmRun:
    """One MotionBenchMaker problem solved by one planner (``length`` in radians)."""

    set: str
    problem: str
    planner: str
    solved: bool
    valid: bool
    plan_s: float
    simplify_s: float
    length: float
    states_before: int
    states_after: int
    collision_checks: int
    seed: int
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The run as a dict keyed by :data:`MBM_COLUMNS` (one ``runs.csv`` row)."""
        return asdict(self)


PLANNER_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(QueryRun))
MBM_COLUMNS: tuple[str, ...] = tuple(f.name for f in fields(MbmRun))
_TYPES: dict[type, dict[str, str]] = {
    cls: {f.name: str(f.type) for f in fields(cls)} for cls in (QueryRun, MbmRun)
}


def _cell(v: Any) -> str:
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return "" if not math.isfinite(v) else repr(v)
    return str(v)


def runs_to_csv(
    runs: list[QueryRun] | list[MbmRun], cls: type | None = None, columns: dict[str, Any] | None = None
) -> str:
    """CSV text of run records (header = the dataclass field names, in order).

    ``columns``: constant columns put before the record's on every row (``bench sweep``: the grid
    point and its swept values).
    """
    cls = cls or (type(runs[0]) if runs else QueryRun)
    cols = [f.name for f in fields(cls)]
    extra = dict(columns or {})
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([*extra, *cols])
    for r in runs:
        d = asdict(r)
        w.writerow([*map(_cell, extra.values()), *(_cell(d[c]) for c in cols)])
    return buf.getvalue()


def write_runs_csv(path: str | Path, runs: list[QueryRun] | list[MbmRun], cls: type | None = None) -> Path:
    """Write ``runs.csv`` atomically."""
    return atomic_write_text(path, runs_to_csv(runs, cls))


def read_runs_csv(path: str | Path, cls: type = QueryRun) -> list:
    """Read a ``runs.csv`` back into records of ``cls`` (:class:`QueryRun` or :class:`MbmRun`)."""
    path = Path(path)
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e}") from None
    out = []
    for i, row in enumerate(rows):
        try:
            out.append(parse_run_row(row, cls))
        except ValueError as e:
            raise InputError(f"{path}: row {i + 2}: bad or missing column ({e})") from None
    return out


def parse_run_row(row: dict[str, Any], cls: type = QueryRun) -> Any:
    """One ``runs.csv`` row (a ``csv.DictReader`` dict) as a record of ``cls``.

    Raises
    ------
    ValueError
        A column is missing or does not hold a value of its type.
    """
    kw: dict[str, Any] = {}
    for name, t in _TYPES[cls].items():
        v = row.get(name)
        if v is None:
            raise ValueError(f"no column {name}")
        if t == "bool":
            if v not in ("0", "1"):
                raise ValueError(f"{name} = {v!r} is not 0 or 1")
            kw[name] = v == "1"
        elif t == "int":
            kw[name] = int(v)
        elif t == "float":
            kw[name] = float(v) if v != "" else math.nan
        else:
            kw[name] = v
    return cls(**kw)
