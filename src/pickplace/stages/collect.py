"""The ``collect`` and ``capture stereo`` stages: images (and joints) from a rig into session folders."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, load
from pickplace.stages._result import StageCheckFailed, StageResult

if TYPE_CHECKING:
    from pickplace.calibration.bag import BagOptions
    from pickplace.calibration.capture import CaptureOptions

__all__ = ["collect_stage", "collect_bag_stage", "collect_pose_pairs_stage", "capture_stereo_stage"]


def collect_stage(
    session: PathLike,
    joint_lines: Iterable[str],
    workcell: WorkcellArg = None,
    *,
    left: str | None = None,
    right: str | None = None,
    left_image: PathLike | None = None,
    right_image: PathLike | None = None,
    max_skew: float = 0.05,
    pose_convention: str | None = None,
    camera: str | None = None,
    image: PathLike | None = None,
    setup: str = "eye-to-hand",
) -> StageResult:
    """``collect``: append samples (stereo pair or one image, + joints or tool pose) to a capture session.

    Parameters
    ----------
    session : path
        Session folder (created from the workcell if needed); samples are appended atomically.
    joint_lines : iterable of str
        One joint line per sample: ``"q1,...,qn"`` (radians) or ``"t,q1,...,qn"``.
    workcell : str or path, optional
        Workcell YAML or shipped name.
    left, right : str, optional
        Cameras: device indices or stream URLs.
    left_image, right_image : path, optional
        Instead of cameras: image files, or folders of images (sorted).
    max_skew : float
        Largest time difference between images and joints, seconds.
    pose_convention : str, optional
        ``joint_lines`` are tool poses in this convention (``--pose``/``--poses-from``): a pose session.
    camera, image : optional
        One camera instead of two (a mono session): a device index or stream URL, or an image file or
        folder.
    setup : str
        ``eye-to-hand`` or ``eye-in-hand``, recorded in a new session and checked against an existing one.

    Returns
    -------
    StageResult
        ``outputs["session"]``; ``result``: the collect result.

    Raises
    ------
    StageCheckFailed
        Some samples were refused (the others are appended; ``partial`` says which).
    """
    from pickplace.calibration.collect import camera_pairs, collect_samples, file_pairs

    if setup not in ("eye-to-hand", "eye-in-hand"):
        raise InputError(f"`setup` {setup}: use eye-to-hand or eye-in-hand")
    mono = camera is not None or image is not None
    live = left is not None or right is not None
    files = left_image is not None or right_image is not None
    if mono:
        if live or files or (camera is not None and image is not None):
            raise InputError(
                "collect: one camera (`camera` or `image`) or two (`left`/`right`, "
                "`left_image`/`right_image`)"
            )
    elif live == files:
        raise InputError(
            "collect: give `left` and `right` (cameras), `left_image` and `right_image`, or one camera "
            "(`camera` or `image`)"
        )
    elif (live and (left is None or right is None)) or (
        files and (left_image is None or right_image is None)
    ):
        raise InputError(
            "collect: both cameras are needed (`left` and `right`, or `left_image` and `right_image`)"
        )
    wc = load(workcell, check_home=False)
    if mono:
        frames = camera_pairs(camera, None) if camera is not None else file_pairs(image, None)
    else:
        frames = camera_pairs(left, right) if live else file_pairs(left_image, right_image)
    res = collect_samples(
        session,
        wc,
        joint_lines,
        frames,
        max_skew=max_skew,
        pose_convention=pose_convention,
        setup=setup,
        camera="mono" if mono else "stereo",
    )
    kind = "pose line" if pose_convention else "joint line"
    lines = [f"refused sample ({kind} {k}): {why}" for k, why in res.refused]
    lines.append(
        f"appended {len(res.appended)} sample(s) to {session}"
        + (f": {', '.join(map(str, res.appended))}" if res.appended else "")
    )
    result = StageResult({"session": Path(session)}, tuple(lines), (), res, ok=not res.refused)
    if res.refused:
        raise StageCheckFailed(f"{len(res.refused)} sample(s) refused (see above)", result)
    return result


def collect_bag_stage(
    bag: PathLike,
    session: PathLike,
    workcell: WorkcellArg = None,
    options: BagOptions | None = None,
    *,
    tf: str | tuple[str, str] | None = None,
    joints: bool | None = None,
) -> StageResult:
    """``collect --bag``: samples (stereo pair + joints, or + tool pose from tf) from a ROS recording,
    appended to a session.

    Parameters
    ----------
    bag : path
        ROS 1 ``.bag``, ROS 2 bag folder, ``.db3`` or ``.mcap`` file.
    session : path
        Session folder (created from the workcell if needed); samples are appended atomically, as
        :func:`collect_stage` does, and only after the whole bag was read and checked.
    workcell : str or path, optional
        Gives the robot whose joints are read (by name) and the board.
    options : BagOptions, optional
        Topics, ``max_skew``, ``still_s`` and the motion threshold
        (:class:`pickplace.calibration.bag.BagOptions`).
    tf : str or (str, str), optional
        ``"base:tool"`` frames: the session is a pose session (``m_quat_xyzw``, tool frame ``tool``)
        whose samples carry ``T_base_tool`` looked up in the bag's tf tree at each pair's time.
    joints : bool, optional
        Also read the joints (``options.joints_topic``); default: only without ``tf``. With ``tf``,
        the pose session then records the robot's joints beside the poses.

    Returns
    -------
    StageResult
        ``outputs["session"]``; ``result``: the :class:`~pickplace.calibration.bag.BagPlan`; dropped
        frames are warnings.

    Raises
    ------
    StageCheckFailed
        Some pairs were refused (the arm or tool moving, no joint state near, a tf lookup that would
        extrapolate, board not found): the others are appended and the refused ones named by time
        stamp.
    """
    from pickplace.calibration.bag import BagOptions, bag_image_pairs, plan_bag_samples
    from pickplace.calibration.collect import ensure_session, session_board_found
    from pickplace.calibration.session import append_sample

    opt = options or BagOptions()
    with_q = tf is None if joints is None else bool(joints)
    if tf is None and not with_q:
        raise InputError("collect --bag: a session needs joints or `tf` tool poses")
    frames = None
    conv = None
    if tf is not None:
        from pickplace.calibration.tf import frame_pair

        frames, conv = frame_pair(tf, "tf"), "m_quat_xyzw"
    wc = load(workcell, check_home=False)
    b, s_ = Path(bag).resolve(), Path(session).resolve()
    if b == s_ or b.is_relative_to(s_) or s_.is_relative_to(b):
        raise InputError(f"`session` {session}: the session and the bag {bag} must not lie in one another")
    kind = dict(pose_convention=conv, pose_joints=with_q, tool_frame=None if frames is None else frames[1])
    # an existing session must fit the robot and be of this kind
    sess = ensure_session(session, wc, create=False, **kind)
    r = wc.robot
    names = list(sess.joint_names)
    if with_q and sorted(names) != sorted(r.joint_names):
        raise InputError(f"{session}: its joints {names} are not the robot {r.name}'s {list(r.joint_names)}")
    perm = [list(r.joint_names).index(n) for n in names]
    if with_q:
        plan = plan_bag_samples(bag, r.joint_names, opt, (r.lower, r.upper), tf=frames)
    else:
        plan = plan_bag_samples(bag, None, opt, tf=frames)
    refused = list(plan.refused)
    appended = []
    for pair, im_l, im_r in bag_image_pairs(bag, plan.pairs, opt):
        why = None
        for side, im in (("left", im_l), ("right", im_r)):
            if not session_board_found(im, sess):
                board = sess.board or f"{sess.cols}x{sess.rows}"
                why = f"t = {pair.t:.3f} s: board {board} not found in the {side} image"
                break
        if why is not None:
            refused.append((pair.t, why))
            continue
        if not (Path(session) / "session.yaml").is_file():
            ensure_session(session, wc, create=True, **kind)
        s = append_sample(
            session,
            (im_l, im_r),
            pair.q[perm] if with_q else None,
            (pair.t_left, pair.t_right, pair.t_robot),
            T_base_tool=pair.T_base_tool,
        )
        appended.append(s.index)
    refused.sort()
    c = plan.counts
    read = [f"{c['joints']} joint states"] if with_q else []
    if frames is not None:
        read.append(f"{c['tf']} tf stamps of {frames[0]} -> {frames[1]}")
    lines = [
        f"read {c['left']} left and {c['right']} right images, {' and '.join(read)} from {bag}"
        + (f" ({c['joints_skipped']} without all the robot's joints skipped)" if c["joints_skipped"] else "")
    ]
    if opt.still_s is not None:
        lines.append(f"{len(plan.still_periods)} still period(s) of at least {opt.still_s:g} s")
    lines += [f"refused sample {why}" for _, why in refused]
    lines.append(
        f"appended {len(appended)} sample(s) to {session}"
        + (f": {', '.join(map(str, appended))}" if appended else "")
    )
    result = StageResult({"session": Path(session)}, tuple(lines), plan.dropped, plan, ok=not refused)
    if not appended and not refused:
        raise StageCheckFailed(
            "no image pair of the bag could be used"
            + (" (no still period has one: try a smaller `still_s`)" if opt.still_s is not None else ""),
            result,
        )
    if refused:
        raise StageCheckFailed(f"{len(refused)} sample(s) refused (see above)", result)
    return result


def collect_pose_pairs_stage(
    bag: PathLike,
    out: PathLike,
    tf: str | tuple[str, str],
    marker_tf: str | tuple[str, str],
    options: BagOptions | None = None,
) -> StageResult:
    """``collect --bag --tf B:T --marker-tf C:M --pose-pairs OUT.csv``: hand-eye pose pairs from tf.

    One pair (``T_base_tool``, ``T_cam_marker``) per still period of the tool, in the CSV that
    ``calibrate handeye --pose-pairs`` reads (see :func:`pickplace.calibration.bag.pose_pairs_from_bag`).

    Returns
    -------
    StageResult
        ``outputs["pose_pairs"]``; ``result``: the :class:`~pickplace.calibration.bag.PosePairs`;
        still periods without a marker pose are warnings.
    """
    from pickplace.calibration.bag import BagOptions, pose_pairs_from_bag, write_pose_pairs_csv
    from pickplace.io import check_output_path

    opt = options or BagOptions()
    out = check_output_path(out, [bag])
    pp = pose_pairs_from_bag(bag, tf, marker_tf, opt)
    write_pose_pairs_csv(out, pp)
    lines = (
        f"{len(pp.still_periods)} still period(s) of the tool, {len(pp.times)} pose pair(s) -> {out}",
        f"calibrate with: pickplace calibrate handeye --pose-pairs {out} --out handeye.yaml",
    )
    return StageResult({"pose_pairs": out}, lines, pp.skipped, pp)


def capture_stereo_stage(
    left: str,
    right: str,
    out: PathLike,
    options: CaptureOptions | None = None,
    *,
    log: Callable[[str], None] | None = None,
) -> StageResult:
    """``capture stereo``: stereo pairs with the board visible in both images -> ``out/``.

    Parameters
    ----------
    left, right : str
        Device indices or video files.
    out : path
        Output folder (``left/``, ``right/``, ``captures.csv``).
    options : CaptureOptions, optional
    log : callable, optional
        Called with a progress line per saved pair.

    Returns
    -------
    StageResult
        ``outputs["images"]``; a warning when fewer pairs than asked for were saved.
    """
    from pickplace.calibration.capture import CaptureOptions, capture_stereo

    opt = options or CaptureOptions()
    res = capture_stereo(left, right, out, opt, log=log)
    lines = (
        f"saved {len(res.records)} pairs in {res.out_dir} ({res.frames_read} frames read, "
        f"{res.frames_tried} tried, board missing: left {res.rejected['left']}, "
        f"right {res.rejected['right']})",
    )
    warnings = ()
    if len(res.records) < opt.count:
        warnings = (f"{len(res.records)} of {opt.count} pairs (the sources ended or were stopped)",)
    return StageResult({"images": Path(res.out_dir)}, lines, warnings, res)
