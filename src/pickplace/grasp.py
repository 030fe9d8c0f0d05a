"""Grasp and place candidates for boxes and cylinders, checked by IK and collision, ranked.

Tool (TCP) frame convention: **z along the approach direction** (into the object: down for a top
grasp), **x across the fingers' opening direction**, y = z × x. A grasp is the pose of the tool in the
object frame, ``T_obj_tool`` (object frame: centre, z up out of the top face).

- Box, top: the fingers close across a horizontal side that fits ``gripper['max_opening_m']``
  (the narrower first), each with its ±180° alternative about the approach axis.
- Box, side (when the object allows it): approach horizontally through a side face, fingers closing
  across the other horizontal side (never across the vertical one, whose bottom rests on the support).
- Cylinder, top: ``n_yaw`` yaws about the axis; side: ``n_side`` approach azimuths around the axis,
  each with the tool's y up and down.

The TCP goes ``gripper['finger_depth_m']`` past the face it enters (not past the centre).

:func:`select_grasps` turns candidates into :class:`GraspPlan` s: pre-grasp (backed off by ``approach_m``
along the tool's -z), grasp, lift (``lift_m`` straight up in the world). The pre-grasp IK is seeded
from the current configuration; the approach and the lift are walked as straight Cartesian lines in
small steps, each IK seeded from the previous step, so the whole approach is one IK branch and no joint
jumps; every waypoint is checked for collision: the target object is not an obstacle on the approach,
and it is attached to the tool on the lift (except within ``contact_m`` of its resting pose, where it
touches its support). :func:`select_places` does the same for a place target (pre-place above the
place, place, retreat along the tool's -z without the object), over the object's symmetric
alternatives (a box's yaw ± 180°, a cylinder's free yaw).
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import coal
import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError
from pickplace.geometry import make_T
from pickplace.ik import IKOptions, solve_ik, solve_ik_local
from pickplace.workcell import ObjectSpec, Obstacle, PlaceSpec, temporary_obstacles

if TYPE_CHECKING:
    from pickplace.robot import Robot
    from pickplace.workcell import Workcell

__all__ = [
    "Grasp",
    "GraspPlan",
    "PlacePlan",
    "GraspOptions",
    "grasp_candidates",
    "place_alternatives",
    "select_grasps",
    "select_grasps_report",
    "select_places",
    "select_places_report",
    "cartesian_path",
    "object_geometry",
    "attached_object",
    "gripper_collisions",
    "ATTACHED_OBJECT_NAME",
]

ATTACHED_OBJECT_NAME = "grasped_object"
_DEFAULT_GRIPPER = {"max_opening_m": 0.08, "finger_depth_m": 0.02}


@dataclass(frozen=True)
class Grasp:
    """A grasp of an object: the tool pose in the object frame and the approach/lift distances.

    Attributes
    ----------
    name : str
        E.g. ``top_x_yaw0`` (fingers across the object's x, no extra yaw).
    kind : str
        ``"top"`` or ``"side"``.
    T_obj_tool : ndarray, shape (4, 4)
        Tool (TCP) pose in the object frame.
    approach_m, lift_m : float
        Pre-grasp back-off along the tool's -z and lift height after closing.
    width_m : float
        Object width between the fingers.
    """

    name: str
    kind: str
    T_obj_tool: NDArray[np.float64]
    approach_m: float = 0.10
    lift_m: float = 0.10
    width_m: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """The grasp as plain data (``T_obj_tool`` (4, 4) as nested lists)."""
        return {
            "name": self.name,
            "kind": self.kind,
            "T_obj_tool": self.T_obj_tool.tolist(),
            "approach_m": self.approach_m,
            "lift_m": self.lift_m,
            "width_m": self.width_m,
        }


@dataclass(frozen=True)
class GraspPlan:
    """A checked grasp: poses and configurations of pre-grasp, grasp and lift.

    ``approach_path`` and ``lift_path`` are the checked Cartesian waypoints (joint vectors, (K, nq)),
    from ``q_pregrasp`` to ``q_grasp`` and from ``q_grasp`` to ``q_lift``. ``cost`` is the joint
    distance (L2, rad) from the current configuration to the pre-grasp plus the joint path lengths of
    the approach and the lift.
    """

    grasp: Grasp
    T_base_pregrasp: NDArray[np.float64]
    T_base_grasp: NDArray[np.float64]
    T_base_lift: NDArray[np.float64]
    q_pregrasp: NDArray[np.float64]
    q_grasp: NDArray[np.float64]
    q_lift: NDArray[np.float64]
    cost: float
    notes: str = ""
    approach_path: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 0)), repr=False)
    lift_path: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 0)), repr=False)

    def to_dict(self) -> dict[str, Any]:
        """The grasp plan as plain data (poses (4, 4) and joint vectors (nq,) as lists)."""
        return {
            "grasp": self.grasp.to_dict(),
            "T_base_pregrasp": self.T_base_pregrasp.tolist(),
            "T_base_grasp": self.T_base_grasp.tolist(),
            "T_base_lift": self.T_base_lift.tolist(),
            "q_pregrasp": self.q_pregrasp.tolist(),
            "q_grasp": self.q_grasp.tolist(),
            "q_lift": self.q_lift.tolist(),
            "cost": self.cost,
            "notes": self.notes,
        }


@dataclass(frozen=True)
class PlacePlan:
    """A checked placement: pre-place (above, object in hand), place, retreat (object released).

    ``T_base_obj`` is the object's pose when placed (the symmetric alternative chosen); ``descent_path``
    runs ``q_preplace -> q_place``, ``retreat_path`` ``q_place -> q_retreat``.
    """

    grasp: Grasp
    T_base_obj: NDArray[np.float64]
    T_base_preplace: NDArray[np.float64]
    T_base_place: NDArray[np.float64]
    T_base_retreat: NDArray[np.float64]
    q_preplace: NDArray[np.float64]
    q_place: NDArray[np.float64]
    q_retreat: NDArray[np.float64]
    cost: float
    notes: str = ""
    descent_path: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 0)), repr=False)
    retreat_path: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 0)), repr=False)

    def to_dict(self) -> dict[str, Any]:
        """The place plan as plain data (poses (4, 4) and joint vectors (nq,) as lists)."""
        return {
            "grasp": self.grasp.to_dict(),
            "T_base_obj": self.T_base_obj.tolist(),
            "T_base_preplace": self.T_base_preplace.tolist(),
            "T_base_place": self.T_base_place.tolist(),
            "T_base_retreat": self.T_base_retreat.tolist(),
            "q_preplace": self.q_preplace.tolist(),
            "q_place": self.q_place.tolist(),
            "q_retreat": self.q_retreat.tolist(),
            "cost": self.cost,
            "notes": self.notes,
        }


@dataclass(frozen=True)
class GraspOptions:
    """Settings of grasp/place selection.

    Attributes
    ----------
    n_yaw : int
        Top-grasp yaws of a cylinder (and place yaws of a cylinder).
    n_side : int
        Side-grasp approach azimuths of a cylinder.
    step_m : float
        Cartesian step between checked waypoints of the approach, lift, descent and retreat.
    max_joint_step_rad : float
        Largest joint change allowed between two waypoints (a larger one is a branch switch).
    contact_m : float
        Within this distance of the resting pose the held object is not checked against the world
        (it touches its support there).
    ik : IKOptions
        For the pre-grasp / pre-place IK (collision filter forced on); by default a candidate is
        dropped after 16 colliding IK solutions without a free one or 15 ms of CPU time (a reachable
        pre-grasp takes well under 1 ms; there are other candidates).
    max_plans : int
        Stop after this many plans pass (candidates are tried nearest pre-grasp first; 0: try all).
    clearance_m : float
        Wanted gap between each open finger and the object (see :func:`grasp_candidates`).
    """

    n_yaw: int = 8
    n_side: int = 8
    step_m: float = 0.02
    max_joint_step_rad: float = 0.2
    contact_m: float = 0.01
    ik: IKOptions = field(default_factory=lambda: IKOptions(max_colliding=16, time_limit_s=0.015))
    max_plans: int = 8
    clearance_m: float = 0.005


# ------------------------------------------------------------------------------------ candidates
def _frame(z: NDArray, x: NDArray) -> NDArray:
    """Rotation with columns x, y = z × x, z (z, x orthonormal)."""
    z = z / np.linalg.norm(z)
    x = x - (x @ z) * z
    x = x / np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _rz(a: float) -> NDArray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _gripper(gripper: dict | None, clearance_m: float) -> tuple[float, float]:
    """Usable opening (max opening less the clearance on both sides) and finger depth."""
    g = {**_DEFAULT_GRIPPER, **(gripper or {})}
    opening, depth = float(g["max_opening_m"]), float(g["finger_depth_m"])
    if opening <= 0 or depth < 0:
        raise InputError(f"gripper: max_opening_m must be positive and finger_depth_m >= 0, got {g}")
    return opening - 2 * clearance_m, depth


def grasp_candidates(
    obj: ObjectSpec,
    gripper: dict | None = None,
    approach_m: float = 0.10,
    lift_m: float = 0.10,
    n_yaw: int = 8,
    n_side: int = 8,
    clearance_m: float = 0.005,
) -> list[Grasp]:
    """Grasp candidates of a box or cylinder from its size (see the module docstring).

    Parameters
    ----------
    obj : ObjectSpec
        Shape ``box`` (size x, y, z) or ``cylinder`` (radius, height); ``grasp_top`` / ``grasp_side``
        say which kinds are allowed.
    gripper : dict
        ``max_opening_m`` and ``finger_depth_m`` (the workcell's ``robot.gripper``).
    clearance_m : float
        Free space wanted between each open finger and the object (pose errors): a side fits when
        ``width + 2 * clearance_m <= max_opening_m``.

    Returns
    -------
    list of Grasp
        Top grasps first, narrower widths first. Empty when nothing fits between the fingers.
    """
    opening, depth = _gripper(gripper, clearance_m)
    out: list[Grasp] = []
    down = np.array([0.0, 0.0, -1.0])
    if obj.shape == "box":
        sx, sy, sz = (float(s) for s in obj.size)
        half = {"x": sx / 2, "y": sy / 2}
        axes = {"x": np.array([1.0, 0.0, 0.0]), "y": np.array([0.0, 1.0, 0.0])}
        if obj.grasp_top:
            z_tcp = max(sz / 2 - depth, -sz / 2 + 1e-3)
            for a in sorted(("x", "y"), key=lambda k: half[k]):
                if 2 * half[a] > opening + 1e-12:
                    continue
                for yaw_deg in (0, 180):
                    R = _frame(down, axes[a]) @ _rz(np.radians(yaw_deg))
                    out.append(
                        Grasp(
                            f"top_{a}_yaw{yaw_deg}",
                            "top",
                            make_T(R, [0.0, 0.0, z_tcp]),
                            approach_m,
                            lift_m,
                            2 * half[a],
                        )
                    )
        if obj.grasp_side:
            for d_axis, across in (("x", "y"), ("y", "x")):
                if 2 * half[across] > opening + 1e-12:
                    continue
                for sgn in (1.0, -1.0):
                    z = sgn * axes[d_axis]  # approach direction, into the object
                    off = max(half[d_axis] - depth, 0.0)
                    p = -z * off
                    for flip in (0, 180):
                        R = _frame(z, axes[across]) @ _rz(np.radians(flip))
                        name = f"side_{'+' if sgn > 0 else '-'}{d_axis}_flip{flip}"
                        out.append(Grasp(name, "side", make_T(R, p), approach_m, lift_m, 2 * half[across]))
    elif obj.shape == "cylinder":
        r, h = float(obj.size[0]), float(obj.size[1])
        if 2 * r > opening + 1e-12:
            return []
        if obj.grasp_top:
            z_tcp = max(h / 2 - depth, -h / 2 + 1e-3)
            for k in range(n_yaw):
                yaw = 2 * np.pi * k / n_yaw
                R = _rz(yaw) @ _frame(down, np.array([1.0, 0.0, 0.0]))
                out.append(
                    Grasp(
                        f"top_yaw{round(np.degrees(yaw))}",
                        "top",
                        make_T(R, [0.0, 0.0, z_tcp]),
                        approach_m,
                        lift_m,
                        2 * r,
                    )
                )
        if obj.grasp_side:
            off = max(r - depth, 0.0)
            for k in range(n_side):
                az = 2 * np.pi * k / n_side
                z = -np.array([np.cos(az), np.sin(az), 0.0])  # from outside at azimuth az, inwards
                x = np.array([-np.sin(az), np.cos(az), 0.0])  # tangent: fingers close across the axis
                for flip in (0, 180):
                    R = _frame(z, x) @ _rz(np.radians(flip))
                    out.append(
                        Grasp(
                            f"side_az{round(np.degrees(az))}_flip{flip}",
                            "side",
                            make_T(R, -z * off),
                            approach_m,
                            lift_m,
                            2 * r,
                        )
                    )
    else:
        raise InputError(f"object '{obj.name}': no grasps for shape '{obj.shape}' (box, cylinder)")
    return out


def place_alternatives(obj: ObjectSpec, T_base_place: ArrayLike, n_yaw: int = 8) -> list[NDArray[np.float64]]:
    """The object poses equivalent to a place target by the object's symmetry.

    A box: the place pose and its yaw + 180° (and ± 90° when its footprint is square); a cylinder:
    ``n_yaw`` yaws about its axis.
    """
    T = np.asarray(T_base_place, dtype=float)
    if obj.shape == "cylinder":
        yaws = [2 * np.pi * k / n_yaw for k in range(n_yaw)]
    else:
        yaws = [0.0, np.pi]
        if abs(float(obj.size[0]) - float(obj.size[1])) < 1e-9:
            yaws += [np.pi / 2, -np.pi / 2]
    return [T @ make_T(_rz(y)) for y in yaws]


def object_geometry(obj: ObjectSpec):
    """The coal collision geometry of an object (box, or cylinder along its z)."""
    if obj.shape == "box":
        return coal.Box(*(float(s) for s in obj.size))
    if obj.shape == "cylinder":
        return coal.Cylinder(float(obj.size[0]), float(obj.size[1]))
    raise InputError(f"object '{obj.name}': unknown shape '{obj.shape}'")


# ---------------------------------------------------------------------------- collision world


@contextlib.contextmanager
def attached_object(
    robot: Robot, obj: ObjectSpec, T_obj_tool: ArrayLike, name: str = ATTACHED_OBJECT_NAME
) -> Iterator[None]:
    """Attach the object's geometry to the tool for the ``with`` block (removed after, even on error)."""
    T_tool_obj = np.linalg.inv(np.asarray(T_obj_tool, dtype=float))
    robot.add_geometry(name, object_geometry(obj), T_tool_obj, parent="tool")
    try:
        yield
    finally:
        robot.remove_geometry(name)


class _HeldObject:
    """The object attached to the tool once, re-posed per grasp without rebuilding the pair list.

    ``robot.add_geometry`` / ``remove_geometry`` rebuild every collision pair (~2 ms in the default
    cell); a grasp changes only the object's placement on the tool, set in place here the way
    ``Robot.add_geometry(parent="tool")`` composes it (tool frame placement times ``T_tool_obj``).
    When the object must not count (approach, contact with its support) it is parked 1 km away.
    """

    _PARK = make_T(t=[0.0, 0.0, 1000.0])

    def __init__(
        self, robot: Robot, obj: ObjectSpec, name: str = f"{ATTACHED_OBJECT_NAME}_selection"
    ) -> None:
        # its own name: a caller may hold an object attached under ATTACHED_OBJECT_NAME meanwhile
        self.robot, self.obj, self.name = robot, obj, name
        self.gid: int | None = None

    def __enter__(self) -> _HeldObject:
        self.robot.add_geometry(self.name, object_geometry(self.obj), self._PARK, parent="tool")
        self.gid = self.robot.collision_model.getGeometryId(self.name)
        return self

    def _place(self, T_tool_obj: NDArray) -> None:
        r = self.robot
        tf = r.model.frames[r.tool_frame_id]
        r.collision_model.geometryObjects[self.gid].placement = tf.placement * pin.SE3(
            T_tool_obj[:3, :3].copy(), T_tool_obj[:3, 3].copy()
        )

    def set(self, T_obj_tool: ArrayLike) -> None:
        """Hold the object with this grasp."""
        self._place(np.linalg.inv(np.asarray(T_obj_tool, dtype=float)))

    def park(self) -> None:
        """Out of the way: collision checks see the robot (and the world) alone."""
        self._place(self._PARK)

    def __exit__(self, *exc) -> None:
        if self.gid is not None:
            self.robot.remove_geometry(self.name)
            self.gid = None


def gripper_collisions(
    robot: Robot, T_base_tool: ArrayLike, skip: tuple[str, ...] = ()
) -> list[tuple[str, str]]:
    """Pairs (tool geometry, world obstacle) that collide with the tool alone placed at ``T_base_tool``.

    The geometries attached to the tool (gripper body and fingers, from the workcell's
    ``robot.tool.collision``) are placed at the pose and tested against the world obstacles with coal
    directly: no arm, no IK. A grasp whose gripper already hits the table there needs no IK to be
    rejected (this saves the IK's whole search for a collision-free branch that cannot exist).
    """
    r = robot
    T = np.asarray(T_base_tool, dtype=float)
    cm = r.collision_model
    M_tool = pin.SE3(T[:3, :3].copy(), T[:3, 3].copy())
    M_joint_tool_inv = r.model.frames[r.tool_frame_id].placement.inverse()
    world_names = set(r.world_geometry_names())
    tool_names = set(r.attached_geometry_names()) - set(skip)
    world = [g for g in cm.geometryObjects if g.parentJoint == 0 and g.name in world_names]
    tool = [g for g in cm.geometryObjects if g.name in tool_names and g.parentJoint == r.tool_joint]
    req = coal.CollisionRequest()
    with contextlib.suppress(AttributeError):
        req.gjk_initial_guess = coal.GJKInitialGuess.DefaultGuess
    out = []
    for tg in tool:
        Mg = M_tool * M_joint_tool_inv * tg.placement
        tf_t = coal.Transform3s(Mg.rotation, Mg.translation)
        for wg in world:
            res = coal.CollisionResult()
            tf_w = coal.Transform3s(wg.placement.rotation, wg.placement.translation)
            if coal.collide(tg.geometry, tf_t, wg.geometry, tf_w, req, res) > 0:
                out.append((tg.name, wg.name))
    return out


# ----------------------------------------------------------------------------- Cartesian lines
def _interp(T0: NDArray, T1: NDArray, s: float) -> NDArray:
    M0 = pin.SE3(T0[:3, :3].copy(), T0[:3, 3].copy())
    M1 = pin.SE3(T1[:3, :3].copy(), T1[:3, 3].copy())
    # translation linear, rotation geodesic (both about the same s)
    R = M0.rotation @ pin.exp3(s * pin.log3(M0.rotation.T @ M1.rotation))
    return make_T(R, (1 - s) * T0[:3, 3] + s * T1[:3, 3])


def cartesian_path(
    robot: Robot,
    T_start: ArrayLike,
    T_end: ArrayLike,
    q_start: ArrayLike,
    step_m: float = 0.01,
    max_joint_step_rad: float = 0.2,
    check: Callable[[NDArray, float], bool] | None = None,
    options: IKOptions | None = None,
) -> tuple[NDArray[np.float64] | None, str]:
    """Follow a straight tool line from ``T_start`` (reached at ``q_start``) to ``T_end``.

    Each waypoint (every ``step_m`` of translation, at least 2 steps; rotation interpolated on the
    geodesic) is solved by IK seeded from the previous one with no random restart, so the path stays on
    one branch; a joint change above ``max_joint_step_rad`` between waypoints fails it.

    Parameters
    ----------
    check : callable ``(q, s) -> bool``, optional
        Validity of a waypoint at path fraction ``s`` in [0, 1] (e.g. collision-free); ``q_start``
        is checked too.

    Returns
    -------
    (ndarray (K, nq) or None, str)
        The waypoints (first ``q_start``, last the solution at ``T_end``), or None and why.
    """
    T0, T1 = np.asarray(T_start, float), np.asarray(T_end, float)
    q = robot.check_q(q_start).copy()
    o = options or IKOptions()
    dist = float(np.linalg.norm(T1[:3, 3] - T0[:3, 3]))
    n = max(2, int(np.ceil(dist / step_m)))
    if check is not None and not check(q, 0.0):
        return None, "the start of the line is invalid (collision)"
    path = [q]
    for k in range(1, n + 1):
        s = k / n
        q_new, pe, re = solve_ik_local(robot, _interp(T0, T1, s), q, o)
        if q_new is None:
            return None, (
                f"IK from the previous waypoint fails at {100 * s:.0f} % of the line (left "
                f"{pe * 1000:.2f} mm, {re:.3f} deg: a joint limit or singularity)"
            )
        jump = np.abs(q_new - q)
        if jump.max() > max_joint_step_rad:
            j = int(np.argmax(jump))
            hint = " (a joint limit is in the way)" if abs(jump[j] - 2 * np.pi) < 0.3 else ""
            return None, (
                f"{robot.joint_names[j]} jumps {jump[j]:.2f} rad at {100 * s:.0f} % of the line{hint}"
            )
        q = q_new
        if check is not None and not check(q, s):
            return None, f"collision at {100 * s:.0f} % of the line"
        path.append(q)
    return np.array(path), "ok"


def _path_len(p: NDArray) -> float:
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def _up(workcell: Workcell) -> NDArray:
    """World up (+z) expressed in the robot base frame."""
    return np.asarray(workcell.T_world_base, float)[:3, :3].T @ np.array([0.0, 0.0, 1.0])


def _translate(T: NDArray, d: NDArray) -> NDArray:
    out = T.copy()
    out[:3, 3] += d
    return out


def _all_free(robot: Robot, qs: NDArray) -> bool:
    return not any(robot.in_collision(q) for q in qs)


def _split(n: int, frac: float, from_end: bool) -> int:
    """Index splitting ``n`` waypoints at path fraction ``frac`` (waypoint i sits at i / (n - 1))."""
    s = np.arange(n) / max(n - 1, 1)
    return int(np.searchsorted(s, frac, side="right")) if not from_end else int(np.searchsorted(s, frac))


# ------------------------------------------------------------------------------------ selection
def select_grasps_report(
    workcell: Workcell,
    obj: ObjectSpec,
    T_base_obj: ArrayLike,
    q_current: ArrayLike,
    obstacles_extra: Sequence[Obstacle] = (),
    approach_m: float = 0.10,
    lift_m: float = 0.10,
    options: GraspOptions | None = None,
) -> tuple[list[GraspPlan], list[tuple[str, str]]]:
    """:func:`select_grasps`, also returning ``(grasp name, why rejected)`` for the others."""
    o = options or GraspOptions()
    robot = workcell.robot
    q_cur = robot.check_q(q_current)
    T_obj = np.asarray(T_base_obj, dtype=float)
    if T_obj.shape != (4, 4):
        raise InputError(f"object '{obj.name}': pose must be 4x4, got {T_obj.shape}")
    cands = grasp_candidates(obj, workcell.gripper, approach_m, lift_m, o.n_yaw, o.n_side, o.clearance_m)
    if not cands:
        return [], [("*", f"no grasp of '{obj.name}' fits the gripper's opening")]
    up = _up(workcell)
    ik = IKOptions(**{**o.ik.to_dict(), "check_collision": True})
    plans, rejected = [], []
    with temporary_obstacles(robot, obstacles_extra), _HeldObject(robot, obj) as held:
        # 1. cheap filters and the pre-grasp IK of every candidate
        staged = []
        for g in cands:
            T_grasp = T_obj @ g.T_obj_tool
            T_pre = T_grasp @ make_T(t=[0.0, 0.0, -approach_m])
            hit = gripper_collisions(robot, T_grasp, (held.name,)) or gripper_collisions(
                robot, T_pre, (held.name,)
            )
            if hit:
                rejected.append(
                    (
                        g.name,
                        "the gripper alone collides at the grasp or pre-grasp pose ("
                        + ", ".join(f"{a}-{b}" for a, b in hit[:3])
                        + ")",
                    )
                )
                continue
            res = solve_ik(robot, T_pre, q_seed=q_cur, options=ik)
            if not res.success:
                rejected.append((g.name, f"pre-grasp: {res.reason}: {res.message}"))
                continue
            staged.append((float(np.linalg.norm(res.q - q_cur)), g, T_pre, T_grasp, res.q))
        # 2. the straight lines, nearest pre-grasp first, until max_plans pass
        staged.sort(key=lambda x: x[0])
        for _d, g, T_pre, T_grasp, q_pre in staged:
            if o.max_plans and len(plans) >= o.max_plans:
                break
            T_lift = _translate(T_grasp, lift_m * up)
            held.park()
            appr, why = cartesian_path(robot, T_pre, T_grasp, q_pre, o.step_m, o.max_joint_step_rad, None, ik)
            if appr is None or not _all_free(robot, appr):
                rejected.append((g.name, f"approach: {why if appr is None else 'collision on the line'}"))
                continue
            lift, why = cartesian_path(
                robot, T_grasp, T_lift, appr[-1], o.step_m, o.max_joint_step_rad, None, ik
            )
            if lift is None:
                rejected.append((g.name, f"lift: {why}"))
                continue
            k = _split(len(lift), o.contact_m / max(lift_m, 1e-9), from_end=False)
            if not _all_free(robot, lift[:k]):  # still touching the support: robot alone
                rejected.append((g.name, "lift: collision near the grasp"))
                continue
            held.set(g.T_obj_tool)
            if not _all_free(robot, lift[k:]):
                rejected.append((g.name, "lift: collision with the object in hand"))
                continue
            cost = float(np.linalg.norm(appr[0] - q_cur)) + _path_len(appr) + _path_len(lift)
            plans.append(
                GraspPlan(
                    g,
                    T_pre,
                    T_grasp,
                    T_lift,
                    appr[0],
                    appr[-1],
                    lift[-1],
                    cost,
                    f"{g.kind} grasp, width {g.width_m * 1000:.0f} mm, "
                    f"{len(appr) + len(lift) - 1} waypoints checked",
                    appr,
                    lift,
                )
            )
    plans.sort(key=lambda p: p.cost)
    if o.max_plans:
        plans = plans[: o.max_plans]
    return plans, rejected


def select_grasps(
    workcell: Workcell,
    obj: ObjectSpec,
    T_base_obj: ArrayLike,
    q_current: ArrayLike,
    obstacles_extra: Sequence[Obstacle] = (),
    approach_m: float = 0.10,
    lift_m: float = 0.10,
    options: GraspOptions | None = None,
) -> list[GraspPlan]:
    """Feasible grasps of an object at ``T_base_obj``, best (lowest cost) first.

    Parameters
    ----------
    workcell : pickplace.workcell.Workcell
        Its robot, collision world and ``gripper`` settings.
    obj : ObjectSpec
    T_base_obj : array-like, shape (4, 4)
        The object's pose (e.g. from ``detections.json``).
    q_current : array-like, shape (nq,)
        Seed of the pre-grasp IK and origin of the joint distance.
    obstacles_extra : sequence of Obstacle
        Added to the world for this call (e.g. the other detected objects); the target object itself
        is not an obstacle.
    approach_m, lift_m : float
        Pre-grasp back-off along the tool's -z; lift height (world up).

    Returns
    -------
    list of GraspPlan
        Every configuration in it (and on its approach and lift waypoints) is within the limits and
        collision-free; empty when no candidate works (see :func:`select_grasps_report` for why).
    """
    return select_grasps_report(
        workcell, obj, T_base_obj, q_current, obstacles_extra, approach_m, lift_m, options
    )[0]


def select_places_report(
    workcell: Workcell,
    obj: ObjectSpec,
    grasp: Grasp,
    place: PlaceSpec | ArrayLike,
    q_current: ArrayLike,
    obstacles_extra: Sequence[Obstacle] = (),
    approach_m: float = 0.10,
    retreat_m: float | None = None,
    options: GraspOptions | None = None,
) -> tuple[list[PlacePlan], list[tuple[str, str]]]:
    """:func:`select_places`, also returning ``(alternative, why rejected)`` for the others."""
    o = options or GraspOptions()
    robot = workcell.robot
    q_cur = robot.check_q(q_current)
    T_place_obj = place.T_base_place if isinstance(place, PlaceSpec) else np.asarray(place, dtype=float)
    if T_place_obj.shape != (4, 4):
        raise InputError(f"place target: pose must be 4x4, got {T_place_obj.shape}")
    retreat = approach_m if retreat_m is None else retreat_m
    up = _up(workcell)
    ik = IKOptions(**{**o.ik.to_dict(), "check_collision": True})
    plans, rejected = [], []
    alts = place_alternatives(obj, T_place_obj, o.n_yaw)
    with temporary_obstacles(robot, obstacles_extra), _HeldObject(robot, obj) as held:
        # 1. object in hand: cheap filter and the pre-place IK (its collision filter sees the object)
        held.set(grasp.T_obj_tool)
        staged = []
        for k, T_obj in enumerate(alts):
            label = f"yaw+{round(360 * k / len(alts))}"
            T_place = T_obj @ grasp.T_obj_tool
            T_pre = _translate(T_place, approach_m * up)
            hit = gripper_collisions(robot, T_place, (held.name,)) or gripper_collisions(
                robot, T_pre, (held.name,)
            )
            if hit:
                rejected.append(
                    (
                        label,
                        "the gripper alone collides at the place or pre-place pose ("
                        + ", ".join(f"{a}-{b}" for a, b in hit[:3])
                        + ")",
                    )
                )
                continue
            res = solve_ik(robot, T_pre, q_seed=q_cur, options=ik)
            if not res.success:
                rejected.append((label, f"pre-place: {res.reason}: {res.message}"))
                continue
            staged.append((float(np.linalg.norm(res.q - q_cur)), label, T_obj, T_pre, T_place, res.q))
        # 2. the straight lines, nearest pre-place first, until max_plans pass
        staged.sort(key=lambda x: x[0])
        for _d, label, T_obj, T_pre, T_place, q_pre in staged:
            if o.max_plans and len(plans) >= o.max_plans:
                break
            desc, why = cartesian_path(robot, T_pre, T_place, q_pre, o.step_m, o.max_joint_step_rad, None, ik)
            if desc is None:
                rejected.append((label, f"descent: {why}"))
                continue
            j = _split(len(desc), 1.0 - o.contact_m / max(approach_m, 1e-9), from_end=True)
            held.set(grasp.T_obj_tool)
            if not _all_free(robot, desc[:j]):
                rejected.append((label, "descent: collision with the object in hand"))
                continue
            held.park()  # touching its support, then released: the robot alone
            if not _all_free(robot, desc[j:]):
                rejected.append((label, "descent: collision near the place pose"))
                continue
            T_ret = T_place @ make_T(t=[0.0, 0.0, -retreat])
            ret, why = cartesian_path(
                robot, T_place, T_ret, desc[-1], o.step_m, o.max_joint_step_rad, None, ik
            )
            if ret is None or not _all_free(robot, ret):
                rejected.append((label, f"retreat: {why if ret is None else 'collision on the line'}"))
                continue
            cost = float(np.linalg.norm(desc[0] - q_cur)) + _path_len(desc) + _path_len(ret)
            plans.append(
                PlacePlan(
                    grasp,
                    T_obj,
                    T_pre,
                    T_place,
                    T_ret,
                    desc[0],
                    desc[-1],
                    ret[-1],
                    cost,
                    f"object {label} deg about the place z, {len(desc) + len(ret) - 1} waypoints checked",
                    desc,
                    ret,
                )
            )
    plans.sort(key=lambda p: p.cost)
    if o.max_plans:
        plans = plans[: o.max_plans]
    return plans, rejected


def select_places(
    workcell: Workcell,
    obj: ObjectSpec,
    grasp: Grasp,
    place: PlaceSpec | ArrayLike,
    q_current: ArrayLike,
    obstacles_extra: Sequence[Obstacle] = (),
    approach_m: float = 0.10,
    retreat_m: float | None = None,
    options: GraspOptions | None = None,
) -> list[PlacePlan]:
    """Feasible placements of an object held with ``grasp`` at a place target, best first.

    The object is attached to the tool (``robot.add_geometry(..., parent="tool")``, removed after)
    for the pre-place IK and the descent (except the last ``contact_m``, where it meets its support);
    the retreat runs without it. Alternatives: :func:`place_alternatives`. Call it with the object
    *not* attached already (this function attaches its own copy).

    Parameters
    ----------
    place : PlaceSpec or array-like, shape (4, 4)
        The placed object's pose in the base frame.
    q_current : array-like, shape (nq,)
        Seed of the pre-place IK (usually the lift configuration).
    approach_m : float
        Height of the pre-place above the place (world up).
    retreat_m : float, optional
        Back-off along the tool's -z after release (default ``approach_m``).

    Returns
    -------
    list of PlacePlan
        Every configuration collision-free (with the object attached where it is held).
    """
    return select_places_report(
        workcell, obj, grasp, place, q_current, obstacles_extra, approach_m, retreat_m, options
    )[0]
