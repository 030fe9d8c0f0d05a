"""The ``calibrate`` stages: stereo rig, calibration poses and hand-eye, from files to files."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, guard_output, load, need_dir, positive
from pickplace.stages._result import StageCheckFailed, StageResult

if TYPE_CHECKING:
    import numpy as np

    from pickplace.calibration.stereo import StereoCalibOptions

__all__ = [
    "calibrate_verify_stage",
    "calibrate_stereo_stage",
    "plan_poses_stage",
    "calibrate_handeye_stage",
    "read_marker_in_tool",
    "session_images_digest",
]


def calibrate_stereo_stage(
    images: PathLike,
    square: float | None,
    out: PathLike,
    board: tuple[int, int] | str | None = None,
    *,
    report: PathLike | None = None,
    ros: PathLike | None = None,
    options: StereoCalibOptions | None = None,
    force: bool = False,
) -> StageResult:
    """``calibrate stereo``: chessboard image pairs -> ``stereo.yaml`` (+ report, ROS camera_info).

    Parameters
    ----------
    images : path
        Folder of image pairs (``left/*`` + ``right/*`` by name, or ``leftNN.*`` + ``rightNN.*``).
    square : float
        Square size, metres.
    out : path
        The ``stereo.yaml`` to write; refused up front when it is the image folder or lies inside it.
    board : (int, int), str or None
        Inner corners (cols, rows); None finds it; or a board spec string (``charuco:11x8:0.030:0.022:
        DICT_5X5_100``: a ChArUco board, whose pairs count with the corners both images identify;
        ``square`` may then be None).
    report : path, optional
        Also write a Markdown report (PNG figures beside it).
    ros : path, optional
        Also write ROS camera_info files ``ros/left.yaml``, ``ros/right.yaml``.
    options : StereoCalibOptions, optional
    force : bool
        Write ``stereo.yaml`` even when a check fails (the result then has ``ok`` False).

    Returns
    -------
    StageResult
        ``outputs``: ``stereo`` (+ ``report``, ``ros_left``, ``ros_right``); ``result``: the
        :class:`~pickplace.calibration.stereo.StereoCalibration`.

    Raises
    ------
    CheckFailed
        A check failed and ``force`` is False; nothing but the report is written.
    """
    from pickplace.calibration.stereo import calibrate_stereo
    from pickplace.calibration.stereo_io import write_stereo_calibration
    from pickplace.calibration.stereo_report import write_stereo_report

    spec = None
    if isinstance(board, str):
        from pickplace.calibration.board_spec import parse_board_spec

        spec = parse_board_spec(board, square)
        if spec.kind == "chessboard":
            board, square, spec = spec.inner, spec.square_m if square is None else square, None
        else:
            square = spec.square_m
    if square is None:
        raise InputError("`square`: give the square size (metres), or a board spec that carries it")
    positive("square", square)
    images = need_dir("images", images)
    out = guard_output(out, [images])
    if report is not None:
        guard_output(report, [images, out])
    if ros is not None:
        guard_output(Path(ros) / "left.yaml", [images, out])
    if spec is not None:
        from pickplace.calibration.stereo_charuco import calibrate_stereo_board

        s = calibrate_stereo_board(images, spec, options)
    else:
        s = calibrate_stereo(images, board, square, options)
    w, h = s.image_size
    lines = [
        f"board {s.board[0]}x{s.board[1]}, {w}x{h} images, {len(s.views_used())}/{len(s.views)} pairs used",
        f"  mono RMS  left {s.rms_left:.3f} px, right {s.rms_right:.3f} px",
    ]
    joint = "" if s.rms_stereo_joint is None else f"; joint refinement {s.rms_stereo_joint:.3f} px"
    lines += [
        f"  stereo RMS (intrinsics fixed) {s.rms_stereo:.3f} px{joint}",
        f"  epipolar {s.epipolar_px:.3f} px per image, rectified rows {s.row_alignment_px:.3f} px",
        f"  square size {s.square_size:.6g} ({s.square_rel_err * 100:+.3f} % of {s.square:g}), "
        f"baseline {s.rig.baseline:.6g}",
    ]
    lines += [f"  not used: {v.name}: {v.reason}" for v in s.views_rejected()]
    outputs: dict[str, Path] = {}
    if report is not None:
        outputs["report"] = rp = write_stereo_report(report, s)
        lines.append(f"report    {rp}")
    if s.errors and not force:
        raise StageCheckFailed(
            f"{'; '.join(s.errors)} — {out} not written (`force` writes it anyway)",
            StageResult(outputs, tuple(lines), tuple(s.warnings), s, ok=False),
        )
    files = write_stereo_calibration(out, s, ros_dir=ros, inputs={"images": str(images)})
    for role, f in zip(("stereo", "ros_left", "ros_right"), files, strict=False):
        outputs[role] = Path(f)
    lines += [f"wrote     {f}" for f in files]
    return StageResult(outputs, tuple(lines), tuple(s.warnings), s, ok=not s.errors)


def plan_poses_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    n: int = 20,
    seed: int = 0,
    *,
    max_tilt_deg: float = 45.0,
    margin_px: float = 20.0,
    setup: str = "eye-to-hand",
    nominal: PathLike | None = None,
) -> StageResult:
    """``calibrate plan-poses``: robot poses for a hand-eye capture session -> ``poses.csv``.

    ``setup`` eye-in-hand: poses from which the rig on the tool sees the fixed board; ``nominal`` is a
    YAML file with the nominal ``T_tool_cam`` and ``T_base_board`` (4x4, metres).

    Parameters
    ----------
    out : path
        The CSV to write (a header of joint names, radians).
    workcell : str or path, optional
        Workcell YAML or shipped name.
    n : int
        Number of poses.
    seed : int
        Random seed.
    max_tilt_deg : float
        Largest board tilt from the line of sight.
    margin_px : float
        Board margin inside both images, pixels.

    Returns
    -------
    StageResult
        ``outputs["poses"]``; ``result``: the :class:`~pickplace.calibration.poses.PosePlan`.
    """
    from pickplace.calibration.poses import PosePlanOptions, plan_calibration_poses, write_poses_csv
    from pickplace.stages._common import workcell_input

    wc = load(workcell, check_home=False)
    out = guard_output(out, workcell_input(wc) + ([Path(nominal)] if nominal else []))
    kw = {}
    if setup == "eye-in-hand":
        if nominal is None:
            raise InputError(
                "plan-poses eye-in-hand: give `nominal`, a YAML with T_tool_cam and T_base_board"
            )
        kw = {"T_tool_cam": _read_T(nominal, "T_tool_cam"), "T_base_board": _read_T(nominal, "T_base_board")}
    elif nominal is not None:
        raise InputError("`nominal`: only for `setup` eye-in-hand")
    plan = plan_calibration_poses(
        wc, n, seed, PosePlanOptions(max_tilt_deg=max_tilt_deg, margin_px=margin_px), setup=setup, **kw
    )
    path = write_poses_csv(out, plan)
    i = plan.info
    lines = (
        f"{len(plan.q)} poses from {i['candidates']} feasible candidates ({i['tried']} tried); tool "
        f"rotations span {i['rotation_spread_deg']:.0f} deg; tour {i['tour_length_rad']:.1f} rad",
        f"wrote {out}",
    )
    return StageResult({"poses": Path(path)}, lines, (), plan)


def _read_T(path: PathLike, key: str) -> np.ndarray:
    """A rigid 4x4 ``key`` from a YAML file (one line naming the file when missing or not rigid)."""
    from pickplace.geometry import as_transform
    from pickplace.io import read_yaml

    d = read_yaml(path)
    if not isinstance(d, dict) or key not in d:
        raise InputError(f"{path}: needs {key}: a 4x4 matrix (nested lists, metres)")
    try:
        return as_transform(d[key], f"{path}: {key}")
    except ValueError as e:
        raise InputError(str(e)) from None


def read_marker_in_tool(path: PathLike) -> np.ndarray:
    """A 4x4 ``T_tool_board`` from a YAML file (``T_tool_board:`` nested lists or 16 numbers).

    Parameters
    ----------
    path : path
        The YAML file.

    Returns
    -------
    ndarray, shape (4, 4)
        A rigid transform (rotation block orthonormal with det +1, last row 0 0 0 1).

    Raises
    ------
    InputError
        Naming the file, when the matrix is missing, of the wrong size or not rigid.
    """
    import numpy as np

    from pickplace.io import read_yaml

    d = read_yaml(path)
    m = d.get("T_tool_board") if isinstance(d, dict) else d
    try:
        T = np.asarray(m, dtype=float).reshape(4, 4)
    except (TypeError, ValueError):
        raise InputError(
            f"{path}: expected 'T_tool_board:' with a 4x4 matrix (nested lists, metres)"
        ) from None
    R = T[:3, :3]
    if (
        not np.isfinite(T).all()
        or not np.allclose(R @ R.T, np.eye(3), atol=1e-6)
        or np.linalg.det(R) < 0
        or not np.allclose(T[3], [0, 0, 0, 1])
    ):
        raise InputError(f"{path}: T_tool_board is not a rigid transform")
    return T


def _session_files(session: Path) -> dict[str, Path]:
    files = {}
    for name in ("session.yaml", "samples.csv"):
        if (session / name).is_file():
            files[f"session_{name.split('.')[0]}"] = session / name
    return files


def session_images_digest(session: PathLike) -> str:
    """One SHA-256 over a session's images (``left/*.png``, ``right/*.png``, a mono session's
    ``images/*.png``: names and contents).

    Parameters
    ----------
    session : path
        The session folder.

    Returns
    -------
    str
        Hex digest; recorded in ``handeye.yaml`` so that a changed image shows.
    """
    from pickplace.io import file_sha256

    session = Path(session)
    h = hashlib.sha256()
    for p in sorted(
        [*session.glob("left/*.png"), *session.glob("right/*.png"), *session.glob("images/*.png")]
    ):
        h.update(p.relative_to(session).as_posix().encode())
        h.update(file_sha256(p).encode())
    return h.hexdigest()


def calibrate_handeye_stage(
    out: PathLike,
    session: PathLike | None = None,
    stereo: PathLike | None = None,
    workcell: WorkcellArg = None,
    *,
    pose_pairs: PathLike | None = None,
    report: PathLike | None = None,
    robot: str | None = None,
    tool_frame: str | None = None,
    marker_in_tool: PathLike | None = None,
    estimate_mount: bool = False,
    loss: str = "linear",
    leave_one_out: bool = True,
    seed: int = 0,
    force: bool = False,
    tool_poses: str = "recorded",
    setup: str | None = None,
    camera: str | None = None,
    intrinsics: PathLike | None = None,
    board: str | None = None,
) -> StageResult:
    """``calibrate handeye``: a capture session + ``stereo.yaml`` (or pose pairs) -> ``handeye.yaml``.

    Parameters
    ----------
    out : path
        The ``handeye.yaml`` to write; refused up front when it is one of the inputs.
    session : path, optional
        Capture session folder (``session.yaml``, ``samples.csv``, ``left/``, ``right/``): a joint
        session (FK of the workcell's robot) or a pose session (recorded tool poses; the robot model is
        then only used for the kinematics check when the session has joints too).
    stereo : path, optional
        ``stereo.yaml`` of the rig (with ``session``).
    workcell : str or path, optional
        Workcell YAML or shipped name.
    pose_pairs : path, optional
        Instead of a session: pose pairs of another hand-eye tool.
    report : path, optional
        Also write a Markdown report (PNG plots beside it).
    robot, tool_frame : str, optional
        Replace the workcell's robot, or the link its tool frame hangs from.
    marker_in_tool : path, optional
        YAML with a 4x4 ``T_tool_board`` replacing the workcell's mount.
    estimate_mount : bool
        Estimate the board mount jointly.
    loss : str
        Loss of the reprojection refinement (``linear``, ``soft_l1``, ``huber``, ``cauchy``).
    leave_one_out : bool
        Run the leave-one-out validation.
    seed : int
        RANSAC seed.
    force : bool
        Write ``handeye.yaml`` even when the result's own residuals say it is wrong (the failed checks
        are recorded in it as ``checks_failed`` and the stage's ``ok`` is False); without it such a
        result raises :class:`~pickplace.errors.CheckFailed` and nothing is written.
    tool_poses : str
        ``recorded`` (a pose session's poses; FK for a joint session) or ``fk`` (FK even when poses
        are recorded).
    setup : str, optional
        ``eye-to-hand`` or ``eye-in-hand`` (the camera on the tool, a fixed board: ``T_tool_cam`` and
        ``T_base_board`` are estimated); default the session's, else eye-to-hand.
    camera : str, optional
        ``stereo`` or ``mono``: checked against the session's (default: the session's).
    intrinsics : path, optional
        A mono session: the camera's ``camera.yaml`` (``pickplace calibrate camera``), instead of
        ``stereo``.
    board : str, optional
        The board the session's images show (a spec: ``charuco:11x8:0.030:0.022:DICT_5X5_100``,
        ``chessboard:8x5:0.02``), overriding the one its ``session.yaml`` records.

    Returns
    -------
    StageResult
        ``outputs``: ``handeye`` (+ ``report``); ``result``: the
        :class:`~pickplace.calibration.handeye.HandEyeResult`.
    """
    import numpy as np

    from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
    from pickplace.io import provenance
    from pickplace.workcell import resolve_workcell_path

    if not pose_pairs and not (session and (stereo or intrinsics)):
        raise InputError(
            "calibrate handeye: give `session` and `stereo` (a mono session: `intrinsics`), or `pose_pairs`"
        )
    if stereo and intrinsics:
        raise InputError("calibrate handeye: give `stereo` (two cameras) or `intrinsics` (one), not both")
    calib_file = stereo or intrinsics
    wc = load(workcell, check_home=False, robot_override=robot, tool_link_override=tool_frame)
    T_tb = read_marker_in_tool(marker_in_tool) if marker_in_tool else None
    inputs: dict[str, Path] = {"workcell": resolve_workcell_path(None if workcell is None else str(workcell))}
    extra = {}
    if pose_pairs:
        inputs["pose_pairs"] = Path(pose_pairs)
    else:
        session = need_dir("session", session)
        inputs["stereo" if stereo else "intrinsics"] = Path(calib_file)
        inputs.update(_session_files(session))
    if marker_in_tool:
        inputs["marker_in_tool"] = Path(marker_in_tool)
    guarded = [*inputs.values(), *([session] if session and not pose_pairs else [])]
    out = guard_output(out, guarded)
    if report is not None:
        guard_output(report, [*guarded, out])
    if pose_pairs:
        from pickplace.calibration.pose_import import (
            PosePairOptions,
            calibrate_from_pose_pairs,
            read_pose_pairs,
        )

        A, B = read_pose_pairs(pose_pairs)
        res = calibrate_from_pose_pairs(
            A, B, PosePairOptions(seed=seed, leave_one_out=leave_one_out), setup=setup or "eye-to-hand"
        )
    else:
        from pickplace.calibration.session import read_session
        from pickplace.camera import read_camera_yaml, read_stereo_yaml

        # validated here: a damaged file is one line naming it
        read_stereo_yaml(stereo) if stereo else read_camera_yaml(intrinsics).camera()
        sess = read_session(session)
        if board is not None:
            sess = _with_board(sess, board)
        kind = "stereo" if stereo else "mono"
        if camera is not None and camera != sess.camera:
            raise InputError(
                f"{Path(session) / 'session.yaml'}: a {sess.camera} session, not {camera} — drop `camera` "
                f"or give the session recorded with the {camera} rig"
            )
        if kind != sess.camera:
            need = "`stereo` stereo.yaml" if sess.camera == "stereo" else "`intrinsics` camera.yaml"
            raise InputError(f"{Path(session) / 'session.yaml'}: a {sess.camera} session — give {need}")
        opts = HandEyeOptions(
            estimate_mount=estimate_mount,
            seed=seed,
            leave_one_out=leave_one_out,
            loss=loss,
            force=force,
            tool_poses=tool_poses,
        )
        res = calibrate_handeye(sess, Path(calib_file), wc, opts, T_tool_board=T_tb, setup=setup)
        extra["session_images_sha256"] = session_images_digest(session)
    prov = provenance({k: str(v) for k, v in inputs.items()})
    prov.update(extra)
    prov["workcell_hash"] = wc.hash()
    prov["robot"] = {
        "name": wc.robot.name,
        "tool_link": wc.robot.tool_link,
        "joint_names": list(wc.robot.joint_names),
    }
    res = res.with_inputs(prov)
    outputs: dict[str, Path] = {}
    if report is not None:
        from pickplace.calibration.handeye_report import write_handeye_report

        outputs["report"] = Path(write_handeye_report(report, res))
    outputs["handeye"] = Path(res.write(out))
    s, u = res.stats, res.uncertainty
    xyz = np.round(res.T_base_cam[:3, 3], 4).tolist()
    frame = "base" if res.setup == "eye-to-hand" else "tool"
    lines = [f"{res.names[0]}: camera at {xyz} m in the {frame} frame ({res.method})"]
    px = f"{s['rms_px']:.3f} px, " if "rms_px" in s else ""
    lines.append(
        f"  samples used {s['n_used']}, rejected {s['n_rejected']}; residual RMS {px}{s['rms_mm']:.3f} mm"
    )
    lines += [f"  rejected sample {i}: {why}" for i, why in res.rejected]
    if "pose_convention" in s:
        lines.append(f"  tool poses: {s['tool_poses']} (pose convention {s['pose_convention']})")
    kc = s.get("kinematics_check") or {}
    if kc.get("available"):
        lines.append(
            f"  kinematics: FK minus recorded tool pose RMS {kc['rms_mm']:.3f} mm / {kc['rms_deg']:.4f} deg "
            f"(max {kc['max_mm']:.3f} mm / {kc['max_deg']:.4f} deg) over {kc['n']} samples"
        )
    elif kc.get("note") and "pose_convention" in s:
        lines.append(f"  kinematics: {kc['note']}")
    mc = s.get("mount_check")
    if mc and mc["given_mount_inconsistent"]:
        lines.append(
            f"  warning: the data put the board {mc['estimated_minus_given_mm']:.2f} mm / "
            f"{mc['estimated_minus_given_deg']:.3f} deg from the given mount (1-sigma "
            f"{mc['sigma_mm']:.3f} mm / {mc['sigma_deg']:.4f} deg) — rerun with `estimate_mount`"
        )
    if u:
        lines.append(f"  predicted 1-sigma: {u['t_mm_norm']:.3f} mm, {u['rot_deg_norm']:.4f} deg")
    lines.append(f"wrote {out}" + (f" and {report}" if report is not None else ""))
    failed = tuple(s.get("checks_failed") or ())
    warnings = tuple(f"written despite a failed check (`force`): {why}" for why in failed)
    return StageResult(outputs, tuple(lines), warnings, res, ok=not failed)


def _with_board(sess: Any, board: str) -> Any:
    """The session with the board ``board`` (a spec string with its square size) in place of its own."""
    from dataclasses import replace

    from pickplace.calibration.board_spec import parse_board_spec

    spec = parse_board_spec(board)
    if spec.square_m is None:
        raise InputError(f"`board` {board}: give the square size (chessboard:COLSxROWS:SQUARE_M)")
    cols, rows = spec.inner
    text = spec.text() if spec.kind == "charuco" else None
    return replace(sess, cols=cols, rows=rows, square_m=float(spec.square_m), board=text)


def calibrate_verify_stage(
    session: PathLike,
    handeye: PathLike,
    workcell: WorkcellArg = None,
    *,
    stereo: PathLike | None = None,
    intrinsics: PathLike | None = None,
    out: PathLike | None = None,
    report: PathLike | None = None,
    max_mm: float = 5.0,
    max_deg: float = 0.5,
) -> StageResult:
    """``calibrate verify``: a hand-eye calibration checked on a session it was not made from.

    Parameters
    ----------
    session : path
        The validation session (same setup and camera as the calibration).
    handeye : path
        ``handeye.yaml``.
    workcell : str or path, optional
        Gives the robot (FK of a joint session).
    stereo, intrinsics : path
        ``stereo.yaml`` (stereo session) or ``camera.yaml`` (mono session).
    out : path, optional
        ``verify.json`` (per-sample errors and the statistics).
    report : path, optional
        Markdown report with the error plot over the workspace.
    max_mm, max_deg : float
        Limits on the 95th percentile of the board position (mm) and rotation (deg) errors.

    Returns
    -------
    StageResult
        ``ok`` False (exit 1) when a limit is exceeded; ``result``: the
        :class:`~pickplace.calibration.verify.VerifyResult`.
    """
    from pickplace.calibration.verify import VerifyOptions, verify_handeye, write_verify_report
    from pickplace.io import atomic_write_json

    if (stereo is None) == (intrinsics is None):
        raise InputError("calibrate verify: give `stereo` (a stereo session) or `intrinsics` (a mono one)")
    positive("max_mm", max_mm)
    positive("max_deg", max_deg)
    session = need_dir("session", session)
    wc = load(workcell, check_home=False)
    inputs = [session, Path(handeye), Path(stereo or intrinsics)]
    for o in (out, report):
        if o is not None:
            guard_output(o, inputs)
    res = verify_handeye(session, stereo or intrinsics, handeye, wc, VerifyOptions(max_mm, max_deg))
    st = res.stats
    lines = [
        f"{res.setup}, {res.camera}: {st['n']} samples of {session}",
        f"  board position (base frame): median {st['median_mm']:.3f} mm, 95 % {st['p95_mm']:.3f} mm, "
        f"max {st['max_mm']:.3f} mm",
        f"  board rotation: median {st['median_deg']:.4f} deg, 95 % {st['p95_deg']:.4f} deg, "
        f"max {st['max_deg']:.4f} deg; reprojection median {st['median_px']:.3f} px",
    ]
    lines += [f"  sample {s['index']} not used: {s['problem']}" for s in res.samples if "problem" in s]
    outputs: dict[str, Path] = {}
    if out is not None:
        outputs["verify"] = atomic_write_json(out, res.to_dict())
    if report is not None:
        outputs["report"] = write_verify_report(report, res)
    lines += [f"wrote {p}" for p in outputs.values()]
    lines.append("the calibration holds on this session" if res.ok else "FAILED: " + "; ".join(res.failed))
    return StageResult(outputs, tuple(lines), (), res, ok=res.ok)
