"""Stereo calibration from chessboard image pairs, with the checks that catch silent failures.

Method (:func:`calibrate_stereo`):

1. Pair the images (:func:`~pickplace.calibration.images.find_image_pairs`), check they all have one
   size, detect the board in every image (:func:`pickplace.calibration.board.detect_board`), make the
   corner order of each pair agree (:func:`~pickplace.calibration.board.consistent_pair_order`). A
   ``--board`` that is smaller than the printed one is caught here: ``findChessboardCornersSB`` "finds"
   sub-grids, so a few detections are re-run with ``CALIB_CB_LARGER``; a bigger grid there is an
   :class:`~pickplace.errors.InputError`.
2. ``calibrateCamera`` per camera (5 distortion coefficients) on every view where that camera sees the
   board; views whose per-view RMS is far above the rest (above ``median + k * MAD``, twice the median
   and an absolute floor) are rejected with the reason, and the camera is calibrated again.
3. ``stereoCalibrate`` with the intrinsics fixed (``CALIB_FIX_INTRINSIC``, OpenCV's default; the
   overload with per-view errors takes ``R`` and ``T`` positionally) on the pairs seen by both cameras.
   Optionally (``StereoCalibOptions.joint_refine``) a final ``stereoCalibrate`` with all parameters free
   (``CALIB_USE_INTRINSIC_GUESS | CALIB_USE_EXTRINSIC_GUESS``) starting from there. The figure
   ``rms_stereo`` is always the one with the intrinsics fixed.
4. Rectification (``stereoRectify``), then the figures a person judges the calibration by: epipolar
   error (mean distance of a corner to the epipolar line of its match, per image), rectified row
   alignment, triangulated square size against the nominal one, image coverage of the corners.

The checks shared with the mono calibration live in :mod:`pickplace.calibration.checks`, the writers of
``stereo.yaml`` and ROS ``camera_info`` in :mod:`pickplace.calibration.stereo_io`.

Problems are sorted into ``errors`` (the result must not be used: RMS above 1 px, square size off by
more than 2 %) and ``warnings`` (few views, poor coverage, rejected views); each says what to do.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.board import (
    BoardDetection,
    BoardDetectOptions,
    board_points,
    board_symmetric,
    consistent_pair_order,
    detect_board,
    find_board_pattern,
)
from pickplace.calibration.checks import (
    coverage_grid,
    reject_outlier_views,
    similarity_scale,
    square_sizes,
    view_diversity,
)
from pickplace.calibration.images import as_pairs, load_image_pairs, pair_name
from pickplace.calibration.triangulate import epipolar_distances, triangulate, undistort_pixels
from pickplace.camera import Camera, Rectification, StereoRig
from pickplace.errors import CheckFailed, InputError

__all__ = [
    "StereoCalibOptions",
    "ViewRecord",
    "StereoCalibration",
    "calibrate_stereo",
    "calibrate_from_detections",
    "stereo_calibrate",
]

_CALIB_CRITERIA = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 200, 1e-12)


@dataclass(frozen=True)
class StereoCalibOptions:
    """Options of :func:`calibrate_stereo`.

    Attributes
    ----------
    detect : BoardDetectOptions
        Chessboard detection.
    min_pairs : int
        Fewer pairs with the board in both images is an InputError.
    recommended_pairs : int
        Fewer gives a warning.
    reject_k : float
        A view is rejected when its per-view RMS exceeds ``median + reject_k * 1.4826 * MAD`` ...
    reject_floor_px : float
        ... and this absolute floor ...
    reject_ratio : float
        ... and ``reject_ratio`` times the median.
    max_reject_fraction : float
        Never reject more than this fraction of a camera's views (the worst first).
    larger_checks : int
        Detections per camera re-run with ``CALIB_CB_LARGER`` to catch a too small ``--board``.
    joint_refine : bool
        Finish with ``stereoCalibrate`` on all parameters (intrinsics started from the mono results);
        kept when its RMS is not higher and no focal length or the baseline moves by 30 % or more (a
        guard against divergence only: with small boards the mono focal lengths can be off by 10 %,
        simulated, and the joint refinement is what fixes them).
        On simulated corners (1280x720, 20 views, 0.2 px noise, 8 seeds) it halves the focal length,
        baseline and rotation errors (medians 0.07 -> 0.04 %, 0.06 -> 0.035 %, 0.064 -> 0.045 deg).
    calib_flags : int
        Extra flags of ``calibrateCamera`` (default 0: k1, k2, p1, p2, k3 free).
    rms_max_px : float
        Mono or stereo RMS above this is an error.
    square_tol : float
        Relative deviation of the triangulated square size above this is an error.
    coverage_min : float
        Fraction of image cells (``coverage_cells``) holding a corner below this gives a warning.
    coverage_cells : tuple of int
        ``(nx, ny)`` cells of the coverage grid.
    min_distinct_views : int
        Fewer views that differ (mean corner shift >= ``same_view_px``) is an error: copies of one
        view constrain nothing (12 copies gave a focal length 15 % off, the baseline direction wrong).
    same_view_px : float
        Two views whose left corners differ by less than this (mean, px) count as one.
    min_tilt_spread_deg : float
        The largest angle between two views' board normals below this is an error: boards in parallel
        planes leave the focal length unobservable (Zhang's method needs tilted views).
    alpha : float
        ``stereoRectify`` free scaling (0: only valid pixels, 1: all source pixels).
    workers : int
        Threads for the board detection.
    """

    detect: BoardDetectOptions = field(default_factory=BoardDetectOptions)
    min_pairs: int = 5
    recommended_pairs: int = 10
    reject_k: float = 5.0
    reject_floor_px: float = 0.5
    reject_ratio: float = 2.0
    max_reject_fraction: float = 0.3
    larger_checks: int = 3
    joint_refine: bool = True
    calib_flags: int = 0
    rms_max_px: float = 1.0
    square_tol: float = 0.02
    coverage_min: float = 0.5
    coverage_cells: tuple[int, int] = (8, 6)
    min_distinct_views: int = 4
    same_view_px: float = 2.0
    min_tilt_spread_deg: float = 10.0
    alpha: float = 0.0
    workers: int = 4


@dataclass(frozen=True)
class ViewRecord:
    """One image pair and what became of it.

    Attributes
    ----------
    name : str
        Pair name (the common part of the file names).
    left, right : str
        Image paths.
    found_left, found_right : bool
        Board detected in each image.
    used_left, used_right, used_stereo : bool
        Used in the left / right mono calibration and in the stereo calibration.
    rms_left, rms_right : float or None
        Per-view RMS (px) of the final mono calibrations (of the first one for rejected views).
    rms_stereo : tuple of float or None
        Per-view RMS of the stereo calibration, (left, right) px.
    square_rel_err : float or None
        Triangulated square size (whole-board similarity fit) / nominal - 1 for this pair.
    reason : str or None
        Why the view was not used (fully).
    """

    name: str
    left: str
    right: str
    found_left: bool
    found_right: bool
    used_left: bool = False
    used_right: bool = False
    used_stereo: bool = False
    rms_left: float | None = None
    rms_right: float | None = None
    rms_stereo: tuple[float, float] | None = None
    square_rel_err: float | None = None
    reason: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """The view record as a plain dict (``rms_stereo`` as a list or None)."""
        d = dict(self.__dict__)
        d["rms_stereo"] = None if self.rms_stereo is None else list(self.rms_stereo)
        return d


@dataclass(frozen=True)
class StereoCalibration:
    """Result of :func:`calibrate_stereo`.

    Attributes
    ----------
    rig : StereoRig
        The calibrated rig (``x_right = R x_left + T``, T in the units of ``square``).
    board : tuple of int
        ``(cols, rows)`` inner corners.
    square : float
        Nominal square size (m, or any unit: the unit of T).
    rms_left, rms_right : float
        Mono RMS reprojection error (px) after rejection.
    rms_stereo : float
        Stereo RMS with the intrinsics fixed (px).
    rms_stereo_joint : float or None
        Stereo RMS after the joint refinement (when run).
    epipolar_px : float
        Mean distance of a corner to its epipolar line, per image (px, ideal pixels).
    row_alignment_px : float
        Mean ``|y_left - y_right|`` of the corners after rectification (px).
    square_size : float
        Triangulated square size: median over the pairs of the scale of the least-squares similarity
        transform from the board model to the triangulated corners, times ``square``. This is the
        figure checked against ``square_tol``.
    square_rel_err : float
        ``square_size / square - 1``.
    square_size_neighbours : float
        Mean distance of neighbouring triangulated corners. Noise biases it upwards by about
        ``sigma_3d^2 / (2 square)`` (simulated: +2.5 % for the 2 cm squares of workcells/ur5_table.yaml
        at 640x360 where the whole-board fit is within 0.02 %; +0.02 % on OpenCV's sample pairs), so
        it is reported, not checked.
    coverage_left, coverage_right : float
        Fraction of coverage-grid cells holding at least one corner.
    views : tuple of ViewRecord
    rectification : Rectification
    warnings, errors : tuple of str
        Problems found; ``errors`` mean the result must not be used.
    corners_left, corners_right : tuple of ndarray
        Corners (N, 2) of the views used in the stereo calibration (for reports).
    std_left, std_right : ndarray, shape (9,)
        Standard deviations of ``fx, fy, cx, cy, k1, k2, p1, p2, k3`` from ``calibrateCamera``.
    """

    rig: StereoRig
    board: tuple[int, int]
    square: float
    rms_left: float
    rms_right: float
    rms_stereo: float
    rms_stereo_joint: float | None
    epipolar_px: float
    row_alignment_px: float
    square_size: float
    square_rel_err: float
    square_size_neighbours: float
    coverage_left: float
    coverage_right: float
    views: tuple[ViewRecord, ...]
    rectification: Rectification
    warnings: tuple[str, ...] = ()
    errors: tuple[str, ...] = ()
    corners_left: tuple[NDArray[np.float64], ...] = field(default=(), repr=False, compare=False)
    corners_right: tuple[NDArray[np.float64], ...] = field(default=(), repr=False, compare=False)
    std_left: NDArray[np.float64] | None = field(default=None, repr=False, compare=False)
    std_right: NDArray[np.float64] | None = field(default=None, repr=False, compare=False)

    @property
    def ok(self) -> bool:
        """True when no check failed (``errors`` is empty)."""
        return not self.errors

    @property
    def image_size(self) -> tuple[int, int]:
        """``(width, height)`` of the calibrated images in pixels."""
        return self.rig.image_size

    def views_used(self) -> list[ViewRecord]:
        """The views that went into the stereo calibration."""
        return [v for v in self.views if v.used_stereo]

    def views_rejected(self) -> list[ViewRecord]:
        """The views left out of the stereo calibration (each with its ``reason``)."""
        return [v for v in self.views if not v.used_stereo]

    def check(self) -> None:
        """Raise :class:`CheckFailed` with every error when the calibration must not be used."""
        if self.errors:
            raise CheckFailed("; ".join(self.errors))

    def summary(self) -> dict[str, Any]:
        """The figures, as plain numbers (what stereo.yaml and the report print)."""
        return {
            "image_size": list(self.image_size),
            "board": {"cols": self.board[0], "rows": self.board[1], "square": self.square},
            "pairs_used": len(self.views_used()),
            "pairs_total": len(self.views),
            "rms_left": self.rms_left,
            "rms_right": self.rms_right,
            "rms_stereo": self.rms_stereo,
            "rms_stereo_joint": self.rms_stereo_joint,
            "epipolar_px": self.epipolar_px,
            "row_alignment_px": self.row_alignment_px,
            "square_size": self.square_size,
            "square_rel_err": self.square_rel_err,
            "square_size_neighbours": self.square_size_neighbours,
            "coverage_left": self.coverage_left,
            "coverage_right": self.coverage_right,
            "baseline": self.rig.baseline,
        }

    def to_dict(self) -> dict[str, Any]:
        """The :meth:`summary` plus the matrices (K1, D1, K2, D2, R, T) and every view, as plain data."""
        from pickplace.io import to_builtin

        d = self.summary()
        d.update(
            {
                "K1": self.rig.left.K,
                "D1": self.rig.left.D,
                "K2": self.rig.right.K,
                "D2": self.rig.right.D,
                "R": self.rig.R,
                "T": self.rig.T,
                "views": [v.to_dict() for v in self.views],
                "warnings": list(self.warnings),
                "errors": list(self.errors),
            }
        )
        return to_builtin(d)


# ------------------------------------------------------------------------------------------ helpers
def _calibrate_mono(obj: NDArray, pts: list[NDArray], size: tuple[int, int], flags: int):
    o = [obj.astype(np.float32)] * len(pts)
    p = [c.astype(np.float32).reshape(-1, 1, 2) for c in pts]
    rms, K, D, _, _, std_i, _, per_view = cv2.calibrateCameraExtended(
        o, p, size, None, None, flags=flags, criteria=_CALIB_CRITERIA
    )
    per_view = np.asarray(per_view).reshape(-1)
    return float(rms), K, D.reshape(-1)[:5], per_view, np.asarray(std_i).reshape(-1)[:9]


def stereo_calibrate(
    obj: Sequence[NDArray],
    pts_left: Sequence[NDArray],
    pts_right: Sequence[NDArray],
    intrinsics: tuple[NDArray, NDArray, NDArray, NDArray],
    size: tuple[int, int],
    flags: int,
    R0: NDArray | None = None,
    T0: NDArray | None = None,
) -> tuple[float, NDArray, NDArray, NDArray, NDArray, NDArray, NDArray, NDArray]:
    """``cv2.stereoCalibrate`` on per-view board points ``(N_i, 3)`` and pixels ``(N_i, 2)``.

    Returns ``rms, K1, D1 (5,), K2, D2 (5,), R, T (3,), per-view errors (n, 2)``.
    """
    K1, D1, K2, D2 = intrinsics
    R0 = np.eye(3) if R0 is None else R0
    T0 = np.zeros((3, 1)) if T0 is None else np.asarray(T0).reshape(3, 1)
    # the per-view-errors overload needs R and T positionally (and perViewErrors named, or the
    # first overload, without per-view errors, is picked)
    out = cv2.stereoCalibrate(
        [np.asarray(o, np.float32).reshape(-1, 1, 3) for o in obj],
        [np.asarray(p, np.float32).reshape(-1, 1, 2) for p in pts_left],
        [np.asarray(p, np.float32).reshape(-1, 1, 2) for p in pts_right],
        K1.copy(),
        D1.copy(),
        K2.copy(),
        D2.copy(),
        size,
        R0.copy(),
        T0.copy(),
        perViewErrors=None,
        flags=flags,
        criteria=_CALIB_CRITERIA,
    )
    rms, K1o, D1o, K2o, D2o, R, T, _E, _F, pv = out
    return (
        float(rms),
        K1o,
        D1o.reshape(-1)[:5],
        K2o,
        D2o.reshape(-1)[:5],
        R,
        T.reshape(3),
        np.asarray(pv).reshape(-1, 2),
    )


# ------------------------------------------------------------------------------------------ main
def calibrate_stereo(
    pairs: str | Path | Sequence[tuple[str | Path, str | Path]],
    board: tuple[int, int] | None,
    square_m: float,
    options: StereoCalibOptions | None = None,
) -> StereoCalibration:
    """Calibrate a stereo rig from chessboard image pairs.

    Parameters
    ----------
    pairs : folder or list of (left, right) image paths
        A folder is paired by :func:`find_image_pairs`.
    board : tuple of int or None
        ``(cols, rows)`` inner corners; None finds it (:func:`find_board_pattern`).
    square_m : float
        Square size (m). The rig's ``T`` and all triangulated sizes are in this unit.
    options : StereoCalibOptions, optional

    Returns
    -------
    StereoCalibration
        Check ``.errors`` (or call ``.check()``) before using it.

    Raises
    ------
    InputError
        Unpaired images, pairs of two sizes (naming a file of each), a board found in fewer than
        ``min_pairs`` pairs, a ``board`` smaller than the printed one. A pair with an unreadable image
        or whose two images differ in size is dropped and named in ``warnings`` instead; the
        calibration goes on with the rest.
    """
    opt = options or StereoCalibOptions()
    square = float(square_m)
    if not square > 0:
        raise InputError(f"`square`: must be a positive size, got {square}")
    plist, grays_l, grays_r, dropped = load_image_pairs(as_pairs(pairs))
    h0, w0 = grays_l[0].shape[:2]
    size = (w0, h0)
    n = len(plist)
    if board is None:
        board = find_board_pattern(grays_l[:6] + grays_r[:6], options=opt.detect)  # a sample is enough
    board = (int(board[0]), int(board[1]))
    det_opt = replace(opt.detect, check_larger=False)
    chk_opt = replace(opt.detect, check_larger=True)
    k = max(0, opt.larger_checks)
    # a few images first, also looking for a bigger grid: a wrong --board fails before the long run
    jobs = [(g, chk_opt if j < k else det_opt) for grays in (grays_l, grays_r) for j, g in enumerate(grays)]
    with ThreadPoolExecutor(max_workers=max(1, opt.workers)) as ex:  # OpenCV releases the GIL
        first = [(g, o) for g, o in jobs if o is chk_opt]
        sample = list(ex.map(lambda go: detect_board(go[0], board, go[1]), first))
        _check_larger(board, sample, opt, final=False)
        rest = list(
            ex.map(
                lambda go: detect_board(go[0], board, go[1]), [(g, o) for g, o in jobs if o is not chk_opt]
            )
        )
    it_s, it_r = iter(sample), iter(rest)
    dets = [next(it_s) if o is chk_opt else next(it_r) for _, o in jobs]
    dl: list[BoardDetection | None] = dets[:n]
    dr: list[BoardDetection | None] = dets[n:]
    if k and not any(d is not None for d in sample):
        late = [(g, d) for g, d in zip(grays_l + grays_r, dl + dr, strict=True) if d is not None][: 2 * k]
        _check_larger(board, [detect_board(g, board, chk_opt) for g, _ in late], opt, final=True)
    names = [pair_name(a, b) for a, b in plist]
    try:
        calib = calibrate_from_detections(
            dl, dr, size, board, square, opt, names=names, paths=[(str(a), str(b)) for a, b in plist]
        )
    except InputError as e:
        if not dropped:
            raise
        raise InputError(f"{e}; besides, {'; '.join(dropped[:3])}") from None
    return replace(calib, warnings=(*dropped, *calib.warnings)) if dropped else calib


def calibrate_from_detections(
    dets_left: Sequence[BoardDetection | None],
    dets_right: Sequence[BoardDetection | None],
    image_size: tuple[int, int],
    board: tuple[int, int],
    square_m: float,
    options: StereoCalibOptions | None = None,
    names: Sequence[str] | None = None,
    paths: Sequence[tuple[str, str]] | None = None,
) -> StereoCalibration:
    """The calibration of :func:`calibrate_stereo` from corners already detected (or simulated).

    Parameters
    ----------
    dets_left, dets_right : sequence of BoardDetection or None
        One entry per pair (None: board not found in that image).
    image_size : tuple of int
        ``(width, height)``.
    board : tuple of int
    square_m : float
    options : StereoCalibOptions, optional
    names : sequence of str, optional
        View names (default ``"0", "1", ...``).
    paths : sequence of (str, str), optional
        Image paths per pair (for the records).

    Returns
    -------
    StereoCalibration
    """
    opt = options or StereoCalibOptions()
    square = float(square_m)
    dl = list(dets_left)
    dr = list(dets_right)
    n = len(dl)
    if len(dr) != n:
        raise ValueError(f"{n} left and {len(dr)} right detections")
    names = list(names) if names is not None else [str(i) for i in range(n)]
    paths = list(paths) if paths is not None else [("", "")] * n
    plist = paths
    size = (int(image_size[0]), int(image_size[1]))
    board = (int(board[0]), int(board[1]))
    btxt = f"{board[0]}x{board[1]}"
    nl = sum(d is not None for d in dl)
    nr = sum(d is not None for d in dr)
    both = [i for i in range(n) if dl[i] is not None and dr[i] is not None]
    if len(both) < opt.min_pairs:
        raise InputError(
            f"board {btxt} found in {nl}/{n} left images, {nr}/{n} right images and "
            f"{len(both)}/{n} pairs; at least {opt.min_pairs} pairs are needed — check "
            "`board` (inner corners, COLSxROWS) or use `board` auto, and the images"
        )
    for i in both:
        dr[i] = consistent_pair_order(dl[i], dr[i])

    obj = board_points(board, square)
    reasons: dict[int, list[str]] = {i: [] for i in range(n)}
    warnings: list[str] = []
    mono = {}
    first_rms: dict[str, dict[int, float]] = {}
    for side, dets in (("left", dl), ("right", dr)):
        idx = [i for i in range(n) if dets[i] is not None]
        rms, K, D, per_view, std = _calibrate_mono(obj, [dets[i].corners for i in idx], size, opt.calib_flags)
        first_rms[side] = {i: float(e) for i, e in zip(idx, per_view, strict=True)}
        bad, rule = reject_outlier_views(per_view, opt)
        if bad and len(idx) - len(bad) >= opt.min_pairs:
            for b in bad:
                reasons[idx[b]].append(f"{side} view RMS {per_view[b]:.2f} px {rule}")
            keep = [i for j, i in enumerate(idx) if j not in set(bad)]
            warnings.append(
                f"{side}: rejected {len(bad)} view(s) far above the rest "
                f"({', '.join(names[idx[b]] for b in bad)}): look at them (blur, wrong corners)"
            )
            rms, K, D, per_view, std = _calibrate_mono(
                obj, [dets[i].corners for i in keep], size, opt.calib_flags
            )
            idx = keep
        mono[side] = (rms, K, D, {i: float(e) for i, e in zip(idx, per_view, strict=True)}, std)

    used = [i for i in both if i in mono["left"][3] and i in mono["right"][3]]
    if len(used) < opt.min_pairs:
        raise InputError(
            f"only {len(used)} pairs left after rejecting bad views (of {len(both)} with the "
            f"board {btxt} in both images); at least {opt.min_pairs} are needed"
        )
    rmsL, K1, D1, pvL, stdL = mono["left"]
    rmsR, K2, D2, pvR, stdR = mono["right"]
    cam_l = Camera(K1, D1, size)
    cam_r = Camera(K2, D2, size)

    def stereo(used_idx, K1, D1, K2, D2, flags, R0=None, T0=None):
        return stereo_calibrate(
            [obj] * len(used_idx),
            [dl[i].corners for i in used_idx],
            [dr[i].corners for i in used_idx],
            (K1, D1, K2, D2),
            size,
            flags,
            R0,
            T0,
        )

    rmsS, _, _, _, _, R, T, pvS = stereo(used, K1, D1, K2, D2, cv2.CALIB_FIX_INTRINSIC)
    rig = StereoRig(cam_l, cam_r, R, T)
    if board_symmetric(board):
        # with the geometry known, re-check the corner order of every pair by the epipolar distance
        F_raw = rig.fundamental()
        changed = False
        for i in used:
            fixed = consistent_pair_order(dl[i], dr[i], F=F_raw)
            if fixed is not dr[i]:
                dr[i], changed = fixed, True
        if changed:
            rmsS, _, _, _, _, R, T, pvS = stereo(used, K1, D1, K2, D2, cv2.CALIB_FIX_INTRINSIC)
            rig = StereoRig(cam_l, cam_r, R, T)
    rms_joint = None
    if opt.joint_refine:
        flags = cv2.CALIB_USE_INTRINSIC_GUESS | cv2.CALIB_USE_EXTRINSIC_GUESS
        rms_j, K1j, D1j, K2j, D2j, Rj, Tj, pvJ = stereo(used, K1, D1, K2, D2, flags, R, T)
        jump = max(
            abs(K1j[0, 0] / K1[0, 0] - 1),
            abs(K2j[0, 0] / K2[0, 0] - 1),
            abs(np.linalg.norm(Tj) / np.linalg.norm(T) - 1),
        )
        if np.isfinite(rms_j) and rms_j <= rmsS * 1.001 and jump < 0.3:
            rms_joint, pvS = rms_j, pvJ
            rig = StereoRig(Camera(K1j, D1j, size), Camera(K2j, D2j, size), Rj, Tj)
        else:
            warnings.append(
                f"joint refinement rejected (RMS {rms_j:.3f} px vs {rmsS:.3f} px fixed, focal "
                f"length or baseline moved {jump * 100:.1f} %); the mono intrinsics are kept"
            )

    rect = rig.rectification(opt.alpha)
    ul = [dl[i].corners for i in used]
    ur = [dr[i].corners for i in used]
    UL, UR = np.vstack(ul), np.vstack(ur)
    epi = float(np.mean(epipolar_distances(rig, UL, UR)))
    yl = undistort_pixels(rig.left, UL, P=rect.P1, R=rect.R1)[:, 1]
    yr = undistort_pixels(rig.right, UR, P=rect.P2, R=rect.R2)[:, 1]
    row_al = float(np.mean(np.abs(yl - yr)))
    sq_nb = float(
        np.mean(np.concatenate([square_sizes(rig, dl[i].corners, dr[i].corners, board) for i in used]))
    )
    sq_view = {
        i: similarity_scale(obj, triangulate(rig, dl[i].corners, dr[i].corners)) * square for i in used
    }
    sq_mean = float(np.median(list(sq_view.values())))
    sq_rel = sq_mean / square - 1.0
    cov_l = coverage_grid(ul, size, opt.coverage_cells)
    cov_r = coverage_grid(ur, size, opt.coverage_cells)
    fl, fr = float(np.mean(cov_l > 0)), float(np.mean(cov_r > 0))

    views = []
    pv_s = {i: (float(pvS[j, 0]), float(pvS[j, 1])) for j, i in enumerate(used)}
    for i, (a, b) in enumerate(plist):
        rs = reasons[i]
        if dl[i] is None:
            rs.append(f"board {btxt} not found in the left image")
        if dr[i] is None:
            rs.append(f"board {btxt} not found in the right image")
        views.append(
            ViewRecord(
                name=names[i],
                left=a,
                right=b,
                found_left=dl[i] is not None,
                found_right=dr[i] is not None,
                used_left=i in pvL,
                used_right=i in pvR,
                used_stereo=i in pv_s,
                rms_left=pvL.get(i, first_rms["left"].get(i)),
                rms_right=pvR.get(i, first_rms["right"].get(i)),
                rms_stereo=pv_s.get(i),
                square_rel_err=float(sq_view[i] / square - 1.0) if i in sq_view else None,
                reason="; ".join(rs) or None,
            )
        )

    errors: list[str] = []
    for label, v in (("left mono", rmsL), ("right mono", rmsR), ("stereo", rmsS)):
        if v > opt.rms_max_px:
            errors.append(
                f"{label} RMS {v:.2f} px > {opt.rms_max_px:g} px — wrong `board`, blurred images "
                "or corners detected in the wrong order; check the detections (`report`)"
            )
    if abs(sq_rel) > opt.square_tol:
        errors.append(
            f"triangulated square size {sq_mean:.5g} is {sq_rel * 100:+.1f} % off the nominal "
            f"{square:g} (limit {opt.square_tol * 100:g} %) — the calibration is inconsistent"
        )
    distinct, spread = view_diversity(obj, ul, rig.left, opt.same_view_px)
    if distinct < opt.min_distinct_views:
        errors.append(
            f"only {distinct} distinct views among {len(used)} pairs (the others repeat one of them within "
            f"{opt.same_view_px:g} px) — move the board between captures: near, far, tilted, in the corners"
        )
    elif spread < opt.min_tilt_spread_deg:
        errors.append(
            f"the board was never tilted: its planes differ by at most {spread:.1f} deg (need "
            f"{opt.min_tilt_spread_deg:g}): the focal length is unobservable — add views tilted by 20-40 deg"
        )
    if len(used) < opt.recommended_pairs:
        warnings.append(
            f"only {len(used)} pairs used; {opt.recommended_pairs}-25 pairs with the board "
            "tilted and spread over the image give a reliable calibration"
        )
    for side, f in (("left", fl), ("right", fr)):
        if f < opt.coverage_min:
            warnings.append(
                f"corners cover only {f * 100:.0f} % of the {side} image "
                f"({opt.coverage_cells[0]}x{opt.coverage_cells[1]} cells) — add views with the "
                "board near the image edges and corners, where distortion is strongest"
            )
    return StereoCalibration(
        rig=rig,
        board=board,
        square=float(square),
        rms_left=rmsL,
        rms_right=rmsR,
        rms_stereo=rmsS,
        rms_stereo_joint=rms_joint,
        epipolar_px=epi,
        row_alignment_px=row_al,
        square_size=sq_mean,
        square_rel_err=sq_rel,
        square_size_neighbours=sq_nb,
        coverage_left=fl,
        coverage_right=fr,
        views=tuple(views),
        rectification=rect,
        warnings=tuple(warnings),
        errors=tuple(errors),
        corners_left=tuple(ul),
        corners_right=tuple(ur),
        std_left=stdL,
        std_right=stdR,
    )


def _check_larger(
    board: tuple[int, int], dets: Sequence[BoardDetection | None], opt: StereoCalibOptions, final: bool
) -> None:
    """InputError when most detections made with ``check_larger`` saw a grid bigger than ``board``."""
    found = [d for d in dets if d is not None]
    bigger = [d.larger_pattern for d in found if d.larger_pattern is not None]
    if found and len(bigger) * 2 > len(found):
        big = Counter((max(p), min(p)) for p in bigger).most_common(1)[0][0]
        txt = f"{big[0]}x{big[1]}"
        raise InputError(
            f"`board` {board[0]}x{board[1]}: the images show a bigger board ({txt} inner "
            f"corners in {len(bigger)}/{len(found)} checked images); findChessboardCornersSB "
            f"also 'finds' sub-grids of it — use `board` {txt} or `board` auto"
        )
