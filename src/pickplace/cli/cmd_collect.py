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
        "(t = robot timestamp, s since the Unix epoch). With --bag, the samples come from a ROS "
        "recording (ROS 1 .bag, ROS 2 folder, .db3 or .mcap): image pairs by header stamp, joints "
        "by name, interpolated; pairs taken while the arm moves are refused; --still-s takes one "
        "pair per still period. --tf/--marker-tf/--pose-pairs write hand-eye pose pairs from tf.",
    )
    p.add_argument("--session", help="session folder (created from the workcell if needed)")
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
        help="largest time difference between images and joints, seconds (default 0.05); with --bag "
        "also between left and right images, and the half-width of the motion check",
    )
    b = p.add_argument_group("from a ROS bag")
    b.add_argument("--bag", help="ROS 1 .bag, ROS 2 bag folder, .db3 or .mcap file")
    b.add_argument("--joints-topic", default="/joint_states", help="sensor_msgs/JointState topic")
    b.add_argument("--left-topic", help="left image topic (sensor_msgs/Image or CompressedImage)")
    b.add_argument("--right-topic", help="right image topic (sessions are stereo: needed for --session)")
    b.add_argument(
        "--still-s",
        type=float,
        help="take one pair per period the arm stood still for at least this long (s), not every pair",
    )
    b.add_argument(
        "--max-motion-deg",
        type=float,
        default=0.05,
        help="largest joint motion within +-max-skew of a sample, or within a still period "
        "(deg, default 0.05); also the tool's rotation tolerance from tf",
    )
    b.add_argument(
        "--max-motion-mm",
        type=float,
        default=0.5,
        help="largest tool translation within a still period found from tf (mm, default 0.5)",
    )
    b.add_argument("--tf", help="PARENT:CHILD tool pose from /tf and /tf_static, e.g. base_link:tool0")
    b.add_argument("--marker-tf", help="PARENT:CHILD marker pose from tf, e.g. camera_link:marker")
    b.add_argument(
        "--pose-pairs",
        help="write pose pairs (T_base_tool, T_cam_marker; CSV) at the tool's still periods, for "
        "'calibrate handeye --pose-pairs'",
    )
    p.set_defaults(func=run_collect)


def run_collect(args: argparse.Namespace) -> int:
    from pathlib import Path

    from pickplace.stages import collect_stage

    if args.bag is not None:
        return _run_bag(args)
    if args.session is None:
        raise InputError("collect: give --session DIR")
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


def _run_bag(args: argparse.Namespace) -> int:
    import math

    from pickplace.calibration.bag import BagOptions
    from pickplace.stages import collect_bag_stage, collect_pose_pairs_stage

    live = [
        f
        for f, v in (
            ("--left", args.left),
            ("--right", args.right),
            ("--left-image", args.left_image),
            ("--right-image", args.right_image),
            ("--joints", args.joints),
            ("--joints-from", args.joints_from),
        )
        if v is not None
    ]
    if live:
        raise InputError(f"collect --bag: the samples come from the bag; drop {' '.join(live)}")
    common = dict(
        joints_topic=args.joints_topic,
        max_skew=args.max_skew,
        still_s=args.still_s,
        max_motion_rad=math.radians(args.max_motion_deg),
        max_motion_m=args.max_motion_mm / 1000.0,
    )
    if args.pose_pairs is not None or args.marker_tf is not None:
        if args.pose_pairs is None or args.tf is None or args.marker_tf is None:
            raise InputError(
                "collect --bag: pose pairs need --tf BASE:TOOL, --marker-tf CAM:MARKER "
                "and --pose-pairs OUT.csv"
            )
        return emit(
            collect_pose_pairs_stage(args.bag, args.pose_pairs, args.tf, args.marker_tf, BagOptions(**common))
        )
    if args.tf is not None:
        raise InputError(
            "collect --bag --tf: sessions of tool poses (instead of joints) are not written yet; "
            "use --tf with --marker-tf and --pose-pairs, or --joints-topic for a session"
        )
    if args.session is None or args.left_topic is None or args.right_topic is None:
        raise InputError(
            "collect --bag: give --session DIR, --left-topic and --right-topic (sessions are stereo)"
        )
    opt = BagOptions(left_topic=args.left_topic, right_topic=args.right_topic, **common)
    return emit(collect_bag_stage(args.bag, args.session, args.workcell, opt))
