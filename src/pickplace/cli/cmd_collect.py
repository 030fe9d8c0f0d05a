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
        help="append samples (stereo pair + joints or tool pose) to a capture session",
        description="Append samples to a capture session, stamping capture times; a sample "
        "whose images and joints are more than --max-skew apart, or whose board is not "
        "visible in both images, is refused. Joint lines: 'q1,...,qn' or 't,q1,...,qn' "
        "(t = robot timestamp, s since the Unix epoch); pose lines (--pose/--poses-from): the tool "
        "pose in --pose-convention, or 't,' then the pose.",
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
        "--pose",
        help="instead of joints: one tool pose 'x,y,z,...' (or 't,x,y,z,...') in --pose-convention",
    )
    p.add_argument("--poses-from", help="file with one pose line per sample, or - for stdin")
    p.add_argument(
        "--pose-convention",
        help="convention of --pose/--poses-from (default: the session's, else m_quat_xyzw): m_quat_xyzw, "
        "mm_quat_wxyz (abb), m_rotvec (ur), mm_abc_deg (kuka), m_rpy, m_matrix, ... (docs/formats.md)",
    )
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

    given = [a for a in (args.joints, args.joints_from, args.pose, args.poses_from) if a is not None]
    if len(given) != 1:
        raise InputError(
            'collect: give one of --joints "q1,...,qn", --joints-from FILE|-, --pose "x,y,z,..." '
            "or --poses-from FILE|-"
        )
    convention = None
    if args.pose is not None or args.poses_from is not None:
        convention = args.pose_convention or _session_convention(Path(args.session)) or "m_quat_xyzw"
    elif args.pose_convention is not None:
        raise InputError("collect: --pose-convention goes with --pose or --poses-from")
    one, many, flag = (
        (args.joints, args.joints_from, "--joints-from")
        if convention is None
        else (args.pose, args.poses_from, "--poses-from")
    )
    if one is not None:
        lines = [one]
    elif many == "-":
        lines = sys.stdin
    else:
        jf = Path(many)
        if not jf.is_file():
            raise InputError(f"{flag} {jf}: file not found")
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
        pose_convention=convention,
    )
    return emit(res)


def _session_convention(folder) -> str | None:
    """The ``pose_convention`` of an existing session (None for none or a joint session)."""
    from pickplace.io import read_yaml

    f = folder / "session.yaml"
    d = read_yaml(f) if f.is_file() else None
    return str(d["pose_convention"]) if isinstance(d, dict) and d.get("pose_convention") else None
