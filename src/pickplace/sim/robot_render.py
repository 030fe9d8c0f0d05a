"""The robot in the images: its collision geometry (links and tool geometry) as render primitives.

:class:`RobotDrawing` reads the robot's collision model once (boxes, cylinders, spheres, capsules, convex
and triangle meshes from the URDF and the workcell's tool geometry) and places it at a configuration
(:meth:`RobotDrawing.prims`) or, without joints, only the tool geometry at a tool pose
(:meth:`RobotDrawing.tool_prims`). Every primitive carries the ident :data:`ROBOT_IDENT`, so the
renderer's id buffer tells the robot's pixels apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pickplace.geometry import invert, make_T
from pickplace.sim.render import BoxPrim, CylinderPrim, MeshPrim, SpherePrim

__all__ = ["ROBOT_IDENT", "LINK_BGR", "TOOL_BGR", "RobotDrawing", "robot_drawing"]

#: Id-buffer label of the robot's pixels (the objects of a scene use 1, 2, ...).
ROBOT_IDENT = 32000
#: Colours of the links (a light grey-blue, as a UR's) and of the tool geometry (dark grey).
LINK_BGR = (190, 184, 176)
TOOL_BGR = (62, 62, 66)

# geometry the session simulator attaches for collision checking only (drawn as the board instead)
_SKIP = ("sim_marker_board",)
_MAX_MESH_FACES = 1500  # a link mesh with more triangles is drawn as its convex hull


@dataclass(frozen=True)
class _Part:
    """One drawable piece of a geometry: ``kind`` box | cylinder | sphere | mesh, pose in the
    geometry's frame, its sizes and (a mesh) vertices and faces.
    """

    kind: str
    T_geom_part: NDArray[np.float64]
    dims: tuple[float, ...] = ()
    vertices: NDArray[np.float64] | None = None
    faces: NDArray[np.int64] | None = None


def _hull(points: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    from scipy.spatial import ConvexHull

    h = ConvexHull(points)
    return points[h.vertices], np.searchsorted(h.vertices, h.simplices).astype(np.int64)


def _parts_of(geometry) -> list[_Part]:
    """The drawable pieces of a coal shape (an unknown shape: none)."""
    eye = np.eye(4)
    name = type(geometry).__name__
    if name == "Box":
        return [_Part("box", eye, tuple(float(v) for v in 2 * np.asarray(geometry.halfSide)))]
    if name == "Cylinder":
        return [_Part("cylinder", eye, (float(geometry.radius), 2 * float(geometry.halfLength)))]
    if name == "Sphere":
        return [_Part("sphere", eye, (float(geometry.radius),))]
    if name == "Capsule":
        r, hl = float(geometry.radius), float(geometry.halfLength)
        return [
            _Part("cylinder", eye, (r, 2 * hl)),
            _Part("sphere", make_T(np.eye(3), [0.0, 0.0, hl]), (r,)),
            _Part("sphere", make_T(np.eye(3), [0.0, 0.0, -hl]), (r,)),
        ]
    if hasattr(geometry, "num_tris") and hasattr(geometry, "vertices"):
        V = np.asarray(geometry.vertices(), np.float64).reshape(-1, 3)
        tris = (geometry.tri_indices(i) for i in range(geometry.num_tris))
        F = np.array([(t[0], t[1], t[2]) for t in tris], np.int64).reshape(-1, 3)
        if len(F) > _MAX_MESH_FACES and len(V) >= 4:
            V, F = _hull(V)
        return [_Part("mesh", eye, (), V, F)] if len(F) else []
    if hasattr(geometry, "points"):  # coal.Convex and friends: draw the hull of the points
        V = np.asarray(geometry.points(), np.float64).reshape(-1, 3)
        if len(V) >= 4:
            V, F = _hull(V)
            return [_Part("mesh", eye, (), V, F)]
    return []


def _prim(part: _Part, T_base_geom: NDArray[np.float64], color: tuple[int, int, int], ident: int):
    T = T_base_geom @ part.T_geom_part
    if part.kind == "box":
        return BoxPrim(T, part.dims, color, ident=ident)  # type: ignore[arg-type]
    if part.kind == "cylinder":
        return CylinderPrim(T, part.dims[0], part.dims[1], color, ident=ident)
    if part.kind == "sphere":
        return SpherePrim(T, part.dims[0], color, ident=ident)
    return MeshPrim(T, part.vertices, part.faces, color, ident=ident)


class RobotDrawing:
    """The robot's collision geometry, ready to be posed and rendered.

    Parameters
    ----------
    robot : Robot
        Its collision model gives the link geometry and the geometry attached to the tool (the
        workcell's gripper); world obstacles are not part of the drawing.
    link_bgr, tool_bgr : tuple of int
        Colours of the links and of the tool geometry.
    ident : int
        Id-buffer label of every primitive.
    """

    def __init__(
        self,
        robot,
        link_bgr: tuple[int, int, int] = LINK_BGR,
        tool_bgr: tuple[int, int, int] = TOOL_BGR,
        ident: int = ROBOT_IDENT,
    ) -> None:
        self.robot = robot
        self.ident = int(ident)
        links = robot._robot_geom_names
        self._geoms: list[tuple[str, bool, list[_Part], tuple[int, int, int]]] = []
        for g in robot.collision_model.geometryObjects:
            is_link = g.name in links
            if g.name in _SKIP or not (is_link or g.parentJoint != 0):
                continue
            parts = _parts_of(g.geometry)
            if parts:
                self._geoms.append((g.name, is_link, parts, link_bgr if is_link else tool_bgr))
        self._T_tool_geom: dict[str, NDArray[np.float64]] | None = None

    @property
    def names(self) -> list[str]:
        """Names of the drawn geometries."""
        return [n for n, *_ in self._geoms]

    def poses(self, q: NDArray) -> dict[str, NDArray[np.float64]]:
        """``T_base_geom`` (4, 4) of every drawn geometry at configuration ``q`` (nq,)."""
        import pinocchio as pin

        r = self.robot
        q = r.check_q(q)
        data = r.collision_model.createData()
        pin.forwardKinematics(r.model, r.data, q)
        pin.updateGeometryPlacements(r.model, r.data, r.collision_model, data)
        cm = r.collision_model
        out = {}
        for name, *_ in self._geoms:
            if cm.existGeometryName(name):
                out[name] = data.oMg[cm.getGeometryId(name)].homogeneous.copy()
        return out

    def prims(self, q: NDArray) -> list:
        """Render primitives (base frame) of the links and the tool geometry at ``q`` (nq,)."""
        poses = self.poses(q)
        return [
            _prim(p, poses[name], col, self.ident)
            for name, _, parts, col in self._geoms
            if name in poses
            for p in parts
        ]

    def tool_prims(self, T_base_tool: NDArray) -> list:
        """Render primitives of the tool geometry alone (no links) at a tool pose (4, 4): for sessions
        that record poses, not joints.
        """
        if self._T_tool_geom is None:
            q0 = np.clip(np.zeros(self.robot.nq), self.robot.lower, self.robot.upper)
            T_tool_base = invert(self.robot.fk_tool(q0))
            self._T_tool_geom = {n: T_tool_base @ T for n, T in self.poses(q0).items()}
        T = np.asarray(T_base_tool, float)
        return [
            _prim(p, T @ self._T_tool_geom[name], col, self.ident)
            for name, is_link, parts, col in self._geoms
            if not is_link and name in self._T_tool_geom
            for p in parts
        ]


_CACHE: dict[tuple, tuple[object, RobotDrawing]] = {}


def robot_drawing(robot) -> RobotDrawing:
    """The :class:`RobotDrawing` of ``robot``, made once per robot object and set of attached
    geometries (meshes read once).
    """
    key = (id(robot), tuple(robot.attached_geometry_names()))
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is robot:
        return hit[1]
    d = RobotDrawing(robot)
    if len(_CACHE) > 8:
        _CACHE.clear()
    _CACHE[key] = (robot, d)
    return d
