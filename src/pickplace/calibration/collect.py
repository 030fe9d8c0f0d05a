"""Recording a capture session: image pairs + robot joints, checked and appended (``pickplace collect``).

Joint lines (one per sample): ``q1,...,qn`` (radians, the session's joint order) or ``t,q1,...,qn``
where ``t`` is the robot's timestamp in seconds since the Unix epoch; commas and/or spaces separate,
``#`` starts a comment, blank lines are skipped.

Pose lines (a pose session, ``pose_convention`` given): the tool pose in that convention
(:mod:`pickplace.calibration.pose_conventions`, e.g. ``x,y,z,qx,qy,qz,qw`` for ``m_quat_xyzw``), or a
timestamp then the pose; the same separators, comments, time-sync and board checks as joint lines.

Capture times: live frames are stamped right after their grab (both cameras are grabbed first, then
decoded, to keep them close), image files by their modification time; joints by their timestamp, else
when their line is read; for image files an untimestamped line takes the images' time (no skew is
measured then). A sample is refused when its two images or its images and joints differ by more than
``max_skew`` seconds, or when the board is not found in both images.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError

if TYPE_CHECKING:
    from pickplace.calibration.session import CaptureSession
    from pickplace.robot import Robot
    from pickplace.workcell import Workcell

__all__ = [
    "parse_joint_line",
    "parse_pose_line",
    "CollectResult",
    "collect_samples",
    "ensure_session",
    "camera_pairs",
    "file_pairs",
    "FramePair",
    "session_board_found",
]


def session_board_found(image: NDArray[np.uint8], session: CaptureSession) -> bool:
    """True when the session's board is found in ``image`` (gray or BGR): a chessboard whole, a ChArUco
    board with at least :data:`~pickplace.calibration.handeye_model.MIN_CORNERS` corners identified.
    """
    from pickplace.calibration.board import detect_board

    if session.board is None:
        return detect_board(image, session.pattern) is not None
    from pickplace.calibration.board_spec import detect_board_points
    from pickplace.calibration.handeye_model import MIN_CORNERS

    bp = detect_board_points(image, session.board_spec)
    return bp is not None and len(bp) >= MIN_CORNERS


#: (left image, t_left, right image, t_right)
FramePair = tuple[NDArray[np.uint8], float, NDArray[np.uint8], float]


def parse_joint_line(line: str, n: int) -> tuple[float | None, NDArray[np.float64]] | None:
    """``(timestamp or None, q (n,))`` from a joint line; None for a blank or comment line.

    Raises
    ------
    InputError
        When the line has neither n nor n+1 numbers.
    """
    text = line.split("#", 1)[0].strip()
    if not text:
        return None
    try:
        vals = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"joint line '{line.strip()}': expected numbers (radians)") from None
    if len(vals) == n:
        return None, np.array(vals)
    if len(vals) == n + 1:
        return vals[0], np.array(vals[1:])
    raise InputError(
        f"joint line '{line.strip()}': {len(vals)} numbers for {n} joints "
        f"(give q1..q{n}, or a timestamp then q1..q{n})"
    )


def parse_pose_line(line: str, convention: str) -> tuple[float | None, NDArray[np.float64]] | None:
    """``(timestamp or None, pose numbers (width,))`` from a pose line; None for a blank or comment line.

    Raises
    ------
    InputError
        When the line has neither width nor width+1 numbers, or its pose does not parse
        (:func:`~pickplace.calibration.pose_conventions.parse_pose`: a quaternion whose norm is not 1,
        a matrix that is not rigid).
    """
    from pickplace.calibration.pose_conventions import get_convention, parse_pose

    conv = get_convention(convention)
    text = line.split("#", 1)[0].strip()
    if not text:
        return None
    try:
        vals = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"pose line '{line.strip()}': expected numbers ({','.join(conv.columns)})") from None
    if len(vals) not in (conv.width, conv.width + 1):
        raise InputError(
            f"pose line '{line.strip()}': {len(vals)} numbers, pose convention {conv.name} has "
            f"{conv.width} ({','.join(conv.columns)}; or a timestamp first)"
        )
    t = vals[0] if len(vals) == conv.width + 1 else None
    v = np.array(vals[len(vals) - conv.width :])
    parse_pose(v, conv, f"pose line '{line.strip()}'")
    return t, v


@dataclass(frozen=True)
class CollectResult:
    """Indices appended and the refused samples ``(line number, reason)``."""

    appended: tuple[int, ...]
    refused: tuple[tuple[int, str], ...]

    def to_dict(self) -> dict[str, Any]:
        """The result as plain data: appended sample indices and ``{line, reason}`` per refused line."""
        return {
            "appended": list(self.appended),
            "refused": [{"line": k, "reason": r} for k, r in self.refused],
        }


def ensure_session(
    folder: str | Path,
    workcell: Workcell,
    create: bool = True,
    pose_convention: str | None = None,
    *,
    pose_joints: bool = False,
    tool_frame: str | None = None,
    setup: str = "eye-to-hand",
    camera: str = "stereo",
) -> CaptureSession:
    """The session in ``folder``; made from the workcell when there is none (and written, with an empty
    ``samples.csv``, when ``create``). An existing joint session must have as many joints as the
    robot; with ``pose_convention`` the session is a pose session (no joints, or the robot's joints
    beside the poses with ``pose_joints``; ``tool_frame`` names the posed frame, default the robot's
    tool link) in that convention, and an existing one must have the same convention, joints and
    tool frame. ``setup`` and ``camera`` (``stereo`` or ``mono``) are recorded in a new session and must
    match an existing one's.
    """
    from pickplace.calibration.pose_conventions import get_convention
    from pickplace.calibration.session import CaptureSession, read_session, write_session

    folder = Path(folder)
    conv = get_convention(pose_convention).name if pose_convention else None
    if (folder / "session.yaml").is_file():
        s = read_session(folder, check_images=False)
        if (s.setup, s.camera) != (setup, camera):
            raise InputError(
                f"{folder}: the session was recorded {s.setup} with a {s.camera} camera, the samples given "
                f"are {setup}, {camera} — use a new session folder"
            )
        if s.pose_convention != conv:
            have = f"pose convention {s.pose_convention}" if s.pose_convention else "joints"
            want = f"pose convention {conv}" if conv else "joints"
            raise InputError(
                f"{folder}: the session records {have}, the samples given are {want} — use the "
                "session's kind (or a new session folder)"
            )
        if conv is None and len(s.joint_names) != workcell.robot.nq:
            raise InputError(
                f"{folder}: the session has {len(s.joint_names)} joints {list(s.joint_names)}, "
                f"the workcell's robot {workcell.robot.nq} — use the session's workcell"
            )
        if conv is not None and pose_joints != s.has_joints:
            have = f"joints {list(s.joint_names)} beside its poses" if s.has_joints else "no joints"
            raise InputError(
                f"{folder}: the pose session records {have}, the samples given "
                f"{'have joints too' if pose_joints else 'only poses'} — use a new session folder"
            )
        if conv is not None and tool_frame is not None and s.tool_frame != tool_frame:
            raise InputError(
                f"{folder}: the session's poses are of tool frame {s.tool_frame}, the samples given of "
                f"{tool_frame} — use a new session folder"
            )
        return s
    m = workcell.marker
    if m is None:
        raise InputError(f"workcell {workcell.name}: no 'marker' section (the board a session records)")
    r = workcell.robot
    s = CaptureSession(
        m.cols,
        m.rows,
        m.square_m,
        r.name,
        tool_frame or r.tool_link,
        () if conv and not pose_joints else tuple(r.joint_names),
        notes=f"recorded with pickplace collect (workcell {workcell.name})",
        pose_convention=conv,
        setup=setup,
        camera=camera,
        board=m.board.text() if m.is_charuco else None,  # type: ignore[union-attr]
    )
    if create:
        write_session(folder, s)
    return s


def camera_pairs(
    left: str, right: str | None, clock: Callable[[], float] = time.time
) -> Callable[[], FramePair]:
    """A function grabbing one stereo pair from two ``cv2.VideoCapture`` sources (index or URL); with
    ``right`` None one frame of one camera (its right image None).
    """
    caps = []
    srcs = (("`left`", left), ("`right`", right)) if right is not None else (("`camera`", left),)
    for side, src in srcs:
        cap = cv2.VideoCapture(int(src) if str(src).isdigit() else str(src))
        if not cap.isOpened():
            raise InputError(f"{side} {src}: cannot open the camera or stream")
        caps.append(cap)

    def grab() -> FramePair:
        if len(caps) == 1:
            ok = caps[0].grab()
            t = clock()
            if not ok:
                raise InputError("camera: grab failed (disconnected?)")
            return caps[0].retrieve()[1], t, None, t  # type: ignore[return-value]
        ok_l = caps[0].grab()
        t_l = clock()
        ok_r = caps[1].grab()
        t_r = clock()
        if not (ok_l and ok_r):
            raise InputError("camera: grab failed (disconnected?)")
        im_l, im_r = caps[0].retrieve()[1], caps[1].retrieve()[1]
        return im_l, t_l, im_r, t_r

    return grab


def file_pairs(left: str | Path, right: str | Path | None) -> Iterator[tuple[FramePair, bool]]:
    """Image pairs from two files, or two folders paired in sorted order; stamped by modification time.
    With ``right`` None: the images of one camera (their right image None).
    """

    def listing(p: Path) -> list[Path]:
        if p.is_dir():
            return sorted(
                q
                for q in p.iterdir()
                if q.suffix.lower() in (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")
            )
        if not p.is_file():
            raise InputError(f"{p}: image file or folder not found")
        return [p]

    L = listing(Path(left))
    if right is None:
        for a in L:
            ia = cv2.imread(str(a), cv2.IMREAD_UNCHANGED)
            if ia is None:
                raise InputError(f"{a}: cannot read the image")
            t = a.stat().st_mtime
            yield (ia, t, None, t), True  # type: ignore[misc]
        return
    R = listing(Path(right))
    if len(L) != len(R):
        raise InputError(f"{left}: {len(L)} images but {right}: {len(R)} — the pairs must match")
    for a, b in zip(L, R, strict=True):
        ia, ib = cv2.imread(str(a), cv2.IMREAD_UNCHANGED), cv2.imread(str(b), cv2.IMREAD_UNCHANGED)
        if ia is None or ib is None:
            raise InputError(f"{a if ia is None else b}: cannot read the image")
        yield (ia, a.stat().st_mtime, ib, b.stat().st_mtime), True


def _check_joint_line(k: int, q: NDArray[np.float64], names: Sequence[str], robot: Robot) -> None:
    """InputError for a joint value beyond +-2 pi or outside the robot's limits (degrees, most likely)."""
    order = list(names)
    for name, v in zip(order, q, strict=True):
        lim = None
        if name in robot.joint_names:
            j = list(robot.joint_names).index(name)
            lim = (float(robot.lower[j]), float(robot.upper[j]))
        if abs(v) > 2 * np.pi + 1e-6 or (lim is not None and not lim[0] - 1e-6 <= v <= lim[1] + 1e-6):
            where = f"limits [{lim[0]:.4f}, {lim[1]:.4f}] rad" if lim else "+-2 pi"
            raise InputError(
                f"joint line {k}: joint {name} = {v:g} is outside the {where} of robot {robot.name} "
                "— degrees? the file must hold radians"
            )


def collect_samples(
    folder: str | Path,
    workcell: Workcell,
    joint_lines: Iterable[str],
    frames: Callable[[], FramePair] | Iterator[tuple[FramePair, bool]],
    max_skew: float = 0.05,
    clock: Callable[[], float] = time.time,
    pose_convention: str | None = None,
    setup: str = "eye-to-hand",
    camera: str = "stereo",
) -> CollectResult:
    """Append one sample per joint line (or pose line), with the next image pair from ``frames``.

    Parameters
    ----------
    folder : path
        Session folder (created from the workcell when it has no ``session.yaml``).
    workcell : Workcell
    joint_lines : iterable of str
        Joint lines (see the module docstring); read lazily, so a pipe works sample by sample.
    frames : callable or iterator
        A live grabber (:func:`camera_pairs`, called after each line is read) or the pairs of
        :func:`file_pairs` (one per line, in order).
    max_skew : float
        Largest time difference (s) between the two images and between images and joints.
    clock : callable
        The time source of live captures and untimestamped lines.
    pose_convention : str, optional
        The lines are tool poses in this convention (a pose session), not joints.
    setup, camera : str
        Recorded in a new session, checked against an existing one; ``camera`` mono takes the frames of
        one camera (their right image None).

    Returns
    -------
    CollectResult

    Raises
    ------
    InputError
        A joint line with the wrong count of numbers, or a joint value outside the robot's limits or
        beyond +-2 pi ("degrees? the file must hold radians"), before its images are read; a pose
        line that does not parse (:func:`parse_pose_line`); a session of the other kind.
    """
    from pickplace.calibration.session import append_sample

    if not max_skew > 0:
        raise InputError(f"`max_skew` {max_skew}: must be positive (seconds)")
    # the folder is written only with the first accepted sample: bad input leaves nothing behind
    sess = ensure_session(
        folder, workcell, create=False, pose_convention=pose_convention, setup=setup, camera=camera
    )
    n = len(sess.joint_names)
    live = callable(frames)
    appended, refused = [], []
    for k, line in enumerate(joint_lines, start=1):
        parsed = parse_pose_line(line, sess.pose_convention) if pose_convention else parse_joint_line(line, n)
        if parsed is None:
            continue
        t_q, q = parsed
        if not pose_convention:
            _check_joint_line(k, q, sess.joint_names, workcell.robot)
        t_read = clock()
        if live:
            im_l, t_l, im_r, t_r = frames()
            from_files = False
        else:
            try:
                (im_l, t_l, im_r, t_r), from_files = next(frames)
            except StopIteration:
                raise InputError(
                    f"joint line {k}: no image pair left for it (more joint lines than images)"
                ) from None
        if t_q is None:
            t_q = 0.5 * (t_l + t_r) if from_files else t_read
        why = None
        if camera == "mono":
            t_r = t_l
        if abs(t_l - t_r) > max_skew:
            why = f"left and right images {abs(t_l - t_r):.3f} s apart (> `max_skew` {max_skew:g})"
        elif max(abs(t_l - t_q), abs(t_r - t_q)) > max_skew:
            why = (
                f"images and joints {max(abs(t_l - t_q), abs(t_r - t_q)):.3f} s apart "
                f"(> `max_skew` {max_skew:g})"
            )
        else:
            views = (("left", im_l), ("right", im_r)) if camera == "stereo" else (("", im_l),)
            for side, im in views:
                if not session_board_found(im, sess):
                    board = sess.board or f"{sess.cols}x{sess.rows}"
                    why = f"board {board} not found in the {side or 'camera'} image"
                    break
        if why is not None:
            refused.append((k, why))
            continue
        if not (Path(folder) / "session.yaml").is_file():
            ensure_session(
                folder, workcell, create=True, pose_convention=pose_convention, setup=setup, camera=camera
            )
        images, times = ((im_l, im_r), (t_l, t_r, t_q)) if camera == "stereo" else ((im_l,), (t_l, t_q))
        if pose_convention:
            s = append_sample(folder, images, None, times, pose=q)
        else:
            s = append_sample(folder, images, q, times)
        appended.append(s.index)
    return CollectResult(tuple(appended), tuple(refused))
