"""Workcells: a YAML file describing a robot cell, turned into one collision world.

A workcell holds the robot (by name or URDF + SRDF), its base pose in the world, the tool (TCP) offset
and home configuration; obstacles (box, cylinder, sphere, mesh); the stereo rig's nominal model and
pose; the calibration marker (a chessboard or a ChArUco board) and its mount on the tool; the objects
that may be picked and the place targets. Every pose in the file is given in the **world** frame; on
loading, everything is converted into the robot **base** frame, which the whole library works in.

The format is documented in docs/workcell.md and by the commented ``workcells/ur5_table.yaml``.
MoveIt planning-scene YAML (e.g. MotionBenchMaker scenes) can be imported as obstacles with
:func:`load_moveit_scene`.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import shutil
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import coal
import numpy as np
from numpy.typing import NDArray

from pickplace.camera import Camera, StereoRig
from pickplace.errors import InputError
from pickplace.geometry import as_transform, invert, look_at, make_T, quat_xyzw_to_R, rpy_to_R
from pickplace.io import atomic_write_bytes, excerpt, read_yaml
from pickplace.robot import Robot, resolve_robot

if TYPE_CHECKING:
    from pickplace.calibration.board_spec import BoardSpec

__all__ = [
    "Workcell",
    "Obstacle",
    "Marker",
    "ObjectSpec",
    "Texture",
    "PlaceSpec",
    "TableSpec",
    "load_workcell",
    "resolve_workcell_path",
    "shipped_workcells",
    "copy_workcell",
    "load_moveit_scene",
    "load_moveit_request",
    "make_workcell",
    "temporary_obstacles",
    "obstacle_geometry",
    "DEFAULT_WORKCELL",
]

DEFAULT_WORKCELL = "ur5_table"


# ---------------------------------------------------------------------------------------- specs
@dataclass(frozen=True)
class Obstacle:
    """A fixed collision object, pose in the robot base frame.

    ``size`` is ``[x, y, z]`` for a box, ``[radius, height]`` for a cylinder (axis z), ``[radius]``
    for a sphere and the scale ``[sx, sy, sz]`` for a mesh (``mesh`` is the file).
    """

    name: str
    type: str
    size: tuple[float, ...]
    T_base_obs: NDArray[np.float64]
    mesh: Path | None = None
    color_bgr: tuple[int, int, int] = (140, 140, 140)

    def to_dict(self) -> dict[str, Any]:
        """The obstacle as plain data (``T_base_obs`` (4, 4) as nested lists)."""
        d = {
            "name": self.name,
            "type": self.type,
            "size": list(self.size),
            "T_base_obs": self.T_base_obs.tolist(),
        }
        if self.mesh:
            d["mesh"] = str(self.mesh)
        return d


@dataclass(frozen=True)
class Marker:
    """Calibration marker: inner-corner grid, square size, mount pose on the tool; a chessboard, or a
    ChArUco board (``board``) whose corners are identified by its markers (it may be partly hidden).

    Board frame: x along the columns, y along the rows, z into the board (away from the printed face's
    viewer). A chessboard's origin is its first inner corner; a ChArUco board's is OpenCV's, the outer
    corner of its square grid (so its first inner corner is at ``(square, square)``,
    :attr:`corner_origin`).

    Attributes
    ----------
    cols, rows : int
        Inner corners (a ChArUco board of ``C x R`` squares has ``C - 1 x R - 1``).
    square_m : float
    T_tool_board : ndarray, shape (4, 4)
        Eye-to-hand: the board on the tool.
    margin_m : float
        White border around the squares (drawn by the simulator, used for visibility checks).
    board : BoardSpec, optional
        The ChArUco board (None: a chessboard of ``cols x rows``).
    """

    cols: int
    rows: int
    square_m: float
    T_tool_board: NDArray[np.float64]
    margin_m: float = 0.02
    board: BoardSpec | None = None

    @classmethod
    def from_spec(cls, spec: BoardSpec, T_tool_board: NDArray[np.float64], margin_m: float = 0.02) -> Marker:
        """The marker of a board spec (a ChArUco spec is kept as ``board``)."""
        if spec.square_m is None:
            raise InputError(f"board {spec.text()}: give its square size")
        cols, rows = spec.inner
        board = spec if spec.kind == "charuco" else None
        return cls(cols, rows, float(spec.square_m), np.asarray(T_tool_board, float), margin_m, board)

    @property
    def is_charuco(self) -> bool:
        """True for a ChArUco board."""
        return self.board is not None and self.board.kind == "charuco"

    @property
    def spec(self) -> BoardSpec:
        """The board as a :class:`~pickplace.calibration.board_spec.BoardSpec`."""
        if self.board is not None:
            return self.board
        from pickplace.calibration.board_spec import BoardSpec

        return BoardSpec("chessboard", self.cols, self.rows, self.square_m)

    @property
    def corner_origin(self) -> NDArray[np.float64]:
        """The first inner corner in the board frame (3,): 0 for a chessboard, (square, square, 0) for
        a ChArUco board.
        """
        s = self.square_m if self.is_charuco else 0.0
        return np.array([s, s, 0.0])

    def object_points(self) -> NDArray[np.float64]:
        """Inner-corner positions in the board frame (cols*rows, 3), row-major as OpenCV gives them
        (a ChArUco board: corner ``k`` is its corner id ``k``).
        """
        if self.is_charuco:
            return self.board.object_points()  # type: ignore[union-attr]
        j, i = np.mgrid[0 : self.rows, 0 : self.cols]
        return np.column_stack(
            [i.ravel() * self.square_m, j.ravel() * self.square_m, np.zeros(i.size)]
        ).astype(np.float64)


@dataclass(frozen=True)
class Texture:
    """A texture image on an object's top face, with its physical size (width along the object's x,
    height along the object's -y: the image appears upright seen from above with x to the right).
    """

    image: Path
    size_m: tuple[float, float]


@dataclass(frozen=True)
class ObjectSpec:
    """A pickable object: shape, size, colour, optional texture and grasp options.

    Object frame: origin at the geometric centre, z up out of the top face.
    ``size`` is ``[x, y, z]`` for a box, ``[radius, height]`` for a cylinder.
    HSV ranges use OpenCV's scale (H 0–179, S and V 0–255); ``hsv_lower[0] > hsv_upper[0]`` wraps the
    hue through 0 (red).
    """

    name: str
    shape: str
    size: tuple[float, ...]
    color_bgr: tuple[int, int, int]
    hsv_lower: tuple[int, int, int]
    hsv_upper: tuple[int, int, int]
    texture: Texture | None = None
    grasp_top: bool = True
    grasp_side: bool = False

    @property
    def height(self) -> float:
        """Extent along the object's z axis (m): a box's ``size[2]``, a cylinder's ``size[1]``."""
        return float(self.size[2] if self.shape == "box" else self.size[1])


@dataclass(frozen=True)
class PlaceSpec:
    """A place target: the pose of the placed object's frame in the base frame."""

    name: str
    T_base_place: NDArray[np.float64]


@dataclass(frozen=True)
class TableSpec:
    """Where objects rest: the top face of an obstacle and the region (base-frame x, y) used."""

    obstacle: str
    z_top: float
    x_range: tuple[float, float]
    y_range: tuple[float, float]


@dataclass
class Workcell:
    """A loaded workcell, everything in the robot base frame."""

    name: str
    path: Path | None
    robot: Robot
    T_world_base: NDArray[np.float64]
    home: NDArray[np.float64]
    obstacles: list[Obstacle]
    stereo: StereoRig | None
    T_base_cam: NDArray[np.float64] | None
    marker: Marker | None
    objects: list[ObjectSpec]
    places: list[PlaceSpec]
    table: TableSpec | None
    gripper: dict[str, Any] = field(default_factory=dict)
    raw: dict[str, Any] = field(default_factory=dict, repr=False)

    def object(self, name: str) -> ObjectSpec:
        """The object named ``name``; InputError (listing the known ones) when there is none."""
        for o in self.objects:
            if o.name == name:
                return o
        raise InputError(
            f"workcell {self.name}: no object '{name}' "
            f"(objects: {', '.join(o.name for o in self.objects) or 'none'})"
        )

    def place(self, name: str) -> PlaceSpec:
        """The place target named ``name``; InputError (listing the known ones) when there is none."""
        for p in self.places:
            if p.name == name:
                return p
        raise InputError(
            f"workcell {self.name}: no place target '{name}' "
            f"(places: {', '.join(p.name for p in self.places) or 'none'})"
        )

    def replace_obstacles(self, obstacles: list[Obstacle]) -> None:
        """Swap the world obstacles (e.g. for a MoveIt scene), rebuilding the collision world."""
        for o in self.obstacles:
            self.robot.remove_geometry(o.name)
        self.obstacles = []
        for o in obstacles:
            self.add_obstacle(o)

    def add_obstacle(self, o: Obstacle) -> None:
        """Add an obstacle to the workcell and to its robot's collision world."""
        self.robot.add_geometry(o.name, obstacle_geometry(o), o.T_base_obs)
        self.obstacles.append(o)

    def hash(self) -> str:
        """A hash of everything that decides whether a configuration or a motion is valid.

        Robot files, planning joints, joint limits, tool frame, every collision geometry in the model
        (links, tool and gripper geometry, attached objects, obstacles: shape, size, placement, parent)
        and the set of pairs checked (SRDF-disabled pairs, touch links). A roadmap whose hash differs
        is re-checked before any of its answers is used.
        """
        h = hashlib.sha256(self.robot_hash().encode())
        r = self.robot
        h.update(np.round(np.concatenate([r.lower, r.upper]), 9).tobytes())
        cm = r.collision_model
        for go in cm.geometryObjects:
            h.update(json.dumps([go.name, int(go.parentJoint), int(go.parentFrame)]).encode())
            h.update(np.round(go.placement.homogeneous, 9).tobytes())
            h.update(_geometry_signature(go).encode())
        names = [g.name for g in cm.geometryObjects]
        pairs = sorted(sorted((names[p.first], names[p.second])) for p in cm.collisionPairs)
        h.update(json.dumps(pairs).encode())
        h.update(json.dumps(self.gripper, sort_keys=True, default=str).encode())  # touch links
        for o in sorted(self.obstacles, key=lambda o: o.name):
            h.update(json.dumps([o.name, o.type, [round(s, 9) for s in o.size]]).encode())
            h.update(np.round(o.T_base_obs, 9).tobytes())
        return h.hexdigest()[:16]

    def robot_hash(self) -> str:
        """A hash of the robot alone (files, joints, tool), without the obstacles."""
        h = hashlib.sha256()
        src = self.robot.source
        h.update(Path(src.urdf).read_bytes())
        h.update(json.dumps(self.robot.joint_names).encode())
        h.update(np.round(self.robot.T_link_tool, 9).tobytes())
        return h.hexdigest()[:16]


def _geometry_signature(go: Any) -> str:
    """Shape and size of one collision geometry, as text (primitives by their parameters, meshes by
    file, scale and size).
    """
    g = go.geometry
    parts = [type(g).__name__]
    for attr in ("halfSide", "radius", "halfLength", "num_vertices", "num_tris"):
        v = getattr(g, attr, None)
        if v is not None:
            parts.append(f"{attr}={np.round(np.asarray(v, dtype=float), 9).tolist()}")
    if getattr(go, "meshPath", ""):
        parts.append(f"mesh={go.meshPath}@{np.round(np.asarray(go.meshScale, dtype=float), 9).tolist()}")
    return ";".join(parts)


def _parse_marker_board(ctx: Any, m: dict, T_tool_board: NDArray, margin_m: float) -> Marker:
    """``marker: {board: SPEC, ...}``: a board spec string (ChArUco, or chessboard:COLSxROWS:SQUARE)."""
    from pickplace.calibration.board_spec import parse_board_spec

    both = sorted({"cols", "rows", "square_m"} & set(m))
    if both:
        raise ctx.err(f"marker.{both[0]}", "give `board: SPEC` or cols, rows and square_m, not both")
    if not isinstance(m["board"], str):
        raise ctx.err("marker.board", f"expected a board spec string, got {excerpt(m['board'])}")
    try:
        spec = parse_board_spec(m["board"])
    except InputError as e:
        raise ctx.err("marker.board", str(e)) from None
    if spec.square_m is None:
        raise ctx.err("marker.board", f"'{m['board']}' has no square size (chessboard:COLSxROWS:SQUARE_M)")
    return Marker.from_spec(spec, T_tool_board, margin_m)


# ----------------------------------------------------------------------------- parsing helpers
class _Ctx:
    def __init__(self, path: Path | None) -> None:
        self.path = path
        self.base = path.parent if path else Path.cwd()

    def err(self, where: str, msg: str) -> InputError:
        return InputError(f"{self.path or '<workcell>'}: {where}: {msg}")

    def keys(self, d: Any, where: str, allowed: set[str], required: set[str] = frozenset()) -> dict:
        if not isinstance(d, dict):
            raise self.err(where, f"expected a mapping, got {type(d).__name__}")
        unknown = sorted(set(d) - allowed)
        if unknown:
            raise self.err(where, f"unknown key '{unknown[0]}' (allowed: {', '.join(sorted(allowed))})")
        missing = sorted(required - set(d))
        if missing:
            raise self.err(where, f"missing key '{missing[0]}'")
        return d

    def vec(self, v: Any, where: str, n: int | None = None) -> NDArray[np.float64]:
        try:
            a = np.asarray(v, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise self.err(where, f"expected a list of numbers, got {excerpt(v)}") from None
        if n is not None and a.size != n:
            raise self.err(where, f"expected {n} numbers, got {a.size}")
        if not np.all(np.isfinite(a)):
            raise self.err(where, "numbers must be finite")
        return a

    def transform(self, v: Any, where: str) -> NDArray[np.float64]:
        try:
            return as_transform(self.vec(v, where, 16).reshape(4, 4), "the matrix")
        except ValueError as e:
            raise self.err(where, f"{e}; write a rigid transform (or use xyz + rpy_deg)") from None

    def whole(self, v: Any, where: str, lo: int = 1) -> int:
        """A whole number >= ``lo`` (``8.5`` or ``"eight"`` is an error, not 8)."""
        if isinstance(v, bool) or not isinstance(v, int | float) or v != int(v) or not np.isfinite(v):
            raise self.err(where, f"expected a whole number, got {excerpt(v)}")
        if int(v) < lo:
            raise self.err(where, f"must be at least {lo}, got {int(v)}")
        return int(v)

    def pos(self, v: Any, where: str) -> float:
        a = self.vec([v], where, 1)[0]
        if a <= 0:
            raise self.err(where, f"must be positive, got {a}")
        return float(a)

    def file(self, v: Any, where: str) -> Path:
        p = Path(str(v))
        if not p.is_absolute():
            p = self.base / p
        if not p.is_file():
            raise self.err(where, f"file not found: {p}")
        return p

    def pose(self, d: Any, where: str) -> NDArray[np.float64]:
        """A pose: {xyz, rpy_deg | rpy | quat_xyzw} or {look_at: {eye, target, up}} or {matrix}."""
        if d is None:
            return np.eye(4)
        if isinstance(d, list):
            return self.transform(d, where)
        if "rpy" in d:
            raise self.err(f"{where}.rpy", "write the angles in degrees as rpy_deg: [roll, pitch, yaw]")
        self.keys(d, where, {"xyz", "rpy_deg", "quat_xyzw", "matrix", "look_at"})
        if "matrix" in d:
            return self.transform(d["matrix"], f"{where}.matrix")
        if "look_at" in d:
            la = self.keys(d["look_at"], f"{where}.look_at", {"eye", "target", "up"}, {"eye", "target"})
            try:
                return look_at(
                    self.vec(la["eye"], f"{where}.look_at.eye", 3),
                    self.vec(la["target"], f"{where}.look_at.target", 3),
                    self.vec(la.get("up", [0, 0, 1]), f"{where}.look_at.up", 3),
                )
            except ValueError as e:
                raise self.err(where, str(e)) from None
        rot = [k for k in ("rpy_deg", "quat_xyzw") if k in d]
        if len(rot) > 1:
            raise self.err(where, f"give one of rpy_deg, quat_xyzw, not {rot}")
        R = np.eye(3)
        if "rpy_deg" in d:
            R = rpy_to_R(np.radians(self.vec(d["rpy_deg"], f"{where}.rpy_deg", 3)))
        elif "quat_xyzw" in d:
            try:
                R = quat_xyzw_to_R(self.vec(d["quat_xyzw"], f"{where}.quat_xyzw", 4))
            except ValueError as e:
                raise self.err(where, str(e)) from None
        return make_T(R, self.vec(d.get("xyz", [0, 0, 0]), f"{where}.xyz", 3))


def obstacle_geometry(o: Obstacle):
    """The coal collision geometry of an obstacle."""
    if o.type == "box":
        return coal.Box(*o.size)
    if o.type == "cylinder":
        return coal.Cylinder(o.size[0], o.size[1])
    if o.type == "sphere":
        return coal.Sphere(o.size[0])
    if o.type == "mesh":
        loader = coal.MeshLoader()
        try:
            return loader.load(str(o.mesh), np.asarray(o.size, dtype=float))
        except Exception as e:
            raise InputError(f"{o.mesh}: cannot load mesh for obstacle '{o.name}': {e}") from None
    raise InputError(f"obstacle '{o.name}': unknown type '{o.type}'")


def _parse_obstacle(ctx: _Ctx, d: Any, where: str, T_base_world: NDArray) -> Obstacle:
    d = ctx.keys(
        d,
        where,
        {"name", "type", "size", "radius", "height", "file", "scale", "pose", "color_bgr"},
        {"name", "type"},
    )
    t = d["type"]
    mesh = None
    if t == "box":
        size = tuple(ctx.vec(d.get("size"), f"{where}.size", 3))
        if min(size) <= 0:
            raise ctx.err(f"{where}.size", "box sizes must be positive")
    elif t == "cylinder":
        size = (ctx.pos(d.get("radius"), f"{where}.radius"), ctx.pos(d.get("height"), f"{where}.height"))
    elif t == "sphere":
        size = (ctx.pos(d.get("radius"), f"{where}.radius"),)
    elif t == "mesh":
        mesh = ctx.file(d.get("file"), f"{where}.file")
        size = tuple(ctx.vec(d.get("scale", [1, 1, 1]), f"{where}.scale", 3))
    else:
        raise ctx.err(f"{where}.type", f"unknown obstacle type '{t}' (box, cylinder, sphere, mesh)")
    color = tuple(int(c) for c in ctx.vec(d.get("color_bgr", [140, 140, 140]), f"{where}.color_bgr", 3))
    o = Obstacle(
        str(d["name"]),
        t,
        tuple(float(s) for s in size),
        T_base_world @ ctx.pose(d.get("pose"), f"{where}.pose"),
        mesh,
        color,
    )
    if t == "mesh":
        try:
            obstacle_geometry(o)
        except InputError as e:
            raise ctx.err(f"{where}.file", str(e)) from None
    return o


def _parse_camera(ctx: _Ctx, d: Any, where: str, size: tuple[int, int]) -> Camera:
    d = ctx.keys(d, where, {"fx", "fy", "cx", "cy", "dist"}, {"fx", "fy"})
    return Camera.from_intrinsics(
        ctx.pos(d["fx"], f"{where}.fx"),
        ctx.pos(d["fy"], f"{where}.fy"),
        float(d.get("cx", (size[0] - 1) / 2)),
        float(d.get("cy", (size[1] - 1) / 2)),
        ctx.vec(d.get("dist", [0, 0, 0, 0, 0]), f"{where}.dist", 5),
        size,
    )


def _parse_stereo(ctx: _Ctx, d: Any, T_base_world: NDArray) -> tuple[StereoRig, NDArray]:
    d = ctx.keys(
        d,
        "stereo",
        {"image_size", "left", "right", "baseline_m", "right_rpy_deg", "pose"},
        {"image_size", "left", "baseline_m", "pose"},
    )
    if not isinstance(d["image_size"], list) or len(d["image_size"]) != 2:
        raise ctx.err(
            "stereo.image_size", f"expected [width, height] in pixels, got {excerpt(d['image_size'])}"
        )
    size = (
        ctx.whole(d["image_size"][0], "stereo.image_size"),
        ctx.whole(d["image_size"][1], "stereo.image_size"),
    )
    left = _parse_camera(ctx, d["left"], "stereo.left", size)
    right = _parse_camera(ctx, d.get("right", d["left"]), "stereo.right", size)
    b = ctx.pos(d["baseline_m"], "stereo.baseline_m")
    R = rpy_to_R(np.radians(ctx.vec(d.get("right_rpy_deg", [0, 0, 0]), "stereo.right_rpy_deg", 3))).T
    # right camera centre at +b along the left camera's x axis: x_r = R (x_l - C)
    T = -R @ np.array([b, 0.0, 0.0])
    T_base_cam = T_base_world @ ctx.pose(d["pose"], "stereo.pose")
    return StereoRig(left, right, R, T), T_base_cam


def _parse_object(ctx: _Ctx, d: Any, where: str) -> ObjectSpec:
    d = ctx.keys(
        d,
        where,
        {"name", "shape", "size", "radius", "height", "color_bgr", "hsv", "texture", "grasp"},
        {"name", "shape", "color_bgr", "hsv"},
    )
    shape = d["shape"]
    if shape == "box":
        size = tuple(float(s) for s in ctx.vec(d.get("size"), f"{where}.size", 3))
        if min(size) <= 0:
            raise ctx.err(f"{where}.size", "sizes must be positive")
    elif shape == "cylinder":
        size = (ctx.pos(d.get("radius"), f"{where}.radius"), ctx.pos(d.get("height"), f"{where}.height"))
    else:
        raise ctx.err(f"{where}.shape", f"unknown shape '{shape}' (box, cylinder)")
    hsv = ctx.keys(d["hsv"], f"{where}.hsv", {"lower", "upper"}, {"lower", "upper"})
    lo = tuple(int(v) for v in ctx.vec(hsv["lower"], f"{where}.hsv.lower", 3))
    hi = tuple(int(v) for v in ctx.vec(hsv["upper"], f"{where}.hsv.upper", 3))
    for v, name in ((lo, "lower"), (hi, "upper")):
        if not (0 <= v[0] <= 179 and 0 <= v[1] <= 255 and 0 <= v[2] <= 255):
            raise ctx.err(f"{where}.hsv.{name}", "H must be 0-179, S and V 0-255 (OpenCV's scale)")
    tex = None
    if d.get("texture") is not None:
        t = ctx.keys(d["texture"], f"{where}.texture", {"image", "size_m"}, {"image", "size_m"})
        tsz = ctx.vec(t["size_m"], f"{where}.texture.size_m", 2)
        if min(tsz) <= 0:
            raise ctx.err(f"{where}.texture.size_m", "the texture needs a positive physical size")
        tex = Texture(ctx.file(t["image"], f"{where}.texture.image"), (float(tsz[0]), float(tsz[1])))
    g = ctx.keys(d.get("grasp", {}) or {}, f"{where}.grasp", {"top", "side"})
    color = tuple(int(c) for c in ctx.vec(d["color_bgr"], f"{where}.color_bgr", 3))
    return ObjectSpec(
        str(d["name"]),
        shape,
        size,
        color,
        lo,
        hi,
        tex,
        bool(g.get("top", True)),
        bool(g.get("side", shape == "cylinder")),
    )


def shipped_workcells() -> dict[str, Path]:
    """Workcells shipped with pickplace, by name."""
    root = Path(str(resources.files("pickplace.workcells")))
    return {p.stem: p for p in sorted(root.glob("*.yaml"))}


def resolve_workcell_path(name_or_path: str | Path | None) -> Path:
    """A workcell file from a shipped name (``ur5_table``) or a path; default ``ur5_table``."""
    if name_or_path is None:
        name_or_path = DEFAULT_WORKCELL
    shipped = shipped_workcells()
    if str(name_or_path) in shipped:
        return shipped[str(name_or_path)]
    p = Path(name_or_path)
    if p.is_file():
        return p
    raise InputError(f"{p}: workcell not found (shipped workcells: {', '.join(shipped)})")


def load_workcell(
    name_or_path: str | Path | None = None,
    check_home: bool = True,
    robot_override: str | None = None,
    tool_link_override: str | None = None,
) -> Workcell:
    """Load a workcell YAML (a shipped name or a path) into a :class:`Workcell`.

    Raises
    ------
    InputError
        With the file and the field, for unknown keys, missing files, bad values, an unknown robot,
        and (``check_home``) a home configuration outside the limits or in collision.
    """
    path = resolve_workcell_path(name_or_path)
    ctx = _Ctx(path)
    raw = read_yaml(path)
    top = {"name", "robot", "obstacles", "stereo", "marker", "table", "objects", "places", "notes"}
    ctx.keys(raw, "top level", top, {"robot"})
    r = ctx.keys(
        raw["robot"],
        "robot",
        {
            "name",
            "urdf",
            "srdf",
            "package_dirs",
            "joints",
            "base_pose",
            "tool",
            "home",
            "gripper",
            "limits_deg",
        },
    )
    limits = {}
    for jn, v in (
        ctx.keys(
            r.get("limits_deg", {}) or {},
            "robot.limits_deg",
            set(map(str, (r.get("limits_deg") or {}).keys())),
        )
    ).items():
        lim = np.radians(ctx.vec(v, f"robot.limits_deg.{jn}", 2))
        limits[str(jn)] = (float(lim[0]), float(lim[1]))
    if ("name" in r) == ("urdf" in r) and robot_override is None:
        raise ctx.err("robot", "give either 'name' (ur5, panda, lab6r, ...) or 'urdf'")
    try:
        if robot_override is not None:
            src = resolve_robot(robot_override)
        elif "urdf" in r:
            urdf = ctx.file(r["urdf"], "robot.urdf")
            srdf = ctx.file(r["srdf"], "robot.srdf") if r.get("srdf") else None
            dirs = tuple(ctx.base / Path(p) for p in r.get("package_dirs", []))
            src = resolve_robot(str(urdf), srdf, dirs)
        else:
            src = resolve_robot(str(r["name"]))
    except InputError as e:
        raise ctx.err("robot", str(e)) from None
    tool = ctx.keys(r.get("tool", {}) or {}, "robot.tool", {"link", "offset", "collision"})
    T_link_tool = ctx.pose(tool.get("offset"), "robot.tool.offset")
    if robot_override is not None:
        # another robot: the workcell's tool, gripper geometry and limits belong to its own robot
        tool, T_link_tool, limits = {}, np.eye(4), {}
    try:
        robot = Robot(
            src,
            joints=r.get("joints"),
            tool_link=tool_link_override or tool.get("link"),
            T_link_tool=T_link_tool,
            name=str(r.get("name", Path(src.urdf).stem)),
            limits=limits,
        )
    except InputError as e:
        raise ctx.err("robot", str(e)) from None
    T_world_base = ctx.pose(r.get("base_pose"), "robot.base_pose")
    T_base_world = invert(T_world_base)
    if "home" in r:
        h = r["home"]
        if isinstance(h, dict):
            missing = [j for j in robot.joint_names if j not in h]
            if missing or set(h) - set(robot.joint_names):
                raise ctx.err("robot.home", f"needs exactly the joints {robot.joint_names}")
            home = np.array([float(h[j]) for j in robot.joint_names])
        else:
            home = ctx.vec(h, "robot.home", robot.nq)
    else:
        home = np.clip(np.zeros(robot.nq), robot.lower, robot.upper)
    gripper = ctx.keys(
        r.get("gripper", {}) or {}, "robot.gripper", {"max_opening_m", "touch_links", "finger_depth_m"}
    )
    obstacles = []
    names: set[str] = set()
    for i, od in enumerate(raw.get("obstacles", []) or []):
        o = _parse_obstacle(ctx, od, f"obstacles[{i}]", T_base_world)
        if o.name in names:
            raise ctx.err(f"obstacles[{i}].name", f"duplicate name '{o.name}'")
        names.add(o.name)
        obstacles.append(o)
    stereo = T_base_cam = None
    if raw.get("stereo") is not None:
        stereo, T_base_cam = _parse_stereo(ctx, raw["stereo"], T_base_world)
    marker = None
    if raw.get("marker") is not None:
        m = ctx.keys(
            raw["marker"], "marker", {"cols", "rows", "square_m", "T_tool_board", "margin_m", "board"}
        )
        T_tb = ctx.pose(m.get("T_tool_board"), "marker.T_tool_board")
        margin = float(ctx.vec([m.get("margin_m", 0.02)], "marker.margin_m", 1)[0])
        if m.get("board") is not None:
            marker = _parse_marker_board(ctx, m, T_tb, margin)
        else:
            ctx.keys(m, "marker", set(m), {"cols", "rows", "square_m"})
            cols, rows = ctx.whole(m["cols"], "marker.cols", 3), ctx.whole(m["rows"], "marker.rows", 3)
            marker = Marker(cols, rows, ctx.pos(m["square_m"], "marker.square_m"), T_tb, margin)
    objects = []
    for i, od in enumerate(raw.get("objects", []) or []):
        ob = _parse_object(ctx, od, f"objects[{i}]")
        if any(o.name == ob.name for o in objects):
            raise ctx.err(f"objects[{i}].name", f"duplicate name '{ob.name}'")
        objects.append(ob)
    places = []
    for i, pd in enumerate(raw.get("places", []) or []):
        pd = ctx.keys(pd, f"places[{i}]", {"name", "pose"}, {"name", "pose"})
        places.append(PlaceSpec(str(pd["name"]), T_base_world @ ctx.pose(pd["pose"], f"places[{i}].pose")))
    table = None
    if raw.get("table") is not None:
        t = ctx.keys(raw["table"], "table", {"obstacle", "region_x", "region_y"}, {"obstacle"})
        obs = {o.name: o for o in obstacles}
        if t["obstacle"] not in obs or obs[t["obstacle"]].type != "box":
            raise ctx.err("table.obstacle", f"'{t['obstacle']}' is not a box obstacle of this workcell")
        tb = obs[t["obstacle"]]
        z_top = float(tb.T_base_obs[2, 3] + tb.size[2] / 2)
        cx, cy = tb.T_base_obs[0, 3], tb.T_base_obs[1, 3]
        hx, hy = tb.size[0] / 2, tb.size[1] / 2
        xr = tuple(ctx.vec(t.get("region_x", [cx - hx, cx + hx]), "table.region_x", 2))
        yr = tuple(ctx.vec(t.get("region_y", [cy - hy, cy + hy]), "table.region_y", 2))
        table = TableSpec(tb.name, z_top, (float(xr[0]), float(xr[1])), (float(yr[0]), float(yr[1])))
    for i, gd in enumerate(tool.get("collision", []) or []):
        # tool geometry (gripper body, fingers): poses in the tool frame, attached to the tool
        g = _parse_obstacle(ctx, {"name": f"tool_{i}", **gd}, f"robot.tool.collision[{i}]", np.eye(4))
        robot.add_geometry(
            f"tool_{i}",
            obstacle_geometry(g),
            g.T_base_obs,
            parent="tool",
            touch_links=tuple(gripper.get("touch_links", [])),
        )
    wc = Workcell(
        str(raw.get("name", path.stem)),
        path,
        robot,
        T_world_base,
        home,
        [],
        stereo,
        T_base_cam,
        marker,
        objects,
        places,
        table,
        gripper,
        raw,
    )
    for o in obstacles:
        wc.add_obstacle(o)
    if check_home:
        bad = robot.limit_violations(home)
        if bad:
            raise ctx.err("robot.home", f"outside the joint limits: {'; '.join(bad)}")
        pairs = robot.colliding_pairs(home)
        if pairs:
            raise ctx.err("robot.home", "in collision: " + ", ".join(f"{a}-{b}" for a, b in pairs[:4]))
    return wc


@contextlib.contextmanager
def temporary_obstacles(robot: Robot, obstacles: Sequence[Obstacle]) -> Iterator[None]:
    """Add ``obstacles`` to the robot's collision world for the duration of a ``with`` block."""
    added = []
    try:
        for o in obstacles:
            robot.add_geometry(o.name, obstacle_geometry(o), o.T_base_obs)
            added.append(o.name)
        yield
    finally:
        for n in added:
            robot.remove_geometry(n)


def make_workcell(
    robot: Robot, obstacles: list[Obstacle] | None = None, name: str = "scene", home: NDArray | None = None
) -> Workcell:
    """A workcell from a robot and obstacles alone (no cameras, objects or places), e.g. for a
    MoveIt scene: ``make_workcell(Robot(resolve_robot(urdf)), load_moveit_scene(scene))``.
    """
    q0 = np.clip(np.zeros(robot.nq), robot.lower, robot.upper) if home is None else np.asarray(home, float)
    wc = Workcell(name, None, robot, np.eye(4), q0, [], None, None, None, [], [], None)
    for o in obstacles or []:
        wc.add_obstacle(o)
    return wc


# ----------------------------------------------------------------------------------- MoveIt scenes
def load_moveit_scene(path: str | Path, T_base_world: NDArray | None = None) -> list[Obstacle]:
    """Obstacles of a MoveIt planning-scene YAML (``world.collision_objects``), in the base frame.

    Handles the traps of MotionBenchMaker scenes: quaternions are ``[x, y, z, w]``; an object's pose
    composes with each primitive's pose (``pose @ primitive_poses[i]``); a cylinder's ``dimensions``
    are ``[height, radius]``. Supported primitives: box, cylinder, sphere.
    """
    path = Path(path)
    raw = read_yaml(path)
    T_bw = np.eye(4) if T_base_world is None else np.asarray(T_base_world, float)
    try:
        objs = (raw.get("world") or {}).get("collision_objects") or []
    except AttributeError:
        raise InputError(f"{path}: not a MoveIt planning scene (no world.collision_objects)") from None

    def numbers(v: Any, where: str, n: int | None = None) -> list[float]:
        try:
            a = np.asarray(v, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise InputError(f"{path}: {where}: expected numbers, got {excerpt(v)}") from None
        if n is not None and a.size != n:
            raise InputError(f"{path}: {where}: expected {n} numbers, got {a.size}")
        if not np.isfinite(a).all():
            raise InputError(f"{path}: {where}: numbers must be finite, got {excerpt(a.tolist())}")
        return a.tolist()

    def pose(p: Any, where: str) -> NDArray:
        if not isinstance(p, dict):
            raise InputError(f"{path}: {where}: expected a pose mapping, got {excerpt(p)}")
        pos = numbers(p.get("position", [0, 0, 0]), f"{where}.position", 3)
        q = numbers(p.get("orientation", [0, 0, 0, 1]), f"{where}.orientation", 4)
        try:
            return make_T(quat_xyzw_to_R(q), pos)
        except ValueError as e:
            raise InputError(f"{path}: {where}: bad orientation: {e}") from None

    out = []
    if not isinstance(objs, list):
        raise InputError(f"{path}: world.collision_objects must be a list")
    for i, o in enumerate(objs):
        if not isinstance(o, dict):
            raise InputError(f"{path}: collision_objects[{i}]: expected a mapping, got {excerpt(o)}")
        oid = str(o.get("id", f"object{i}"))
        T_obj = pose(o.get("pose", {}) or {}, f"collision_objects[{i}].pose")
        prims = o.get("primitives", []) or []
        pposes = o.get("primitive_poses", []) or [{}] * len(prims)
        if o.get("meshes"):
            raise InputError(f"{path}: collision_objects[{i}] '{oid}': mesh objects are not supported")
        for k, (pr, pp) in enumerate(zip(prims, pposes, strict=False)):
            t = str(pr.get("type", "")).lower()
            if not isinstance(pr, dict):
                raise InputError(f"{path}: collision_objects[{i}].primitives[{k}]: expected a mapping")
            dims = numbers(pr.get("dimensions", []), f"collision_objects[{i}].primitives[{k}].dimensions")
            if any(v <= 0 for v in dims):
                raise InputError(
                    f"{path}: collision_objects[{i}] '{oid}': dimensions must be positive, got {dims}"
                )
            T = T_bw @ T_obj @ pose(pp, f"collision_objects[{i}].primitive_poses[{k}]")
            name = oid if len(prims) == 1 else f"{oid}_{k}"
            if t == "box" and len(dims) == 3:
                out.append(Obstacle(name, "box", tuple(dims), T))
            elif t == "cylinder" and len(dims) >= 2:
                out.append(Obstacle(name, "cylinder", (dims[1], dims[0]), T))  # [height, radius]
            elif t == "sphere" and len(dims) >= 1:
                out.append(Obstacle(name, "sphere", (dims[0],), T))
            else:
                raise InputError(f"{path}: collision_objects[{i}] '{oid}': unsupported primitive {t} {dims}")
    return out


def load_moveit_request(path: str | Path, joint_names: list[str]) -> tuple[NDArray, NDArray]:
    """Start and goal joint vectors (in ``joint_names`` order) of a MoveIt motion-plan request YAML.

    Joints the request names that are not in ``joint_names`` (e.g. gripper joints) are ignored.
    """
    path = Path(path)
    raw = read_yaml(path)
    try:
        js = raw["start_state"]["joint_state"]
        start_map = dict(zip(js["name"], js["position"], strict=True))
        goal_map = {c["joint_name"]: c["position"] for c in raw["goal_constraints"][0]["joint_constraints"]}
    except (KeyError, TypeError, IndexError, ValueError) as e:
        raise InputError(f"{path}: not a MoveIt motion-plan request ({e})") from None
    missing = [j for j in joint_names if j not in start_map or j not in goal_map]
    if missing:
        raise InputError(f"{path}: the request does not give joints {missing}")
    out = []
    for what, m in (("start_state", start_map), ("goal_constraints", goal_map)):
        try:
            q = np.array([float(m[j]) for j in joint_names])
        except (TypeError, ValueError):
            raise InputError(f"{path}: {what}: joint positions must be numbers, got {excerpt(m)}") from None
        if not np.isfinite(q).all():
            raise InputError(f"{path}: {what}: joint positions must be finite, got {excerpt(q.tolist())}")
        out.append(q)
    return out[0], out[1]


def _relative_references(raw: Any) -> list[str]:
    """The relative file and folder paths a workcell YAML refers to (textures, meshes, robot files)."""
    refs: list[str] = []
    robot = raw.get("robot") if isinstance(raw, dict) else None
    if isinstance(robot, dict):
        refs += [str(robot[k]) for k in ("urdf", "srdf") if robot.get(k)]
        refs += [str(p) for p in robot.get("package_dirs") or []]
    for o in (raw.get("obstacles") or []) if isinstance(raw, dict) else []:
        if isinstance(o, dict) and o.get("file"):
            refs.append(str(o["file"]))
    for o in (raw.get("objects") or []) if isinstance(raw, dict) else []:
        tex = o.get("texture") if isinstance(o, dict) else None
        if isinstance(tex, dict) and tex.get("image"):
            refs.append(str(tex["image"]))
    return [r for r in refs if not Path(r).is_absolute()]


def copy_workcell(name_or_path: str | Path, dest: str | Path, overwrite: bool = False) -> Path:
    """Copy a workcell (a shipped name or a path) and the files it refers to, for editing.

    Parameters
    ----------
    name_or_path : str or Path
        A shipped workcell name (``ur5_table``) or a workcell YAML path.
    dest : str or Path
        A folder (the YAML keeps its file name there) or a ``.yaml`` path.
    overwrite : bool
        Replace files that already exist at the destination; by default that is an error.

    Returns
    -------
    Path
        The copied YAML, checked by loading it. Its comments are kept (the text is copied as it is), and
        relative references (textures, meshes, robot files) are copied beside it at the same relative paths.
    """
    src = resolve_workcell_path(name_or_path)
    raw = read_yaml(src)
    dest = Path(dest)
    out = dest if dest.suffix in (".yaml", ".yml") else dest / src.name
    copies: list[tuple[Path, Path]] = [(src, out)]
    for ref in _relative_references(raw):
        s, d = (src.parent / ref).resolve(), (out.parent / ref).resolve()
        if not s.exists():
            raise InputError(f"{src}: refers to '{ref}', which does not exist")
        if not d.is_relative_to(out.parent.resolve()):
            raise InputError(f"{src}: '{ref}' lies outside the workcell's folder; copy it by hand")
        copies.append((s, d))
    clashes = [str(d) for _, d in copies if d.exists()]
    if clashes and not overwrite:
        raise InputError(f"{clashes[0]} exists already: choose another destination or pass overwrite")
    for s, d in copies:
        if s.is_dir():
            shutil.copytree(s, d, dirs_exist_ok=True)
        else:
            atomic_write_bytes(d, s.read_bytes())
    load_workcell(out, check_home=False)
    return out
