"""What ``pickplace view`` draws, as plain data: meshes, lines, frames and cameras in the base frame.

:func:`build_scene` turns a workcell and the optional results (a plan, detections, a hand-eye
calibration, a capture session) into a :class:`Scene`. Nothing here needs a browser or the viewer
library: the serving layer (:mod:`pickplace.view.serve`) only hands these arrays to viser, and the tests
check them against forward kinematics and the camera model.

Colours are fixed per kind of thing (robot orange, obstacles steel blue, tool path magenta, cameras
black, calibration boards green; detected objects keep their workcell colour) so that a screenshot can
be checked by colour.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import as_transform, invert
from pickplace.workcell import Obstacle, Workcell

__all__ = [
    "Scene",
    "MeshItem",
    "LineItem",
    "FrameItem",
    "CameraItem",
    "Animation",
    "build_scene",
    "robot_mesh_poses",
    "frustum_corners",
    "simplify_mesh",
    "ROBOT_RGB",
    "OBSTACLE_RGB",
    "PATH_RGB",
    "CAMERA_RGB",
    "BOARD_RGB",
    "VIEW_FOV_RAD",
]

ROBOT_RGB = (255, 128, 0)
OBSTACLE_RGB = (60, 100, 200)
PATH_RGB = (235, 0, 235)
CAMERA_RGB = (20, 20, 20)
BOARD_RGB = (0, 160, 60)
VIEW_FOV_RAD = float(np.radians(60.0))  # vertical field of view of the page's initial camera


# ------------------------------------------------------------------------------------------- items
@dataclass(frozen=True)
class MeshItem:
    """A triangle mesh placed in the base frame.

    Attributes
    ----------
    name : str
        Scene path (``/robot/shoulder_link_0``, ``/obstacles/table`` ...).
    kind : str
        ``robot``, ``obstacle`` or ``object``.
    vertices : ndarray, shape (V, 3)
        In the item's own frame (m).
    faces : ndarray, shape (F, 3)
        Vertex indices (int32).
    color_rgb : tuple of int
    T_base_item : ndarray, shape (4, 4)
        The item's pose (a robot mesh: at the first frame of the animation, or at home).
    """

    name: str
    kind: str
    vertices: NDArray[np.float64] = field(repr=False)
    faces: NDArray[np.int32] = field(repr=False)
    color_rgb: tuple[int, int, int]
    T_base_item: NDArray[np.float64]

    def points_base(self) -> NDArray[np.float64]:
        """The vertices in the base frame (V, 3)."""
        return self.vertices @ self.T_base_item[:3, :3].T + self.T_base_item[:3, 3]


@dataclass(frozen=True)
class LineItem:
    """Line segments in the base frame: ``segments`` (S, 2, 3) m, one colour, width in pixels."""

    name: str
    kind: str
    segments: NDArray[np.float64] = field(repr=False)
    color_rgb: tuple[int, int, int]
    width_px: float = 2.0


@dataclass(frozen=True)
class FrameItem:
    """Coordinate axes (x red, y green, z blue) at ``T_base_frame`` (4, 4), with an optional label."""

    name: str
    T_base_frame: NDArray[np.float64]
    axes_length_m: float = 0.05
    label: str | None = None


@dataclass(frozen=True)
class CameraItem:
    """A camera: its frame ``T_base_cam`` (4, 4, optical frame: x right, y down, z forward), its
    intrinsics ``K`` (3, 3) and image size, and its frustum drawn to ``depth_m`` along z.
    """

    name: str
    T_base_cam: NDArray[np.float64]
    K: NDArray[np.float64]
    image_size: tuple[int, int]
    depth_m: float = 0.3

    def corners_base(self) -> NDArray[np.float64]:
        """The frustum's far corners (4, 3) in the base frame: image corners (0, 0), (w, 0), (w, h),
        (0, h) back-projected to depth ``depth_m`` (undistorted pinhole).
        """
        return frustum_corners(self.T_base_cam, self.K, self.image_size, self.depth_m)

    def segments(self) -> NDArray[np.float64]:
        """The frustum as line segments (8, 2, 3): apex to each corner, and the far rectangle."""
        c = self.corners_base()
        apex = self.T_base_cam[:3, 3]
        sides = [np.stack([apex, c[k]]) for k in range(4)]
        rim = [np.stack([c[k], c[(k + 1) % 4]]) for k in range(4)]
        return np.array(sides + rim)


@dataclass(frozen=True)
class Animation:
    """The planned trajectory: times ``t`` (K,) s, joints ``q`` (K, nq) rad, the pose of every moving item
    per frame ``poses[name]`` (K, 4, 4) (the robot's meshes, the tool frame ``/plan/tool``) and the tool
    (TCP) positions ``tool_path`` (K, 3) m.
    """

    t: NDArray[np.float64] = field(repr=False)
    q: NDArray[np.float64] = field(repr=False)
    poses: dict[str, NDArray[np.float64]] = field(repr=False)
    tool_path: NDArray[np.float64] = field(repr=False)

    @property
    def duration_s(self) -> float:
        """Time of the last frame (s)."""
        return float(self.t[-1])

    def frame_at(self, t_s: float) -> int:
        """Index of the last frame at or before ``t_s`` (clamped into the trajectory)."""
        return int(np.clip(np.searchsorted(self.t, t_s, side="right") - 1, 0, len(self.t) - 1))


@dataclass(frozen=True)
class Scene:
    """Everything the page shows, in the robot base frame (z up).

    ``eye`` and ``target`` (3,) are the initial viewpoint (vertical field of view :data:`VIEW_FOV_RAD`);
    ``notes`` are lines shown beside the scene (what was drawn, what was left out and why).
    """

    title: str
    meshes: tuple[MeshItem, ...]
    lines: tuple[LineItem, ...]
    frames: tuple[FrameItem, ...]
    cameras: tuple[CameraItem, ...]
    animation: Animation | None
    eye: NDArray[np.float64]
    target: NDArray[np.float64]
    notes: tuple[str, ...] = ()

    def of_kind(self, kind: str) -> list[MeshItem]:
        """The meshes of one kind (``robot``, ``obstacle``, ``object``)."""
        return [m for m in self.meshes if m.kind == kind]

    def summary(self) -> str:
        """One line: how many of each thing the scene holds."""
        parts = [
            f"{len(self.of_kind('robot'))} robot meshes",
            f"{len(self.of_kind('obstacle'))} obstacles",
            f"{len(self.cameras)} cameras",
            f"{len(self.of_kind('object'))} detected objects",
            f"{sum(1 for f in self.frames if f.name.startswith('/session/'))} board poses",
        ]
        if self.animation is not None:
            a = self.animation
            parts.append(f"trajectory {a.duration_s:.2f} s in {len(a.t)} frames")
        return ", ".join(parts)


# ------------------------------------------------------------------------------------ geometry
def _trimesh_of_shape(geometry: Any) -> Any:
    """A trimesh of a coal shape (box, cylinder, sphere, capsule, cone, BVH mesh), in its own frame."""
    import coal
    import trimesh

    if isinstance(geometry, coal.Box):
        return trimesh.creation.box(extents=2 * np.asarray(geometry.halfSide, float))
    if isinstance(geometry, coal.Cylinder):
        return trimesh.creation.cylinder(radius=geometry.radius, height=2 * geometry.halfLength, sections=32)
    if isinstance(geometry, coal.Sphere):
        return trimesh.creation.icosphere(subdivisions=2, radius=geometry.radius)
    if isinstance(geometry, coal.Capsule):
        return trimesh.creation.capsule(height=2 * geometry.halfLength, radius=geometry.radius)
    if isinstance(geometry, coal.Cone):
        m = trimesh.creation.cone(radius=geometry.radius, height=2 * geometry.halfLength)
        m.apply_translation([0, 0, -geometry.halfLength])  # coal's cone is centred, trimesh's stands on z=0
        return m
    if hasattr(geometry, "num_tris") and hasattr(geometry, "vertices"):
        V = np.asarray(geometry.vertices(), float)
        F = np.array([list(geometry.tri_indices(i)) for i in range(geometry.num_tris)], dtype=np.int64)
        return trimesh.Trimesh(V, F.reshape(-1, 3), process=False)
    raise InputError(f"cannot draw a {type(geometry).__name__} geometry")


def _load_mesh_file(path: str | Path, scale: Sequence[float]) -> Any:
    """A mesh file (STL, OBJ, DAE ...) as one trimesh, scaled."""
    import trimesh

    try:
        m = trimesh.load(str(path), force="mesh")
    except Exception as e:  # trimesh raises many types (ValueError, KeyError, ImportError for .dae)
        raise InputError(f"{path}: cannot read the mesh ({type(e).__name__}: {e})") from None
    if not isinstance(m, trimesh.Trimesh) or len(m.faces) == 0:
        raise InputError(f"{path}: the file holds no triangles")
    m.apply_scale(np.asarray(scale, float))
    return m


def _obstacle_mesh(o: Obstacle) -> Any:
    import trimesh

    if o.type == "box":
        return trimesh.creation.box(extents=o.size)
    if o.type == "cylinder":
        return trimesh.creation.cylinder(radius=o.size[0], height=o.size[1], sections=48)
    if o.type == "sphere":
        return trimesh.creation.icosphere(subdivisions=3, radius=o.size[0])
    if o.type == "mesh":
        return _load_mesh_file(o.mesh, o.size)
    raise InputError(f"obstacle {o.name}: cannot draw type '{o.type}'")


def simplify_mesh(
    vertices: NDArray, faces: NDArray, max_faces: int
) -> tuple[NDArray[np.float64], NDArray[np.int32]]:
    """Vertex clustering: vertices merged on a grid, coarser until at most ``max_faces`` faces remain.

    The URDFs' visual meshes hold up to 30,000 triangles a link (100,000 for a UR5): a software-rendered
    page (a headless browser, a remote desktop) then takes tens of seconds per view. A few thousand a
    link look the same at the scale of a cell.

    Parameters
    ----------
    vertices : array-like, shape (V, 3)
    faces : array-like, shape (F, 3)
    max_faces : int

    Returns
    -------
    vertices : ndarray, shape (V', 3)
        Each the mean of the vertices merged into it.
    faces : ndarray, shape (F', 3)
        Without faces that collapsed to a line or a point, or that repeat another.
    """
    V, F = np.asarray(vertices, np.float64), np.asarray(faces, np.int64)
    if len(F) <= max_faces:
        return V, F.astype(np.int32)
    cell = float(np.linalg.norm(np.ptp(V, axis=0))) / 200
    while True:
        _, inv, counts = np.unique(
            np.floor(V / cell).astype(np.int64), axis=0, return_inverse=True, return_counts=True
        )
        inv = inv.reshape(-1)
        Vn = np.zeros((len(counts), 3))
        np.add.at(Vn, inv, V)
        Vn /= counts[:, None]
        Fn = inv[F]
        Fn = Fn[(Fn[:, 0] != Fn[:, 1]) & (Fn[:, 1] != Fn[:, 2]) & (Fn[:, 0] != Fn[:, 2])]
        _, keep = np.unique(np.sort(Fn, axis=1), axis=0, return_index=True)
        Fn = Fn[np.sort(keep)]
        if len(Fn) <= max_faces:
            return Vn, Fn.astype(np.int32)
        cell *= 1.4


def _item(
    name: str, kind: str, mesh: Any, color: tuple[int, int, int], T: NDArray, max_faces: int = 5000
) -> MeshItem:
    V, F = simplify_mesh(mesh.vertices, mesh.faces, max_faces)
    return MeshItem(name, kind, V, F, tuple(int(c) for c in color), np.asarray(T, dtype=np.float64))


class _RobotGeometry:
    """The robot's drawn geometry: the URDF's visual meshes placed by Pinocchio on the planning model
    (its collision geometry where the URDF has no visuals), plus the tool geometry attached to it.
    """

    def __init__(self, wc: Workcell) -> None:
        import pinocchio as pin

        r = wc.robot
        self.robot = r
        dirs = [str(d) for d in r.source.package_dirs]
        try:
            vis = pin.buildGeomFromUrdf(
                r.model, str(r.source.urdf), pin.GeometryType.VISUAL, package_dirs=dirs
            )
        except Exception:  # a URDF whose visuals cannot be loaded: draw its collision geometry
            vis = None
        self.from_visuals = vis is not None and len(vis.geometryObjects) > 0
        attached = set(r.attached_geometry_names())
        robot_links = {g.name for g in r.collision_model.geometryObjects} - set(r.world_geometry_names())
        if self.from_visuals:
            self.models = [
                (vis, [g.name for g in vis.geometryObjects]),
                (r.collision_model, sorted(attached)),
            ]
        else:
            self.models = [(r.collision_model, sorted(robot_links))]
        self.datas = [m.createData() for m, _ in self.models]

    def meshes(self) -> list[tuple[str, Any]]:
        """``(name, trimesh)`` of every drawn geometry, in the geometry's own frame."""
        out = []
        for model, names in self.models:
            for n in names:
                go = model.geometryObjects[model.getGeometryId(n)]
                path = getattr(go, "meshPath", "")
                if path and Path(path).is_file():
                    out.append((n, _load_mesh_file(path, np.asarray(go.meshScale, float))))
                else:
                    out.append((n, _trimesh_of_shape(go.geometry)))
        return out

    def poses(self, q: NDArray) -> list[NDArray[np.float64]]:
        """``T_base_geom`` (4, 4) of every drawn geometry at ``q``, in :meth:`meshes`' order."""
        import pinocchio as pin

        r = self.robot
        q = r.check_q(q)
        pin.forwardKinematics(r.model, r.data, q)
        out = []
        for (model, names), data in zip(self.models, self.datas, strict=True):
            pin.updateGeometryPlacements(r.model, r.data, model, data)
            for n in names:
                out.append(data.oMg[model.getGeometryId(n)].homogeneous.copy())
        return out


def robot_mesh_poses(workcell: Workcell, q: NDArray) -> dict[str, NDArray[np.float64]]:
    """The pose ``T_base_geom`` (4, 4) of every robot mesh the scene draws at configuration ``q``,
    by scene path (``/robot/<geometry name>``).
    """
    g = _RobotGeometry(workcell)
    names = [n for _, ns in g.models for n in ns]
    return {f"/robot/{n}": T for n, T in zip(names, g.poses(q), strict=True)}


def frustum_corners(
    T_base_cam: NDArray, K: NDArray, image_size: tuple[int, int], depth_m: float
) -> NDArray[np.float64]:
    """The image corners (0, 0), (w, 0), (w, h), (0, h) back-projected to depth ``depth_m`` along the
    optical axis and put in the base frame: (4, 3) m.
    """
    w, h = image_size
    uv1 = np.array([[0, 0, 1], [w, 0, 1], [w, h, 1], [0, h, 1]], dtype=float)
    p_cam = depth_m * (np.linalg.inv(np.asarray(K, float)) @ uv1.T).T
    T = np.asarray(T_base_cam, float)
    return p_cam @ T[:3, :3].T + T[:3, 3]


# ---------------------------------------------------------------------------------------- builder
def _trajectory(workcell: Workcell, plan: dict[str, Any], max_frames: int) -> tuple[NDArray, NDArray]:
    """``(t, q)`` of a plan.json body, joints in the robot's order, at most ``max_frames`` frames."""
    names = list(plan["joint_names"])
    t = np.asarray(plan["trajectory"]["t"], dtype=float)
    q = np.asarray(plan["trajectory"]["q"], dtype=float)
    perm = [names.index(n) for n in workcell.robot.joint_names]
    q = q[:, perm]
    if len(t) > max_frames:
        keep = np.unique(np.round(np.linspace(0, len(t) - 1, max_frames)).astype(int))
        t, q = t[keep], q[keep]
    return t, q


def _cameras(
    wc: Workcell, T_base_cam: NDArray | None, depth_m: float
) -> tuple[list[CameraItem], list[FrameItem], list[str]]:
    notes: list[str] = []
    T_left = T_base_cam if T_base_cam is not None else wc.T_base_cam
    if T_left is None:
        return [], [], ["no camera: the workcell has no stereo rig and no --handeye was given"]
    where = "handeye.yaml" if T_base_cam is not None else "the workcell (nominal)"
    if wc.stereo is None:
        # no intrinsics: a 60 x 45 degree frustum on a 640 x 480 image, said so on the page
        K, size = np.array([[554.3, 0, 320], [0, 591.2, 240], [0, 0, 1]]), (640, 480)
        notes.append("camera intrinsics unknown (no stereo rig in the workcell): frustum of 60 x 45 deg")
        cams = [CameraItem("/cameras/left", T_left, K, size, depth_m)]
    else:
        rig = wc.stereo
        T_right = T_left @ invert(rig.T_right_left)
        cams = [
            CameraItem("/cameras/left", T_left, rig.left.K, rig.left.image_size, depth_m),
            CameraItem("/cameras/right", T_right, rig.right.K, rig.right.image_size, depth_m),
        ]
    notes.append(f"camera pose from {where}")
    frames = [FrameItem(c.name, c.T_base_cam, 0.08, c.name.rsplit("/", 1)[1]) for c in cams]
    return cams, frames, notes


def _detections(wc: Workcell, detections: Sequence[dict[str, Any]]) -> tuple[list, list, list[str]]:
    import trimesh

    meshes, frames, notes = [], [], []
    specs = {o.name: o for o in wc.objects}
    for k, d in enumerate(detections):
        name = str(d["name"])
        T = as_transform(d["T_base_obj"], f"detection {name}")
        # viser nests a name under its parent's pose: the frame is a sibling of the mesh, not its child
        path = f"/objects/{k}_{name}"
        frames.append(FrameItem(f"/object_frames/{k}_{name}", T, 0.06, name))
        spec = specs.get(name)
        if spec is None:
            notes.append(f"detected object '{name}' is not an object of the workcell: drawn as a frame")
            continue
        if spec.shape == "box":
            m = trimesh.creation.box(extents=spec.size)
        else:
            m = trimesh.creation.cylinder(radius=spec.size[0], height=spec.size[1], sections=48)
        meshes.append(_item(path, "object", m, tuple(reversed(spec.color_bgr)), T))
    return meshes, frames, notes


def _boards(
    wc: Workcell, session: Any, T_tool_board: NDArray, perm: Sequence[int]
) -> tuple[list[LineItem], list[FrameItem]]:
    """Board outline and frame per sample: ``T_base_board = FK(q) @ T_tool_board``."""
    s = float(session.square_m)
    # the printed board: the inner-corner grid and one square around it (board frame, z = 0)
    x0, x1, y0, y1 = -s, session.cols * s, -s, session.rows * s
    rim = np.array([[x0, y0, 0], [x1, y0, 0], [x1, y1, 0], [x0, y1, 0]], dtype=float)
    if getattr(session, "board", None) is not None:
        rim += [s, s, 0.0]  # a ChArUco board's frame: OpenCV's, at the outer corner of its squares
    segs, frames = [], []
    for smp in session.samples:
        q = np.asarray(smp.q, float)[list(perm)]
        T = wc.robot.fk_tool(q) @ T_tool_board
        c = rim @ T[:3, :3].T + T[:3, 3]
        segs += [np.stack([c[k], c[(k + 1) % 4]]) for k in range(4)]
        frames.append(FrameItem(f"/session/board_{smp.index:04d}", T, 0.04, None))
    lines = [LineItem("/session/boards", "board", np.array(segs), BOARD_RGB, 2.0)] if segs else []
    return lines, frames


def _viewpoint(points: NDArray) -> tuple[NDArray, NDArray]:
    """Eye and target (3,) that show ``points`` (N, 3) from the front left, above."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    target = (lo + hi) / 2
    radius = max(float(np.linalg.norm(hi - lo)) / 2, 0.3)
    direction = np.array([0.5, -1.0, 0.7])
    direction /= np.linalg.norm(direction)
    dist = 0.9 * radius / np.sin(VIEW_FOV_RAD / 2)
    return target + dist * direction, target


def build_scene(
    workcell: Workcell,
    plan: dict[str, Any] | None = None,
    detections: Sequence[dict[str, Any]] | None = None,
    T_base_cam: NDArray | None = None,
    session: Any = None,
    T_tool_board: NDArray | None = None,
    max_frames: int = 1500,
    frustum_depth_m: float = 0.3,
    max_faces: int = 5000,
) -> Scene:
    """The scene of a workcell and its results, in the robot base frame.

    Parameters
    ----------
    workcell : Workcell
        The robot (drawn with its URDF's visual meshes), its tool geometry and the obstacles.
    plan : dict, optional
        A ``plan.json`` body: its timed ``trajectory`` becomes the animation (at most ``max_frames``
        frames, evenly chosen) and the tool's path a magenta polyline. Joint names must be the robot's
        (any order).
    detections : sequence of dict, optional
        ``detections.json`` entries (``name``, ``T_base_obj`` (4, 4)), drawn in their workcell shape.
    T_base_cam : array-like, shape (4, 4), optional
        The calibrated left camera (``handeye.yaml``); default the workcell's nominal pose.
    session : CaptureSession, optional
        Calibration samples: the board pose of each, ``FK(q) @ T_tool_board``.
    T_tool_board : array-like, shape (4, 4), optional
        The board's mount on the tool for ``session``; default the workcell's marker mount.
    max_frames : int
        Most frames of the animation.
    frustum_depth_m : float
        How far along its optical axis each camera's frustum is drawn.
    max_faces : int
        Most triangles of one mesh (finer meshes are simplified: :func:`simplify_mesh`).

    Returns
    -------
    Scene
    """
    robot = workcell.robot
    geo = _RobotGeometry(workcell)
    mesh_list = geo.meshes()
    anim = None
    if plan is not None:
        t, q = _trajectory(workcell, plan, max_frames)
        per_frame = [geo.poses(qk) for qk in q]
        poses = {f"/robot/{n}": np.array([pf[i] for pf in per_frame]) for i, (n, _) in enumerate(mesh_list)}
        T_tool = np.array([robot.fk_tool(qk) for qk in q])
        poses["/plan/tool"] = T_tool
        anim = Animation(t, q, poses, T_tool[:, :3, 3].copy())
        first = list(per_frame[0])
    else:
        first = geo.poses(workcell.home)
    meshes = [
        _item(f"/robot/{n}", "robot", m, ROBOT_RGB, T, max_faces)
        for (n, m), T in zip(mesh_list, first, strict=True)
    ]
    notes = [f"robot {robot.name}: {'URDF visual meshes' if geo.from_visuals else 'collision geometry'}"]
    meshes += [
        _item(f"/obstacles/{o.name}", "obstacle", _obstacle_mesh(o), OBSTACLE_RGB, o.T_base_obs, max_faces)
        for o in workcell.obstacles
    ]
    lines: list[LineItem] = []
    frames = [FrameItem("/base", np.eye(4), 0.15, "base")]
    if anim is not None:
        p = anim.tool_path
        lines.append(LineItem("/plan/tool_path", "path", np.stack([p[:-1], p[1:]], axis=1), PATH_RGB, 4.0))
        frames.append(FrameItem("/plan/tool", robot.fk_tool(anim.q[0]), 0.06, None))
    cams, cam_frames, cam_notes = _cameras(
        workcell, None if T_base_cam is None else as_transform(T_base_cam, "T_base_cam"), frustum_depth_m
    )
    frames += cam_frames
    notes += cam_notes
    lines += [
        LineItem(f"/frustums/{c.name.rsplit('/', 1)[1]}", "camera", c.segments(), CAMERA_RGB, 2.0)
        for c in cams
    ]
    if detections:
        m, f, n = _detections(workcell, detections)
        meshes += m
        frames += f
        notes += n
    if session is not None:
        if T_tool_board is None:
            if workcell.marker is None:
                raise InputError(
                    "`session`: no board mount known: give a handeye.yaml with T_tool_board or a workcell "
                    "with a marker"
                )
            T_tool_board = workcell.marker.T_tool_board
        names = list(session.joint_names)
        if sorted(names) != sorted(robot.joint_names):
            raise InputError(
                f"`session` {session.path}: its joints {names} are not the robot's {robot.joint_names}"
            )
        perm = [names.index(n) for n in robot.joint_names]
        bl, bf = _boards(workcell, session, as_transform(T_tool_board, "T_tool_board"), perm)
        lines += bl
        frames += bf
    # the viewpoint frames the robot, its path, the objects and the cameras (not a floor of 3 m)
    pts = [m.points_base() for m in meshes if m.kind in ("robot", "object")]
    if anim is not None:
        pts.append(anim.tool_path)
    pts += [c.T_base_cam[:3, 3][None] for c in cams]
    eye, target = _viewpoint(np.vstack(pts))
    return Scene(
        f"pickplace view — {workcell.name}",
        tuple(meshes),
        tuple(lines),
        tuple(frames),
        tuple(cams),
        anim,
        eye,
        target,
        tuple(notes),
    )
