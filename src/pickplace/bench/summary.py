"""``summary.md`` of the benchmarks: per-planner tables of medians, IQRs, rates and p95.

Conventions (stated in every summary): times and path figures are taken over *solved* queries;
``solved %`` is over all queries; ``valid %`` is the share of returned paths that passed the
benchmark's own dense re-check; IQR = q75 - q25 (numpy's linear percentiles).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from pickplace.bench.records import MbmRun, QueryRun, is_skipped
from pickplace.bench.stats import Stats, describe, fmt_num, percent
from pickplace.report import markdown_table

__all__ = [
    "PlannerSummary",
    "MbmSummary",
    "summarize_planners",
    "summarize_mbm",
    "planners_table_md",
    "mbm_table_md",
    "planners_table_rows",
    "mbm_table_rows",
    "skipped_lines",
    "interpret_planners",
    "is_roadmap_planner",
    "ROADMAP_PLANNERS",
]

ROADMAP_PLANNERS = ("roadmap", "prm", "prmstar", "lazyprm", "lazyprmstar")


def is_roadmap_planner(name: str) -> bool:
    """True for planners whose construction (a roadmap) is reused by later queries."""
    return name.lower() in ROADMAP_PLANNERS


@dataclass(frozen=True)
class PlannerSummary:
    """Aggregates of one planner over all runs of ``bench planners``.

    ``construct`` has one value per run; ``query`` the reused-roadmap (PRM) or from-scratch (RRT)
    queries 1..K (query 0 when K = 0); ``states_before``/``states_after``/``length``/``checks``
    every solved query; ``solved_pct`` all queries; ``valid_pct`` the solved ones.
    """

    planner: str
    runs: int
    queries: int
    construct: Stats
    query: Stats
    states_before: Stats
    states_after: Stats
    length: Stats
    checks: Stats
    milestones: Stats
    solved_pct: float
    valid_pct: float

    def to_dict(self) -> dict[str, Any]:
        """The summary as a plain dict, each :class:`Stats` field as its own dict (``summary.json``)."""
        return {k: (v.to_dict() if isinstance(v, Stats) else v) for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class MbmSummary:
    """Aggregates of one (set, planner) of ``bench mbm``; times over solved problems."""

    set: str
    planner: str
    problems: int
    solved_pct: float
    valid_pct: float
    plan: Stats
    simplify: Stats
    length: Stats
    checks: Stats

    def to_dict(self) -> dict[str, Any]:
        """The summary as a plain dict, each :class:`Stats` field as its own dict (``summary.json``)."""
        return {k: (v.to_dict() if isinstance(v, Stats) else v) for k, v in self.__dict__.items()}


def _ordered(names: Sequence[str]) -> list[str]:
    seen: list[str] = []
    for n in names:
        if n not in seen:
            seen.append(n)
    return seen


def summarize_planners(runs: Sequence[QueryRun]) -> list[PlannerSummary]:
    """Per-planner aggregates, in the order planners first appear in ``runs`` (skipped rows left out)."""
    out = []
    for p in _ordered([r.planner for r in runs]):
        rs = [r for r in runs if r.planner == p and not is_skipped(r)]
        by_run: dict[int, float] = {}
        for r in rs:
            by_run.setdefault(r.run, r.construct_s)
        later = [r for r in rs if r.query >= 1] or [r for r in rs if r.query == 0]
        solved = [r for r in rs if r.solved]
        out.append(
            PlannerSummary(
                planner=p,
                runs=len(by_run),
                queries=len(rs),
                construct=describe(by_run.values()),
                query=describe(r.query_s for r in later if r.solved),
                states_before=describe(r.states_before for r in solved),
                states_after=describe(r.states_after for r in solved),
                length=describe(r.length_rad for r in solved),
                checks=describe(r.collision_checks for r in solved if r.collision_checks >= 0),
                milestones=describe(r.milestones for r in rs if r.query == 0 and r.milestones >= 0),
                solved_pct=percent(r.solved for r in rs),
                valid_pct=percent(r.valid for r in solved),
            )
        )
    return out


def summarize_mbm(runs: Sequence[MbmRun]) -> list[MbmSummary]:
    """Aggregates per (set, planner), in order of first appearance."""
    out = []
    for s in _ordered([r.set for r in runs]):
        for p in _ordered([r.planner for r in runs if r.set == s]):
            rs = [r for r in runs if r.set == s and r.planner == p and not is_skipped(r)]
            solved = [r for r in rs if r.solved]
            out.append(
                MbmSummary(
                    set=s,
                    planner=p,
                    problems=len(rs),
                    solved_pct=percent(r.solved for r in rs),
                    valid_pct=percent(r.valid for r in solved),
                    plan=describe(r.plan_s for r in solved),
                    simplify=describe(r.simplify_s for r in solved),
                    length=describe(r.length for r in solved),
                    checks=describe(r.collision_checks for r in solved if r.collision_checks >= 0),
                )
            )
    return out


def _mi(s: Stats, scale: float = 1.0, digits: int = 3) -> str:
    """``median (IQR)`` of a statistic, scaled (e.g. 1000 for s -> ms)."""
    if s.n == 0:
        return "-"
    return f"{fmt_num(s.median * scale, digits)} ({fmt_num(s.iqr * scale, digits)})"


def _pct(x: float) -> str:
    return "-" if not math.isfinite(x) else f"{x:.1f}"


def planners_table_md(summaries: Sequence[PlannerSummary]) -> str:
    """The classic comparison table: creation, query on the reused roadmap, configurations, success."""
    return markdown_table(*planners_table_rows(summaries))


def planners_table_rows(summaries: Sequence[PlannerSummary]) -> tuple[list[str], list[list[Any]]]:
    """The headers and rows of :func:`planners_table_md` (``bench sweep`` puts its columns before)."""
    headers = [
        "planner",
        "runs",
        "queries",
        "creation s",
        "query ms (reused roadmap / scratch)",
        "configurations (before simplify)",
        "after simplify",
        "length rad",
        "checks / query",
        "milestones",
        "solved %",
        "valid %",
    ]
    rows = []
    for s in summaries:
        rows.append(
            [
                s.planner,
                s.runs,
                s.queries,
                _mi(s.construct),
                _mi(s.query, 1000.0),
                _mi(s.states_before),
                _mi(s.states_after),
                _mi(s.length),
                _mi(s.checks),
                _mi(s.milestones),
                _pct(s.solved_pct),
                _pct(s.valid_pct),
            ]
        )
    return headers, rows


def mbm_table_md(summaries: Sequence[MbmSummary]) -> str:
    """Per set and planner: solved %, valid %, median and p95 planning time."""
    return markdown_table(*mbm_table_rows(summaries))


def mbm_table_rows(summaries: Sequence[MbmSummary]) -> tuple[list[str], list[list[Any]]]:
    """The headers and rows of :func:`mbm_table_md`."""
    headers = [
        "set",
        "planner",
        "problems",
        "solved %",
        "valid %",
        "median plan ms",
        "p95 plan ms",
        "median simplify ms",
        "median length rad",
        "median checks",
    ]
    rows = []
    for s in summaries:
        rows.append(
            [
                s.set,
                s.planner,
                s.problems,
                _pct(s.solved_pct),
                _pct(s.valid_pct),
                fmt_num(s.plan.median * 1000),
                fmt_num(s.plan.p95 * 1000),
                fmt_num(s.simplify.median * 1000),
                fmt_num(s.length.median),
                fmt_num(s.checks.median),
            ]
        )
    return headers, rows


def skipped_lines(runs: Sequence[QueryRun] | Sequence[MbmRun], limit: int | None = None) -> list[str]:
    """One line per skipped task (``planner run i query j: why`` or ``set/problem: why``), in row
    order, a task's planners or queries with the same reason said once; at most ``limit`` lines and
    then how many more.
    """
    seen: dict[str, None] = {}
    for r in runs:
        if is_skipped(r):
            why = r.message.removeprefix("skipped: ")
            if isinstance(r, MbmRun):
                seen[f"{r.set}/{r.problem}: {why}"] = None
            else:
                seen[f"{r.planner} run {r.run}: {why}"] = None
    lines = list(seen)
    if limit is not None and len(lines) > limit:
        lines = [*lines[:limit], f"... and {len(lines) - limit} more"]
    return lines


def interpret_planners(summaries: Sequence[PlannerSummary], range_rad: float | None = None) -> list[str]:
    """A few sentences comparing roadmap planners with tree planners, from the numbers alone."""
    prm = [s for s in summaries if is_roadmap_planner(s.planner) and s.construct.n]
    tree = [s for s in summaries if not is_roadmap_planner(s.planner) and s.query.n]
    lines = []
    for s in prm:
        lines.append(
            f"- {s.planner}: building the roadmap took {fmt_num(s.construct.median)} s (median, IQR "
            f"{fmt_num(s.construct.iqr)} s, {fmt_num(s.milestones.median)} milestones); a new query on "
            f"the reused roadmap then took {fmt_num(s.query.median * 1000)} ms and its path had "
            f"{fmt_num(s.states_before.median)} configurations before simplification "
            f"({_pct(s.solved_pct)} % of queries solved)."
        )
    for s in tree:
        lines.append(
            f"- {s.planner}: every query is a new search: {fmt_num(s.query.median * 1000)} ms (median, "
            f"IQR {fmt_num(s.query.iqr * 1000)} ms), {fmt_num(s.states_before.median)} configurations "
            f"before simplification, {fmt_num(s.states_after.median)} after "
            f"({_pct(s.solved_pct)} % solved)."
        )
    if prm and tree:
        p = min(prm, key=lambda s: s.query.median)
        t = min(tree, key=lambda s: s.query.median)
        gain = t.query.median - p.query.median
        if gain > 0:
            n = p.construct.median / gain
            lines.append(
                f"- Break-even: {p.planner}'s construction is repaid after about {n:.0f} queries against "
                f"{t.planner} ({fmt_num(p.construct.median)} s / {fmt_num(gain * 1000)} ms saved per "
                f"query; solved {_pct(p.solved_pct)} % vs {_pct(t.solved_pct)} %); below that, the tree "
                "planner is cheaper."
            )
        else:
            lines.append(
                f"- {t.planner} answers a query from scratch ({fmt_num(t.query.median * 1000)} ms, "
                f"{_pct(t.solved_pct)} % solved) faster than {p.planner} on its reused roadmap "
                f"({fmt_num(p.query.median * 1000)} ms, {_pct(p.solved_pct)} % solved): with roadmaps of "
                f"this size (about {fmt_num(p.milestones.median)} milestones) a reused roadmap does not pay "
                "here."
            )
    rrt = [s for s in tree if s.planner in ("rrt", "rrtconnect") and s.states_before.n]
    if prm or rrt:
        ours = []
        if prm:
            p = prm[0]
            ours.append(
                f"{p.planner} creation {fmt_num(p.construct.median)} s, reused-roadmap query "
                f"{fmt_num(p.query.median)} s, {fmt_num(p.states_before.median)} configurations"
            )
        for t in rrt:
            ours.append(
                f"{t.planner} {fmt_num(t.query.median)} s, {fmt_num(t.states_before.median)} configurations"
            )
        lines.append(
            "- The classic study: PRM creation ~5 s, reused-roadmap query ~0.9 s, ~4 "
            "configurations; RRT ~0.06 s, ~30 configurations. Here: " + "; ".join(ours) + "."
        )
        few = [t for t in rrt if t.states_before.median < 15]
        if few:
            step = (
                f"an extension range of {fmt_num(range_rad)} rad"
                if range_rad
                else "OMPL's default range (a fifth of the joint space's extent)"
            )
            lines.append(
                f"- The RRT paths have few configurations: with {step} each extension travels "
                "far (--range sets it); the classic ~30 came from small fixed steps. The "
                "configuration count measures the step rule, not path quality: compare the lengths."
            )
    return lines
