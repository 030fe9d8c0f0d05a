"""``bench sweep``: a grid of benchmark runs from one description file, merged into one table.

A sweep file (YAML, see ``docs/formats.md``) names the benchmark (``bench: planners`` or ``mbm``), its
problems (``workcell`` or ``sets`` + ``robot_dir``), the planners and every other option of that
benchmark. A key given a list (``time_s: [0.5, 1, 2]``) or a range (``{start, stop, num}``: evenly
spaced, both ends included; ``{start, stop, step}``: from ``start`` by ``step`` up to ``stop``) is an
axis of the grid; :func:`load_sweep_spec` expands the product of the axes (in the file's key order)
into grid points and validates every key and value before anything runs.

:func:`run_sweep` runs each point as one ``bench planners`` / ``bench mbm`` run into ``OUT/<point>/``
(the same files as that verb writes) and then writes ``OUT/runs.csv`` (every point's rows, the point
and its swept values as the first columns), ``OUT/summary.md`` and ``OUT/summary.json`` (the per-planner
tables of every point). The sweep is built in ``OUT.partial/`` and moved to ``OUT`` only when complete;
``resume`` continues an interrupted sweep there: finished points are kept, the point that was running
continues from its partial rows (:mod:`pickplace.bench.staging`), and the others run.
"""

from __future__ import annotations

import difflib
import itertools
import json
import math
import re
import time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from pickplace.errors import InputError

__all__ = [
    "SweepPoint",
    "SweepSpec",
    "SweepResult",
    "SWEEP_KINDS",
    "expand_axis",
    "load_sweep_spec",
    "run_sweep",
    "sweep_staging",
]

SWEEP_KINDS = ("planners", "mbm")
"""The benchmarks a sweep runs (``bench: planners`` or ``bench: mbm``)."""

_WHERE = ("jobs", "executor", "address")  # where the runs go: never an axis, the CLI may override them
_NOT_AXES = frozenset({"bench", "out", "planners", "sets", "robot_dir", *_WHERE})
_RANGE_FORMS = ({"start", "stop", "num"}, {"start", "stop", "step"})
MAX_AXIS_VALUES = 1000
MAX_POINTS = 10000


@dataclass(frozen=True)
class SweepPoint:
    """One grid point: its folder name, its swept values and the options of its benchmark run.

    Attributes
    ----------
    name : str
        ``key-value`` pairs of the swept values joined by ``__`` (``time_s-0.5__seed-1``; ``all``
        without axes): the point's folder under the sweep's output.
    params : dict
        The swept values of this point, in axis order.
    options : PlannersBenchOptions or MbmBenchOptions
    workcell : str or None
        The workcell (``bench planners``).
    sets : tuple of str
        The MotionBenchMaker set folders (``bench mbm``).
    robot_dir : str or None
        The robot folder (``bench mbm``).
    """

    name: str
    params: dict[str, Any]
    options: Any
    workcell: str | None = None
    sets: tuple[str, ...] = ()
    robot_dir: str | None = None


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep file: the benchmark, its axes, the fixed settings and the expanded grid."""

    path: Path
    bench: str
    axes: dict[str, list[Any]]
    fixed: dict[str, Any]
    points: tuple[SweepPoint, ...]
    out: Path | None = None

    def settings(self) -> dict[str, Any]:
        """What makes an interrupted sweep's results this sweep's (compared on ``resume``)."""
        fixed = {k: v for k, v in self.fixed.items() if k not in _WHERE}
        return {
            "bench": self.bench,
            "axes": self.axes,
            "fixed": fixed,
            "points": [p.name for p in self.points],
        }


@dataclass(frozen=True)
class SweepResult:
    """Outcome of :func:`run_sweep`: the output folder, the grid, the merged rows per point."""

    out: Path
    spec: SweepSpec
    runs: dict[str, list]
    ran: tuple[str, ...]
    kept: tuple[str, ...]
    total_s: float


def _options_class(bench: str) -> type:
    if bench == "planners":
        from pickplace.bench.planners import PlannersBenchOptions

        return PlannersBenchOptions
    from pickplace.bench.mbm import MbmBenchOptions

    return MbmBenchOptions


def _known_keys(bench: str) -> dict[str, str]:
    """Every key a sweep of ``bench`` takes -> its type (the options' annotations)."""
    keys = {"bench": "str", "out": "str"}
    keys |= {"workcell": "str | None"} if bench == "planners" else {"sets": "list", "robot_dir": "str"}
    keys |= {f.name: str(f.type) for f in fields(_options_class(bench))}
    return keys


def _unknown(path: Path, key: Any, known: list[str], where: str = "") -> InputError:
    near = difflib.get_close_matches(str(key), known, n=1, cutoff=0.5)
    hint = f"did you mean '{near[0]}'?" if near else f"known keys: {', '.join(known)}"
    return InputError(f"{path}: unknown key '{key}'{where} ({hint})")


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _coerce(path: Path, key: str, v: Any, t: str) -> Any:
    """``v`` checked against the option type ``t`` (``float``, ``int | None``, ...)."""
    if v is None and "None" in t:
        return None
    base = t.split("|")[0].strip()
    ok = {
        "bool": isinstance(v, bool),
        "int": isinstance(v, int) and not isinstance(v, bool),
        "float": _is_number(v),
        "str": isinstance(v, str) and bool(v),
    }.get(base)
    if not ok:
        want = {"bool": "true or false", "int": "an integer", "float": "a number", "str": "a text"}[base]
        if "None" in t:
            want += " or null"
        from pickplace.io import excerpt

        raise InputError(f"{path}: key '{key}' must be {want}, got {excerpt(v)}")
    return float(v) if base == "float" else v


def expand_axis(path: Path, key: str, value: Any, t: str) -> list[Any]:
    """The values of one axis: a list as given, or a range ``{start, stop, num}`` (evenly spaced,
    both ends included) or ``{start, stop, step}`` (``start``, ``start + step``, ... up to ``stop``,
    included when it lies on the grid), each checked against the option type ``t``.

    Raises
    ------
    InputError
        Naming the file and the key: an empty list, a repeated value, a bad range, a wrong type.
    """
    if isinstance(value, dict):
        keys = set(map(str, value))
        form = next((f for f in _RANGE_FORMS if keys == f), None)
        if form is None:
            extra = sorted(keys - {"start", "stop", "num", "step"})
            if extra:
                raise _unknown(path, extra[0], ["start", "stop", "num", "step"], f" in the range of '{key}'")
            raise InputError(
                f"{path}: key '{key}': a range is {{start, stop, num}} or {{start, stop, step}}, "
                f"got {{{', '.join(sorted(keys))}}}"
            )
        for k in form:
            if not _is_number(value[k]):
                raise InputError(f"{path}: key '{key}': range '{k}' must be a number, got {value[k]!r}")
        a, b = value["start"], value["stop"]
        if b < a:
            raise InputError(f"{path}: key '{key}': range stop {b} is below its start {a}")
        if "num" in form:
            n = value["num"]
            if not isinstance(n, int) or not 1 <= n <= MAX_AXIS_VALUES:
                raise InputError(
                    f"{path}: key '{key}': range 'num' must be an integer in 1..{MAX_AXIS_VALUES}"
                )
            vals = [a] if n == 1 else [a + (b - a) * i / (n - 1) for i in range(n)]
        else:
            step = value["step"]
            if not step > 0:
                raise InputError(f"{path}: key '{key}': range 'step' must be positive, got {step}")
            n = math.floor((b - a) / step + 1e-9) + 1
            if n > MAX_AXIS_VALUES:
                raise InputError(
                    f"{path}: key '{key}': the range has {n} values, more than {MAX_AXIS_VALUES}"
                )
            vals = [a + i * step for i in range(n)]
        vals = [round(v, 12) for v in vals]
        if t.split("|")[0].strip() == "int":
            if any(v != int(v) for v in vals):
                raise InputError(f"{path}: key '{key}' takes integers; the range gives {vals}")
            vals = [int(v) for v in vals]
    elif isinstance(value, list):
        if not value:
            raise InputError(f"{path}: key '{key}': an empty list sweeps nothing; give values or one value")
        vals = value
    else:
        return [_coerce(path, key, value, t)]
    out = [_coerce(path, key, v, t) for v in vals]
    if len(set(map(repr, out))) < len(out):
        raise InputError(f"{path}: key '{key}' repeats a value ({out})")
    return out


def _text(v: Any) -> str:
    if isinstance(v, bool) or v is None:
        return str(v).lower()
    if isinstance(v, float):
        return format(v, ".12g")
    s = str(v)
    if s.endswith((".yaml", ".yml")) or "/" in s:
        s = Path(s).stem
    s = re.sub(r"_{2,}", "_", re.sub(r"[^A-Za-z0-9._+-]+", "-", s))  # "__" separates the keys
    return s.strip("-_") or "x"


def _point_name(params: dict[str, Any]) -> str:
    return "__".join(f"{k}-{_text(v)}" for k, v in params.items()) or "all"


def _planner_list(path: Path, v: Any) -> tuple[str, ...]:
    if isinstance(v, str):
        v = [p for p in v.split(",")]
    if not isinstance(v, list) or not v or not all(isinstance(p, str) and p.strip() for p in v):
        raise InputError(f"{path}: key 'planners' must be a list of planner names (or 'a,b'), got {v!r}")
    return tuple(p.strip().lower() for p in v)


def _local_path(base: Path, v: str) -> str:
    p = Path(v).expanduser()
    return str(p if p.is_absolute() else base / p)


def _unquote(msg: str) -> str:
    # option errors name parameters in backticks (the CLI turns those into flags); here they are keys
    return re.sub(r"`([a-z][a-z0-9_]*)`", r"'\1'", msg)


def load_sweep_spec(
    path: str | Path, executor: str | None = None, address: str | None = None, jobs: int | None = None
) -> SweepSpec:
    """Read, validate and expand a sweep file (relative paths in it are from the file's folder).

    ``executor``, ``address``, ``jobs``: where the runs go, overriding the file's keys of that name.

    Raises
    ------
    InputError
        One line naming the file and the key: an unknown key (with the nearest known one), a missing
        or wrong value, a bad range, a key that cannot be swept, an option a point cannot run with.
    """
    from pickplace.bench.parallel import EXECUTORS
    from pickplace.io import read_yaml

    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict) or not data:
        raise InputError(f"{path}: a sweep file is a mapping of keys (bench, planners, time_s, ...)")
    bench = data.get("bench")
    if bench not in SWEEP_KINDS:
        raise InputError(f"{path}: key 'bench' must be one of {', '.join(SWEEP_KINDS)}, got {bench!r}")
    known = _known_keys(bench)
    for k in data:
        if k not in known:
            raise _unknown(path, k, list(known))
    base = path.parent
    axes: dict[str, list[Any]] = {}
    fixed: dict[str, Any] = {}
    for k, v in data.items():
        if k in ("bench", "out"):
            continue
        if k == "planners":
            fixed[k] = _planner_list(path, v)
        elif k == "sets":
            if not isinstance(v, list) or not v or not all(isinstance(s, str) and s for s in v):
                raise InputError(f"{path}: key 'sets' must be a list of MotionBenchMaker set folders")
            fixed[k] = tuple(_local_path(base, s) for s in v)
        elif k in _NOT_AXES:
            if isinstance(v, list | dict):
                why = "it says where the runs go" if k in _WHERE else "it is the same for every point"
                raise InputError(f"{path}: key '{k}' cannot be swept ({why}); give one value")
            fixed[k] = _coerce(path, k, v, known[k])
            if k == "robot_dir":
                fixed[k] = _local_path(base, fixed[k])
        else:
            vals = expand_axis(path, k, v, known[k])
            if isinstance(v, list | dict):
                axes[k] = vals
            else:
                fixed[k] = vals[0]
    if "workcell" in axes or fixed.get("workcell") is not None:
        # a file beside the sweep file, else a shipped name or a path from the current folder
        local = [
            str(base / w) if w is not None and (base / w).is_file() else w
            for w in axes.get("workcell", [fixed.get("workcell")])
        ]
        if "workcell" in axes:
            axes["workcell"] = local
        else:
            fixed["workcell"] = local[0]
    if bench == "mbm":
        for k in ("sets", "robot_dir"):
            if k not in fixed:
                raise InputError(f"{path}: key '{k}' is missing (bench: mbm needs sets and robot_dir)")
    over = {"executor": executor, "address": address, "jobs": jobs}
    fixed |= {k: v for k, v in over.items() if v is not None}
    if fixed.get("executor", "local") not in EXECUTORS:
        raise InputError(
            f"{path}: key 'executor' must be one of {', '.join(EXECUTORS)}, got {fixed['executor']!r}"
        )
    n = math.prod(len(v) for v in axes.values())
    if n > MAX_POINTS:
        raise InputError(f"{path}: the grid has {n} points, more than {MAX_POINTS}; sweep fewer values")
    cls = _options_class(bench)
    opt_keys = {f.name for f in fields(cls)}
    points = []
    for combo in itertools.product(*axes.values()):
        params = dict(zip(axes, combo, strict=True))
        name = _point_name(params)
        kw = {k: v for k, v in (fixed | params).items() if k in opt_keys}
        try:
            options = cls(**kw)
        except InputError as e:
            raise InputError(f"{path}: point {name}: {_unquote(str(e))}") from None
        allv = fixed | params
        points.append(
            SweepPoint(
                name,
                params,
                options,
                workcell=allv.get("workcell"),
                sets=tuple(allv.get("sets", ())),
                robot_dir=allv.get("robot_dir"),
            )
        )
    names = [p.name for p in points]
    if len(set(names)) < len(names):
        dup = next(x for x in names if names.count(x) > 1)
        raise InputError(f"{path}: two grid points would share the folder {dup}; give distinct values")
    out = data.get("out")
    if out is not None:
        out = Path(_local_path(base, _coerce(path, "out", out, "str")))
    return SweepSpec(path, bench, axes, fixed, tuple(points), out)


def sweep_staging(out: str | Path) -> Path:
    """``OUT.partial/``: where a sweep into ``out`` is built (and an interrupted one is resumed from)."""
    return Path(str(out).rstrip("/") + ".partial")


def _inputs(spec: SweepSpec) -> dict[str, str]:
    inputs = {"spec": str(spec.path)}
    if spec.bench == "mbm":
        inputs |= {f"problems_{i}": s for i, s in enumerate(spec.fixed["sets"])}
        inputs["robot_dir"] = spec.fixed["robot_dir"]
    return inputs


def _column(key: str, row_columns: tuple[str, ...]) -> str:
    """The merged ``runs.csv`` column of a swept key (``sweep_<key>`` where a row column has its name)."""
    return f"sweep_{key}" if key in row_columns or key == "point" else key


def _check_resume(record: Path, spec: SweepSpec) -> None:
    try:
        old = json.loads(record.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise InputError(f"{record}: cannot read the settings of the interrupted sweep") from None
    new = json.loads(json.dumps(spec.settings(), default=str))
    for part in ("bench", "axes", "fixed", "points"):
        a, b = old.get(part), new.get(part)
        if a == b:
            continue
        if isinstance(a, dict) and isinstance(b, dict):
            k = next(k for k in dict.fromkeys([*a, *b]) if a.get(k) != b.get(k))
            what = f"'{k}' = {a.get(k)!r}, this spec gives {b.get(k)!r}"
        else:
            what = f"{part} {a!r}, this spec gives {b!r}"
        raise InputError(
            f"{record}: the interrupted sweep was made with {what}; resume with the same spec, or remove "
            f"{record.parent} to start again"
        )


def run_sweep(
    spec: SweepSpec, out: str | Path | None = None, resume: bool = False, progress: bool | None = None
) -> SweepResult:
    """Run every grid point of ``spec`` into ``out/<point>/`` and merge them (see the module docstring).

    Parameters
    ----------
    spec : SweepSpec
        From :func:`load_sweep_spec`.
    out : path, optional
        The sweep's folder (default: the file's ``out``); replaced only when the sweep completes and
        only if pickplace wrote it.
    resume : bool
        Continue the interrupted sweep in ``out.partial/`` (made from the same spec, else refused):
        finished points are kept, unfinished ones continue or run.
    progress : bool, optional
        Progress bars (None: when stderr is a terminal).

    Raises
    ------
    InputError
        No output folder; an interrupted sweep there without ``resume`` (or ``resume`` without one);
        a resume with another spec.
    """
    from pickplace.bench.staging import mbm_to_folder, partial_files, planners_to_folder
    from pickplace.io import atomic_output_dir, atomic_write_json, check_output_path

    t0 = time.perf_counter()
    if out is None and spec.out is None:
        raise InputError(f"{spec.path}: give the output folder (--out, or the key 'out' in the file)")
    out = Path(out if out is not None else spec.out)
    inputs = _inputs(spec)
    check_output_path(out, list(inputs.values()), folder=True)
    staging = sweep_staging(out)
    record = staging / "sweep.json"
    if resume:
        if not record.is_file():
            raise InputError(f"{staging}: nothing to resume (no interrupted sweep into {out})")
        _check_resume(record, spec)
    elif staging.exists():
        raise InputError(
            f"{staging}: an interrupted sweep into {out} is there; continue it with --resume, or remove "
            "that folder to start again"
        )
    ran, kept = [], []
    runs: dict[str, list] = {}
    with atomic_output_dir(out, list(inputs.values()), kind="bench-sweep", staging=staging) as tmp:
        atomic_write_json(record, spec.settings())
        for p in spec.points:
            folder = tmp / p.name
            if (folder / "summary.json").is_file():  # written last, atomically: the point is complete
                kept.append(p.name)
                continue
            again = resume and partial_files(folder)[0].is_file()
            if spec.bench == "planners":
                planners_to_folder(folder, p.workcell, p.options, progress, resume=again)
            else:
                mbm_to_folder(folder, p.sets, p.robot_dir, p.options, progress, resume=again)
            ran.append(p.name)
        from pickplace.bench.merge import read_bench_output

        for p in spec.points:
            runs[p.name] = read_bench_output(tmp / p.name).runs
        _write_merged(tmp, spec, runs, inputs, time.perf_counter() - t0)
    return SweepResult(out, spec, runs, tuple(ran), tuple(kept), time.perf_counter() - t0)


def _write_merged(tmp: Path, spec: SweepSpec, runs: dict[str, list], inputs: dict, total_s: float) -> None:
    """``runs.csv``, ``summary.md`` and ``summary.json`` of the whole grid."""
    from pickplace.bench.output import machine_load
    from pickplace.bench.records import MBM_COLUMNS, PLANNER_COLUMNS, MbmRun, QueryRun, runs_to_csv
    from pickplace.bench.summary import (
        mbm_table_rows,
        planners_table_rows,
        skipped_lines,
        summarize_mbm,
        summarize_planners,
    )
    from pickplace.io import atomic_write_json, atomic_write_text, provenance
    from pickplace.report import markdown_table

    mbm = spec.bench == "mbm"
    cls, row_cols = (MbmRun, MBM_COLUMNS) if mbm else (QueryRun, PLANNER_COLUMNS)
    cols = {k: _column(k, row_cols) for k in spec.axes}
    parts, table, skipped, points = [], [], [], []
    headers: list[str] = []
    for k, p in enumerate(spec.points):
        rows = runs[p.name]
        sweep_cols = {"point": p.name} | {cols[a]: v for a, v in p.params.items()}
        text = runs_to_csv(rows, cls, sweep_cols)
        parts.append(text if k == 0 else text.split("\n", 1)[1])
        summaries = summarize_mbm(rows) if mbm else summarize_planners(rows)
        headers, trows = mbm_table_rows(summaries) if mbm else planners_table_rows(summaries)
        table += [[p.name, *map(_text_cell, p.params.values()), *r] for r in trows]
        skipped += [f"- {p.name}: {x}" for x in skipped_lines(rows)]
        points.append({"name": p.name, "params": p.params, "summaries": [s.to_dict() for s in summaries]})
    atomic_write_text(tmp / "runs.csv", "".join(parts))
    fixed = {k: v for k, v in spec.fixed.items() if k not in _WHERE}
    md = [
        f"# Benchmark sweep: {spec.path.name}",
        "",
        f"`bench {spec.bench}` over a grid of {len(spec.points)} point(s); each point is one run in its own "
        "folder (`<point>/`, the files of that verb), and `runs.csv` holds every point's rows with the "
        "point and its swept values as the first columns.",
        "",
        "Swept: "
        + ("; ".join(f"{k} = {', '.join(map(_text_cell, v))}" for k, v in spec.axes.items()) or "nothing"),
        "",
        "Fixed: " + ("; ".join(f"{k} = {_text_cell(v)}" for k, v in fixed.items()) or "the defaults"),
        "",
        markdown_table(["point", *spec.axes, *headers], table),
        "",
        "Cells as in each point's `summary.md` (median (IQR); times over solved tasks).",
        "",
    ]
    if skipped:
        md += [f"## Skipped ({len(skipped)}; left out of every figure above)", "", *skipped, ""]
    md += [f"Machine: {machine_load()} (when the sweep ended); total wall time {total_s:.1f} s.", ""]
    atomic_write_text(tmp / "summary.md", "\n".join(md))
    atomic_write_json(
        tmp / "summary.json",
        {
            "bench": spec.bench,
            "spec": str(spec.path),
            "axes": spec.axes,
            "columns": cols,
            "fixed": fixed,
            "points": points,
            "total_s": total_s,
            "provenance": provenance(inputs),
        },
    )


def _text_cell(v: Any) -> str:
    if isinstance(v, tuple | list):
        return ",".join(map(str, v))
    return format(v, ".12g") if isinstance(v, float) else str(v)
