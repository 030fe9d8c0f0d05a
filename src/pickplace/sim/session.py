"""Synthetic hand-eye capture sessions: the workcell's marker on the tool at N joint configurations."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING

import coal
import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from pickplace.calibration.session import CaptureSession, Sample, image_paths, write_session
from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, rotation_error_deg
from pickplace.io import atomic_output_dir, atomic_write_yaml, check_output_path, provenance
from pickplace.sim.common import (
    board_center,
    board_outline,
    require_rig,
    rig_truth,
    scaled_rig,
    working_distance,
    write_png,
)
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import obstacle_prims
from pickplace.sim.stereo import _facing_rotation, board_prim, view_ok
from pickplace.workcell import Marker, Workcell

if TYPE_CHECKING:
    from pickplace.camera import StereoRig

__all__ = [
    "SessionSimOptions",
    "SessionPose",
    "sample_session_poses",
    "simulate_calibration_session",
    "board_geometry_attached",
    "board_occluded",
    "corners_hidden",
    "read_joints_csv",
]

_BOARD_GEOM = "sim_marker_board"
_BOARD_THICKNESS = 0.005


@dataclass(frozen=True)
class SessionSimOptions:
    """Options of :func:`simulate_calibration_session`.

    Attributes
    ----------
    image_scale : float
        Render the rig scaled by this factor.
    render : RenderOptions
        Look of the images (light direction in the robot base frame).
    joint_noise_rad : float
        Standard deviation of the encoder noise added to the recorded joints (the truth is kept).
    n_not_visible : int
        Extra samples where the board is not visible (turned away or outside the images).
    n_mispaired : int
        Samples whose recorded joints are those of another sample (the image is of their own pose).
    joints : ndarray, shape (N, nq), optional
        Use these configurations (e.g. ``plan-poses`` output) instead of sampling; ones that do not
        show the board are flagged ``not_visible`` in the ground truth.
    max_tilt_deg : float
        Largest angle between the board's normal and the line of sight.
    max_roll_deg : float
        Largest turn of the board about its normal (from "upright" in the image).
    distance_range : tuple of float
        Board distances as multiples of the rig's working distance.
    min_rotation_sep_deg : float
        Sampled board orientations differ from every earlier one by at least this.
    margin_px : float
        Squares stay this far (pixels at scale 1) inside both images.
    check_occlusion : bool
        Reject configurations where the robot's links (or tool geometry) cut a line of sight from a
        camera to the board.
    max_attempts : int
        Pose samples tried per sample.
    pose_convention : str, optional
        Write a pose session in this convention (:mod:`pickplace.calibration.pose_conventions`): each
        sample's tool pose is FK of its recorded joints (so noise and mispairing carry over).
    write_joints : bool
        Write the joints too (False needs ``pose_convention``: a session of poses only).
    camera : str
        ``stereo`` (left/ and right/ images) or ``mono`` (the left camera only, ``images/``).
    draw_robot : bool
        Draw the arm and the gripper (their collision geometry) in the images; where they hide part of
        the board the ground truth counts the hidden corners (``hidden_corners``).
    """

    image_scale: float = 1.0
    render: RenderOptions = field(default_factory=RenderOptions)
    joint_noise_rad: float = 0.0
    n_not_visible: int = 0
    n_mispaired: int = 0
    joints: NDArray[np.float64] | None = None
    max_tilt_deg: float = 40.0
    max_roll_deg: float = 90.0
    distance_range: tuple[float, float] = (0.55, 1.0)
    min_rotation_sep_deg: float = 8.0
    margin_px: float = 8.0
    check_occlusion: bool = True
    max_attempts: int = 3000
    pose_convention: str | None = None
    write_joints: bool = True
    camera: str = "stereo"
    draw_robot: bool = True


@dataclass(frozen=True)
class SessionPose:
    """A configuration and the board pose it gives; ``visible`` false for a deliberately hidden board."""

    q: NDArray[np.float64]
    T_cam_board: NDArray[np.float64]
    visible: bool


class board_geometry_attached:  # noqa: N801 - used as a context manager, reads like a function
    """Context manager: the marker plate attached to the tool for collision checking, removed after."""

    def __init__(self, wc: Workcell) -> None:
        self.wc = wc

    def __enter__(self) -> Workcell:
        m = self.wc.marker
        la = (m.cols + 1) * m.square_m + 2 * m.margin_m
        lb = (m.rows + 1) * m.square_m + 2 * m.margin_m
        c = board_center(m) + np.array([0.0, 0.0, _BOARD_THICKNESS / 2])  # plate behind the print
        T_tool_plate = m.T_tool_board @ make_T(np.eye(3), c)
        r = self.wc.robot
        if _BOARD_GEOM in r.attached_geometry_names():
            r.remove_geometry(_BOARD_GEOM)
        r.add_geometry(
            _BOARD_GEOM,
            coal.Box(la, lb, _BOARD_THICKNESS),
            T_tool_plate,
            parent="tool",
            touch_links=(r.tool_link,),
        )
        return self.wc

    def __exit__(self, *exc) -> None:
        self.wc.robot.remove_geometry(_BOARD_GEOM)


def board_occluded(
    wc: Workcell, q: NDArray, cam_centres_base: list[NDArray], board_pts_base: NDArray, radius: float = 0.002
) -> bool:
    """True when a robot link or tool geometry cuts a line of sight from a camera centre to a board
    point (thin capsules checked with coal against the geometries placed at ``q``).
    """
    r = wc.robot
    pin.forwardKinematics(r.model, r.data, q)
    pin.updateGeometryPlacements(r.model, r.data, r.collision_model, r.geom_data)
    geoms = [
        (g, r.geom_data.oMg[i])
        for i, g in enumerate(r.collision_model.geometryObjects)
        if g.name != _BOARD_GEOM and (g.name in r._robot_geom_names or g.parentJoint != 0)
    ]
    req, res = coal.CollisionRequest(), coal.CollisionResult()
    for c in cam_centres_base:
        for p in board_pts_base:
            d = p - c
            L = float(np.linalg.norm(d))
            z = d / L
            x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
            x /= np.linalg.norm(x)
            R = np.column_stack([x, np.cross(z, x), z])
            length = L - 0.01  # stop short of the board itself
            cap = coal.Capsule(radius, length)
            Tc = coal.Transform3s(R, c + z * (length / 2))
            for g, M in geoms:
                res.clear()
                if coal.collide(cap, Tc, g.geometry, coal.Transform3s(M.rotation, M.translation), req, res):
                    return True
    return False


def corners_hidden(ids: NDArray, camera, T_cam_board: NDArray, m: Marker, board_ident: int = 1) -> int:
    """How many of the board's inner corners that project inside the image land on a pixel (or a
    neighbour) that the board (``board_ident`` in the id buffer ``ids`` (H, W)) does not own: hidden by
    the robot or another primitive. Corners outside the image or on the board's back do not count.
    """
    P = m.object_points() @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
    if float(T_cam_board[:3, 2] @ P.mean(0)) <= 0:  # the printed face turned away
        return 0
    front = P[:, 2] > 0.01
    if not front.any():
        return 0
    uv = np.rint(camera.project(P[front])).astype(int)
    h, w = ids.shape
    ok = (uv[:, 0] >= 1) & (uv[:, 0] < w - 1) & (uv[:, 1] >= 1) & (uv[:, 1] < h - 1)
    n = 0
    for u, v in uv[ok]:
        n += int(not (ids[v - 1 : v + 2, u - 1 : u + 2] == board_ident).all())
    return n


def _pose_of(wc: Workcell, q: NDArray) -> NDArray:
    return invert(wc.T_base_cam) @ wc.robot.fk_tool(q) @ wc.marker.T_tool_board


def _visible(wc: Workcell, rig: StereoRig, q: NDArray, margin: float, check_occlusion: bool) -> bool:
    T = _pose_of(wc, q)
    if not view_ok(rig, wc.marker, T, margin, 70.0):
        return False
    if not check_occlusion:
        return True
    pts_cam = np.vstack([board_outline(wc.marker, 2), board_center(wc.marker)[None]])
    pts_base = (pts_cam @ T[:3, :3].T + T[:3, 3]) @ wc.T_base_cam[:3, :3].T + wc.T_base_cam[:3, 3]
    cl = wc.T_base_cam[:3, 3]
    cr = (wc.T_base_cam @ invert(rig.T_right_left))[:3, 3]
    return not board_occluded(wc, q, [cl, cr], pts_base)


def sample_session_poses(
    wc: Workcell, rig: StereoRig, n: int, rng: np.random.Generator, options: SessionSimOptions | None = None
) -> list[SessionPose]:
    """Collision-free configurations that show the whole board to both cameras, orientations spread.

    A board pose is sampled in the left camera's view (a distance, a point of the image, a tilt from
    facing the camera, a turn about its normal), the tool pose that carries it is solved by
    :func:`pickplace.ik.solve_ik` (collision-checked, the board plate attached to the tool), and the
    result is kept when the board is fully inside both images, not hidden by the robot, and turned at
    least ``min_rotation_sep_deg`` from every earlier sample. When IK reaches fewer than 5 % of the
    sampled board poses (an arm with a small workspace), random configurations are drawn instead and
    kept on the same conditions.
    """
    from pickplace.ik import IKOptions, solve_ik

    opt = options or SessionSimOptions()
    m: Marker = wc.marker
    d0 = working_distance(wc)
    w, h = rig.left.image_size
    Kinv = np.linalg.inv(rig.left.K)
    # bounded by restarts, not by the clock (a time limit would make the result load-dependent)
    ik_opt = IKOptions(
        restarts=12, max_iters=80, time_limit_s=60.0, check_collision=True, diagnose_limits=False
    )
    margin = opt.margin_px * rig.left.image_size[0] / wc.stereo.left.image_size[0]
    T_tool_board_inv = invert(m.T_tool_board)
    poses: list[SessionPose] = []
    ik_tries = ik_ok = 0
    joint_space = False  # switched on when IK rarely reaches the sampled board poses (small arms)

    def keep(q: NDArray, T_cam_board: NDArray) -> bool:
        if any(rotation_error_deg(p.T_cam_board, T_cam_board) < opt.min_rotation_sep_deg for p in poses):
            return False
        return wc.robot.is_collision_free(q) and _visible(wc, rig, q, margin, opt.check_occlusion)

    for k in range(n):
        found = None
        for _attempt in range(opt.max_attempts):
            if joint_space:
                # random configurations, kept when they show the board (FK + projection first: cheap)
                for _ in range(50):
                    q = wc.robot.random_q(rng)
                    T = _pose_of(wc, q)
                    if view_ok(rig, m, T, margin, opt.max_tilt_deg + 5) and keep(q, T):
                        found = SessionPose(q, T, True)
                        break
                if found is not None:
                    break
                continue
            ray = Kinv @ np.array([rng.uniform(0.2, 0.8) * (w - 1), rng.uniform(0.2, 0.8) * (h - 1), 1.0])
            centre = ray / ray[2] * rng.uniform(*opt.distance_range) * d0
            # tilt directions spread evenly over the samples, with jitter
            tilt_dir = 2 * np.pi * (k / max(n, 1)) + rng.uniform(-0.4, 0.4)
            tilt = np.radians(opt.max_tilt_deg) * np.sqrt(rng.uniform(0.1, 1.0))
            R = _facing_rotation(
                centre, tilt, tilt_dir, np.radians(rng.uniform(-opt.max_roll_deg, opt.max_roll_deg))
            )
            T_cam_board = make_T(R, centre - R @ board_center(m))
            if not view_ok(rig, m, T_cam_board, margin, opt.max_tilt_deg + 5):
                continue
            if any(rotation_error_deg(p.T_cam_board, T_cam_board) < opt.min_rotation_sep_deg for p in poses):
                continue
            res = solve_ik(wc.robot, wc.T_base_cam @ T_cam_board @ T_tool_board_inv, wc.home, ik_opt, rng)
            ik_tries += 1
            ik_ok += int(res.success)
            if ik_tries >= 60 and ik_ok < 0.05 * ik_tries:
                joint_space = True
            if res.success and keep(res.q, _pose_of(wc, res.q)):
                found = SessionPose(res.q, _pose_of(wc, res.q), True)
                break
        if found is None:
            raise InputError(
                f"workcell {wc.name}: found only {len(poses)} of {n} reachable poses that show "
                "the board to both cameras — check the rig pose, the marker mount and the "
                "robot's reach"
            )
        poses.append(found)
    return poses


def _hidden_pose(wc: Workcell, rig: StereoRig, rng: np.random.Generator, max_attempts: int) -> SessionPose:
    """A collision-free configuration where the board is not visible (turned away or out of view)."""
    for _ in range(max_attempts):
        q = wc.robot.random_q(rng)
        if not wc.robot.is_collision_free(q):
            continue
        T = _pose_of(wc, q)
        c = T[:3, :3] @ board_center(wc.marker) + T[:3, 3]
        uv = rig.left.project(c[None])[0] if c[2] > 0.05 else None
        facing = float(-T[:3, 2] @ c) < 0  # printed face towards the camera
        w, h = rig.left.image_size
        in_view = uv is not None and 0 <= uv[0] < w and 0 <= uv[1] < h
        if in_view and not facing:
            return SessionPose(q, T, False)  # the back of the board, in view
        if not in_view and rng.uniform() < 0.3:
            return SessionPose(q, T, False)
    raise InputError(f"workcell {wc.name}: no collision-free configuration hides the board")


def simulate_calibration_session(
    workcell: Workcell, poses: int, seed: int, out_dir: str | Path, options: SessionSimOptions | None = None
) -> Path:
    """Write a capture session of the workcell's marker on the tool, with ground truth.

    Output (atomic): the session files (``session.yaml``, ``samples.csv``, ``left/NNNN.png``,
    ``right/NNNN.png``; see :mod:`pickplace.calibration.session`) and ``ground_truth.yaml``: the rig,
    ``T_tool_board``, ``board``, ``samples: [{index, T_cam_board, q_true, q_recorded, bad}]`` with
    ``bad`` null, ``"not_visible"`` or ``"mispaired"``. With ``options.pose_convention`` the session
    records the tool poses (FK of the recorded joints) in that convention, with or without the joints
    (``options.write_joints``).

    Parameters
    ----------
    workcell : Workcell
        Gives the rig, the robot, the marker and its mount.
    poses : int
        Samples showing the board (ignored when ``options.joints`` is given); ``n_not_visible`` more
        are added.
    seed : int
    out_dir : path
    options : SessionSimOptions, optional

    Returns
    -------
    Path
        ``out_dir``.
    """
    out_dir = check_output_path(out_dir, [workcell.path], folder=True)  # before rendering, not after
    opt = options or SessionSimOptions()
    base_rig = require_rig(workcell, "simulate calibration")
    if workcell.marker is None:
        raise InputError(f"workcell {workcell.name}: no 'marker' (the chessboard on the tool)")
    if opt.n_not_visible < 0 or opt.n_mispaired < 0 or opt.joint_noise_rad < 0:
        raise InputError("`n_not_visible`, `n_mispaired` and `joint_noise_rad` must be >= 0")
    if opt.pose_convention is not None:
        from pickplace.calibration.pose_conventions import get_convention

        get_convention(opt.pose_convention)  # an unknown name before rendering
    elif not opt.write_joints:
        raise InputError("a session of poses only (no joints) needs a `pose_convention`")
    if opt.camera not in ("stereo", "mono"):
        raise InputError(f"`camera` {opt.camera}: use stereo or mono")
    rig = scaled_rig(base_rig, opt.image_scale)
    rng = np.random.default_rng(seed)
    robot = workcell.robot
    with board_geometry_attached(workcell):
        if opt.joints is not None:
            Q = np.asarray(opt.joints, float).reshape(-1, robot.nq)
            margin = opt.margin_px * opt.image_scale
            good = [
                SessionPose(
                    robot.check_q(q),
                    _pose_of(workcell, q),
                    _visible(workcell, rig, q, margin, opt.check_occlusion),
                )
                for q in Q
            ]
        else:
            if poses < 1:
                raise InputError(f"`poses`: need at least 1, got {poses}")
            good = sample_session_poses(workcell, rig, poses, rng, opt)
        hidden = [_hidden_pose(workcell, rig, rng, 20000) for _ in range(opt.n_not_visible)]
    samples = list(good)
    for hp in hidden:
        samples.insert(int(rng.integers(0, len(samples) + 1)), hp)
    visible_idx = [i for i, s in enumerate(samples) if s.visible]
    if opt.n_mispaired > 0 and len(visible_idx) < 2:
        raise InputError("`n_mispaired` needs at least 2 samples that show the board")
    if opt.n_mispaired > len(visible_idx):
        raise InputError(f"`n_mispaired` {opt.n_mispaired}: only {len(visible_idx)} samples show the board")
    mis = (
        sorted(int(i) for i in rng.choice(visible_idx, opt.n_mispaired, replace=False))
        if opt.n_mispaired
        else []
    )
    q_rec = [s.q.copy() for s in samples]
    for i in mis:
        # the joints of another sample, the most different one among a few (a realistic slip)
        others = [j for j in visible_idx if j != i]
        cand = rng.choice(others, min(3, len(others)), replace=False)
        j = max(cand, key=lambda j: float(np.linalg.norm(samples[j].q - samples[i].q)))
        q_rec[i] = samples[int(j)].q.copy()
    if opt.joint_noise_rad > 0:
        q_rec = [q + rng.normal(0.0, opt.joint_noise_rad, q.shape) for q in q_rec]
    bad = [
        "not_visible" if not s.visible else ("mispaired" if i in mis else None) for i, s in enumerate(samples)
    ]

    s_ = opt.render.supersample
    rends = (Renderer(rig.left, s_), Renderer(rig.right, s_))
    static = obstacle_prims(workcell)
    T_cam_base = invert(workcell.T_base_cam)
    T_views = (T_cam_base, rig.T_right_left @ T_cam_base)
    t0 = 1000.0
    rec = []
    hidden_corners = []
    with atomic_output_dir(out_dir, [workcell.path], kind="simulate calibration") as tmp:
        for i, sp in enumerate(samples):
            T_base_board = robot.fk_tool(sp.q) @ workcell.marker.T_tool_board
            prims = [*static, board_prim(workcell.marker, T_base_board, ident=1)]
            if opt.draw_robot:
                from pickplace.sim.robot_render import robot_drawing

                prims += robot_drawing(robot).prims(sp.q)
            paths = image_paths(tmp, i, opt.camera)
            hidden = []
            for k in range(2 if opt.camera == "stereo" else 1):
                img, ids = rends[k].render(
                    prims, T_views[k], opt.render, np.random.default_rng([seed, i, k]), return_ids=True
                )
                write_png(paths[k], img)
                hidden.append(
                    corners_hidden(ids, rends[k].camera, T_views[k] @ T_base_board, workcell.marker)
                )
            hidden_corners.append(hidden)
            t = t0 + 4.0 * i
            T_rec = robot.fk_tool(q_rec[i]) if opt.pose_convention is not None else None
            rec.append(
                Sample(
                    i,
                    t,
                    t + 0.0004,
                    t + float(rng.uniform(0.002, 0.012)),
                    q_rec[i] if opt.write_joints else np.zeros(0),
                    *image_paths(out_dir, i, opt.camera),
                    T_base_tool=T_rec,
                )
            )
        sess = CaptureSession(
            workcell.marker.cols,
            workcell.marker.rows,
            workcell.marker.square_m,
            robot.name,
            robot.tool_link,
            tuple(robot.joint_names) if opt.write_joints else (),
            created=datetime.now(UTC).isoformat(timespec="seconds"),
            notes=f"simulated by pickplace (seed {seed}, workcell {workcell.name}); T_tool_board is "
            "relative to the workcell's tool (TCP) frame",
            samples=tuple(rec),
            pose_convention=opt.pose_convention,
            camera=opt.camera,
        )
        write_session(tmp, sess)
        gt = rig_truth(rig, workcell.T_base_cam)
        gt["T_tool_board"] = workcell.marker.T_tool_board.tolist()
        m = workcell.marker
        gt["board"] = {
            "cols": m.cols,
            "rows": m.rows,
            "square_m": m.square_m,
            "margin_m": m.margin_m,
            "origin_square": "white",
        }
        gt["joint_names"] = list(robot.joint_names)
        gt["joint_noise_rad"] = opt.joint_noise_rad
        gt["samples"] = [
            {
                "index": i,
                "T_cam_board": sp.T_cam_board.tolist(),
                "q_true": sp.q.tolist(),
                "q_recorded": q_rec[i].tolist(),
                "bad": bad[i],
                "hidden_corners": hidden_corners[i],
            }
            for i, sp in enumerate(samples)
        ]
        gt["image_scale"] = opt.image_scale
        gt["seed"] = int(seed)
        gt["provenance"] = provenance({"workcell": workcell.path} if workcell.path else None)
        atomic_write_yaml(tmp / "ground_truth.yaml", gt)
    return out_dir


def read_joints_csv(path: str | Path, joint_names: list[str]) -> NDArray[np.float64]:
    """Joint configurations (N, nq) from a ``poses.csv`` (header of joint names), in ``joint_names``
    order (:func:`pickplace.calibration.poses.read_poses_csv`).
    """
    from pickplace.calibration.poses import read_poses_csv

    return read_poses_csv(path, list(joint_names))
