"""``pickplace bench planners|mbm``: compare planners on a workcell and on MotionBenchMaker sets."""

from __future__ import annotations

import argparse

from pickplace.cli._common import SIMPLIFIER_NAMES, add_workcell_arg, emit, group
from pickplace.errors import InputError

ORDER = 80


def _planner_list(text: str) -> tuple[str, ...]:
    names = tuple(p.strip().lower() for p in text.split(",") if p.strip())
    if not names:
        raise InputError(f"--planners: expected a comma-separated list, got '{text}'")
    return names


def _progress(args: argparse.Namespace) -> bool | None:
    return False if args.no_progress else None


def _add_simplifier(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--simplifier",
        choices=SIMPLIFIER_NAMES,
        default="shortcut",
        help="shortcut: vertex reduction and random shortcuts with our edge checks, a bounded number "
        "(default); ompl: OMPL's PathSimplifier for its time limit",
    )


def _add_range(p: argparse.ArgumentParser) -> None:
    from pickplace.cli._common import DEFAULT_RANGE_RAD

    p.add_argument(
        "--range",
        type=float,
        default=DEFAULT_RANGE_RAD,
        dest="range_rad",
        help=f"extension range of the tree planners, rad (default {DEFAULT_RANGE_RAD:g}; "
        "0: OMPL's own, 0.2 x the space extent)",
    )


def _range(args: argparse.Namespace) -> float | None:
    if args.range_rad < 0:
        raise InputError(f"--range: must be >= 0 (0: OMPL's default), got {args.range_rad:g}")
    return args.range_rad or None


_PARTIAL_EPILOG = (
    "While it runs, finished tasks are appended to OUT.partial.csv and the settings kept in "
    "OUT.partial.json (both removed on success), so an interrupted run keeps what it did; --resume OUT "
    "continues it. A bad task is skipped, marked in runs.csv and listed in summary.md and on stderr."
)


def _out(args: argparse.Namespace, verb: str) -> str:
    """The output folder: ``--out``, or ``--resume`` (the one folder, given once)."""
    if args.resume and args.out and args.resume != args.out:
        raise InputError(f"--resume {args.resume} and --out {args.out}: give the one folder once")
    out = args.resume or args.out
    if not out:
        raise InputError(f"bench {verb}: give --out DIR (or --resume DIR to continue an interrupted run)")
    return out


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "bench", "benchmark planners (PRM vs RRT on a workcell; MotionBenchMaker sets)")
    p = g.add_parser(
        "planners",
        help="PRM vs RRT on a workcell: construction, reused-roadmap queries, configurations, success",
        description="Per run and planner: construct (PRM: a "
        "roadmap; RRT: the solve of query 0), then answer K further queries (PRM on the "
        "reused roadmap, RRT from scratch). Writes runs.csv, summary.md, summary.json, "
        "boxplots.png, queries.json and an OMPL benchmark log (ompl/<workcell>.log).",
    )
    add_workcell_arg(p)
    p.add_argument(
        "--planners",
        default="prm,prmstar,rrt,rrtconnect",
        help="comma-separated planners (default: prm,prmstar,rrt,rrtconnect)",
    )
    p.add_argument("--runs", type=int, default=100, help="runs per planner (default 100)")
    p.add_argument(
        "--time",
        type=float,
        default=1.0,
        dest="time_s",
        help="PRM construction time and solve time limit, s (default 1)",
    )
    p.add_argument("--queries", type=int, default=3, help="further queries per run, K (default 3)")
    p.add_argument(
        "--query-time",
        type=float,
        default=None,
        help="time limit of one query on the roadmap, s (default: --time)",
    )
    p.add_argument(
        "--construct",
        choices=("time", "first"),
        default="time",
        help="PRM construction: for --time seconds, or until it answers query 0",
    )
    p.add_argument("--no-simplify", action="store_true", help="skip path simplification")
    _add_simplifier(p)
    _add_range(p)
    p.add_argument("--jobs", type=int, default=1, help="parallel processes (results do not depend on it)")
    p.add_argument(
        "--executor",
        choices=("local", "dask"),
        default="local",
        help="local: --jobs processes here; dask: a Dask cluster (--address, or a local one of --jobs)",
    )
    p.add_argument("--address", help="scheduler of an existing Dask cluster, e.g. tcp://scheduler:8786")
    p.add_argument("--seed", type=int, default=0, help="seed of the queries and of every run")
    p.add_argument(
        "--resume",
        metavar="OUT",
        help="continue the interrupted run into OUT (same options): run only the tasks it left",
    )
    p.add_argument("--out", help="output folder (replaced only when the run completes); or --resume OUT")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.epilog = _PARTIAL_EPILOG
    p.set_defaults(func=run_planners)

    m = g.add_parser(
        "mbm",
        help="MotionBenchMaker problem sets: solved %%, valid %%, median and p95 time",
        description="Solve every sceneNNNN.yaml + requestNNNN.yaml problem of the sets with "
        "every planner; every returned path is re-checked densely (<= 0.5 deg joint steps, "
        "exact meshes). Writes runs.csv, summary.md, summary.json, boxplots.png, one OMPL "
        "benchmark log per set (ompl/<set>.log) and with --save-paths paths/<set>/"
        "<problem>_<planner>.json.",
    )
    m.add_argument(
        "--robot-dir",
        required=True,
        help="folder of robot folders (<name>/<name>.urdf + .srdf, chosen by the set's robot "
        "name), or one robot's folder",
    )
    m.add_argument("--problems", nargs="+", required=True, metavar="SETDIR", help="problem set folders")
    m.add_argument("--planners", default="rrtconnect", help="comma-separated planners (default rrtconnect)")
    m.add_argument("--time", type=float, default=2.0, dest="time_s", help="time limit per problem, s")
    m.add_argument("--max-problems", type=int, default=None, help="only the first N problems of each set")
    m.add_argument("--no-simplify", action="store_true", help="skip path simplification")
    _add_simplifier(m)
    _add_range(m)
    m.add_argument("--jobs", type=int, default=1, help="parallel processes (results do not depend on it)")
    m.add_argument(
        "--executor",
        choices=("local", "dask"),
        default="local",
        help="local: --jobs processes here; dask: a Dask cluster (--address, or a local one of --jobs)",
    )
    m.add_argument("--address", help="scheduler of an existing Dask cluster, e.g. tcp://scheduler:8786")
    m.add_argument("--seed", type=int, default=0)
    m.add_argument(
        "--resume",
        metavar="OUT",
        help="continue the interrupted run into OUT (same options): solve only the problems it left",
    )
    m.add_argument("--save-paths", action="store_true", help="write every returned path as JSON")
    m.add_argument("--out", help="output folder (replaced only when the run completes); or --resume OUT")
    m.add_argument("--no-progress", action="store_true", help="no progress bar")
    m.epilog = _PARTIAL_EPILOG
    m.set_defaults(func=run_mbm)
    g2 = g.add_parser(
        "merge",
        help="merge output folders of runs made on other machines or days into one",
        description="Joins the runs.csv rows of several bench planners (or bench mbm) output folders and "
        "writes one folder with the same files as a single run (summary, plots, OMPL log). Refuses other "
        "settings or package versions unless --force, and a task that two folders both hold.",
    )
    g2.add_argument("folders", nargs="+", help="bench output folders")
    g2.add_argument("--out", required=True, help="the merged output folder")
    g2.add_argument("--force", action="store_true", help="merge runs with other settings or versions")
    g2.set_defaults(func=run_merge)
    sw = g.add_parser(
        "sweep",
        help="a grid of bench planners / bench mbm runs from a sweep file, merged into one table",
        description="Reads SPEC.yaml (docs/formats.md#bench-sweep-file): the benchmark, its problems, "
        "planners and options; a key given a list or a {start, stop, num|step} range is an axis of the "
        "grid. Runs every grid point into OUT/<point>/ and writes OUT/runs.csv (the swept values as "
        "columns), summary.md and summary.json over the whole grid.",
    )
    sw.add_argument("spec", metavar="SPEC.yaml", help="the sweep file")
    sw.add_argument("--out", help="output folder (default: the file's 'out'); replaced only when complete")
    sw.add_argument(
        "--executor",
        choices=("local", "dask"),
        default=None,
        help="where every point runs (default: the file's, else local); see bench planners",
    )
    sw.add_argument("--address", help="scheduler of an existing Dask cluster, e.g. tcp://scheduler:8786")
    sw.add_argument("--jobs", type=int, default=None, help="parallel processes (default: the file's, else 1)")
    sw.add_argument(
        "--resume",
        action="store_true",
        help="continue the interrupted sweep into OUT (same file): run only unfinished points and tasks",
    )
    sw.add_argument("--no-progress", action="store_true", help="no progress bars")
    sw.epilog = (
        "The sweep is built in OUT.partial/ (every finished point, the running point's partial rows) and "
        "moved to OUT when the grid is done; --resume continues it."
    )
    sw.set_defaults(func=run_sweep)
    nw = g.add_parser(
        "narrow",
        help="narrow-passage problem sets for any robot (box, slot, shelf), in the bench mbm format",
        description="Generates problems whose goal puts the tool inside a box open towards the robot "
        "(box), beyond a slot in a wall (slot) or under a low shelf board (shelf), sized from the "
        "robot's hand and reach; start and goal are collision-free (exact check) and the straight "
        "joint-space edge between them collides. Writes sceneNNNN.yaml + requestNNNN.yaml and set.yaml "
        "(the parameters) into OUT, or with --kind all into OUT/<kind>_<robot>/.",
    )
    nw.add_argument("--robot-dir", required=True, help="one robot's folder (its URDF + SRDF + meshes)")
    nw.add_argument("--kind", default="all", help="box, slot, shelf or all (default all)")
    nw.add_argument("--count", type=int, default=25, help="problems per set (default 25)")
    nw.add_argument(
        "--seed", type=int, default=0, help="seed (problem i of a kind does not depend on --count)"
    )
    nw.add_argument("--out", required=True, help="the set folder (with --kind all: a folder of three sets)")
    nw.set_defaults(func=run_narrow)


def run_planners(args: argparse.Namespace) -> int:
    from pickplace.bench.planners import PlannersBenchOptions
    from pickplace.stages import bench_planners_stage

    opt = PlannersBenchOptions(
        planners=_planner_list(args.planners),
        runs=args.runs,
        time_s=args.time_s,
        queries=args.queries,
        seed=args.seed,
        jobs=args.jobs,
        executor=args.executor,
        address=args.address,
        construct=args.construct,
        query_time_s=args.query_time,
        simplify=not args.no_simplify,
        simplifier=args.simplifier,
        range_rad=_range(args),
    )
    res = bench_planners_stage(
        _out(args, "planners"), args.workcell, opt, progress=_progress(args), resume=bool(args.resume)
    )
    return emit(res)


def run_mbm(args: argparse.Namespace) -> int:
    from pickplace.bench.mbm import MbmBenchOptions
    from pickplace.stages import bench_mbm_stage

    opt = MbmBenchOptions(
        planners=_planner_list(args.planners),
        time_s=args.time_s,
        seed=args.seed,
        jobs=args.jobs,
        executor=args.executor,
        address=args.address,
        simplify=not args.no_simplify,
        simplifier=args.simplifier,
        save_paths=args.save_paths,
        max_problems=args.max_problems,
        range_rad=_range(args),
    )
    res = bench_mbm_stage(
        _out(args, "mbm"),
        args.problems,
        args.robot_dir,
        opt,
        progress=_progress(args),
        resume=bool(args.resume),
    )
    return emit(res)


def run_merge(args: argparse.Namespace) -> int:
    from pickplace.stages import bench_merge_stage

    return emit(bench_merge_stage(args.folders, args.out, args.force))


def run_sweep(args: argparse.Namespace) -> int:
    from pickplace.stages import bench_sweep_stage

    res = bench_sweep_stage(
        args.spec,
        args.out,
        executor=args.executor,
        address=args.address,
        jobs=args.jobs,
        resume=args.resume,
        progress=_progress(args),
    )
    return emit(res)


def run_narrow(args: argparse.Namespace) -> int:
    from pickplace.bench.narrow import NarrowOptions
    from pickplace.stages import bench_narrow_stage

    opt = NarrowOptions(kind=args.kind.strip().lower(), count=args.count, seed=args.seed)
    return emit(bench_narrow_stage(args.out, args.robot_dir, opt))
