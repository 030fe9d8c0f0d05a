"""``bench narrow``: narrow-passage problem sets for any robot, in the MotionBenchMaker format.

Three kinds of obstacle, each built from boxes in an obstacle frame ``O`` (origin at the centre of the
opening, x pointing away from the robot, z up):

- ``box``: a box open on the side that faces the robot; the goal puts the tool inside it.
- ``slot``: a wall with a rectangular slot; the goal puts the tool beyond the wall.
- ``shelf``: a low shelf board over a table, closed at the back; the goal puts the tool under the board.

Nothing is tuned to one robot. The generator measures the robot: its reach (:func:`pickplace.ik.reach_bound`)
and its hand (:func:`hand_model`: the geometry rigidly attached to the last joint, its axis and the radius
of the cylinder about that axis that holds it). Openings are the hand's radius plus a random clearance,
placements are random fractions of the reach around the base, and the goal and start configurations come
from IK (the goal: the hand's axis pointing into the opening, a random roll; the start: a random pose
outside the obstacle). A problem is kept only when the start and goal are collision-free with the exact
check (``Robot.in_collision``) and the straight joint-space edge between them collides, so a planner has
to find the passage. Each problem draws from its own seed (``seed``, kind, number), so the first N
problems of a set do not depend on ``count``.

A set folder holds ``sceneNNNN.yaml`` (MoveIt planning scene) + ``requestNNNN.yaml`` (start state and
joint goal) pairs that ``bench mbm`` reads (:func:`pickplace.workcell.load_moveit_scene`,
:func:`pickplace.workcell.load_moveit_request`), and ``set.yaml``: the options, the robot, its hand and
each problem's obstacle frame and dimensions.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from pickplace.bench.validate import DEFAULT_STEP_RAD
from pickplace.errors import CheckFailed, InputError

if TYPE_CHECKING:
    from pickplace.robot import Robot
    from pickplace.workcell import Obstacle, Workcell

__all__ = [
    "NARROW_KINDS",
    "NarrowOptions",
    "HandModel",
    "Panel",
    "NarrowObstacle",
    "NarrowProblem",
    "hand_model",
    "narrow_robot_urdf",
    "make_narrow_obstacle",
    "edge_collides",
    "generate_narrow_problem",
    "generate_narrow_set",
    "narrow_scene",
    "narrow_request",
    "write_narrow_set",
]

NARROW_KINDS: tuple[str, ...] = ("box", "slot", "shelf")
_KIND_ID = {k: i for i, k in enumerate(NARROW_KINDS)}
_UP = np.array([0.0, 0.0, 1.0])


def _range(name: str, v: tuple[float, float], lo: float = 0.0) -> tuple[float, float]:
    a, b = (float(x) for x in v)
    if not (math.isfinite(a) and math.isfinite(b) and lo <= a <= b):
        raise InputError(f"`{name}`: expected MIN <= MAX, both >= {lo:g}, got {a:g}, {b:g}")
    return a, b


@dataclass(frozen=True)
class NarrowOptions:
    """Settings of the generator; lengths in metres, ``*_reach`` as fractions of the robot's reach.

    Attributes
    ----------
    kind : str
        ``box``, ``slot``, ``shelf`` or ``all``.
    count : int
        Problems per set.
    seed : int
        Seed of every draw (each problem has its own stream from ``seed``, its kind and its number).
    clearance_m : (float, float)
        Gap between the hand's enclosing cylinder and the opening's sides (each side drawn alone).
    depth_hand : (float, float)
        How far the hand's tip goes past the opening (box, shelf) or past the wall (slot), as a fraction
        of the hand's length (:class:`HandModel`); never less than puts the tool frame 2 cm past it.
    distance_reach : (float, float)
        Horizontal distance of the opening from the first joint's axis.
    height_reach : (float, float)
        Height of the opening's centre above the first joint's origin.
    yaw_deg : float
        The opening faces the robot's axis to within this angle.
    max_tries : int
        Obstacle placements tried per problem before giving up.
    starts_per_goal : int
        Start poses tried per goal configuration.
    ik_restarts : int
        Random restarts of one IK call (a count, not a time, so that a set does not depend on the
        machine's speed or load; 2 s of CPU time per call is only a backstop).
    check_step_rad : float
        Largest joint step of the straight-edge check (the benchmark's re-check step by default).
    """

    kind: str = "all"
    count: int = 25
    seed: int = 0
    clearance_m: tuple[float, float] = (0.02, 0.06)
    depth_hand: tuple[float, float] = (0.5, 1.0)
    distance_reach: tuple[float, float] = (0.35, 0.70)
    height_reach: tuple[float, float] = (-0.35, 0.30)
    yaw_deg: float = 30.0
    max_tries: int = 300
    starts_per_goal: int = 6
    ik_restarts: int = 20
    check_step_rad: float = DEFAULT_STEP_RAD

    def __post_init__(self) -> None:
        if self.kind not in (*NARROW_KINDS, "all"):
            raise InputError(f"`kind`: unknown kind '{self.kind}' (one of {', '.join(NARROW_KINDS)}, all)")
        if isinstance(self.count, bool) or not isinstance(self.count, int) or self.count < 1:
            raise InputError(f"`count`: must be a whole number >= 1, got {self.count}")
        _range("clearance_m", self.clearance_m, 1e-3)
        _range("depth_hand", self.depth_hand, 0.0)
        _range("distance_reach", self.distance_reach, 0.05)
        _range("height_reach", self.height_reach, -1.0)
        if not 0 <= self.yaw_deg <= 80:
            raise InputError(f"`yaw_deg`: must be in [0, 80], got {self.yaw_deg}")
        if self.max_tries < 1 or self.starts_per_goal < 1:
            raise InputError("`max_tries` and `starts_per_goal`: must be >= 1")
        if not (self.ik_restarts >= 0 and 0 < self.check_step_rad <= DEFAULT_STEP_RAD + 1e-12):
            raise InputError("`ik_restarts` must be >= 0 and `check_step_rad` in (0, 0.5 deg]")

    @property
    def kinds(self) -> tuple[str, ...]:
        """The kinds to generate (all three for ``all``)."""
        return NARROW_KINDS if self.kind == "all" else (self.kind,)

    def to_dict(self) -> dict[str, Any]:
        """The options as a plain dict (for ``set.yaml``)."""
        return asdict(self)


@dataclass(frozen=True)
class HandModel:
    """What the generator knows of a robot's hand: the geometry fixed to the last joint.

    Attributes
    ----------
    axis_tool : ndarray, shape (3,)
        Unit approach axis in the tool frame: from the last joint's origin towards the tool frame (or
        towards the hand's centroid when the tool frame sits on the joint).
    tip_m : float
        How far the hand reaches past the tool frame along the axis (m, >= 0).
    length_m : float
        The hand's length: from the last joint's origin to its tip along the axis (m).
    radius_m : float
        Radius of the cylinder about the axis (through the tool frame) that holds the hand (m).
    center : ndarray, shape (3,)
        The first joint's origin in the base frame.
    reach_m : float
        Estimated reach of the tool frame from ``center`` (m).
    """

    axis_tool: NDArray[np.float64]
    tip_m: float
    length_m: float
    radius_m: float
    center: NDArray[np.float64]
    reach_m: float

    def to_dict(self) -> dict[str, Any]:
        """The hand as plain data."""
        return {
            "axis_tool": [round(float(v), 6) for v in self.axis_tool],
            "tip_m": round(self.tip_m, 4),
            "length_m": round(self.length_m, 4),
            "radius_m": round(self.radius_m, 4),
            "center": [round(float(v), 4) for v in self.center],
            "reach_m": round(self.reach_m, 4),
        }


@dataclass(frozen=True)
class Panel:
    """One box of an obstacle: ``size`` (3,) in m, centred at ``T_base_panel`` (4, 4)."""

    name: str
    size: tuple[float, float, float]
    T_base_panel: NDArray[np.float64]


@dataclass(frozen=True)
class NarrowObstacle:
    """An obstacle of boxes and the region its goal must reach.

    Attributes
    ----------
    kind : str
    T_base_O : ndarray, shape (4, 4)
        The obstacle frame (origin at the opening's centre, x away from the robot, z up).
    panels : tuple of Panel
    dims : dict
        The dimensions drawn (m): ``half_width``, ``half_height``, ``depth``, ``thickness`` and the
        kind's own (``wall_half_width``/``wall_half_height`` of a slot, ``table_front`` of a shelf).
    region_lo, region_hi : ndarray, shape (3,)
        The goal region as an axis-aligned box in the frame ``O``: inside the box, beyond the wall
        (within its outline), under the shelf board.
    """

    kind: str
    T_base_O: NDArray[np.float64]
    panels: tuple[Panel, ...]
    dims: dict[str, float]
    region_lo: NDArray[np.float64]
    region_hi: NDArray[np.float64]

    def in_region(self, p_base: NDArray[np.float64]) -> bool:
        """True when the point ``p_base`` (3,) lies in the goal region."""
        p = self.to_O(p_base)
        return bool(np.all(p > self.region_lo) and np.all(p < self.region_hi))

    def to_O(self, p_base: NDArray[np.float64]) -> NDArray[np.float64]:
        """A base-frame point (3,) in the obstacle frame."""
        T = self.T_base_O
        return T[:3, :3].T @ (np.asarray(p_base, float) - T[:3, 3])

    def obstacles(self) -> list[Obstacle]:
        """The panels as workcell obstacles (for ``Workcell.replace_obstacles``)."""
        from pickplace.workcell import Obstacle

        return [Obstacle(p.name, "box", p.size, p.T_base_panel) for p in self.panels]


@dataclass(frozen=True)
class NarrowProblem:
    """One generated problem: the obstacle, the start and goal (nq,) in the robot's joint order."""

    kind: str
    obstacle: NarrowObstacle
    start: NDArray[np.float64]
    goal: NDArray[np.float64]
    tries: int


# ---------------------------------------------------------------------------------------- the robot
def narrow_robot_urdf(robot_dir: str | Path) -> Path:
    """The URDF of one robot's folder (the first ``*.urdf`` that is not a ``*spherized*`` model)."""
    d = Path(robot_dir)
    if not d.is_dir():
        raise InputError(f"`robot_dir` {d}: not a folder")
    urdfs = sorted(p for p in d.glob("*.urdf") if "spherized" not in p.name)
    if not urdfs:
        raise InputError(f"`robot_dir` {d}: no URDF there (give one robot's folder, e.g. .../robots/ur5)")
    return urdfs[0]


def _geometry_points(go: Any) -> NDArray[np.float64]:
    """Points (N, 3) in the parent joint's frame that hold one collision geometry: a mesh's vertices,
    else the corners of its local bounding box.
    """
    g = go.geometry
    pts = None
    if hasattr(g, "vertices") and getattr(g, "num_vertices", 0):
        pts = np.asarray(g.vertices(), float).reshape(-1, 3)
    if pts is None:
        g.computeLocalAABB()
        lo, hi = np.asarray(g.aabb_local.min_, float), np.asarray(g.aabb_local.max_, float)
        pts = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    M = go.placement
    return pts @ np.asarray(M.rotation).T + np.asarray(M.translation)


def hand_model(robot: Robot) -> HandModel:
    """Measure the robot's hand: approach axis, tip and enclosing radius, and the reach (see
    :class:`HandModel`). Works for any serial arm whose last joint carries the hand.
    """
    from pickplace.ik import reach_bound

    last = robot.model.njoints - 1
    parts = [_geometry_points(g) for g in robot.collision_model.geometryObjects if g.parentJoint == last]
    tool = robot.model.frames[robot.tool_frame_id].placement  # in the last joint's frame
    p_tool = np.asarray(tool.translation, float)
    pts = np.concatenate(parts) if parts else p_tool[None]
    axis = p_tool if np.linalg.norm(p_tool) > 0.01 else pts.mean(axis=0)
    if np.linalg.norm(axis) < 1e-6:
        raise InputError(f"robot {robot.name}: cannot tell the hand's axis (no geometry past the last joint)")
    axis = axis / np.linalg.norm(axis)
    rel = pts - p_tool
    along = rel @ axis
    radius = float(np.linalg.norm(rel - np.outer(along, axis), axis=1).max())
    center, reach = reach_bound(robot, estimated=True)
    R_joint_tool = np.asarray(tool.rotation, float)
    tip = max(float(along.max()), 0.0)
    length = float(p_tool @ axis) + tip
    return HandModel(R_joint_tool.T @ axis, tip, length, radius, center, float(reach))


# ------------------------------------------------------------------------------------- the obstacles
def _frame(rng: np.random.Generator, hand: HandModel, o: NarrowOptions) -> NDArray[np.float64]:
    """A random obstacle frame: the opening at a random azimuth, distance and height, facing the axis."""
    phi = rng.uniform(-np.pi, np.pi)
    rho = rng.uniform(*o.distance_reach) * hand.reach_m
    h = rng.uniform(*o.height_reach) * hand.reach_m
    radial = np.array([np.cos(phi), np.sin(phi), 0.0])
    origin = hand.center + rho * radial + h * _UP
    yaw = phi + np.radians(rng.uniform(-o.yaw_deg, o.yaw_deg))
    x = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, np.cross(_UP, x), _UP, origin
    return T


def _slab(
    name: str, lo: tuple[float, float, float], hi: tuple[float, float, float], T_base_O: NDArray
) -> Panel:
    lo_, hi_ = np.asarray(lo, float), np.asarray(hi, float)
    T = np.eye(4)
    T[:3, 3] = (lo_ + hi_) / 2
    return Panel(name, tuple(float(v) for v in hi_ - lo_), T_base_O @ T)  # type: ignore[arg-type]


def make_narrow_obstacle(
    kind: str, hand: HandModel, rng: np.random.Generator, options: NarrowOptions | None = None
) -> NarrowObstacle:
    """Draw one obstacle of ``kind`` sized for ``hand`` (see the module docstring).

    Parameters
    ----------
    kind : str
        One of :data:`NARROW_KINDS`.
    hand : HandModel
    rng : numpy.random.Generator
    options : NarrowOptions, optional

    Returns
    -------
    NarrowObstacle
        The panels in the base frame and the goal region in the obstacle frame. ``dims["depth"]`` is
        how far the goal's tool frame goes past the opening; ``dims["offset_y"]``, ``dims["offset_z"]``
        where it sits across the opening.
    """
    o = options or NarrowOptions()
    if kind not in NARROW_KINDS:
        raise InputError(f"`kind`: unknown kind '{kind}' (one of {', '.join(NARROW_KINDS)})")
    T = _frame(rng, hand, o)
    r, R = hand.radius_m, hand.reach_m
    hw = r + rng.uniform(*o.clearance_m)
    hh = r + rng.uniform(*o.clearance_m)
    # the tool frame's depth past the opening (or the wall): the tip's drawn depth less the tip's offset
    s = max(rng.uniform(*o.depth_hand) * hand.length_m - hand.tip_m, 0.02)
    t = rng.uniform(0.01, 0.04)
    back = rng.uniform(0.02, 0.06)  # between the hand's tip and the back
    cy, cz = hw - r, hh - r
    dims: dict[str, float] = {"half_width": hw, "half_height": hh, "thickness": t, "depth": s}
    if kind == "box":
        D = s + hand.tip_m + back
        w, h = hw + t, hh + t
        panels = (
            _slab("box_back", (D, -w, -h), (D + t, w, h), T),
            _slab("box_bottom", (0, -w, -h), (D, w, -hh), T),
            _slab("box_top", (0, -w, hh), (D, w, h), T),
            _slab("box_left", (0, hw, -hh), (D, w, hh), T),
            _slab("box_right", (0, -w, -hh), (D, -hw, hh), T),
        )
        lo, hi = np.array([0.0, -hw, -hh]), np.array([D, hw, hh])
        dims |= {"inner_depth": D}
        oy, oz = rng.uniform(-0.5, 0.5) * cy, rng.uniform(-0.5, 0.5) * cz
    elif kind == "slot":
        t = rng.uniform(0.02, 0.06)
        Wy, Wz = rng.uniform(0.6, 0.9) * R, rng.uniform(0.5, 0.8) * R
        # a slot is long one way (drawn horizontal or vertical): the wrist behind the hand passes along it
        long = rng.uniform(0.5, 1.5) * r
        if rng.uniform() < 0.5:
            hw += long
        else:
            hh += long
        s = t + s
        panels = (
            _slab("wall_left", (0, hw, -Wz), (t, Wy, Wz), T),
            _slab("wall_right", (0, -Wy, -Wz), (t, -hw, Wz), T),
            _slab("wall_top", (0, -hw, hh), (t, hw, Wz), T),
            _slab("wall_bottom", (0, -hw, -Wz), (t, hw, -hh), T),
        )
        lo, hi = np.array([t, -Wy, -Wz]), np.array([np.inf, Wy, Wz])
        dims |= {"thickness": t, "depth": s, "wall_half_width": Wy, "wall_half_height": Wz}
        oy, oz = rng.uniform(-0.5, 0.5) * cy, rng.uniform(-0.5, 0.5) * cz
    else:  # shelf
        D = s + hand.tip_m + back
        Wy = max(rng.uniform(0.25, 0.45) * R, hw + 0.05)
        front = rng.uniform(0.05, 0.25)  # the table reaches this far towards the robot
        tt = rng.uniform(0.02, 0.05)
        panels = (
            _slab("shelf_board", (0, -Wy, hh), (D + t, Wy, hh + t), T),
            _slab("shelf_back", (D, -Wy, -hh), (D + t, Wy, hh), T),
            _slab("shelf_table", (-front, -Wy - front, -hh - tt), (D + t, Wy + front, -hh), T),
        )
        lo, hi = np.array([0.0, -Wy, -hh]), np.array([D, Wy, hh])
        dims |= {"inner_depth": D, "shelf_half_width": Wy, "table_front": front, "table_thickness": tt}
        oy, oz = rng.uniform(-0.6, 0.6) * (Wy - hw), rng.uniform(-0.5, 0.5) * cz
    dims |= {"offset_y": oy, "offset_z": oz}
    return NarrowObstacle(kind, T, panels, {k: float(v) for k, v in dims.items()}, lo, hi)


# ------------------------------------------------------------------------------------ configurations
def _align(u: NDArray, v: NDArray) -> NDArray[np.float64]:
    """The smallest rotation (3, 3) taking unit vector ``u`` to unit vector ``v``."""
    from pickplace.geometry import rotvec_to_R

    c = float(np.clip(u @ v, -1.0, 1.0))
    axis = np.cross(u, v)
    n = float(np.linalg.norm(axis))
    if n < 1e-9:
        if c > 0:
            return np.eye(3)
        perp = np.cross(u, [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0])
        return rotvec_to_R(np.pi * perp / np.linalg.norm(perp))
    return rotvec_to_R(axis / n * math.atan2(n, c))


def _goal_pose(obs: NarrowObstacle, hand: HandModel, roll: float) -> NDArray[np.float64]:
    """The tool pose (4, 4) of the goal: the hand's axis along the obstacle's x, rolled by ``roll``."""
    from pickplace.geometry import rotvec_to_R

    T_O = obs.T_base_O
    a = T_O[:3, 0]
    R = rotvec_to_R(a * roll) @ _align(hand.axis_tool, a)
    d = obs.dims
    p = T_O[:3, :3] @ np.array([d["depth"], d["offset_y"], d["offset_z"]]) + T_O[:3, 3]
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def _random_R(rng: np.random.Generator) -> NDArray[np.float64]:
    from pickplace.geometry import quat_xyzw_to_R

    return quat_xyzw_to_R(rng.normal(size=4))


def _hull(obs: NarrowObstacle, margin: float) -> tuple[NDArray, NDArray]:
    """Bounding box (lo, hi) in the frame O of every panel, grown by ``margin``."""
    corners = []
    for p in obs.panels:
        h = np.asarray(p.size) / 2
        c = obs.to_O(p.T_base_panel[:3, 3])
        R = obs.T_base_O[:3, :3].T @ p.T_base_panel[:3, :3]
        ext = np.abs(R) @ h
        corners += [c - ext, c + ext]
    pts = np.array(corners)
    return pts.min(axis=0) - margin, pts.max(axis=0) + margin


def _outside(obs: NarrowObstacle, pts_base: list[NDArray], margin: float = 0.05) -> bool:
    """True when every point is clear of the obstacle: outside its grown hull (slot: on the robot's
    side of the wall).
    """
    if obs.kind == "slot":
        return all(obs.to_O(p)[0] < -margin for p in pts_base)
    lo, hi = _hull(obs, margin)
    return not any(np.all(obs.to_O(p) > lo) and np.all(obs.to_O(p) < hi) for p in pts_base)


def _tip(robot: Robot, hand: HandModel, q: NDArray) -> tuple[NDArray, NDArray]:
    """The tool frame's position and the hand's tip (3,) at ``q``."""
    T = robot.fk_tool(q)
    return T[:3, 3], T[:3, 3] + hand.tip_m * (T[:3, :3] @ hand.axis_tool)


def _bisection_order(n: int) -> list[int]:
    """Indices 1..n-1 in the order that halves the gaps (midpoint first): a collision is found early."""
    order, seen, k = [], set(), 1
    while len(order) < n - 1:
        for j in range(1, 2 * k, 2):
            i = round(j * n / (2 * k))
            if 0 < i < n and i not in seen:
                seen.add(i)
                order.append(i)
        k *= 2
        if k > 2 * n:
            order += [i for i in range(1, n) if i not in seen]
            break
    return order


def edge_collides(robot: Robot, q0: NDArray, q1: NDArray, step_rad: float = DEFAULT_STEP_RAD) -> bool:
    """True when a state of the straight joint-space edge ``q0 -> q1`` collides (exact check at steps of
    at most ``step_rad`` per joint; the endpoints are not checked).
    """
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    n = max(1, math.ceil(float(np.abs(q1 - q0).max()) / step_rad))
    return any(robot.in_collision(q0 + (q1 - q0) * (i / n)) for i in _bisection_order(n))


def _ik(robot: Robot, T: NDArray, seed: NDArray | None, rng: np.random.Generator, o: NarrowOptions):
    from pickplace.ik import IKOptions, solve_ik

    res = solve_ik(
        robot,
        T,
        seed,
        IKOptions(restarts=o.ik_restarts, time_limit_s=2.0, wall_factor=5.0, diagnose_limits=False),
        rng,
    )
    return res.q if res.success else None


def generate_narrow_problem(
    robot: Robot,
    workcell: Workcell,
    kind: str,
    hand: HandModel,
    rng: np.random.Generator,
    options: NarrowOptions | None = None,
) -> NarrowProblem | None:
    """Draw obstacles until one gives a valid, hard problem (None after ``max_tries`` placements).

    Parameters
    ----------
    robot : pickplace.robot.Robot
        The robot of ``workcell``; its world obstacles are replaced by each try's panels.
    workcell : pickplace.workcell.Workcell
        A workcell of ``robot`` alone (:func:`pickplace.workcell.make_workcell`).
    kind : str
    hand : HandModel
    rng : numpy.random.Generator
    options : NarrowOptions, optional

    Returns
    -------
    NarrowProblem or None
        Start and goal collision-free (exact check), inside the joint limits, the goal's tool frame
        in the obstacle's goal region, the start's tool and hand tip outside the obstacle, and the
        straight edge between them in collision.
    """
    o = options or NarrowOptions()
    for tries in range(1, o.max_tries + 1):
        obs = make_narrow_obstacle(kind, hand, rng, o)
        workcell.replace_obstacles(obs.obstacles())
        T_goal = _goal_pose(obs, hand, rng.uniform(-np.pi, np.pi))
        if np.linalg.norm(T_goal[:3, 3] - hand.center) > 0.95 * hand.reach_m:
            continue
        goal = _ik(robot, T_goal, None, rng, o)
        if goal is None or not obs.in_region(robot.fk_tool(goal)[:3, 3]):
            continue
        for _ in range(o.starts_per_goal):
            u = rng.normal(size=3)
            u /= np.linalg.norm(u)
            u[2] = np.clip(u[2], -0.6, 0.8)
            p = hand.center + rng.uniform(0.35, 0.8) * hand.reach_m * u
            T_start = np.eye(4)
            T_start[:3, :3], T_start[:3, 3] = _random_R(rng), p
            start = _ik(robot, T_start, goal, rng, o)
            if start is None or not _outside(obs, list(_tip(robot, hand, start))):
                continue
            if robot.in_collision(start) or robot.in_collision(goal):
                continue  # solve_ik checked them; the exact check is the final word
            if edge_collides(robot, start, goal, o.check_step_rad):
                return NarrowProblem(kind, obs, start, goal, tries)
    return None


# ------------------------------------------------------------------------------------------- files
def _pose_dict(T: NDArray) -> dict[str, list[float]]:
    from pickplace.geometry import R_to_quat_xyzw, as_transform

    T = as_transform(T, "panel pose")
    # full precision: the files hold the geometry that was checked
    return {
        "position": [float(v) for v in T[:3, 3]],
        "orientation": [float(v) for v in R_to_quat_xyzw(T[:3, :3])],
    }


def narrow_scene(problem: NarrowProblem, robot: Robot) -> dict[str, Any]:
    """The MoveIt planning scene (a plain dict for YAML) of a problem: the panels as box objects and
    the start as the robot state.
    """
    objects = [
        {
            "id": p.name,
            "primitives": [{"type": "box", "dimensions": [float(v) for v in p.size]}],
            "primitive_poses": [_pose_dict(p.T_base_panel)],
        }
        for p in problem.obstacle.panels
    ]
    return {
        "fixed_frame_transforms": [
            {"transform": {"rotation": [0, 0, 0, 1], "translation": [0, 0, 0]}, "child_frame_id": "world"}
        ],
        "robot_model_name": robot.model.name,
        "robot_state": {"joint_state": _joint_state(problem.start, robot)},
        "name": f"narrow_{problem.kind}",
        "world": {"collision_objects": objects},
    }


def _joint_state(q: NDArray, robot: Robot) -> dict[str, list]:
    return {"name": list(robot.joint_names), "position": [float(v) for v in q]}


def _group_name(robot: Robot) -> str:
    """The SRDF group of the planning joints (the name a MoveIt request carries)."""
    import xml.etree.ElementTree as ET

    names: list[str] = []
    if robot.source.srdf is not None:
        try:
            names = [g.get("name", "") for g in ET.parse(robot.source.srdf).getroot().iter("group")]
        except (ET.ParseError, OSError):
            names = []
    for n in (robot.source.group, "manipulator", "arm", "panda_arm", *names):
        if n and n in names:
            return n
    return "manipulator"


def narrow_request(
    problem: NarrowProblem, robot: Robot, hand: HandModel, time_s: float = 2.0
) -> dict[str, Any]:
    """The MoveIt motion-plan request (a plain dict for YAML): start state and joint goal (the
    workspace: the cube about the first joint that holds the reach).
    """
    c, R = hand.center, hand.reach_m + 0.1
    return {
        "goal_constraints": [
            {
                "joint_constraints": [
                    {
                        "joint_name": n,
                        "position": float(v),
                        "tolerance_above": 0.001,
                        "tolerance_below": 0.001,
                        "weight": 1.0,
                    }
                    for n, v in zip(robot.joint_names, problem.goal, strict=True)
                ]
            }
        ],
        "group_name": _group_name(robot),
        "max_acceleration_scaling_factor": 1.0,
        "allowed_planning_time": float(time_s),
        "start_state": {"joint_state": _joint_state(problem.start, robot)},
        "num_planning_attempts": 1,
        "planner_id": "RRTConnect",
        "max_velocity_scaling_factor": 1.0,
        "workspace_parameters": {
            "header": {"frame_id": ""},
            "min_corner": [round(float(v), 3) for v in c - R],
            "max_corner": [round(float(v), 3) for v in c + R],
        },
    }


def generate_narrow_set(
    urdf: str | Path, kind: str, options: NarrowOptions | None = None
) -> tuple[list[NarrowProblem], Robot, HandModel, float]:
    """Generate ``options.count`` problems of one kind for the robot of ``urdf``.

    Returns
    -------
    (problems, robot, hand, seconds)
        The problems in order (problem ``i`` drawn from the seed ``(seed, kind, i)``), the robot they
        were made for (its world holds the last try's panels), its hand and the wall time.

    Raises
    ------
    CheckFailed
        When a problem cannot be made in ``max_tries`` placements (the robot's hand does not fit the
        drawn openings, or its reach is too short for the placements): says which and why.
    """
    from pickplace.robot import Robot, resolve_robot
    from pickplace.workcell import make_workcell

    o = options or NarrowOptions()
    if kind not in NARROW_KINDS:
        raise InputError(f"`kind`: unknown kind '{kind}' (one of {', '.join(NARROW_KINDS)})")
    t0 = time.perf_counter()
    robot = Robot(resolve_robot(str(urdf)))
    wc = make_workcell(robot, [], name=Path(urdf).stem)
    hand = hand_model(robot)
    out = []
    for i in range(o.count):
        rng = np.random.default_rng([o.seed, _KIND_ID[kind], i])
        p = generate_narrow_problem(robot, wc, kind, hand, rng, o)
        if p is None:
            raise CheckFailed(
                f"{urdf}: no valid {kind} problem {i + 1} in {o.max_tries} placements (hand radius "
                f"{hand.radius_m:.3f} m, reach {hand.reach_m:.2f} m); widen `clearance_m` or `distance_reach`"
            )
        out.append(p)
    return out, robot, hand, time.perf_counter() - t0


def write_narrow_set(
    folder: str | Path,
    problems: list[NarrowProblem],
    robot: Robot,
    hand: HandModel,
    options: NarrowOptions,
    extra: dict[str, Any] | None = None,
) -> Path:
    """Write ``sceneNNNN.yaml`` + ``requestNNNN.yaml`` (from 0001) and ``set.yaml`` into ``folder``
    (created; not atomic by itself: the stage builds the folder in a temporary sibling).
    """
    from pickplace.geometry import R_to_quat_xyzw
    from pickplace.io import atomic_write_yaml

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rows = []
    for i, p in enumerate(problems, start=1):
        atomic_write_yaml(folder / f"scene{i:04d}.yaml", narrow_scene(p, robot))
        atomic_write_yaml(folder / f"request{i:04d}.yaml", narrow_request(p, robot, hand))
        T = p.obstacle.T_base_O
        rows.append(
            {
                "problem": f"{i:04d}",
                "tries": p.tries,
                "frame": {
                    "position": [round(float(v), 6) for v in T[:3, 3]],
                    "orientation": [round(float(v), 9) for v in R_to_quat_xyzw(T[:3, :3])],
                },
                "dims": {k: round(v, 5) for k, v in p.obstacle.dims.items()},
            }
        )
    kinds = sorted({p.kind for p in problems})
    record = {
        "kind": kinds[0] if len(kinds) == 1 else kinds,
        "robot": {"name": robot.name, "urdf": str(robot.source.urdf), "joints": list(robot.joint_names)},
        "hand": hand.to_dict(),
        "options": options.to_dict() | {"kind": kinds[0] if len(kinds) == 1 else options.kind},
        "frame_note": "obstacle frame O: origin at the opening's centre, x away from the robot, z up",
        "problems": rows,
        **(extra or {}),
    }
    atomic_write_yaml(folder / "set.yaml", record)
    return folder
