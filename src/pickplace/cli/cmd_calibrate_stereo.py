"""``pickplace calibrate stereo``: chessboard image pairs -> stereo.yaml (+ report, ROS camera_info)."""

from __future__ import annotations

import argparse

from pickplace.cli._common import emit, group, parse_board

ORDER = 20


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "calibrate", "calibrate the stereo rig and the camera-to-robot pose")
    p = g.add_parser(
        "stereo",
        help="calibrate a stereo pair from chessboard images",
        description="Calibrate each camera, then the pair, from chessboard image pairs "
        "(DIR/left/* + DIR/right/* by name, or DIR/leftNN.* + DIR/rightNN.*). Writes "
        "stereo.yaml (OpenCV FileStorage YAML) only when every check passes.",
    )
    p.add_argument("--images", required=True, metavar="DIR", help="folder of image pairs")
    p.add_argument(
        "--board",
        default="auto",
        metavar="COLSxROWS|SPEC",
        help="inner corners of the chessboard, e.g. 9x6, or 'auto' (default), or a board spec "
        "(charuco:11x8:0.030:0.022:DICT_5X5_100: a ChArUco board, partly hidden views count)",
    )
    p.add_argument(
        "--square",
        type=float,
        metavar="M",
        help="square size in metres (1.0 gives results in square units); a ChArUco spec carries its own",
    )
    p.add_argument("--out", required=True, metavar="stereo.yaml", help="output calibration file")
    p.add_argument("--report", metavar="R.md", help="also write a Markdown report with PNG figures")
    p.add_argument("--ros", metavar="DIR", help="also write ROS camera_info files DIR/left.yaml, right.yaml")
    p.add_argument(
        "--no-joint-refine",
        action="store_true",
        help="keep the mono intrinsics (skip the final stereoCalibrate on all parameters)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="write stereo.yaml even when a check fails (the errors are recorded in it)",
    )
    p.set_defaults(func=run_stereo)


def run_stereo(args: argparse.Namespace) -> int:
    from pickplace.calibration.stereo import StereoCalibOptions
    from pickplace.stages import calibrate_stereo_stage

    res = calibrate_stereo_stage(
        args.images,
        args.square,
        args.out,
        args.board if ":" in args.board else parse_board(args.board),
        report=args.report,
        ros=args.ros,
        options=StereoCalibOptions(joint_refine=not args.no_joint_refine),
        force=args.force,
    )
    return emit(res)
