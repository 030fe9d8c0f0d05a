"""``pickplace detect``: object poses (robot base frame) from a stereo pair, or a stream of pairs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from pickplace.cli._common import add_workcell_arg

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
        "--stream",
        action="store_true",
        help="read frame pairs from two devices or video files; print one JSON line per pair",
    )
    p.add_argument(
        "--max-frames", type=int, default=0, help="with --stream: stop after N pairs (0 = until the end)"
    )
    p.set_defaults(func=run_detect)


def _read_image(path: str, flag: str):
    import cv2

    from pickplace.errors import InputError

    p = Path(path)
    if not p.is_file():
        raise InputError(f"{flag} {path}: image file not found")
    img = cv2.imread(str(p), cv2.IMREAD_COLOR)
    if img is None:
        raise InputError(f"{flag} {path}: cannot read as an image (PNG, JPEG, ...)")
    return img


def _load_setup(args: argparse.Namespace):
    import numpy as np

    from pickplace.camera import read_stereo_yaml
    from pickplace.errors import InputError
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell, check_home=False)
    rig = read_stereo_yaml(args.stereo) if args.stereo else wc.stereo
    if rig is None:
        raise InputError(f"workcell {wc.name}: no stereo rig — give --stereo stereo.yaml")
    if args.handeye:
        try:
            from pickplace.calibration.handeye import read_handeye

            T_base_cam = read_handeye(args.handeye).T_base_cam
        except ImportError:  # pragma: no cover - the hand-eye module ships with pickplace
            from pickplace.io import read_yaml

            d = read_yaml(args.handeye)
            if not isinstance(d, dict) or "T_base_cam" not in d:
                raise InputError(f"{args.handeye}: no T_base_cam (a 4x4 matrix) in the file") from None
            T_base_cam = np.asarray(d["T_base_cam"], dtype=float).reshape(4, 4)
    else:
        if wc.T_base_cam is None:
            raise InputError(f"workcell {wc.name}: no camera pose — give --handeye handeye.yaml")
        T_base_cam = wc.T_base_cam
    names = args.object
    if names:
        for n in names:
            wc.object(n)  # InputError for an unknown name
    return wc, rig, T_base_cam, names


def run_detect(args: argparse.Namespace) -> int:
    from pickplace.errors import InputError
    from pickplace.vision.detect import Detector

    if not args.stream and not args.out:
        raise InputError("--out: give the detections.json to write (or use --stream)")
    wc, rig, T_base_cam, names = _load_setup(args)
    det = Detector(rig, T_base_cam, wc, names)
    if args.stream:
        return _run_stream(args, det)
    left = _read_image(args.left, "--left")
    right = _read_image(args.right, "--right")
    dets = det.detect(left, right)
    _write(args, det, dets, left)
    for d in dets:
        if d.found:
            p, r = d.position_m * 1000, d.rpy_deg
            print(
                f"{d.name}: found at ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) mm, rpy ({r[0]:.1f}, {r[1]:.1f}, "
                f"{r[2]:.1f}) deg, score {d.score:.2f}, inliers {d.inliers[0]}/{d.inliers[1]}, "
                f"reprojection {d.reproj_px:.2f} px"
            )
        else:
            print(f"{d.name}: not found — {d.reason}")
    print(
        f"{sum(d.found for d in dets)}/{len(dets)} objects found in {1000 * det.timings['total_s']:.0f} ms "
        f"-> {args.out}"
    )
    return 0


def _write(args: argparse.Namespace, det, dets, left) -> None:
    import cv2

    from pickplace.io import atomic_write_bytes, provenance
    from pickplace.vision.detect import write_detections
    from pickplace.vision.overlay import draw_overlay

    inputs = {"left": args.left, "right": args.right}
    if args.stereo:
        inputs["stereo"] = args.stereo
    if args.handeye:
        inputs["handeye"] = args.handeye
    if det.workcell.path is not None:
        inputs["workcell"] = str(det.workcell.path)
    png = None
    if args.overlay:
        ok, buf = cv2.imencode(
            ".png", draw_overlay(left, dets, det.rig.left, segment_scale=det.options.segment_scale)
        )
        png = buf.tobytes() if ok else None
    extra = {
        "provenance": provenance(inputs),
        "workcell": det.workcell.name,
        "options": det.options.to_dict(),
        "timings_s": det.timings,
        "T_base_cam": det.T_base_cam.tolist(),
    }
    if args.out:
        write_detections(args.out, dets, extra)
    if png is not None:
        atomic_write_bytes(args.overlay, png)


def _open(src: str, flag: str):
    import cv2

    from pickplace.errors import InputError

    try:  # OpenCV's own warnings would break the one-line error
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)
    except AttributeError:  # pragma: no cover
        pass
    cap = cv2.VideoCapture(int(src)) if src.isdigit() else cv2.VideoCapture(src)
    if not cap.isOpened():
        raise InputError(f"{flag} {src}: cannot open as a camera device or video file")
    return cap


def _run_stream(args: argparse.Namespace, det) -> int:
    from pickplace.errors import InputError

    if not args.left.isdigit() and not Path(args.left).exists():
        raise InputError(f"--left {args.left}: no such device index or video file")
    if not args.right.isdigit() and not Path(args.right).exists():
        raise InputError(f"--right {args.right}: no such device index or video file")
    cl, cr = _open(args.left, "--left"), _open(args.right, "--right")
    n = 0
    last = None
    try:
        while args.max_frames <= 0 or n < args.max_frames:
            okl, left = cl.read()
            okr, right = cr.read()
            if not (okl and okr):
                break
            dets = det.detect(left, right)
            rec = {
                "frame": n,
                "time_ms": round(1000 * det.timings["total_s"], 1),
                "detections": [d.to_dict() for d in dets if d.found],
                "not_found": {d.name: d.reason for d in dets if not d.found},
            }
            print(json.dumps(rec), flush=True)
            last = (dets, left)
            n += 1
    finally:
        cl.release()
        cr.release()
    if n == 0:
        raise InputError(f"--left {args.left} / --right {args.right}: no frame pair could be read")
    if last is not None and (args.out or args.overlay):
        _write(args, det, last[0], last[1])
    print(f"{n} frame pairs", file=sys.stderr)
    return 0
