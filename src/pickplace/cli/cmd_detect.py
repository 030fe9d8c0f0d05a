"""``pickplace detect``: object poses (robot base frame) from a stereo pair, or a stream of pairs."""

from __future__ import annotations

import argparse
import json
import sys

from pickplace.cli._common import add_workcell_arg, emit

ORDER = 50


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "detect",
        help="detect the workcell's objects in a stereo pair: 6D poses, base frame",
        description="Detect the workcell's objects (HSV segmentation, ORB + FLANN-LSH "
        "template matching, stereo triangulation, pose refinement); write detections.json.",
    )
    p.add_argument(
        "--left", required=True, help="left image (or, with --stream, a device index or video file)"
    )
    p.add_argument(
        "--right", required=True, help="right image (or, with --stream, a device index or video file)"
    )
    p.add_argument(
        "--stereo", help="stereo.yaml (pickplace calibrate stereo); default: the workcell's nominal rig"
    )
    p.add_argument(
        "--handeye",
        help="handeye.yaml with T_base_cam (pickplace calibrate handeye); default: "
        "the workcell's nominal camera pose",
    )
    add_workcell_arg(p)
    p.add_argument(
        "--object",
        action="append",
        default=None,
        metavar="NAME",
        help="look only for this object (repeatable; default: all of the workcell's)",
    )
    p.add_argument(
        "--out",
        help="detections.json to write (required without --stream); a sidecar "
        "<stem>.report.json holds every object with the reason it was accepted or rejected",
    )
    p.add_argument("--overlay", help="PNG of the left image with masks, matched faces and axes")
    p.add_argument(
        "--joints",
        metavar="Q1,...,QN",
        help="with an eye-in-hand --handeye (T_tool_cam): the arm's joints (radians) when the pair was taken",
    )
    p.add_argument(
        "--options",
        metavar="FILE",
        help="detection options YAML by stage (textured, refine, silhouette, checks), "
        "e.g. 'checks: {min_score: 0.5}'; missing keys keep their defaults",
    )
    p.add_argument(
        "--stream",
        action="store_true",
        help="read frame pairs from two devices or video files; print one JSON line per pair",
    )
    p.add_argument(
        "--max-frames", type=int, default=0, help="with --stream: stop after N pairs (0 = until the end)"
    )
    p.set_defaults(func=run_detect)


def run_detect(args: argparse.Namespace) -> int:
    from pickplace.cli._common import parse_floats
    from pickplace.errors import InputError
    from pickplace.stages import detect_stage

    if not args.stream and not args.out:
        raise InputError("--out: give the detections.json to write (or use --stream)")
    if args.stream:
        return _run_stream(args)
    res = detect_stage(
        args.left,
        args.right,
        args.out,
        args.workcell,
        args.stereo,
        args.handeye,
        objects=args.object,
        overlay=args.overlay,
        joints=None if args.joints is None else parse_floats(args.joints, "--joints").tolist(),
        options=args.options,
    )
    return emit(res)


def _run_stream(args: argparse.Namespace) -> int:
    from pickplace.stages import detect_stream

    frames = detect_stream(
        args.left,
        args.right,
        args.workcell,
        args.stereo,
        args.handeye,
        objects=args.object,
        max_frames=args.max_frames,
        out=args.out,
        overlay=args.overlay,
        options=args.options,
    )
    n = 0
    for frame in frames:
        print(json.dumps(frame.record), flush=True)
        n += 1
    print(f"{n} frame pairs", file=sys.stderr)
    return 0
