"""Synthetic eye-in-hand capture sessions: the camera(s) on the tool, the workcell's board fixed on the table.

The camera (the workcell's stereo rig, or its left camera alone) rides on the tool at ``T_tool_cam`` and
looks at the board lying at ``T_base_board``; each sample is a camera pose drawn around the board (tilted
up to ``max_tilt_deg``, at a random distance, rolled) and the tool pose that puts the camera there. The
session is a pose session (``m_quat_xyzw``): the tool poses are what a controller would report; the arm's
reach is not modelled (so only the tool geometry is drawn; with ``joints`` the whole arm is). Ground truth:
``T_tool_cam``, ``T_base_board`` and each sample's ``T_cam_board`` and true tool pose; ``bad`` marks the
mispaired samples (whose recorded tool pose is another sample's).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.session import CaptureSession, Sample, image_paths, write_session
from pickplace.errors import InputError
from pickplace.geometry import invert, look_at, make_T, rotation_error_deg, rotvec_to_R
from pickplace.io import atomic_output_dir, atomic_write_yaml, check_output_path, provenance
from pickplace.sim.common import require_rig, rig_truth, scaled_rig, working_distance, write_png
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import obstacle_prims
from pickplace.sim.stereo import board_prim
from pickplace.workcell import Workcell

__all__ = [
    "DEFAULT_T_TOOL_CAM",
    "EyeInHandSimOptions",
    "default_board_pose",
    "look_configuration",
    "simulate_eye_in_hand_session",
]

#: A wrist camera 8 cm out along the tool's z, 5 cm to the side, looking along the tool's z.
DEFAULT_T_TOOL_CAM = make_T(rotvec_to_R([0.0, 0.0, np.pi / 2]), [0.05, 0.0, 0.08])


@dataclass(frozen=True)
class EyeInHandSimOptions:
    """Options of :func:`simulate_eye_in_hand_session`.

    Attributes
    ----------
    camera : str
        ``stereo`` or ``mono`` (the rig's left camera).
    T_tool_cam : ndarray, shape (4, 4)
        The camera on the tool (the left camera's optical frame).
    T_base_board : ndarray, shape (4, 4), optional
        The board's pose; default :func:`default_board_pose`.
    image_scale : float
    render : RenderOptions
    n_mispaired : int
        Samples whose recorded tool pose is that of another sample.
    max_tilt_deg : float
        Largest angle between the line of sight and the board's normal.
    distance_range : tuple of float
        Camera-to-board distances as multiples of the rig's working distance.
    min_rotation_sep_deg : float
        Camera orientations differ from every earlier one by at least this.
    margin_px : float
        The board's corners stay this far inside every image.
    max_attempts : int
    joints : ndarray, shape (N, nq), optional
        Take the camera poses from these configurations (``calibrate plan-poses --setup eye-in-hand``):
        the session is then a joint session (FK of the recorded joints), not a pose session.
    draw_robot : bool
        Draw the robot: the links and the tool geometry at ``joints``, or (a pose session) the tool
        geometry alone at each tool pose.
    """

    camera: str = "stereo"
    T_tool_cam: NDArray[np.float64] = field(default_factory=lambda: DEFAULT_T_TOOL_CAM.copy())
    T_base_board: NDArray[np.float64] | None = None
    image_scale: float = 1.0
    render: RenderOptions = field(default_factory=RenderOptions)
    n_mispaired: int = 0
    max_tilt_deg: float = 40.0
    distance_range: tuple[float, float] = (0.5, 0.9)
    min_rotation_sep_deg: float = 6.0
    margin_px: float = 12.0
    max_attempts: int = 20000
    joints: NDArray[np.float64] | None = None
    draw_robot: bool = True


def default_board_pose(wc: Workcell) -> NDArray[np.float64]:
    """The board lying face up on the table, 0.5 m in front of the robot (its centre there)."""
    m = wc.marker
    if m is None:
        raise InputError(f"workcell {wc.name}: no 'marker' (the board's size is taken from it)")
    z = wc.table.z_top + 0.002 if wc.table is not None else 0.0
    centre = m.object_points().mean(0)
    # the printed face looks along the board's -z: turn it upwards (board z down)
    R = np.diag([1.0, -1.0, -1.0])
    return make_T(R, np.array([0.5, 0.0, z]) - R @ centre)


def _sample_camera_poses(wc, rig, T_base_board, n, rng, opt, margin):
    obj = wc.marker.object_points()
    centre = T_base_board[:3, :3] @ obj.mean(0) + T_base_board[:3, 3]
    normal = -T_base_board[:3, 2]  # the printed face's direction
    d0 = working_distance(wc)
    w, h = rig.image_size
    out: list[NDArray[np.float64]] = []
    for _ in range(opt.max_attempts):
        if len(out) == n:
            break
        tilt = np.radians(rng.uniform(0.0, opt.max_tilt_deg))
        az = rng.uniform(-np.pi, np.pi)
        a = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
        a /= np.linalg.norm(a)
        b = np.cross(normal, a)
        ray = np.cos(tilt) * normal + np.sin(tilt) * (np.cos(az) * a + np.sin(az) * b)
        eye = centre + ray * d0 * rng.uniform(*opt.distance_range)
        T_base_cam = look_at(eye, centre + rng.normal(0.0, 0.03, 3), up=rng.normal(size=3))
        T_cam_board = invert(T_base_cam) @ T_base_board
        P = obj @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
        if np.any(P[:, 2] < 0.1):
            continue
        uvs = rig.project(P) if opt.camera == "stereo" else (rig.left.project(P),)
        if not all(
            np.all((u[:, 0] > margin) & (u[:, 0] < w - margin) & (u[:, 1] > margin) & (u[:, 1] < h - margin))
            for u in uvs
        ):
            continue
        if any(rotation_error_deg(T_base_cam, T) < opt.min_rotation_sep_deg for T in out):
            continue
        out.append(T_base_cam)
    if len(out) < n:
        raise InputError(
            f"found {len(out)} of {n} camera poses that see the whole board — fewer `poses`, a larger "
            "`max_tilt_deg` or a smaller `margin_px`"
        )
    return out


def _robot_prims(robot, Q, T_tool_true, i: int) -> list:
    """The robot at sample ``i``: links and tool at its joints, or the tool geometry at its tool pose."""
    from pickplace.sim.robot_render import robot_drawing

    d = robot_drawing(robot)
    return d.prims(Q[i]) if Q is not None else d.tool_prims(T_tool_true[i])


def simulate_eye_in_hand_session(
    workcell: Workcell, poses: int, seed: int, out_dir: str | Path, options: EyeInHandSimOptions | None = None
) -> Path:
    """Write an eye-in-hand capture session (a pose session, stereo or mono) with ground truth.

    Parameters
    ----------
    workcell : Workcell
        Gives the rig (intrinsics), the board (its ``marker``'s geometry) and the table.
    poses : int
        Samples.
    seed : int
    out_dir : path
        Written atomically; refused when it would replace something not written by pickplace.
    options : EyeInHandSimOptions, optional

    Returns
    -------
    Path
        ``out_dir``.
    """
    out_dir = check_output_path(out_dir, [workcell.path], folder=True)
    opt = options or EyeInHandSimOptions()
    if opt.camera not in ("stereo", "mono"):
        raise InputError(f"`camera` {opt.camera}: use stereo or mono")
    robot = workcell.robot
    Q = None if opt.joints is None else np.asarray(opt.joints, float).reshape(-1, robot.nq)
    if Q is not None:
        poses = len(Q)
    if poses < 3:
        raise InputError(f"`poses`: need at least 3, got {poses}")
    if opt.n_mispaired < 0 or opt.n_mispaired > poses // 3:
        raise InputError(f"`n_mispaired` {opt.n_mispaired}: between 0 and a third of `poses`")
    rig = scaled_rig(require_rig(workcell, "simulate calibration"), opt.image_scale)
    T_base_board = default_board_pose(workcell) if opt.T_base_board is None else np.asarray(opt.T_base_board)
    T_tool_cam = np.asarray(opt.T_tool_cam, float)
    rng = np.random.default_rng(seed)
    if Q is None:
        cams = _sample_camera_poses(
            workcell, rig, T_base_board, poses, rng, opt, opt.margin_px * opt.image_scale
        )
    else:
        cams = [robot.fk_tool(robot.check_q(q)) @ T_tool_cam for q in Q]
    T_tool_true = [T @ invert(T_tool_cam) for T in cams]
    mis = sorted(int(i) for i in rng.choice(poses, opt.n_mispaired, replace=False)) if opt.n_mispaired else []
    T_rec = list(T_tool_true)
    q_rec = None if Q is None else [q.copy() for q in Q]
    for i in mis:  # the pose of the most different of a few other samples (a realistic slip)
        cand = rng.choice([j for j in range(poses) if j != i], 3, replace=False)
        j = max(cand, key=lambda j: float(np.linalg.norm(T_tool_true[j][:3, 3] - T_tool_true[i][:3, 3])))
        T_rec[i] = T_tool_true[int(j)]
        if q_rec is not None:
            q_rec[i] = Q[int(j)].copy()
    s_ = opt.render.supersample
    rends = (Renderer(rig.left, s_), Renderer(rig.right, s_))
    prims = [*obstacle_prims(workcell), board_prim(workcell.marker, T_base_board)]
    m = workcell.marker
    rec = []
    with atomic_output_dir(out_dir, [workcell.path], kind="simulate calibration") as tmp:
        for i, T_base_cam in enumerate(cams):
            T_cam_base = invert(T_base_cam)
            views = (T_cam_base, rig.T_right_left @ T_cam_base)
            paths = image_paths(tmp, i, opt.camera)
            drawn = [*prims, *_robot_prims(robot, Q, T_tool_true, i)] if opt.draw_robot else prims
            for k in range(2 if opt.camera == "stereo" else 1):
                img = rends[k].render(drawn, views[k], opt.render, np.random.default_rng([seed, i, k]))
                write_png(paths[k], img)
            t = 1000.0 + 4.0 * i
            rec.append(
                Sample(
                    i,
                    t,
                    t + 0.0004,
                    t + float(rng.uniform(0.002, 0.012)),
                    np.zeros(0) if q_rec is None else q_rec[i],
                    *image_paths(out_dir, i, opt.camera),
                    T_base_tool=T_rec[i] if q_rec is None else None,
                )
            )
        sess = CaptureSession(
            m.cols,
            m.rows,
            m.square_m,
            robot.name,
            robot.tool_link,
            () if q_rec is None else tuple(robot.joint_names),
            created=datetime.now(UTC).isoformat(timespec="seconds"),
            notes=f"simulated eye-in-hand by pickplace (seed {seed}, workcell {workcell.name})",
            samples=tuple(rec),
            pose_convention="m_quat_xyzw" if q_rec is None else None,
            setup="eye-in-hand",
            camera=opt.camera,
        )
        write_session(tmp, sess)
        gt = rig_truth(rig, np.eye(4))
        del gt["T_base_cam"]  # the camera moves with the tool
        gt.update(
            {
                "setup": "eye-in-hand",
                "camera": opt.camera,
                "T_tool_cam": T_tool_cam.tolist(),
                "T_base_board": np.asarray(T_base_board).tolist(),
                "board": {"cols": m.cols, "rows": m.rows, "square_m": m.square_m, "margin_m": m.margin_m},
                "samples": [
                    {
                        "index": i,
                        "T_cam_board": (invert(T) @ T_base_board).tolist(),
                        "T_base_tool_true": T_tool_true[i].tolist(),
                        "bad": "mispaired" if i in mis else None,
                    }
                    for i, T in enumerate(cams)
                ],
                "image_scale": opt.image_scale,
                "seed": int(seed),
                "provenance": provenance({"workcell": workcell.path} if workcell.path else None),
            }
        )
        atomic_write_yaml(tmp / "ground_truth.yaml", gt)
    return out_dir


def look_configuration(
    wc: Workcell, T_tool_cam: NDArray[np.float64], height_m: float = 0.6
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """A collision-free configuration from which a wrist camera looks at the table area the scene
    simulator places objects in (the centre of their placements over a few draws).

    The camera is put ``height_m`` above that centre (and, when the arm cannot reach there, lower or
    pulled back towards the robot, looking down at an angle), image up along the base's +x; the first
    pose IK reaches without collision is taken.

    Returns
    -------
    q : ndarray, shape (nq,)
    T_base_cam : ndarray, shape (4, 4)
        The left camera's pose there.
    """
    from pickplace.ik.numerical import solve_ik
    from pickplace.sim.scene import SceneSimOptions, sample_scene

    pts = [
        o.T_base_obj[:3, 3]
        for k in range(12)
        for o in sample_scene(wc, np.random.default_rng(k), SceneSimOptions()).objects
    ]
    target = np.mean(pts, axis=0) if pts else np.array([0.5, 0.0, 0.0])
    back = -target[:2] / max(np.linalg.norm(target[:2]), 1e-9)  # towards the robot's base
    for h in (height_m, height_m + 0.1, height_m - 0.1):
        for pull in (0.0, 0.15, 0.3):
            for yaw in np.radians([0, 90, 180, 270, 45, 135, 225, 315]):
                up = np.array([np.cos(yaw), np.sin(yaw), 0.0])
                eye = target + np.array([pull * back[0], pull * back[1], h])
                T_base_cam = look_at(eye, target, up=up)
                res = solve_ik(wc.robot, T_base_cam @ invert(T_tool_cam), wc.home)
                if res.q is not None:
                    return np.asarray(res.q, float), wc.robot.fk_tool(res.q) @ T_tool_cam
    raise InputError(f"workcell {wc.name}: no collision-free configuration looks at the table from the wrist")
