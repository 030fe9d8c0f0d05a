"""Results in the formats of ROS and MoveIt users: static transforms, easy_handeye, planning scenes,
joint trajectories.

Every writer here has a reader that gives back the same numbers (round-trip tests), so a file can be
checked after it went through somebody else's tools. No ROS installation is needed: the files are
plain YAML / JSON / XML text in the layouts that ROS tools read.

- ``handeye.yaml`` → a ROS static transform: a ROS 2 launch file running ``tf2_ros``'s
  ``static_transform_publisher``, its command-line arguments for ROS 2 and ROS 1, and easy_handeye's
  calibration YAML (``transformation: {x, y, z, qx, qy, qz, qw}``).
- a workcell → a MoveIt planning scene (``world.collision_objects`` with box / cylinder / sphere
  primitives, poses in the world frame, quaternions ``[x, y, z, w]``, cylinder ``dimensions``
  ``[height, radius]``), the format :func:`pickplace.workcell.load_moveit_scene` reads.
- ``plan.json`` → a ``trajectory_msgs/JointTrajectory`` (YAML or JSON): ``joint_names`` and ``points``
  with ``positions``, ``velocities``, ``accelerations`` and ``time_from_start: {sec, nanosec}``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any
from xml.sax.saxutils import quoteattr

import numpy as np
import yaml
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import R_to_quat_xyzw, as_transform, make_T, quat_xyzw_to_R
from pickplace.io import atomic_write_json, atomic_write_text, atomic_write_yaml, check_output_path, read_yaml

if TYPE_CHECKING:
    from pickplace.workcell import Workcell

__all__ = [
    "StaticTransform",
    "static_transform",
    "write_static_transform",
    "read_static_transform_launch",
    "write_easy_handeye",
    "read_easy_handeye",
    "moveit_scene",
    "write_moveit_scene",
    "joint_trajectory",
    "write_joint_trajectory",
    "read_joint_trajectory",
]


@dataclass(frozen=True)
class StaticTransform:
    """A transform as ROS publishes it: ``child`` frame's pose in the ``parent`` frame.

    Attributes
    ----------
    parent, child : str
        Frame ids (``frame_id``, ``child_frame_id``).
    xyz : tuple of float
        Translation (m).
    quat_xyzw : tuple of float
        Rotation as a unit quaternion ``[x, y, z, w]`` (w >= 0).
    """

    parent: str
    child: str
    xyz: tuple[float, float, float]
    quat_xyzw: tuple[float, float, float, float]

    @property
    def T(self) -> NDArray[np.float64]:
        """The transform ``T_parent_child``, shape (4, 4)."""
        return make_T(quat_xyzw_to_R(self.quat_xyzw), self.xyz)

    def ros2_args(self) -> str:
        """Arguments of ROS 2's ``ros2 run tf2_ros static_transform_publisher`` (named form)."""
        x, y, z = (f"{v:.9g}" for v in self.xyz)
        qx, qy, qz, qw = (f"{v:.9g}" for v in self.quat_xyzw)
        return (
            f"--x {x} --y {y} --z {z} --qx {qx} --qy {qy} --qz {qz} --qw {qw} "
            f"--frame-id {self.parent} --child-frame-id {self.child}"
        )

    def ros1_args(self) -> str:
        """Arguments of ROS 1's ``static_transform_publisher``: x y z qx qy qz qw parent child."""
        vals = " ".join(f"{v:.9g}" for v in (*self.xyz, *self.quat_xyzw))
        return f"{vals} {self.parent} {self.child}"


def _frame_id(name: str, what: str) -> str:
    if not name or any(c.isspace() or c in "\"'<>&" for c in name):
        raise InputError(f"{what}: '{name}' is not a usable ROS frame id (no spaces or quotes)")
    return name


def static_transform(T_parent_child: NDArray[np.float64], parent: str, child: str) -> StaticTransform:
    """A :class:`StaticTransform` from a rigid (4, 4) ``T_parent_child``.

    Raises
    ------
    InputError
        When ``T_parent_child`` is not rigid or a frame id is empty or has spaces.
    """
    try:
        T = as_transform(T_parent_child, f"T_{parent}_{child}")
    except ValueError as e:
        raise InputError(str(e)) from None
    q = R_to_quat_xyzw(T[:3, :3])
    q = -q if q[3] < 0 else q
    return StaticTransform(
        _frame_id(parent, "parent frame"),
        _frame_id(child, "child frame"),
        tuple(float(v) for v in T[:3, 3]),
        tuple(float(v) for v in q),
    )


def write_static_transform(path: str | Path, tf: StaticTransform) -> Path:
    """Write a ROS 2 launch file (XML) that publishes ``tf`` with ``static_transform_publisher``.

    The ROS 1 command line is in a comment at the top (the ROS 2 one, whose ``--x`` options an XML
    comment cannot hold, is the node's ``args``; :meth:`StaticTransform.ros2_args` gives it too).
    """
    args = tf.ros2_args()
    text = (
        '<?xml version="1.0"?>\n'
        f"<!-- written by pickplace: T_{tf.parent}_{tf.child} from the hand-eye calibration.\n"
        "     ROS 2: ros2 launch this file (or run static_transform_publisher with the args below).\n"
        f"     ROS 1: rosrun tf2_ros static_transform_publisher {tf.ros1_args()} -->\n"
        "<launch>\n"
        f'  <node pkg="tf2_ros" exec="static_transform_publisher" name="pickplace_handeye"\n'
        f"        args={quoteattr(args)}/>\n"
        "</launch>\n"
    )
    return atomic_write_text(check_output_path(path), text)


def read_static_transform_launch(path: str | Path) -> StaticTransform:
    """Read back the transform of a launch file written by :func:`write_static_transform`.

    Raises
    ------
    InputError
        When the file has no ``static_transform_publisher`` node with the named arguments.
    """
    import xml.etree.ElementTree as ET

    path = Path(path)
    try:
        node = next(n for n in ET.parse(path).iter("node") if n.get("exec") == "static_transform_publisher")
        tok = node.get("args", "").split()
        kv = {tok[i].lstrip("-"): tok[i + 1] for i in range(0, len(tok) - 1, 2)}
        return StaticTransform(
            kv["frame-id"],
            kv["child-frame-id"],
            (float(kv["x"]), float(kv["y"]), float(kv["z"])),
            (float(kv["qx"]), float(kv["qy"]), float(kv["qz"]), float(kv["qw"])),
        )
    except (OSError, ET.ParseError, StopIteration, KeyError, ValueError, IndexError) as e:
        raise InputError(
            f"{path}: not a static_transform_publisher launch file ({type(e).__name__})"
        ) from None


def write_easy_handeye(
    path: str | Path,
    tf: StaticTransform,
    eye_on_hand: bool = False,
    effector_frame: str = "tool0",
    marker_frame: str = "board",
) -> Path:
    """Write easy_handeye's calibration YAML (``~/.ros/easy_handeye/<name>.yaml``).

    For eye-to-hand (``eye_on_hand=False``) ``tf`` is the camera in the robot base
    (``robot_base_frame`` → ``tracking_base_frame``); for eye-in-hand it is the camera on the effector.
    """
    d = {
        "eye_on_hand": bool(eye_on_hand),
        "robot_base_frame": tf.parent if not eye_on_hand else "base_link",
        "robot_effector_frame": tf.parent if eye_on_hand else effector_frame,
        "tracking_base_frame": tf.child,
        "tracking_marker_frame": marker_frame,
        "transformation": dict(zip(("x", "y", "z"), tf.xyz, strict=True))
        | dict(zip(("qx", "qy", "qz", "qw"), tf.quat_xyzw, strict=True)),
    }
    return atomic_write_yaml(check_output_path(path), d)


def read_easy_handeye(path: str | Path) -> StaticTransform:
    """Read an easy_handeye calibration YAML as a :class:`StaticTransform`.

    Raises
    ------
    InputError
        When the file lacks ``transformation`` with ``x y z qx qy qz qw``, or the quaternion is not unit.
    """
    path = Path(path)
    d = read_yaml(path)
    try:
        t = d["transformation"]
        xyz = tuple(float(t[k]) for k in ("x", "y", "z"))
        q = np.array([float(t[k]) for k in ("qx", "qy", "qz", "qw")])
        parent = str(d["robot_effector_frame"] if d.get("eye_on_hand") else d["robot_base_frame"])
        child = str(d["tracking_base_frame"])
    except (TypeError, KeyError, ValueError):
        raise InputError(f"{path}: not an easy_handeye file (transformation: x y z qx qy qz qw)") from None
    if not np.isfinite(q).all() or abs(np.linalg.norm(q) - 1) > 1e-6:
        raise InputError(f"{path}: transformation's quaternion is not a unit quaternion")
    return StaticTransform(parent, child, xyz, tuple(float(v) for v in q))


# ------------------------------------------------------------------------------------- MoveIt scenes
def _pose(T: NDArray[np.float64]) -> dict[str, list[float]]:
    q = R_to_quat_xyzw(T[:3, :3])
    return {"position": [float(v) for v in T[:3, 3]], "orientation": [float(v) for v in q]}


def moveit_scene(workcell: Workcell, name: str | None = None) -> dict[str, Any]:
    """The workcell's obstacles as a MoveIt planning scene (world frame), as plain data.

    Raises
    ------
    InputError
        For a mesh obstacle (the scene format here carries primitives only).
    """
    objs = []
    for o in workcell.obstacles:
        T_world = workcell.T_world_base @ o.T_base_obs
        if o.type == "box":
            prim = {"type": "box", "dimensions": [float(v) for v in o.size]}
        elif o.type == "cylinder":
            prim = {"type": "cylinder", "dimensions": [float(o.size[1]), float(o.size[0])]}  # height, r
        elif o.type == "sphere":
            prim = {"type": "sphere", "dimensions": [float(o.size[0])]}
        else:
            raise InputError(
                f"workcell {workcell.name}: obstacle '{o.name}' is a {o.type}; only box, cylinder and "
                "sphere obstacles can be exported as a MoveIt scene"
            )
        objs.append(
            {
                "id": o.name,
                "header": {"frame_id": "world"},
                "pose": _pose(T_world),
                "primitives": [prim],
                "primitive_poses": [{"position": [0.0, 0.0, 0.0], "orientation": [0.0, 0.0, 0.0, 1.0]}],
            }
        )
    return {
        "name": name or workcell.name,
        "robot_model_name": workcell.robot.name,
        "fixed_frame_transforms": [
            {"child_frame_id": "world", "transform": {"translation": [0, 0, 0], "rotation": [0, 0, 0, 1]}}
        ],
        "world": {"collision_objects": objs},
        "is_diff": False,
    }


def write_moveit_scene(path: str | Path, workcell: Workcell) -> Path:
    """Write :func:`moveit_scene` as YAML (read back with :func:`pickplace.workcell.load_moveit_scene`,
    passing ``inv(workcell.T_world_base)``).
    """
    path = check_output_path(path, [workcell.path] if workcell.path else [])
    return atomic_write_yaml(path, moveit_scene(workcell, path.stem))


# ------------------------------------------------------------------------------- joint trajectories
def joint_trajectory(plan: dict[str, Any], frame_id: str = "") -> dict[str, Any]:
    """A ``trajectory_msgs/JointTrajectory`` from a ``plan.json`` body (its timed ``trajectory``).

    Velocities and accelerations are the time derivatives of the sampled positions (second-order
    finite differences), zero at both ends where the plan starts and stops at rest.

    Raises
    ------
    InputError
        When the plan has no timed trajectory, or its samples are not increasing in time.
    """
    try:
        names = [str(n) for n in plan["joint_names"]]
        t = np.asarray(plan["trajectory"]["t"], dtype=float)
        q = np.asarray(plan["trajectory"]["q"], dtype=float)
    except (TypeError, KeyError, ValueError):
        raise InputError("plan: no timed trajectory (joint_names, trajectory.t, trajectory.q)") from None
    if q.ndim != 2 or q.shape != (len(t), len(names)) or len(t) < 2:
        raise InputError(f"plan: trajectory.q must be (samples, {len(names)}), got {q.shape}")
    if not (np.isfinite(t).all() and np.isfinite(q).all()) or np.any(np.diff(t) <= 0):
        raise InputError("plan: trajectory times must be finite and strictly increasing")
    v = np.gradient(q, t, axis=0, edge_order=2)
    a = np.gradient(v, t, axis=0, edge_order=2)
    v[[0, -1]] = 0.0
    a[[0, -1]] = 0.0
    points = []
    for k in range(len(t)):
        sec = int(np.floor(t[k]))
        points.append(
            {
                "positions": q[k].tolist(),
                "velocities": v[k].tolist(),
                "accelerations": a[k].tolist(),
                "time_from_start": {"sec": sec, "nanosec": int(round((t[k] - sec) * 1e9))},
            }
        )
    return {
        "header": {"frame_id": frame_id, "stamp": {"sec": 0, "nanosec": 0}},
        "joint_names": names,
        "points": points,
    }


def write_joint_trajectory(path: str | Path, plan_path: str | Path) -> Path:
    """Write ``plan.json``'s trajectory as a JointTrajectory: JSON for ``.json``, YAML otherwise."""
    plan_path = Path(plan_path)
    path = check_output_path(path, [plan_path])
    try:
        plan = json.loads(plan_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{plan_path}: not a readable plan.json ({type(e).__name__})") from None
    try:
        msg = joint_trajectory(plan)
    except InputError as e:
        raise InputError(f"{plan_path}: {e}") from None
    if path.suffix == ".json":
        return atomic_write_json(path, msg)
    return atomic_write_text(path, yaml.safe_dump(msg, sort_keys=False, default_flow_style=None, width=120))


def read_joint_trajectory(path: str | Path) -> tuple[list[str], NDArray[np.float64], NDArray[np.float64]]:
    """Joint names, times (s) and positions ``(samples, joints)`` of a JointTrajectory YAML or JSON.

    Raises
    ------
    InputError
        When the file is not a JointTrajectory with one position per joint in every point.
    """
    path = Path(path)
    if path.suffix == ".json":
        try:
            d = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise InputError(f"{path}: not readable JSON ({type(e).__name__})") from None
    else:
        d = read_yaml(path)
    try:
        names = [str(n) for n in d["joint_names"]]
        t = np.array(
            [p["time_from_start"]["sec"] + p["time_from_start"]["nanosec"] * 1e-9 for p in d["points"]]
        )
        q = np.array([[float(x) for x in p["positions"]] for p in d["points"]])
    except (TypeError, KeyError, ValueError):
        raise InputError(f"{path}: not a trajectory_msgs/JointTrajectory (joint_names, points)") from None
    if q.ndim != 2 or q.shape[1] != len(names):
        raise InputError(f"{path}: every point needs {len(names)} positions")
    return names, t, q
