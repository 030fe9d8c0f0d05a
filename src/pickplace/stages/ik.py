"""The ``ik`` stage: joint configurations for a tool pose, or why there are none."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, guard_output, load, positive, workcell_input
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    import numpy as np

    from pickplace.ik import IKOptions
    from pickplace.robot import Robot

__all__ = ["ik_stage", "merge_ik_solutions"]


def merge_ik_solutions(
    first: np.ndarray | None, others: Sequence[np.ndarray], seed: np.ndarray | None, tol_rad: float = 1e-2
) -> list[np.ndarray]:
    """One list of distinct IK solutions: ``first`` (when new) ahead of ``others``, nearest the seed first.

    Parameters
    ----------
    first : ndarray, shape (nq,), optional
        The seeded solution (None when it failed).
    others : sequence of ndarray, shape (nq,)
        Solutions from the multi-start search.
    seed : ndarray, shape (nq,), optional
        Sort by L1 distance to it when given.
    tol_rad : float
        Two solutions closer than this in every joint are the same.

    Returns
    -------
    list of ndarray
    """
    import numpy as np

    sols = list(others)
    if first is not None and not any(np.abs(first - s).max() < tol_rad for s in sols):
        sols.insert(0, first)
    if seed is not None:
        sols.sort(key=lambda s: float(np.abs(s - seed).sum()))
    return sols


def _fmt_q(names: list[str], q: np.ndarray) -> str:
    import numpy as np

    return "  ".join(f"{n}={v:+.5f} rad ({np.degrees(v):+.2f} deg)" for n, v in zip(names, q, strict=True))


def _seed(seed_q: str | Sequence[float] | None, home: np.ndarray, robot: Robot) -> np.ndarray | None:
    import numpy as np

    if seed_q is None or (isinstance(seed_q, str) and seed_q.strip().lower() == "none"):
        return None
    if isinstance(seed_q, str) and seed_q.strip().lower() == "home":
        return home.copy()
    if isinstance(seed_q, str):
        raise InputError(f"`seed_q`: expected joint values, 'home' or 'none', got '{seed_q}'")
    q = np.asarray(seed_q, dtype=float).reshape(-1)
    if q.size != robot.nq or not np.isfinite(q).all():
        raise InputError(f"`seed_q`: expected {robot.nq} finite joint values, got {q.size}")
    bad = robot.limit_violations(q)
    if bad:
        raise InputError(f"`seed_q`: outside the joint limits: {'; '.join(bad)}")
    return q


def ik_stage(
    pose: Sequence[float],
    workcell: WorkcellArg = None,
    *,
    degrees: bool = True,
    frame: str = "base",
    seed_q: str | Sequence[float] | None = "home",
    all_solutions: bool = False,
    position_only: bool = False,
    tol_mm: float = 0.1,
    tol_deg: float = 0.01,
    collision: bool = True,
    time_s: float | None = None,
    out: PathLike | None = None,
) -> StageResult:
    """``ik``: inverse kinematics of the workcell robot's tool frame (-> ``ik.json`` when solved).

    Parameters
    ----------
    pose : sequence of 6 float
        ``x y z roll pitch yaw``: metres, and degrees unless ``degrees`` is False (URDF roll-pitch-yaw).
    workcell : str or path, optional
        Workcell YAML or shipped name.
    degrees : bool
        The pose's angles are in degrees.
    frame : {"base", "world"}
        Frame the pose is given in.
    seed_q : "home", "none" or sequence of float
        Seed configuration (radians, joint order).
    all_solutions : bool
        List every distinct solution found (:func:`merge_ik_solutions`).
    position_only : bool
        Solve for the position alone.
    tol_mm, tol_deg : float
        Position and orientation tolerances, > 0.
    collision : bool
        Reject configurations in collision.
    time_s : float, optional
        Time limit, CPU seconds (default 0.03 for one solution, 0.3 for all).
    out : path, optional
        Also write the result as JSON (only when solved; a failure never replaces an earlier file).

    Returns
    -------
    StageResult
        ``ok`` False when there is no solution; ``result``: the JSON record (a dict).
    """
    import numpy as np

    from pickplace.geometry import R_to_rpy, invert, pose_to_T
    from pickplace.ik import IKOptions, pose_errors, solve_ik, solve_ik_all
    from pickplace.io import atomic_write_json, provenance

    if not (tol_mm > 0 and tol_deg > 0):
        raise InputError("`tol_mm` and `tol_deg` must be positive")
    if time_s is not None:
        positive("time_s", time_s)
    if frame not in ("base", "world"):
        raise InputError(f"`frame`: 'base' or 'world', got '{frame}'")
    v = np.asarray(pose, dtype=float).reshape(-1)
    if v.size != 6 or not np.isfinite(v).all():
        raise InputError(f"`pose`: expected 6 finite numbers (x y z roll pitch yaw), got {v.size}")
    wc = load(workcell)
    if out is not None:
        out = guard_output(out, workcell_input(wc))
    r = wc.robot
    T = pose_to_T(v[:3], np.radians(v[3:]) if degrees else v[3:])
    if frame == "world":
        T = invert(wc.T_world_base) @ T
    seed = _seed(seed_q, wc.home, r)
    opts: IKOptions = IKOptions(
        pos_tol_m=tol_mm / 1000.0,
        rot_tol_deg=tol_deg,
        position_only=position_only,
        check_collision=collision,
        time_limit_s=time_s if (time_s and not all_solutions) else 0.03,
    )
    lines = [
        f"robot {r.name}: {r.nq} joints {r.joint_names}, tool frame on '{r.tool_link}'",
        f"target (base frame): xyz {np.round(T[:3, 3], 4).tolist()} m, rpy "
        f"{np.round(np.degrees(R_to_rpy(T[:3, :3])), 3).tolist()} deg"
        f"{' (position only)' if position_only else ''}",
    ]
    record: dict[str, Any] = {
        "workcell": str(wc.path),
        "robot": r.name,
        "joint_names": r.joint_names,
        "T_base_tool": T,
        "options": opts.to_dict(),
    }
    res = solve_ik(r, T, q_seed=seed, options=opts)
    record["result"] = res.to_dict()
    if all_solutions:
        found = solve_ik_all(r, T, options=opts, q_ref=seed, time_s=time_s or 0.3)
        sols = merge_ik_solutions(res.q if res.success else None, found, seed)
        record["solutions"] = [s.tolist() for s in sols]
        if sols:
            lines.append(
                f"{len(sols)} distinct solution(s) found"
                + (", nearest the seed first" if seed is not None else "")
            )
            for i, s in enumerate(sols):
                pe, re = pose_errors(r, s, T)
                lines.append(f"  [{i}] {_fmt_q(r.joint_names, s)}")
                lines.append(
                    f"      error {pe * 1000:.4f} mm, {re:.4f} deg"
                    + (f", {np.abs(s - seed).sum():.3f} rad from the seed" if seed is not None else "")
                )
    if not res.success and not (all_solutions and record.get("solutions")):
        lines.append(f"no solution: {res.reason}: {res.message}")
        if out is not None:
            lines.append(f"{out} not written (no solution)")
        return StageResult({}, tuple(lines), (), record, ok=False)
    outputs: dict[str, Path] = {}
    if out is not None:
        record["provenance"] = provenance({"workcell": wc.path} if wc.path else None)
        outputs["ik"] = atomic_write_json(out, record)
    if not all_solutions:
        pe, re = pose_errors(r, res.q, T)
        lines.append(
            f"solution ({res.iterations} iterations, {res.restarts_used} restarts, "
            f"{res.time_s * 1000:.2f} ms): error {pe * 1000:.4f} mm, {re:.4f} deg"
        )
        lines += [
            f"  {n:24s} {val:+.6f} rad  {np.degrees(val):+9.3f} deg"
            for n, val in zip(r.joint_names, res.q, strict=True)
        ]
    return StageResult(outputs, tuple(lines), (), record)
