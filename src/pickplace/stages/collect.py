"""The ``collect`` and ``capture stereo`` stages: images (and joints) from a rig into session folders."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, load
from pickplace.stages._result import StageCheckFailed, StageResult

if TYPE_CHECKING:
    from pickplace.calibration.capture import CaptureOptions

__all__ = ["collect_stage", "capture_stereo_stage"]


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
) -> StageResult:
    """``collect``: append samples (stereo pair + joints, or + tool pose) to a capture session.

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

    live = left is not None or right is not None
    files = left_image is not None or right_image is not None
    if live == files:
        raise InputError("collect: give `left` and `right` (cameras) or `left_image` and `right_image`")
    if (live and (left is None or right is None)) or (files and (left_image is None or right_image is None)):
        raise InputError(
            "collect: both cameras are needed (`left` and `right`, or `left_image` and `right_image`)"
        )
    wc = load(workcell, check_home=False)
    frames = camera_pairs(left, right) if live else file_pairs(left_image, right_image)
    res = collect_samples(
        session, wc, joint_lines, frames, max_skew=max_skew, pose_convention=pose_convention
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
