"""Denavit–Hartenberg arms: forward kinematics from a DH table and a URDF writer.

Standard (distal) DH: ``T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``; the flange frame of an n-joint
arm is ``T_0_n = T_1 ... T_n`` with ``theta_i = q_i + offset_i``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.geometry import make_T

__all__ = ["DHRow", "LAB6R_DH", "dh_transform", "dh_fk", "write_dh_urdf"]


@dataclass(frozen=True)
class DHRow:
    """One standard DH row (metres, radians) with the joint's limits."""

    a: float
    d: float
    alpha: float
    theta_offset: float = 0.0
    lower: float = -np.pi
    upper: float = np.pi
    radius: float = 0.04


# The 6R arm of the stereo-localization paper (a, d in metres, alpha in radians).
LAB6R_DH: tuple[DHRow, ...] = (
    DHRow(0.0365, 0.438, -np.pi / 2, lower=np.radians(-170), upper=np.radians(170), radius=0.06),
    DHRow(0.2515, 0.0, 0.0, lower=np.radians(-150), upper=np.radians(30), radius=0.045),
    DHRow(0.125, 0.0, 0.0, lower=np.radians(-150), upper=np.radians(150), radius=0.04),
    DHRow(0.092, 0.0, np.pi / 2, lower=np.radians(-180), upper=np.radians(180), radius=0.035),
    DHRow(0.0, 0.0, -np.pi / 2, lower=np.radians(-120), upper=np.radians(120), radius=0.035),
    DHRow(0.0, 0.1528, 0.0, lower=np.radians(-180), upper=np.radians(180), radius=0.03),
)


def dh_transform(a: float, d: float, alpha: float, theta: float) -> NDArray[np.float64]:
    """``Rz(theta) Tz(d) Tx(a) Rx(alpha)`` as a 4x4 array."""
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array(
        [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def dh_fk(rows: tuple[DHRow, ...], q: ArrayLike) -> NDArray[np.float64]:
    """Flange pose ``T_0_n`` (4, 4) for joint values ``q`` (n,)."""
    q = np.asarray(q, dtype=float).reshape(-1)
    T = np.eye(4)
    for r, qi in zip(rows, q, strict=True):
        T = T @ dh_transform(r.a, r.d, r.alpha, qi + r.theta_offset)
    return T


def _cyl_along(axis: str, start: float, length: float, offset: NDArray) -> NDArray[np.float64]:
    """Pose of a URDF cylinder (axis z) lying along ``axis`` from ``start`` for ``length``."""
    if axis == "z":
        return make_T(np.eye(3), offset + np.array([0.0, 0.0, start + length / 2]))
    Ry = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # z -> x
    return make_T(Ry, offset + np.array([start + length / 2, 0.0, 0.0]))


def write_dh_urdf(
    path: str | Path,
    rows: tuple[DHRow, ...],
    name: str = "dh_arm",
    trim: float = 0.05,
    velocity: float = 2.0,
    effort: float = 100.0,
) -> Path:
    """Write a URDF whose flange frame ``tool0`` reproduces :func:`dh_fk` exactly.

    Joint ``joint{i}`` rotates about the z axis of DH frame i-1; link ``link{i}`` carries cylinders
    along the DH segment (``d`` along z, then ``a`` along x), trimmed by ``trim`` at the distal ends
    of the wrist so that non-adjacent links do not touch at every configuration.
    """
    import yourdfpy as u

    links = [
        u.Link(
            name="base_link",
            collisions=[
                u.Collision(
                    name="base_link_c",
                    origin=make_T(t=[0, 0, 0.05]),
                    geometry=u.Geometry(cylinder=u.Cylinder(radius=0.09, length=0.1)),
                )
            ],
        )
    ]
    joints = []
    prev_tail = np.eye(4)  # Tz(d) Tx(a) Rx(alpha) of the previous row
    for i, r in enumerate(rows, start=1):
        cols = []
        if r.d > 1e-9:
            start = 0.1 if i == 1 else (trim if i > 1 else 0.0)
            length = max(r.d - start, 1e-3)
            cols.append(
                u.Collision(
                    name=f"link{i}_d",
                    origin=_cyl_along("z", start, length, np.zeros(3)),
                    geometry=u.Geometry(cylinder=u.Cylinder(radius=r.radius, length=length)),
                )
            )
        if r.a > 1e-9:
            cols.append(
                u.Collision(
                    name=f"link{i}_a",
                    origin=_cyl_along("x", 0.0, r.a, np.array([0.0, 0.0, r.d])),
                    geometry=u.Geometry(cylinder=u.Cylinder(radius=r.radius, length=r.a)),
                )
            )
        links.append(u.Link(name=f"link{i}", collisions=cols))
        origin = prev_tail @ make_T(
            np.array(
                [
                    [np.cos(r.theta_offset), -np.sin(r.theta_offset), 0],
                    [np.sin(r.theta_offset), np.cos(r.theta_offset), 0],
                    [0, 0, 1],
                ]
            )
        )
        joints.append(
            u.Joint(
                name=f"joint{i}",
                type="revolute",
                parent="base_link" if i == 1 else f"link{i - 1}",
                child=f"link{i}",
                origin=origin,
                axis=np.array([0.0, 0, 1]),
                limit=u.Limit(effort=effort, velocity=velocity, lower=r.lower, upper=r.upper),
            )
        )
        prev_tail = dh_transform(r.a, r.d, r.alpha, 0.0)
    links.append(u.Link(name="tool0"))
    joints.append(
        u.Joint(name="flange", type="fixed", parent=f"link{len(rows)}", child="tool0", origin=prev_tail)
    )
    robot = u.Robot(name=name, links=links, joints=joints)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    u.URDF(robot=robot).write_xml_file(str(path))
    return path
