"""The ``detect`` stage: object poses in the robot base frame from a stereo pair, or a stream of pairs."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, guard_output, load
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    import numpy as np

    from pickplace.vision.detect import Detection, Detector

__all__ = ["detect_stage", "detect_stream", "make_detector", "write_detect_outputs", "StreamFrame"]


def _read_image(path: PathLike, name: str) -> np.ndarray:
    import cv2

    p = Path(path)
    if not p.is_file():
        raise InputError(f"`{name}` {path}: image file not found")
    img = cv2.imread(str(p), cv2.IMREAD_COLOR)
    if img is None:
        raise InputError(f"`{name}` {path}: cannot read as an image (PNG, JPEG, ...)")
    return img


def make_detector(
    workcell: WorkcellArg = None,
    stereo: PathLike | None = None,
    handeye: PathLike | None = None,
    objects: Sequence[str] | None = None,
    joints: Sequence[float] | None = None,
    options: PathLike | None = None,
) -> Detector:
    """A :class:`~pickplace.vision.detect.Detector` from files, every input read and checked.

    Parameters
    ----------
    workcell : str or path, optional
        Workcell YAML or shipped name (its objects; its nominal rig and camera pose by default).
    stereo : path, optional
        ``stereo.yaml``; default the workcell's nominal rig.
    handeye : path, optional
        ``handeye.yaml`` with ``T_base_cam``; default the workcell's nominal camera pose.
    objects : sequence of str, optional
        Look only for these objects (default all of the workcell's).
    joints : sequence of float, optional
        An eye-in-hand ``handeye`` (``T_tool_cam``): the arm's joints (radians) when the images were
        taken; the camera is then at ``FK(joints) T_tool_cam``.
    options : path, optional
        A YAML file of detection options by stage (``DetectOptions.to_dict``'s shape; missing keys keep
        their defaults), e.g. ``checks: {min_score: 0.5}``.

    Returns
    -------
    Detector
    """
    from pickplace.calibration.handeye import read_handeye
    from pickplace.camera import read_stereo_yaml
    from pickplace.io import read_yaml
    from pickplace.vision.detect import DetectOptions, Detector

    wc = load(workcell, check_home=False)
    rig = read_stereo_yaml(stereo) if stereo else wc.stereo
    if rig is None:
        raise InputError(f"workcell {wc.name}: no stereo rig — give `stereo` (a stereo.yaml)")
    if handeye:
        he = read_handeye(handeye)
        if he.T_base_cam is None:
            if joints is None:
                raise InputError(
                    f"{handeye}: an eye-in-hand calibration (T_tool_cam): give `joints`, the arm's joints "
                    "when the images were taken"
                )
            T_base_cam = wc.robot.fk_tool(wc.robot.check_q(joints)) @ he.T_tool_cam
        else:
            if joints is not None:
                raise InputError(f"`joints`: {handeye} is an eye-to-hand calibration (a fixed camera)")
            T_base_cam = he.T_base_cam
    else:
        if wc.T_base_cam is None:
            raise InputError(f"workcell {wc.name}: no camera pose — give `handeye` (a handeye.yaml)")
        T_base_cam = wc.T_base_cam
    names = list(objects) if objects else None
    for n in names or ():
        wc.object(n)  # InputError for an unknown name
    opt = DetectOptions.from_dict(read_yaml(options), str(options)) if options else None
    return Detector(rig, T_base_cam, wc, names, opt)


def _inputs(det: Detector, left: PathLike, right: PathLike, stereo, handeye, options=None) -> dict[str, str]:
    inputs = {"left": str(left), "right": str(right)}
    if options:
        inputs["options"] = str(options)
    if stereo:
        inputs["stereo"] = str(stereo)
    if handeye:
        inputs["handeye"] = str(handeye)
    if det.workcell.path is not None:
        inputs["workcell"] = str(det.workcell.path)
    return inputs


def write_detect_outputs(
    det: Detector,
    detections: list[Detection],
    left_image: np.ndarray,
    inputs: dict[str, str],
    out: PathLike | None = None,
    overlay: PathLike | None = None,
) -> dict[str, Path]:
    """Write ``detections.json`` + its ``.report.json`` and the overlay PNG, atomically, with provenance.

    Parameters
    ----------
    det : Detector
        The detector that found ``detections`` (its rig, options, timings are recorded).
    detections : list of Detection
    left_image : ndarray, shape (H, W, 3), uint8
        The left image the overlay is drawn on.
    inputs : dict of str to str
        Input files by role, recorded with their hashes.
    out, overlay : path, optional
        Where to write the detections and the overlay.

    Returns
    -------
    dict of str to Path
        ``detections``, ``report``, ``overlay`` as written.
    """
    import cv2

    from pickplace.errors import OutputError
    from pickplace.io import atomic_write_bytes, provenance
    from pickplace.vision.detect import write_detections
    from pickplace.vision.overlay import draw_overlay

    png = None
    if overlay is not None:
        img = draw_overlay(left_image, detections, det.rig.left, segment_scale=det.options.segment_scale)
        ok, buf = cv2.imencode(".png", img)
        if not ok:
            raise OutputError(f"{overlay}: the overlay could not be encoded as PNG; nothing was replaced")
        png = buf.tobytes()
    extra: dict[str, Any] = {
        "provenance": provenance(inputs),
        "workcell": det.workcell.name,
        "options": det.options.to_dict(),
        "timings_s": det.timings,
        "rejected": [{"name": d.name, "reason": d.reason} for d in det.rejected],
        "T_base_cam": det.T_base_cam.tolist(),
    }
    outputs: dict[str, Path] = {}
    if out is not None:
        outputs["detections"], outputs["report"] = write_detections(out, detections, extra)
    if png is not None:
        outputs["overlay"] = atomic_write_bytes(overlay, png)
    return outputs


def detect_stage(
    left: PathLike,
    right: PathLike,
    out: PathLike,
    workcell: WorkcellArg = None,
    stereo: PathLike | None = None,
    handeye: PathLike | None = None,
    *,
    objects: Sequence[str] | None = None,
    overlay: PathLike | None = None,
    joints: Sequence[float] | None = None,
    options: PathLike | None = None,
) -> StageResult:
    """``detect``: the workcell's objects in a stereo pair -> ``detections.json`` (+ report, overlay).

    Parameters
    ----------
    left, right : path
        The stereo pair.
    out : path
        ``detections.json`` (a sidecar ``<stem>.report.json`` holds every object with the reason it
        was accepted or rejected); refused up front when it is an input.
    workcell : str or path, optional
        Workcell YAML or shipped name.
    stereo, handeye : path, optional
        ``stereo.yaml`` and ``handeye.yaml``; default the workcell's nominal rig and camera pose.
    objects : sequence of str, optional
        Look only for these objects.
    overlay : path, optional
        PNG of the left image with masks, matched faces and axes.
    joints : sequence of float, optional
        With an eye-in-hand ``handeye``: the arm's joints (radians) when the pair was taken.
    options : path, optional
        Detection options YAML (see :func:`make_detector`).

    Returns
    -------
    StageResult
        ``outputs``: ``detections``, ``report`` (+ ``overlay``); ``result``: the list of detections.
    """
    det = make_detector(workcell, stereo, handeye, objects, joints, options)
    inputs = _inputs(det, left, right, stereo, handeye, options)
    guarded = list(inputs.values())
    out = guard_output(out, guarded)
    guard_output(out.with_name(out.stem + ".report.json"), guarded)
    if overlay is not None:
        guard_output(overlay, [*guarded, out])
    left_img = _read_image(left, "left")
    right_img = _read_image(right, "right")
    dets = det.detect(left_img, right_img)
    outputs = write_detect_outputs(det, dets, left_img, inputs, out, overlay)
    lines = []
    for d in dets:
        if d.found:
            p, r = d.position_m * 1000, d.rpy_deg
            lines.append(
                f"{d.name}#{d.instance}: found at ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) mm, "
                f"rpy ({r[0]:.1f}, {r[1]:.1f}, {r[2]:.1f}) deg, score {d.score:.2f}, "
                f"inliers {d.inliers[0]}/{d.inliers[1]}, "
                f"reprojection {d.reproj_px:.2f} px"
            )
        else:
            lines.append(f"{d.name}: not found — {d.reason}")
    lines.append(
        f"{sum(d.found for d in dets)} instances of {len({d.name for d in dets if d.found})}/"
        f"{len({d.name for d in dets})} objects found in {1000 * det.timings['total_s']:.0f} ms "
        f"-> {out}"
    )
    return StageResult(outputs, tuple(lines), (), dets)


@dataclass(frozen=True)
class StreamFrame:
    """One frame pair of :func:`detect_stream`: its index, the detections and a JSON-ready record."""

    index: int
    detections: list[Detection]
    record: dict[str, Any]


def _open(src: str, name: str):
    import cv2

    try:  # OpenCV's own warnings would break the one-line error
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)
    except AttributeError:  # pragma: no cover
        pass
    if not src.isdigit() and not Path(src).exists():
        raise InputError(f"`{name}` {src}: no such device index or video file")
    cap = cv2.VideoCapture(int(src)) if src.isdigit() else cv2.VideoCapture(src)
    if not cap.isOpened():
        raise InputError(f"`{name}` {src}: cannot open as a camera device or video file")
    return cap


def detect_stream(
    left: str,
    right: str,
    workcell: WorkcellArg = None,
    stereo: PathLike | None = None,
    handeye: PathLike | None = None,
    *,
    objects: Sequence[str] | None = None,
    max_frames: int = 0,
    out: PathLike | None = None,
    overlay: PathLike | None = None,
    options: PathLike | None = None,
) -> Iterator[StreamFrame]:
    """``detect --stream``: detect in frame pairs from two devices or video files, one pair at a time.

    A generator: each frame pair yields a :class:`StreamFrame` as soon as it is done (the CLI prints
    its record as a JSON line). When the stream ends, the last pair's detections are written to
    ``out`` and ``overlay`` (when given).

    Parameters
    ----------
    left, right : str
        Device indices (``"0"``) or video files.
    workcell, stereo, handeye, objects, options
        As for :func:`detect_stage`.
    max_frames : int
        Stop after this many pairs (0: until a source ends).
    out, overlay : path, optional
        Where the last pair's detections and overlay go.

    Yields
    ------
    StreamFrame

    Raises
    ------
    InputError
        A source cannot be opened, or no frame pair could be read.
    """
    det = make_detector(workcell, stereo, handeye, objects, options=options)
    inputs = _inputs(det, left, right, stereo, handeye, options)
    guarded = [v for k, v in inputs.items() if k not in ("left", "right") or not v.isdigit()]
    if out is not None:
        guard_output(out, guarded)
    if overlay is not None:
        guard_output(overlay, [*guarded, *([out] if out is not None else [])])
    cl, cr = _open(left, "left"), _open(right, "right")
    n, last = 0, None
    try:
        while max_frames <= 0 or n < max_frames:
            okl, limg = cl.read()
            okr, rimg = cr.read()
            if not (okl and okr):
                break
            dets = det.detect(limg, rimg)
            rec = {
                "frame": n,
                "time_ms": round(1000 * det.timings["total_s"], 1),
                "detections": [d.to_dict() for d in dets if d.found],
                "not_found": {d.name: d.reason for d in dets if not d.found},
            }
            last = (dets, limg)
            yield StreamFrame(n, dets, rec)
            n += 1
    finally:
        cl.release()
        cr.release()
    if n == 0:
        raise InputError(f"`left` {left} / `right` {right}: no frame pair could be read")
    if last is not None and (out is not None or overlay is not None):
        write_detect_outputs(det, last[0], last[1], inputs, out, overlay)
