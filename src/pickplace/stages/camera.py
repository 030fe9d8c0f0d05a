"""The ``calibrate camera`` stage: board images of one camera -> ``camera.yaml`` (+ report, camera_info)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.stages._common import PathLike, guard_output, need_dir
from pickplace.stages._result import StageCheckFailed, StageResult

if TYPE_CHECKING:
    from pickplace.calibration.board_spec import BoardSpec
    from pickplace.calibration.mono import MonoCalibOptions

__all__ = ["calibrate_camera_stage"]


def calibrate_camera_stage(
    images: PathLike,
    board: str | BoardSpec,
    out: PathLike,
    *,
    square: float | None = None,
    report: PathLike | None = None,
    ros: PathLike | None = None,
    options: MonoCalibOptions | None = None,
    force: bool = False,
) -> StageResult:
    """``calibrate camera``: one camera's intrinsics from board images.

    Parameters
    ----------
    images : path
        Folder of images (``DIR/*``, or a session's ``DIR/images/*``).
    board : str or BoardSpec
        Board spec (``9x6``, ``chessboard:9x6:0.025``, ``charuco:11x8:0.030:0.022:DICT_5X5_100``).
    out : path
        The ``camera.yaml`` to write; refused up front when it is the image folder or lies inside it.
    square : float, optional
        Square size, metres (needed when ``board`` does not carry it).
    report : path, optional
        Also write a Markdown report (PNG figures beside it).
    ros : path, optional
        Also write the ROS camera_info file ``ros/camera.yaml``.
    options : MonoCalibOptions, optional
        Distortion model and checks.
    force : bool
        Write ``camera.yaml`` even when a check fails (the result then has ``ok`` False).

    Returns
    -------
    StageResult
        ``outputs``: ``camera`` (+ ``report``, ``ros``); ``result``: the
        :class:`~pickplace.calibration.mono.MonoCalibration`.

    Raises
    ------
    StageCheckFailed
        A check failed and ``force`` is False; nothing but the report is written.
    """
    from pickplace.calibration.board_spec import BoardSpec, parse_board_spec
    from pickplace.calibration.mono import calibrate_camera, write_camera_calibration
    from pickplace.calibration.mono_report import write_camera_report

    spec = board.with_square(square) if isinstance(board, BoardSpec) else parse_board_spec(board, square)
    if spec.square_m is None:
        from pickplace.errors import InputError

        raise InputError(f"board {spec.text()}: give the square size (`square`, metres) or put it in `board`")
    images = need_dir("images", images)
    out = guard_output(out, [images])
    if report is not None:
        guard_output(report, [images, out])
    if ros is not None:
        guard_output(Path(ros) / "camera.yaml", [images, out])
    c = calibrate_camera(images, spec, options)
    w, h = c.image_size
    s = c.std
    pm = (lambda i: "") if s is None else (lambda i: f" ± {s[i]:.2f}")
    lines = [
        f"board {spec.text()}, {w}x{h} images, {len(c.views_used())}/{len(c.views)} views used, "
        f"model {c.model}",
        f"  RMS {c.rms:.3f} px",
        f"  fx {c.K[0, 0]:.2f}{pm(0)}  fy {c.K[1, 1]:.2f}{pm(1)}  cx {c.K[0, 2]:.2f}{pm(2)}  "
        f"cy {c.K[1, 2]:.2f}{pm(3)} px",
        f"  D {' '.join(f'{x:.5g}' for x in c.D)}",
        f"  coverage {c.coverage:.0%}, {c.distinct_views} distinct views, "
        f"tilt spread {c.tilt_spread_deg:.1f} deg",
    ]
    lines += [f"  not used: {v.name}: {v.reason}" for v in c.views_rejected()]
    outputs: dict[str, Path] = {}
    if report is not None:
        outputs["report"] = rp = write_camera_report(report, c)
        lines.append(f"report    {rp}")
    if c.errors and not force:
        raise StageCheckFailed(
            f"{'; '.join(c.errors)} — {out} not written (`force` writes it anyway)",
            StageResult(outputs, tuple(lines), tuple(c.warnings), c, ok=False),
        )
    files = write_camera_calibration(out, c, ros_dir=ros, inputs={"images": str(images)})
    for role, f in zip(("camera", "ros"), files, strict=False):
        outputs[role] = Path(f)
    lines += [f"wrote     {f}" for f in files]
    return StageResult(outputs, tuple(lines), tuple(c.warnings), c, ok=not c.errors)
