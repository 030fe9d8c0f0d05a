"""Stereo triangulation: pixel pairs in the raw (distorted) images -> 3D points in the left camera frame.

:func:`triangulate` undistorts both point sets into ideal pixel coordinates (``undistortPoints`` with an
explicit termination criterion: OpenCV's default stops after 5 iterations, which leaves tenths of a
pixel near the image border under strong distortion), moves each pair onto its epipolar lines
(the optimal two-view correction of ``correctMatches``; by default Lindstrom's vectorized "niter2"
form of it, which gives the same points to 1e-9 px about 80 times faster than ``cv2.correctMatches``,
measured on 2000 points) and triangulates with the projection matrices
``K1 [I | 0]`` and ``K2 [R | T]``. Those are the unrectified cameras, so the points come out in the left
camera's unrectified optical frame directly (the rectified-frame trap: triangulating with ``P1, P2``
from ``stereoRectify`` gives points in the *rectified* left frame, which is ``R1`` times the camera
frame; :func:`triangulate_rectified` undoes that with ``R1.T``).
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.camera import Camera, StereoRig

__all__ = [
    "UNDISTORT_CRITERIA",
    "undistort_pixels",
    "correct_matches",
    "triangulate",
    "triangulate_ideal",
    "triangulate_rectified",
    "reprojection_errors",
    "epipolar_distances",
]

#: ``undistortPoints`` termination: up to 40 iterations or a step below 1e-9 (normalized units)
UNDISTORT_CRITERIA: tuple[int, int, float] = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 40, 1e-9)


def _pts2(uv: ArrayLike, name: str) -> NDArray[np.float64]:
    a = np.asarray(uv, dtype=np.float64)
    if a.size == 0:
        return a.reshape(0, 2)
    if a.shape[-1] != 2:
        raise ValueError(f"{name}: expected shape (N, 2), got {a.shape}")
    return a.reshape(-1, 2)


def undistort_pixels(
    cam: Camera, uv: ArrayLike, P: ArrayLike | None = None, R: ArrayLike | None = None
) -> NDArray[np.float64]:
    """Remove lens distortion from raw pixels.

    Parameters
    ----------
    cam : Camera
    uv : array-like, shape (N, 2)
        Raw (distorted) pixel coordinates.
    P : array-like, shape (3, 3) or (3, 4), optional
        New projection; default ``cam.K`` (ideal pixels of the same camera). Pass ``np.eye(3)`` for
        normalized coordinates.
    R : array-like, shape (3, 3), optional
        Rectifying rotation (``R1``/``R2`` of ``stereoRectify``).

    Returns
    -------
    ndarray, shape (N, 2)
    """
    pts = _pts2(uv, "uv")
    if len(pts) == 0:
        return pts
    P = cam.K if P is None else np.asarray(P, dtype=np.float64)
    R = None if R is None else np.asarray(R, dtype=np.float64)
    out = cv2.undistortPoints(pts.reshape(-1, 1, 2), cam.K, cam.D, R=R, P=P, criteria=UNDISTORT_CRITERIA)
    return np.asarray(out, dtype=np.float64).reshape(-1, 2)


def _fundamental_ideal(rig: StereoRig) -> NDArray[np.float64]:
    """F between the ideal (undistorted) pixel coordinates of both cameras."""
    return rig.fundamental()


def _projections(rig: StereoRig) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The projection matrices (3, 4) of both cameras' ideal images in the left camera frame."""
    return (
        rig.left.K @ np.hstack([np.eye(3), np.zeros((3, 1))]),
        rig.right.K @ np.hstack([rig.R, rig.T.reshape(3, 1)]),
    )


def correct_matches(
    F: ArrayLike, x_left: ArrayLike, x_right: ArrayLike, method: str = "niter2"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Move matched points onto their epipolar lines with the least squared pixel change.

    Parameters
    ----------
    F : array-like, shape (3, 3)
        Fundamental matrix with ``x_right^T F x_left = 0``.
    x_left, x_right : array-like, shape (N, 2)
        Ideal (undistorted) pixel coordinates.
    method : {"niter2", "opencv"}
        ``"niter2"``: P. Lindstrom, "Triangulation made easy" (CVPR 2010), two iterations, vectorized
        numpy; ``"opencv"``: ``cv2.correctMatches`` (Hartley-Sturm polynomial per point).

    Returns
    -------
    tuple of ndarray, shape (N, 2) each
        Corrected left and right points.
    """
    F = np.asarray(F, dtype=np.float64).reshape(3, 3)
    x1 = _pts2(x_left, "x_left")
    x2 = _pts2(x_right, "x_right")
    if method == "opencv":
        a, b = cv2.correctMatches(F, x1.reshape(1, -1, 2), x2.reshape(1, -1, 2))
        return np.asarray(a, np.float64).reshape(-1, 2), np.asarray(b, np.float64).reshape(-1, 2)
    if method != "niter2":
        raise ValueError(f"method: expected 'niter2' or 'opencv', got {method!r}")
    # Lindstrom's notation: constraint x^T E x' = 0 with x = right point, x' = left point, E = F
    Es = F[:2, :2]
    h1 = np.column_stack([x1, np.ones(len(x1))])
    h2 = np.column_stack([x2, np.ones(len(x2))])
    Fx1 = h1 @ F.T
    n = Fx1[:, :2]  # S E x'
    n_ = (h2 @ F)[:, :2]  # S E^T x
    a = np.einsum("ni,ij,nj->n", n, Es, n_)
    b = 0.5 * (np.sum(n * n, axis=1) + np.sum(n_ * n_, axis=1))
    c = np.sum(h2 * Fx1, axis=1)
    d = np.sqrt(np.maximum(b * b - a * c, 0.0))
    lam = c / (b + d)
    dx, dx_ = lam[:, None] * n, lam[:, None] * n_
    n = n - dx_ @ Es.T
    n_ = n_ - dx @ Es
    den = np.sum(n * n, axis=1) + np.sum(n_ * n_, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = np.where(den > 0, lam * 2.0 * d / den, 0.0)
    return x1 - lam[:, None] * n_, x2 - lam[:, None] * n


def _matched(a: ArrayLike, b: ArrayLike, name_a: str, name_b: str) -> tuple[NDArray, NDArray]:
    """Two (N, 2) point sets of the same shape (their parameter names in the error)."""
    pa, pb = _pts2(a, name_a), _pts2(b, name_b)
    if pa.shape != pb.shape:
        raise ValueError(f"{name_a} {pa.shape} and {name_b} {pb.shape} differ in shape")
    return pa, pb


def triangulate(
    rig: StereoRig, uv_left: ArrayLike, uv_right: ArrayLike, correct: bool = True, method: str = "niter2"
) -> NDArray[np.float64]:
    """Triangulate matched raw pixels into the left camera's (unrectified) optical frame.

    Parameters
    ----------
    rig : StereoRig
        Calibrated rig (``x_right = R x_left + T``).
    uv_left, uv_right : array-like, shape (N, 2)
        Raw pixel coordinates of the same points in the left and right image.
    correct : bool
        Apply the optimal correction onto the epipolar geometry (``correctMatches``) first.
    method : {"niter2", "opencv"}
        How to correct, see :func:`correct_matches`.

    Returns
    -------
    ndarray, shape (N, 3), float64
        Points in the left camera frame, in the units of ``rig.T``.
    """
    ul, ur = _matched(uv_left, uv_right, "uv_left", "uv_right")
    if len(ul) == 0:
        return np.zeros((0, 3))
    return triangulate_ideal(
        rig, undistort_pixels(rig.left, ul), undistort_pixels(rig.right, ur), correct, method
    )


def triangulate_ideal(
    rig: StereoRig,
    ideal_left: ArrayLike,
    ideal_right: ArrayLike,
    correct: bool = True,
    method: str = "niter2",
) -> NDArray[np.float64]:
    """:func:`triangulate` of points already in ideal (undistorted) pixels of both cameras.

    Parameters
    ----------
    rig : StereoRig
    ideal_left, ideal_right : array-like, shape (N, 2)
        Ideal pixel coordinates (``undistort_pixels``), e.g. mapped by homographies of ideal images.
    correct, method
        As for :func:`triangulate`.

    Returns
    -------
    ndarray, shape (N, 3), float64
        Points in the left camera frame.
    """
    il, ir = _matched(ideal_left, ideal_right, "ideal_left", "ideal_right")
    if len(il) == 0:
        return np.zeros((0, 3))
    if correct and method == "niter2":
        # the same steps compiled, point by point (numpy's many small operations on a few dozen points
        # took ten times the arithmetic)
        il, ir = _niter2_compiled()(_fundamental_ideal(rig), il, ir)
    elif correct:
        cl, cr = correct_matches(_fundamental_ideal(rig), il, ir, method)
        # guard against degenerate rows (e.g. a point at an epipole)
        bad = ~(np.isfinite(cl).all(axis=1) & np.isfinite(cr).all(axis=1))
        if bad.any():
            cl[bad], cr[bad] = il[bad], ir[bad]
        il, ir = cl, cr
    P1, P2 = rig.derived("P_ideal", _projections)
    Xh = cv2.triangulatePoints(P1, P2, il.T.copy(), ir.T.copy())
    return (Xh[:3] / Xh[3]).T.astype(np.float64)


_NITER2 = None


def _niter2_compiled():
    """:func:`_niter2` compiled (numba imported on first use: the calibration modules load without it)."""
    global _NITER2
    if _NITER2 is None:
        from numba import njit

        _NITER2 = njit(cache=True)(_niter2)
    return _NITER2


def _niter2(F, il, ir):  # pragma: no cover - compiled
    """:func:`correct_matches` (``niter2``) point by point, a pair it would leave non-finite kept as it
    was; returns the corrected left and right points (N, 2) each.
    """
    n = il.shape[0]
    cl = np.empty((n, 2))
    cr = np.empty((n, 2))
    for i in range(n):
        x1, y1, x2, y2 = il[i, 0], il[i, 1], ir[i, 0], ir[i, 1]
        # Lindstrom's notation: x = right point, x' = left point, E = F
        f0 = F[0, 0] * x1 + F[0, 1] * y1 + F[0, 2]
        f1 = F[1, 0] * x1 + F[1, 1] * y1 + F[1, 2]
        f2 = F[2, 0] * x1 + F[2, 1] * y1 + F[2, 2]
        m0 = F[0, 0] * x2 + F[1, 0] * y2 + F[2, 0]
        m1 = F[0, 1] * x2 + F[1, 1] * y2 + F[2, 1]
        a = f0 * (F[0, 0] * m0 + F[0, 1] * m1) + f1 * (F[1, 0] * m0 + F[1, 1] * m1)
        b = 0.5 * (f0 * f0 + f1 * f1 + m0 * m0 + m1 * m1)
        c = x2 * f0 + y2 * f1 + f2
        d = np.sqrt(max(b * b - a * c, 0.0))
        lam = c / (b + d)
        dx0, dx1, du0, du1 = lam * f0, lam * f1, lam * m0, lam * m1
        n0 = f0 - (F[0, 0] * du0 + F[0, 1] * du1)
        n1 = f1 - (F[1, 0] * du0 + F[1, 1] * du1)
        k0 = m0 - (F[0, 0] * dx0 + F[1, 0] * dx1)
        k1 = m1 - (F[0, 1] * dx0 + F[1, 1] * dx1)
        den = n0 * n0 + n1 * n1 + k0 * k0 + k1 * k1
        lam = lam * 2.0 * d / den if den > 0 else 0.0
        c1x, c1y, c2x, c2y = x1 - lam * k0, y1 - lam * k1, x2 - lam * n0, y2 - lam * n1
        if np.isfinite(c1x) and np.isfinite(c1y) and np.isfinite(c2x) and np.isfinite(c2y):
            x1, y1, x2, y2 = c1x, c1y, c2x, c2y
        cl[i, 0], cl[i, 1], cr[i, 0], cr[i, 1] = x1, y1, x2, y2
    return cl, cr


def triangulate_rectified(
    P1: ArrayLike,
    P2_or_Q: ArrayLike,
    uv_left_rect: ArrayLike,
    disparity: ArrayLike,
    R1: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Triangulate points of an already rectified pair from their disparity.

    Parameters
    ----------
    P1 : array-like, shape (3, 4)
        Left rectified projection (``stereoRectify``); used only to check the input.
    P2_or_Q : array-like, shape (3, 4) or (4, 4)
        The right rectified projection ``P2`` (baseline ``-P2[0, 3] / P2[0, 0]``) or the
        disparity-to-depth matrix ``Q``.
    uv_left_rect : array-like, shape (N, 2)
        Pixels in the rectified left image.
    disparity : array-like, shape (N,)
        ``x_left - x_right`` in rectified pixels.
    R1 : array-like, shape (3, 3), optional
        Left rectifying rotation. Given, the points are returned in the left camera's *unrectified*
        frame (``R1.T @ X_rect``); otherwise in the rectified left frame.

    Returns
    -------
    ndarray, shape (N, 3)
    """
    uv = _pts2(uv_left_rect, "uv_left_rect")
    d = np.asarray(disparity, dtype=np.float64).reshape(-1)
    if len(d) != len(uv):
        raise ValueError(f"disparity has {len(d)} values for {len(uv)} points")
    M = np.asarray(P2_or_Q, dtype=np.float64)
    if M.shape == (4, 4):
        Q = M
    elif M.shape == (3, 4):
        P1a = np.asarray(P1, dtype=np.float64)
        f, cx, cy = P1a[0, 0], P1a[0, 2], P1a[1, 2]
        Tx = M[0, 3] / M[0, 0]  # = -baseline (P2[0,3] = -f * B)
        cx2 = M[0, 2]
        Q = np.array([[1, 0, 0, -cx], [0, 1, 0, -cy], [0, 0, 0, f], [0, 0, -1 / Tx, (cx - cx2) / Tx]])
    else:
        raise ValueError(f"P2_or_Q: expected shape (3, 4) or (4, 4), got {M.shape}")
    h = np.column_stack([uv, d, np.ones(len(d))]) @ Q.T
    with np.errstate(divide="ignore", invalid="ignore"):
        X = h[:, :3] / h[:, 3:4]
    if R1 is not None:
        X = X @ np.asarray(R1, dtype=np.float64).reshape(3, 3)  # row-wise R1.T @ x
    return X


def reprojection_errors(
    rig: StereoRig, X: ArrayLike, uv_left: ArrayLike, uv_right: ArrayLike
) -> NDArray[np.float64]:
    """Pixel distance between projected points and observed raw pixels.

    Parameters
    ----------
    rig : StereoRig
    X : array-like, shape (N, 3)
        Points in the left camera frame.
    uv_left, uv_right : array-like, shape (N, 2)
        Observed raw pixels.

    Returns
    -------
    ndarray, shape (N, 2)
        Column 0 the left image's error, column 1 the right image's (px).
    """
    X = np.asarray(X, dtype=np.float64).reshape(-1, 3)
    pl, pr = rig.project(X)
    el = np.linalg.norm(pl - _pts2(uv_left, "uv_left"), axis=1)
    er = np.linalg.norm(pr - _pts2(uv_right, "uv_right"), axis=1)
    return np.column_stack([el, er])


def epipolar_distances(rig: StereoRig, uv_left: ArrayLike, uv_right: ArrayLike) -> NDArray[np.float64]:
    """Point-to-epipolar-line distances of matched raw pixels, in ideal (undistorted) pixels.

    Returns
    -------
    ndarray, shape (N, 2)
        Column 0: distance of the left point to the epipolar line of its right match (left image);
        column 1: the right point to the line of its left match (right image). The figure
        ``epipolar_px`` is the mean over both columns (OpenCV's C++ sample reports their *sum*).
    """
    il = undistort_pixels(rig.left, uv_left)
    ir = undistort_pixels(rig.right, uv_right)
    if len(il) == 0:
        return np.zeros((0, 2))
    F = _fundamental_ideal(rig)
    hl = np.column_stack([il, np.ones(len(il))])
    hr = np.column_stack([ir, np.ones(len(ir))])
    lr = hl @ F.T  # lines in the right image
    ll = hr @ F  # lines in the left image
    dr = np.abs(np.sum(lr * hr, axis=1)) / np.linalg.norm(lr[:, :2], axis=1)
    dl = np.abs(np.sum(ll * hl, axis=1)) / np.linalg.norm(ll[:, :2], axis=1)
    return np.column_stack([dl, dr])
