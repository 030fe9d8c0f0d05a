"""Capture chessboard stereo pairs from two cameras (device indices) or two video files.

A pair is saved only when the board is found in both images: ``DIR/left/NNNN.png``,
``DIR/right/NNNN.png`` and one row per pair in ``DIR/captures.csv`` (index, file names, capture time,
frame numbers, detector used). Pairs are taken every ``every_s`` seconds (wall clock for devices, the
video's own timestamps for files, so a file gives the same pairs on every run) or each time a callback
returns (``on_enter``: the CLI waits for the Enter key).
"""

from __future__ import annotations

import csv
import io
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from pickplace.calibration.board import BoardDetectOptions, detect_board
from pickplace.errors import InputError
from pickplace.io import atomic_write_bytes, atomic_write_text

__all__ = ["CaptureOptions", "CaptureRecord", "CaptureResult", "open_source", "capture_stereo"]

_CSV_FIELDS = [
    "index",
    "left",
    "right",
    "t_s",
    "wall_time",
    "frame_left",
    "frame_right",
    "method_left",
    "method_right",
]


@dataclass(frozen=True)
class CaptureOptions:
    """Options of :func:`capture_stereo`.

    Attributes
    ----------
    board : tuple of int or None
        ``(cols, rows)`` inner corners; None finds any board.
    count : int
        Stop after this many saved pairs.
    every_s : float
        Least time between two saved pairs (s); 0 saves every frame pair with the board.
    on_enter : bool
        Take a pair each time ``trigger`` returns instead of on a timer.
    max_frames : int or None
        Stop after reading this many frame pairs (None: until the sources end or ``count``).
    detect : BoardDetectOptions
    """

    board: tuple[int, int] | None = (9, 6)
    count: int = 20
    every_s: float = 1.0
    on_enter: bool = False
    max_frames: int | None = None
    detect: BoardDetectOptions = field(default_factory=BoardDetectOptions)


@dataclass(frozen=True)
class CaptureRecord:
    """One saved pair."""

    index: int
    left: str
    right: str
    t_s: float
    wall_time: str
    frame_left: int
    frame_right: int
    method_left: str
    method_right: str

    def to_dict(self) -> dict[str, Any]:
        """The record as a plain dict (one row of ``captures.csv``)."""
        return dict(self.__dict__)


@dataclass(frozen=True)
class CaptureResult:
    """What :func:`capture_stereo` did.

    Attributes
    ----------
    out_dir : Path
    records : tuple of CaptureRecord
    frames_read : int
        Frame pairs read from the sources.
    frames_tried : int
        Frame pairs the detector was run on.
    rejected : dict
        Tried pairs without the board in the ``left`` image, and with it in the left but not the
        ``right`` image.
    """

    out_dir: Path
    records: tuple[CaptureRecord, ...]
    frames_read: int
    frames_tried: int
    rejected: dict[str, int]

    def to_dict(self) -> dict[str, Any]:
        """The result as plain data (paths as strings, records as dicts)."""
        return {
            "out_dir": str(self.out_dir),
            "records": [r.to_dict() for r in self.records],
            "frames_read": self.frames_read,
            "frames_tried": self.frames_tried,
            "rejected": dict(self.rejected),
        }


class _Source:
    """A cv2.VideoCapture with its kind (device or file) and a frame counter."""

    def __init__(self, spec: str | int, flag: str) -> None:
        self.spec = spec
        self.is_device = isinstance(spec, int) or (isinstance(spec, str) and spec.strip().isdigit())
        if self.is_device:
            self.cap = cv2.VideoCapture(int(spec))
        else:
            p = Path(spec)
            if not p.is_file():
                raise InputError(f"{flag} {spec}: no such video file (give a device index or a video file)")
            self.cap = cv2.VideoCapture(str(p))
        if not self.cap.isOpened():
            kind = "camera device" if self.is_device else "video"
            raise InputError(f"{flag} {spec}: cannot open as a {kind}")
        self.frame = -1

    def grab(self) -> bool:
        ok = self.cap.grab()
        if ok:
            self.frame += 1
        return ok

    def retrieve(self) -> np.ndarray | None:
        ok, im = self.cap.retrieve()
        return im if ok else None

    def pos_s(self) -> float:
        return float(self.cap.get(cv2.CAP_PROP_POS_MSEC)) / 1000.0

    def release(self) -> None:
        self.cap.release()


def open_source(spec: str | int, flag: str = "`left`") -> cv2.VideoCapture:
    """Open a device index (``"0"``) or a video file as ``cv2.VideoCapture``; InputError if it fails."""
    return _Source(spec, flag).cap


def _csv_text(records: list[CaptureRecord]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=_CSV_FIELDS, lineterminator="\n")
    w.writeheader()
    for r in records:
        w.writerow(r.to_dict())
    return buf.getvalue()


def _encode_png(im: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", im)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def capture_stereo(
    left: str | int,
    right: str | int,
    out_dir: str | Path,
    options: CaptureOptions | None = None,
    trigger: Callable[[], bool] | None = None,
    log: Callable[[str], None] | None = None,
    clock: Callable[[], float] = time.monotonic,
) -> CaptureResult:
    """Capture stereo pairs with the board visible in both images.

    Parameters
    ----------
    left, right : str or int
        Device indices or video files.
    out_dir : str or Path
        New (or empty) folder; an existing capture there is never overwritten.
    options : CaptureOptions, optional
    trigger : callable, optional
        With ``on_enter``: called before each pair; returns False to stop (default: ``input()``,
        where end of input stops).
    log : callable, optional
        Receives one line per event (saved pair, rejected frame).
    clock : callable
        Seconds, for device sources (monotonic wall clock).

    Returns
    -------
    CaptureResult

    Raises
    ------
    InputError
        A source cannot be opened, or ``out_dir`` already holds a capture.
    """
    opt = options or CaptureOptions()
    if opt.count < 1:
        raise InputError(f"`count`: must be at least 1, got {opt.count}")
    if opt.every_s < 0:
        raise InputError(f"`every_s`: must be >= 0 seconds, got {opt.every_s}")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"`out` {out}: exists and is not a folder")
    if (out / "captures.csv").exists() or any(
        (out / s).is_dir() and any((out / s).iterdir()) for s in ("left", "right")
    ):
        raise InputError(
            f"`out` {out}: already holds a capture — choose a new folder (nothing is overwritten)"
        )
    log = log or (lambda s: None)
    src_l = _Source(left, "`left`")
    try:
        src_r = _Source(right, "`right`")
    except InputError:
        src_l.release()
        raise
    if trigger is None and opt.on_enter:

        def trigger() -> bool:
            try:
                input("press Enter to capture a pair (Ctrl-D to stop) ")
            except EOFError:
                return False
            return True

    records: list[CaptureRecord] = []
    rejected = {"left": 0, "right": 0}
    read = tried = 0
    t0 = clock()
    last_t: float | None = None
    try:
        while len(records) < opt.count and (opt.max_frames is None or read < opt.max_frames):
            if opt.on_enter and not trigger():
                break
            # grab both first, then decode: the two exposures are as close in time as the sources allow
            if not (src_l.grab() and src_r.grab()):
                break
            read += 1
            t = src_l.pos_s() if not src_l.is_device else clock() - t0
            if not opt.on_enter and last_t is not None and t - last_t < opt.every_s - 1e-9:
                continue
            iml, imr = src_l.retrieve(), src_r.retrieve()
            if iml is None or imr is None:
                break
            tried += 1
            dl = detect_board(iml, opt.board, opt.detect)
            dr = detect_board(imr, opt.board, opt.detect) if dl is not None else None
            if dl is None or dr is None:
                which = "left" if dl is None else "right"  # the right image is not searched without a left
                rejected[which] += 1
                log(f"frame {src_l.frame}: board not found in the {which} image")
                continue
            k = len(records)
            name = f"{k:04d}.png"
            atomic_write_bytes(out / "left" / name, _encode_png(iml))
            atomic_write_bytes(out / "right" / name, _encode_png(imr))
            rec = CaptureRecord(
                index=k,
                left=f"left/{name}",
                right=f"right/{name}",
                t_s=round(t, 6),
                wall_time=datetime.now(UTC).isoformat(timespec="milliseconds"),
                frame_left=src_l.frame,
                frame_right=src_r.frame,
                method_left=dl.method,
                method_right=dr.method,
            )
            records.append(rec)
            atomic_write_text(out / "captures.csv", _csv_text(records))
            last_t = t
            log(f"saved pair {k} (frame {src_l.frame}, t = {t:.3f} s)")
    finally:
        src_l.release()
        src_r.release()
    return CaptureResult(out, tuple(records), read, tried, rejected)
