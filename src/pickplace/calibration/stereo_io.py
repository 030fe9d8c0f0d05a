"""Writing a stereo calibration: ``stereo.yaml`` (OpenCV FileStorage) and ROS ``camera_info`` files."""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from pickplace.camera import Camera, write_stereo_yaml

if TYPE_CHECKING:
    from pickplace.calibration.stereo import StereoCalibration, ViewRecord

__all__ = ["ros_camera_info", "write_stereo_calibration", "fs_safe"]


def ros_camera_info(cam: Camera, rect_R: NDArray, P: NDArray, name: str) -> dict[str, Any]:
    """A ROS ``camera_info`` YAML mapping (``camera_calibration_parsers`` layout)."""
    w, h = cam.image_size

    def mat(a: NDArray, r: int, c: int) -> dict[str, Any]:
        return {"rows": r, "cols": c, "data": [float(x) for x in np.asarray(a, dtype=float).ravel()]}

    return {
        "image_width": int(w),
        "image_height": int(h),
        "camera_name": name,
        "camera_matrix": mat(cam.K, 3, 3),
        "distortion_model": "plumb_bob",
        "distortion_coefficients": mat(cam.D.reshape(1, -1)[:, :5], 1, 5),
        "rectification_matrix": mat(rect_R, 3, 3),
        "projection_matrix": mat(P, 3, 4),
    }


def write_stereo_calibration(
    path: str | Path,
    calib: StereoCalibration,
    ros_dir: str | Path | None = None,
    inputs: dict[str, str | Path] | None = None,
) -> list[Path]:
    """Write ``stereo.yaml`` (OpenCV FileStorage YAML) and optionally ROS ``left.yaml``/``right.yaml``.

    The stereo file has the nodes of :func:`pickplace.camera.write_stereo_yaml` (``image_size, K1, D1,
    K2, D2, R, T, E, F, R1, R2, P1, P2, Q``) plus ``rms_left, rms_right, rms_stereo`` (intrinsics
    fixed), ``rms_stereo_joint`` (when refined), ``epipolar_px, row_alignment_px, square_size,
    square_rel_err, board, views_used, views_rejected, warnings, provenance``.

    Returns
    -------
    list of Path
        Files written.
    """
    from pickplace.io import atomic_write_yaml, provenance

    rect = calib.rectification
    ros_files: list[tuple[Path, dict]] = []
    if ros_dir is not None:
        rd = Path(ros_dir)
        ros_files = [
            (rd / "left.yaml", ros_camera_info(calib.rig.left, rect.R1, rect.P1, "left")),
            (rd / "right.yaml", ros_camera_info(calib.rig.right, rect.R2, rect.P2, "right")),
        ]

    def view(v: ViewRecord) -> dict[str, Any]:
        d: dict[str, Any] = {"name": v.name, "left": v.left, "right": v.right}
        for k in ("rms_left", "rms_right", "square_rel_err"):
            if getattr(v, k) is not None:
                d[k] = float(getattr(v, k))
        if v.rms_stereo is not None:
            d["rms_stereo"] = [float(x) for x in v.rms_stereo]
        if v.reason:
            d["reason"] = v.reason
        return d

    extra: dict[str, Any] = {
        "rms_left": calib.rms_left,
        "rms_right": calib.rms_right,
        "rms_stereo": calib.rms_stereo,
        "rms_stereo_note": "stereoCalibrate RMS with the mono intrinsics fixed (px)",
    }
    if calib.rms_stereo_joint is not None:
        extra["rms_stereo_joint"] = calib.rms_stereo_joint
    extra.update(
        {
            "epipolar_px": calib.epipolar_px,
            "epipolar_note": "mean distance of a corner to the epipolar line of its match, per image (px)",
            "row_alignment_px": calib.row_alignment_px,
            "square_size": calib.square_size,
            "square_rel_err": calib.square_rel_err,
            "square_size_neighbours": calib.square_size_neighbours,
            "board": {"cols": calib.board[0], "rows": calib.board[1], "square": calib.square},
            "baseline": calib.rig.baseline,
            "coverage": {"left": calib.coverage_left, "right": calib.coverage_right},
            "views_used": [view(v) for v in calib.views_used()],
            "views_rejected": [view(v) for v in calib.views_rejected()],
            "warnings": list(calib.warnings),
            "errors": list(calib.errors),
            "provenance": fs_safe(provenance(inputs)),
        }
    )
    # the ROS files first: stereo.yaml, the main result, appears only once everything else is written
    out = [atomic_write_yaml(p, d) for p, d in ros_files]
    out.insert(0, write_stereo_yaml(path, calib.rig, extra=extra))
    return out


def fs_safe(d: Any) -> Any:
    """FileStorage keys must be identifiers: replace other characters."""
    if isinstance(d, dict):
        return {re.sub(r"[^A-Za-z0-9_]", "_", str(k)) or "_": fs_safe(v) for k, v in d.items()}
    if isinstance(d, list | tuple):
        return [fs_safe(v) for v in d]
    return d
