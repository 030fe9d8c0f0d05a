"""OMPL benchmark log files, in the text format that OMPL's ``ompl_benchmark_statistics.py`` reads.

``ompl_benchmark_statistics.py LOG... -d benchmark.db`` turns these logs into the SQLite database that
Planner Arena (plannerarena.org) plots. The grammar (OMPL's "benchmark logfile format"): a preamble
(version, experiment name, experiment properties, host, date, setup and CPU info as ``<<<| ... |>>>``
blocks, seed, time and memory limits, runs per planner, total time, enum types, planner count), then
per planner its name, ``N common properties`` (``name = value`` lines), ``N properties for each run``
(``name TYPE`` lines, TYPE one of BOOLEAN, INTEGER, REAL), ``N runs`` (one line per run, every value
followed by ``"; "``) and a closing ``.`` line. A log holds one experiment; ``bench`` writes one per
workcell (``bench planners``) or per problem set (``bench mbm``).
"""

from __future__ import annotations

import math
import platform
from collections.abc import Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from pickplace.bench.records import MbmRun, QueryRun
from pickplace.io import atomic_write_text

__all__ = [
    "LogPlanner",
    "LogExperiment",
    "format_ompl_log",
    "write_ompl_log",
    "planners_experiment",
    "mbm_experiment",
    "ompl_planner_name",
]

_OMPL_NAMES = {
    "prm": "PRM",
    "prmstar": "PRMstar",
    "lazyprm": "LazyPRM",
    "lazyprmstar": "LazyPRMstar",
    "rrt": "RRT",
    "rrtconnect": "RRTConnect",
    "rrtstar": "RRTstar",
    "informedrrtstar": "InformedRRTstar",
    "sorrtstar": "SORRTstar",
    "aorrtc": "AORRTC",
    "bitstar": "BITstar",
    "kpiece1": "KPIECE1",
    "bkpiece1": "BKPIECE1",
    "lbkpiece1": "LBKPIECE1",
    "auto": "RRTConnect+LBKPIECE1",  # pickplace's InterleavedPlanner
    "est": "EST",
    "biest": "BiEST",
    "sbl": "SBL",
    "stride": "STRIDE",
    "fmt": "FMT",
    "bfmt": "BFMT",
    "trrt": "TRRT",
    "lbtrrt": "LBTRRT",
    "pdst": "PDST",
}
_TYPES = ("BOOLEAN", "INTEGER", "REAL")


def ompl_planner_name(name: str) -> str:
    """OMPL's name of a planner (``rrtconnect`` -> ``geometric_RRTConnect``), as Planner Arena shows it."""
    return "geometric_" + _OMPL_NAMES.get(name.lower(), name)


@dataclass(frozen=True)
class LogPlanner:
    """One planner's block: settings, typed run properties and one value row per run."""

    name: str
    settings: dict[str, Any]
    properties: tuple[tuple[str, str], ...]
    runs: tuple[tuple[Any, ...], ...]


@dataclass(frozen=True)
class LogExperiment:
    """One experiment: its preamble and the planner blocks."""

    name: str
    planners: tuple[LogPlanner, ...]
    time_limit_s: float
    run_count: int
    total_time_s: float
    seed: int
    setup: str = ""
    properties: dict[str, tuple[str, Any]] = field(default_factory=dict)
    memory_limit_mb: float = 0.0
    hostname: str = field(default_factory=platform.node)
    date: str = field(default_factory=lambda: datetime.now(UTC).strftime("%Y-%m-%d %H:%M:%S"))
    cpuinfo: str = field(default_factory=lambda: platform.processor() or platform.machine())
    library: str = "OMPL"
    version: str = ""


def _value(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if math.isnan(v) else "inf")
    return str(v)


def _one_line(text: str, what: str) -> str:
    s = str(text).strip()
    if "\n" in s or not s:
        raise ValueError(f"OMPL log: {what} must be one non-empty line, got {text!r}")
    return s


def _block(text: str) -> list[str]:
    lines = [ln for ln in str(text).splitlines() if not ln.startswith(("<<<|", "|>>>"))]
    return ["<<<|", *lines, "|>>>"]


def format_ompl_log(exp: LogExperiment) -> str:
    """The log text of one experiment (see the module docstring for the grammar)."""
    version = exp.version
    if not version:
        try:
            from importlib.metadata import version as _v

            version = _v("ompl")
        except Exception:  # the version line is cosmetic; Planner Arena only needs one
            version = "0.0.0"
    out = [f"{exp.library} version {version}", f"Experiment {_one_line(exp.name, 'experiment name')}"]
    out.append(f"{len(exp.properties)} experiment properties")
    for k, (t, v) in exp.properties.items():
        if t not in _TYPES:
            raise ValueError(f"OMPL log: experiment property {k}: type {t} not in {_TYPES}")
        out.append(f"{_one_line(k, 'property name').replace(' ', '_')} {t} = {_value(v)}")
    out.append(f"Running on {_one_line(exp.hostname or 'localhost', 'hostname').split()[0]}")
    out.append(f"Starting at {_one_line(exp.date, 'date')}")
    out += _block(exp.setup)
    out += _block(exp.cpuinfo)
    out.append(f"{int(exp.seed)} is the random seed")
    out.append(f"{float(exp.time_limit_s)!r} seconds per run")
    out.append(f"{float(exp.memory_limit_mb)!r} MB per run")
    out.append(f"{int(exp.run_count)} runs per planner")
    out.append(f"{float(exp.total_time_s)!r} seconds spent to collect the data")
    out.append("0 enum types")
    out.append(f"{len(exp.planners)} planners")
    for p in exp.planners:
        out.append(_one_line(p.name, "planner name"))
        out.append(f"{len(p.settings)} common properties")
        out += [f"{_one_line(k, 'setting name')} = {_value(v)}" for k, v in p.settings.items()]
        out.append(f"{len(p.properties)} properties for each run")
        for name, t in p.properties:
            if t not in _TYPES:
                raise ValueError(f"OMPL log: run property {name}: type {t} not in {_TYPES}")
            out.append(f"{_one_line(name, 'property name')} {t}")
        out.append(f"{len(p.runs)} runs")
        for row in p.runs:
            if len(row) != len(p.properties):
                raise ValueError(
                    f"OMPL log: planner {p.name}: a run has {len(row)} values for "
                    f"{len(p.properties)} properties"
                )
            out.append("".join(f"{_value(v)}; " for v in row))
        out.append(".")
    return "\n".join(out) + "\n"


def write_ompl_log(path: str | Path, exp: LogExperiment) -> Path:
    """Write one experiment's log atomically."""
    return atomic_write_text(path, format_ompl_log(exp))


_PLANNER_PROPS: tuple[tuple[str, str, str], ...] = (
    # (OMPL property name, type, QueryRun field)
    ("time", "REAL", "query_s"),
    ("solved", "BOOLEAN", "solved"),
    ("simplification time", "REAL", "simplify_s"),
    ("simplified solution length", "REAL", "length_rad"),
    ("solution segments", "INTEGER", "states_before"),
    ("simplified solution segments", "INTEGER", "states_after"),
    ("simplified correct solution strict", "BOOLEAN", "valid"),
    ("construction time", "REAL", "construct_s"),
    ("collision checks", "INTEGER", "collision_checks"),
    ("construction collision checks", "INTEGER", "construct_checks"),
    ("graph states", "INTEGER", "milestones"),
    ("run", "INTEGER", "run"),
    ("query", "INTEGER", "query"),
    ("seed", "INTEGER", "seed"),
)


def _seg(states: int) -> int | None:
    return states - 1 if states > 0 else None


def planners_experiment(
    runs: Sequence[QueryRun],
    name: str,
    time_limit_s: float,
    seed: int,
    total_time_s: float,
    settings: dict[str, Any],
    setup: str = "",
    properties: dict[str, tuple[str, Any]] | None = None,
) -> LogExperiment:
    """The OMPL log experiment of ``bench planners``: one OMPL "run" per answered query.

    ``time`` is the query time (PRM: on the roadmap; RRT: the whole solve); the construction time and
    the run/query indices are extra properties, so Planner Arena can plot both.
    """
    blocks = []
    planners = list(dict.fromkeys(r.planner for r in runs))
    for p in planners:
        rows = []
        for r in (r for r in runs if r.planner == p):
            d = r.to_dict()
            row: list[Any] = []
            for _, _, f in _PLANNER_PROPS:
                v = d[f]
                if f in ("states_before", "states_after"):
                    v = _seg(v)
                elif f in ("collision_checks", "construct_checks", "milestones") and v < 0:
                    v = None
                elif f in ("simplify_s", "length_rad", "valid") and not r.solved:
                    v = None
                row.append(v)
            rows.append(tuple(row))
        blocks.append(
            LogPlanner(
                ompl_planner_name(p),
                {"name": p, **settings},
                tuple((n, t) for n, t, _ in _PLANNER_PROPS),
                tuple(rows),
            )
        )
    counts = [len(b.runs) for b in blocks]
    return LogExperiment(
        name,
        tuple(blocks),
        time_limit_s,
        max(counts) if counts else 0,
        total_time_s,
        seed,
        setup,
        dict(properties or {}),
    )


_MBM_PROPS: tuple[tuple[str, str, str], ...] = (
    ("time", "REAL", "plan_s"),
    ("solved", "BOOLEAN", "solved"),
    ("simplification time", "REAL", "simplify_s"),
    ("simplified solution length", "REAL", "length"),
    ("solution segments", "INTEGER", "states_before"),
    ("simplified solution segments", "INTEGER", "states_after"),
    ("simplified correct solution strict", "BOOLEAN", "valid"),
    ("collision checks", "INTEGER", "collision_checks"),
    ("problem", "INTEGER", "problem"),
    ("seed", "INTEGER", "seed"),
)


def mbm_experiment(
    runs: Sequence[MbmRun],
    set_name: str,
    time_limit_s: float,
    seed: int,
    total_time_s: float,
    settings: dict[str, Any],
    setup: str = "",
) -> LogExperiment:
    """The OMPL log experiment of one MotionBenchMaker set: one OMPL "run" per problem."""
    rs = [r for r in runs if r.set == set_name]
    blocks = []
    for p in dict.fromkeys(r.planner for r in rs):
        rows = []
        for r in (r for r in rs if r.planner == p):
            d = r.to_dict()
            row: list[Any] = []
            for _, _, f in _MBM_PROPS:
                v = d[f]
                if f in ("states_before", "states_after"):
                    v = _seg(v)
                elif f == "collision_checks" and v < 0:
                    v = None
                elif f == "problem":
                    digits = "".join(c for c in str(v) if c.isdigit())
                    v = int(digits) if digits else None
                elif f in ("simplify_s", "length", "valid") and not r.solved:
                    v = None
                row.append(v)
            rows.append(tuple(row))
        blocks.append(
            LogPlanner(
                ompl_planner_name(p),
                {"name": p, **settings},
                tuple((n, t) for n, t, _ in _MBM_PROPS),
                tuple(rows),
            )
        )
    counts = [len(b.runs) for b in blocks]
    return LogExperiment(
        set_name, tuple(blocks), time_limit_s, max(counts) if counts else 0, total_time_s, seed, setup
    )
