"""The ``roadmap build`` stage: a PRM roadmap of a workcell, built once and stored."""

from __future__ import annotations

from pathlib import Path

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, guard_output, load, positive, workcell_input
from pickplace.stages._result import StageResult

__all__ = ["roadmap_build_stage"]


def roadmap_build_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    time_s: float | None = None,
    milestones: int | None = None,
    *,
    k: int = 10,
    lazy: bool = False,
    seed: int = 0,
) -> StageResult:
    """``roadmap build``: build a PRM roadmap of a workcell -> ``roadmap.npz``.

    Parameters
    ----------
    out : path
        The roadmap file to write (``.npz``); refused up front when it is the workcell file.
    workcell : str or path, optional
        Workcell YAML or shipped name.
    time_s : float, optional
        Build for this many seconds.
    milestones : int, optional
        Build until this many milestones (one of ``time_s`` and ``milestones`` is needed).
    k : int
        Edges tried per milestone (nearest neighbours), >= 1.
    lazy : bool
        Store edges unchecked; they are checked on first use.
    seed : int
        Random seed.

    Returns
    -------
    StageResult
        ``outputs["roadmap"]``; ``result``: the :class:`~pickplace.planning.roadmap.Roadmap`.
    """
    from pickplace.planning.roadmap import RoadmapOptions, build_roadmap

    if time_s is None and milestones is None:
        raise InputError("roadmap build: give `time_s` SEC or `milestones` N")
    if time_s is not None:
        positive("time_s", time_s)
    if milestones is not None and milestones < 1:
        raise InputError(f"`milestones`: must be at least 1, got {milestones}")
    if k < 1:
        raise InputError(f"`k`: must be at least 1, got {k}")
    wc = load(workcell)
    out = guard_output(out, workcell_input(wc))
    rm = build_roadmap(wc, time_s, milestones, RoadmapOptions(k_neighbors=k, lazy=lazy, seed=seed))
    path = rm.save(out)
    st = rm.stats()
    line = (
        f"roadmap of {wc.name}: {st['vertices']} milestones, {st['edges']} edges "
        f"({st['edges_valid']} free, {st['edges_blocked']} blocked, {st['edges_uncertain']} unchecked) "
        f"in {rm.header['build_s']:.2f} s -> {out}"
    )
    return StageResult({"roadmap": Path(path)}, (line,), (), rm)
