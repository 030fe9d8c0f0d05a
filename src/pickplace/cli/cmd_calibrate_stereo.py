"""``pickplace calibrate stereo``: chessboard image pairs -> stereo.yaml (+ report, ROS camera_info)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pickplace.cli._common import group, parse_board
from pickplace.errors import CheckFailed, InputError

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
        metavar="COLSxROWS",
        help="inner corners of the chessboard, e.g. 9x6, or 'auto' (default)",
    )
    p.add_argument(
        "--square",
        required=True,
        type=float,
        metavar="M",
        help="square size in metres (1.0 gives results in square units)",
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
    from pickplace.calibration.stereo import StereoCalibOptions, calibrate_stereo, write_stereo_calibration
    from pickplace.calibration.stereo_report import write_stereo_report

    if not args.square > 0:
        raise InputError(f"--square: must be a positive size in metres, got {args.square}")
    out = Path(args.out)
    if out.exists() and out.is_dir():
        raise InputError(f"--out {out}: is a folder; give a file name such as stereo.yaml")
    board = parse_board(args.board)
    opt = StereoCalibOptions(joint_refine=not args.no_joint_refine)
    calib = calibrate_stereo(args.images, board, args.square, opt)
    s = calib
    w, h = s.image_size
    print(f"board {s.board[0]}x{s.board[1]}, {w}x{h} images, {len(s.views_used())}/{len(s.views)} pairs used")
    print(f"  mono RMS  left {s.rms_left:.3f} px, right {s.rms_right:.3f} px")
    joint = "" if s.rms_stereo_joint is None else f"; joint refinement {s.rms_stereo_joint:.3f} px"
    print(f"  stereo RMS (intrinsics fixed) {s.rms_stereo:.3f} px{joint}")
    print(f"  epipolar {s.epipolar_px:.3f} px per image, rectified rows {s.row_alignment_px:.3f} px")
    print(
        f"  square size {s.square_size:.6g} ({s.square_rel_err * 100:+.3f} % of {s.square:g}), "
        f"baseline {s.rig.baseline:.6g}"
    )
    for v in s.views_rejected():
        print(f"  not used: {v.name}: {v.reason}")
    for wmsg in s.warnings:
        print(f"  warning: {wmsg}", file=sys.stderr)
    if args.report:
        rp = write_stereo_report(args.report, s)
        print(f"report    {rp}")
    if s.errors and not args.force:
        raise CheckFailed(f"{'; '.join(s.errors)} — {out} not written (--force writes it anyway)")
    inputs = {"images": args.images}
    files = write_stereo_calibration(out, s, ros_dir=args.ros, inputs=inputs)
    for f in files:
        print(f"wrote     {f}")
    return 1 if s.errors else 0
