"""Pieces shared by the simulators: the scaled rig, ground-truth records, board geometry, image output."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.camera import StereoRig
from pickplace.errors import InputError
from pickplace.workcell import Marker, Workcell

__all__ = [
    "scaled_rig",
    "rig_truth",
    "board_outline",
    "board_center",
    "working_distance",
    "points_in_image",
    "write_png",
    "require_rig",
]


def require_rig(wc: Workcell, what: str) -> StereoRig:
    """The workcell's stereo rig, or an InputError saying that ``what`` needs one."""
    if wc.stereo is None or wc.T_base_cam is None:
        raise InputError(f"workcell {wc.name}: {what} needs a 'stereo' section (cameras and pose)")
    return wc.stereo


def scaled_rig(rig: StereoRig, image_scale: float) -> StereoRig:
    """The rig for images resized by ``image_scale`` (same geometry, scaled intrinsics)."""
    if not image_scale > 0:
        raise InputError(f"image scale must be positive, got {image_scale}")
    if image_scale == 1.0:
        return rig
    return StereoRig(rig.left.scaled(image_scale), rig.right.scaled(image_scale), rig.R.copy(), rig.T.copy())


def rig_truth(rig: StereoRig, T_base_cam: NDArray[np.float64]) -> dict[str, Any]:
    """The rig part of ``ground_truth.yaml``: left/right {K, D, image_size}, R, T, T_base_cam."""
    return {
        "left": rig.left.to_dict(),
        "right": rig.right.to_dict(),
        "R": np.asarray(rig.R).tolist(),
        "T": np.asarray(rig.T).reshape(3).tolist(),
        "T_base_cam": np.asarray(T_base_cam).tolist(),
    }


def board_center(m: Marker) -> NDArray[np.float64]:
    """Centre of the inner-corner grid in the board frame (3,)."""
    return m.corner_origin + np.array([(m.cols - 1) * m.square_m / 2, (m.rows - 1) * m.square_m / 2, 0.0])


def board_outline(m: Marker, n_per_edge: int = 12, with_margin: bool = False) -> NDArray[np.float64]:
    """Points along the outline of the squares (or of the whole board with its white margin), board
    frame (N, 3): sampled along the edges so that distortion is accounted for when projected.
    """
    sq = m.square_m
    e = m.margin_m if with_margin else 0.0
    x0, y0, x1, y1 = -sq - e, -sq - e, m.cols * sq + e, m.rows * sq + e
    t = np.linspace(0, 1, n_per_edge, endpoint=False)
    pts = np.vstack(
        [
            np.column_stack([x0 + (x1 - x0) * t, np.full_like(t, y0)]),
            np.column_stack([np.full_like(t, x1), y0 + (y1 - y0) * t]),
            np.column_stack([x1 - (x1 - x0) * t, np.full_like(t, y1)]),
            np.column_stack([np.full_like(t, x0), y1 - (y1 - y0) * t]),
        ]
    )
    return np.column_stack([pts, np.zeros(len(pts))]) + m.corner_origin


def working_distance(wc: Workcell) -> float:
    """Distance (m) from the left camera to where its optical axis meets the table top (or to the
    table region's centre, or 1 m without a table).
    """
    T = wc.T_base_cam
    c, a = T[:3, 3], T[:3, 2]
    if wc.table is not None:
        if a[2] < -1e-6:
            t = (wc.table.z_top - c[2]) / a[2]
            if t > 0:
                return float(t)
        p = np.array([np.mean(wc.table.x_range), np.mean(wc.table.y_range), wc.table.z_top])
        return float(np.linalg.norm(p - c))
    return 1.0


def points_in_image(uv: NDArray[np.float64], image_size: tuple[int, int], margin: float) -> bool:
    """True when every point (N, 2) lies inside the image with ``margin`` pixels to spare."""
    w, h = image_size
    return bool(
        np.all(np.isfinite(uv))
        and uv[:, 0].min() >= margin
        and uv[:, 1].min() >= margin
        and uv[:, 0].max() <= w - 1 - margin
        and uv[:, 1].max() <= h - 1 - margin
    )


def write_png(path: Path, img: NDArray[np.uint8]) -> None:
    """Write an image as PNG, making the parent folders.

    Parameters
    ----------
    path : Path
    img : ndarray, shape (H, W) or (H, W, 3), uint8
        Gray or BGR.

    Raises
    ------
    OSError
        When OpenCV cannot write the file.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), img):
        raise OSError(f"{path}: cannot write image")
