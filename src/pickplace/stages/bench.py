"""The ``bench`` stages: planners on a workcell, and MotionBenchMaker problem sets, into a folder."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.stages._common import PathLike, WorkcellArg
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    from pickplace.bench.mbm import MbmBenchOptions
    from pickplace.bench.planners import PlannersBenchOptions

__all__ = ["bench_planners_stage", "bench_mbm_stage", "bench_merge_stage"]


def _partial(out: PathLike) -> Path:
    return Path(str(out).rstrip("/") + ".partial.csv")


def bench_planners_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    options: PlannersBenchOptions | None = None,
    *,
    progress: bool | None = None,
) -> StageResult:
    """``bench planners``: PRM vs RRT on a workcell -> ``out/`` (runs, summaries, plots, OMPL log).

    Parameters
    ----------
    out : path
        Output folder, replaced only when the run completes (and only if pickplace wrote it); refused
        before the run when it would replace or contain the workcell file. Finished queries are
        appended to ``out.partial.csv`` while it runs (removed on success).
    workcell : str or path, optional
        Workcell YAML or shipped name.
    options : PlannersBenchOptions, optional
    progress : bool, optional
        Show a progress bar (None: when stderr is a terminal).

    Returns
    -------
    StageResult
        ``outputs["bench"]``; ``result``: the benchmark result; ``lines``: a summary table.
    """
    from pickplace.bench.output import write_planners_output
    from pickplace.bench.planners import PlannersBenchOptions, run_planners_bench
    from pickplace.bench.summary import planners_table_md, summarize_planners
    from pickplace.io import check_output_path
    from pickplace.workcell import resolve_workcell_path

    opt = options or PlannersBenchOptions()
    wpath = resolve_workcell_path(None if workcell is None else str(workcell))
    check_output_path(out, [wpath], folder=True)  # before the run, not after it
    partial = _partial(out)
    res = run_planners_bench(wpath, opt, progress=progress, partial_csv=partial)
    path = write_planners_output(out, res, {"workcell": wpath})
    partial.unlink(missing_ok=True)
    lines = (
        f"bench planners: {len(res.runs)} queries in {res.total_s:.1f} s -> {path}",
        *planners_table_md(summarize_planners(res.runs)).splitlines(),
    )
    return StageResult({"bench": Path(path)}, lines, (), res)


def bench_mbm_stage(
    out: PathLike,
    problems: Sequence[PathLike],
    robot_dir: PathLike,
    options: MbmBenchOptions | None = None,
    *,
    progress: bool | None = None,
    resume: bool = False,
) -> StageResult:
    """``bench mbm``: planners on MotionBenchMaker problem sets -> ``out/``.

    Parameters
    ----------
    out : path
        Output folder (as for :func:`bench_planners_stage`); refused before the run when it is, or
        contains, a problem set or the robot folder.
    problems : sequence of path
        Problem set folders.
    robot_dir : path
        Folder of robot folders (``<name>/<name>.urdf`` + ``.srdf``), or one robot's folder.
    options : MbmBenchOptions, optional
    progress : bool, optional
        Show a progress bar (None: when stderr is a terminal).
    resume : bool
        Continue an interrupted run into ``out``: keep the problems it finished (``out.partial.csv``,
        made with the same options) and solve only the others.

    Returns
    -------
    StageResult
        ``outputs["bench"]``; ``result``: the benchmark result; ``lines``: a summary table.
    """
    from pickplace.bench.mbm import MbmBenchOptions, run_mbm_bench
    from pickplace.bench.output import write_mbm_output
    from pickplace.bench.summary import mbm_table_md, summarize_mbm
    from pickplace.io import check_output_path

    opt = options or MbmBenchOptions()
    problems = [str(p) for p in problems]
    inputs = {f"problems_{i}": p for i, p in enumerate(problems)} | {"robot_dir": str(robot_dir)}
    check_output_path(out, list(inputs.values()), folder=True)  # before the run, not after it
    partial = _partial(out)
    res = run_mbm_bench(problems, str(robot_dir), opt, progress=progress, partial_csv=partial, resume=resume)
    path = write_mbm_output(out, res, inputs)
    partial.unlink(missing_ok=True)
    partial.with_suffix(".paths.jsonl").unlink(missing_ok=True)
    lines = (
        f"bench mbm: {res.problems} problems x {len(opt.planners)} planners in {res.total_s:.1f} s -> {path}",
        *mbm_table_md(summarize_mbm(res.runs)).splitlines(),
    )
    return StageResult({"bench": Path(path)}, lines, (), res)


def bench_merge_stage(folders: Sequence[PathLike], out: PathLike, force: bool = False) -> StageResult:
    """``bench merge``: benchmark output folders of other machines or days -> one folder.

    Parameters
    ----------
    folders : sequence of path
        ``bench planners`` (or ``bench mbm``) output folders.
    out : path
        The merged folder (refused when it is, contains or lies inside an input).
    force : bool
        Merge runs with other settings or package versions.

    Returns
    -------
    StageResult
        ``outputs["bench"]``; ``lines``: the merged summary table.
    """
    from pickplace.bench.merge import merge_bench_outputs, read_bench_output
    from pickplace.bench.summary import mbm_table_md, planners_table_md, summarize_mbm, summarize_planners

    path = merge_bench_outputs(list(folders), out, force)
    merged = read_bench_output(path)
    table = mbm_table_md(summarize_mbm(merged.runs)) if merged.kind == "mbm" else None
    if table is None:
        table = planners_table_md(summarize_planners(merged.runs))
    head = f"bench merge: {len(merged.runs)} rows from {len(folders)} folders -> {path}"
    return StageResult({"bench": path}, (head, *table.splitlines()), result=merged)
