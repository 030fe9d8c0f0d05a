"""Closed-form inverse kinematics of the lab6r arm (``pickplace.dh.LAB6R_DH``), all eight branches.

The arm (standard DH, ``T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``) has a shoulder offset ``a1``
with ``alpha1 = -pi/2``, three parallel axes (joints 2, 3, 4: ``alpha2 = alpha3 = 0``, ``d2 = d3 = d4 =
0``), then joint 5 (``alpha4 = +pi/2``, ``a4`` along the arm) and joint 6 (``alpha5 = -pi/2``,
``a5 = d5 = 0``), the flange ``d6`` along the last axis. Hence:

1. The wrist point ``o5 = p - d6 z6`` (origin of frames 4 and 5) is known from the target.
2. Joints 2-4 move in the vertical plane through the base z axis at azimuth ``theta1``, which must
   contain ``o5``: ``theta1 = atan2(y, x)`` or that ``+ pi`` (two shoulder branches).
3. Joint 5's axis ``z4`` lies in that plane and is perpendicular to the approach ``z6``:
   ``z4 = +-(z1 x z6) / |z1 x z6|`` (two wrist branches); ``x4 = z1 x z4`` gives
   ``o3 = o5 - a4 x4`` and the plane angle ``theta2 + theta3 + theta4``.
4. ``theta2, theta3`` from the planar two-link problem ``o1 -> o3`` (two elbow branches).
5. ``theta5, theta6`` from ``R_4_6 = Rz(theta5) Rx(-pi/2) Rz(theta6)``.

Singular poses (the wrist point on the base axis, or ``z6`` parallel to joint 2's axis) have infinitely
many solutions; there one representative per branch is returned (``theta1 = 0``, or ``x4`` along the
line from the shoulder to the wrist point).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.dh import LAB6R_DH, DHRow, dh_fk
from pickplace.errors import InputError
from pickplace.geometry import invert

if TYPE_CHECKING:
    from pickplace.robot import Robot

__all__ = ["ik_lab6r", "lab6r_branches", "solve_ik_lab6r", "check_lab6r_structure"]

_EPS = 1e-10


def _wrap(a: NDArray | float) -> NDArray | float:
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def check_lab6r_structure(dh: tuple[DHRow, ...]) -> None:
    """Raise ``InputError`` unless ``dh`` has the geometry this solver assumes (see module docstring)."""
    if len(dh) != 6:
        raise InputError(f"lab6r IK needs 6 DH rows, got {len(dh)}")
    r = dh
    ok = (
        abs(abs(r[0].alpha) - np.pi / 2) < 1e-9
        and abs(r[1].alpha) < 1e-9
        and abs(r[2].alpha) < 1e-9
        and abs(r[1].d) < 1e-9
        and abs(r[2].d) < 1e-9
        and abs(r[3].d) < 1e-9
        and abs(r[3].alpha - np.pi / 2) < 1e-9
        and abs(r[4].alpha + np.pi / 2) < 1e-9
        and abs(r[4].a) < 1e-9
        and abs(r[4].d) < 1e-9
        and abs(r[5].a) < 1e-9
        and abs(r[5].alpha) < 1e-9
    )
    if not ok:
        raise InputError(
            "DH table does not have the lab6r structure (alpha1 = +-pi/2, joints 2-4 parallel "
            "with d = 0, alpha4 = pi/2, alpha5 = -pi/2, a5 = d5 = a6 = alpha6 = 0)"
        )


def lab6r_branches(T_0_6: ArrayLike, dh: tuple[DHRow, ...] = LAB6R_DH) -> list[NDArray[np.float64]]:
    """Every closed-form solution (up to 8) of the flange pose ``T_0_6``, joint limits ignored.

    Parameters
    ----------
    T_0_6 : array-like, shape (4, 4)
        Flange (``tool0``) pose in the DH base frame.
    dh : tuple of DHRow
        The DH table (lab6r structure; ``theta_offset`` is honoured).

    Returns
    -------
    list of ndarray, shape (6,)
        Joint vectors wrapped into ``(-pi, pi]``; an unreachable pose gives an empty list.
    """
    check_lab6r_structure(dh)
    T = np.asarray(T_0_6, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    a1, d1 = dh[0].a, dh[0].d
    a2, a3, a4, d6 = dh[1].a, dh[2].a, dh[3].a, dh[5].d
    z6 = R[:, 2]
    o5 = p - d6 * z6
    rxy = np.hypot(o5[0], o5[1])
    t1_base = np.arctan2(o5[1], o5[0]) if rxy > _EPS else 0.0
    out: list[NDArray[np.float64]] = []
    for t1 in (t1_base, t1_base + np.pi):
        c1, s1_ = np.cos(t1), np.sin(t1)
        # frame 1: x1 horizontal at azimuth t1; z1 = Rz(t1) Rx(alpha1) z = -s1 * (-sin t1, cos t1, 0)
        R01 = _rot01(t1, dh[0].alpha)
        x1, y1, z1 = R01[:, 0], R01[:, 1], R01[:, 2]
        o1 = np.array([a1 * c1, a1 * s1_, d1])
        cz = np.cross(z1, z6)
        ncz = np.linalg.norm(cz)
        if ncz > 1e-9:
            z4_opts = (cz / ncz, -cz / ncz)
            x4_opts = tuple(np.cross(z1, z4) for z4 in z4_opts)
        else:
            # z6 parallel to the plane normal: z4 free in the plane; pick x4 along shoulder -> wrist
            v = o5 - o1
            v = v - (v @ z1) * z1
            nv = np.linalg.norm(v)
            u = v / nv if nv > _EPS else x1
            x4_opts = (u, -u)
        for x4 in x4_opts:
            o3 = o5 - a4 * x4
            # planar two-link o1 -> o3 in frame 1's x-y plane
            v = o3 - o1
            px, py = float(v @ x1), float(v @ y1)
            if abs(float(v @ z1)) > 1e-6:
                continue  # the wrist point is not in the arm plane (cannot happen for exact input)
            c3 = (px * px + py * py - a2 * a2 - a3 * a3) / (2 * a2 * a3)
            if c3 > 1 + 1e-9 or c3 < -1 - 1e-9:
                continue
            c3 = float(np.clip(c3, -1.0, 1.0))
            for sgn in (1.0, -1.0):
                t3 = sgn * np.arccos(c3)
                t2 = np.arctan2(py, px) - np.arctan2(a3 * np.sin(t3), a2 + a3 * np.cos(t3))
                # plane angle of x4 in frame 1: theta2 + theta3 + theta4
                phi = np.arctan2(float(x4 @ y1), float(x4 @ x1))
                t4 = phi - t2 - t3
                R04 = R01 @ _rz(t2 + t3 + t4) @ _rx(dh[3].alpha)
                M = R04.T @ R  # = Rz(t5) Rx(-pi/2) Rz(t6)
                t5 = np.arctan2(-M[0, 2], M[1, 2])
                t6 = np.arctan2(-M[2, 0], -M[2, 1])
                theta = np.array([t1, t2, t3, t4, t5, t6])
                q = _wrap(theta - np.array([r.theta_offset for r in dh]))
                out.append(np.asarray(q, dtype=float))
    return _dedup(out)


def _rz(t: float) -> NDArray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rx(t: float) -> NDArray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot01(t1: float, alpha1: float) -> NDArray:
    return _rz(t1) @ _rx(alpha1)


def _dedup(qs: list[NDArray], tol: float = 1e-9) -> list[NDArray]:
    out: list[NDArray] = []
    for q in qs:
        if not any(np.abs(_wrap(q - s)).max() < tol for s in out):
            out.append(q)
    return out


def _within(q: NDArray, dh: tuple[DHRow, ...], tol: float = 1e-9) -> bool:
    lo = np.array([r.lower for r in dh])
    hi = np.array([r.upper for r in dh])
    return bool(np.all(q >= lo - tol) and np.all(q <= hi + tol))


def ik_lab6r(
    T_0_6: ArrayLike,
    dh: tuple[DHRow, ...] = LAB6R_DH,
    check_fk_m: float = 1e-6,
) -> list[NDArray[np.float64]]:
    """Closed-form solutions of the flange pose ``T_0_6`` that are inside the DH table's joint limits.

    Every returned solution's forward kinematics is verified against the target (to ``check_fk_m``
    metres) so that a branch computed at a near-singular pose is dropped rather than returned wrong.

    Returns
    -------
    list of ndarray, shape (6,)
        Up to eight joint vectors (radians). See :func:`lab6r_branches` for all branches.
    """
    T = np.asarray(T_0_6, dtype=float)
    out = []
    for q in lab6r_branches(T, dh):
        if not _within(q, dh):
            continue
        Tq = dh_fk(dh, q)
        if np.linalg.norm(Tq[:3, 3] - T[:3, 3]) > check_fk_m or np.abs(Tq[:3, :3] - T[:3, :3]).max() > 1e-6:
            continue
        out.append(q)
    return out


def solve_ik_lab6r(
    robot: Robot, T_base_tool: ArrayLike, check_collision: bool = False, q_seed: ArrayLike | None = None
) -> list[NDArray[np.float64]]:
    """Closed-form IK of a lab6r :class:`~pickplace.robot.Robot` for its tool (TCP) frame.

    The robot's tool frame is ``tool0 @ robot.T_link_tool`` (its tool link must be ``tool0``, the DH
    flange); the robot's own joint limits (e.g. narrowed by a workcell) apply.

    Returns
    -------
    list of ndarray, shape (6,)
        Solutions within the robot's limits (and collision-free when ``check_collision``), nearest to
        ``q_seed`` first when given.
    """
    if robot.tool_link != "tool0" or robot.nq != 6:
        raise InputError(f"robot {robot.name}: the lab6r closed form needs the tool on 'tool0' and 6 joints")
    T_0_6 = np.asarray(T_base_tool, dtype=float) @ invert(robot.T_link_tool)
    sols = [q for q in lab6r_branches(T_0_6) if robot.within_limits(q)]
    if check_collision:
        sols = [q for q in sols if not robot.in_collision(q)]
    if q_seed is not None:
        s = robot.check_q(q_seed)
        sols.sort(key=lambda q: float(np.abs(q - s).sum()))
    return sols
