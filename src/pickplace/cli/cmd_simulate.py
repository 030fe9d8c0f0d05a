"""``pickplace simulate stereo-calibration | calibration | scene``: synthetic images with ground truth."""

from __future__ import annotations

import argparse

from pickplace.cli._common import SCENE_DIFFICULTIES, add_workcell_arg, emit, group, parse_board
from pickplace.errors import InputError

ORDER = 15


def _common(p: argparse.ArgumentParser, noise: float) -> None:
    add_workcell_arg(p)
    p.add_argument("--seed", type=int, default=0, help="random seed (poses and noise; default 0)")
    p.add_argument("--out", required=True, help="output folder (replaced atomically)")
    p.add_argument(
        "--noise", type=float, default=noise, help=f"sensor noise sigma, grey levels (default {noise})"
    )
    p.add_argument("--blur", type=float, default=0.0, help="Gaussian blur sigma, pixels (default 0)")
    p.add_argument(
        "--vignetting",
        type=float,
        default=0.0,
        help="relative darkening at the image corners, e.g. 0.3 (default 0)",
    )
    p.add_argument(
        "--image-scale",
        type=float,
        default=1.0,
        help="render the rig scaled by this factor, e.g. 0.5 for small images (default 1)",
    )


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "simulate", "synthetic stereo images of a workcell with exact ground truth")
    p = g.add_parser("stereo-calibration", help="stereo pairs of a hand-held chessboard")
    _common(p, 2.0)
    p.add_argument("--views", type=int, default=20, help="number of stereo pairs (default 20)")
    p.add_argument("--color", action="store_true", help="BGR images (default gray)")
    p.add_argument("--board", help="chessboard COLSxROWS inner corners (default: the workcell's marker)")
    p.add_argument("--square", type=float, help="square size of --board, metres")
    p.set_defaults(func=run_stereo)

    p = g.add_parser(
        "calibration", help="a capture session: the marker on the tool at N joint configurations"
    )
    _common(p, 2.0)
    p.add_argument("--poses", type=int, default=20, help="number of samples (default 20)")
    p.add_argument(
        "--joint-noise-deg",
        type=float,
        default=0.0,
        help="encoder noise added to the recorded joints, degrees (default 0)",
    )
    p.add_argument(
        "--mispaired",
        type=int,
        default=0,
        help="samples whose recorded joints belong to another sample's image (default 0)",
    )
    p.add_argument(
        "--not-visible", type=int, default=0, help="samples where the board is not visible (default 0)"
    )
    p.add_argument(
        "--joints-from",
        help="CSV of joint configurations (plan-poses output) to use as the poses instead of sampling them",
    )
    p.add_argument("--gray", action="store_true", help="single-channel images (default BGR)")
    p.add_argument(
        "--pose-convention",
        help="also record the tool poses in this convention (a pose session): m_quat_xyzw, "
        "mm_quat_wxyz (abb), m_rotvec (ur), mm_abc_deg (kuka), m_rpy, m_rpy_deg, m_matrix, ... "
        "(docs/formats.md)",
    )
    p.add_argument(
        "--no-joints", action="store_true", help="with --pose-convention: record the poses only, no joints"
    )
    p.add_argument(
        "--setup",
        choices=("eye-to-hand", "eye-in-hand"),
        default="eye-to-hand",
        help="eye-to-hand (default: the workcell's rig, the marker on the tool) or eye-in-hand (the rig on "
        "the tool, the board on the table; a pose session)",
    )
    p.add_argument(
        "--camera",
        choices=("stereo", "mono"),
        default="stereo",
        help="stereo (default) or the left camera only",
    )
    p.add_argument(
        "--no-robot", action="store_true", help="do not draw the arm and the gripper (the older images)"
    )
    p.set_defaults(func=run_session)

    p = g.add_parser("scene", help="one stereo pair of the table with the workcell's objects")
    _common(p, 2.0)
    p.add_argument(
        "--distractors",
        type=int,
        default=None,
        help="random boxes in colours no object's HSV range matches (default 0; 3 with --difficulty hard)",
    )
    p.add_argument(
        "--difficulty",
        choices=SCENE_DIFFICULTIES,
        default="easy",
        help="easy (default: one instance each, apart), cluttered or hard (several instances, objects "
        "touching, the gripper over one, gradient and spot light)",
    )
    p.add_argument(
        "--no-robot", action="store_true", help="do not draw the arm and the gripper (the older images)"
    )
    p.add_argument("--objects", help="comma-separated object names to place (default all)")
    p.add_argument(
        "--joints",
        metavar="Q1,...,QN",
        help="seen by the rig on the tool (eye-in-hand, the simulator's wrist mount) with the arm at these "
        "joints (radians), instead of the workcell's fixed rig",
    )
    p.set_defaults(func=run_scene)


def _look(args: argparse.Namespace) -> dict:
    return dict(noise=args.noise, blur=args.blur, vignetting=args.vignetting, image_scale=args.image_scale)


def run_stereo(args: argparse.Namespace) -> int:
    from pickplace.stages import simulate_stereo_stage

    board = None
    if args.board or args.square:
        if not (args.board and args.square):
            raise InputError("--board and --square go together (e.g. --board 9x6 --square 0.03)")
        board = parse_board(args.board)
        if board is None:
            raise InputError("--board: give COLSxROWS, not 'auto'")
    res = simulate_stereo_stage(
        args.out,
        args.workcell,
        args.views,
        args.seed,
        color=args.color,
        board=board,
        square=args.square if board else None,
        **_look(args),
    )
    return emit(res)


def run_session(args: argparse.Namespace) -> int:
    from pickplace.stages import simulate_session_stage

    res = simulate_session_stage(
        args.out,
        args.workcell,
        args.poses,
        args.seed,
        joints_from=args.joints_from,
        joint_noise_deg=args.joint_noise_deg,
        mispaired=args.mispaired,
        not_visible=args.not_visible,
        gray=args.gray,
        pose_convention=args.pose_convention,
        joints=not args.no_joints,
        setup=args.setup,
        camera=args.camera,
        robot=not args.no_robot,
        **_look(args),
    )
    return emit(res)


def run_scene(args: argparse.Namespace) -> int:
    from pickplace.stages import simulate_scene_stage

    names = None
    if args.objects:
        names = tuple(n.strip() for n in args.objects.split(",") if n.strip())
    from pickplace.cli._common import parse_floats

    joints = None if args.joints is None else parse_floats(args.joints, "--joints").tolist()
    res = simulate_scene_stage(
        args.out,
        args.workcell,
        args.seed,
        objects=names,
        distractors=args.distractors,
        joints=joints,
        difficulty=args.difficulty,
        robot=not args.no_robot,
        **_look(args),
    )
    return emit(res)
