"""Capture sessions: stereo image pairs of the marker on the tool, paired with the robot's joints
and/or the tool pose the controller reports.

A session is a folder::

    session.yaml   board: {cols, rows, square_m} (a chessboard's inner corners) or a board spec string
                   (``charuco:11x8:0.030:0.022:DICT_5X5_100``, :mod:`~pickplace.calibration.board_spec`);
                   robot; tool_frame; joint_names; created; notes; pose_convention (only in a pose session)
    samples.csv    header: index,t_left,t_right,t_robot,<joint_name>...,<pose columns>...
                   one row per sample (joints in radians, capture times in seconds)
    left/NNNN.png  right/NNNN.png   (NNNN = index, zero-padded to 4)

A session records its setup: ``setup: eye-to-hand`` (default: a fixed camera, the board on the tool) or
``eye-in-hand`` (the camera on the tool, a fixed board), and ``camera: stereo`` (default) or ``mono``. A
mono session holds ``images/NNNN.png`` and its ``samples.csv`` starts ``index,t_image,t_robot``.

A *joint session* has joints only (``pose_convention`` absent); a *pose session* names a
``pose_convention`` (:mod:`pickplace.calibration.pose_conventions`, e.g. ``m_quat_xyzw``) and its rows
end with that convention's columns (``x,y,z,qx,qy,qz,qw``): the tool pose ``T_base_tool``. Its
``joint_names`` may be empty (``[]``, no robot model needed) or list joints recorded beside the poses.

:func:`read_session` checks all of it and says what is wrong; :func:`write_session` writes the two text
files; :func:`append_sample` adds one sample (images first, then the CSV row, each file atomically), as
``pickplace collect`` does. Writing a pose session from other code (e.g. tool poses from tf)::

    sess = CaptureSession(8, 6, 0.03, robot="", tool_frame="tool0", joint_names=(),
                          pose_convention="m_quat_xyzw")
    write_session(folder, sess)
    append_sample(folder, (left, right), None, (t_left, t_right, t_robot), T_base_tool=T)
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
import yaml
from numpy.typing import ArrayLike, NDArray

from pickplace.calibration.pose_conventions import check_pose_values, format_pose, get_convention, parse_pose
from pickplace.errors import InputError
from pickplace.geometry import as_transform
from pickplace.io import atomic_write_bytes, atomic_write_text, read_yaml

if TYPE_CHECKING:
    from pickplace.calibration.board_spec import BoardSpec

__all__ = [
    "Sample",
    "CaptureSession",
    "read_session",
    "write_session",
    "append_sample",
    "image_paths",
    "SAMPLE_COLUMNS",
    "SAMPLE_COLUMNS_MONO",
    "SESSION_SETUPS",
    "SESSION_CAMERAS",
]

SAMPLE_COLUMNS = ("index", "t_left", "t_right", "t_robot")
#: The first columns of a mono session's ``samples.csv``.
SAMPLE_COLUMNS_MONO = ("index", "t_image", "t_robot")
#: Where the camera is (``session.yaml``'s ``setup``) and what it is (``camera``).
SESSION_SETUPS = ("eye-to-hand", "eye-in-hand")
SESSION_CAMERAS = ("stereo", "mono")

#: Joint values beyond this (rad) are refused: no arm's joint turns more than a full turn each way, and
#: degrees (30, 90, ...) land here.
_MAX_ABS_RAD = 2 * math.pi + 1e-6


def image_paths(folder: str | Path, index: int, camera: str = "stereo") -> tuple[Path, Path | None]:
    """``folder/left/NNNN.png`` and ``folder/right/NNNN.png`` of a sample; mono: ``images/NNNN.png``, None."""
    folder = Path(folder)
    if camera == "mono":
        return folder / "images" / f"{index:04d}.png", None
    return folder / "left" / f"{index:04d}.png", folder / "right" / f"{index:04d}.png"


@dataclass(frozen=True)
class Sample:
    """One sample: capture times (s), joints (radians, in the session's ``joint_names`` order; shape
    (0,) in a pose session without joints), the paths of its two images and, in a pose session, the
    tool pose: ``T_base_tool`` (4, 4; metres) and ``pose``, the numbers as written in the session's
    convention.
    """

    index: int
    t_left: float
    t_right: float
    t_robot: float
    q: NDArray[np.float64]
    left_path: Path
    right_path: Path | None
    T_base_tool: NDArray[np.float64] | None = None
    pose: NDArray[np.float64] | None = None

    def to_dict(self) -> dict[str, Any]:
        """The sample as plain data (one row of ``samples.csv``; ``q`` (nq,) as a list, rad)."""
        return {
            "index": self.index,
            "t_left": self.t_left,
            "t_right": self.t_right,
            "t_robot": self.t_robot,
            "q": np.asarray(self.q).tolist(),
            "left_path": str(self.left_path),
            "right_path": None if self.right_path is None else str(self.right_path),
            "T_base_tool": None if self.T_base_tool is None else np.asarray(self.T_base_tool).tolist(),
        }


@dataclass(frozen=True)
class CaptureSession:
    """A capture session (see the module docstring for the files).

    Attributes
    ----------
    cols, rows : int
        Inner corners of the chessboard.
    square_m : float
        Square size (m).
    robot : str
        Robot name (or URDF) the joints belong to.
    tool_frame : str
        The link the marker is mounted on (the tool frame of the robot model).
    joint_names : tuple of str
        Order of the joint values in every sample.
    created : str
        ISO time the session was started.
    notes : str
    samples : tuple of Sample
    path : Path, optional
        The folder it was read from.
    pose_convention : str, optional
        A pose session's convention (a name of
        :data:`pickplace.calibration.pose_conventions.CONVENTIONS`); None for a joint session.
    setup : str
        ``eye-to-hand`` or ``eye-in-hand`` (:data:`SESSION_SETUPS`).
    camera : str
        ``stereo`` (left/ and right/ images) or ``mono`` (images/; a mono sample's ``left_path`` is its
        image, ``right_path`` None, ``t_left == t_right`` its time).
    board : str, optional
        The board spec of a ChArUco board (``charuco:11x8:0.030:0.022:DICT_5X5_100``), written as
        ``board:`` in ``session.yaml``; ``cols, rows`` are then its inner corners. None: the chessboard
        ``cols x rows``, square ``square_m``.
    """

    cols: int
    rows: int
    square_m: float
    robot: str
    tool_frame: str
    joint_names: tuple[str, ...]
    created: str = field(default_factory=lambda: datetime.now(UTC).isoformat(timespec="seconds"))
    notes: str = ""
    samples: tuple[Sample, ...] = ()
    path: Path | None = None
    pose_convention: str | None = None
    setup: str = "eye-to-hand"
    camera: str = "stereo"
    board: str | None = None

    @property
    def board_spec(self) -> BoardSpec:
        """The board the images show (:class:`~pickplace.calibration.board_spec.BoardSpec`)."""
        from pickplace.calibration.board_spec import BoardSpec, parse_board_spec

        if self.board is not None:
            return parse_board_spec(self.board)
        return BoardSpec("chessboard", self.cols, self.rows, self.square_m)

    @property
    def has_poses(self) -> bool:
        """True for a pose session (samples carry ``T_base_tool``)."""
        return self.pose_convention is not None

    @property
    def has_joints(self) -> bool:
        """True when the samples carry joint values."""
        return len(self.joint_names) > 0

    @property
    def pattern(self) -> tuple[int, int]:
        """``(cols, rows)`` inner corners, as OpenCV's detectors take them."""
        return self.cols, self.rows

    def to_dict(self) -> dict[str, Any]:
        """The ``session.yaml`` content."""
        board: Any = {"cols": self.cols, "rows": self.rows, "square_m": self.square_m}
        d = {
            "board": self.board if self.board is not None else board,
            "robot": self.robot,
            "tool_frame": self.tool_frame,
            "joint_names": list(self.joint_names),
            "created": self.created,
            "notes": self.notes,
        }
        if self.pose_convention is not None:
            d["pose_convention"] = get_convention(self.pose_convention).name
        # written only when not the defaults, so sessions of the original layout stay byte-identical
        if self.setup != "eye-to-hand":
            d["setup"] = self.setup
        if self.camera != "stereo":
            d["camera"] = self.camera
        return d


# ---------------------------------------------------------------------------------------------- read
def _read_meta(folder: Path) -> dict[str, Any]:
    path = folder / "session.yaml"
    if not path.is_file():
        raise InputError(
            f"{path}: session file not found — a capture session folder holds session.yaml, "
            "samples.csv, left/ and right/"
        )
    raw = read_yaml(path)
    if not isinstance(raw, dict):
        raise InputError(f"{path}: expected a mapping (board, robot, tool_frame, joint_names, ...)")
    conv = None
    if raw.get("pose_convention") is not None:
        try:
            conv = get_convention(str(raw["pose_convention"])).name
        except InputError as e:
            raise InputError(f"{path}: {e}") from None
    for key in ("board",) if conv else ("board", "joint_names"):
        if key not in raw:
            raise InputError(f"{path}: missing key '{key}' (a pose session names a pose_convention)")
    b = raw["board"]
    board_text = None
    if isinstance(b, str):
        from pickplace.calibration.board_spec import parse_board_spec

        try:
            spec = parse_board_spec(b)
        except InputError as e:
            raise InputError(f"{path}: board: {e}") from None
        if spec.square_m is None:
            raise InputError(f"{path}: board '{b}': give its square size (chessboard:COLSxROWS:SQUARE_M)")
        b = {"cols": spec.inner[0], "rows": spec.inner[1], "square_m": spec.square_m}
        board_text = spec.text() if spec.kind == "charuco" else None
    if not isinstance(b, dict) or any(k not in b for k in ("cols", "rows", "square_m")):
        raise InputError(f"{path}: board: needs cols, rows and square_m")
    try:
        cols, rows, sq = int(b["cols"]), int(b["rows"]), float(b["square_m"])
    except (TypeError, ValueError):
        raise InputError(f"{path}: board: cols and rows must be integers, square_m a number") from None
    if cols < 3 or rows < 3 or not sq > 0:
        raise InputError(f"{path}: board: needs at least 3x3 inner corners and a positive square_m")
    names = raw.get("joint_names") or []
    if not isinstance(names, list) or not (names or conv) or not all(isinstance(n, str) for n in names):
        raise InputError(f"{path}: joint_names: expected a list of joint names")
    if len(set(names)) != len(names):
        raise InputError(f"{path}: joint_names: duplicate names")
    setup, camera = str(raw.get("setup", "eye-to-hand")), str(raw.get("camera", "stereo"))
    if setup not in SESSION_SETUPS:
        raise InputError(f"{path}: setup '{setup}': use {' or '.join(SESSION_SETUPS)}")
    if camera not in SESSION_CAMERAS:
        raise InputError(f"{path}: camera '{camera}': use {' or '.join(SESSION_CAMERAS)}")
    return {
        "setup": setup,
        "camera": camera,
        "cols": cols,
        "rows": rows,
        "square_m": sq,
        "robot": str(raw.get("robot", "")),
        "tool_frame": str(raw.get("tool_frame", "")),
        "joint_names": tuple(names),
        "created": str(raw.get("created", "")),
        "notes": str(raw.get("notes", "") or ""),
        "pose_convention": conv,
        "board": board_text,
    }


def _read_samples(
    folder: Path,
    joint_names: tuple[str, ...],
    check_images: bool,
    convention: str | None = None,
    camera: str = "stereo",
) -> tuple[Sample, ...]:
    path = folder / "samples.csv"
    if not path.is_file():
        raise InputError(f"{path}: samples file not found")
    lines = [ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.strip()]
    if not lines:
        raise InputError(
            f"{path}: empty — expected a header "
            f"{','.join(SAMPLE_COLUMNS)},<joint names> and one row per sample"
        )
    header = [c.strip() for c in next(csv.reader([lines[0]]))]
    want = list(SAMPLE_COLUMNS_MONO if camera == "mono" else SAMPLE_COLUMNS)
    nt = len(want) - 1  # time columns
    if header[: len(want)] != want:
        got = ",".join(header[: len(want)])
        raise InputError(f"{path}: header must start with {','.join(want)} (a {camera} session), got {got}")
    conv = get_convention(convention) if convention else None
    pose_cols = list(conv.columns) if conv else []
    if conv and header[len(header) - conv.width :] != pose_cols:
        raise InputError(
            f"{path}: a session in pose convention {conv.name} must end its header with "
            f"{','.join(pose_cols)}, got {','.join(header[nt + 1 :])}"
        )
    jn = header[nt + 1 : len(header) - len(pose_cols)]
    if sorted(jn) != sorted(joint_names) or len(jn) != len(joint_names):
        raise InputError(
            f"{path}: header joints {jn} do not match session.yaml joint_names {list(joint_names)}"
        )
    perm = [jn.index(n) for n in joint_names]
    samples: list[Sample] = []
    seen: set[int] = set()
    for k, ln in enumerate(lines[1:], start=2):
        cells = [c.strip() for c in next(csv.reader([ln]))]
        if len(cells) != len(header):
            raise InputError(
                f"{path} (line {k}): {len(cells)} values for {len(header)} columns "
                f"({len(joint_names)} joints" + (f", {len(pose_cols)} pose numbers)" if conv else ")")
            )
        try:
            idx_f = float(cells[0])
            vals = [float(c) for c in cells[1:]]
        except ValueError:
            raise InputError(f"{path} (line {k}): values must be numbers") from None
        if idx_f != int(idx_f) or idx_f < 0:
            raise InputError(f"{path} (line {k}): index must be a non-negative integer, got {cells[0]}")
        idx = int(idx_f)
        if idx in seen:
            raise InputError(f"{path} (line {k}): duplicate index {idx}")
        seen.add(idx)
        if not all(math.isfinite(v) for v in vals):
            raise InputError(f"{path} (line {k}): values must be finite")
        for name, v in zip(jn, vals[nt : nt + len(jn)], strict=True):
            if abs(v) > _MAX_ABS_RAD:
                raise InputError(
                    f"{path} (line {k}, sample {idx}): joint {name} = {v:g} is beyond +-2 pi "
                    "— degrees? the file must hold radians"
                )
        q = np.array(vals[nt : nt + len(jn)], dtype=float)[perm]
        pose = T = None
        if conv:
            pose = np.array(vals[nt + len(jn) :], dtype=float)
            T = parse_pose(pose, conv, f"{path} (line {k}, sample {idx})")
        lp, rp = image_paths(folder, idx, camera)
        if check_images:
            for p in (lp, rp):
                if p is not None and not p.is_file():
                    raise InputError(f"{p}: image of sample {idx} not found")
        t_l, t_r, t_robot = (vals[0], vals[0], vals[1]) if camera == "mono" else (vals[0], vals[1], vals[2])
        samples.append(Sample(idx, t_l, t_r, t_robot, q, lp, rp, T, pose))
    return tuple(samples)


def read_session(folder: str | Path, check_images: bool = True) -> CaptureSession:
    """Read and check a capture session folder.

    Raises
    ------
    InputError
        For a missing folder or file, a bad ``session.yaml``, a ``samples.csv`` header that does not
        start with ``index,t_left,t_right,t_robot`` or whose joints differ from ``joint_names``, a row
        with the wrong number of values, a duplicate index, a joint value beyond +-2 pi (degrees),
        a missing image; in a pose session an unknown ``pose_convention``, a header that does not end
        with its columns, a pose that does not parse (:func:`~pickplace.calibration.pose_conventions.
        parse_pose`) or numbers that fail :func:`~pickplace.calibration.pose_conventions.check_pose_values`
        (degrees in a radian convention, positions that look like the other unit).
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"{folder}: capture session folder not found")
    meta = _read_meta(folder)
    samples = _read_samples(
        folder, meta["joint_names"], check_images, meta["pose_convention"], meta["camera"]
    )
    if meta["pose_convention"] and samples:
        check_pose_values(
            np.stack([s.pose for s in samples]), meta["pose_convention"], str(folder / "samples.csv")
        )
    return CaptureSession(**meta, samples=samples, path=folder)


# --------------------------------------------------------------------------------------------- write
def _pose_numbers(s: Sample, convention: str) -> NDArray[np.float64]:
    """The sample's pose in ``convention``: its numbers as given, else ``T_base_tool`` formatted."""
    conv = get_convention(convention)
    if s.pose is not None:
        v = np.asarray(s.pose, float).reshape(-1)
        parse_pose(v, conv, f"sample {s.index}: `pose`")  # validated, written as given
        return v
    if s.T_base_tool is None:
        raise InputError(f"sample {s.index}: no tool pose (`T_base_tool`) for the pose session")
    try:
        return format_pose(s.T_base_tool, conv)
    except ValueError as e:
        raise InputError(f"sample {s.index}: `T_base_tool`: {e}") from None


def _csv_text(
    joint_names: Sequence[str],
    samples: Sequence[Sample],
    convention: str | None = None,
    camera: str = "stereo",
) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    pose_cols = get_convention(convention).columns if convention else ()
    mono = camera == "mono"
    w.writerow([*(SAMPLE_COLUMNS_MONO if mono else SAMPLE_COLUMNS), *joint_names, *pose_cols])
    for s in samples:
        q = np.asarray(s.q, float).reshape(-1) if s.q is not None else np.zeros(0)
        if q.size != len(joint_names):
            raise InputError(f"sample {s.index}: {q.size} joint values for {len(joint_names)} joints")
        pose = _pose_numbers(s, convention) if convention else ()
        times = (s.t_left, s.t_robot) if mono else (s.t_left, s.t_right, s.t_robot)
        w.writerow(
            [
                s.index,
                *(f"{t:.6f}" for t in times),
                *(repr(float(v)) for v in q),
                *(repr(float(v)) for v in pose),
            ]
        )
    return buf.getvalue()


def write_session(folder: str | Path, session: CaptureSession) -> Path:
    """Write ``session.yaml`` and ``samples.csv`` of ``session`` into ``folder`` (each atomically).

    The images are not written here: they are expected at ``left/NNNN.png``, ``right/NNNN.png``
    (see :func:`image_paths` and :func:`append_sample`).
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    csv_text = _csv_text(
        session.joint_names,
        sorted(session.samples, key=lambda s: s.index),
        session.pose_convention,
        session.camera,
    )
    text = yaml.safe_dump(session.to_dict(), sort_keys=False, default_flow_style=None, width=120)
    atomic_write_text(folder / "session.yaml", text)
    atomic_write_text(folder / "samples.csv", csv_text)
    return folder


def _encode_png(img: NDArray, what: str) -> bytes:
    img = np.asarray(img)
    if img.dtype != np.uint8 or img.ndim not in (2, 3):
        raise InputError(f"{what}: expected a uint8 gray or BGR image, got {img.dtype} {img.shape}")
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise InputError(f"{what}: cannot encode as PNG")
    return buf.tobytes()


def append_sample(
    folder: str | Path,
    images: tuple[NDArray, ...],
    q: ArrayLike | None,
    times: tuple[float, float, float],
    index: int | None = None,
    *,
    T_base_tool: ArrayLike | None = None,
    pose: ArrayLike | None = None,
) -> Sample:
    """Append one sample to an existing session.

    Parameters
    ----------
    folder : path
        A session folder with ``session.yaml`` (and ``samples.csv`` unless this is the first sample).
    images : tuple of ndarray
        Left and right images (uint8, gray or BGR); a mono session: one image.
    q : array-like, shape (n,), or None
        Joint values in the session's ``joint_names`` order (radians); None (or empty) in a pose
        session without joints.
    times : tuple of float
        ``(t_left, t_right, t_robot)`` capture times (s); ``t_robot`` is the time of the joints or pose.
        A mono session: ``(t_image, t_robot)``.
    index : int, optional
        Default: one more than the largest index so far (0 for the first sample).
    T_base_tool : array-like, shape (4, 4), optional
        Pose session: the tool pose (metres), written in the session's ``pose_convention``
        (validated by :func:`pickplace.geometry.as_transform`).
    pose : array-like, shape (width,), optional
        Pose session, instead of ``T_base_tool``: the numbers already in the session's convention
        (written as given, so a controller's own numbers stay in the file).

    Returns
    -------
    Sample
        The appended sample. The images are written first and the CSV row last (each atomically), so
        an interrupted append never leaves a row without its images.
    """
    folder = Path(folder)
    meta = _read_meta(folder)
    names, conv, camera = meta["joint_names"], meta["pose_convention"], meta["camera"]
    existing = _read_samples(folder, names, False, conv, camera) if (folder / "samples.csv").is_file() else ()
    n_img = 1 if camera == "mono" else 2
    if len(images) != n_img:
        raise InputError(f"{folder}: a {camera} session takes {n_img} image(s) per sample, got {len(images)}")
    qv = np.zeros(0) if q is None else np.asarray(q, dtype=float).reshape(-1)
    if qv.size != len(names):
        raise InputError(f"joints: {qv.size} values for the session's {len(names)} joints {list(names)}")
    if not np.all(np.isfinite(qv)):
        raise InputError("joints: values must be finite")
    if len(times) != n_img + 1 or not all(math.isfinite(float(t)) for t in times):
        what = "(t_image, t_robot)" if camera == "mono" else "(t_left, t_right, t_robot)"
        raise InputError(f"times: expected {n_img + 1} finite numbers {what}")
    if camera == "mono":
        times = (times[0], times[0], times[1])
    T = pv = None
    if conv is None and (T_base_tool is not None or pose is not None):
        raise InputError(f"{folder}: a joint session (no pose_convention in session.yaml) takes no tool pose")
    if conv is not None:
        if (T_base_tool is None) == (pose is None):
            raise InputError(f"{folder}: a pose session needs the tool pose: `T_base_tool` or `pose`")
        if pose is not None:
            pv = np.asarray(pose, dtype=float).reshape(-1)
            T = parse_pose(pv, conv, "`pose`")
        else:
            try:
                T = as_transform(T_base_tool, "`T_base_tool`")
            except ValueError as e:
                raise InputError(str(e)) from None
            pv = format_pose(T, conv)
    idx = (max((s.index for s in existing), default=-1) + 1) if index is None else int(index)
    if any(s.index == idx for s in existing):
        raise InputError(f"{folder}: sample {idx} already exists")
    lp, rp = image_paths(folder, idx, camera)
    atomic_write_bytes(lp, _encode_png(images[0], "image" if rp is None else "left image"))
    if rp is not None:
        atomic_write_bytes(rp, _encode_png(images[1], "right image"))
    s = Sample(idx, float(times[0]), float(times[1]), float(times[2]), qv, lp, rp, T, pv)
    atomic_write_text(folder / "samples.csv", _csv_text(names, [*existing, s], conv, camera))
    return s
