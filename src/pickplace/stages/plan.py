"""The ``plan`` stage: a checked pick-and-place trajectory from detections, as JSON and CSV."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.stages._common import PathLike, WorkcellArg, guard_output, load, positive, workcell_input
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    from pickplace.planning.task import PickPlacePlan

__all__ = ["plan_stage", "plan_csv_text"]


def plan_csv_text(plan: PickPlacePlan) -> str:
    """The timed trajectory as CSV text: a header ``t,<joint names>``, one row per sample.

    Parameters
    ----------
    plan : PickPlacePlan

    Returns
    -------
    str
        Times in seconds (4 decimals), joints in radians (6 decimals).
    """
    rows = ["t," + ",".join(plan.joint_names)]
    rows += [f"{t:.4f}," + ",".join(f"{v:.6f}" for v in q) for t, q in zip(plan.t, plan.q, strict=True)]
    return "\n".join(rows) + "\n"


def plan_stage(
    detections: PathLike,
    object_name: str,
    place: str,
    out: PathLike,
    workcell: WorkcellArg = None,
    *,
    planner: str | None = None,
    roadmap: PathLike | None = None,
    time_s: float = 2.0,
    seed: int = 0,
    csv: PathLike | None = None,
) -> StageResult:
    """``plan``: plan a pick-and-place (home, grasp, lift, place, home) -> ``plan.json`` (+ CSV).

    Parameters
    ----------
    detections : path
        ``detections.json`` (name, ``T_base_obj`` per object).
    object_name : str
        The object to pick: ``name`` (its best-scored detection) or ``name#k`` (detected instance k).
    place : str
        The place target (one of the workcell's places).
    out : path
        ``plan.json`` to write; refused before planning when it is an input.
    workcell : str or path, optional
        Workcell YAML or shipped name.
    planner : str, optional
        Free-space planner (default ``prm`` with a roadmap, else ``auto``: RRT-Connect and LBKPIECE1
        taking turns).
    roadmap : path, optional
        A stored roadmap (``roadmap build``) for the prm planner.
    time_s : float
        Time limit per free-space segment, seconds.
    seed : int
        Random seed.
    csv : path, optional
        Also write the timed trajectory as CSV (:func:`plan_csv_text`).

    Returns
    -------
    StageResult
        ``outputs``: ``plan`` (+ ``csv``); ``result``: the
        :class:`~pickplace.planning.task.PickPlacePlan`. Nothing is written unless every segment passed
        its dense collision check.
    """
    from pickplace.io import atomic_write_json, atomic_write_text, provenance
    from pickplace.planning.roadmap import Roadmap
    from pickplace.planning.task import TaskOptions, load_detections, plan_pick_place

    positive("time_s", time_s)
    wc = load(workcell)
    inputs = [Path(detections), *([Path(roadmap)] if roadmap else []), *workcell_input(wc)]
    out = guard_output(out, inputs)
    if csv is not None:
        csv = guard_output(csv, [*inputs, out])
    dets = load_detections(detections)
    rm = Roadmap.load(roadmap, wc) if roadmap else None
    planner = planner or ("prm" if rm is not None else "auto")
    plan = plan_pick_place(
        wc, dets, object_name, place, planner, rm, TaskOptions(planner=planner, time_s=time_s, seed=seed)
    )
    d = plan.to_dict()
    d["provenance"] = provenance({"detections": detections, **({"roadmap": roadmap} if roadmap else {})})
    d["workcell"] = {"name": wc.name, "hash": wc.hash()}
    # outputs only after every segment passed its dense check (plan_pick_place raises otherwise)
    text = plan_csv_text(plan) if csv is not None else None
    outputs = {"plan": atomic_write_json(out, d)}
    if csv is not None:
        outputs["csv"] = atomic_write_text(csv, text)
    segs = ", ".join(f"{s.name} {len(s.waypoints)}" for s in plan.segments)
    line = (
        f"plan {object_name} -> {place}: grasp {plan.grasp['name']}, "
        f"{len(plan.segments)} segments "
        f"({segs}), {plan.length_rad:.2f} rad, planned in {plan.plan_s:.2f} s, trajectory "
        f"{plan.duration_s:.1f} s at dt {plan.dt} s -> {out}"
    )
    return StageResult(outputs, (line,), (), plan)
