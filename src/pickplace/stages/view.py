"""The ``view`` stage: read and check the viewer's inputs and build the scene it shows."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from pickplace.errors import InputError
from pickplace.geometry import as_transform
from pickplace.stages._common import PathLike, WorkcellArg, load
from pickplace.stages._result import StageResult

__all__ = ["view_stage", "read_plan_trajectory"]


def read_plan_trajectory(path: PathLike, joint_names: list[str]) -> dict[str, Any]:
    """Read ``plan.json`` and check its timed trajectory against the robot's joints.

    Returns
    -------
    dict
        The plan's body (``joint_names``, ``trajectory.t`` (K,), ``trajectory.q`` (K, nq) ...).

    Raises
    ------
    InputError
        One line naming the file: missing, not JSON, no timed trajectory, times not increasing,
        non-finite values, or joints that are not the robot's.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: plan file not found (run 'pickplace plan' first)")
    try:
        plan = json.loads(p.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{p}: not valid JSON: {e}") from None
    try:
        names = [str(n) for n in plan["joint_names"]]
        t = np.asarray(plan["trajectory"]["t"], dtype=float)
        q = np.asarray(plan["trajectory"]["q"], dtype=float)
    except (TypeError, KeyError, ValueError):
        raise InputError(f"{p}: not a plan.json: needs joint_names, trajectory.t and trajectory.q") from None
    if sorted(names) != sorted(joint_names):
        raise InputError(f"{p}: the plan's joints {names} are not the robot's {joint_names}")
    if t.ndim != 1 or len(t) < 1 or q.shape != (len(t), len(names)):
        raise InputError(
            f"{p}: trajectory.q must be (samples, {len(names)}) beside trajectory.t, got {q.shape}"
        )
    if not (np.isfinite(t).all() and np.isfinite(q).all()) or np.any(np.diff(t) <= 0):
        raise InputError(f"{p}: trajectory times and joints must be finite, the times strictly increasing")
    return plan


def view_stage(
    workcell: WorkcellArg = None,
    plan: PathLike | None = None,
    detections: PathLike | None = None,
    handeye: PathLike | None = None,
    session: PathLike | None = None,
) -> StageResult:
    """``view``: the scene of a workcell and the results given (nothing is written).

    Parameters
    ----------
    workcell : str or path, optional
        Workcell YAML or shipped name (default ``ur5_table``).
    plan : path, optional
        ``plan.json`` (``pickplace plan``): its trajectory is animated, the tool path drawn.
    detections : path, optional
        ``detections.json`` (``pickplace detect``).
    handeye : path, optional
        ``handeye.yaml``: the calibrated camera pose, and the board mount for ``session``.
    session : path, optional
        A capture session folder: the board pose of every sample (FK + the tool->board mount).

    Returns
    -------
    StageResult
        ``result``: the :class:`~pickplace.view.scene.Scene`; ``lines``: what it holds.
    """
    from pickplace.view.scene import build_scene

    wc = load(workcell, check_home=False)
    warnings: list[str] = []
    body = None
    if plan is not None:
        body = read_plan_trajectory(plan, wc.robot.joint_names)
        made = body.get("workcell") if isinstance(body.get("workcell"), dict) else {}
        if made.get("name") not in (None, wc.name):
            warnings.append(f"{plan} was planned in workcell '{made.get('name')}', shown in '{wc.name}'")
        elif made.get("hash") not in (None, wc.hash()):
            warnings.append(f"{plan} was planned in another version of workcell '{wc.name}' (hash differs)")
    dets = None
    if detections is not None:
        from pickplace.vision.detect import read_detections

        dets = read_detections(detections)
        for i, d in enumerate(dets):
            try:
                as_transform(d["T_base_obj"], "T_base_obj")
            except ValueError as e:
                raise InputError(f"{detections}: entry {i} ('{d['name']}'): {e}") from None
    T_base_cam = T_tool_board = None
    if handeye is not None:
        from pickplace.calibration.handeye import read_handeye

        p = Path(handeye)
        if not p.is_file():
            raise InputError(f"{p}: hand-eye file not found (run 'pickplace calibrate handeye' first)")
        he = read_handeye(p)
        T_base_cam, T_tool_board = he.T_base_cam, he.T_tool_board
        for name, T in (("T_base_cam", T_base_cam), ("T_tool_board", T_tool_board)):
            try:
                if T is not None:
                    as_transform(T, name)
            except ValueError as e:
                raise InputError(f"{p}: {e}") from None
    sess = None
    if session is not None:
        from pickplace.calibration.session import read_session

        sess = read_session(session, check_images=False)
        if not sess.samples:
            raise InputError(f"{session}: the session has no samples")
    scene = build_scene(wc, body, dets, T_base_cam, sess, T_tool_board)
    return StageResult({}, (scene.summary(),), tuple(warnings), result=scene)
