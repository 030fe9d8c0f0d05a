"""The ``simulate`` stages: synthetic stereo images of a workcell with exact ground truth.

Each function renders into an output folder that is built aside and moved into place only when
complete (:func:`pickplace.io.atomic_output_dir`, called by the simulators), and refuses an ``out``
that is an input or a folder pickplace did not write before it renders anything.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, load, non_negative, positive
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    from pickplace.sim.render import RenderOptions

__all__ = ["render_options", "simulate_stereo_stage", "simulate_session_stage", "simulate_scene_stage"]


def render_options(
    noise: float = 2.0, blur: float = 0.0, vignetting: float = 0.0, gray: bool = False
) -> RenderOptions:
    """The look of simulated images, with each parameter checked.

    Parameters
    ----------
    noise : float
        Sensor noise sigma, grey levels, >= 0.
    blur : float
        Gaussian blur sigma, pixels, >= 0.
    vignetting : float
        Relative darkening at the image corners, in [0, 1).
    gray : bool
        Single-channel images.

    Returns
    -------
    RenderOptions
    """
    from pickplace.sim.render import RenderOptions

    non_negative("noise", noise)
    non_negative("blur", blur)
    if not 0 <= vignetting < 1:
        raise InputError(f"`vignetting`: must be in [0, 1), got {vignetting}")
    return RenderOptions(noise_sigma=noise, blur_sigma=blur, vignetting=vignetting, gray=gray)


def simulate_stereo_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    views: int = 20,
    seed: int = 0,
    *,
    noise: float = 2.0,
    blur: float = 0.0,
    vignetting: float = 0.0,
    image_scale: float = 1.0,
    color: bool = False,
    board: tuple[int, int] | None = None,
    square: float | None = None,
) -> StageResult:
    """``simulate stereo-calibration``: stereo pairs of a hand-held chessboard, with ground truth.

    Parameters
    ----------
    out : path
        Output folder: ``left/NNNN.png``, ``right/NNNN.png``, ``ground_truth.yaml``.
    workcell : str or path, optional
        Workcell YAML or shipped name (default ``ur5_table``).
    views : int
        Number of stereo pairs, >= 1.
    seed : int
        Random seed of the poses and the noise.
    noise, blur, vignetting : float
        Look of the images (see :func:`render_options`).
    image_scale : float
        Render the rig scaled by this factor.
    color : bool
        BGR images (default gray).
    board : (int, int), optional
        Chessboard inner corners (cols, rows); default the workcell's marker. Goes with ``square``.
    square : float, optional
        Square size of ``board``, metres.

    Returns
    -------
    StageResult
        ``outputs["images"]``: the folder.
    """
    import numpy as np

    from pickplace.sim.stereo import StereoSimOptions, simulate_stereo_calibration
    from pickplace.workcell import Marker

    wc = load(workcell)
    marker = None
    if board is not None or square is not None:
        if board is None or square is None:
            raise InputError("`board` and `square` go together (e.g. 9x6 and 0.03 m)")
        positive("square", square)
        marker = Marker(board[0], board[1], square, np.eye(4), margin_m=square)
    positive("image_scale", image_scale)
    rend = replace(
        render_options(noise, blur, vignetting, gray=not color), light_dir=StereoSimOptions().render.light_dir
    )
    opt = StereoSimOptions(image_scale=image_scale, render=rend, board=marker)
    path = simulate_stereo_calibration(wc, views, seed, out, opt)
    return StageResult(
        outputs={"images": Path(path)},
        lines=(f"wrote {views} stereo pairs and ground_truth.yaml to {path}",),
    )


def simulate_session_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    poses: int = 20,
    seed: int = 0,
    *,
    joints_from: PathLike | None = None,
    joint_noise_deg: float = 0.0,
    mispaired: int = 0,
    not_visible: int = 0,
    noise: float = 2.0,
    blur: float = 0.0,
    vignetting: float = 0.0,
    image_scale: float = 1.0,
    gray: bool = False,
    pose_convention: str | None = None,
    joints: bool = True,
    setup: str = "eye-to-hand",
    camera: str = "stereo",
    robot: bool = True,
) -> StageResult:
    """``simulate calibration``: a capture session in one of the four setups, with ground truth.

    Parameters
    ----------
    out : path
        Output session folder (``session.yaml``, ``samples.csv``, ``left/``, ``right/``,
        ``ground_truth.yaml``).
    workcell : str or path, optional
        Workcell YAML or shipped name.
    poses : int
        Samples showing the board (ignored with ``joints_from``).
    seed : int
        Random seed.
    joints_from : path, optional
        CSV of joint configurations (``calibrate plan-poses`` output) used as the poses.
    joint_noise_deg : float
        Encoder noise added to the recorded joints, degrees.
    mispaired, not_visible : int
        Samples with another sample's joints; samples where the board is not visible.
    noise, blur, vignetting, image_scale, gray
        Look of the images (see :func:`render_options`).
    pose_convention : str, optional
        Write a pose session: the tool poses in this convention (``m_quat_xyzw``, ``mm_abc_deg``, ...).
    joints : bool
        Write the joints too (False: poses only; needs ``pose_convention``).
    setup : str
        ``eye-to-hand`` (the marker on the tool, the workcell's fixed rig) or ``eye-in-hand`` (the rig on
        the tool, the board on the table: a pose session in ``m_quat_xyzw``,
        :func:`pickplace.sim.eye_in_hand.simulate_eye_in_hand_session`; joint options do not apply).
    camera : str
        ``stereo`` or ``mono`` (the rig's left camera only).
    robot : bool
        Draw the arm and the gripper (their collision geometry; eye-in-hand pose sessions: the tool
        geometry) in the images.

    Returns
    -------
    StageResult
        ``outputs["session"]``: the folder.
    """
    import numpy as np

    from pickplace.sim.session import SessionSimOptions, read_joints_csv, simulate_calibration_session

    wc = load(workcell)
    positive("image_scale", image_scale)
    if setup == "eye-in-hand":
        from pickplace.sim.eye_in_hand import EyeInHandSimOptions, simulate_eye_in_hand_session

        given = [
            f"`{k}`"
            for k, v in (
                ("pose_convention", pose_convention),
                ("not_visible", not_visible),
                ("joint_noise_deg", joint_noise_deg),
            )
            if v
        ]
        if given:
            raise InputError(f"{', '.join(given)}: not for the eye-in-hand simulator")
        q_eih = read_joints_csv(joints_from, wc.robot.joint_names) if joints_from else None
        eo = EyeInHandSimOptions(
            joints=q_eih,
            camera=camera,
            image_scale=image_scale,
            render=render_options(noise, blur, vignetting, gray),
            n_mispaired=mispaired,
            draw_robot=robot,
        )
        path = simulate_eye_in_hand_session(wc, poses, seed, out, eo)
        poses = len(q_eih) if q_eih is not None else poses
        return StageResult(
            outputs={"session": Path(path)},
            lines=(
                f"wrote an eye-in-hand {camera} session of {poses} samples and ground_truth.yaml to {path}",
            ),
        )
    if setup != "eye-to-hand":
        raise InputError(f"`setup` {setup}: use eye-to-hand or eye-in-hand")
    q_from = read_joints_csv(joints_from, wc.robot.joint_names) if joints_from else None
    opt = SessionSimOptions(
        image_scale=image_scale,
        render=render_options(noise, blur, vignetting, gray),
        joint_noise_rad=float(np.radians(joint_noise_deg)),
        n_mispaired=mispaired,
        n_not_visible=not_visible,
        joints=q_from,
        pose_convention=pose_convention,
        write_joints=joints,
        camera=camera,
        draw_robot=robot,
    )
    n = len(q_from) if q_from is not None else poses
    path = simulate_calibration_session(wc, n, seed, out, opt)
    return StageResult(
        outputs={"session": Path(path)},
        lines=(f"wrote a capture session of {n} samples and ground_truth.yaml to {path}",),
    )


def simulate_scene_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    seed: int = 0,
    *,
    objects: Sequence[str] | None = None,
    distractors: int | None = None,
    noise: float = 2.0,
    blur: float = 0.0,
    vignetting: float = 0.0,
    image_scale: float = 1.0,
    joints: Sequence[float] | None = None,
    difficulty: str = "easy",
    robot: bool = True,
) -> StageResult:
    """``simulate scene``: one stereo pair of the table with the workcell's objects, with ground truth.

    Parameters
    ----------
    out : path
        Output folder: ``left.png``, ``right.png``, ``ground_truth.yaml``.
    workcell : str or path, optional
        Workcell YAML or shipped name.
    seed : int
        Random seed of the object poses and the noise.
    objects : sequence of str, optional
        Names of the objects to place (default all of the workcell's).
    distractors : int, optional
        Random boxes in colours no object's HSV range matches (default: the preset's, 0 but for
        ``hard``).
    noise, blur, vignetting, image_scale
        Look of the images (see :func:`render_options`).
    difficulty : str
        ``easy`` (the original scenes), ``cluttered`` or ``hard``
        (:func:`pickplace.sim.scene.scene_preset`: instances, touching objects, the gripper over one,
        gradient and spot light).
    robot : bool
        Draw the arm and the gripper (False: the images of the scene without the robot).
    joints : sequence of float, optional
        Seen by the rig on the tool (eye-in-hand: the simulator's wrist mount
        :data:`pickplace.sim.eye_in_hand.DEFAULT_T_TOOL_CAM`) with the arm at these joints (radians),
        instead of the workcell's fixed rig; the ground truth records the camera pose and the joints.

    Returns
    -------
    StageResult
        ``outputs["scene"]``: the folder.
    """
    from pickplace.sim.scene import SceneSimOptions, scene_preset, simulate_scene

    preset = scene_preset(difficulty)
    n_dis = preset.pop("n_distractors", 0) if distractors is None else distractors
    preset.pop("n_distractors", None)
    wc = load(workcell)
    names = None
    if objects:
        names = tuple(objects)
        for n in names:
            wc.object(n)  # InputError naming the known objects
    positive("image_scale", image_scale)
    T_view = q_view = None
    if joints is not None:
        from pickplace.sim.eye_in_hand import DEFAULT_T_TOOL_CAM

        q_view = wc.robot.check_q(joints)
        T_view = wc.robot.fk_tool(q_view) @ DEFAULT_T_TOOL_CAM
    opt = SceneSimOptions(
        image_scale=image_scale,
        render=render_options(noise, blur, vignetting),
        n_distractors=n_dis,
        objects=names,
        T_base_cam=T_view,
        draw_robot=robot,
        q_robot=q_view,
        **preset,
    )
    path = simulate_scene(wc, seed, out, opt)
    if joints is not None:
        from pickplace.io import atomic_write_yaml, read_yaml
        from pickplace.sim.eye_in_hand import DEFAULT_T_TOOL_CAM

        gt = read_yaml(Path(path) / "ground_truth.yaml")
        gt.update(
            setup="eye-in-hand", joints=[float(v) for v in joints], T_tool_cam=DEFAULT_T_TOOL_CAM.tolist()
        )
        atomic_write_yaml(Path(path) / "ground_truth.yaml", gt)
    return StageResult(
        outputs={"scene": Path(path)},
        lines=(f"wrote left.png, right.png and ground_truth.yaml ({difficulty} scene) to {path}",),
    )
