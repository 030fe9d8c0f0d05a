"""Hand-eye from pose pairs written by other tools: ``T_base_tool`` and ``T_cam_marker`` per sample.

Formats read by :func:`read_pose_pairs`:

- OpenCV FileStorage (YAML or XML) as written by handeye_calib_camodocal (``TransformPairsInput.yml``):
  ``frameCount`` and 4x4 matrices ``T1_i`` (robot base -> tip, i.e. ``T_base_tool``) and ``T2_i``
  (camera -> marker, ``T_cam_marker``), ``i = 0 .. frameCount-1``.
- Plain YAML: ``pairs: [{T_base_tool: 4x4, T_cam_marker: 4x4}, ...]`` (nested lists, metres).
- CSV with a header ``tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw,marker_x,...,marker_qw``
  (metres, quaternions x y z w); other columns (e.g. ``index``) are ignored.

:func:`calibrate_from_pose_pairs` solves ``T_cam_marker_i = T_cam_base T_base_tool_i T_tool_marker`` for
``T_base_cam`` and the mount ``T_tool_marker`` jointly: a closed-form start (OpenCV
``calibrateRobotWorldHandEye``, Shah, on the eye-to-hand adaptation), RANSAC over samples and residual
rejection, then ``least_squares`` on the pose residuals (marker origin in mm and marker rotation
weighted by a lever of ``rotation_lever_m``).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, quat_xyzw_to_R, rotation_error_deg

if TYPE_CHECKING:
    from pickplace.calibration.handeye import HandEyeResult

__all__ = ["PosePairOptions", "read_pose_pairs", "calibrate_from_pose_pairs"]


@dataclass(frozen=True)
class PosePairOptions:
    """Settings of :func:`calibrate_from_pose_pairs`.

    Attributes
    ----------
    rotation_lever_m : float
        Rotation residuals (rad) are multiplied by this length to weigh them against position (m).
    ransac_iterations : int
    ransac_threshold_mm : float
        Inlier threshold of the combined pose residual of a sample.
    reject_k, reject_floor_mm : float
        Final rejection above ``max(floor, median + k * 1.4826 * MAD)``.
    leave_one_out : bool
    seed : int
    """

    rotation_lever_m: float = 0.1
    ransac_iterations: int = 300
    ransac_threshold_mm: float = 10.0
    reject_k: float = 6.0
    reject_floor_mm: float = 1.0
    leave_one_out: bool = True
    seed: int = 0


def _rigid(m: NDArray, where: str) -> NDArray:
    m = np.asarray(m, dtype=float).reshape(4, 4)
    R = m[:3, :3]
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-4) or np.linalg.det(R) < 0:
        raise InputError(f"{where}: not a rigid transform (rotation part not orthonormal)")
    U, _, Vt = np.linalg.svd(R)
    return make_T(U @ Vt, m[:3, 3])


def read_pose_pairs(path: str | Path) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Read pose pairs (see the module docstring for the formats).

    Returns
    -------
    T_base_tool, T_cam_marker : ndarray, shape (S, 4, 4)
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: pose-pairs file not found")
    head = path.read_bytes()[:200].decode("utf-8", "replace")
    if path.suffix.lower() == ".csv":
        return _read_csv(path)
    if head.startswith("%YAML") or head.lstrip().startswith("<?xml") or "opencv-matrix" in head:
        return _read_fs(path)
    from pickplace.io import read_yaml

    d = read_yaml(path)
    pairs = d.get("pairs") if isinstance(d, dict) else d
    if not isinstance(pairs, list) or not pairs:
        raise InputError(f"{path}: expected 'pairs: [{{T_base_tool, T_cam_marker}}, ...]'")
    A, B = [], []
    for i, p in enumerate(pairs):
        if not isinstance(p, dict) or "T_base_tool" not in p or "T_cam_marker" not in p:
            raise InputError(f"{path}: pairs[{i}] needs T_base_tool and T_cam_marker (4x4 nested lists)")
        try:
            A.append(_rigid(p["T_base_tool"], f"{path}: pairs[{i}].T_base_tool"))
            B.append(_rigid(p["T_cam_marker"], f"{path}: pairs[{i}].T_cam_marker"))
        except (TypeError, ValueError):
            raise InputError(f"{path}: pairs[{i}]: matrices must be 4x4 numbers") from None
    return np.stack(A), np.stack(B)


def _read_fs(path: Path) -> tuple[NDArray, NDArray]:
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    try:
        if not fs.isOpened():
            raise InputError(f"{path}: cannot open as OpenCV FileStorage")
        n_node = fs.getNode("frameCount")
        if n_node.empty():
            raise InputError(f"{path}: no 'frameCount' (expected handeye_calib_camodocal's T1_i / T2_i file)")
        n = int(n_node.real())
        A, B = [], []
        for i in range(n):
            a, b = fs.getNode(f"T1_{i}").mat(), fs.getNode(f"T2_{i}").mat()
            if a is None or b is None or a.size != 16 or b.size != 16:
                raise InputError(f"{path}: T1_{i} / T2_{i} missing or not 4x4 (frameCount is {n})")
            A.append(_rigid(a, f"{path}: T1_{i}"))
            B.append(_rigid(b, f"{path}: T2_{i}"))
    finally:
        fs.release()
    return np.stack(A), np.stack(B)


_CSV_COLS = [f"{p}_{k}" for p in ("tool", "marker") for k in ("x", "y", "z", "qx", "qy", "qz", "qw")]


def _read_csv(path: Path) -> tuple[NDArray, NDArray]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or any(c not in rows[0] for c in _CSV_COLS):
        raise InputError(f"{path}: CSV needs the columns {','.join(_CSV_COLS)}")
    A, B = [], []
    for i, r in enumerate(rows):
        try:
            v = [float(r[c]) for c in _CSV_COLS]
        except (TypeError, ValueError):
            raise InputError(f"{path}: row {i + 2}: numbers expected") from None
        A.append(make_T(quat_xyzw_to_R(v[3:7]), v[0:3]))
        B.append(make_T(quat_xyzw_to_R(v[10:14]), v[7:10]))
    return np.stack(A), np.stack(B)


def _residuals(T_bc: NDArray, T_tm: NDArray, Tbt: NDArray, Tcm: NDArray, lever: float) -> NDArray:
    """(S, 6): predicted minus observed marker origin (m) and rotation vector * lever."""
    P = invert(T_bc)[None] @ Tbt @ T_tm[None]
    dt = P[:, :3, 3] - Tcm[:, :3, 3]
    D = np.einsum("sji,sjk->sik", P[:, :3, :3], Tcm[:, :3, :3])
    rv = np.stack([cv2.Rodrigues(d)[0].ravel() for d in D])
    return np.concatenate([dt, lever * rv], 1)


def _per_sample_mm(T_bc: NDArray, T_tm: NDArray, Tbt: NDArray, Tcm: NDArray, lever: float) -> NDArray:
    r = _residuals(T_bc, T_tm, Tbt, Tcm, lever)
    return 1000 * np.linalg.norm(r, axis=1)


def _refine(
    T_bc0: NDArray, T_tm0: NDArray, Tbt: NDArray, Tcm: NDArray, lever: float, want_cov: bool = False
) -> tuple[NDArray, NDArray, NDArray | None]:
    from pickplace.geometry import rotvec_to_R

    def unpack(x: NDArray) -> tuple[NDArray, NDArray]:
        return (
            make_T(rotvec_to_R(x[:3]) @ T_bc0[:3, :3], T_bc0[:3, 3] + x[3:6]),
            make_T(T_tm0[:3, :3] @ rotvec_to_R(x[6:9]), T_tm0[:3, 3] + x[9:12]),
        )

    def fun(x: NDArray) -> NDArray:
        return _residuals(*unpack(x), Tbt, Tcm, lever).ravel()

    sol = least_squares(fun, np.zeros(12), x_scale="jac", xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=200)
    T_bc, T_tm = unpack(sol.x)
    cov = None
    if want_cov:
        h = 1e-6
        J = np.stack([(fun(sol.x + h * e) - fun(sol.x - h * e)) / (2 * h) for e in np.eye(12)], 1)
        dof = max(J.shape[0] - 12, 1)
        s2 = float(np.sum(sol.fun**2) / dof)
        try:
            cov = s2 * np.linalg.inv(J.T @ J)
        except np.linalg.LinAlgError:
            cov = None
    return T_bc, T_tm, cov


def calibrate_from_pose_pairs(
    T_base_tool: ArrayLike,
    T_cam_marker: ArrayLike,
    options: PosePairOptions | None = None,
    indices: ArrayLike | None = None,
    setup: str = "eye-to-hand",
) -> HandEyeResult:
    """The camera's pose and the marker's from pose pairs.

    Eye-to-hand: ``T_base_cam`` and the mount ``T_tool_marker``; eye-in-hand (the camera on the tool,
    the marker fixed): ``T_tool_cam`` and ``T_base_marker`` — the same solver with the robot poses
    inverted (``T_cam_marker_i = T_cam_tool T_tool_base_i T_base_marker``).

    Parameters
    ----------
    T_base_tool, T_cam_marker : array-like, shape (S, 4, 4)
    options : PosePairOptions, optional
    indices : array-like of int, optional
        Sample names for the report (default 0..S-1).
    setup : str
        ``eye-to-hand`` or ``eye-in-hand``.

    Returns
    -------
    HandEyeResult
        Eye-to-hand: ``T_tool_board`` holds the estimated ``T_tool_marker``; eye-in-hand: use
        ``T_tool_cam`` and ``T_base_board`` (the marker). Residuals are pose residuals in mm
        (``residual_px`` is None).
    """
    from pickplace.calibration.handeye import SETUPS, HandEyeResult
    from pickplace.calibration.handeye_solvers import _he, _rotation_spread, _rwhe, _uncertainty

    if setup not in SETUPS:
        raise InputError(f"`setup` {setup}: use {' or '.join(SETUPS)}")
    o = options or PosePairOptions()
    Tbt = np.asarray(T_base_tool, dtype=float).reshape(-1, 4, 4)
    if setup == "eye-in-hand":
        Tbt = np.stack([invert(T) for T in Tbt])
    Tcm = np.asarray(T_cam_marker, dtype=float).reshape(-1, 4, 4)
    S = len(Tbt)
    idx = np.arange(S) if indices is None else np.asarray(indices, int)
    if len(Tcm) != S:
        raise InputError(f"{S} robot poses but {len(Tcm)} marker poses — the pairs must match one to one")
    if S < 3:
        raise InputError(f"only {S} pose pairs (need at least 3, about 15-25 is usual)")
    spread, second = _rotation_spread(Tbt)
    if spread < 10.0 or second < 2.5:
        raise InputError(
            f"degenerate pose pairs: the tool rotations span only {spread:.1f} deg (second axis "
            f"{second:.1f} deg) — record poses tilted +-20-40 deg about different axes"
        )
    lever = o.rotation_lever_m
    rng = np.random.default_rng(o.seed)
    best, best_n = np.ones(S, bool), -1
    for _ in range(o.ransac_iterations if S > 3 else 0):
        sub = rng.choice(S, 3, replace=False)
        try:
            T_bc, T_tm = _rwhe(Tcm[sub], Tbt[sub], cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH)
        except cv2.error:
            continue
        if not np.all(np.isfinite(T_bc)):
            continue
        inl = _per_sample_mm(T_bc, T_tm, Tbt, Tcm, lever) < o.ransac_threshold_mm
        if inl.sum() > best_n:
            best, best_n = inl, int(inl.sum())
    inl = best if best.sum() >= 3 else np.ones(S, bool)
    T_bc, T_tm = _rwhe(Tcm[inl], Tbt[inl], cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH)
    T_bc, T_tm, _ = _refine(T_bc, T_tm, Tbt[inl], Tcm[inl], lever)
    for _ in range(6):
        e = _per_sample_mm(T_bc, T_tm, Tbt, Tcm, lever)
        med = float(np.median(e[inl]))
        thr = max(o.reject_floor_mm, med + o.reject_k * 1.4826 * float(np.median(np.abs(e[inl] - med))))
        new = e <= thr
        if new.sum() < 3 or np.array_equal(new, inl):
            break
        inl = new
        T_bc, T_tm, _ = _refine(T_bc, T_tm, Tbt[inl], Tcm[inl], lever)
    T_bc, T_tm, cov = _refine(T_bc, T_tm, Tbt[inl], Tcm[inl], lever, want_cov=True)
    e = _per_sample_mm(T_bc, T_tm, Tbt, Tcm, lever)
    rejected = [
        (int(idx[k]), f"residual {e[k]:.1f} mm — probably mispaired or moved") for k in np.flatnonzero(~inl)
    ]
    loo = np.full(S, np.nan)
    if o.leave_one_out and inl.sum() > 3:
        for k in np.flatnonzero(inl):
            m = inl.copy()
            m[k] = False
            a, b, _ = _refine(T_bc, T_tm, Tbt[m], Tcm[m], lever)
            loo[k] = _per_sample_mm(a, b, Tbt[k : k + 1], Tcm[k : k + 1], lever)[0]
    samples = tuple(
        {
            "index": int(idx[k]),
            "used": bool(inl[k]),
            "residual_mm": round(float(e[k]), 4),
            "residual_px": None,
            "loo_mm": None if np.isnan(loo[k]) else round(float(loo[k]), 4),
            "loo_px": None,
        }
        for k in range(S)
    )
    stats: dict[str, Any] = {
        "n_used": int(inl.sum()),
        "n_rejected": len(rejected),
        "rms_mm": float(round(np.sqrt(np.mean(e[inl] ** 2)), 5)),
        "median_mm": float(round(np.median(e[inl]), 5)),
        "max_mm": float(round(e[inl].max(), 5)),
        "rotation_spread_deg": round(spread, 3),
        "rotation_lever_m": lever,
    }
    if np.any(~np.isnan(loo)):
        stats["loo_rms_mm"] = float(round(np.sqrt(np.nanmean(loo**2)), 5))
    alts = {}
    for name, fn, flag in (
        ("opencv_rwhe_shah", _rwhe, cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH),
        ("opencv_rwhe_li", _rwhe, cv2.CALIB_ROBOT_WORLD_HAND_EYE_LI),
        ("opencv_he_park", _he, cv2.CALIB_HAND_EYE_PARK),
        ("opencv_he_tsai", _he, cv2.CALIB_HAND_EYE_TSAI),
        ("opencv_he_daniilidis", _he, cv2.CALIB_HAND_EYE_DANIILIDIS),
    ):
        try:
            a, b = fn(Tcm[inl], Tbt[inl], flag)
        except cv2.error:
            continue
        ea = _per_sample_mm(a, b, Tbt[inl], Tcm[inl], lever)
        alts[name] = {
            "T_base_cam": a,
            "T_tool_board": b,
            "d_mm": round(1000 * float(np.linalg.norm(a[:3, 3] - T_bc[:3, 3])), 5),
            "d_deg": round(rotation_error_deg(a, T_bc), 6),
            "rms_mm": float(round(np.sqrt(np.mean(ea**2)), 5)),
        }
    what = "T_base_cam and mount" if setup == "eye-to-hand" else "T_tool_cam and T_base_marker"
    return HandEyeResult(
        T_base_cam=T_bc,
        T_tool_board=T_tm,
        method=f"{setup}, pose pairs: AX=ZB (Shah) + refinement of {what} on the pose residuals",
        mount_estimated=True,
        used=tuple(int(i) for i in idx[inl]),
        rejected=tuple(rejected),
        samples=samples,
        stats=stats,
        uncertainty=_uncertainty(cov, True),
        alternatives=alts,
        setup=setup,
        camera="pose pairs",
    )
