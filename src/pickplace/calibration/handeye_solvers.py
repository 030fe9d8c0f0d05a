"""Hand-eye solvers: closed forms (SVD registration, OpenCV's ``calibrateHandEye`` and
``calibrateRobotWorldHandEye`` adapted to the setup), RANSAC over samples, the reprojection refinement
with its covariance, and the rotation-spread and rigidity checks. They work on
:class:`~pickplace.calibration.handeye_model._Data` (the eye-to-hand form of every setup); the entry
point :func:`pickplace.calibration.handeye.calibrate_handeye` chains them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from pickplace.calibration.handeye_model import (
    _Cams,
    _Data,
    _per_sample_px,
    _pnp_pose,
    _predict_cam,
    board_poses_from_observations,
)
from pickplace.geometry import invert, make_T, rigid_register, rotation_error_deg, rotvec_to_R

if TYPE_CHECKING:
    from pickplace.calibration.handeye import HandEyeOptions

__all__ = ["OPENCV_METHODS"]

#: OpenCV solvers compared in the report: name -> (function kind, method flag).
OPENCV_METHODS: dict[str, tuple[str, int]] = {
    "opencv_rwhe_shah": ("rwhe", cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH),
    "opencv_rwhe_li": ("rwhe", cv2.CALIB_ROBOT_WORLD_HAND_EYE_LI),
    "opencv_he_tsai": ("he", cv2.CALIB_HAND_EYE_TSAI),
    "opencv_he_park": ("he", cv2.CALIB_HAND_EYE_PARK),
    "opencv_he_horaud": ("he", cv2.CALIB_HAND_EYE_HORAUD),
    "opencv_he_andreff": ("he", cv2.CALIB_HAND_EYE_ANDREFF),
    "opencv_he_daniilidis": ("he", cv2.CALIB_HAND_EYE_DANIILIDIS),
}


def _svd_known_mount(d: _Data, T_tool_board: NDArray, centroids: bool = False) -> NDArray:
    """Plain SVD registration of triangulated corners (or their centroids) to their base positions."""
    P_base = (
        np.einsum("sij,nj->sni", (d.T_base_tool @ T_tool_board)[:, :3, :3], d.obj)
        + (d.T_base_tool @ T_tool_board)[:, None, :3, 3]
    )
    if d.full:
        if centroids:
            return rigid_register(d.P_cam.mean(1), P_base.mean(1))
        return rigid_register(d.P_cam.reshape(-1, 3), P_base.reshape(-1, 3))
    # a partly hidden board: the corners each sample saw (centroids of the same corners on both sides)
    if centroids:
        m = d.seen
        c_cam = np.stack([P[k].mean(0) for P, k in zip(d.P_cam, m, strict=True)])  # type: ignore[arg-type]
        c_base = np.stack([P[k].mean(0) for P, k in zip(P_base, m, strict=True)])  # type: ignore[arg-type]
        return rigid_register(c_cam, c_base)
    return rigid_register(d.P_cam[d.seen], P_base[d.seen])


def _rwhe(T_cam_board: NDArray, T_base_tool: NDArray, method: int) -> tuple[NDArray, NDArray]:
    """OpenCV ``calibrateRobotWorldHandEye`` adapted to eye-to-hand.

    ``T_cam_board_i = T_cam_base T_base_tool_i T_tool_board`` is OpenCV's ``cTw = cTg gTb bTw`` with
    OpenCV's world = our board, gripper = our base, base = our tool: pass ``T_cam_board`` as
    world2cam and ``T_base_tool`` as base2gripper; base2world is then ``T_board_tool`` and
    gripper2cam ``T_cam_base``.
    """
    Rw = [T[:3, :3] for T in T_cam_board]
    tw = [T[:3, 3].reshape(3, 1) for T in T_cam_board]
    Rb = [T[:3, :3] for T in T_base_tool]
    tb = [T[:3, 3].reshape(3, 1) for T in T_base_tool]
    R1, t1, R2, t2 = cv2.calibrateRobotWorldHandEye(Rw, tw, Rb, tb, method=method)
    T_board_tool = make_T(R1, t1)
    T_cam_base = make_T(R2, t2)
    return invert(T_cam_base), invert(T_board_tool)


def _he(T_cam_board: NDArray, T_base_tool: NDArray, method: int) -> tuple[NDArray, NDArray]:
    """OpenCV ``calibrateHandEye`` adapted to eye-to-hand (DESIGN.md, known traps): pass
    ``T_tool_base`` in place of gripper2base; cam2gripper is then ``T_base_cam``. The mount follows
    as the (chordal) mean of ``T_tool_base_i T_base_cam T_cam_board_i``.
    """
    Tgb = [invert(T) for T in T_base_tool]
    R, t = cv2.calibrateHandEye(
        [T[:3, :3] for T in Tgb],
        [T[:3, 3].reshape(3, 1) for T in Tgb],
        [T[:3, :3] for T in T_cam_board],
        [T[:3, 3].reshape(3, 1) for T in T_cam_board],
        method=method,
    )
    T_base_cam = make_T(R, t)
    mounts = np.stack([invert(Tb) @ T_base_cam @ Tc for Tb, Tc in zip(T_base_tool, T_cam_board, strict=True)])
    return T_base_cam, _mean_pose(mounts)


def _mean_pose(Ts: NDArray) -> NDArray:
    U, _, Vt = np.linalg.svd(Ts[:, :3, :3].sum(0))
    R = U @ np.diag([1, 1, np.linalg.det(U @ Vt)]) @ Vt
    return make_T(R, Ts[:, :3, 3].mean(0))


def _closed_form(d: _Data, T_tool_board: NDArray | None) -> tuple[NDArray, NDArray]:
    """Closed-form start: SVD registration (known mount) or AX=ZB (Shah) from board poses."""
    if T_tool_board is not None:
        return _svd_known_mount(d, T_tool_board), T_tool_board
    return _rwhe(board_poses_from_observations(d), d.T_base_tool, cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH)


def _compose(T0: NDArray, dr: NDArray, dt: NDArray, left: bool) -> NDArray:
    R = rotvec_to_R(dr) @ T0[:3, :3] if left else T0[:3, :3] @ rotvec_to_R(dr)
    return make_T(R, T0[:3, 3] + dt)


@dataclass
class _Fit:
    T_base_cam: NDArray
    T_tool_board: NDArray
    cov: NDArray | None
    sigma_px: float
    nfev: int


def _refine(
    rig: _Cams,
    d: _Data,
    T_bc0: NDArray,
    T_tb0: NDArray,
    mode: str,
    opts: HandEyeOptions,
    T_tb_prior: NDArray | None = None,
    want_cov: bool = False,
) -> _Fit:
    """Minimise the reprojection error of the corners in every image over T_base_cam (and the mount).

    ``mode``: ``fixed`` (mount held), ``free`` (mount estimated), ``prior`` (mount estimated with a
    Gaussian prior around ``T_tb_prior``).
    """
    n = 6 if mode == "fixed" else 12
    # the seen corners of every image (boolean indexing keeps the dense row-major order of a full board)
    obs = np.concatenate(d.observed()).ravel()
    seen = d.seen
    T_tb_prior = T_tb0 if T_tb_prior is None else T_tb_prior
    if mode == "prior":
        w_t = opts.corner_sigma_px / (opts.mount_prior_sigma_m or 1e-3)
        w_r = opts.corner_sigma_px / np.radians(opts.mount_prior_sigma_deg or 0.1)

    def unpack(x: NDArray) -> tuple[NDArray, NDArray]:
        Tbc = _compose(T_bc0, x[:3], x[3:6], left=True)
        Ttb = T_tb0 if n == 6 else _compose(T_tb0, x[6:9], x[9:12], left=False)
        return Tbc, Ttb

    def fun(x: NDArray) -> NDArray:
        Tbc, Ttb = unpack(x)
        P = _predict_cam(Tbc, Ttb, d)
        r = np.concatenate([u[seen] for u in rig.project(P)]).ravel() - obs
        if mode == "prior":
            D = invert(T_tb_prior) @ Ttb
            rv = cv2.Rodrigues(D[:3, :3])[0].ravel()
            r = np.concatenate([r, w_r * rv, w_t * D[:3, 3]])
        return r

    x0 = np.zeros(n)
    # MINPACK's LM (QR) for the plain loss: trf's SVD of the whole Jacobian per step costs more than
    # the residuals themselves
    kw = (
        {"method": "lm"}
        if opts.loss == "linear"
        else {"method": "trf", "loss": opts.loss, "f_scale": opts.f_scale_px}
    )
    sol = least_squares(
        fun, x0, x_scale="jac", jac="2-point", xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=60 * (n + 1), **kw
    )
    Tbc, Ttb = unpack(sol.x)
    m = len(obs)
    r = sol.fun[:m]
    dof = max(m - n, 1)
    sigma = float(np.sqrt(np.sum(r**2) / dof))
    cov = None
    if want_cov:
        # central differences at a fixed step: least_squares' relative steps vanish near x = 0
        h = 1e-6
        J = np.stack([(fun(sol.x + h * e) - fun(sol.x - h * e)) / (2 * h) for e in np.eye(n)], 1)[:m]
        try:
            cov = sigma**2 * np.linalg.inv(J.T @ J)
        except np.linalg.LinAlgError:
            cov = None
    return _Fit(Tbc, Ttb, cov, sigma, int(sol.nfev))


def _rotation_spread(T_base_tool: NDArray) -> tuple[float, float]:
    """Largest pairwise tool rotation (deg) and the spread about the second axis (deg)."""
    R = T_base_tool[:, :3, :3]
    R0 = _mean_pose(T_base_tool)[:3, :3]
    rv = np.stack([cv2.Rodrigues(r @ R0.T)[0].ravel() for r in R])
    rv -= rv.mean(0)
    s = np.linalg.svd(rv, compute_uv=False) / np.sqrt(max(len(rv), 1))
    best = 0.0
    for i in range(len(R)):
        for j in range(i + 1, len(R)):
            best = max(best, rotation_error_deg(R[i], R[j]))
    return best, float(np.degrees(2 * s[1])) if len(s) > 1 else 0.0


def _fit(
    rig: _Cams,
    d: _Data,
    T_tb_given: NDArray | None,
    opts: HandEyeOptions,
    want_cov: bool = False,
    start: tuple[NDArray, NDArray] | None = None,
) -> _Fit:
    """Closed form (unless ``start``) + refinement on the samples of ``d``."""
    if start is None:
        T_bc0, T_tb0 = _closed_form(d, None if opts.estimate_mount else T_tb_given)
    else:
        T_bc0, T_tb0 = start
    if opts.estimate_mount:
        mode = "free"
    elif opts.mount_prior_sigma_m is not None or opts.mount_prior_sigma_deg is not None:
        mode = "prior"
    else:
        mode = "fixed"
    if mode == "free" and start is None:
        # a bad closed-form rotation can leave the refinement in a wrong basin: refine the camera with
        # the mount held first, then both
        f0 = _refine(rig, d, T_bc0, T_tb0, "fixed", opts)
        T_bc0 = f0.T_base_cam
    return _refine(rig, d, T_bc0, T_tb0, mode, opts, T_tb_prior=T_tb_given, want_cov=want_cov)


def _ransac(rig: _Cams, d: _Data, T_tb_given: NDArray | None, opts: HandEyeOptions) -> NDArray:
    """Inlier mask (S,) of the best hypothesis from minimal sets of samples."""
    S = len(d)
    k = 3 if opts.estimate_mount else 2
    rng = np.random.default_rng(opts.seed)
    if S <= k:
        return np.ones(S, bool)
    from itertools import combinations
    from math import comb

    if comb(S, k) <= opts.ransac_iterations:
        sets = [np.array(c) for c in combinations(range(S), k)]
    else:
        sets = [rng.choice(S, k, replace=False) for _ in range(opts.ransac_iterations)]
    best, best_score = np.ones(S, bool), (-1, np.inf)
    for idx in sets:
        sub = d.sub(idx)
        try:
            with np.errstate(all="ignore"):
                T_bc, T_tb = _closed_form(sub, None if opts.estimate_mount else T_tb_given)
        except (cv2.error, np.linalg.LinAlgError, ValueError):
            continue
        if not (np.all(np.isfinite(T_bc)) and np.all(np.isfinite(T_tb))):
            continue
        e = _per_sample_px(rig, T_bc, T_tb, d)
        inl = e < opts.ransac_threshold_px
        score = (int(inl.sum()), float(np.sum(np.minimum(e, opts.ransac_threshold_px))))
        if score[0] > best_score[0] or (score[0] == best_score[0] and score[1] < best_score[1]):
            best, best_score = inl, score
    return best


def _uncertainty(cov: NDArray | None, mount: bool) -> dict[str, Any]:
    if cov is None:
        return {}
    sd = np.sqrt(np.clip(np.diag(cov), 0, None))
    out = {
        "t_mm": (1000 * sd[3:6]).round(5).tolist(),
        "rot_deg": np.degrees(sd[:3]).round(6).tolist(),
        "t_mm_norm": float(round(1000 * np.sqrt(np.sum(sd[3:6] ** 2)), 5)),
        "rot_deg_norm": float(round(np.degrees(np.sqrt(np.sum(sd[:3] ** 2))), 6)),
    }
    if mount and len(sd) >= 12:
        out["mount_t_mm_norm"] = float(round(1000 * np.sqrt(np.sum(sd[9:12] ** 2)), 5))
        out["mount_rot_deg_norm"] = float(round(np.degrees(np.sqrt(np.sum(sd[6:9] ** 2))), 6))
    return out


def _diff(A: NDArray, B: NDArray) -> tuple[float, float]:
    return float(1000 * np.linalg.norm(A[:3, 3] - B[:3, 3])), rotation_error_deg(A, B)


def _not_rigid(T: NDArray) -> str | None:
    """Why ``T`` is not a rigid transform (a reflection, non-finite, not orthonormal), or None."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        return "non-finite result"
    R = T[:3, :3]
    det = float(np.linalg.det(R))
    if det < 0:
        return f"returned a reflection (det R = {det:.3g})"
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or abs(det - 1) > 1e-6:
        return f"returned a non-rotation (det R = {det:.3g})"
    return None


def _opencv_solutions(rig: _Cams, d: _Data) -> dict[str, tuple[NDArray, NDArray] | str]:
    """Every OpenCV method on the samples of ``d``, board poses by solvePnP on the left image (its seen
    corners).

    A method that fails (an OpenCV error, or a reflection: ``calibrateRobotWorldHandEye`` can return
    ``det(R) = -1`` on bad input) gives the reason instead of the transforms. With ``d.T_base_tool``
    holding the setup's robot poses (inverted for eye-in-hand), each adapter is OpenCV's intended use.
    """
    if d.full:
        Tcb = np.stack([_pnp_pose(d.obj, uv, rig.left) for uv in d.uv[0]])
    else:  # each sample's seen corners
        Tcb = np.stack([_pnp_pose(d.obj[m], uv[m], rig.left) for uv, m in zip(d.uv[0], d.seen, strict=True)])  # type: ignore[arg-type]
    out = {}
    for name, (kind, flag) in OPENCV_METHODS.items():
        try:
            with np.errstate(all="ignore"):
                Tbc, Ttb = (_rwhe if kind == "rwhe" else _he)(Tcb, d.T_base_tool, flag)
        except (cv2.error, np.linalg.LinAlgError, ValueError) as e:
            out[name] = f"failed: {type(e).__name__}"
            continue
        why = _not_rigid(Tbc) or _not_rigid(Ttb)
        out[name] = f"failed: {why}" if why else (Tbc, Ttb)
    return out
