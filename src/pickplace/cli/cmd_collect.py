"""``pickplace collect``: append stereo pairs + robot joints to a capture session."""

from __future__ import annotations

import argparse
import sys

from pickplace.cli._common import add_workcell_arg, emit
from pickplace.errors import InputError

ORDER = 32


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "collect",
        help="append samples (stereo pair + joints) to a capture session",
        description="Append samples to a capture session, stamping capture times; a sample "
        "whose images and joints are more than --max-skew apart, or whose board is not "
        "visible in both images, is refused. Joint lines: 'q1,...,qn' or 't,q1,...,qn' "
        "(t = robot timestamp, s since the Unix epoch).",
    )
    p.add_argument("--session", required=True, help="session folder (created from the workcell if needed)")
    add_workcell_arg(p)
    p.add_argument("--left", help="left camera: device index or stream URL (cv2.VideoCapture)")
    p.add_argument("--right", help="right camera: device index or stream URL")
    p.add_argument("--left-image", help="left image file, or a folder of images (sorted)")
    p.add_argument("--right-image", help="right image file, or a folder of images (sorted)")
    p.add_argument("--joints", help="one joint line: 'q1,...,qn' (radians) or 't,q1,...,qn'")
    p.add_argument("--joints-from", help="file with one joint line per sample, or - for stdin")
    p.add_argument(
        "--max-skew",
        type=float,
        default=0.05,
        help="largest time difference between images and joints, seconds (default 0.05)",
    )
    p.set_defaults(func=run_collect)


def run_collect(args: argparse.Namespace) -> int:
    from pathlib import Path

    from pickplace.stages import collect_stage

    if (args.joints is None) == (args.joints_from is None):
        raise InputError('collect: give --joints "q1,...,qn" or --joints-from FILE|-')
    if args.joints is not None:
        lines = [args.joints]
    elif args.joints_from == "-":
        lines = sys.stdin
    else:
        jf = Path(args.joints_from)
        if not jf.is_file():
            raise InputError(f"--joints-from {jf}: file not found")
        lines = jf.read_text().splitlines()
    res = collect_stage(
        args.session,
        lines,
        args.workcell,
        left=args.left,
        right=args.right,
        left_image=args.left_image,
        right_image=args.right_image,
        max_skew=args.max_skew,
    )
    return emit(res)
