"""Hand-eye from capture sessions: the board found in every sample's images, and the session's own facts
checked before the (slow) detection — its board against the workcell's marker and the stereo file, its
joints against the robot, its pose convention against the board motions, its setup against the one asked
for — plus the kinematics check (FK of the recorded joints against the recorded tool poses).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.handeye_model import SETUPS, _Data, board_poses_from_observations
from pickplace.camera import Camera, StereoRig
from pickplace.errors import InputError
from pickplace.geometry import rotation_error_deg

if TYPE_CHECKING:
    from pickplace.calibration.board_spec import BoardSpec
    from pickplace.calibration.handeye import SampleObservation
    from pickplace.calibration.session import CaptureSession
    from pickplace.robot import Robot
    from pickplace.workcell import Workcell

__all__ = [
    "observations_from_session",
    "kinematics_check",
    "check_session_board",
    "check_session_joints",
    "check_session_convention",
]


def observations_from_session(
    session: CaptureSession | str | Path,
    rig: StereoRig | Camera,
    pattern: tuple[int, int] | BoardSpec,
    joint_names: Sequence[str] | None = None,
) -> list[SampleObservation]:
    """Detect the board in every sample of a capture session.

    Parameters
    ----------
    session : CaptureSession or path
        A session read by :func:`pickplace.calibration.session.read_session` (or its folder).
    rig : StereoRig or Camera
        Only its image size is checked here (and the pair's corner order by the rig's epipolar
        geometry); a mono session takes the one camera.
    pattern : tuple of int or BoardSpec
        ``(cols, rows)`` inner corners of a chessboard, or the board's spec: a ChArUco board gives each
        image's identified corners with their ids (``SampleObservation.ids_left`` / ``ids_right``).
    joint_names : sequence of str, optional
        The robot's joint order; the session's joints are reordered to it (InputError on a mismatch;
        in a pose session a mismatch only drops the joints: the poses do not need the robot model).

    Returns
    -------
    list of SampleObservation

    Raises
    ------
    InputError
        Images of another size than the camera file; a ChArUco board of which no image shows a corner
        (naming the dictionary the images show, when one does).
    """
    from pickplace.calibration.board import consistent_pair_order, detect_board
    from pickplace.calibration.board_spec import BoardSpec
    from pickplace.calibration.handeye import SampleObservation
    from pickplace.calibration.session import read_session

    if isinstance(session, str | Path):
        session = read_session(session)
    try:
        perm = _joint_permutation(session, joint_names)
    except InputError:
        if not getattr(session, "has_poses", False):
            raise
        perm = np.zeros(0, dtype=int)  # joints of another robot: the recorded poses are used
    # a size mismatch is bad input: check one image before the (slow) detection of all of them
    what = "stereo file" if isinstance(rig, StereoRig) else "camera file"
    if session.samples:
        first = cv2.imread(str(session.samples[0].left_path), cv2.IMREAD_GRAYSCALE)
        if first is not None and (first.shape[1], first.shape[0]) != tuple(rig.image_size):
            raise InputError(
                f"{session.samples[0].left_path}: image is {first.shape[1]}x{first.shape[0]} "
                f"but the {what} is for {rig.image_size[0]}x{rig.image_size[1]} — use "
                "the calibration of this camera at this resolution"
            )

    def detect(side: str, p: Path) -> tuple[Any, str | None]:
        img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
        if img is None:
            return None, f"cannot read {side} image {p}"
        h, w = img.shape[:2]
        if (w, h) != tuple(rig.image_size):
            return None, f"{side} image is {w}x{h}, the {what} is for {rig.image_size[0]}x{rig.image_size[1]}"
        if charuco:
            bp = detect_board_points(img, spec)  # type: ignore[arg-type]
            if bp is None or len(bp) == 0:
                seen = "" if bp is None else f" ({bp.markers} markers, no corner between them)"
                return None, f"board not found in {side} image{seen}"
            return bp, None
        det = detect_board(img, chess)
        return det, None if det is not None else f"board not found in {side} image"

    from concurrent.futures import ThreadPoolExecutor

    from pickplace.calibration.board_spec import detect_board_points

    spec = pattern if isinstance(pattern, BoardSpec) else None
    charuco = spec is not None and spec.kind == "charuco"
    chess = spec.inner if spec is not None else tuple(pattern)  # type: ignore[arg-type]
    stereo = isinstance(rig, StereoRig)
    sides = (("left", "left_path"), ("right", "right_path")) if stereo else (("the", "left_path"),)
    jobs = [(side, getattr(smp, attr)) for smp in session.samples for side, attr in sides]
    with ThreadPoolExecutor() as ex:  # OpenCV's detectors release the GIL
        found = list(ex.map(lambda a: detect(*a), jobs))
    if charuco and found and all(det is None for det, _ in found):
        _no_board_seen(session, spec, [p for _, p in jobs])  # type: ignore[arg-type]
    out = []
    for k, smp in enumerate(session.samples):
        q = np.asarray(smp.q, dtype=float)[perm]
        T_bt = getattr(smp, "T_base_tool", None)
        if charuco:
            dets = found[2 * k : 2 * k + 2] if stereo else found[k : k + 1]
            problem = next((p for _, p in dets if p), None)
            bl = dets[0][0]
            br = dets[1][0] if stereo else None
            out.append(
                SampleObservation(
                    int(smp.index),
                    q,
                    None if bl is None else bl.uv,
                    None if br is None else br.uv,
                    problem,
                    T_bt,
                    ids_left=None if bl is None else bl.ids,
                    ids_right=None if br is None else br.ids,
                )
            )
            continue
        if not stereo:
            dl, pl = found[k]
            uv_l = None if dl is None else np.asarray(dl.corners, float).reshape(-1, 2)
            T_bt = getattr(smp, "T_base_tool", None)
            out.append(SampleObservation(int(smp.index), q, uv_l, None, pl, T_bt))
            continue
        (dl, pl), (dr, pr) = found[2 * k], found[2 * k + 1]
        problem = pl or pr
        uv_l = None if dl is None else np.asarray(dl.corners, float).reshape(-1, 2)
        uv_r = None if dr is None else np.asarray(dr.corners, float).reshape(-1, 2)
        if dl is not None and dr is not None:
            # corner k must be the same board corner in both images
            uv_r = np.asarray(consistent_pair_order(dl, dr, rig.fundamental()).corners, float).reshape(-1, 2)
        T_bt = getattr(smp, "T_base_tool", None)
        out.append(SampleObservation(int(smp.index), q, uv_l, uv_r, problem, T_bt))
    return out


def _no_board_seen(session: CaptureSession, spec: BoardSpec, images: Sequence[Path]) -> None:
    """Raise the one line for a ChArUco session none of whose images shows a corner of the board."""
    from pickplace.calibration.mono import _dictionary_hint

    sfile = _session_file(session, "session.yaml")
    hint = _dictionary_hint(list(images), spec)
    if hint:
        raise InputError(
            f"{sfile}: board {spec.text()}: no {spec.dictionary} board corner in {len(images)} images, but "
            f"the images show {hint} markers — record the board's dictionary in session.yaml "
            "(or give `board`)"
        )
    raise InputError(
        f"{sfile}: board {spec.text()}: not found in any of {len(images)} images — check the board "
        "spec (squares, dictionary) the session records"
    )


def _joint_permutation(session: CaptureSession, joint_names: Sequence[str] | None) -> NDArray[np.int64]:
    names = list(getattr(session, "joint_names", None) or [])
    if joint_names is None or not names:
        return np.arange(len(session.samples[0].q) if session.samples else 0)
    missing = [n for n in joint_names if n not in names]
    if missing or len(names) != len(joint_names):
        where = getattr(session, "path", "session")
        raise InputError(
            f"{where}: session joints {names} do not match the robot's {list(joint_names)} "
            "— pass the robot the session was recorded with (`robot`)"
        )
    return np.array([names.index(n) for n in joint_names])


def kinematics_check(
    obs: Sequence[SampleObservation], robot: Robot | None, note: str | None = None
) -> dict[str, Any]:
    """FK of the recorded joints against the recorded tool poses: the kinematic error, apart from the
    camera's.

    Parameters
    ----------
    obs : sequence of SampleObservation
        Samples with joints (robot order) and ``T_base_tool``.
    robot : Robot or None
        The model; None when there is none for the session's joints.
    note : str, optional
        Why no comparison is possible (overrides the default reasons).

    Returns
    -------
    dict
        ``available`` (bool), ``note``; when available also ``n``, ``rms_mm``, ``max_mm``,
        ``rms_deg``, ``max_deg`` (FK tool pose minus recorded, per sample: position distance and
        rotation angle).
    """
    both = [
        o
        for o in obs
        if o.T_base_tool is not None and o.q is not None and np.asarray(o.q).size > 0 and robot is not None
    ]
    if note is None and not both:
        has_pose = any(o.T_base_tool is not None for o in obs)
        note = (
            "poses only: without joints and a robot model the kinematic error cannot be told from the "
            "camera error (both are in the residuals)"
            if has_pose
            else "joints only: T_base_tool is FK of the model, its error is inside the residuals"
        )
    if note is not None or robot is None:
        return {"available": False, "note": note}
    dm, dd = [], []
    for o in both:
        T_fk = robot.fk_tool(robot.check_q(o.q))
        dm.append(1000 * float(np.linalg.norm(T_fk[:3, 3] - np.asarray(o.T_base_tool)[:3, 3])))
        dd.append(rotation_error_deg(T_fk, o.T_base_tool))
    dm_, dd_ = np.array(dm), np.array(dd)
    return {
        "available": True,
        "note": "FK of the recorded joints minus the recorded tool pose: the kinematic model's error "
        "(the hand-eye residuals hold the camera's)",
        "n": len(both),
        "rms_mm": round(float(np.sqrt(np.mean(dm_**2))), 5),
        "max_mm": round(float(dm_.max()), 5),
        "rms_deg": round(float(np.sqrt(np.mean(dd_**2))), 6),
        "max_deg": round(float(dd_.max()), 6),
    }


def _session_file(session: CaptureSession, name: str) -> str:
    return str(session.path / name) if session.path is not None else f"the session's {name}"


def check_session_board(
    session: CaptureSession,
    workcell: Workcell,
    rig: StereoRig | None = None,
    stereo_name: str = "the stereo file",
) -> None:
    """Refuse a session whose board differs from the workcell's marker or from the stereo file's board.

    Parameters
    ----------
    session : CaptureSession
        Its ``session.yaml`` records the board (cols, rows, square_m) the images show.
    workcell : Workcell
        Its ``marker`` gives the mount; its board must be the session's.
    rig : StereoRig, optional
        When its file records the calibration board (``board: {cols, rows, square}``, as
        :func:`pickplace.calibration.stereo_io.write_stereo_calibration` writes it), the square sizes must
        agree to 0.5 %: the baseline, so every triangulated distance, is in the unit of that square.
    stereo_name : str
        The stereo file's name for the message.

    Raises
    ------
    InputError
        Naming both files and both values.
    """
    sfile = _session_file(session, "session.yaml")
    m = workcell.marker
    charuco = session.board is not None or (m is not None and m.is_charuco)
    if m is not None and charuco and _board_differs(m.spec, session.board_spec):
        wfile = workcell.path or f"workcell {workcell.name}"
        raise InputError(
            f"{sfile}: board {session.board_spec.text()}, but {wfile} has marker {m.spec.text()} — the "
            "session was recorded with another board: use the session's workcell or correct its marker "
            "section"
        )
    if m is not None and (
        (m.cols, m.rows) != session.pattern or abs(m.square_m - session.square_m) > 1e-3 * session.square_m
    ):
        wfile = workcell.path or f"workcell {workcell.name}"
        raise InputError(
            f"{sfile}: board {session.cols}x{session.rows}, square {session.square_m:g} m, but {wfile} "
            f"has marker {m.cols}x{m.rows}, square {m.square_m:g} m — the session was recorded with "
            "another board: use the session's workcell or correct its marker section"
        )
    board = (rig.extra.get("board") if rig is not None else None) or {}
    sq = board.get("square") if isinstance(board, dict) else None
    if isinstance(sq, int | float) and sq > 0 and abs(sq - session.square_m) > 5e-3 * session.square_m:
        raise InputError(
            f"{stereo_name}: calibrated with square {sq:g} (board: square) but {sfile} records "
            f"square_m {session.square_m:g} m — the stereo baseline is in the unit of its square: "
            "recalibrate the stereo rig with the board's square size in metres"
        )


def _board_differs(a: BoardSpec, b: BoardSpec) -> bool:
    def rel(x: float | None, y: float | None) -> bool:
        return (x is None) != (y is None) or (x is not None and abs(x - y) > 1e-3 * y)  # type: ignore[operator]

    return (
        (a.kind, a.cols, a.rows, a.dictionary, a.legacy) != (b.kind, b.cols, b.rows, b.dictionary, b.legacy)
        or rel(a.square_m, b.square_m)
        or rel(a.marker_m, b.marker_m)
    )


def check_session_joints(session: CaptureSession, robot: Robot) -> None:
    """Refuse joint values outside the robot's limits (or beyond 2 pi: degrees) in a session.

    Raises
    ------
    InputError
        Naming ``samples.csv``, the sample, the joint and its value, with "degrees? the file must hold
        radians".
    """
    names = list(session.joint_names)
    if sorted(names) != sorted(robot.joint_names):
        return  # reported by observations_from_session, with the robot to use
    perm = [names.index(n) for n in robot.joint_names]
    tol = 1e-6
    for k, smp in enumerate(session.samples):
        q = np.asarray(smp.q, dtype=float)[perm]
        for j, (v, lo, hi) in enumerate(zip(q, robot.lower, robot.upper, strict=True)):
            if v < lo - tol or v > hi + tol:
                raise InputError(
                    f"{_session_file(session, 'samples.csv')} (row {k + 1}, sample {smp.index}): joint "
                    f"{robot.joint_names[j]} = {v:g} is outside the limits [{lo:.4f}, {hi:.4f}] rad of "
                    f"robot {robot.name} — degrees? the file must hold radians"
                )


def check_session_convention(
    session: CaptureSession, d: _Data, setup: str = "eye_to_hand"
) -> list[dict[str, Any]]:
    """Refuse a pose session whose stated convention does not fit the board motions the camera saw.

    The recorded numbers of the usable samples are read under every convention of the same width
    (both units); the rotation angle and screw pitch of the relative motions between every pair of
    samples, invariant to the unknown hand-eye transform, are compared with those of the triangulated
    board poses (:func:`pickplace.calibration.pose_conventions.check_convention_fit`).

    Returns
    -------
    list of dict
        ``{name, rot_deg, pitch_mm}`` per candidate, best first (empty for a joint session).

    Raises
    ------
    InputError
        Naming ``samples.csv``, the stated convention and the one that fits.
    """
    from pickplace.calibration.pose_conventions import check_convention_fit

    if not session.has_poses:
        return []
    by_index = {s.index: s for s in session.samples}
    vals = np.stack([np.asarray(by_index[int(i)].pose, float) for i in d.index])
    fits = check_convention_fit(
        vals,
        session.pose_convention,
        board_poses_from_observations(d),
        _session_file(session, "samples.csv"),
        setup,
    )
    return [{"name": f.name, "rot_deg": round(f.rot_deg, 4), "pitch_mm": round(f.pitch_mm, 3)} for f in fits]


def _resolve_setup(setup: str | None, session: CaptureSession | None) -> str:
    """The setup asked for, checked against the one the session recorded."""
    recorded = getattr(session, "setup", None) if session is not None else None
    if setup is not None and setup not in SETUPS:
        raise InputError(f"`setup` {setup}: use {' or '.join(SETUPS)}")
    if setup is not None and recorded is not None and setup != recorded:
        raise InputError(
            f"{_session_file(session, 'session.yaml')}: the session was recorded {recorded}, "  # type: ignore[arg-type]
            f"not {setup} — give `setup` {recorded} (or record the session again)"
        )
    return setup or recorded or "eye-to-hand"
