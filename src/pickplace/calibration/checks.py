"""Checks shared by the camera calibrations: outlier views, image coverage, view diversity, square sizes.

Each is a plain function over arrays: :func:`reject_outlier_views` (the rule that names views whose
error stands out), :func:`coverage_grid` (where the corners fell), :func:`view_diversity` (how many
views differ, how far the board was tilted), :func:`square_sizes` and :func:`similarity_scale`
(triangulated board size against the nominal one).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.triangulate import triangulate
from pickplace.camera import Camera, StereoRig

__all__ = ["reject_outlier_views", "coverage_grid", "view_diversity", "square_sizes", "similarity_scale"]


def reject_outlier_views(errs: NDArray[np.float64], opt: Any) -> tuple[list[int], str]:
    """Indices of views far above the rest, and the rule's text.

    Parameters
    ----------
    errs : ndarray, shape (n,)
        Per-view RMS (px).
    opt : options with ``reject_k, reject_floor_px, reject_ratio, max_reject_fraction``
        (:class:`~pickplace.calibration.stereo.StereoCalibOptions`,
        :class:`~pickplace.calibration.mono.MonoCalibOptions`).

    Returns
    -------
    tuple of (list of int, str)
        The views above ``max(median + reject_k * 1.4826 * MAD, reject_floor_px, reject_ratio *
        median)``, worst first, at most ``max_reject_fraction`` of them; the rule with its numbers.
    """
    med = float(np.median(errs))
    mad = float(np.median(np.abs(errs - med))) * 1.4826
    mad = max(mad, 0.05 * med)
    thr = max(med + opt.reject_k * mad, opt.reject_floor_px, opt.reject_ratio * med)
    bad = [int(i) for i in np.argsort(-errs) if errs[i] > thr]
    bad = bad[: int(opt.max_reject_fraction * len(errs))]
    rule = (
        f"> {thr:.2f} px = max(median {med:.3f} + {opt.reject_k:g} x MAD {mad:.3f}, "
        f"{opt.reject_floor_px:g} px floor, {opt.reject_ratio:g} x median)"
    )
    return bad, rule


def square_sizes(rig: StereoRig, ul: NDArray, ur: NDArray, pattern: tuple[int, int]) -> NDArray[np.float64]:
    """Neighbouring-corner distances of one triangulated board view.

    Parameters
    ----------
    rig : StereoRig
    ul, ur : ndarray, shape (cols * rows, 2)
        Corners in the left and right image (same order).
    pattern : tuple of int

    Returns
    -------
    ndarray, shape (M,)
        Distances along the rows and the columns (units of ``rig.T``).
    """
    cols, rows = pattern
    X = triangulate(rig, ul, ur).reshape(rows, cols, 3)
    d1 = np.linalg.norm(np.diff(X, axis=1), axis=2).ravel()
    d2 = np.linalg.norm(np.diff(X, axis=0), axis=2).ravel()
    return np.concatenate([d1, d2])


def coverage_grid(
    corners: Sequence[NDArray], image_size: tuple[int, int], cells: tuple[int, int] = (8, 6)
) -> NDArray[np.int64]:
    """Corner counts per image cell.

    Returns
    -------
    ndarray, shape (ny, nx), int
        How many corners fell in each of ``nx x ny`` equal cells of the image.
    """
    nx, ny = cells
    w, h = image_size
    g = np.zeros((ny, nx), dtype=np.int64)
    if not corners:
        return g
    c = np.vstack([np.asarray(x).reshape(-1, 2) for x in corners])
    ix = np.clip((c[:, 0] / w * nx).astype(int), 0, nx - 1)
    iy = np.clip((c[:, 1] / h * ny).astype(int), 0, ny - 1)
    np.add.at(g, (iy, ix), 1)
    return g


def view_diversity(
    obj: NDArray[np.float64], corners: Sequence[NDArray[np.float64]], cam: Camera, same_px: float = 2.0
) -> tuple[int, float]:
    """How much a set of board views constrains a calibration.

    Parameters
    ----------
    obj : ndarray, shape (N, 3)
        Board corners in the board frame.
    corners : sequence of ndarray, shape (N, 2)
        The detected corners of each view (one camera).
    cam : Camera
        The calibrated camera (for the board poses).
    same_px : float
        Views whose corners differ by less than this (mean, px) count as one.

    Returns
    -------
    tuple of (int, float)
        The number of distinct views, and the largest angle (deg) between two views' board normals.
    """
    reps: list[NDArray[np.float64]] = []
    for c in corners:
        if all(float(np.mean(np.linalg.norm(c - r, axis=1))) >= same_px for r in reps):
            reps.append(c)
    normals = []
    for c in reps:
        ok, rvec, _ = cv2.solvePnP(obj, c.reshape(-1, 1, 2), cam.K, cam.D)
        if ok:
            normals.append(cv2.Rodrigues(rvec)[0][:, 2])
    spread = 0.0
    if len(normals) > 1:
        N = np.array(normals)
        cos = np.clip(np.abs(N @ N.T), -1.0, 1.0)
        spread = float(np.degrees(np.arccos(cos.min())))
    return len(reps), spread


def similarity_scale(src: NDArray[np.float64], dst: NDArray[np.float64]) -> float:
    """Scale ``s`` of the least-squares similarity ``dst ~ s R src + t`` (Umeyama)."""
    a = src - src.mean(axis=0)
    b = dst - dst.mean(axis=0)
    U, S, Vt = np.linalg.svd(b.T @ a)
    d = np.sign(np.linalg.det(U @ Vt))
    return float((S[0] + S[1] + d * S[2]) / np.sum(a * a))
