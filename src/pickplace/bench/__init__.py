"""Planner benchmarks: PRM vs RRT on a workcell (``bench planners``) and MotionBenchMaker (``bench mbm``).

The entry points: :func:`run_planners_bench` / :func:`run_mbm_bench` run a benchmark and
:func:`write_planners_output` / :func:`write_mbm_output` write its folder. Beneath them, records
(``records``) become ``runs.csv``; ``summary`` computes the per-planner tables of ``summary.md``
(median and IQR, solved %, valid %, p95); ``plots`` draws the box plots; ``ompl_log`` writes OMPL
benchmark logs for ``ompl_benchmark_statistics.py`` / Planner Arena; ``parallel`` runs tasks in
processes with seeds that do not depend on the job count; ``staging`` keeps the partial results of a
run so that an interrupted one resumes; ``sweep`` expands a sweep file into a grid of runs;
``narrow`` generates narrow-passage problem sets (box, slot, shelf) for any robot;
``validate`` re-checks every returned path densely with the exact collision model.

Every public name of these modules is re-exported here.
"""

from pickplace.bench.mbm import (
    MbmBenchOptions,
    MbmBenchResult,
    MbmProblem,
    find_problems,
    robot_urdf_for,
    run_mbm_bench,
)
from pickplace.bench.merge import (
    MERGE_FREE_OPTIONS,
    BenchOutput,
    merge_bench_outputs,
    read_bench_output,
)
from pickplace.bench.narrow import (
    NARROW_KINDS,
    HandModel,
    NarrowObstacle,
    NarrowOptions,
    NarrowProblem,
    Panel,
    edge_collides,
    generate_narrow_problem,
    generate_narrow_set,
    hand_model,
    make_narrow_obstacle,
    narrow_request,
    narrow_robot_urdf,
    narrow_scene,
    write_narrow_set,
)
from pickplace.bench.ompl_log import (
    LogExperiment,
    LogPlanner,
    format_ompl_log,
    mbm_experiment,
    ompl_planner_name,
    planners_experiment,
    write_ompl_log,
)
from pickplace.bench.output import (
    machine_load,
    skipped_md,
    write_mbm_output,
    write_planners_output,
)
from pickplace.bench.parallel import (
    EXECUTORS,
    map_tasks,
    task_seed,
    worker_state,
)
from pickplace.bench.planners import (
    PlannersBenchOptions,
    PlannersBenchResult,
    QueryPair,
    make_queries,
    run_planners_bench,
)
from pickplace.bench.plots import (
    mbm_boxplots,
    planners_boxplots,
)
from pickplace.bench.records import (
    MBM_COLUMNS,
    PLANNER_COLUMNS,
    SKIPPED,
    MbmRun,
    QueryRun,
    is_skipped,
    parse_run_row,
    read_runs_csv,
    runs_to_csv,
    write_runs_csv,
)
from pickplace.bench.staging import (
    RESUME_FREE_OPTIONS,
    PartialRun,
    append_text,
    complete_text,
    map_unfinished,
    mbm_to_folder,
    partial_files,
    planners_to_folder,
    remove_partial,
)
from pickplace.bench.stats import (
    Stats,
    describe,
    fmt_num,
    percent,
)
from pickplace.bench.summary import (
    ROADMAP_PLANNERS,
    MbmSummary,
    PlannerSummary,
    interpret_planners,
    is_roadmap_planner,
    mbm_table_md,
    mbm_table_rows,
    planners_table_md,
    planners_table_rows,
    skipped_lines,
    summarize_mbm,
    summarize_planners,
)
from pickplace.bench.sweep import (
    SWEEP_KINDS,
    SweepPoint,
    SweepResult,
    SweepSpec,
    expand_axis,
    load_sweep_spec,
    run_sweep,
    sweep_staging,
)
from pickplace.bench.validate import (
    DEFAULT_STEP_RAD,
    DenseCheck,
    dense_check,
)

__all__ = [
    "EXECUTORS",
    "MERGE_FREE_OPTIONS",
    "BenchOutput",
    "merge_bench_outputs",
    "read_bench_output",
    # planners
    "PlannersBenchOptions",
    "QueryPair",
    "PlannersBenchResult",
    "make_queries",
    "run_planners_bench",
    # mbm
    "MbmBenchOptions",
    "MbmProblem",
    "MbmBenchResult",
    "find_problems",
    "robot_urdf_for",
    "run_mbm_bench",
    # narrow
    "NARROW_KINDS",
    "NarrowOptions",
    "HandModel",
    "Panel",
    "NarrowObstacle",
    "NarrowProblem",
    "hand_model",
    "narrow_robot_urdf",
    "make_narrow_obstacle",
    "edge_collides",
    "generate_narrow_problem",
    "generate_narrow_set",
    "narrow_scene",
    "narrow_request",
    "write_narrow_set",
    # output
    "write_planners_output",
    "write_mbm_output",
    "machine_load",
    "skipped_md",
    # records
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
    # stats
    "Stats",
    "describe",
    "percent",
    "fmt_num",
    # summary
    "PlannerSummary",
    "MbmSummary",
    "summarize_planners",
    "summarize_mbm",
    "planners_table_md",
    "mbm_table_md",
    "interpret_planners",
    "is_roadmap_planner",
    "ROADMAP_PLANNERS",
    "planners_table_rows",
    "mbm_table_rows",
    "skipped_lines",
    # staging (partial results, resume)
    "PartialRun",
    "RESUME_FREE_OPTIONS",
    "append_text",
    "complete_text",
    "map_unfinished",
    "partial_files",
    "remove_partial",
    "planners_to_folder",
    "mbm_to_folder",
    # sweep
    "SWEEP_KINDS",
    "SweepPoint",
    "SweepSpec",
    "SweepResult",
    "expand_axis",
    "load_sweep_spec",
    "run_sweep",
    "sweep_staging",
    # plots
    "planners_boxplots",
    "mbm_boxplots",
    # ompl_log
    "LogPlanner",
    "LogExperiment",
    "format_ompl_log",
    "write_ompl_log",
    "planners_experiment",
    "mbm_experiment",
    "ompl_planner_name",
    # parallel
    "task_seed",
    "map_tasks",
    "worker_state",
    # validate
    "DenseCheck",
    "dense_check",
    "DEFAULT_STEP_RAD",
]
