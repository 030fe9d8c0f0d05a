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
        "pose in --pose-convention, or 't,' then the pose. With --bag, the samples come from a ROS "
        "recording (ROS 1 .bag, ROS 2 folder, .db3 or .mcap): image pairs by header stamp, joints "
        "by name, interpolated; pairs taken while the arm moves are refused; --still-s takes one "
        "pair per still period. --tf BASE:TOOL records the tool pose from tf instead (a pose session); "
        "--tf/--marker-tf/--pose-pairs write hand-eye pose pairs from tf.",
    )
    p.add_argument("--session", help="session folder (created from the workcell if needed)")
    add_workcell_arg(p)
    p.add_argument("--left", help="left camera: device index or stream URL (cv2.VideoCapture)")
    p.add_argument("--right", help="right camera: device index or stream URL")
    p.add_argument("--left-image", help="left image file, or a folder of images (sorted)")
    p.add_argument("--right-image", help="right image file, or a folder of images (sorted)")
    p.add_argument("--camera", help="one camera instead of two (a mono session): device index or stream URL")
    p.add_argument("--image", help="one camera's image file, or a folder of images (sorted): a mono session")
    p.add_argument(
        "--setup",
        choices=("eye-to-hand", "eye-in-hand"),
        default="eye-to-hand",
        help="recorded in a new session (eye-in-hand: the camera on the tool, a fixed board); an existing "
        "session must match",
    )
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
        help="largest time difference between images and joints, seconds (default 0.05); with --bag "
        "also between left and right images, and the half-width of the motion check",
    )
    b = p.add_argument_group("from a ROS bag")
    b.add_argument("--bag", help="ROS 1 .bag, ROS 2 bag folder, .db3 or .mcap file")
    b.add_argument(
        "--joints-topic",
        help="sensor_msgs/JointState topic (default /joint_states; with --tf only when given: joints "
        "recorded beside the poses)",
    )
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
        help="largest tool translation from tf within a still period, and within +-max-skew of a "
        "sample of a --tf session (mm, default 0.5)",
    )
    b.add_argument(
        "--tf",
        help="BASE:TOOL tool pose from /tf and /tf_static, e.g. base_link:tool0: with --session a "
        "pose session (m_quat_xyzw), with --marker-tf pose pairs",
    )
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
        camera=args.camera,
        image=args.image,
        setup=args.setup,
    )
    return emit(res)


def _session_convention(folder) -> str | None:
    """The ``pose_convention`` of an existing session (None for none or a joint session)."""
    from pickplace.io import read_yaml

    f = folder / "session.yaml"
    d = read_yaml(f) if f.is_file() else None
    return str(d["pose_convention"]) if isinstance(d, dict) and d.get("pose_convention") else None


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
            ("--camera", args.camera),
            ("--image", args.image),
            ("--joints", args.joints),
            ("--joints-from", args.joints_from),
            ("--pose", args.pose),
            ("--poses-from", args.poses_from),
        )
        if v is not None
    ]
    if live:
        raise InputError(f"collect --bag: the samples come from the bag; drop {' '.join(live)}")
    common = dict(
        joints_topic=args.joints_topic or "/joint_states",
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
    if args.session is None or args.left_topic is None or args.right_topic is None:
        raise InputError(
            "collect --bag: give --session DIR, --left-topic and --right-topic (sessions are stereo)"
        )
    if args.pose_convention is not None:
        raise InputError("collect --bag: --pose-convention does not apply (--tf sessions are m_quat_xyzw)")
    opt = BagOptions(left_topic=args.left_topic, right_topic=args.right_topic, **common)
    joints = None if args.tf is None else args.joints_topic is not None
    return emit(collect_bag_stage(args.bag, args.session, args.workcell, opt, tf=args.tf, joints=joints))
