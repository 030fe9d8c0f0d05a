"""Capture-session samples and hand-eye pose pairs from a ROS recording (``pickplace collect --bag``).

Reads ROS 1 ``.bag`` files and ROS 2 bags (a folder with ``metadata.yaml``, or one ``.db3`` or ``.mcap``
file) with the pure-Python ``rosbags`` library (no ROS install); every use of ``rosbags`` in the project
is in this module.

Session samples (:func:`plan_bag_samples`, then :func:`bag_image_pairs`):

- images from ``sensor_msgs/Image`` (rgb8, bgr8, rgba8, bgra8, mono8, mono16, bayer_*8) or
  ``sensor_msgs/CompressedImage`` (anything ``cv2.imdecode`` reads), stamped by their header (the
  bag's receive time when the header stamp is zero);
- left and right images paired by stamp, at most ``max_skew`` apart; an image without a partner is a
  dropped frame, reported and skipped;
- the joints of ``sensor_msgs/JointState`` mapped to the robot's joint order by name (extra joints, a
  gripper say, are ignored; messages without all the robot's joints are skipped), interpolated to the
  pair's time (``t_robot`` = that time) from the samples around it, of which the nearest must be within
  ``max_skew``;
- the motion check: a pair is refused when a joint moves more than ``max_motion_rad`` within
  ``+-max_skew`` of it, or when the recorded joint velocity says it would;
- with ``still_s``: the arm's still periods (no joint moving more than ``max_motion_rad`` for at least
  ``still_s`` seconds) are found from the joint states, and the pair nearest the middle of each is
  taken, instead of every pair;
- or, with ``tf`` (``BASE:TOOL``), the tool pose ``T_base_tool`` looked up in the bag's tf tree at the
  pair's time instead of (or beside) the joints: the same checks on the pose (a lookup more than
  ``max_skew`` outside its edges' samples is refused, so is a pose moving more than ``max_motion_m`` /
  ``max_motion_rad`` within ``+-max_skew``), still periods found from the pose when no joints are read.

Pose pairs the easy_handeye way (:func:`pose_pairs_from_bag`): ``T_base_tool`` and ``T_cam_marker``
looked up in ``/tf`` and ``/tf_static`` (:class:`pickplace.calibration.tf.TfBuffer`: chained through
intermediate frames, interpolated, no extrapolation beyond ``max_skew``) at the tool's still periods,
written by :func:`write_pose_pairs_csv` in the CSV form ``calibrate handeye --pose-pairs`` reads.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.calibration.tf import TfBuffer, frame_pair
from pickplace.errors import InputError
from pickplace.geometry import R_to_quat_xyzw, make_T, quat_xyzw_to_R, rotation_error_deg

if TYPE_CHECKING:
    from rosbags.highlevel import AnyReader

__all__ = [
    "BagOptions",
    "BagPair",
    "BagPlan",
    "PosePairs",
    "bag_topics",
    "plan_bag_samples",
    "bag_image_pairs",
    "decode_image",
    "still_periods",
    "read_tf",
    "pose_pairs_from_bag",
    "write_pose_pairs_csv",
]

_IMAGE_TYPES = ("sensor_msgs/msg/Image", "sensor_msgs/msg/CompressedImage")
_JOINT_TYPE = "sensor_msgs/msg/JointState"
_TF_TYPE = "tf2_msgs/msg/TFMessage"
# cv_bridge's mapping: OpenCV names a Bayer pattern by its second row
_BAYER = {
    "bayer_rggb8": cv2.COLOR_BayerBG2BGR,
    "bayer_bggr8": cv2.COLOR_BayerRG2BGR,
    "bayer_gbrg8": cv2.COLOR_BayerGR2BGR,
    "bayer_grbg8": cv2.COLOR_BayerGB2BGR,
}
_RAW_ENCODINGS = ("rgb8", "bgr8", "rgba8", "bgra8", "mono8", "8uc1", "mono16", "16uc1", *_BAYER)


@dataclass(frozen=True)
class BagOptions:
    """What to read from a bag and how samples are chosen.

    Attributes
    ----------
    joints_topic : str
        ``sensor_msgs/JointState`` topic.
    left_topic, right_topic : str
        Image topics (``sensor_msgs/Image`` or ``sensor_msgs/CompressedImage``).
    max_skew : float
        Largest time (s) between a left and a right image, between a pair and its nearest joint state,
        and the half-width of the motion check's window; also how far a tf lookup may lie outside an
        edge's samples.
    still_s : float, optional
        Take one pair per still period of at least this many seconds instead of every pair.
    max_motion_rad : float
        Largest joint motion (rad) within ``+-max_skew`` of a sample (and within a still period);
        also the rotation tolerance (rad) of the tool's stillness from tf.
    max_motion_m : float
        Largest tool translation (m) within a still period found from tf.
    """

    joints_topic: str = "/joint_states"
    left_topic: str = "/left/image_raw"
    right_topic: str = "/right/image_raw"
    max_skew: float = 0.05
    still_s: float | None = None
    max_motion_rad: float = math.radians(0.05)
    max_motion_m: float = 0.0005

    def check(self) -> None:
        """InputError for a non-positive ``max_skew``, ``still_s`` or motion threshold."""
        if not self.max_skew > 0:
            raise InputError(f"`max_skew` {self.max_skew}: must be positive (seconds)")
        if self.still_s is not None and not self.still_s > 0:
            raise InputError(f"`still_s` {self.still_s}: must be positive (seconds)")
        if not self.max_motion_rad > 0 or not self.max_motion_m > 0:
            raise InputError("`max_motion_rad` and `max_motion_m` must be positive")


@dataclass(frozen=True)
class BagPair:
    """A chosen image pair with its joints: header times (s), ``q`` (nq,) in the robot's joint order
    (rad; shape (0,) when only tf is read), the bag's receive times of its two images (ns; with the
    header times they find the images again on the second pass) and, with ``tf``, ``T_base_tool``
    (4, 4; metres) at ``t_robot``.
    """

    t_left: float
    t_right: float
    t_robot: float
    q: NDArray[np.float64]
    left_ns: int
    right_ns: int
    T_base_tool: NDArray[np.float64] | None = None

    @property
    def t(self) -> float:
        """The pair's time: the mean of its two image stamps (s)."""
        return 0.5 * (self.t_left + self.t_right)

    def to_dict(self) -> dict[str, Any]:
        """Plain data: times, ``q`` as a list, image indices."""
        return {
            "t_left": self.t_left,
            "t_right": self.t_right,
            "t_robot": self.t_robot,
            "q": np.asarray(self.q).tolist(),
            "left_ns": self.left_ns,
            "right_ns": self.right_ns,
            "T_base_tool": None if self.T_base_tool is None else np.asarray(self.T_base_tool).tolist(),
        }


@dataclass(frozen=True)
class BagPlan:
    """What :func:`plan_bag_samples` found.

    Attributes
    ----------
    pairs : tuple of BagPair
        The pairs to record, in time order.
    refused : tuple of (float, str)
        ``(time, reason)`` of pairs refused (the arm moving, no joint state near, joints out of limits,
        a tf lookup that would extrapolate).
    dropped : tuple of str
        Dropped frames (an image without a partner) and still periods without a usable pair.
    counts : dict of str to int
        Messages read: ``left``, ``right``, ``joints`` (usable joint states), ``joints_skipped``,
        ``tf`` (stamps of the tool pose's time-stamped tf edges; 0 without ``tf``).
    still_periods : tuple of (float, float)
        Still periods found (empty without ``still_s``).
    tf : (str, str), optional
        The ``(base, tool)`` frames of ``T_base_tool`` (None when no pose was looked up).
    """

    pairs: tuple[BagPair, ...]
    refused: tuple[tuple[float, str], ...]
    dropped: tuple[str, ...]
    counts: dict[str, int]
    still_periods: tuple[tuple[float, float], ...] = ()
    tf: tuple[str, str] | None = None

    def to_dict(self) -> dict[str, Any]:
        """Plain data of the plan."""
        return {
            "pairs": [p.to_dict() for p in self.pairs],
            "refused": [{"t": t, "reason": r} for t, r in self.refused],
            "dropped": list(self.dropped),
            "counts": dict(self.counts),
            "still_periods": [list(p) for p in self.still_periods],
            "tf": None if self.tf is None else list(self.tf),
        }


# ---------------------------------------------------------------------------------------- bag access
@contextlib.contextmanager
def _open(path: str | Path) -> Iterator[AnyReader]:
    """An open ``AnyReader``; any failure to open is one InputError line naming the file."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    p = Path(path)
    if not p.exists():
        raise InputError(f"{p}: bag not found")
    reader = None
    try:
        # bags of old ROS 2 releases store no message definitions: fall back to the standard ones
        reader = AnyReader([p], default_typestore=get_typestore(Stores.ROS2_HUMBLE))
        reader.open()
    except Exception as e:  # rosbags raises several types (AnyReaderError, ReaderError, OSError, ...)
        why = " ".join(str(a) for a in e.args) or type(e).__name__
        raise InputError(
            f"{p}: cannot read it as a ROS bag (ROS 1 .bag, ROS 2 folder, .db3 or .mcap): {why}"
        ) from None
    try:
        yield reader
    finally:
        reader.close()


def _topics(reader: AnyReader) -> dict[str, tuple[str, int]]:
    return {name: (str(info.msgtype), int(info.msgcount)) for name, info in reader.topics.items()}


def bag_topics(path: str | Path) -> dict[str, tuple[str, int]]:
    """``{topic: (message type, message count)}`` of a bag."""
    with _open(path) as r:
        return _topics(r)


def _listing(topics: dict[str, tuple[str, int]]) -> str:
    return ", ".join(f"{t} ({m}, {n})" for t, (m, n) in sorted(topics.items())) or "none"


def _require(
    path: Path, topics: dict[str, tuple[str, int]], topic: str, param: str, types: Sequence[str]
) -> str:
    if topic not in topics:
        raise InputError(f"{path}: no topic {topic} (`{param}`); the bag has: {_listing(topics)}")
    msgtype = topics[topic][0]
    if msgtype not in types:
        want = " or ".join(t.replace("/msg/", "/") for t in types)
        raise InputError(f"{path}: topic {topic} (`{param}`) is {msgtype}, expected {want}")
    return msgtype


def _stamp(msg: Any, t_bag_ns: int) -> float:
    h = getattr(msg, "header", None)
    if h is not None:
        s = h.stamp.sec + 1e-9 * h.stamp.nanosec
        if s > 0:
            return float(s)
    return 1e-9 * t_bag_ns


# ------------------------------------------------------------------------------------------- images
def _to_u8(img: NDArray) -> NDArray[np.uint8]:
    if img.dtype == np.uint8:
        return img
    m = float(img.max()) if img.size else 0.0
    # 16-bit cameras often fill 10 or 12 bits: stretch by the image's own maximum
    return (img.astype(np.float32) * (255.0 / m if m > 0 else 0.0)).round().astype(np.uint8)


def decode_image(msg: Any, msgtype: str) -> NDArray[np.uint8]:
    """A ``sensor_msgs/Image`` or ``sensor_msgs/CompressedImage`` as a uint8 BGR or gray image.

    Raw ``rgb8``/``rgba8``/``bgra8`` become BGR, Bayer patterns are demosaiced to BGR, 16-bit images
    (``mono16``, 16-bit PNG) are scaled to 8 bits by their maximum.

    Returns
    -------
    ndarray, shape (H, W, 3) or (H, W), uint8

    Raises
    ------
    InputError
        For an encoding not listed, a data size that does not match, or bytes that do not decode.
    """
    if msgtype.endswith("CompressedImage"):
        buf = np.frombuffer(bytes(msg.data), np.uint8)
        img = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED) if buf.size else None
        if img is None:
            raise InputError(f"compressed image (format '{msg.format}'): cannot decode it")
        if img.ndim == 3 and img.shape[2] == 4:
            img = cv2.cvtColor(img, cv2.COLOR_BGRA2BGR)
        return _to_u8(img)
    enc = str(msg.encoding).lower()
    if enc not in _RAW_ENCODINGS:
        raise InputError(
            f"image encoding '{msg.encoding}' is not supported (use one of {', '.join(_RAW_ENCODINGS)})"
        )
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    ch = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4}.get(enc, 1)
    wide = enc in ("mono16", "16uc1")
    bpp = ch * (2 if wide else 1)
    data = np.asarray(msg.data, dtype=np.uint8).reshape(-1)
    if step < w * bpp or data.size < h * step:
        raise InputError(f"image {w}x{h} {enc}: {data.size} bytes, step {step} — the data does not fit")
    rows = data[: h * step].reshape(h, step)[:, : w * bpp]
    if wide:
        img = rows.copy().view(">u2" if msg.is_bigendian else "<u2").reshape(h, w).astype(np.uint16)
        return _to_u8(img)
    img = rows.reshape(h, w, ch) if ch > 1 else rows.reshape(h, w)
    if enc == "rgb8":
        return cv2.cvtColor(img, cv2.COLOR_RGB2BGR)
    if enc == "rgba8":
        return cv2.cvtColor(img, cv2.COLOR_RGBA2BGR)
    if enc == "bgra8":
        return cv2.cvtColor(img, cv2.COLOR_BGRA2BGR)
    if enc in _BAYER:
        return cv2.cvtColor(np.ascontiguousarray(img), _BAYER[enc])
    return np.ascontiguousarray(img)


def _check_encoding(msg: Any, msgtype: str, path: Path, topic: str) -> None:
    if msgtype.endswith("/Image") and str(msg.encoding).lower() not in _RAW_ENCODINGS:
        raise InputError(
            f"{path}: topic {topic}: image encoding '{msg.encoding}' is not supported "
            f"(use one of {', '.join(_RAW_ENCODINGS)})"
        )


# ------------------------------------------------------------------------------------------- joints
def _joint_order(names: Sequence[str], want: Sequence[str]) -> list[int] | None:
    idx = {n: i for i, n in enumerate(names)}
    return [idx[n] for n in want] if all(n in idx for n in want) else None


def _joints_at(t: float, tj: NDArray, Q: NDArray, max_skew: float) -> NDArray | str:
    """Joints interpolated at ``t``, or why not (no joint state within ``max_skew``)."""
    k = int(np.searchsorted(tj, t))
    near = min(abs(t - tj[k - 1]) if k > 0 else np.inf, abs(tj[k] - t) if k < len(tj) else np.inf)
    if near > max_skew:
        return f"no joint state within `max_skew` {max_skew:g} s (the nearest is {near:.3f} s away)"
    if 0 < k < len(tj) and tj[k] > tj[k - 1]:
        a = (t - tj[k - 1]) / (tj[k] - tj[k - 1])
        return (1 - a) * Q[k - 1] + a * Q[k]
    return Q[0] if k == 0 else Q[min(k, len(tj) - 1)]


def _motion(
    t: float,
    q: NDArray,
    tj: NDArray,
    Q: NDArray,
    V: NDArray | None,
    names: Sequence[str],
    opt: BagOptions,
) -> str | None:
    """Why the arm is moving around ``t`` (or None): joint travel within ``max_skew`` either side, or
    the recorded velocity of the nearest joint state.
    """
    lo, hi = t - opt.max_skew, t + opt.max_skew
    inside = (tj >= lo) & (tj <= hi)
    ends = [
        x
        for x in (_joints_at(lo, tj, Q, opt.max_skew), _joints_at(hi, tj, Q, opt.max_skew))
        if not isinstance(x, str)
    ]
    near = np.vstack([Q[inside], *ends]) if (inside.any() or ends) else q[None]
    dev = np.max(np.abs(near - q[None]), axis=0)
    j = int(np.argmax(dev))
    if dev[j] > opt.max_motion_rad:
        return (
            f"arm moving: joint {names[j]} moves {math.degrees(dev[j]):.3f} deg within "
            f"`max_skew` {opt.max_skew:g} s either side (> `max_motion_rad` "
            f"{math.degrees(opt.max_motion_rad):g} deg)"
        )
    if V is not None:
        k = int(np.argmin(np.abs(tj - t)))
        if np.all(np.isfinite(V[k])):
            travel = np.abs(V[k]) * opt.max_skew
            j = int(np.argmax(travel))
            if travel[j] > opt.max_motion_rad:
                return (
                    f"arm moving: joint {names[j]} velocity "
                    f"{math.degrees(V[k][j]):.3f} deg/s (> `max_motion_rad` per `max_skew`)"
                )
    return None


def still_periods(
    t: ArrayLike, X: ArrayLike, tol: ArrayLike, min_s: float, moving: ArrayLike | None = None
) -> list[tuple[float, float]]:
    """Periods where a signal stays within a tolerance for at least ``min_s`` seconds.

    Parameters
    ----------
    t : array-like, shape (N,)
        Sorted times (s).
    X : array-like, shape (N, K)
        The signal (joints, or a pose as position and rotation entries).
    tol : float or array-like, shape (K,)
        Largest range (max - min) of each component within a period.
    min_s : float
        Shortest period kept (s).
    moving : array-like of bool, shape (N,), optional
        Samples known to be moving (a recorded velocity): they end a period.

    Returns
    -------
    list of (float, float)
        ``(start, end)`` times of the periods, in order, not overlapping.
    """
    t = np.asarray(t, float)
    X = np.asarray(X, float).reshape(len(t), -1)
    tol = np.broadcast_to(np.asarray(tol, float), X.shape[1:])
    mv = np.zeros(len(t), bool) if moving is None else np.asarray(moving, bool)
    out: list[tuple[float, float]] = []
    i, n = 0, len(t)
    while i < n:
        if mv[i]:
            i += 1
            continue
        lo, hi, j = X[i].copy(), X[i].copy(), i + 1
        while j < n and not mv[j]:
            lo2, hi2 = np.minimum(lo, X[j]), np.maximum(hi, X[j])
            if np.any(hi2 - lo2 > tol):
                break
            lo, hi, j = lo2, hi2, j + 1
        if t[j - 1] - t[i] >= min_s:
            out.append((float(t[i]), float(t[j - 1])))
        i = j
    return out


# ------------------------------------------------------------------------------------------ pairing
def _pair_stamps(
    tl: NDArray, tr: NDArray, max_skew: float
) -> tuple[list[tuple[int, int]], list[int], list[int]]:
    """Left/right indices paired by nearest stamp (each image used once), and the unpaired ones."""
    cand = []
    for i, t in enumerate(tl):
        k = int(np.searchsorted(tr, t))
        for j in (k - 1, k):
            if 0 <= j < len(tr) and abs(tr[j] - t) <= max_skew:
                cand.append((abs(tr[j] - t), i, j))
    used_l, used_r, pairs = set(), set(), []
    for _, i, j in sorted(cand):
        if i not in used_l and j not in used_r:
            used_l.add(i)
            used_r.add(j)
            pairs.append((i, j))
    pairs.sort()
    return (
        pairs,
        [i for i in range(len(tl)) if i not in used_l],
        [j for j in range(len(tr)) if j not in used_r],
    )


def _scan(path: Path, joint_names: Sequence[str], opt: BagOptions) -> dict[str, Any]:
    """First pass: image stamps (header, s; bag, ns) of both topics, joint states (robot order) and
    their velocities (none read when ``joint_names`` is empty).
    """
    with _open(path) as r:
        topics = _topics(r)
        lt = _require(path, topics, opt.left_topic, "left_topic", _IMAGE_TYPES)
        rt = _require(path, topics, opt.right_topic, "right_topic", _IMAGE_TYPES)
        if joint_names:
            _require(path, topics, opt.joints_topic, "joints_topic", (_JOINT_TYPE,))
        if opt.left_topic == opt.right_topic:
            raise InputError(f"`left_topic` and `right_topic` are the same topic {opt.left_topic}")
        read = (opt.left_topic, opt.right_topic, *((opt.joints_topic,) if joint_names else ()))
        conns = [c for c in r.connections if c.topic in read]
        stamps: dict[str, list[float]] = {opt.left_topic: [], opt.right_topic: []}
        bag_ns: dict[str, list[int]] = {opt.left_topic: [], opt.right_topic: []}
        tj, Q, V = [], [], []
        seen_names: list[str] | None = None
        skipped = 0
        for conn, t_ns, raw in r.messages(connections=conns):
            msg = r.deserialize(raw, conn.msgtype)
            if conn.topic == opt.joints_topic:
                names = [str(n) for n in msg.name]
                seen_names = seen_names or names
                order = _joint_order(names, joint_names)
                pos = np.asarray(msg.position, float)
                if order is None or pos.size != len(names):
                    skipped += 1
                    continue
                tj.append(_stamp(msg, t_ns))
                Q.append(pos[order])
                vel = np.asarray(msg.velocity, float)
                V.append(vel[order] if vel.size == len(names) else np.full(len(order), np.nan))
            else:
                _check_encoding(msg, lt if conn.topic == opt.left_topic else rt, path, conn.topic)
                stamps[conn.topic].append(_stamp(msg, t_ns))
                bag_ns[conn.topic].append(int(t_ns))
    if joint_names and not tj:
        names = seen_names or []
        missing = [n for n in joint_names if n not in names]
        raise InputError(
            f"{path}: topic {opt.joints_topic}: no message has all the robot's joints — missing "
            f"{', '.join(missing) or 'positions'} (its messages name: {', '.join(names) or 'no joints'})"
        )
    order = np.argsort(tj, kind="stable")
    nq = len(joint_names)
    Vs = np.asarray(V, float).reshape(len(tj), nq)[order]
    return {
        "tl": np.asarray(stamps[opt.left_topic]),
        "tr": np.asarray(stamps[opt.right_topic]),
        "nl": bag_ns[opt.left_topic],
        "nr": bag_ns[opt.right_topic],
        "tj": np.asarray(tj, float)[order],
        "Q": np.asarray(Q, float).reshape(len(tj), nq)[order],
        "V": None if np.all(np.isnan(Vs)) else Vs,
        "skipped": skipped,
    }


def plan_bag_samples(
    path: str | Path,
    joint_names: Sequence[str] | None,
    options: BagOptions | None = None,
    limits: tuple[ArrayLike, ArrayLike] | None = None,
    *,
    tf: tuple[str, str] | str | None = None,
) -> BagPlan:
    """Choose the image pairs of a bag to record, with their joints and/or tool pose (first pass: no
    image decoded).

    Parameters
    ----------
    path : path
        ROS 1 ``.bag``, ROS 2 bag folder, ``.db3`` or ``.mcap`` file.
    joint_names : sequence of str, or None
        The robot's joints, in its order (the JointState names are mapped to these); None (or empty)
        with ``tf``: no joints are read.
    options : BagOptions, optional
    limits : tuple of array-like, shape (nq,) each, optional
        ``(lower, upper)`` joint limits (rad): a pair whose joints lie outside is refused.
    tf : (str, str) or str, optional
        ``(base, tool)`` frames (or ``"base:tool"``): each pair also gets ``T_base_tool`` from the
        bag's ``/tf`` and ``/tf_static`` at its time, refused when the lookup would extrapolate by
        more than ``max_skew`` or the pose moves (``max_motion_m``, ``max_motion_rad``) within
        ``+-max_skew``; without joints, the still periods of ``still_s`` are those of this pose.

    Returns
    -------
    BagPlan

    Raises
    ------
    InputError
        For an unreadable file, a topic not in the bag (the message lists the bag's topics), a topic
        of the wrong type, an unsupported image encoding, joint states without the robot's joints,
        tf frames not in the bag's tree (the message lists its frames) or a tool pose that never moves.
    """
    opt = options or BagOptions()
    opt.check()
    path = Path(path)
    joint_names = list(joint_names or [])
    if not joint_names and tf is None:
        raise InputError("plan_bag_samples: give the robot's `joint_names`, or `tf` frames, or both")
    track = None
    if tf is not None:
        base, tool = frame_pair(tf, "tf")
        buf = read_tf(path)
        track = (buf, base, tool, _tool_stamps(path, buf, base, tool))
    sc = _scan(path, joint_names, opt)
    tl, tr, tj, Q, V = sc["tl"], sc["tr"], sc["tj"], sc["Q"], sc["V"]
    ol, orr = np.argsort(tl, kind="stable"), np.argsort(tr, kind="stable")
    pairs_s, lone_l, lone_r = _pair_stamps(tl[ol], tr[orr], opt.max_skew)
    within = f"within `max_skew` {opt.max_skew:g} s"
    dropped = [
        f"dropped frame: left image at t = {tl[ol][i]:.3f} s has no right image {within}" for i in lone_l
    ]
    dropped += [
        f"dropped frame: right image at t = {tr[orr][j]:.3f} s has no left image {within}" for j in lone_r
    ]
    cands = [(0.5 * (tl[ol][i] + tr[orr][j]), int(ol[i]), int(orr[j])) for i, j in pairs_s]
    periods: list[tuple[float, float]] = []
    if opt.still_s is not None:
        if joint_names:
            moving = None
            if V is not None:
                moving = (
                    np.where(np.isfinite(V), np.abs(V), 0.0).max(axis=1) * opt.max_skew > opt.max_motion_rad
                )
            periods = still_periods(tj, Q, opt.max_motion_rad, opt.still_s, moving)
        else:  # poses only: the still periods of the tool pose
            assert track is not None
            periods = _tool_still_periods(*track, opt, opt.still_s)
        chosen = []
        for a, b in periods:
            inside = [c for c in cands if a + opt.max_skew <= c[0] <= b - opt.max_skew]
            if not inside:
                dropped.append(f"still period {a:.3f} .. {b:.3f} s: no image pair inside it")
                continue
            chosen.append(min(inside, key=lambda c: abs(c[0] - 0.5 * (a + b))))
        cands = chosen
    refused, pairs = [], []
    lower, upper = (
        (None, None) if limits is None else (np.asarray(limits[0], float), np.asarray(limits[1], float))
    )
    for t, i, j in cands:
        q: NDArray | str = np.zeros(0)
        why = None
        if joint_names:
            q = _joints_at(t, tj, Q, opt.max_skew)
            why = q if isinstance(q, str) else _motion(t, q, tj, Q, V, joint_names, opt)
        T_bt = None
        if why is None and track is not None:
            T_bt = track[0].try_lookup(track[1], track[2], t, opt.max_skew)
            why = T_bt if isinstance(T_bt, str) else _tool_motion(*track, t, T_bt, opt)
        if why is None and lower is not None and joint_names:
            bad = np.flatnonzero((q < lower - 1e-6) | (q > upper + 1e-6))
            if bad.size:
                k = int(bad[0])
                why = (
                    f"joint {joint_names[k]} = {q[k]:.4f} rad is outside the robot's limits "
                    f"[{lower[k]:.4f}, {upper[k]:.4f}]"
                )
        if why is not None:
            refused.append((float(t), f"t = {t:.3f} s: {why}"))
            continue
        pairs.append(
            BagPair(
                float(tl[i]),
                float(tr[j]),
                float(t),
                np.asarray(q, float),
                sc["nl"][i],
                sc["nr"][j],
                None if T_bt is None else np.asarray(T_bt, float),
            )
        )
    counts = {
        "left": len(tl),
        "right": len(tr),
        "joints": len(tj),
        "joints_skipped": sc["skipped"],
        "tf": 0 if track is None else len(track[3]),
    }
    frames = None if track is None else (track[1], track[2])
    return BagPlan(tuple(pairs), tuple(refused), tuple(dropped), counts, tuple(periods), frames)


def bag_image_pairs(
    path: str | Path, pairs: Sequence[BagPair], options: BagOptions | None = None
) -> Iterator[tuple[BagPair, NDArray[np.uint8], NDArray[np.uint8]]]:
    """Second pass: decode the images of the planned pairs; yields ``(pair, left, right)`` in order.

    Only the chosen images are decoded and at most a few are held at a time (messages come in time
    order, as the pairs do).
    """
    opt = options or BagOptions()
    path = Path(path)
    want: tuple[dict[int, list[tuple[int, float]]], ...] = ({}, {})
    for k, p in enumerate(pairs):
        want[0].setdefault(p.left_ns, []).append((k, p.t_left))
        want[1].setdefault(p.right_ns, []).append((k, p.t_right))
    got: dict[int, list[Any]] = {}
    nxt = 0
    with _open(path) as r:
        conns = [c for c in r.connections if c.topic in (opt.left_topic, opt.right_topic)]
        for conn, t_ns, raw in r.messages(connections=conns):
            side = 0 if conn.topic == opt.left_topic else 1
            if t_ns not in want[side]:  # not deserialized: most images of a long bag are skipped here
                continue
            msg = r.deserialize(raw, conn.msgtype)
            stamp = _stamp(msg, t_ns)
            ks = [k for k, t in want[side][t_ns] if t == stamp]
            if not ks:
                continue
            img = decode_image(msg, conn.msgtype)
            for k in ks:
                got.setdefault(k, [None, None])[side] = img
            while nxt in got and all(x is not None for x in got[nxt]):
                a, b = got.pop(nxt)
                yield pairs[nxt], a, b
                nxt += 1
    if nxt < len(pairs):
        raise InputError(
            f"{path}: the images of {len(pairs) - nxt} planned pair(s) were not found on a second read"
        )


# ---------------------------------------------------------------------------------------------- tf
def _tf_T(tr: Any) -> NDArray[np.float64]:
    t, q = tr.translation, tr.rotation
    return make_T(quat_xyzw_to_R([q.x, q.y, q.z, q.w]), [t.x, t.y, t.z])


def read_tf(path: str | Path, topics: Sequence[str] = ("/tf", "/tf_static")) -> TfBuffer:
    """The tf tree of a bag: every ``tf2_msgs/TFMessage`` on ``topics`` (a topic ending in ``_static``
    gives static edges).

    Raises
    ------
    InputError
        When the bag has none of the topics (the message lists its topics).
    """
    path = Path(path)
    buf = TfBuffer()
    with _open(path) as r:
        have = _topics(r)
        use = [t for t in topics if t in have and have[t][0] == _TF_TYPE]
        if not use:
            raise InputError(f"{path}: no tf topic ({', '.join(topics)}); the bag has: {_listing(have)}")
        conns = [c for c in r.connections if c.topic in use]
        for conn, t_ns, raw in r.messages(connections=conns):
            msg = r.deserialize(raw, conn.msgtype)
            static = conn.topic.endswith("_static")
            for ts in msg.transforms:
                buf.add(ts.header.frame_id, ts.child_frame_id, _stamp(ts, t_ns), _tf_T(ts.transform), static)
    return buf


@dataclass(frozen=True)
class PosePairs:
    """Hand-eye pose pairs from tf: ``times`` (S,) s, ``T_base_tool`` and ``T_cam_marker`` (S, 4, 4);
    ``skipped``: still periods that gave no pair, and why; ``still_periods`` found.
    """

    times: NDArray[np.float64]
    T_base_tool: NDArray[np.float64]
    T_cam_marker: NDArray[np.float64]
    skipped: tuple[str, ...]
    still_periods: tuple[tuple[float, float], ...]

    def to_dict(self) -> dict[str, Any]:
        """Plain data (matrices as nested lists)."""
        return {
            "times": self.times.tolist(),
            "T_base_tool": self.T_base_tool.tolist(),
            "T_cam_marker": self.T_cam_marker.tolist(),
            "skipped": list(self.skipped),
            "still_periods": [list(p) for p in self.still_periods],
        }


def _tool_stamps(path: Path, buf: TfBuffer, base: str, tool: str) -> NDArray[np.float64]:
    """Stamps of the time-stamped edges between ``base`` and ``tool`` (at least two: the tool moves);
    unknown or unconnected frames are one InputError line naming the bag and its tree's frames.
    """
    try:
        ts = buf.stamps(base, tool)
    except InputError as e:
        raise InputError(f"{path}: {e}") from None
    if ts.size < 2:
        raise InputError(
            f"{path}: tf {base} -> {tool} has no time-stamped edge: the tool never moves in the bag"
        )
    return ts


def _tool_still_periods(
    buf: TfBuffer, base: str, tool: str, ts: NDArray, opt: BagOptions, still_s: float
) -> list[tuple[float, float]]:
    """Still periods of ``T_base_tool`` sampled at ``ts`` (within ``max_motion_m`` in position and
    ``max_motion_rad`` in each rotation-matrix entry for at least ``still_s`` s).
    """
    X = []
    for t in ts:
        T = buf.lookup(base, tool, float(t), math.inf)
        X.append(np.concatenate([T[:3, 3], T[:3, :3].reshape(-1)]))
    tol = np.r_[np.full(3, opt.max_motion_m), np.full(9, opt.max_motion_rad)]
    return still_periods(ts, np.asarray(X), tol, still_s)


def _tool_motion(
    buf: TfBuffer, base: str, tool: str, ts: NDArray, t: float, T: NDArray, opt: BagOptions
) -> str | None:
    """Why the tool moves around ``t`` (or None): ``T_base_tool`` at the edges' stamps within
    ``+-max_skew`` of ``t`` and at the window's ends, against ``T`` (its pose at ``t``).
    """
    lo, hi = t - opt.max_skew, t + opt.max_skew
    dm = dr = 0.0
    for tt in (lo, *ts[(ts >= lo) & (ts <= hi)], hi):
        Tn = buf.try_lookup(base, tool, float(tt), opt.max_skew)
        if isinstance(Tn, str):  # the window's end past the recording: what is inside still counts
            continue
        dm = max(dm, float(np.linalg.norm(Tn[:3, 3] - T[:3, 3])))
        dr = max(dr, rotation_error_deg(Tn, T))
    if dm > opt.max_motion_m or math.radians(dr) > opt.max_motion_rad:
        return (
            f"tool moving: tf {base} -> {tool} moves {dm * 1000:.3f} mm and {dr:.3f} deg within "
            f"`max_skew` {opt.max_skew:g} s either side (> `max_motion_m` {opt.max_motion_m * 1000:g} mm "
            f"or `max_motion_rad` {math.degrees(opt.max_motion_rad):g} deg)"
        )
    return None


def pose_pairs_from_bag(
    path: str | Path,
    tool: tuple[str, str] | str,
    marker: tuple[str, str] | str,
    options: BagOptions | None = None,
) -> PosePairs:
    """``T_base_tool`` and ``T_cam_marker`` from a bag's tf, one pair per still period of the tool.

    Parameters
    ----------
    path : path
    tool : (str, str) or str
        ``(base, tool)`` frames (or ``"base:tool"``): the robot's tool pose.
    marker : (str, str) or str
        ``(camera, marker)`` frames: the marker pose a detector published.
    options : BagOptions, optional
        ``still_s`` (default 1 s), ``max_motion_rad`` and ``max_motion_m`` define the still periods
        of ``T_base_tool`` (sampled at the stamps of its time-stamped edges); in each, the marker
        stamp nearest the middle (at least ``max_skew`` inside) gives the pair, both poses looked up
        at that time.

    Returns
    -------
    PosePairs

    Raises
    ------
    InputError
        For unknown or unconnected frames (the message lists the tree's frames), a tool pose that
        never changes, or no still period at all.
    """
    opt = options or BagOptions()
    opt.check()
    still_s = 1.0 if opt.still_s is None else opt.still_s
    base, tl = frame_pair(tool, "tf")
    cam, mk = frame_pair(marker, "marker_tf")
    path = Path(path)
    buf = read_tf(path)
    ts = _tool_stamps(path, buf, base, tl)
    try:
        tm = buf.stamps(cam, mk)
    except InputError as e:
        raise InputError(f"{path}: {e}") from None
    if tm.size == 0:
        raise InputError(f"{path}: tf {cam} -> {mk} has no time-stamped edge (no marker detections)")
    periods = _tool_still_periods(buf, base, tl, ts, opt, still_s)
    if not periods:
        raise InputError(
            f"{path}: the tool ({base} -> {tl}) never stands still for `still_s` {still_s:g} s "
            f"(within `max_motion_m` {opt.max_motion_m * 1000:g} mm)"
        )
    times, A, B, skipped = [], [], [], []
    for a, b in periods:
        inside = tm[(tm >= a + opt.max_skew) & (tm <= b - opt.max_skew)]
        if inside.size == 0:
            skipped.append(f"still period {a:.3f} .. {b:.3f} s: no marker pose ({cam} -> {mk}) inside it")
            continue
        t = float(inside[np.argmin(np.abs(inside - 0.5 * (a + b)))])
        Ta, Tb = buf.try_lookup(base, tl, t, opt.max_skew), buf.try_lookup(cam, mk, t, opt.max_skew)
        if isinstance(Ta, str) or isinstance(Tb, str):
            skipped.append(f"still period {a:.3f} .. {b:.3f} s: {Ta if isinstance(Ta, str) else Tb}")
            continue
        times.append(t)
        A.append(Ta)
        B.append(Tb)
    if not times:
        raise InputError(f"{path}: no still period gave a pose pair ({'; '.join(skipped)})")
    return PosePairs(np.asarray(times), np.stack(A), np.stack(B), tuple(skipped), tuple(periods))


_CSV_HEAD = ["index", "t"] + [
    f"{p}_{k}" for p in ("tool", "marker") for k in ("x", "y", "z", "qx", "qy", "qz", "qw")
]


def write_pose_pairs_csv(path: str | Path, pairs: PosePairs) -> Path:
    """Write pose pairs as the CSV ``calibrate handeye --pose-pairs`` reads (atomically).

    Columns: ``index, t`` (s), then ``tool_x..tool_qw`` (``T_base_tool``: metres, quaternion x y z w)
    and ``marker_x..marker_qw`` (``T_cam_marker``) — see :mod:`pickplace.calibration.pose_import`.
    """
    from pickplace.io import atomic_write_text

    lines = [",".join(_CSV_HEAD)]
    for k, (t, A, B) in enumerate(zip(pairs.times, pairs.T_base_tool, pairs.T_cam_marker, strict=True)):
        vals = [*A[:3, 3], *R_to_quat_xyzw(A[:3, :3]), *B[:3, 3], *R_to_quat_xyzw(B[:3, :3])]
        lines.append(",".join([str(k), f"{t:.6f}", *(repr(float(v)) for v in vals)]))
    path = Path(path)
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path
