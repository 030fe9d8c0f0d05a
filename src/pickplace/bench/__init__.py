"""Planner benchmarks: PRM vs RRT on a workcell (``bench planners``) and MotionBenchMaker (``bench mbm``).

Records (:mod:`.records`) become ``runs.csv``; :mod:`.summary` computes the per-planner tables of
``summary.md`` (median and IQR, solved %, valid %, p95); :mod:`.plots` draws the box plots;
:mod:`.ompl_log` writes OMPL benchmark logs for ``ompl_benchmark_statistics.py`` / Planner Arena;
:mod:`.parallel` runs tasks in processes with seeds that do not depend on the job count;
:mod:`.validate` re-checks every returned path densely with the exact collision model.
"""

from pickplace.bench.ompl_log import LogExperiment, LogPlanner, format_ompl_log, write_ompl_log
from pickplace.bench.parallel import map_tasks, task_seed
from pickplace.bench.records import (
    MBM_COLUMNS,
    PLANNER_COLUMNS,
    MbmRun,
    QueryRun,
    read_runs_csv,
    write_runs_csv,
)
from pickplace.bench.stats import Stats, describe, percent
from pickplace.bench.summary import (
    MbmSummary,
    PlannerSummary,
    mbm_table_md,
    planners_table_md,
    summarize_mbm,
    summarize_planners,
)
from pickplace.bench.validate import DenseCheck, dense_check

__all__ = [
    "QueryRun",
    "MbmRun",
    "PLANNER_COLUMNS",
    "MBM_COLUMNS",
    "read_runs_csv",
    "write_runs_csv",
    "Stats",
    "describe",
    "percent",
    "PlannerSummary",
    "MbmSummary",
    "summarize_planners",
    "summarize_mbm",
    "planners_table_md",
    "mbm_table_md",
    "LogExperiment",
    "LogPlanner",
    "format_ompl_log",
    "write_ompl_log",
    "map_tasks",
    "task_seed",
    "DenseCheck",
    "dense_check",
]
