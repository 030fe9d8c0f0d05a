"""Cluttered scenes: several instances per object, objects touching, the gripper over one, extra light.

Footprints are convex polygons on the table (a box's rectangle, a cylinder's circumscribed 16-gon);
two things are apart when a separating axis of their footprints (an edge normal, SAT) shows a gap of
at least the clearance, which never accepts an overlap. A touching object is put against a face of one
placed before it (a box turned like its neighbour, faces flush 0.5 mm apart, or a can against a face or
another can), on the far side of that face's plane, so it cannot overlap it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import make_T, rpy_to_R

if TYPE_CHECKING:
    from pickplace.sim.scene import PlacedObject, SceneLight, SceneSimOptions
    from pickplace.workcell import Workcell

__all__ = [
    "footprint",
    "footprints_apart",
    "place_footprint",
    "sample_cluttered_scene",
    "hover_configuration",
    "sample_light",
    "camera_light_options",
]

_TOUCH_GAP_M = 0.0005
_N_GON = 16


def footprint(shape: str, size: tuple[float, ...], x: float, y: float, yaw: float) -> NDArray[np.float64]:
    """The footprint of an upright box (``size`` x, y, z) or cylinder (``size`` radius, height) centred
    at (x, y) and turned by ``yaw``: a convex polygon (N, 2), counter-clockwise.
    """
    c, s = np.cos(yaw), np.sin(yaw)
    R = np.array([[c, -s], [s, c]])
    if shape == "box":
        hx, hy = size[0] / 2, size[1] / 2
        local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    else:
        a = (np.arange(_N_GON) + 0.5) * 2 * np.pi / _N_GON
        rr = size[0] / np.cos(np.pi / _N_GON)  # circumscribed: holds the circle
        local = rr * np.column_stack([np.cos(a), np.sin(a)])
    return local @ R.T + [x, y]


def _separation(a: NDArray, b: NDArray) -> float:
    """The largest gap between the projections of two convex polygons on their edge normals (<= 0 when
    they overlap on every axis; a lower bound of their distance otherwise).
    """
    best = -np.inf
    for P in (a, b):
        e = np.roll(P, -1, axis=0) - P
        nrm = np.column_stack([e[:, 1], -e[:, 0]])
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
        pa, pb = a @ nrm.T, b @ nrm.T
        gap = np.maximum(pb.min(0) - pa.max(0), pa.min(0) - pb.max(0))
        best = max(best, float(gap.max()))
    return best


def footprints_apart(a: NDArray, b: NDArray, clearance: float) -> bool:
    """True when the convex footprints ``a`` (N, 2) and ``b`` (M, 2) are at least ``clearance`` apart
    along a separating axis.
    """
    return _separation(a, b) >= clearance


def _extent(shape: str, size: tuple[float, ...], axis_local: int) -> float:
    """Half extent of a footprint along its own x (0) or y (1) axis."""
    return size[0] if shape != "box" else size[axis_local] / 2


def _touching_pose(nb: tuple, shape: str, size: tuple[float, ...], rng: np.random.Generator):
    """(x, y, yaw) of a new object against the neighbour ``nb`` = (shape, size, x, y, yaw)."""
    shape_a, size_a, xa, ya, yaw_a = nb
    if shape_a == "box":
        k = int(rng.integers(4))  # which face of the neighbour: +x, +y, -x, -y
        ang = yaw_a + k * np.pi / 2
        axis_a = k % 2
        yaw_b = yaw_a + int(rng.integers(4)) * np.pi / 2 if shape == "box" else rng.uniform(-np.pi, np.pi)
        e = np.array([np.cos(ang), np.sin(ang)])
        lat_dir = np.array([-e[1], e[0]])
        ha, la = _extent(shape_a, size_a, axis_a), _extent(shape_a, size_a, 1 - axis_a)
    else:
        ang = rng.uniform(-np.pi, np.pi)
        e = np.array([np.cos(ang), np.sin(ang)])
        lat_dir = np.array([-e[1], e[0]])
        ha, la = size_a[0], 0.0
        yaw_b = ang + int(rng.integers(4)) * np.pi / 2 if shape == "box" else rng.uniform(-np.pi, np.pi)
    if shape == "box":
        # the local axis of the new box that lies along e
        rel = (ang - yaw_b) % np.pi
        axis_b = 0 if min(rel, np.pi - rel) < np.pi / 4 else 1
        hb, lb = _extent(shape, size, axis_b), _extent(shape, size, 1 - axis_b)
    else:
        hb, lb = size[0], 0.0
    # slide along the face, keeping contact: a can stays within the face, a box overlaps it
    span = la if shape != "box" else (la + lb if shape_a == "box" else lb)
    lat = rng.uniform(-0.8, 0.8) * span
    p = np.array([xa, ya]) + (ha + hb + _TOUCH_GAP_M) * e + lat * lat_dir
    return float(p[0]), float(p[1]), float(yaw_b)


def sample_cluttered_scene(
    wc: Workcell, rng: np.random.Generator, options: SceneSimOptions
) -> tuple[list[PlacedObject], list[tuple]]:
    """Objects (several instances, some touching) at poses on the table region.

    Returns
    -------
    objects : list of PlacedObject
        In the workcell's object order, instances numbered 0, 1, ... per object.
    footprints : list of tuple
        ``(shape, size, x, y, yaw)`` of everything placed (for the distractors that follow).
    """
    from pickplace.sim.scene import PlacedObject, _height

    opt = options
    specs = list(wc.objects) if opt.objects is None else [wc.object(n) for n in opt.objects]
    lo, hi = (int(v) for v in opt.instances)
    if lo < 1 or hi < lo:
        raise InputError(f"`instances` {opt.instances}: need 1 <= lo <= hi")
    counts = [int(rng.integers(lo, hi + 1)) for _ in specs]
    if opt.crowd_instances > 0 and specs:
        k = int(rng.integers(len(specs)))
        counts[k] = max(counts[k], int(opt.crowd_instances))
    items = [(s, i) for s, c in zip(specs, counts, strict=True) for i in range(c)]
    order = rng.permutation(len(items))
    placed: list[tuple] = []
    polys: list[NDArray] = []
    out: dict[tuple[str, int], PlacedObject] = {}
    for j in order:
        s, inst = items[int(j)]
        x, y, yaw = place_footprint(wc, rng, s.shape, tuple(s.size), placed, polys, opt, f"{s.name} #{inst}")
        T = make_T(rpy_to_R([0.0, 0.0, yaw]), [x, y, wc.table.z_top + _height(s.shape, tuple(s.size)) / 2])
        out[(s.name, inst)] = PlacedObject(s.name, s.shape, tuple(s.size), s.color_bgr, T, s, inst)
    objs = [out[(s.name, i)] for s in specs for i in range(counts[specs.index(s)])]
    return objs, placed


def place_footprint(
    wc: Workcell,
    rng: np.random.Generator,
    shape: str,
    size: tuple[float, ...],
    placed: list[tuple],
    polys: list[NDArray],
    opt: SceneSimOptions,
    what: str,
    touching: bool = True,
) -> tuple[float, float, float]:
    """A free (x, y, yaw) on the table region for one footprint, touching an earlier one with chance
    ``opt.p_touching``; appends it to ``placed`` and ``polys``.
    """
    from pickplace.sim.scene import _raised_obstacles_xy

    (x0, x1), (y0, y1) = wc.table.x_range, wc.table.y_range
    blocked = [np.array([[a, c], [b, c], [b, d], [a, d]], float) for a, b, c, d in _raised_obstacles_xy(wc)]
    want_touch = touching and bool(placed) and rng.uniform() < opt.p_touching
    for attempt in range(opt.max_attempts):
        nb = None
        if want_touch and attempt < opt.max_attempts // 2:
            nb = int(rng.integers(len(placed)))
            x, y, yaw = _touching_pose(placed[nb], shape, size, rng)
        else:
            x, y, yaw = rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-np.pi, np.pi)
        P = footprint(shape, size, x, y, yaw)
        if P[:, 0].min() < x0 or P[:, 0].max() > x1 or P[:, 1].min() < y0 or P[:, 1].max() > y1:
            continue
        if any(not footprints_apart(P, Q, opt.clearance_m) for k, Q in enumerate(polys) if k != nb):
            continue
        if any(not footprints_apart(P, B, opt.clearance_m) for B in blocked):
            continue
        placed.append((shape, size, x, y, yaw))
        polys.append(P)
        return x, y, yaw
    raise InputError(
        f"workcell {wc.name}: no free place on the table for {what} after {opt.max_attempts} tries — "
        "fewer instances or distractors, or a larger table region"
    )


def hover_configuration(
    wc: Workcell,
    objects: list[PlacedObject],
    rng: np.random.Generator,
    T_base_cam: NDArray[np.float64],
    tries: int = 8,
) -> tuple[NDArray[np.float64], PlacedObject] | None:
    """A collision-free configuration with the gripper above an object, pulled along that object's line
    of sight from the camera at ``T_base_cam`` (so it hides part of it), tool z pointing down.

    Returns
    -------
    (q, object) or None
        None when IK reaches no such pose in ``tries`` draws.
    """
    from pickplace.ik import IKOptions, solve_ik
    from pickplace.sim.scene import _height

    if not objects:
        return None
    top_all = max(o.T_base_obj[2, 3] + _height(o.shape, o.size) / 2 for o in objects)
    cam = np.asarray(T_base_cam, float)[:3, 3]
    ik_opt = IKOptions(
        restarts=10, max_iters=80, time_limit_s=30.0, check_collision=True, diagnose_limits=False
    )
    for _ in range(tries):
        target = objects[int(rng.integers(len(objects)))]
        top = target.T_base_obj[:3, 3] + [0.0, 0.0, _height(target.shape, target.size) / 2]
        z = max(top[2] + rng.uniform(0.03, 0.10), top_all + 0.02)
        t = (z - top[2]) / max(cam[2] - top[2], 1e-3)
        xy = top[:2] + rng.uniform(0.3, 1.1) * t * (cam[:2] - top[:2])
        R = rpy_to_R([np.pi, 0.0, rng.uniform(-np.pi, np.pi)])  # tool z down
        res = solve_ik(wc.robot, make_T(R, [xy[0], xy[1], z]), wc.home, ik_opt, rng)
        if res.success and res.q is not None:
            return np.asarray(res.q, float), target
    return None


def sample_light(wc: Workcell, rng: np.random.Generator, gradient: float, spot_gain: float) -> SceneLight:
    """A random gradient (strength up to ``gradient``, any direction) and a spot (gain up to
    ``spot_gain``) on a random point of the table region.
    """
    from pickplace.sim.scene import SceneLight

    g = float(rng.uniform(0.5, 1.0) * gradient) if gradient else 0.0
    a = rng.uniform(-np.pi, np.pi)
    spot = None
    gain = 0.0
    if spot_gain:
        (x0, x1), (y0, y1) = wc.table.x_range, wc.table.y_range
        spot = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)), float(wc.table.z_top))
        gain = float(rng.uniform(0.5, 1.0) * spot_gain)
    return SceneLight(g, (float(np.cos(a)), float(np.sin(a))), spot, float(rng.uniform(0.06, 0.14)), gain)


def camera_light_options(light: SceneLight | None, base, camera, T_cam_base: NDArray):
    """The render options of one camera under a scene light: the gradient, and the spot's centre and
    radius projected into that camera.
    """
    from dataclasses import replace

    if light is None:
        return base
    opt = replace(base, gradient=light.gradient, gradient_dir=light.gradient_dir)
    if light.spot_xyz is not None and light.spot_gain:
        p = T_cam_base[:3, :3] @ np.asarray(light.spot_xyz) + T_cam_base[:3, 3]
        if p[2] > 0.05:
            uv, _ = cv2.projectPoints(p.reshape(1, 1, 3), np.zeros(3), np.zeros(3), camera.K, camera.D)
            r_px = float(camera.K[0, 0] * light.spot_radius_m / p[2])
            opt = replace(
                opt,
                spot_uv=tuple(float(v) for v in uv.reshape(2)),
                spot_radius_px=r_px,
                spot_gain=light.spot_gain,
            )
    return opt
