"""``pickplace capture stereo``: save chessboard stereo pairs from two cameras or two video files."""

from __future__ import annotations

import argparse
import sys

from pickplace.cli._common import emit, group, parse_board

ORDER = 19


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "capture", "capture calibration images")
    p = g.add_parser(
        "stereo",
        help="save stereo pairs in which the chessboard is found in both images",
        description="Read two cameras (device index) or two video files and save the pairs "
        "in which the chessboard is found in both images: DIR/left/NNNN.png, "
        "DIR/right/NNNN.png and DIR/captures.csv (capture times, frame numbers).",
    )
    p.add_argument("--left", required=True, metavar="SRC", help="left camera: device index (0) or video file")
    p.add_argument("--right", required=True, metavar="SRC", help="right camera: device index or video file")
    p.add_argument("--out", required=True, metavar="DIR", help="new output folder")
    p.add_argument(
        "--board",
        default="9x6",
        metavar="COLSxROWS",
        help="inner corners of the chessboard (default 9x6), or 'auto'",
    )
    p.add_argument("--count", type=int, default=20, help="pairs to save (default 20)")
    p.add_argument(
        "--every",
        type=float,
        default=1.0,
        metavar="SEC",
        help="least time between saved pairs (default 1 s; video time for files)",
    )
    p.add_argument("--on-enter", action="store_true", help="take a pair each time Enter is pressed")
    p.add_argument("--max-frames", type=int, default=None, help="stop after reading this many frames")
    p.set_defaults(func=run_capture)


def run_capture(args: argparse.Namespace) -> int:
    from pickplace.calibration.capture import CaptureOptions
    from pickplace.stages import capture_stereo_stage

    opt = CaptureOptions(
        board=parse_board(args.board),
        count=args.count,
        every_s=args.every,
        on_enter=args.on_enter,
        max_frames=args.max_frames,
    )
    res = capture_stereo_stage(args.left, args.right, args.out, opt, log=lambda s: print(s, file=sys.stderr))
    return emit(res)
