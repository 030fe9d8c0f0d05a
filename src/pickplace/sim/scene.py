"""Synthetic scenes: the workcell's objects at random collision-free poses on the table, seen by the rig.

Difficulty presets (:data:`DIFFICULTIES`, :func:`scene_preset`): ``easy`` is one instance of each
object, apart from each other, under the plain light (the original scenes, same draws for the same
seed); ``cluttered`` and ``hard`` place several instances of an object, some touching others, the
gripper hovering over an object (hiding part of it), a brightness gradient across the table and a spot
light. The robot is drawn at its configuration (home, the hover pose, or the eye-in-hand look pose)
unless ``draw_robot`` is off. The ground truth gives every object's ``instance`` and its
``visible_fraction`` per camera (pixels seen in the full image / pixels when rendered alone).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, rpy_to_R
from pickplace.io import atomic_output_dir, atomic_write_yaml, check_output_path, provenance
from pickplace.sim.common import require_rig, rig_truth, scaled_rig, write_png
from pickplace.sim.render import BoxPrim, CylinderPrim, Renderer, RenderOptions
from pickplace.workcell import ObjectSpec, Workcell

DIFFICULTIES = ("easy", "cluttered", "hard")

if TYPE_CHECKING:
    from pickplace.camera import StereoRig

__all__ = [
    "DIFFICULTIES",
    "SceneLight",
    "scene_preset",
    "visible_fractions",
    "place_robot_and_light",
    "SceneSimOptions",
    "PlacedObject",
    "Scene",
    "sample_scene",
    "scene_prims",
    "obstacle_prims",
    "object_prim",
    "render_scene",
    "simulate_scene",
    "distractor_color_ok",
]


@dataclass(frozen=True)
class SceneSimOptions:
    """Options of :func:`simulate_scene`.

    Attributes
    ----------
    image_scale : float
        Render the rig scaled by this factor.
    render : RenderOptions
        Look of the images (light direction in the robot base frame).
    objects : tuple of str, optional
        Names of the workcell objects to place (default all).
    n_distractors : int
        Random boxes whose colours match no object's HSV range.
    distractor_size_m : tuple of float
        Range of the distractors' edge lengths (m).
    clearance_m : float
        Least gap between the footprints of any two placed things (m).
    max_attempts : int
        Placement tries per object before giving up.
    T_base_cam : ndarray, shape (4, 4), optional
        Render from this left-camera pose instead of the workcell's (a wrist camera at a look pose).
    difficulty : str
        The preset these options came from (recorded in the ground truth; :func:`scene_preset`).
    instances : tuple of int
        Range (lo, hi) of the number of instances of each object.
    crowd_instances : int
        One object, chosen at random, gets this many instances (0: no such object).
    p_touching : float
        Chance that an object is placed against one placed before it (faces flush, 0.5 mm apart).
    draw_robot : bool
        Draw the arm and the gripper (their collision geometry) in the images.
    q_robot : ndarray, shape (nq,), optional
        The arm's configuration (default the workcell's home, or the hover pose).
    p_arm_over : float
        Chance that the gripper hovers over an object, on its line of sight from the left camera.
    gradient : float
        Largest relative brightness change across the image (random direction); 0 = none.
    spot_gain : float
        Largest relative brightening of a spot light on a random table point; 0 = none.
    """

    image_scale: float = 1.0
    render: RenderOptions = field(default_factory=RenderOptions)
    objects: tuple[str, ...] | None = None
    n_distractors: int = 0
    distractor_size_m: tuple[float, float] = (0.03, 0.07)
    clearance_m: float = 0.01
    max_attempts: int = 2000
    T_base_cam: NDArray[np.float64] | None = None
    difficulty: str = "easy"
    instances: tuple[int, int] = (1, 1)
    crowd_instances: int = 0
    p_touching: float = 0.0
    draw_robot: bool = True
    q_robot: NDArray[np.float64] | None = None
    p_arm_over: float = 0.0
    gradient: float = 0.0
    spot_gain: float = 0.0

    @property
    def clutter(self) -> bool:
        """True when these options ask for more than the easy scene (one apart instance each)."""
        return (
            tuple(self.instances) != (1, 1)
            or self.crowd_instances > 0
            or self.p_touching > 0
            or self.p_arm_over > 0
            or self.gradient != 0
            or self.spot_gain != 0
        )


def scene_preset(difficulty: str) -> dict[str, Any]:
    """The :class:`SceneSimOptions` fields a difficulty preset sets.

    Parameters
    ----------
    difficulty : str
        ``easy`` (one instance each, apart, plain light: the original scenes), ``cluttered`` (one object
        three times, the others once or twice, 40 % placed touching another, the gripper over an object
        in half the scenes, a gradient up to 25 % and a spot up to 35 %) or ``hard`` (one object three
        times, the others twice, 70 % touching, the gripper always over an object, gradient 40 %, spot
        50 %, three distractors when none are asked for).

    Returns
    -------
    dict
        Field name -> value (``n_distractors`` only as the default for a caller who gave none).
    """
    if difficulty == "easy":
        return {"difficulty": "easy"}
    if difficulty == "cluttered":
        return {
            "difficulty": difficulty,
            "instances": (1, 2),
            "crowd_instances": 3,
            "p_touching": 0.4,
            "clearance_m": 0.004,
            "p_arm_over": 0.5,
            "gradient": 0.25,
            "spot_gain": 0.35,
        }
    if difficulty == "hard":
        return {
            "difficulty": difficulty,
            "instances": (2, 2),
            "crowd_instances": 3,
            "p_touching": 0.7,
            "clearance_m": 0.002,
            "p_arm_over": 1.0,
            "gradient": 0.4,
            "spot_gain": 0.5,
            "n_distractors": 3,
        }
    raise InputError(f"`difficulty` {difficulty}: use {', '.join(DIFFICULTIES)}")


@dataclass(frozen=True)
class SceneLight:
    """The light of one scene beyond the renderer's directional light: an image-space brightness
    ``gradient`` along ``gradient_dir`` (u, v), and a spot of ``spot_gain`` centred on the base-frame
    point ``spot_xyz`` (3,) with a Gaussian fall-off of ``spot_radius_m`` on the table.
    """

    gradient: float = 0.0
    gradient_dir: tuple[float, float] = (1.0, 0.3)
    spot_xyz: tuple[float, float, float] | None = None
    spot_radius_m: float = 0.1
    spot_gain: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """Plain data for ``ground_truth.yaml``."""
        return {
            "gradient": self.gradient,
            "gradient_dir": list(self.gradient_dir),
            "spot_xyz": None if self.spot_xyz is None else list(self.spot_xyz),
            "spot_radius_m": self.spot_radius_m,
            "spot_gain": self.spot_gain,
        }


@dataclass(frozen=True)
class PlacedObject:
    """An object (or distractor) on the table; ``T_base_obj`` is its centre pose (z up); ``instance``
    numbers the copies of one object (0, 1, ...).
    """

    name: str
    shape: str
    size: tuple[float, ...]
    color_bgr: tuple[int, int, int]
    T_base_obj: NDArray[np.float64]
    spec: ObjectSpec | None = None
    instance: int = 0

    def to_dict(self) -> dict[str, Any]:
        """The object as plain data (``T_base_obj`` (4, 4) as nested lists), as in ``ground_truth.yaml``."""
        return {
            "name": self.name,
            "instance": self.instance,
            "shape": self.shape,
            "size": list(self.size),
            "color_bgr": list(self.color_bgr),
            "T_base_obj": self.T_base_obj.tolist(),
        }


@dataclass(frozen=True)
class Scene:
    """Placed objects and distractors; the arm's configuration ``q_robot`` (None: not drawn), the
    object the gripper hovers over (``(name, instance)`` or None) and the scene's extra light.
    """

    objects: tuple[PlacedObject, ...]
    distractors: tuple[PlacedObject, ...]
    q_robot: NDArray[np.float64] | None = None
    arm_over: tuple[str, int] | None = None
    light: SceneLight | None = None


def _footprint_radius(shape: str, size: tuple[float, ...]) -> float:
    return float(np.hypot(size[0], size[1]) / 2 if shape == "box" else size[0])


def _height(shape: str, size: tuple[float, ...]) -> float:
    return float(size[2] if shape == "box" else size[1])


def _raised_obstacles_xy(wc: Workcell) -> list[tuple[float, float, float, float]]:
    """Xy bounding boxes of the obstacles that rise above the table top (bins ...)."""
    out = []
    z_top = wc.table.z_top
    for o in wc.obstacles:
        if o.name == wc.table.obstacle:
            continue
        if o.type == "box":
            ext = np.abs(o.T_base_obs[:3, :3]) @ (np.asarray(o.size) / 2)
        elif o.type in ("cylinder", "sphere"):
            r = o.size[0]
            h = o.size[1] / 2 if o.type == "cylinder" else r
            ext = np.abs(o.T_base_obs[:3, :3]) @ np.array([r, r, h])
        else:
            continue
        c = o.T_base_obs[:3, 3]
        if c[2] + ext[2] <= z_top + 1e-6 or c[2] - ext[2] > z_top + 0.5:
            continue
        out.append((c[0] - ext[0], c[0] + ext[0], c[1] - ext[1], c[1] + ext[1]))
    return out


def distractor_color_ok(
    bgr: tuple[int, int, int], objects: list[ObjectSpec], shades: tuple[float, ...] = (0.45, 0.6, 0.8, 1.0)
) -> bool:
    """True when no shaded version of ``bgr`` falls inside any object's HSV range (with margin)."""
    for k in shades:
        c = np.clip(np.rint(np.asarray(bgr, float) * k), 0, 255).astype(np.uint8).reshape(1, 1, 3)
        h, s, v = (int(x) for x in cv2.cvtColor(c, cv2.COLOR_BGR2HSV).reshape(3))
        for o in objects:
            lo, hi = o.hsv_lower, o.hsv_upper
            m = 8  # hue margin
            if lo[0] <= hi[0]:
                in_h = lo[0] - m <= h <= hi[0] + m
            else:  # wraps through 0
                in_h = h >= lo[0] - m or h <= hi[0] + m
            if in_h and s >= lo[1] - 30 and v >= lo[2] - 30:
                return False
    return True


def sample_scene(wc: Workcell, rng: np.random.Generator, options: SceneSimOptions | None = None) -> Scene:
    """Random non-overlapping poses on the table region for the objects (and distractors).

    Every footprint (a circle around the object) lies inside ``workcell.table``'s region, clear of the
    others and of raised obstacles by ``clearance_m``; the objects rest on the table top, random yaw.
    """
    opt = options or SceneSimOptions()
    if wc.table is None:
        raise InputError(f"workcell {wc.name}: a scene needs a 'table' section (where objects rest)")
    specs = list(wc.objects)
    if opt.objects is not None:
        specs = [wc.object(n) for n in opt.objects]
    if opt.clutter:
        return _sample_cluttered(wc, rng, opt)
    (x0, x1), (y0, y1), z_top = wc.table.x_range, wc.table.y_range, wc.table.z_top
    taken: list[tuple[float, float, float]] = []
    blocked = _raised_obstacles_xy(wc)

    def place(shape: str, size: tuple[float, ...], what: str) -> NDArray[np.float64]:
        r = _footprint_radius(shape, size)
        if x1 - x0 < 2 * r or y1 - y0 < 2 * r:
            raise InputError(f"workcell {wc.name}: {what} does not fit in the table region")
        for _ in range(opt.max_attempts):
            x, y = rng.uniform(x0 + r, x1 - r), rng.uniform(y0 + r, y1 - r)
            if any(np.hypot(x - a, y - b) < r + rb + opt.clearance_m for a, b, rb in taken):
                continue
            c = opt.clearance_m
            if any(
                x + r + c > bx0 and x - r - c < bx1 and y + r + c > by0 and y - r - c < by1
                for bx0, bx1, by0, by1 in blocked
            ):
                continue
            taken.append((x, y, r))
            yaw = rng.uniform(-np.pi, np.pi)
            return make_T(rpy_to_R([0.0, 0.0, yaw]), [x, y, z_top + _height(shape, size) / 2])
        raise InputError(
            f"workcell {wc.name}: no free place on the table for {what} after "
            f"{opt.max_attempts} tries — fewer distractors or a larger table region"
        )

    objs = []
    for o in rng.permutation(len(specs)):
        s = specs[int(o)]
        T = place(s.shape, s.size, s.name)
        objs.append(PlacedObject(s.name, s.shape, tuple(s.size), s.color_bgr, T, s))
    objs.sort(key=lambda p: [x.name for x in specs].index(p.name))
    dis = []
    lo, hi = opt.distractor_size_m
    for k in range(opt.n_distractors):
        size, col = _distractor_look(wc, rng, lo, hi)
        dis.append(PlacedObject(f"distractor_{k}", "box", size, col, place("box", size, f"distractor {k}")))
    return Scene(tuple(objs), tuple(dis))


def _distractor_look(
    wc: Workcell, rng: np.random.Generator, lo: float, hi: float
) -> tuple[tuple[float, ...], tuple[int, int, int]]:
    size = tuple(float(v) for v in rng.uniform(lo, hi, 3))
    for _ in range(1000):
        if rng.uniform() < 0.2:
            g = int(rng.integers(40, 230))
            col = (g, g, g)
        else:
            hsv = np.array([[[rng.integers(0, 180), rng.integers(80, 256), rng.integers(90, 240)]]], np.uint8)
            col = tuple(int(v) for v in cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR).reshape(3))
        if distractor_color_ok(col, list(wc.objects)):
            break
    return size, col


def _sample_cluttered(wc: Workcell, rng: np.random.Generator, opt: SceneSimOptions) -> Scene:
    """:func:`sample_scene` for the clutter options (instances, touching; :mod:`pickplace.sim.clutter`)."""
    from pickplace.sim.clutter import footprint, place_footprint, sample_cluttered_scene

    objs, placed = sample_cluttered_scene(wc, rng, opt)
    polys = [footprint(*p) for p in placed]
    dis = []
    lo, hi = opt.distractor_size_m
    for k in range(opt.n_distractors):
        size, col = _distractor_look(wc, rng, lo, hi)
        x, y, yaw = place_footprint(
            wc, rng, "box", size, placed, polys, opt, f"distractor {k}", touching=False
        )
        T = make_T(rpy_to_R([0.0, 0.0, yaw]), [x, y, wc.table.z_top + size[2] / 2])
        dis.append(PlacedObject(f"distractor_{k}", "box", size, col, T))
    return Scene(tuple(objs), tuple(dis))


def obstacle_prims(wc: Workcell) -> list:
    """Render primitives of the workcell's box and cylinder obstacles (spheres and meshes are not drawn);
    the table and everything below its top are ``ground`` boxes.
    """
    z_top = wc.table.z_top if wc.table is not None else None
    prims: list = []
    for o in wc.obstacles:
        if o.type == "box":
            top = o.T_base_obs[2, 3] + (np.abs(o.T_base_obs[2, :3]) @ np.asarray(o.size)) / 2
            ground = z_top is not None and (o.name == wc.table.obstacle or top <= z_top + 1e-6)
            prims.append(BoxPrim(o.T_base_obs, tuple(o.size), o.color_bgr, ground=ground))
        elif o.type == "cylinder":
            prims.append(CylinderPrim(o.T_base_obs, o.size[0], o.size[1], o.color_bgr))
    return prims


def _load_texture(spec: ObjectSpec, cache: dict[Path, NDArray]) -> NDArray[np.uint8] | None:
    if spec.texture is None:
        return None
    p = Path(spec.texture.image)
    if p not in cache:
        img = cv2.imread(str(p), cv2.IMREAD_COLOR)
        if img is None:
            raise InputError(f"{p}: cannot read the texture of object '{spec.name}'")
        cache[p] = img
    return cache[p]


def object_prim(p: PlacedObject, ident: int = 0, cache: dict | None = None):
    """The render primitive of a placed object (texture on a box's top face)."""
    if p.shape == "box":
        tex = _load_texture(p.spec, {} if cache is None else cache) if p.spec is not None else None
        ts = p.spec.texture.size_m if tex is not None else None
        return BoxPrim(p.T_base_obj, tuple(p.size), p.color_bgr, tex, ts, ident=ident)
    return CylinderPrim(p.T_base_obj, p.size[0], p.size[1], p.color_bgr, ident=ident)


def scene_prims(wc: Workcell, scene: Scene) -> list:
    """Obstacles + objects (``ident`` = 1 + index in ``scene.objects``) + distractors (ids after them)."""
    cache: dict = {}
    prims = obstacle_prims(wc)
    prims += [object_prim(p, k + 1, cache) for k, p in enumerate(scene.objects)]
    n = len(scene.objects)
    prims += [object_prim(p, n + 1 + k) for k, p in enumerate(scene.distractors)]
    return prims


def render_scene(
    wc: Workcell,
    scene: Scene,
    rig: StereoRig,
    renderers: tuple[Renderer, Renderer],
    options: RenderOptions,
    seed_seq: list[int],
    return_ids: bool = False,
    T_base_cam: NDArray[np.float64] | None = None,
):
    """Left and right images (and id buffers) of a scene; ``rig`` is the (scaled) rig, seen from
    ``T_base_cam`` (default the workcell's). The robot is drawn at ``scene.q_robot`` (when not None,
    ident :data:`pickplace.sim.robot_render.ROBOT_IDENT`), under ``scene.light``.
    """
    from pickplace.sim.clutter import camera_light_options

    prims = scene_prims(wc, scene)
    if scene.q_robot is not None:
        from pickplace.sim.robot_render import robot_drawing

        prims += robot_drawing(wc.robot).prims(scene.q_robot)
    T_cam_base = invert(wc.T_base_cam if T_base_cam is None else T_base_cam)
    out = []
    for k, (r, T) in enumerate(((renderers[0], T_cam_base), (renderers[1], rig.T_right_left @ T_cam_base))):
        o = camera_light_options(scene.light, options, r.camera, T)
        out.append(r.render(prims, T, o, np.random.default_rng([*seed_seq, k]), return_ids=return_ids))
    return out


def visible_fractions(
    wc: Workcell,
    scene: Scene,
    rig: StereoRig,
    renderers: tuple[Renderer, Renderer],
    ids: tuple[NDArray, NDArray],
    options: RenderOptions,
    T_base_cam: NDArray[np.float64] | None = None,
) -> list[tuple[float, float]]:
    """Each object's visible fraction in the left and right image: its pixels in the full render's id
    buffers ``ids`` (left, right; from :func:`render_scene`) over its pixels when rendered alone (1.0
    for an object that is not in the image at all, 0.0 for one wholly hidden).
    """
    T_cam_base = invert(wc.T_base_cam if T_base_cam is None else T_base_cam)
    views = (T_cam_base, rig.T_right_left @ T_cam_base)
    cache: dict = {}
    out = []
    for k, p in enumerate(scene.objects):
        prim = object_prim(p, k + 1, cache)
        fr = []
        for r, T, full in zip(renderers, views, ids, strict=True):
            alone = int((r.render_ids([prim], T, options) == k + 1).sum())
            seen = int((full == k + 1).sum())
            fr.append(1.0 if alone == 0 else round(min(seen / alone, 1.0), 4))
        out.append((fr[0], fr[1]))
    return out


def place_robot_and_light(
    wc: Workcell, scene: Scene, opt: SceneSimOptions, rng: np.random.Generator, T_view: NDArray
) -> Scene:
    """The scene with its light (``opt.gradient``, ``opt.spot_gain``) and the arm's configuration
    (``opt.q_robot``, the workcell's home, or hovering over an object with chance ``opt.p_arm_over``;
    None without ``opt.draw_robot``), drawn from ``rng`` after :func:`sample_scene`; the hover pose is
    taken for the camera at ``T_view`` (4, 4).
    """
    from dataclasses import replace

    from pickplace.sim.clutter import hover_configuration, sample_light

    light = sample_light(wc, rng, opt.gradient, opt.spot_gain) if (opt.gradient or opt.spot_gain) else None
    hover = opt.p_arm_over > 0 and opt.T_base_cam is None and bool(rng.uniform() < opt.p_arm_over)
    q, over = None, None
    if opt.draw_robot:
        q = wc.robot.check_q(opt.q_robot) if opt.q_robot is not None else np.asarray(wc.home, float)
        if hover:
            hv = hover_configuration(wc, list(scene.objects), rng, T_view)
            if hv is not None:
                q, target = hv
                over = (target.name, target.instance)
    return replace(scene, q_robot=q, arm_over=over, light=light)


def simulate_scene(
    workcell: Workcell, seed: int, out_dir: str | Path, options: SceneSimOptions | None = None
) -> Path:
    """Write one stereo pair of the table with the workcell's objects at random poses, with ground truth.

    Output (atomic): ``left.png``, ``right.png`` (BGR) and ``ground_truth.yaml``: the rig (left/right
    K, D, image_size, R, T, T_base_cam), ``objects: [{name, instance, T_base_obj, shape, size,
    color_bgr, pixels: [left, right], visible_fraction: [left, right]}]`` (``pixels``: how many pixels
    of each image show the object; ``visible_fraction``: those over its pixels when rendered alone),
    ``distractors`` likewise (without fractions), ``robot`` (``drawn``, ``q``, ``over``: the object the
    gripper hovers over), ``lighting``, ``difficulty`` and the table top height.

    Parameters
    ----------
    workcell : Workcell
    seed : int
    out_dir : path
    options : SceneSimOptions, optional

    Returns
    -------
    Path
        ``out_dir``.
    """
    out_dir = check_output_path(out_dir, [workcell.path], folder=True)  # before rendering, not after
    opt = options or SceneSimOptions()
    base_rig = require_rig(workcell, "simulate scene")
    if opt.n_distractors < 0:
        raise InputError(f"`n_distractors`: must be >= 0, got {opt.n_distractors}")
    rig = scaled_rig(base_rig, opt.image_scale)
    rng = np.random.default_rng(seed)
    scene = sample_scene(workcell, rng, opt)
    s = opt.render.supersample
    rends = (Renderer(rig.left, s), Renderer(rig.right, s))
    T_view = workcell.T_base_cam if opt.T_base_cam is None else np.asarray(opt.T_base_cam, float)
    scene = place_robot_and_light(workcell, scene, opt, rng, T_view)
    (il, idl), (ir, idr) = render_scene(
        workcell, scene, rig, rends, opt.render, [int(seed)], return_ids=True, T_base_cam=T_view
    )
    fractions = visible_fractions(workcell, scene, rig, rends, (idl, idr), opt.render, T_view)
    with atomic_output_dir(out_dir, [workcell.path], kind="simulate scene") as tmp:
        write_png(tmp / "left.png", il)
        write_png(tmp / "right.png", ir)
        gt = rig_truth(rig, T_view)
        n = len(scene.objects)
        gt["objects"] = [
            {
                **p.to_dict(),
                "pixels": [int((idl == k + 1).sum()), int((idr == k + 1).sum())],
                "visible_fraction": list(fractions[k]),
            }
            for k, p in enumerate(scene.objects)
        ]
        gt["distractors"] = [
            {**p.to_dict(), "pixels": [int((idl == n + 1 + k).sum()), int((idr == n + 1 + k).sum())]}
            for k, p in enumerate(scene.distractors)
        ]
        gt["difficulty"] = opt.difficulty
        gt["robot"] = {
            "drawn": scene.q_robot is not None,
            "q": None if scene.q_robot is None else [float(v) for v in scene.q_robot],
            "joint_names": list(workcell.robot.joint_names),
            "over": None
            if scene.arm_over is None
            else {"name": scene.arm_over[0], "instance": scene.arm_over[1]},
        }
        gt["lighting"] = None if scene.light is None else scene.light.to_dict()
        gt["table_z_top"] = workcell.table.z_top
        gt["image_scale"] = opt.image_scale
        gt["seed"] = int(seed)
        gt["provenance"] = provenance({"workcell": workcell.path} if workcell.path else None)
        atomic_write_yaml(tmp / "ground_truth.yaml", gt)
    return out_dir
