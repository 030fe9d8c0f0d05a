"""Robot models: Pinocchio kinematics and the coal collision model, from URDF (+ SRDF).

A :class:`Robot` holds the reduced Pinocchio model of the planning joints (other joints, e.g. gripper
fingers, are locked), a collision model with the robot's links, optional world obstacles and objects
attached to the tool, and a tool (TCP) frame named ``"tool"`` defined as an offset from a link.

Robots are loaded by name (``ur5``, ``ur10``, ``ur3``, ``panda`` from example-robot-data, ``lab6r``
shipped with pickplace) or from a URDF path with an optional SRDF and package directories.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError

__all__ = [
    "Robot",
    "RobotSource",
    "resolve_robot",
    "example_robot_data_share",
    "KNOWN_ROBOTS",
    "TOOL_FRAME",
    "disable_cached_gjk_guess",
]

TOOL_FRAME = "tool"


def example_robot_data_share() -> Path:
    """The ``share`` folder of the installed example-robot-data (holds ``example-robot-data/robots``).

    example-robot-data 6.0.0 installs its files under ``<site-packages>/cmeel.prefix/share`` and has no
    Python module; ``package://example-robot-data/...`` resolves against this folder.
    """
    for p in sys.path:
        cand = Path(p) / "cmeel.prefix" / "share"
        if (cand / "example-robot-data" / "robots").is_dir():
            return cand
    raise InputError("example-robot-data is not installed: pip install example-robot-data")


def _shipped_robots() -> Path:
    return Path(str(resources.files("pickplace.robots")))


@dataclass(frozen=True)
class RobotSource:
    """Where a robot's files are: URDF, optional SRDF, package folders, default tool link."""

    urdf: Path
    srdf: Path | None
    package_dirs: tuple[Path, ...]
    tool_link: str | None = None
    group: str | None = None


# name -> (folder under example-robot-data/robots, urdf, srdf, tool link, srdf group)
KNOWN_ROBOTS: dict[str, tuple[str, str, str | None, str, str | None]] = {
    "ur5": ("ur_description", "urdf/ur5_robot.urdf", "srdf/ur5.srdf", "tool0", None),
    "ur5_limited": (
        "ur_description",
        "urdf/ur5_joint_limited_robot.urdf",
        "srdf/ur5_joint_limited_robot.srdf",
        "tool0",
        None,
    ),
    "ur10": ("ur_description", "urdf/ur10_robot.urdf", None, "tool0", None),
    "ur3": ("ur_description", "urdf/ur3_robot.urdf", None, "tool0", None),
    "panda": ("panda_description", "urdf/panda.urdf", "srdf/panda.srdf", "panda_hand_tcp", "arm"),
}


def resolve_robot(
    name_or_path: str, srdf: str | Path | None = None, package_dirs: tuple[str | Path, ...] = ()
) -> RobotSource:
    """Find a robot's files from a known name (``ur5``, ``panda``, ``lab6r``, ...) or a URDF path."""
    if name_or_path in KNOWN_ROBOTS:
        folder, urdf, srdf_rel, tool, group = KNOWN_ROBOTS[name_or_path]
        share = example_robot_data_share()
        root = share / "example-robot-data" / "robots" / folder
        srdf_path = Path(srdf) if srdf else (root / srdf_rel if srdf_rel else None)
        return RobotSource(root / urdf, srdf_path, (share, *map(Path, package_dirs)), tool, group)
    shipped = _shipped_robots() / name_or_path
    if (shipped / f"{name_or_path}.urdf").is_file():
        s = shipped / f"{name_or_path}.srdf"
        return RobotSource(
            shipped / f"{name_or_path}.urdf",
            Path(srdf) if srdf else (s if s.is_file() else None),
            (shipped, *map(Path, package_dirs)),
            "tool0",
        )
    p = Path(name_or_path)
    if p.suffix.lower() == ".urdf" or p.is_file():
        if not p.is_file():
            raise InputError(f"{p}: URDF file not found")
        if srdf is not None and not Path(srdf).is_file():
            raise InputError(f"{srdf}: SRDF file not found")
        dirs = tuple(Path(d) for d in package_dirs) or (p.parent, p.parent.parent)
        if srdf is None and p.with_suffix(".srdf").is_file():
            srdf = p.with_suffix(".srdf")  # the usual layout: robot.urdf beside robot.srdf
        return RobotSource(p, Path(srdf) if srdf else None, dirs, None)
    known = ", ".join(sorted([*KNOWN_ROBOTS, "lab6r"]))
    raise InputError(f"unknown robot '{name_or_path}': give one of {known} or a path to a URDF")


def disable_cached_gjk_guess(geom_data) -> None:
    """Make every collision check independent of the previous one (call it on any ``GeometryData``
    made with ``collision_model.createData()``; :class:`Robot` does it for ``robot.geom_data``).

    With coal 3.0.3 / pin 4.1.0 the default requests reuse the last GJK guess per pair; for
    primitive pairs (e.g. lab6r's cylinders) this made ``in_collision(q)`` depend on the configuration
    checked before it: about 3 % of random lab6r checks missed penetrations of over 1 cm (measured
    against a fresh ``coal.collide``). Without the cache: 0 mismatches in 3000, same speed.
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # the flag is deprecated, still honoured
        for req in geom_data.collisionRequests:
            req.enable_cached_gjk_guess = False


def _parse_srdf(path: Path) -> tuple[list[tuple[str, str]], dict[str, list[str]], dict[str, tuple]]:
    """Disabled collision pairs, groups (joint lists or chains) and group states of an SRDF."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise InputError(f"{path}: cannot read SRDF: {e}") from None
    disabled = [(d.get("link1"), d.get("link2")) for d in root.iter("disable_collisions")]
    groups: dict[str, list] = {}
    for g in root.iter("group"):
        items: list = [("joint", j.get("name")) for j in g.findall("joint")]
        items += [("chain", c.get("base_link"), c.get("tip_link")) for c in g.findall("chain")]
        groups[g.get("name")] = items
    states = {}
    for s in root.iter("group_state"):
        states[(s.get("group"), s.get("name"))] = {
            j.get("name"): float(j.get("value")) for j in s.findall("joint")
        }
    return disabled, groups, states


class Robot:
    """A robot arm: kinematics, limits, tool frame and collision model.

    Parameters
    ----------
    source : RobotSource
        The robot's files (see :func:`resolve_robot`).
    joints : sequence of str, optional
        The planning joints, in model order. Default: the SRDF group (``source.group`` or the first
        group holding a chain or joints), else every actuated joint. The other joints are locked at
        ``locked`` values (default 0 clipped into their limits).
    tool_link : str, optional
        Link (frame) that the tool frame is attached to; default ``source.tool_link`` or the last
        link of the chain.
    T_link_tool : array-like, shape (4, 4), optional
        The TCP offset from ``tool_link``.
    T_world_base : array-like, shape (4, 4), optional
        Only recorded: all of this class works in the robot base frame.
    """

    def __init__(
        self,
        source: RobotSource,
        joints: list[str] | None = None,
        tool_link: str | None = None,
        T_link_tool: ArrayLike | None = None,
        locked: dict[str, float] | None = None,
        name: str | None = None,
        limits: dict[str, tuple[float, float]] | None = None,
    ) -> None:
        self.source = source
        self.name = name or source.urdf.stem
        urdf = str(source.urdf)
        try:
            full, gmodel = pin.buildModelsFromUrdf(
                urdf, [str(d) for d in source.package_dirs], geometry_types=pin.GeometryType.COLLISION
            )[:2]
        except Exception as e:  # pinocchio raises ValueError/RuntimeError with the cause
            raise InputError(f"{source.urdf}: cannot build the robot model: {e}") from None
        self.srdf_disabled: list[tuple[str, str]] = []
        groups: dict[str, list] = {}
        self.srdf_states: dict = {}
        if source.srdf is not None:
            self.srdf_disabled, groups, self.srdf_states = _parse_srdf(source.srdf)
        joint_names_full = [full.names[i] for i in range(1, full.njoints)]
        if joints is None:
            joints = self._group_joints(full, groups, source.group)
        unknown = [j for j in joints if j not in joint_names_full]
        if unknown:
            raise InputError(f"{source.urdf}: no joint named {unknown}; joints are {joint_names_full}")
        lock_ids, q_lock = [], pin.neutral(full)
        locked = locked or {}
        for jid in range(1, full.njoints):
            jn = full.names[jid]
            if jn in joints:
                continue
            lock_ids.append(jid)
            j = full.joints[jid]
            if j.nq == 1:
                lo, hi = full.lowerPositionLimit[j.idx_q], full.upperPositionLimit[j.idx_q]
                v = locked.get(jn, 0.0)
                q_lock[j.idx_q] = float(np.clip(v, lo, hi)) if np.isfinite(lo) and np.isfinite(hi) else v
        if lock_ids:
            self.model, self.collision_model = pin.buildReducedModel(full, gmodel, lock_ids, q_lock)
        else:
            self.model, self.collision_model = full, gmodel
        for jid in range(1, self.model.njoints):
            if self.model.joints[jid].nq != 1:
                raise InputError(
                    f"{source.urdf}: joint '{self.model.names[jid]}' is not a 1-DoF "
                    "revolute/prismatic joint; only serial 1-DoF arms are supported"
                )
        self.joint_names: list[str] = [self.model.names[i] for i in range(1, self.model.njoints)]
        self.nq = self.model.nq
        lo, hi = self.model.lowerPositionLimit.copy(), self.model.upperPositionLimit.copy()
        # continuous joints come with infinite (or huge) limits: plan them on [-2pi, 2pi]
        lo[~np.isfinite(lo) | (lo < -2 * np.pi)] = -2 * np.pi
        hi[~np.isfinite(hi) | (hi > 2 * np.pi)] = 2 * np.pi
        for jn, (a, b) in (limits or {}).items():
            if jn not in self.joint_names:
                raise InputError(f"limits: no planning joint named '{jn}' (joints: {self.joint_names})")
            k = self.joint_names.index(jn)
            if not a < b:
                raise InputError(f"limits: {jn}: lower {a} must be below upper {b}")
            lo[k], hi[k] = max(lo[k], a), min(hi[k], b)
        self.lower, self.upper = lo, hi
        self.model.lowerPositionLimit[:] = lo
        self.model.upperPositionLimit[:] = hi
        vel = self.model.velocityLimit.copy()
        vel[~np.isfinite(vel) | (vel <= 0)] = np.pi
        self.velocity_limit = vel
        # tool frame
        link = tool_link or source.tool_link or self._last_link()
        if not self.model.existFrame(link):
            raise InputError(f"{source.urdf}: tool link '{link}' is not a frame of the robot")
        self.tool_link = link
        pf = self.model.getFrameId(link)
        parent = self.model.frames[pf]
        self.T_link_tool = np.eye(4) if T_link_tool is None else np.asarray(T_link_tool, float)
        placement = parent.placement * pin.SE3(self.T_link_tool[:3, :3], self.T_link_tool[:3, 3])
        self.tool_frame_id = self.model.addFrame(
            pin.Frame(TOOL_FRAME, parent.parentJoint, pf, placement, pin.FrameType.OP_FRAME)
        )
        self.tool_joint = int(parent.parentJoint)
        self.data = self.model.createData()
        self._n_robot_geoms = len(self.collision_model.geometryObjects)
        self._robot_geom_names = {g.name for g in self.collision_model.geometryObjects}
        self._touch: dict[str, set[str]] = {}
        self.rebuild_collision_pairs()

    # ------------------------------------------------------------------ model helpers
    @staticmethod
    def _group_joints(full: pin.Model, groups: dict[str, list], group: str | None) -> list[str]:
        names = [full.names[i] for i in range(1, full.njoints)]
        order = (
            ([group] if group in groups else [])
            + [g for g in ("manipulator", "arm", "panda_arm") if g in groups]
            + list(groups)
        )
        for g in order:
            found: list[str] = []
            for item in groups[g]:
                if item[0] == "joint" and item[1] in names:
                    found.append(item[1])
                elif item[0] == "chain" and full.existFrame(item[2]):
                    jid = full.frames[full.getFrameId(item[2])].parentJoint
                    base_j = (
                        full.frames[full.getFrameId(item[1])].parentJoint if full.existFrame(item[1]) else 0
                    )
                    chain = []
                    while jid > base_j:
                        chain.append(full.names[jid])
                        jid = full.parents[jid]
                    found += chain[::-1]
            found = [n for n in names if n in found and full.joints[full.getJointId(n)].nq == 1]
            if found:
                return found
        # no usable group: every joint that is not a mimic/finger joint
        return [
            n
            for n in names
            if full.joints[full.getJointId(n)].nq == 1 and "finger" not in n and "knuckle" not in n
        ]

    def _last_link(self) -> str:
        last = self.model.njoints - 1
        best = None
        for f in self.model.frames:
            if f.parentJoint == last and f.type == pin.FrameType.BODY:
                best = f.name
        return best or self.model.names[last]

    # ------------------------------------------------------------------ kinematics
    def check_q(self, q: ArrayLike) -> NDArray[np.float64]:
        """Validate a joint vector's shape; returns it as float64 (nq,)."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (self.nq,):
            raise InputError(
                f"robot {self.name} has {self.nq} joints {self.joint_names}, got a vector of {q.size}"
            )
        return q

    def within_limits(self, q: ArrayLike, tol: float = 1e-9) -> bool:
        """True when every joint is inside its limits (with a small tolerance)."""
        q = self.check_q(q)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    def limit_violations(self, q: ArrayLike) -> list[str]:
        """Human-readable list of joints outside their limits."""
        q = self.check_q(q)
        out = []
        for n, v, lo, hi in zip(self.joint_names, q, self.lower, self.upper, strict=True):
            if v < lo - 1e-9 or v > hi + 1e-9:
                out.append(f"{n}={v:.4f} rad outside [{lo:.4f}, {hi:.4f}]")
        return out

    def fk(self, q: ArrayLike, frame: str = TOOL_FRAME) -> NDArray[np.float64]:
        """Pose ``T_base_frame`` (4, 4) of a frame at configuration ``q``."""
        q = self.check_q(q)
        if not self.model.existFrame(frame):
            raise InputError(f"robot {self.name} has no frame '{frame}'")
        fid = self.model.getFrameId(frame)
        pin.forwardKinematics(self.model, self.data, q)
        return pin.updateFramePlacement(self.model, self.data, fid).homogeneous

    def fk_tool(self, q: ArrayLike) -> NDArray[np.float64]:
        """Pose of the tool (TCP) frame in the base frame, ``T_base_tool``."""
        q = self.check_q(q)
        pin.forwardKinematics(self.model, self.data, q)
        return pin.updateFramePlacement(self.model, self.data, self.tool_frame_id).homogeneous

    def frame_names(self) -> list[str]:
        """Names of every frame of the Pinocchio model (links, joints, the tool frame)."""
        return [f.name for f in self.model.frames]

    def random_q(self, rng: np.random.Generator) -> NDArray[np.float64]:
        """A uniformly random configuration within the joint limits."""
        return rng.uniform(self.lower, self.upper)

    # ------------------------------------------------------------------ collision world
    def add_geometry(
        self,
        name: str,
        geometry,
        T_parent_geom: ArrayLike,
        parent: str = "world",
        touch_links: tuple[str, ...] = (),
        color=(0.5, 0.5, 0.5, 1.0),
    ) -> None:
        """Add a collision geometry (a ``coal`` shape) to the world or attach it to the tool.

        Parameters
        ----------
        name : str
            Unique geometry name.
        geometry : coal.CollisionGeometry
            The shape (``coal.Box``, ``coal.Cylinder``, ``coal.Sphere``, a BVH mesh ...).
        T_parent_geom : array-like, shape (4, 4)
            Pose in the base frame (``parent='world'``) or in the tool frame (``parent='tool'``).
        touch_links : tuple of str
            Robot links allowed to touch an attached geometry (e.g. the gripper's fingers).
        """
        if self.collision_model.existGeometryName(name):
            raise InputError(f"geometry '{name}' already exists")
        T = np.asarray(T_parent_geom, dtype=float)
        if parent == "world":
            joint, frame, placement = 0, 0, pin.SE3(T[:3, :3], T[:3, 3])
        elif parent == "tool":
            tf = self.model.frames[self.tool_frame_id]
            joint, frame = self.tool_joint, self.tool_frame_id
            placement = tf.placement * pin.SE3(T[:3, :3], T[:3, 3])
        else:
            raise ValueError("parent must be 'world' or 'tool'")
        g = pin.GeometryObject(name, joint, frame, placement, geometry)
        g.meshColor = np.asarray(color, dtype=float)
        self.collision_model.addGeometryObject(g)
        self._touch[name] = set(touch_links)
        self.rebuild_collision_pairs()

    def remove_geometry(self, name: str) -> None:
        """Remove a world obstacle or an attached geometry by name."""
        if name in self._robot_geom_names:
            raise ValueError(f"'{name}' is a robot link geometry")
        if not self.collision_model.existGeometryName(name):
            raise KeyError(name)
        self.collision_model.removeGeometryObject(name)
        self._touch.pop(name, None)
        self.rebuild_collision_pairs()

    def world_geometry_names(self) -> list[str]:
        """Names of the geometries fixed to the world (obstacles), not to a robot link."""
        return [
            g.name
            for g in self.collision_model.geometryObjects
            if g.name not in self._robot_geom_names and g.parentJoint == 0
        ]

    def attached_geometry_names(self) -> list[str]:
        """Geometries attached to the tool (gripper bodies, grasped objects)."""
        return [
            g.name
            for g in self.collision_model.geometryObjects
            if g.name not in self._robot_geom_names and g.parentJoint != 0
        ]

    def _link_of(self, g) -> str:
        return self.model.frames[g.parentFrame].name

    def rebuild_collision_pairs(self) -> None:
        """Recompute the pairs checked: robot-robot (not adjacent, not SRDF-disabled), robot-world,
        attached-world and attached-robot (except ``touch_links``); never world-world.

        Robot geometries fixed to the base (parent joint 0) are not checked against the world: the
        base stands on its mount.
        """
        cm = self.collision_model
        cm.removeAllCollisionPairs()
        disabled = {frozenset(p) for p in self.srdf_disabled}
        objs = list(cm.geometryObjects)
        parents = self.model.parents
        for i in range(len(objs)):
            gi = objs[i]
            ri = gi.name in self._robot_geom_names
            for j in range(i + 1, len(objs)):
                gj = objs[j]
                rj = gj.name in self._robot_geom_names
                a, b = gi.parentJoint, gj.parentJoint
                if ri and rj:
                    if a == b or parents[a] == b or parents[b] == a:
                        continue
                    if frozenset((self._link_of(gi), self._link_of(gj))) in disabled:
                        continue
                elif not ri and not rj:
                    if a == b:  # two world obstacles, or two geometries attached together
                        continue
                else:
                    robot_g, other = (gi, gj) if ri else (gj, gi)
                    if robot_g.parentJoint == 0 and other.parentJoint == 0:
                        continue
                    if other.parentJoint != 0:  # attached object vs robot link
                        if robot_g.parentJoint == other.parentJoint:
                            continue
                        if self._link_of(robot_g) in self._touch.get(other.name, set()):
                            continue
                    elif robot_g.parentJoint == 0:
                        continue
                cm.addCollisionPair(pin.CollisionPair(i, j))
        self.geom_data = cm.createData()
        disable_cached_gjk_guess(self.geom_data)

    def in_collision(self, q: ArrayLike) -> bool:
        """True when any checked pair collides at ``q`` (limits not checked)."""
        q = self.check_q(q)
        return bool(
            pin.computeCollisions(self.model, self.data, self.collision_model, self.geom_data, q, True)
        )

    def is_collision_free(self, q: ArrayLike) -> bool:
        """True when ``q`` is inside the joint limits and no checked pair collides."""
        return self.within_limits(q) and not self.in_collision(q)

    def colliding_pairs(self, q: ArrayLike) -> list[tuple[str, str]]:
        """Names of every colliding pair at ``q`` (for error messages and reports)."""
        q = self.check_q(q)
        pin.computeCollisions(self.model, self.data, self.collision_model, self.geom_data, q, False)
        out = []
        objs = self.collision_model.geometryObjects
        for k, cp in enumerate(self.collision_model.collisionPairs):
            if self.geom_data.collisionResults[k].isCollision():
                out.append((objs[cp.first].name, objs[cp.second].name))
        return out

    def describe(self) -> str:
        """One line: DoF, joint names, tool link, number of link geometries and of collision pairs."""
        return (
            f"{self.name}: {self.nq} DoF, joints {self.joint_names}, tool frame on "
            f"'{self.tool_link}', {self._n_robot_geoms} link geometries, "
            f"{len(self.collision_model.collisionPairs)} collision pairs"
        )
