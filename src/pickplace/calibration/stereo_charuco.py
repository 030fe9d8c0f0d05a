"""Stereo calibration from ChArUco image pairs: each image gives the corners it identifies, so a pair
counts with the corners both images see (a partly hidden board, or one half outside one image).

The method is that of :mod:`pickplace.calibration.stereo` on corner subsets: each camera calibrated alone
(:func:`pickplace.calibration.mono.calibrate_from_points`: outlier views rejected and named), then
``stereoCalibrate`` with the intrinsics fixed on the corners common to both images of each pair, the
optional joint refinement with the same guard, and the same figures and checks: epipolar error,
rectified rows, triangulated square size (whole-board similarity fit), coverage, view diversity.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.board_spec import BoardPoints, BoardSpec, detect_board_points
from pickplace.calibration.checks import coverage_grid, similarity_scale
from pickplace.calibration.images import as_pairs, load_image_pairs, pair_name
from pickplace.calibration.mono import MonoCalibOptions, calibrate_from_points
from pickplace.calibration.stereo import StereoCalibOptions, StereoCalibration, ViewRecord, stereo_calibrate
from pickplace.calibration.triangulate import epipolar_distances, triangulate, undistort_pixels
from pickplace.camera import Camera, StereoRig
from pickplace.errors import InputError

__all__ = ["calibrate_stereo_board", "calibrate_stereo_from_points"]


def calibrate_stereo_board(
    pairs: str | Path | Sequence[tuple[str | Path, str | Path]],
    spec: BoardSpec,
    options: StereoCalibOptions | None = None,
) -> StereoCalibration:
    """Calibrate a stereo rig from image pairs of a ChArUco board (or any :class:`BoardSpec`).

    Parameters
    ----------
    pairs : folder or list of (left, right) image paths
    spec : BoardSpec
        With its square size.
    options : StereoCalibOptions, optional

    Returns
    -------
    StereoCalibration
        ``board`` holds the inner corners, ``square`` the square size.
    """
    from concurrent.futures import ThreadPoolExecutor

    opt = options or StereoCalibOptions()
    plist, grays_l, grays_r, dropped = load_image_pairs(as_pairs(pairs))
    h, w = grays_l[0].shape[:2]
    with ThreadPoolExecutor(max_workers=max(1, opt.workers)) as ex:
        dl = list(ex.map(lambda g: detect_board_points(g, spec, opt.detect), grays_l))
        dr = list(ex.map(lambda g: detect_board_points(g, spec, opt.detect), grays_r))
    calib = calibrate_stereo_from_points(
        dl, dr, (w, h), spec, opt, [pair_name(a, b) for a, b in plist], [(str(a), str(b)) for a, b in plist]
    )
    return replace(calib, warnings=(*dropped, *calib.warnings)) if dropped else calib


def _mono_options(opt: StereoCalibOptions) -> MonoCalibOptions:
    return MonoCalibOptions(
        detect=opt.detect,
        min_views=opt.min_pairs,
        recommended_views=opt.recommended_pairs,
        reject_k=opt.reject_k,
        reject_floor_px=opt.reject_floor_px,
        reject_ratio=opt.reject_ratio,
        max_reject_fraction=opt.max_reject_fraction,
        rms_max_px=opt.rms_max_px,
        coverage_min=opt.coverage_min,
        coverage_cells=opt.coverage_cells,
        min_distinct_views=opt.min_distinct_views,
        same_view_px=opt.same_view_px,
        min_tilt_spread_deg=opt.min_tilt_spread_deg,
    )


def calibrate_stereo_from_points(
    dets_left: Sequence[BoardPoints | None],
    dets_right: Sequence[BoardPoints | None],
    image_size: tuple[int, int],
    spec: BoardSpec,
    options: StereoCalibOptions | None = None,
    names: Sequence[str] | None = None,
    paths: Sequence[tuple[str, str]] | None = None,
) -> StereoCalibration:
    """The calibration of :func:`calibrate_stereo_board` from corners already found (ids + pixels).

    Raises
    ------
    InputError
        Fewer than ``min_pairs`` pairs with enough common corners, or a camera that sees the board in
        too few images.
    """
    opt = options or StereoCalibOptions()
    n = len(dets_left)
    names = list(names) if names is not None else [str(i) for i in range(n)]
    paths = list(paths) if paths is not None else [("", "")] * n
    size = (int(image_size[0]), int(image_size[1]))
    obj_all = spec.object_points()
    mo = _mono_options(opt)
    ml = calibrate_from_points(dets_left, size, spec, mo, [f"{nm} (left)" for nm in names])
    mr = calibrate_from_points(dets_right, size, spec, mo, [f"{nm} (right)" for nm in names])
    used_l = {i for i, v in enumerate(ml.views) if v.used}
    used_r = {i for i, v in enumerate(mr.views) if v.used}
    common: dict[int, tuple[NDArray, NDArray, NDArray]] = {}
    for i in sorted(used_l & used_r):
        a, b = dets_left[i], dets_right[i]
        ids, ia, ib = np.intersect1d(a.ids, b.ids, return_indices=True)  # type: ignore[union-attr]
        if ids.size >= mo.min_corners:
            common[i] = (ids, a.uv[ia], b.uv[ib])  # type: ignore[union-attr]
    used = sorted(common)
    if len(used) < opt.min_pairs:
        raise InputError(
            f"board {spec.text()}: {len(used)} pairs with >= {mo.min_corners} corners seen by both cameras, "
            f"at least {opt.min_pairs} needed — check `board` and the images"
        )
    obj = [obj_all[common[i][0]] for i in used]
    pl = [common[i][1] for i in used]
    pr = [common[i][2] for i in used]
    K1, D1, K2, D2 = ml.K, ml.D, mr.K, mr.D
    rms_s, _, _, _, _, R, T, pv = stereo_calibrate(
        obj, pl, pr, (K1, D1, K2, D2), size, cv2.CALIB_FIX_INTRINSIC
    )
    rig = StereoRig(Camera(K1, D1, size), Camera(K2, D2, size), R, T)
    warnings = [*(f"left: {x}" for x in ml.warnings), *(f"right: {x}" for x in mr.warnings)]
    rms_joint = None
    if opt.joint_refine:
        flags = cv2.CALIB_USE_INTRINSIC_GUESS | cv2.CALIB_USE_EXTRINSIC_GUESS
        rj, K1j, D1j, K2j, D2j, Rj, Tj, pvj = stereo_calibrate(
            obj, pl, pr, (K1, D1, K2, D2), size, flags, R, T
        )
        jump = max(
            abs(K1j[0, 0] / K1[0, 0] - 1),
            abs(K2j[0, 0] / K2[0, 0] - 1),
            abs(np.linalg.norm(Tj) / np.linalg.norm(T) - 1),
        )
        if np.isfinite(rj) and rj <= rms_s * 1.001 and jump < 0.3:
            rms_joint, pv = rj, pvj
            rig = StereoRig(Camera(K1j, D1j, size), Camera(K2j, D2j, size), Rj, Tj)
        else:
            warnings.append(
                f"joint refinement rejected (RMS {rj:.3f} px vs {rms_s:.3f} px); mono intrinsics kept"
            )
    rect = rig.rectification(opt.alpha)
    UL, UR = np.vstack(pl), np.vstack(pr)
    epi = float(np.mean(epipolar_distances(rig, UL, UR)))
    yl = undistort_pixels(rig.left, UL, P=rect.P1, R=rect.R1)[:, 1]
    yr = undistort_pixels(rig.right, UR, P=rect.P2, R=rect.R2)[:, 1]
    row_al = float(np.mean(np.abs(yl - yr)))
    square = float(spec.square_m)
    cols = spec.inner[0]
    sq_view, nb = {}, []
    for i, o, a, b in zip(used, obj, pl, pr, strict=True):
        P = triangulate(rig, a, b)
        sq_view[i] = similarity_scale(o, P) * square
        ids = common[i][0]
        pos = {int(k): j for j, k in enumerate(ids)}
        nb += [
            float(np.linalg.norm(P[j] - P[pos[int(k) + 1]]))
            for j, k in enumerate(ids)
            if k % cols != cols - 1 and int(k) + 1 in pos
        ]
    sq_mean = float(np.median(list(sq_view.values())))
    sq_rel = sq_mean / square - 1.0
    cov_l = float(np.mean(coverage_grid(pl, size, opt.coverage_cells) > 0))
    cov_r = float(np.mean(coverage_grid(pr, size, opt.coverage_cells) > 0))
    pv_s = {i: (float(pv[j, 0]), float(pv[j, 1])) for j, i in enumerate(used)}
    views = []
    for i in range(n):
        vl, vr = ml.views[i], mr.views[i]
        reasons = [f"left: {vl.reason}" for _ in [0] if vl.reason] + [
            f"right: {vr.reason}" for _ in [0] if vr.reason
        ]
        if i in used_l & used_r and i not in common:
            reasons.append(f"fewer than {mo.min_corners} corners seen by both cameras")
        views.append(
            ViewRecord(
                name=names[i],
                left=paths[i][0],
                right=paths[i][1],
                found_left=vl.corners > 0,
                found_right=vr.corners > 0,
                used_left=vl.used,
                used_right=vr.used,
                used_stereo=i in pv_s,
                rms_left=vl.rms,
                rms_right=vr.rms,
                rms_stereo=pv_s.get(i),
                square_rel_err=float(sq_view[i] / square - 1.0) if i in sq_view else None,
                reason="; ".join(reasons) or None,
            )
        )
    errors = [f"left mono: {e}" for e in ml.errors] + [f"right mono: {e}" for e in mr.errors]
    if rms_s > opt.rms_max_px:
        errors.append(f"stereo RMS {rms_s:.2f} px > {opt.rms_max_px:g} px — wrong `board` or blurred images")
    if abs(sq_rel) > opt.square_tol:
        errors.append(
            f"triangulated square size {sq_mean:.5g} is {sq_rel * 100:+.1f} % off the nominal {square:g} "
            f"(limit {opt.square_tol * 100:g} %) — the calibration is inconsistent"
        )
    if len(used) < opt.recommended_pairs:
        warnings.append(
            f"only {len(used)} pairs used; {opt.recommended_pairs}-25 give a reliable calibration"
        )
    return StereoCalibration(
        rig=rig,
        board=spec.inner,
        square=square,
        rms_left=ml.rms,
        rms_right=mr.rms,
        rms_stereo=rms_s,
        rms_stereo_joint=rms_joint,
        epipolar_px=epi,
        row_alignment_px=row_al,
        square_size=sq_mean,
        square_rel_err=sq_rel,
        square_size_neighbours=float(np.mean(nb)) if nb else float("nan"),
        coverage_left=cov_l,
        coverage_right=cov_r,
        views=tuple(views),
        rectification=rect,
        warnings=tuple(warnings),
        errors=tuple(errors),
        corners_left=tuple(pl),
        corners_right=tuple(pr),
        std_left=None if ml.std is None else ml.std[:9],
        std_right=None if mr.std is None else mr.std[:9],
    )
