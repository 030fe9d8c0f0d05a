"""The ``bench`` stages: planners on a workcell, MotionBenchMaker sets, merges and sweeps, into a folder."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.stages._common import PathLike, WorkcellArg
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    from pickplace.bench.mbm import MbmBenchOptions
    from pickplace.bench.narrow import NarrowOptions
    from pickplace.bench.planners import PlannersBenchOptions

__all__ = [
    "bench_planners_stage",
    "bench_mbm_stage",
    "bench_merge_stage",
    "bench_sweep_stage",
    "bench_narrow_stage",
]


def _skipped_warnings(runs: list) -> tuple[str, ...]:
    from pickplace.bench.summary import skipped_lines

    return tuple(f"skipped {x}" for x in skipped_lines(runs, limit=20))


def bench_planners_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    options: PlannersBenchOptions | None = None,
    *,
    progress: bool | None = None,
    resume: bool = False,
) -> StageResult:
    """``bench planners``: PRM vs RRT on a workcell -> ``out/`` (runs, summaries, plots, OMPL log).

    Parameters
    ----------
    out : path
        Output folder, replaced only when the run completes (and only if pickplace wrote it); refused
        before the run when it would replace or contain the workcell file. Finished runs are
        appended to ``out.partial.csv`` while it runs, the settings in ``out.partial.json`` (both
        removed on success).
    workcell : str or path, optional
        Workcell YAML or shipped name.
    options : PlannersBenchOptions, optional
    progress : bool, optional
        Show a progress bar (None: when stderr is a terminal).
    resume : bool
        Continue an interrupted run into ``out``: keep the runs it finished (``out.partial.csv``, made
        with the same settings, else refused) and run only the others.

    Returns
    -------
    StageResult
        ``outputs["bench"]``; ``result``: the benchmark result; ``lines``: a summary table;
        ``warnings``: the skipped tasks (a query whose start is in collision, a task that raised).
    """
    from pickplace.bench.planners import PlannersBenchOptions
    from pickplace.bench.staging import planners_to_folder
    from pickplace.bench.summary import planners_table_md, summarize_planners

    opt = options or PlannersBenchOptions()
    path, res = planners_to_folder(out, workcell, opt, progress=progress, resume=resume)
    lines = (
        f"bench planners: {len(res.runs)} queries in {res.total_s:.1f} s -> {path}",
        *planners_table_md(summarize_planners(res.runs)).splitlines(),
    )
    return StageResult({"bench": Path(path)}, lines, _skipped_warnings(res.runs), res)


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
        made with the same settings, else refused) and solve only the others.

    Returns
    -------
    StageResult
        ``outputs["bench"]``; ``result``: the benchmark result; ``lines``: a summary table;
        ``warnings``: the skipped problems.
    """
    from pickplace.bench.mbm import MbmBenchOptions
    from pickplace.bench.staging import mbm_to_folder
    from pickplace.bench.summary import mbm_table_md, summarize_mbm

    opt = options or MbmBenchOptions()
    path, res = mbm_to_folder(out, problems, robot_dir, opt, progress=progress, resume=resume)
    lines = (
        f"bench mbm: {res.problems} problems x {len(opt.planners)} planners in {res.total_s:.1f} s -> {path}",
        *mbm_table_md(summarize_mbm(res.runs)).splitlines(),
    )
    return StageResult({"bench": Path(path)}, lines, _skipped_warnings(res.runs), res)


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


def bench_sweep_stage(
    spec: PathLike,
    out: PathLike | None = None,
    *,
    executor: str | None = None,
    address: str | None = None,
    jobs: int | None = None,
    resume: bool = False,
    progress: bool | None = None,
) -> StageResult:
    """``bench sweep``: a grid of ``bench planners`` or ``bench mbm`` runs from a sweep file -> ``out/``.

    Parameters
    ----------
    spec : path
        The sweep file (YAML; ``docs/formats.md``), validated and expanded before anything runs.
    out : path, optional
        The sweep's folder (default: the file's ``out``): ``out/<point>/`` per grid point and the
        merged ``runs.csv``, ``summary.md``, ``summary.json``; built in ``out.partial/`` and moved into
        place only when the whole grid is done.
    executor, address, jobs : optional
        Where the runs go, overriding the file's keys.
    resume : bool
        Continue the interrupted sweep (same spec, else refused): only unfinished points and tasks run.
    progress : bool, optional
        Progress bars (None: when stderr is a terminal).

    Returns
    -------
    StageResult
        ``outputs["bench"]``; ``result``: :class:`pickplace.bench.sweep.SweepResult`; ``lines``: the
        merged table; ``warnings``: the skipped tasks.
    """
    from pickplace.bench.sweep import load_sweep_spec, run_sweep

    sp = load_sweep_spec(spec, executor=executor, address=address, jobs=jobs)
    res = run_sweep(sp, out, resume=resume, progress=progress)
    rows = [r for rs in res.runs.values() for r in rs]
    head = f"bench sweep: {len(sp.points)} points ({len(res.ran)} run"
    head += f", {len(res.kept)} kept from the interrupted sweep" if res.kept else ""
    head += f"), {len(rows)} rows in {res.total_s:.1f} s -> {res.out}"
    table = (Path(res.out) / "summary.md").read_text(encoding="utf-8").split("\n\n")
    lines = (head, *next((t for t in table if t.startswith("| point")), "").splitlines())
    return StageResult({"bench": Path(res.out)}, lines, _skipped_warnings(rows), res)


def bench_narrow_stage(
    out: PathLike, robot_dir: PathLike, options: NarrowOptions | None = None
) -> StageResult:
    """``bench narrow``: narrow-passage problem sets for one robot -> ``out/`` (MotionBenchMaker format).

    Parameters
    ----------
    out : path
        The set folder (one kind), or for ``kind="all"`` a folder of three sets ``<kind>_<robot>/``;
        built in a temporary sibling and moved into place when complete (refused before the work when it
        is, or lies inside, the robot folder, or is a folder pickplace did not write).
    robot_dir : path
        One robot's folder: its URDF (not a ``*spherized*`` one), the SRDF beside it, the meshes.
    options : NarrowOptions, optional
        Kind, count, seed and the ranges drawn from (:class:`pickplace.bench.narrow.NarrowOptions`).

    Returns
    -------
    StageResult
        ``outputs["sets"]``: the folder; ``lines``: one per set (problems, placements tried, seconds);
        ``result``: ``{kind: list of NarrowProblem}``.
    """
    from pickplace.bench.narrow import NarrowOptions, generate_narrow_set, narrow_robot_urdf, write_narrow_set
    from pickplace.io import atomic_output_dir, provenance

    opt = options or NarrowOptions()
    urdf = narrow_robot_urdf(robot_dir)
    made = {}
    with atomic_output_dir(out, [Path(robot_dir)], kind="bench narrow") as tmp:
        lines = []
        for kind in opt.kinds:
            problems, robot, hand, secs = generate_narrow_set(urdf, kind, opt)
            folder = tmp if opt.kind != "all" else tmp / f"{kind}_{urdf.stem}"
            write_narrow_set(folder, problems, robot, hand, opt, {"provenance": provenance({"urdf": urdf})})
            made[kind] = problems
            tries = sum(p.tries for p in problems)
            name = Path(out).name if opt.kind != "all" else folder.name
            lines.append(
                f"  {name}: {len(problems)} {kind} problems ({tries} placements tried, {secs:.1f} s)"
            )
    head = f"bench narrow: {sum(map(len, made.values()))} problems for {urdf.stem} -> {out}"
    return StageResult({"sets": Path(out)}, (head, *lines), result=made)
