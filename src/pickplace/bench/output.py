"""Writing a benchmark's output folder: runs.csv, summary.md, summary.json, box plots, OMPL logs.

The folder is built beside its final place and moved there only when complete
(:func:`pickplace.io.atomic_output_dir`), so a failed or interrupted run never leaves a partial folder
and never replaces an earlier result.
"""

from __future__ import annotations

import platform
import subprocess
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pickplace.bench.ompl_log import mbm_experiment, planners_experiment, write_ompl_log
from pickplace.bench.plots import mbm_boxplots, planners_boxplots
from pickplace.bench.records import MbmRun, is_skipped, write_runs_csv
from pickplace.bench.summary import (
    interpret_planners,
    mbm_table_md,
    planners_table_md,
    skipped_lines,
    summarize_mbm,
    summarize_planners,
)
from pickplace.io import atomic_output_dir, atomic_write_json, atomic_write_text, provenance

if TYPE_CHECKING:
    from pickplace.bench.mbm import MbmBenchResult
    from pickplace.bench.planners import PlannersBenchResult

__all__ = ["write_planners_output", "write_mbm_output", "machine_load", "skipped_md"]


def machine_load() -> str:
    """The load average and CPU count, for the record (benchmarks on a shared machine are noisy)."""
    try:
        import os

        la = os.getloadavg()
        return f"load average {la[0]:.2f} {la[1]:.2f} {la[2]:.2f} on {os.cpu_count()} CPUs"
    except OSError:
        return f"{platform.machine()}"


def _uptime() -> str:
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True, timeout=5).stdout.strip()
    except Exception:
        return machine_load()


def skipped_md(runs: list, what: str) -> list[str]:
    """The ``summary.md`` section listing the skipped tasks (none: no section)."""
    lines = skipped_lines(runs)
    if not lines:
        return []
    return [
        f"## {what} skipped ({len(lines)}; left out of every figure above)",
        "",
        *[f"- {x}" for x in lines],
        "",
    ]


def write_planners_output(
    out: str | Path, result: PlannersBenchResult, inputs: dict[str, Any] | None = None
) -> Path:
    """Write the output folder of :func:`pickplace.bench.planners.run_planners_bench`."""
    o = result.options
    summaries = summarize_planners(result.runs)
    k = o.queries
    md = [
        f"# Planner benchmark: {result.workcell}",
        "",
        f"{o.runs} runs per planner, each: construct, then {k + 1} queries (query 0 and {k} further "
        f"queries). Time limit {o.time_s:g} s; PRM construction: "
        + ("for a fixed time of the limit" if o.construct == "time" else "until it answers query 0")
        + f"; queries on the roadmap: {o.query_time_s or o.time_s:g} s limit. Seed {o.seed}, "
        f"{o.jobs} job(s), workcell hash {result.workcell_hash}.",
        "",
        "Queries: random collision-free start/goal pairs whose straight joint line is blocked, the same "
        "for every planner"
        + (
            ", and home -> a pre-grasp pose above the table"
            if any(q.label.startswith("home") for q in result.queries)
            else ""
        )
        + f" ({len(result.queries)} "
        "pairs, used cyclically)."
        + (
            f" {result.extra['pairs_blocked']} of {result.extra['pairs_tried']} random free pairs drawn "
            "had a blocked straight line (the others need no planner at all)."
            if result.extra.get("pairs_tried")
            else ""
        ),
        "",
        planners_table_md(summaries),
        "",
        "Cells are `median (IQR)`, IQR = q75 - q25. *creation*: roadmap construction (PRM family) or "
        "the solve of query 0 (tree planners), one value per run. *query*: queries 1..K on the reused "
        "roadmap (PRM) or solved from scratch (tree planners), solved queries only. *configurations*: "
        "states on the path as the planner returned it; *after simplify*: after "
        + (
            "OMPL's path simplification"
            if o.simplifier == "ompl"
            else "our simplification (vertex reduction, shortcuts and corner cuts with our edge checks)"
        )
        + ". *checks / query*: state validity decisions per solved query. *solved %*: all "
        "queries; *valid %*: solved paths that passed the dense final check (0.5 deg joint steps, "
        "exact meshes).",
        "",
        "## Interpretation",
        "",
        *interpret_planners(summaries, result.options.range_rad),
        "",
        f"Machine: {_uptime()} (when the run ended); total wall time {result.total_s:.1f} s.",
        "",
        *skipped_md(result.runs, "Tasks"),
    ]
    with atomic_output_dir(out, list((inputs or {}).values()), kind="bench") as tmp:
        write_runs_csv(tmp / "runs.csv", result.runs)
        atomic_write_json(
            tmp / "queries.json",
            {
                "queries": [q.to_dict() for q in result.queries],
                "joint_names": result.extra.get("joint_names", []),
            },
        )
        atomic_write_text(tmp / "summary.md", "\n".join(md))
        atomic_write_json(
            tmp / "summary.json",
            {
                "workcell": result.workcell,
                "workcell_hash": result.workcell_hash,
                "options": o.to_dict(),
                "total_s": result.total_s,
                "query_pairs": result.extra,
                "summaries": [s.to_dict() for s in summaries],
                "provenance": provenance(inputs),
            },
        )
        counted = [r for r in result.runs if not is_skipped(r)]  # the figures leave skipped tasks out
        planners_boxplots(tmp / "boxplots.png", counted)
        settings = {
            "time_limit": o.time_s,
            "construct": o.construct,
            "queries": k,
            "resolution_rad": o.resolution_rad,
            "simplify": o.simplify,
            "simplifier": o.simplifier,
        }
        write_ompl_log(
            tmp / "ompl" / f"{result.workcell}.log",
            planners_experiment(
                counted,
                f"pickplace_{result.workcell}",
                o.time_s,
                o.seed,
                result.total_s,
                settings,
                setup=f"pickplace bench planners\nworkcell {result.workcell} hash {result.workcell_hash}\n"
                f"options {o.to_dict()}",
                properties={"runs": ("INTEGER", o.runs), "queries": ("INTEGER", k + 1)},
            ),
        )
    return Path(out)


def write_mbm_output(out: str | Path, result: MbmBenchResult, inputs: dict[str, Any] | None = None) -> Path:
    """Write the output folder of :func:`pickplace.bench.mbm.run_mbm_bench`."""
    o = result.options
    summaries = summarize_mbm(result.runs)
    md = [
        "# MotionBenchMaker benchmark",
        "",
        f"Planners {', '.join(o.planners)}; time limit {o.time_s:g} s per problem; simplification "
        f"{o.simplifier if o.simplify else 'off'}; seed {o.seed}; {o.jobs} job(s).",
        "",
        mbm_table_md(summaries),
        "",
        "*solved %*: all problems of the set; *valid %*: returned paths that passed the benchmark's own "
        "dense re-check (every joint step <= 0.5 deg, exact meshes via `Robot.in_collision`, "
        "independent of the planner's validator); times, lengths and checks over solved problems; "
        "p95 = 95th percentile (numpy linear).",
        "",
        f"Machine: {_uptime()} (when the run ended); total wall time {result.total_s:.1f} s.",
        "",
    ]
    md += skipped_md(result.runs, "Problems")
    bad = [r for r in result.runs if r.solved and not r.valid]
    if bad:
        md += [
            "## Paths that failed the re-check",
            "",
            *[f"- {r.set}/{r.problem} {r.planner}: {r.message}" for r in bad[:50]],
            "",
        ]
    with atomic_output_dir(out, list((inputs or {}).values()), kind="bench") as tmp:
        write_runs_csv(tmp / "runs.csv", result.runs, MbmRun)
        atomic_write_text(tmp / "summary.md", "\n".join(md))
        atomic_write_json(
            tmp / "summary.json",
            {
                "options": o.to_dict(),
                "total_s": result.total_s,
                "summaries": [s.to_dict() for s in summaries],
                "provenance": provenance(inputs),
            },
        )
        counted = [r for r in result.runs if not is_skipped(r)]  # the figures leave skipped problems out
        mbm_boxplots(tmp / "boxplots.png", counted)
        settings = {"time_limit": o.time_s, "simplify": o.simplify, "simplifier": o.simplifier}
        for s in dict.fromkeys(r.set for r in counted):
            write_ompl_log(
                tmp / "ompl" / f"{s}.log",
                mbm_experiment(
                    counted,
                    s,
                    o.time_s,
                    o.seed,
                    result.total_s,
                    settings,
                    setup=f"pickplace bench mbm\nset {s}\noptions {o.to_dict()}",
                ),
            )
        for (s, problem, planner), (names, W) in result.paths.items():
            atomic_write_json(
                tmp / "paths" / s / f"{problem}_{planner}.json",
                {"set": s, "problem": problem, "planner": planner, "joint_names": names, "waypoints": W},
            )
    return Path(out)
