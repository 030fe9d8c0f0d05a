"""``pickplace calibrate camera``: board images of one camera -> camera.yaml (+ report, ROS camera_info)."""

from __future__ import annotations

import argparse

from pickplace.cli._common import DISTORTION_MODEL_NAMES, emit, group

ORDER = 19


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "calibrate", "calibrate the stereo rig and the camera-to-robot pose")
    p = g.add_parser(
        "camera",
        help="calibrate one camera from chessboard or ChArUco images",
        description="Calibrate one camera's intrinsics from board images (DIR/* or DIR/images/*). Writes "
        "camera.yaml (OpenCV FileStorage YAML) only when every check passes. A ChArUco board may be partly "
        "hidden: its visible corners are used.",
    )
    p.add_argument("--images", required=True, metavar="DIR", help="folder of images")
    p.add_argument(
        "--board",
        required=True,
        metavar="SPEC",
        help="COLSxROWS (chessboard inner corners, with --square), chessboard:9x6:0.025, or "
        "charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT (squares, e.g. charuco:11x8:0.030:0.022:DICT_5X5_100)",
    )
    p.add_argument("--square", type=float, metavar="M", help="square size in metres (when SPEC has none)")
    p.add_argument(
        "--model",
        choices=DISTORTION_MODEL_NAMES,
        default="plumb_bob",
        help="distortion model: plumb_bob (k1 k2 p1 p2 k3, default), rational (8 coefficients), fisheye "
        "(equidistant k1..k4, for wide lenses)",
    )
    p.add_argument("--out", required=True, metavar="camera.yaml", help="output calibration file")
    p.add_argument("--report", metavar="R.md", help="also write a Markdown report with PNG figures")
    p.add_argument("--ros", metavar="DIR", help="also write the ROS camera_info file DIR/camera.yaml")
    p.add_argument(
        "--force",
        action="store_true",
        help="write camera.yaml even when a check fails (the errors are recorded in it)",
    )
    p.set_defaults(func=run_camera)


def run_camera(args: argparse.Namespace) -> int:
    from pickplace.calibration.mono import MonoCalibOptions
    from pickplace.stages import calibrate_camera_stage

    res = calibrate_camera_stage(
        args.images,
        args.board,
        args.out,
        square=args.square,
        report=args.report,
        ros=args.ros,
        options=MonoCalibOptions(model=args.model),
        force=args.force,
    )
    return emit(res)
