"""One camera's intrinsics from board images: pinhole with 5 or 8 distortion coefficients, or fisheye.

:func:`calibrate_camera` finds the board (chessboard or ChArUco, :mod:`pickplace.calibration.board_spec`)
in every image, calibrates with every view that has enough corners, rejects views whose reprojection
error stands out (each named with its reason), calibrates again, and runs the checks that the stereo
calibration runs: RMS, view diversity (distinct views, tilt spread) and image coverage. A ChArUco view
with part of the board hidden still counts with the corners it shows.

Distortion models (the ROS ``distortion_model`` names in brackets):

- ``plumb_bob``: ``k1, k2, p1, p2, k3`` (``cv2.calibrateCamera``) [plumb_bob]
- ``rational``: ``k1, k2, p1, p2, k3, k4, k5, k6`` (``CALIB_RATIONAL_MODEL``) [rational_polynomial]
- ``fisheye``: ``k1..k4`` of the equidistant model (``cv2.fisheye.calibrate``) [equidistant]
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.board import BoardDetectOptions
from pickplace.calibration.board_spec import ARUCO_DICTIONARIES, BoardPoints, BoardSpec, detect_board_points
from pickplace.errors import CheckFailed, InputError

__all__ = [
    "DISTORTION_MODELS",
    "MonoCalibOptions",
    "MonoView",
    "MonoCalibration",
    "calibrate_camera",
    "calibrate_from_points",
    "find_images",
    "project_points",
    "ros_mono_camera_info",
    "write_camera_calibration",
]

#: Model name -> (number of coefficients, ROS distortion_model).
DISTORTION_MODELS: dict[str, tuple[int, str]] = {
    "plumb_bob": (5, "plumb_bob"),
    "rational": (8, "rational_polynomial"),
    "fisheye": (4, "equidistant"),
}
_CRITERIA = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 200, 1e-12)


@dataclass(frozen=True)
class MonoCalibOptions:
    """Options of :func:`calibrate_camera`.

    Attributes
    ----------
    model : str
        ``plumb_bob``, ``rational`` or ``fisheye`` (:data:`DISTORTION_MODELS`).
    detect : BoardDetectOptions
        Chessboard detection.
    min_views : int
        Fewer usable views is an InputError.
    recommended_views : int
        Fewer gives a warning.
    min_corners : int
        A view with fewer corners (a mostly hidden ChArUco board) is not used.
    reject_k, reject_floor_px, reject_ratio, max_reject_fraction : float
        A view is rejected when its RMS exceeds ``max(median + reject_k * 1.4826 * MAD, reject_floor_px,
        reject_ratio * median)``; never more than ``max_reject_fraction`` of the views (the worst first).
    rms_max_px : float
        RMS above this is an error.
    coverage_min : float
        Fraction of ``coverage_cells`` holding a corner below this gives a warning.
    coverage_cells : tuple of int
    min_distinct_views : int
        Fewer views that differ (mean corner shift >= ``same_view_px`` on the corners two views share) is
        an error.
    same_view_px : float
    min_tilt_spread_deg : float
        Boards in nearly parallel planes leave the focal length unobservable: the largest angle between two
        views' board normals below this is an error.
    workers : int
        Threads for the board detection.
    """

    model: str = "plumb_bob"
    detect: BoardDetectOptions = field(default_factory=BoardDetectOptions)
    min_views: int = 5
    recommended_views: int = 10
    min_corners: int = 8
    reject_k: float = 5.0
    reject_floor_px: float = 0.5
    reject_ratio: float = 2.0
    max_reject_fraction: float = 0.3
    rms_max_px: float = 1.0
    coverage_min: float = 0.5
    coverage_cells: tuple[int, int] = (8, 6)
    min_distinct_views: int = 4
    same_view_px: float = 2.0
    min_tilt_spread_deg: float = 10.0
    workers: int = 4

    def __post_init__(self) -> None:
        if self.model not in DISTORTION_MODELS:
            raise InputError(f"`model` must be one of {', '.join(DISTORTION_MODELS)}, got '{self.model}'")


@dataclass(frozen=True)
class MonoView:
    """One image and what became of it.

    Attributes
    ----------
    name : str
        File name.
    path : str
    corners : int
        Board corners found (0: board not found).
    used : bool
    rms : float or None
        Per-view RMS reprojection error (px) in the final calibration (in the first one for a view
        rejected by it).
    reason : str or None
        Why the view was not used.
    """

    name: str
    path: str
    corners: int
    used: bool = False
    rms: float | None = None
    reason: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """The view as plain data (``rms`` and ``reason`` only when set)."""
        d: dict[str, Any] = {"name": self.name, "path": self.path, "corners": self.corners}
        if self.rms is not None:
            d["rms"] = float(self.rms)
        if self.reason:
            d["reason"] = self.reason
        return d


@dataclass(frozen=True)
class MonoCalibration:
    """Result of :func:`calibrate_camera`.

    Attributes
    ----------
    K : ndarray, shape (3, 3)
    D : ndarray, shape (n,)
        Distortion coefficients of ``model`` (5, 8 or 4).
    model : str
    image_size : tuple of int
        ``(width, height)``.
    board : BoardSpec
    rms : float
        RMS reprojection error of the views used (px).
    std : ndarray, shape (4 + n,) or None
        Standard deviations of ``fx, fy, cx, cy`` and the coefficients (``calibrateCameraExtended``);
        None for fisheye.
    coverage : float
        Fraction of coverage cells holding a corner.
    distinct_views : int
    tilt_spread_deg : float
    views : tuple of MonoView
    warnings, errors : tuple of str
        ``errors`` mean the result must not be used.
    corners : tuple of (ids, uv)
        The corners of the views used (for reports).
    """

    K: NDArray[np.float64]
    D: NDArray[np.float64]
    model: str
    image_size: tuple[int, int]
    board: BoardSpec
    rms: float
    std: NDArray[np.float64] | None
    coverage: float
    distinct_views: int
    tilt_spread_deg: float
    views: tuple[MonoView, ...]
    warnings: tuple[str, ...] = ()
    errors: tuple[str, ...] = ()
    corners: tuple[BoardPoints, ...] = field(default=(), repr=False, compare=False)
    rvecs: tuple[NDArray[np.float64], ...] = field(default=(), repr=False, compare=False)
    tvecs: tuple[NDArray[np.float64], ...] = field(default=(), repr=False, compare=False)

    @property
    def ok(self) -> bool:
        """True when no check failed."""
        return not self.errors

    def views_used(self) -> list[MonoView]:
        """The views that went into the final calibration."""
        return [v for v in self.views if v.used]

    def views_rejected(self) -> list[MonoView]:
        """The views left out, each with its ``reason``."""
        return [v for v in self.views if not v.used]

    def check(self) -> None:
        """Raise :class:`CheckFailed` with every error when the calibration must not be used."""
        if self.errors:
            raise CheckFailed("; ".join(self.errors))

    def summary(self) -> dict[str, Any]:
        """The figures as plain numbers."""
        K = self.K
        return {
            "image_size": list(self.image_size),
            "model": self.model,
            "board": self.board.text(),
            "views_used": len(self.views_used()),
            "views_total": len(self.views),
            "rms": self.rms,
            "fx": float(K[0, 0]),
            "fy": float(K[1, 1]),
            "cx": float(K[0, 2]),
            "cy": float(K[1, 2]),
            "coverage": self.coverage,
            "distinct_views": self.distinct_views,
            "tilt_spread_deg": self.tilt_spread_deg,
        }


# --------------------------------------------------------------------------------------------- input
def find_images(directory: str | Path) -> list[Path]:
    """The images of a mono calibration: ``DIR/*`` or, when it holds none, ``DIR/images/*`` (a session)."""
    from pickplace.calibration.images import list_images

    d = Path(directory)
    if not d.is_dir():
        raise InputError(f"{d}: not a folder of images")
    found = list_images(d)
    if not found and (d / "images").is_dir():
        found = list_images(d / "images")
    if not found:
        raise InputError(f"{d}: no images (.png, .jpg, ...) in it or in {d / 'images'}")
    return found


def _image_size(path: Path) -> tuple[int, int]:
    im = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if im is None:
        raise InputError(f"{path}: cannot read as an image")
    return int(im.shape[1]), int(im.shape[0])


def _dictionary_hint(images: list[Path], spec: BoardSpec) -> str:
    """The ArUco dictionary that decodes the most markers in a few images ('' when none does)."""
    from pickplace.calibration.board import load_gray

    best, best_n = "", 0
    grays = [load_gray(p) for p in images[:3]]
    for name in ARUCO_DICTIONARIES:
        if name == spec.dictionary:
            continue
        det = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, name)))
        n = sum(0 if (ids := det.detectMarkers(g)[1]) is None else len(ids) for g in grays)
        if n > best_n:
            best, best_n = name, n
    return best if best_n >= 4 else ""


def _detect_all(images: list[Path], spec: BoardSpec, opt: MonoCalibOptions) -> list[BoardPoints | None]:
    with ThreadPoolExecutor(max(1, opt.workers)) as ex:
        return list(ex.map(lambda p: detect_board_points(p, spec, opt.detect), images))


# -------------------------------------------------------------------------------------------- solver
def project_points(
    obj: NDArray[np.float64],
    rvec: NDArray[np.float64],
    tvec: NDArray[np.float64],
    K: NDArray[np.float64],
    D: NDArray[np.float64],
    model: str,
) -> NDArray[np.float64]:
    """Pixels ``(N, 2)`` of board points ``(N, 3)`` at pose ``(rvec, tvec)`` under ``model``."""
    o = np.asarray(obj, np.float64).reshape(-1, 1, 3)
    if model == "fisheye":
        uv, _ = cv2.fisheye.projectPoints(o, rvec, tvec, K, D.reshape(-1, 1))
    else:
        uv, _ = cv2.projectPoints(o, rvec, tvec, K, D)
    return np.asarray(uv, np.float64).reshape(-1, 2)


def _solve(
    obj: list[NDArray], pts: list[NDArray], size: tuple[int, int], model: str
) -> tuple[NDArray, NDArray, list[NDArray], list[NDArray], NDArray | None]:
    """K, D, rvecs, tvecs, std (or None) of one calibration."""
    o = [x.astype(np.float32).reshape(-1, 1, 3) for x in obj]
    p = [x.astype(np.float32).reshape(-1, 1, 2) for x in pts]
    if model == "fisheye":
        flags = cv2.fisheye.CALIB_RECOMPUTE_EXTRINSIC | cv2.fisheye.CALIB_FIX_SKEW
        o64 = [x.astype(np.float64).reshape(1, -1, 3) for x in obj]
        p64 = [x.astype(np.float64).reshape(1, -1, 2) for x in pts]
        _rms, K, D, rv, tv = cv2.fisheye.calibrate(
            o64, p64, size, np.eye(3), np.zeros(4), flags=flags, criteria=_CRITERIA
        )
        return K, np.asarray(D).reshape(-1), list(rv), list(tv), None
    flags = cv2.CALIB_RATIONAL_MODEL if model == "rational" else 0
    _rms, K, D, rv, tv, std_i, _e, _pv = cv2.calibrateCameraExtended(
        o, p, size, None, None, flags=flags, criteria=_CRITERIA
    )
    n = DISTORTION_MODELS[model][0]
    std = np.asarray(std_i, np.float64).reshape(-1)[: 4 + n]
    return K, np.asarray(D, np.float64).reshape(-1)[:n], list(rv), list(tv), std


def _view_rms(obj, pts, K, D, rv, tv, model) -> NDArray[np.float64]:
    return np.array(
        [
            float(np.sqrt(np.mean(np.sum((project_points(o, r, t, K, D, model) - p) ** 2, axis=1))))
            for o, p, r, t in zip(obj, pts, rv, tv, strict=True)
        ]
    )


def _tilt_spread(rvecs: list[NDArray]) -> float:
    if len(rvecs) < 2:
        return 0.0
    N = np.array([cv2.Rodrigues(np.asarray(r, np.float64))[0][:, 2] for r in rvecs])
    return float(np.degrees(np.arccos(np.clip(np.abs(N @ N.T), -1.0, 1.0).min())))


def _distinct(points: list[BoardPoints], same_px: float) -> int:
    reps: list[BoardPoints] = []
    for bp in points:
        differs = True
        for r in reps:
            common, ia, ib = np.intersect1d(bp.ids, r.ids, return_indices=True)
            if common.size >= 4 and float(np.mean(np.linalg.norm(bp.uv[ia] - r.uv[ib], axis=1))) < same_px:
                differs = False
                break
        if differs:
            reps.append(bp)
    return len(reps)


# ---------------------------------------------------------------------------------------------- main
def calibrate_camera(
    images: str | Path | list[str | Path], board: BoardSpec, options: MonoCalibOptions | None = None
) -> MonoCalibration:
    """Calibrate one camera from images of a board.

    Parameters
    ----------
    images : path or list of paths
        A folder of images (``DIR/*`` or ``DIR/images/*``) or the image files.
    board : BoardSpec
        With its square size set.
    options : MonoCalibOptions, optional

    Returns
    -------
    MonoCalibration
        Check ``ok`` (or call ``check()``) before using it: failed checks are in ``errors``.

    Raises
    ------
    InputError
        No images, images of two sizes, too few views with the board, a ChArUco dictionary that the
        images do not show.
    """
    opt = options or MonoCalibOptions()
    if board.square_m is None:
        raise InputError(f"board {board.text()}: give the square size (`square`)")
    paths = find_images(images) if isinstance(images, str | Path) else [Path(p) for p in images]
    if not paths:
        raise InputError("`images`: no image files given")
    sizes = {p: _image_size(p) for p in paths}
    size = sizes[paths[0]]
    other = [p for p in paths if sizes[p] != size]
    if other:
        o = other[0]
        raise InputError(
            f"{o}: {sizes[o][0]}x{sizes[o][1]} pixels, but {paths[0].name} is {size[0]}x{size[1]}: "
            "one calibration needs images of one camera at one resolution"
        )
    dets = _detect_all(paths, board, opt)
    n_found = sum(1 for d in dets if d is not None and len(d) >= opt.min_corners)
    if board.kind == "charuco" and n_found < opt.min_views:
        # a board of another dictionary gives no marker, or a few false ones: name the one that fits
        hint = _dictionary_hint(paths, board)
        if hint:
            n_markers = sum(0 if d is None else d.markers for d in dets)
            raise InputError(
                f"board {board.text()}: {n_markers} {board.dictionary} markers in {len(paths)} images, "
                f"but the images show {hint} markers — use {hint} in `board`"
            )
    return calibrate_from_points(dets, size, board, opt, names=[str(p) for p in paths])


def calibrate_from_points(
    detections: list[BoardPoints | None],
    image_size: tuple[int, int],
    board: BoardSpec,
    options: MonoCalibOptions | None = None,
    names: list[str] | None = None,
) -> MonoCalibration:
    """Calibrate one camera from board corners already found (the solver behind :func:`calibrate_camera`).

    Parameters
    ----------
    detections : list of BoardPoints or None
        One per image (None: board not found).
    image_size : tuple of int
        ``(width, height)``.
    board : BoardSpec
        With its square size set.
    options : MonoCalibOptions, optional
    names : list of str, optional
        Image paths (for the view records); default ``view0000``...

    Returns
    -------
    MonoCalibration
    """
    from pickplace.calibration.checks import coverage_grid, reject_outlier_views

    opt = options or MonoCalibOptions()
    dets = list(detections)
    size = (int(image_size[0]), int(image_size[1]))
    paths = [Path(n) for n in (names or [f"view{k:04d}" for k in range(len(dets))])]
    obj_all = board.object_points()
    views: dict[int, MonoView] = {}
    idx: list[int] = []
    for k, (p, d) in enumerate(zip(paths, dets, strict=True)):
        n = 0 if d is None else len(d)
        if d is None or n == 0:
            views[k] = MonoView(p.name, str(p), 0, reason="board not found")
        elif n < opt.min_corners:
            views[k] = MonoView(p.name, str(p), n, reason=f"{n} corners, fewer than {opt.min_corners}")
        elif board.kind == "charuco" and board.charuco_board.checkCharucoCornersCollinear(
            d.ids.reshape(-1, 1).astype(np.int32)
        ):
            views[k] = MonoView(p.name, str(p), n, reason="the corners found lie on one line")
        else:
            idx.append(k)
    if len(idx) < opt.min_views:
        raise InputError(
            f"board {board.text()} found (with >= {opt.min_corners} corners) in {len(idx)}/{len(paths)} "
            f"images, at least {opt.min_views} needed — check `board` and the images"
        )
    obj = [obj_all[dets[k].ids] for k in idx]  # type: ignore[union-attr]
    pts = [dets[k].uv for k in idx]  # type: ignore[union-attr]
    K, D, rv, tv, std = _solve(obj, pts, size, opt.model)
    errs = _view_rms(obj, pts, K, D, rv, tv, opt.model)
    bad, rule = reject_outlier_views(errs, opt)
    if bad:
        keep = [i for i in range(len(idx)) if i not in set(bad)]
        for i in bad:
            k = idx[i]
            p = paths[k]
            why = f"RMS {errs[i]:.2f} px {rule}"
            views[k] = MonoView(p.name, str(p), len(pts[i]), rms=float(errs[i]), reason=why)
        idx = [idx[i] for i in keep]
        obj, pts = [obj[i] for i in keep], [pts[i] for i in keep]
        K, D, rv, tv, std = _solve(obj, pts, size, opt.model)
        errs = _view_rms(obj, pts, K, D, rv, tv, opt.model)
    for i, k in enumerate(idx):
        views[k] = MonoView(paths[k].name, str(paths[k]), len(pts[i]), used=True, rms=float(errs[i]))
    n_pts = sum(len(p) for p in pts)
    rms = float(np.sqrt(sum(float(e) ** 2 * len(p) for e, p in zip(errs, pts, strict=True)) / n_pts))
    used_points = [dets[k] for k in idx]
    cov = coverage_grid([bp.uv for bp in used_points], size, opt.coverage_cells)  # type: ignore[union-attr]
    coverage = float(np.count_nonzero(cov)) / cov.size
    distinct = _distinct(used_points, opt.same_view_px)  # type: ignore[arg-type]
    spread = _tilt_spread(rv)
    warnings: list[str] = []
    errors: list[str] = []
    if len(idx) < opt.recommended_views:
        warnings.append(f"{len(idx)} views used; {opt.recommended_views} or more give steadier intrinsics")
    if coverage < opt.coverage_min:
        warnings.append(
            f"the corners cover {coverage:.0%} of the image ({opt.coverage_cells[0]}x{opt.coverage_cells[1]} "
            "cells): move the board into the corners of the image, or the distortion is extrapolated there"
        )
    if rms > opt.rms_max_px:
        errors.append(
            f"RMS {rms:.3f} px > {opt.rms_max_px:g} px: wrong `board` or `model`, or blurred images"
        )
    if distinct < opt.min_distinct_views:
        errors.append(
            f"only {distinct} distinct views (the others repeat them): move the board between shots"
        )
    if spread < opt.min_tilt_spread_deg:
        errors.append(
            f"the board planes differ by at most {spread:.1f} deg (< {opt.min_tilt_spread_deg:g}): tilt the "
            "board between shots, or the focal length is not observable"
        )
    if not np.isfinite(K).all() or not np.isfinite(D).all():
        errors.append("the calibration diverged (non-finite intrinsics)")
    return MonoCalibration(
        K=np.asarray(K, np.float64),
        D=np.asarray(D, np.float64),
        model=opt.model,
        image_size=size,
        board=board,
        rms=rms,
        std=std,
        coverage=coverage,
        distinct_views=distinct,
        tilt_spread_deg=spread,
        views=tuple(views[k] for k in range(len(paths))),
        warnings=tuple(warnings),
        errors=tuple(errors),
        corners=tuple(used_points),  # type: ignore[arg-type]
        rvecs=tuple(np.asarray(r, np.float64).reshape(3) for r in rv),
        tvecs=tuple(np.asarray(t, np.float64).reshape(3) for t in tv),
    )


# -------------------------------------------------------------------------------------------- output
def ros_mono_camera_info(calib: MonoCalibration, name: str = "camera") -> dict[str, Any]:
    """A ROS ``camera_info`` YAML mapping of an unrectified camera (R = I, P = [K | 0])."""
    w, h = calib.image_size

    def mat(a: NDArray, r: int, c: int) -> dict[str, Any]:
        return {"rows": r, "cols": c, "data": [float(x) for x in np.asarray(a, dtype=float).ravel()]}

    P = np.hstack([calib.K, np.zeros((3, 1))])
    return {
        "image_width": int(w),
        "image_height": int(h),
        "camera_name": name,
        "camera_matrix": mat(calib.K, 3, 3),
        "distortion_model": DISTORTION_MODELS[calib.model][1],
        "distortion_coefficients": mat(calib.D.reshape(1, -1), 1, calib.D.size),
        "rectification_matrix": mat(np.eye(3), 3, 3),
        "projection_matrix": mat(P, 3, 4),
    }


def write_camera_calibration(
    path: str | Path,
    calib: MonoCalibration,
    ros_dir: str | Path | None = None,
    inputs: dict[str, str | Path] | None = None,
) -> list[Path]:
    """Write ``camera.yaml`` (OpenCV FileStorage YAML) and optionally ROS ``ros_dir/camera.yaml``.

    Nodes: ``image_size, K, D, distortion_model, rms, std_intrinsics`` (fx, fy, cx, cy, then the
    coefficients; plumb_bob and rational only), ``board, coverage, distinct_views, tilt_spread_deg,
    views_used`` (name, corners, rms), ``views_rejected`` (name, reason), ``warnings, errors, provenance``.
    :func:`pickplace.camera.read_camera_yaml` reads it back.

    Returns
    -------
    list of Path
        Files written (camera.yaml first).
    """
    from pickplace.calibration.stereo_io import fs_safe
    from pickplace.camera import write_camera_yaml
    from pickplace.io import atomic_write_yaml, provenance

    extra: dict[str, Any] = {
        "rms": calib.rms,
        "rms_note": "RMS reprojection error of the views used (px)",
    }
    if calib.std is not None:
        extra["std_intrinsics"] = [float(x) for x in calib.std]
    extra.update(
        {
            "board": fs_safe(calib.board.to_dict()),
            "coverage": calib.coverage,
            "distinct_views": calib.distinct_views,
            "tilt_spread_deg": calib.tilt_spread_deg,
            "views_used": [v.to_dict() for v in calib.views_used()],
            "views_rejected": [v.to_dict() for v in calib.views_rejected()],
            "warnings": list(calib.warnings),
            "errors": list(calib.errors),
            "provenance": fs_safe(provenance(inputs)),
        }
    )
    out = []
    if ros_dir is not None:
        out.append(atomic_write_yaml(Path(ros_dir) / "camera.yaml", ros_mono_camera_info(calib)))
    out.insert(0, write_camera_yaml(path, calib.K, calib.D, calib.image_size, calib.model, extra))
    return out
