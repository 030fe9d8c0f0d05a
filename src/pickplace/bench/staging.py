"""Partial results beside a benchmark's output folder, so that an interrupted run can be resumed.

While ``bench planners`` or ``bench mbm`` runs into ``OUT``, every finished task is appended to
``OUT.partial.csv`` as it comes back (its rows in one write, flushed to disk) and the run's settings
are recorded in ``OUT.partial.json`` when it starts; ``OUT`` itself is written only when the run
completes, and then the partial files go. A resume (``--resume OUT``) reads them back: a line cut by the
interruption (no newline at its end) and a row that does not parse are dropped, a task counts as
finished only when all its rows are there (the caller decides), and a resume whose settings differ from
the recorded ones is refused. The partial CSV is rewritten with the rows kept before new ones are
appended, so a cut line never ends up inside the file.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections.abc import Callable, Hashable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pickplace.bench.parallel import map_tasks
from pickplace.bench.records import parse_run_row, runs_to_csv
from pickplace.errors import InputError
from pickplace.io import atomic_write_json, atomic_write_text, check_output_path, to_builtin

if TYPE_CHECKING:
    from pickplace.bench.mbm import MbmBenchOptions, MbmBenchResult
    from pickplace.bench.planners import PlannersBenchOptions, PlannersBenchResult

__all__ = [
    "PartialRun",
    "RESUME_FREE_OPTIONS",
    "append_text",
    "map_unfinished",
    "partial_files",
    "remove_partial",
    "complete_text",
    "planners_to_folder",
    "mbm_to_folder",
]

RESUME_FREE_OPTIONS = frozenset({"jobs", "executor", "address"})
"""Options a resumed run may change: they say where the tasks run, not what they compute."""


def partial_files(out: str | os.PathLike) -> tuple[Path, Path]:
    """``(OUT.partial.csv, OUT.partial.json)``: the finished rows and the settings of a run into ``out``."""
    base = str(out).rstrip("/")
    return Path(base + ".partial.csv"), Path(base + ".partial.json")


def append_text(path: str | os.PathLike, text: str) -> None:
    """Append ``text`` with one write and flush it to disk (a run killed mid-write leaves at most an
    unterminated last line, which :class:`PartialRun` drops).
    """
    data = text.encode("utf-8")
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view) :]
        os.fsync(fd)
    finally:
        os.close(fd)


def complete_text(path: Path) -> str:
    """The text of ``path`` up to its last newline (a line cut by an interruption is left out)."""
    text = path.read_text(encoding="utf-8", errors="replace")
    return text[: text.rfind("\n") + 1]


def _flat(d: dict[str, Any]) -> dict[str, Any]:
    """The settings with the options dict's keys lifted to the top (they are named alone in messages)."""
    return {k: v for k, v in d.items() if k != "options"} | dict(d.get("options") or {})


class PartialRun:
    """The partial files of one benchmark run into ``out`` (see the module docstring).

    Parameters
    ----------
    partial_csv : path
        ``OUT.partial.csv`` (:func:`partial_files`); the settings go beside it (``OUT.partial.json``)
        and ``bench mbm``'s saved paths too (``OUT.partial.paths.jsonl``).
    cls : type
        The row record (:class:`~pickplace.bench.records.QueryRun` or ``MbmRun``).
    settings : dict
        What makes the rows this run's (kind, inputs and their hashes, options); plain JSON data.
    """

    def __init__(self, partial_csv: str | os.PathLike, cls: type, settings: dict[str, Any]) -> None:
        self.csv = Path(partial_csv)
        self.record = self.csv.with_suffix(".json")
        self.cls = cls
        self.settings = json.loads(json.dumps(to_builtin(settings)))
        self.side = self.csv.with_suffix(".paths.jsonl")  # saved paths (bench mbm --save-paths)
        self._unrecorded = False

    def start(self, resume: bool) -> list[Any]:
        """Begin the run: fresh partial files, or (``resume``) the rows an interrupted run left.

        Raises
        ------
        InputError
            ``resume`` without partial files, or with settings other than the recorded ones.
        """
        self.csv.parent.mkdir(parents=True, exist_ok=True)
        if not resume:
            atomic_write_json(self.record, self.settings)
            atomic_write_text(self.csv, runs_to_csv([], self.cls))
            self.side.unlink(missing_ok=True)
            return []
        if not self.csv.is_file():
            raise InputError(f"{self.csv}: nothing to resume (no partial results of an interrupted run)")
        if self.record.is_file():
            self._check_settings()
        else:  # made before settings were recorded: the rows' own seeds are still checked (by the
            self._unrecorded = True  # caller); the record is written with the first new task
        rows = []
        for row in csv.DictReader(io.StringIO(complete_text(self.csv))):
            try:
                rows.append(parse_run_row(row, self.cls))
            except (ValueError, TypeError):
                continue  # a damaged row: its task is run again
        atomic_write_text(self.csv, runs_to_csv(rows, self.cls))
        return rows

    def _check_settings(self) -> None:
        try:
            old = json.loads(self.record.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            raise InputError(f"{self.record}: cannot read the settings of the interrupted run") from None
        a, b = _flat(old), _flat(self.settings)
        for k in dict.fromkeys([*a, *b]):
            if k not in RESUME_FREE_OPTIONS and a.get(k) != b.get(k):
                raise InputError(
                    f"{self.record}: the interrupted run was made with `{k}` = {a.get(k)!r}, this one with "
                    f"{b.get(k)!r}; resume with the same settings, or run without resuming"
                )

    def append(self, rows: Sequence[Any]) -> None:
        """Record one finished task's rows."""
        if self._unrecorded:
            atomic_write_json(self.record, self.settings)
            self._unrecorded = False
        if rows:
            append_text(self.csv, runs_to_csv(list(rows), self.cls).split("\n", 1)[1])

    def remove(self) -> None:
        """Remove the partial files (the run completed and its folder is written)."""
        remove_partial(self.csv)


def remove_partial(partial_csv: str | os.PathLike) -> None:
    """Remove ``OUT.partial.csv`` and the files beside it (settings, saved paths)."""
    p = Path(partial_csv)
    for f in (p, p.with_suffix(".json"), p.with_suffix(".paths.jsonl")):
        f.unlink(missing_ok=True)


def map_unfinished(
    fn: Callable[[Any], Any],
    tasks: Sequence[Any],
    keys: Sequence[Hashable],
    done: dict[Hashable, Any],
    **map_kw: Any,
) -> list[Any]:
    """:func:`~pickplace.bench.parallel.map_tasks` over the tasks whose key is not in ``done``; the
    results of all tasks in task order (``done``'s for the finished ones).
    """
    todo = [k for k, key in enumerate(keys) if key not in done]
    got = map_tasks(fn, [tasks[k] for k in todo], **map_kw)
    out = [done.get(key) for key in keys]
    for k, r in zip(todo, got, strict=True):
        out[k] = r
    return out


def planners_to_folder(
    out: str | os.PathLike,
    workcell: str | os.PathLike | None,
    options: PlannersBenchOptions,
    progress: bool | None = None,
    resume: bool = False,
) -> tuple[Path, PlannersBenchResult]:
    """``bench planners`` into the folder ``out`` (checked before the run, written when it completes),
    through the partial files beside it; ``resume`` continues an interrupted run.
    """
    from pickplace.bench.output import write_planners_output
    from pickplace.bench.planners import run_planners_bench
    from pickplace.workcell import resolve_workcell_path

    wpath = resolve_workcell_path(None if workcell is None else str(workcell))
    check_output_path(out, [wpath], folder=True)  # before the run, not after it
    res = run_planners_bench(wpath, options, progress, partial_csv=partial_files(out)[0], resume=resume)
    path = write_planners_output(out, res, {"workcell": wpath})
    remove_partial(partial_files(out)[0])
    return path, res


def mbm_to_folder(
    out: str | os.PathLike,
    problems: Sequence[str | os.PathLike],
    robot_dir: str | os.PathLike,
    options: MbmBenchOptions,
    progress: bool | None = None,
    resume: bool = False,
) -> tuple[Path, MbmBenchResult]:
    """``bench mbm`` into the folder ``out``, as :func:`planners_to_folder`."""
    from pickplace.bench.mbm import run_mbm_bench
    from pickplace.bench.output import write_mbm_output

    problems = [str(p) for p in problems]
    inputs = {f"problems_{i}": p for i, p in enumerate(problems)} | {"robot_dir": str(robot_dir)}
    check_output_path(out, list(inputs.values()), folder=True)  # before the run, not after it
    res = run_mbm_bench(
        problems, str(robot_dir), options, progress, partial_csv=partial_files(out)[0], resume=resume
    )
    path = write_mbm_output(out, res, inputs)
    remove_partial(partial_files(out)[0])
    return path, res
