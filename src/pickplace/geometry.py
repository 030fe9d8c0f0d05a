"""SE(3) helpers, rotation metrics and rigid registration.

Conventions: ``T_a_b`` (shape (4, 4), float64) is the pose of frame b in frame a, so that
``p_a = T_a_b @ p_b`` for homogeneous points. Rotations are 3x3 matrices; roll-pitch-yaw is the
extrinsic X-Y-Z convention used by URDF (``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``); quaternions are
stored ``[x, y, z, w]`` as in ROS/MoveIt files.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial.transform import Rotation

__all__ = [
    "make_T",
    "invert",
    "transform_points",
    "rpy_to_R",
    "R_to_rpy",
    "quat_xyzw_to_R",
    "R_to_quat_xyzw",
    "pose_to_T",
    "T_to_xyz_rpy",
    "rotation_angle",
    "rotation_error_deg",
    "translation_error",
    "rigid_register",
    "look_at",
    "rotvec_to_R",
    "as_rotation",
    "as_transform",
]

RIGID_TOL = 1e-4
"""How far R^T R may be from I (max abs entry) for a matrix read from a file to count as a rotation.

Loose enough for a matrix written with 5 decimals, tight enough to refuse a rotation scaled by 1.0001."""


def as_rotation(R: ArrayLike, what: str = "R") -> NDArray[np.float64]:
    """Validate a rotation matrix read from outside: shape (3, 3), finite, orthonormal, det +1.

    Raises
    ------
    ValueError
        Naming ``what`` and what is wrong (a scaled matrix, a reflection, NaN ...).
    """
    try:
        R = np.asarray(R, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a 3x3 matrix of numbers") from None
    if R.shape != (3, 3):
        raise ValueError(f"{what}: expected a 3x3 rotation, got shape {R.shape}")
    if not np.isfinite(R).all():
        raise ValueError(f"{what}: not finite (NaN or inf)")
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > RIGID_TOL:
        raise ValueError(f"{what}: not a rotation (R^T R differs from I by {err:.2g}; scaled or sheared?)")
    if np.linalg.det(R) < 0:
        raise ValueError(f"{what}: a reflection (det = -1), not a rotation")
    return R


def as_transform(T: ArrayLike, what: str = "T") -> NDArray[np.float64]:
    """Validate a rigid transform read from outside: (4, 4), finite, rotation block, last row 0 0 0 1.

    Raises
    ------
    ValueError
        Naming ``what`` and what is wrong.
    """
    try:
        T = np.asarray(T, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a 4x4 matrix of numbers") from None
    if T.shape != (4, 4):
        raise ValueError(f"{what}: expected a 4x4 transform, got shape {T.shape}")
    if not np.isfinite(T).all():
        raise ValueError(f"{what}: not finite (NaN or inf)")
    if np.abs(T[3] - [0, 0, 0, 1]).max() > 1e-9:
        raise ValueError(f"{what}: the last row must be 0 0 0 1, got {np.round(T[3], 6).tolist()}")
    as_rotation(T[:3, :3], f"{what} (rotation part)")
    return T


def make_T(R: ArrayLike | None = None, t: ArrayLike | None = None) -> NDArray[np.float64]:
    """Build a 4x4 homogeneous transform from a rotation (3, 3) and a translation (3,)."""
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = np.asarray(R, dtype=float)
    if t is not None:
        T[:3, 3] = np.asarray(t, dtype=float).reshape(3)
    return T


def invert(T: ArrayLike) -> NDArray[np.float64]:
    """Inverse of a rigid transform (4, 4): ``T_b_a`` from ``T_a_b``."""
    T = np.asarray(T, dtype=float)
    R = T[:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ T[:3, 3]
    return out


def transform_points(T: ArrayLike, p: ArrayLike) -> NDArray[np.float64]:
    """Apply ``T`` (4, 4) to points ``p`` (N, 3) or (3,); returns the same shape."""
    T = np.asarray(T, dtype=float)
    p = np.asarray(p, dtype=float)
    return p @ T[:3, :3].T + T[:3, 3]


def rpy_to_R(rpy: ArrayLike) -> NDArray[np.float64]:
    """Roll, pitch, yaw (rad) to a rotation matrix, URDF convention ``Rz(y) Ry(p) Rx(r)``."""
    return Rotation.from_euler("xyz", np.asarray(rpy, dtype=float)).as_matrix()


def R_to_rpy(R: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrix to roll, pitch, yaw (rad), inverse of :func:`rpy_to_R`."""
    return Rotation.from_matrix(np.asarray(R, dtype=float)).as_euler("xyz")


def quat_xyzw_to_R(q: ArrayLike) -> NDArray[np.float64]:
    """Quaternion ``[x, y, z, w]`` (normalised here) to a rotation matrix."""
    q = np.asarray(q, dtype=float)
    n = np.linalg.norm(q)
    if n < 1e-12:
        raise ValueError("zero quaternion")
    return Rotation.from_quat(q / n).as_matrix()


def R_to_quat_xyzw(R: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrix to quaternion ``[x, y, z, w]`` with ``w >= 0``."""
    q = Rotation.from_matrix(np.asarray(R, dtype=float)).as_quat()
    return q if q[3] >= 0 else -q


def rotvec_to_R(v: ArrayLike) -> NDArray[np.float64]:
    """Rotation vector (axis * angle, rad) to a rotation matrix."""
    return Rotation.from_rotvec(np.asarray(v, dtype=float)).as_matrix()


def pose_to_T(xyz: ArrayLike, rpy: ArrayLike = (0.0, 0.0, 0.0)) -> NDArray[np.float64]:
    """Pose from position (m) and roll-pitch-yaw (rad)."""
    return make_T(rpy_to_R(rpy), xyz)


def T_to_xyz_rpy(T: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Position (3,) and roll-pitch-yaw (3,) of a transform."""
    T = np.asarray(T, dtype=float)
    return T[:3, 3].copy(), R_to_rpy(T[:3, :3])


def rotation_angle(R: ArrayLike) -> float:
    """Angle (rad) of a rotation matrix, robust near 0 and pi."""
    R = np.asarray(R, dtype=float)
    return float(np.linalg.norm(Rotation.from_matrix(R).as_rotvec()))


def rotation_error_deg(T1: ArrayLike, T2: ArrayLike) -> float:
    """Angle (deg) of the relative rotation between two transforms or rotation matrices."""
    A = np.asarray(T1, dtype=float)[:3, :3]
    B = np.asarray(T2, dtype=float)[:3, :3]
    return float(np.degrees(rotation_angle(A.T @ B)))


def translation_error(T1: ArrayLike, T2: ArrayLike) -> float:
    """Distance (m) between the origins of two transforms."""
    return float(np.linalg.norm(np.asarray(T1, float)[:3, 3] - np.asarray(T2, float)[:3, 3]))


def rigid_register(src: ArrayLike, dst: ArrayLike, weights: ArrayLike | None = None) -> NDArray[np.float64]:
    """Least-squares rigid transform ``T`` with ``dst ~ T @ src`` (Kabsch/Umeyama, no scale).

    Parameters
    ----------
    src, dst : array-like, shape (N, 3)
        Corresponding points, N >= 3 and not all collinear.
    weights : array-like, shape (N,), optional
        Non-negative weights per correspondence.

    Returns
    -------
    T : ndarray, shape (4, 4)
        A proper rotation (det = +1, reflections are corrected) and translation.
    """
    src = np.asarray(src, dtype=float).reshape(-1, 3)
    dst = np.asarray(dst, dtype=float).reshape(-1, 3)
    if src.shape != dst.shape or len(src) < 3:
        raise ValueError(f"need >= 3 paired points, got {src.shape} and {dst.shape}")
    w = np.ones(len(src)) if weights is None else np.asarray(weights, dtype=float).reshape(-1)
    w = w / w.sum()
    cs = w @ src
    cd = w @ dst
    H = (src - cs).T @ ((dst - cd) * w[:, None])
    U, S, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(Vt.T @ U.T))
    if d == 0:
        d = 1.0
    D = np.diag([1.0, 1.0, d])
    R = Vt.T @ D @ U.T
    return make_T(R, cd - R @ cs)


def look_at(eye: ArrayLike, target: ArrayLike, up: ArrayLike = (0.0, 0.0, 1.0)) -> NDArray[np.float64]:
    """Pose of an optical camera frame (x right, y down, z forward) at ``eye`` looking at ``target``.

    ``up`` is the world direction that appears upwards in the image.
    """
    eye = np.asarray(eye, dtype=float)
    z = np.asarray(target, dtype=float) - eye
    z /= np.linalg.norm(z)
    up = np.asarray(up, dtype=float)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-9:
        raise ValueError("look_at: viewing direction is parallel to 'up'")
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return make_T(np.column_stack([x, y, z]), eye)
