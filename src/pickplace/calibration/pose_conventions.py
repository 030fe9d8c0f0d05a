"""Tool poses the way robot controllers print them: named conventions, parsed and formatted both ways.

A convention is ``<unit>_<rotation>``: the position ``x, y, z`` in metres (``m``) or millimetres
(``mm``), then the rotation:

============  =========================  ===================================================================
rotation      numbers after x, y, z      meaning
============  =========================  ===================================================================
quat_xyzw     qx, qy, qz, qw             unit quaternion, scalar last (ROS, scipy)
quat_wxyz     qw, qx, qy, qz             unit quaternion, scalar first (ABB's q1..q4, Eigen's constructor)
rotvec        rx, ry, rz                 rotation vector = axis * angle, radians (UR's pose ``p[...]``)
abc_deg       a, b, c                    KUKA A, B, C: intrinsic Z-Y'-X'', degrees: R = Rz(A) Ry(B) Rx(C)
rpy           roll, pitch, yaw           extrinsic X-Y-Z (URDF), radians: R = Rz(yaw) Ry(pitch) Rx(roll)
rpy_deg       roll, pitch, yaw           the same in degrees
matrix        m00 ... m33                the 4x4 T_base_tool row by row (16 numbers; x, y, z are m03, m13,
                                         m23, in the unit)
============  =========================  ===================================================================

Names: ``m_quat_xyzw`` (the canonical one, :data:`CANONICAL`, what other code writes), ``mm_quat_wxyz``,
``m_rotvec``, ``mm_abc_deg``, ``m_rpy``, ``mm_rpy_deg``, ``m_matrix`` ... (every unit with every
rotation, see :data:`CONVENTIONS`) and the controller aliases of :data:`ALIASES`: ``ur`` =
``m_rotvec``, ``kuka`` = ``mm_abc_deg``, ``abb`` = ``mm_quat_wxyz``, ``ros`` = ``m_quat_xyzw``.
Note that KUKA's A, B, C and roll-pitch-yaw are the same rotation with the three angles in opposite
order (A = yaw, B = pitch, C = roll).

:func:`parse_pose` turns numbers into a 4x4 ``T_base_tool`` in metres (through
:func:`pickplace.geometry.as_transform`); :func:`format_pose` is its inverse (quaternions with
``w >= 0``, Euler angles in their principal ranges). :func:`check_pose_values` holds the cheap checks of
a whole session's numbers (quaternion norms, angles beyond 2 pi in a radian convention, positions that
look like the other unit); :func:`motion_consistency` and :func:`best_convention` the check against the
camera-observed board motions that finds a wrongly stated convention.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial.transform import Rotation

from pickplace.errors import InputError
from pickplace.geometry import as_transform, make_T

__all__ = [
    "PoseConvention",
    "CONVENTIONS",
    "CANONICAL",
    "ALIASES",
    "get_convention",
    "parse_pose",
    "parse_poses",
    "format_pose",
    "check_pose_values",
    "reinterpret_candidates",
    "motion_invariants",
    "motion_consistency",
    "ConventionFit",
    "best_convention",
    "check_convention_fit",
]

#: Largest distance of a unit quaternion's norm from 1 still accepted (and normalised).
QUAT_NORM_TOL = 1e-2

_ROTATIONS: dict[str, tuple[tuple[str, ...], str]] = {
    "quat_xyzw": (("qx", "qy", "qz", "qw"), "unit quaternion qx, qy, qz, qw (scalar last)"),
    "quat_wxyz": (("qw", "qx", "qy", "qz"), "unit quaternion qw, qx, qy, qz (scalar first; ABB q1..q4)"),
    "rotvec": (("rx", "ry", "rz"), "rotation vector rx, ry, rz = axis * angle, radians (UR)"),
    "abc_deg": (("a", "b", "c"), "KUKA A, B, C: intrinsic Z-Y'-X'', degrees, R = Rz(A) Ry(B) Rx(C)"),
    "rpy": (("roll", "pitch", "yaw"), "roll, pitch, yaw: extrinsic X-Y-Z, radians, R = Rz(y) Ry(p) Rx(r)"),
    "rpy_deg": (
        ("roll", "pitch", "yaw"),
        "roll, pitch, yaw: extrinsic X-Y-Z, degrees, R = Rz(y) Ry(p) Rx(r)",
    ),
    "matrix": (tuple(f"m{i}{j}" for i in range(4) for j in range(4)), "4x4 matrix, row-major (16 numbers)"),
}
_SCALE = {"m": 1.0, "mm": 1e-3}


@dataclass(frozen=True)
class PoseConvention:
    """A pose convention (see the module docstring).

    Attributes
    ----------
    name : str
        ``<unit>_<rotation>``, e.g. ``m_quat_xyzw``.
    unit : str
        ``m`` or ``mm`` (the position).
    rotation : str
        ``quat_xyzw``, ``quat_wxyz``, ``rotvec``, ``abc_deg``, ``rpy``, ``rpy_deg`` or ``matrix``.
    columns : tuple of str
        The ``samples.csv`` column names, in order (``x, y, z`` then the rotation's; ``m00 .. m33`` for
        a matrix).
    description : str
    """

    name: str
    unit: str
    rotation: str
    columns: tuple[str, ...]
    description: str

    @property
    def width(self) -> int:
        """How many numbers one pose has (6, 7 or 16)."""
        return len(self.columns)

    @property
    def scale(self) -> float:
        """Metres per unit of the position (1 or 0.001)."""
        return _SCALE[self.unit]


def _make(unit: str, rot: str) -> PoseConvention:
    cols, desc = _ROTATIONS[rot]
    columns = cols if rot == "matrix" else ("x", "y", "z", *cols)
    return PoseConvention(f"{unit}_{rot}", unit, rot, columns, f"position in {unit}, {desc}")


#: Every convention by name.
CONVENTIONS: dict[str, PoseConvention] = {
    c.name: c for c in (_make(u, r) for r in _ROTATIONS for u in ("m", "mm"))
}
#: The convention other code writes (x, y, z in metres; qx, qy, qz, qw).
CANONICAL = "m_quat_xyzw"
#: Controller names for their conventions.
ALIASES: dict[str, str] = {
    "ur": "m_rotvec",
    "kuka": "mm_abc_deg",
    "abb": "mm_quat_wxyz",
    "ros": "m_quat_xyzw",
}


def get_convention(name: str | PoseConvention) -> PoseConvention:
    """The convention of a name or alias (case-insensitive).

    Raises
    ------
    InputError
        For an unknown name, listing the known ones.
    """
    if isinstance(name, PoseConvention):
        return name
    key = str(name).strip().lower()
    key = ALIASES.get(key, key)
    if key not in CONVENTIONS:
        raise InputError(
            f"pose convention '{name}': unknown — use one of {', '.join(CONVENTIONS)} "
            f"(or {', '.join(f'{a} = {b}' for a, b in ALIASES.items())})"
        )
    return CONVENTIONS[key]


def _rotation(conv: PoseConvention, r: NDArray[np.float64], what: str) -> NDArray[np.float64]:
    rot = conv.rotation
    if rot in ("quat_xyzw", "quat_wxyz"):
        q = r if rot == "quat_xyzw" else r[[1, 2, 3, 0]]
        n = float(np.linalg.norm(q))
        if abs(n - 1.0) > QUAT_NORM_TOL:
            raise InputError(
                f"{what}: quaternion norm {n:.4g} is not 1 — not a unit quaternion: are these other "
                f"numbers (Euler angles, a rotation vector)? check the pose convention ({conv.name})"
            )
        return Rotation.from_quat(q / n).as_matrix()
    if rot == "rotvec":
        return Rotation.from_rotvec(r).as_matrix()
    if rot == "abc_deg":
        return Rotation.from_euler("ZYX", r, degrees=True).as_matrix()
    if rot == "rpy":
        return Rotation.from_euler("xyz", r).as_matrix()
    if rot == "rpy_deg":
        return Rotation.from_euler("xyz", r, degrees=True).as_matrix()
    raise AssertionError(rot)


def parse_pose(
    values: ArrayLike, convention: str | PoseConvention, what: str = "pose"
) -> NDArray[np.float64]:
    """The 4x4 transform (metres) of one pose written in ``convention``.

    Parameters
    ----------
    values : array-like, shape (width,)
        The numbers (6, 7 or 16, see :attr:`PoseConvention.width`).
    convention : str or PoseConvention
    what : str
        Names the pose in messages (e.g. ``samples.csv (line 4)``).

    Returns
    -------
    ndarray, shape (4, 4)
        ``T_base_tool`` with the position in metres, validated by :func:`pickplace.geometry.as_transform`.

    Raises
    ------
    InputError
        Wrong count of numbers, non-finite values, a quaternion whose norm is not 1 (to 1 %), a
        matrix that is not rigid.
    """
    conv = get_convention(convention)
    try:
        v = np.asarray(values, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InputError(f"{what}: expected {conv.width} numbers ({','.join(conv.columns)})") from None
    if v.size != conv.width:
        raise InputError(
            f"{what}: {v.size} numbers, the pose convention {conv.name} has {conv.width} "
            f"({','.join(conv.columns)})"
        )
    if not np.isfinite(v).all():
        raise InputError(f"{what}: values must be finite")
    if conv.rotation == "matrix":
        T = v.reshape(4, 4).copy()
        T[:3, 3] *= conv.scale
    else:
        T = make_T(_rotation(conv, v[3:], what), v[:3] * conv.scale)
    try:
        return as_transform(T, what)
    except ValueError as e:
        raise InputError(f"{e} (pose convention {conv.name})") from None


def parse_poses(
    values: ArrayLike, convention: str | PoseConvention, what: str = "poses"
) -> NDArray[np.float64]:
    """:func:`parse_pose` of every row of ``values`` (S, width) -> (S, 4, 4)."""
    conv = get_convention(convention)
    V = np.asarray(values, dtype=float).reshape(-1, conv.width)
    if not len(V):
        return np.zeros((0, 4, 4))
    return np.stack([parse_pose(v, conv, f"{what} (pose {k})") for k, v in enumerate(V)])


def format_pose(T: ArrayLike, convention: str | PoseConvention) -> NDArray[np.float64]:
    """The numbers of ``T`` (4, 4; metres) in ``convention``: the inverse of :func:`parse_pose`.

    Quaternions come with ``w >= 0``; Euler angles in their principal ranges (first and last in
    (-180, 180] deg, the middle one in [-90, 90] deg); a rotation vector with angle <= pi.

    Returns
    -------
    ndarray, shape (width,)
    """
    conv = get_convention(convention)
    T = as_transform(T, "T_base_tool")
    p = T[:3, 3] / conv.scale
    if conv.rotation == "matrix":
        out = T.copy()
        out[:3, 3] = p
        return out.reshape(16)
    rot = Rotation.from_matrix(T[:3, :3])
    if conv.rotation in ("quat_xyzw", "quat_wxyz"):
        q = rot.as_quat()
        q = q if q[3] >= 0 else -q
        r = q if conv.rotation == "quat_xyzw" else q[[3, 0, 1, 2]]
    elif conv.rotation == "rotvec":
        r = rot.as_rotvec()
    elif conv.rotation == "abc_deg":
        r = rot.as_euler("ZYX", degrees=True)
    elif conv.rotation == "rpy":
        r = rot.as_euler("xyz")
    else:
        r = rot.as_euler("xyz", degrees=True)
    return np.concatenate([p, r])


# ------------------------------------------------------------------------------------ checks
def _other_unit(conv: PoseConvention) -> PoseConvention:
    return CONVENTIONS[f"{'m' if conv.unit == 'mm' else 'mm'}_{conv.rotation}"]


def check_pose_values(values: ArrayLike, convention: str | PoseConvention, where: str = "poses") -> None:
    """The cheap checks of a session's pose numbers, without images.

    Parameters
    ----------
    values : array-like, shape (S, width)
        The numbers as written, one row per sample.
    convention : str or PoseConvention
        The stated convention.
    where : str
        Names the file in messages.

    Raises
    ------
    InputError
        Naming the convention that fits: angles beyond 2 pi in a radian convention (degrees), a
        rotation vector longer than 2 pi, every position within 2 mm of the base in an ``mm``
        convention (metres), every position farther than 20 m in an ``m`` convention (millimetres).
        Quaternion norms far from 1 are refused by :func:`parse_pose`.
    """
    conv = get_convention(convention)
    V = np.asarray(values, dtype=float).reshape(-1, conv.width)
    if not len(V):
        return
    P = V[:, [3, 7, 11]] if conv.rotation == "matrix" else V[:, :3]
    dist = np.linalg.norm(P, axis=1)
    if conv.rotation in ("rpy", "rotvec"):
        big = np.abs(V[:, 3:6]).max() if conv.rotation == "rpy" else np.linalg.norm(V[:, 3:6], axis=1).max()
        if big > 2 * np.pi + 1e-6:
            fits = f"{conv.unit}_rpy_deg" if conv.rotation == "rpy" else "a convention in degrees"
            raise InputError(
                f"{where}: rotation values up to {big:.4g} in pose convention {conv.name} (radians) — "
                f"degrees? {fits} fits these numbers"
            )
    if conv.unit == "mm" and dist.max() < 2.0:
        raise InputError(
            f"{where}: every tool position is within {dist.max():.3g} mm of the base in pose convention "
            f"{conv.name} — metres? {_other_unit(conv).name} fits these numbers"
        )
    if conv.unit == "m" and dist.min() > 20.0:
        raise InputError(
            f"{where}: every tool position is {dist.min():.4g} m or more from the base in pose "
            f"convention {conv.name} — millimetres? {_other_unit(conv).name} fits these numbers"
        )


def reinterpret_candidates(convention: str | PoseConvention) -> list[PoseConvention]:
    """The conventions the same numbers could have been meant in: every one of the same width (the
    stated one first).
    """
    conv = get_convention(convention)
    return [conv, *(c for c in CONVENTIONS.values() if c.width == conv.width and c.name != conv.name)]


def motion_invariants(
    T: ArrayLike, pairs: ArrayLike, setup: str = "eye_to_hand", side: str = "robot"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rotation angle and screw pitch of the relative motions between sample pairs.

    Both are invariant to the unknown hand-eye transform (the robot's relative motion ``A`` and the
    board's ``B`` are conjugate, ``A = X B X^-1``): the angle of the rotation and the translation
    along its axis. They are also the same for a motion and its inverse, so the two setups' ``B``
    give the same numbers (the ``setup`` only says which one is the conjugate).

    Parameters
    ----------
    T : array-like, shape (S, 4, 4)
        ``T_base_tool`` (``side="robot"``) or ``T_cam_board`` (``side="camera"``) per sample.
    pairs : array-like, shape (P, 2)
        Sample index pairs ``(i, j)``.
    setup : str
        ``eye_to_hand`` (camera fixed, board on the tool: ``B = T_cam_board_i^-1 T_cam_board_j``) or
        ``eye_in_hand`` (camera on the tool, board fixed: ``B = T_cam_board_i T_cam_board_j^-1``).
    side : str
        ``robot`` (``A = T_base_tool_i^-1 T_base_tool_j``) or ``camera``.

    Returns
    -------
    angle_rad : ndarray, shape (P,)
    pitch_m : ndarray, shape (P,)
        Translation along the rotation axis (m); 0 where the angle is below 1e-9.
    """
    T = np.asarray(T, dtype=float)
    ij = np.asarray(pairs, dtype=int).reshape(-1, 2)
    Ti, Tj = T[ij[:, 0]], T[ij[:, 1]]
    if side == "robot" or setup == "eye_to_hand":
        Ri = np.swapaxes(Ti[:, :3, :3], 1, 2)
        R = Ri @ Tj[:, :3, :3]
        t = np.einsum("pij,pj->pi", Ri, Tj[:, :3, 3] - Ti[:, :3, 3])
    elif setup == "eye_in_hand":
        Rj = np.swapaxes(Tj[:, :3, :3], 1, 2)
        R = Ti[:, :3, :3] @ Rj
        t = Ti[:, :3, 3] - np.einsum("pij,pj->pi", R, Tj[:, :3, 3])
    else:
        raise InputError(f"`setup` {setup}: use eye_to_hand or eye_in_hand")
    rv = Rotation.from_matrix(R).as_rotvec()
    ang = np.linalg.norm(rv, axis=1)
    axis = rv / np.maximum(ang, 1e-12)[:, None]
    pitch = np.where(ang > 1e-9, np.einsum("pi,pi->p", axis, t), 0.0)
    return ang, pitch


def motion_consistency(
    T_base_tool: ArrayLike,
    T_cam_board: ArrayLike,
    setup: str = "eye_to_hand",
    min_angle_deg: float = 5.0,
) -> tuple[float, float]:
    """How well robot motions match the camera-observed board motions (the AX = XB invariants).

    Parameters
    ----------
    T_base_tool, T_cam_board : array-like, shape (S, 4, 4)
        Per sample (metres).
    setup : str
        See :func:`motion_invariants`.
    min_angle_deg : float
        Pairs whose board rotation is smaller are left out of the pitch comparison (their axis, so
        their pitch, is ill-defined).

    Returns
    -------
    rot_deg : float
        Median over all sample pairs of ``|angle(A) - angle(B)|`` (deg).
    pitch_mm : float
        Median over the pairs turning at least ``min_angle_deg`` of ``|pitch(A) - pitch(B)|`` (mm);
        NaN without such a pair.
    """
    S = len(np.asarray(T_base_tool))
    pairs = np.array([(i, j) for i in range(S) for j in range(i + 1, S)], dtype=int).reshape(-1, 2)
    if not len(pairs):
        return float("nan"), float("nan")
    a_r, p_r = motion_invariants(T_base_tool, pairs, setup, "robot")
    a_c, p_c = motion_invariants(T_cam_board, pairs, setup, "camera")
    rot = float(np.degrees(np.median(np.abs(a_r - a_c))))
    m = a_c > np.radians(min_angle_deg)
    pitch = float(1000 * np.median(np.abs(p_r[m] - p_c[m]))) if m.any() else float("nan")
    return rot, pitch


@dataclass(frozen=True)
class ConventionFit:
    """The consistency of one candidate convention: ``cost = rot_deg + pitch_mm / 10`` (1 deg of
    rotation mismatch weighs as 10 mm of screw pitch).
    """

    name: str
    rot_deg: float
    pitch_mm: float

    @property
    def cost(self) -> float:
        """``rot_deg + pitch_mm / 10`` (``pitch_mm`` NaN counts 0)."""
        return self.rot_deg + (0.0 if np.isnan(self.pitch_mm) else self.pitch_mm / 10.0)


def best_convention(
    values: ArrayLike,
    convention: str | PoseConvention,
    T_cam_board: ArrayLike,
    setup: str = "eye_to_hand",
) -> list[ConventionFit]:
    """The consistency of the pose numbers under every candidate convention, best first.

    Parameters
    ----------
    values : array-like, shape (S, width)
        The pose numbers as written.
    convention : str or PoseConvention
        The stated one (its candidates: :func:`reinterpret_candidates`).
    T_cam_board : array-like, shape (S, 4, 4)
        The board pose the camera saw in the same samples.
    setup : str
        See :func:`motion_invariants`.

    Returns
    -------
    list of ConventionFit
        Candidates under which the numbers do not parse (e.g. quaternion norms) are left out.
    """
    V = np.asarray(values, dtype=float)
    fits = []
    for c in reinterpret_candidates(convention):
        try:
            T = parse_poses(V, c)
        except InputError:
            continue
        fits.append(ConventionFit(c.name, *motion_consistency(T, T_cam_board, setup)))
    return sorted(fits, key=lambda f: f.cost)


def check_convention_fit(
    values: ArrayLike,
    convention: str | PoseConvention,
    T_cam_board: ArrayLike,
    where: str = "poses",
    setup: str = "eye_to_hand",
    min_cost: float = 1.0,
    ratio: float = 4.0,
) -> list[ConventionFit]:
    """Refuse pose numbers that are inconsistent under the stated convention but fit another one.

    Parameters
    ----------
    values, convention, T_cam_board, setup
        As for :func:`best_convention`.
    where : str
        Names the file in the message.
    min_cost : float
        The stated convention is refused only when its :attr:`ConventionFit.cost` is above this
        (1 deg, or 10 mm of pitch: far above the noise of a usable session) ...
    ratio : float
        ... and another candidate's cost is at least ``ratio`` times smaller.

    Returns
    -------
    list of ConventionFit
        All candidates, best first (for the report).

    Raises
    ------
    InputError
        Naming the file, both conventions and their mismatch.
    """
    conv = get_convention(convention)
    fits = best_convention(values, conv, T_cam_board, setup)
    stated = next((f for f in fits if f.name == conv.name), None)
    best = next((f for f in fits if f.name != conv.name), None)
    if stated is None or best is None or len(np.asarray(values).reshape(-1, conv.width)) < 3:
        return fits
    if stated.cost > min_cost and best.cost * ratio < stated.cost:

        def show(f: ConventionFit) -> str:
            pitch = "" if np.isnan(f.pitch_mm) else f", pitch {f.pitch_mm:.3g} mm"
            return f"rotation angles differ by {f.rot_deg:.3g} deg{pitch}"

        raise InputError(
            f"{where}: the tool poses do not match the board motions the camera saw under the stated "
            f"pose convention {conv.name} ({show(stated)}), but pose convention {best.name} fits "
            f"({show(best)}) — correct pose_convention in session.yaml (or --convention)"
        )
    return fits
