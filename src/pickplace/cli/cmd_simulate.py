"""``pickplace simulate stereo-calibration | calibration | scene``: synthetic images with ground truth."""

from __future__ import annotations

import argparse
from dataclasses import replace
from typing import TYPE_CHECKING

from pickplace.cli._common import add_workcell_arg, group, parse_board
from pickplace.errors import InputError

if TYPE_CHECKING:
    from pickplace.sim.render import RenderOptions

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
    p.set_defaults(func=run_session)

    p = g.add_parser("scene", help="one stereo pair of the table with the workcell's objects")
    _common(p, 2.0)
    p.add_argument(
        "--distractors",
        type=int,
        default=0,
        help="random boxes in colours no object's HSV range matches (default 0)",
    )
    p.add_argument("--objects", help="comma-separated object names to place (default all)")
    p.set_defaults(func=run_scene)


def _render(args: argparse.Namespace, gray: bool) -> RenderOptions:
    from pickplace.sim.render import RenderOptions

    for flag, v in (("--noise", args.noise), ("--blur", args.blur)):
        if v < 0:
            raise InputError(f"{flag}: must be >= 0, got {v}")
    if not 0 <= args.vignetting < 1:
        raise InputError(f"--vignetting: must be in [0, 1), got {args.vignetting}")
    if not args.image_scale > 0:
        raise InputError(f"--image-scale: must be positive, got {args.image_scale}")
    return RenderOptions(noise_sigma=args.noise, blur_sigma=args.blur, vignetting=args.vignetting, gray=gray)


def run_stereo(args: argparse.Namespace) -> int:
    import numpy as np

    from pickplace.sim.stereo import StereoSimOptions, simulate_stereo_calibration
    from pickplace.workcell import Marker, load_workcell

    wc = load_workcell(args.workcell)
    board = None
    if args.board or args.square:
        if not (args.board and args.square):
            raise InputError("--board and --square go together (e.g. --board 9x6 --square 0.03)")
        if not args.square > 0:
            raise InputError(f"--square: must be positive, got {args.square}")
        cols, rows = parse_board(args.board) or (0, 0)
        if cols == 0:
            raise InputError("--board: give COLSxROWS, not 'auto'")
        board = Marker(cols, rows, args.square, np.eye(4), margin_m=args.square)
    rend = replace(_render(args, not args.color), light_dir=StereoSimOptions().render.light_dir)
    opt = StereoSimOptions(image_scale=args.image_scale, render=rend, board=board)
    out = simulate_stereo_calibration(wc, args.views, args.seed, args.out, opt)
    print(f"wrote {args.views} stereo pairs and ground_truth.yaml to {out}")
    return 0


def run_session(args: argparse.Namespace) -> int:
    import numpy as np

    from pickplace.sim.session import SessionSimOptions, read_joints_csv, simulate_calibration_session
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell)
    joints = read_joints_csv(args.joints_from, wc.robot.joint_names) if args.joints_from else None
    opt = SessionSimOptions(
        image_scale=args.image_scale,
        render=_render(args, args.gray),
        joint_noise_rad=float(np.radians(args.joint_noise_deg)),
        n_mispaired=args.mispaired,
        n_not_visible=args.not_visible,
        joints=joints,
    )
    n = len(joints) if joints is not None else args.poses
    out = simulate_calibration_session(wc, n, args.seed, args.out, opt)
    print(f"wrote a capture session of {n} samples and ground_truth.yaml to {out}")
    return 0


def run_scene(args: argparse.Namespace) -> int:
    from pickplace.sim.scene import SceneSimOptions, simulate_scene
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell)
    names = None
    if args.objects:
        names = tuple(n.strip() for n in args.objects.split(",") if n.strip())
        for n in names:
            wc.object(n)  # InputError naming the known objects
    opt = SceneSimOptions(
        image_scale=args.image_scale,
        render=_render(args, False),
        n_distractors=args.distractors,
        objects=names,
    )
    out = simulate_scene(wc, args.seed, args.out, opt)
    print(f"wrote left.png, right.png and ground_truth.yaml to {out}")
    return 0
