"""Hand-eye observations in the form of the equations: the cameras of a setup and the usable samples.

:class:`_Cams` is the setup's camera model (a stereo rig: two images per sample; one camera: one image);
:class:`_Data` holds the usable samples as ``T_cam_board_i = X^-1 A_i Y``: each sample's robot pose
``A_i`` (the tool pose eye-to-hand, its inverse eye-in-hand), its corners in every image and in the
camera frame (triangulated, or from the board pose by PnP with one camera), and which of the board's
corners each sample saw (all of them for a chessboard; a partly hidden ChArUco board gives a subset:
with two cameras the corners both images identify). :func:`_stack` builds it from
:class:`~pickplace.calibration.handeye.SampleObservation` records; the residual functions
(:func:`_per_sample_px`, :func:`_per_sample_mm`) and :func:`board_poses_from_observations` read it.
Private to :mod:`pickplace.calibration.handeye` and its siblings, apart from
:func:`board_poses_from_observations`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.camera import Camera, StereoRig
from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, rigid_register

if TYPE_CHECKING:
    from pickplace.calibration.handeye import SampleObservation
    from pickplace.robot import Robot

__all__ = ["board_poses_from_observations", "SETUPS", "MIN_CORNERS"]


#: Where the camera is: on a stand watching the board on the tool, or on the tool watching a fixed board.
SETUPS = ("eye-to-hand", "eye-in-hand")


def _reasons(rejected: list[tuple[int, str]]) -> str:
    from collections import Counter

    c = Counter(r for _, r in rejected)
    return "; ".join(f"{v}x {k}" for k, v in c.most_common(3)) or "no samples"


@dataclass(frozen=True)
class _Cams:
    """The camera(s) of a setup: a stereo rig (two images per sample) or one camera (one image)."""

    rig: StereoRig | None = None
    cam: Camera | None = None

    @property
    def left(self) -> Camera:
        """The reference camera (the rig's left one)."""
        return self.rig.left if self.rig is not None else self.cam  # type: ignore[return-value]

    @property
    def kind(self) -> str:
        return "stereo" if self.rig is not None else "mono"

    @property
    def image_size(self) -> tuple[int, int]:
        return self.left.image_size

    def project(self, P: NDArray) -> tuple[NDArray, ...]:
        """Pixels of camera-frame points ``(..., 3)`` in each image, ``(..., 2)`` each."""
        shape = P.shape[:-1]
        flat = P.reshape(-1, 3)
        uvs = self.rig.project(flat) if self.rig is not None else (self.cam.project(flat),)  # type: ignore[union-attr]
        return tuple(u.reshape(*shape, 2) for u in uvs)


def _as_cams(rig: StereoRig | Camera | _Cams) -> _Cams:
    if isinstance(rig, _Cams):
        return rig
    return _Cams(rig=rig) if isinstance(rig, StereoRig) else _Cams(cam=rig)


@dataclass
class _Data:
    """The usable samples, in the form of the eye-to-hand equations.

    ``T_base_tool`` holds each sample's robot pose ``A_i`` of ``T_cam_board_i = X^-1 A_i Y``: the tool
    pose for eye-to-hand (X = ``T_base_cam``, Y = ``T_tool_board``) and its inverse for eye-in-hand (X =
    ``T_tool_cam``, Y = ``T_base_board``): the two setups are one problem. ``seen`` says which board
    corners each sample saw; ``uv`` and ``P_cam`` hold NaN at the others.
    """

    index: NDArray[np.int64]  # (S,)
    T_base_tool: NDArray[np.float64]  # (S, 4, 4): A_i
    uv: tuple[NDArray[np.float64], ...]  # per image of the setup: (S, N, 2)
    P_cam: NDArray[np.float64]  # (S, N, 3) triangulated (stereo) or from the board pose (mono)
    obj: NDArray[np.float64]  # (N, 3)
    seen: NDArray[np.bool_] | None = None  # (S, N); None: every corner in every sample

    def __post_init__(self) -> None:
        if self.seen is None:
            self.seen = np.ones(self.P_cam.shape[:2], bool)

    @property
    def full(self) -> bool:
        """Every sample saw every corner (a chessboard): the dense arithmetic of the original model."""
        return bool(self.seen.all())  # type: ignore[union-attr]

    def reversed(self) -> _Data:
        """The same samples with every image's corner order reversed (a 180-degree turn of the grid)."""
        return _Data(
            self.index,
            self.T_base_tool,
            tuple(u[:, ::-1].copy() for u in self.uv),
            self.P_cam[:, ::-1].copy(),
            self.obj,
            self.seen[:, ::-1].copy(),  # type: ignore[index]
        )

    def sub(self, m: NDArray) -> _Data:
        uv = tuple(u[m] for u in self.uv)
        return _Data(self.index[m], self.T_base_tool[m], uv, self.P_cam[m], self.obj, self.seen[m])  # type: ignore[index]

    def observed(self) -> tuple[NDArray[np.float64], ...]:
        """The seen corners of every image, stacked over the samples ``(M, 2)`` each."""
        return tuple(u[self.seen] for u in self.uv)

    def __len__(self) -> int:
        return len(self.index)


def _masked_mean(e: NDArray, m: NDArray) -> NDArray:
    """Mean over the last axis of ``e`` (S, K) where ``m`` (S, K) holds."""
    return np.sum(np.where(m, e, 0.0), 1) / np.maximum(m.sum(1), 1)


def _predict_cam(T_base_cam: NDArray, T_tool_board: NDArray, d: _Data) -> NDArray:
    """Predicted corners in the camera frame (S, N, 3)."""
    A = invert(T_base_cam)[None] @ d.T_base_tool @ T_tool_board[None]
    return np.einsum("sij,nj->sni", A[:, :3, :3], d.obj) + A[:, None, :3, 3]


def _per_sample_px(cams: _Cams, T_base_cam: NDArray, T_tool_board: NDArray, d: _Data) -> NDArray:
    """RMS reprojection error (px) per sample over its images and seen corners (S,)."""
    P = _predict_cam(T_base_cam, T_tool_board, d)
    bad = P[..., 2] <= 1e-3
    if not d.full:
        bad &= d.seen  # type: ignore[operator]
    proj = cams.project(np.where(bad[..., None], np.array([0.0, 0.0, 1.0]), P))
    e = np.concatenate([np.sum((u - o) ** 2, -1) for u, o in zip(proj, d.uv, strict=True)], 1)
    e[np.concatenate([bad] * len(proj), 1)] = 1e8
    if d.full:
        return np.sqrt(np.mean(e, 1))
    return np.sqrt(_masked_mean(e, np.concatenate([d.seen] * len(proj), 1)))  # type: ignore[list-item]


def _per_sample_mm(T_base_cam: NDArray, T_tool_board: NDArray, d: _Data) -> NDArray:
    """RMS distance (mm) per sample of triangulated and predicted corners (S,)."""
    P = _predict_cam(T_base_cam, T_tool_board, d)
    e = np.sum((P - d.P_cam) ** 2, -1)
    if d.full:
        return 1000.0 * np.sqrt(np.mean(e, 1))
    return 1000.0 * np.sqrt(_masked_mean(e, d.seen))  # type: ignore[arg-type]


def board_poses_from_observations(d: _Data) -> NDArray[np.float64]:
    """Per-sample ``T_cam_board`` (S, 4, 4) by registering the board model to the triangulated corners
    (the corners each sample saw).
    """
    if d.full:
        return np.stack([rigid_register(d.obj, P) for P in d.P_cam])
    return np.stack([rigid_register(d.obj[m], P[m]) for P, m in zip(d.P_cam, d.seen, strict=True)])  # type: ignore[arg-type]


#: Fewest board corners a sample must show (in both images of a pair) to be used: a board pose from
#: fewer is ill-determined.
MIN_CORNERS = 6


def _corner_subset(o: SampleObservation, n: int, stereo: bool) -> tuple[NDArray, tuple[NDArray, ...]] | str:
    """The corner ids a sample saw (in both images of a pair) and their pixels per image, or why the
    sample cannot be used.
    """
    uv_l = np.asarray(o.uv_left, float).reshape(-1, 2)
    ids_l = np.arange(len(uv_l)) if o.ids_left is None else np.asarray(o.ids_left, int).reshape(-1)
    if len(ids_l) != len(uv_l):
        return f"{len(ids_l)} corner ids for {len(uv_l)} corners in the left image"
    if not stereo:
        ids, uvs = ids_l, (uv_l,)
    else:
        uv_r = np.asarray(o.uv_right, float).reshape(-1, 2)
        ids_r = np.arange(len(uv_r)) if o.ids_right is None else np.asarray(o.ids_right, int).reshape(-1)
        if len(ids_r) != len(uv_r):
            return f"{len(ids_r)} corner ids for {len(uv_r)} corners in the right image"
        ids, ia, ib = np.intersect1d(ids_l, ids_r, return_indices=True)
        uvs = (uv_l[ia], uv_r[ib])
    if ids.size and (ids.min() < 0 or ids.max() >= n or len(np.unique(ids)) != len(ids)):
        return f"corner ids outside 0..{n - 1} or repeated"
    order = np.argsort(ids, kind="stable")  # board order (intersect1d's ids are sorted already)
    return ids[order], tuple(u[order] for u in uvs)


def _too_few(ids: NDArray, obj: NDArray, stereo: bool, n: int, subset: bool) -> str | None:
    """Why the corners ``ids`` cannot give the board's pose (too few, or all on one line), or None."""
    where = " seen by both images" if stereo else ""
    if len(ids) < MIN_CORNERS:
        return f"{len(ids)} board corners{where}, at least {MIN_CORNERS} needed (board partly hidden?)"
    if subset:
        P = obj[ids] - obj[ids].mean(0)
        s = np.linalg.svd(P, compute_uv=False)
        if s[1] < 1e-3 * max(s[0], 1e-12):
            return f"the {len(ids)} board corners{where} lie on one line: the board's pose is ill-determined"
    return None


def _stack(
    obs: Sequence[SampleObservation],
    rig: _Cams,
    robot: Robot | None,
    obj: NDArray,
    rejected: list[tuple[int, str]],
    tool_poses: str = "recorded",
    setup: str = "eye-to-hand",
) -> _Data:
    from pickplace.calibration.triangulate import triangulate

    keep: list[tuple[SampleObservation, NDArray, tuple[NDArray, ...]]] = []
    n = len(obj)
    stereo = rig.kind == "stereo"
    for o in obs:
        if o.problem is not None or o.uv_left is None or (stereo and o.uv_right is None):
            rejected.append((o.index, o.problem or "board not found"))
            continue
        subset = o.ids_left is not None or (stereo and o.ids_right is not None)
        if not subset and (len(o.uv_left) != n or (stereo and len(o.uv_right) != n)):  # type: ignore[arg-type]
            found = f"{len(o.uv_left)}/{len(o.uv_right)}" if stereo else f"{len(o.uv_left)}"  # type: ignore[arg-type]
            rejected.append((o.index, f"{found} corners found, the board has {n}"))
            continue
        got = _corner_subset(o, n, stereo)
        if isinstance(got, str):
            rejected.append((o.index, got))
            continue
        ids, uvs = got
        why = _too_few(ids, obj, stereo, n, subset)
        if why is not None:
            rejected.append((o.index, why))
            continue
        keep.append((o, ids, uvs))
    if not keep:
        where = "both images" if stereo else "the image"
        raise InputError(
            f"no usable sample: the board was found in {where} of none of "
            f"{len(obs)} samples ({_reasons(rejected)}) — check the board size and the images"
        )
    T_bt = np.stack([_tool_pose(o, robot, tool_poses) for o, _, _ in keep])
    if setup == "eye-in-hand":
        T_bt = np.stack([invert(T) for T in T_bt])
    seen = np.zeros((len(keep), n), bool)
    rows: list[tuple[NDArray, ...]] = []  # per sample: (uv per image..., P_cam), NaN where not seen
    for k, (_o, ids, uvs) in enumerate(keep):
        seen[k, ids] = True
        if stereo:
            Pk = triangulate(rig.rig, uvs[0], uvs[1])  # type: ignore[arg-type]
        else:
            Pk = _pnp_points(obj[ids], uvs[0], rig.left)
        if len(ids) < n:
            uvs = tuple(_scatter(u, ids, n) for u in uvs)
            Pk = _scatter(Pk, ids, n)
        # a whole board keeps the arrays as computed (their memory order, so every sum is the original's)
        rows.append((*uvs, Pk))
    uv = tuple(np.stack([r[j] for r in rows]) for j in range(2 if stereo else 1))
    P = np.stack([r[-1] for r in rows])
    return _Data(np.array([o.index for o, _, _ in keep]), T_bt, uv, P, obj, seen)


def _scatter(a: NDArray, ids: NDArray, n: int) -> NDArray:
    """``(n, k)`` rows of NaN with ``a`` at rows ``ids``."""
    out = np.full((n, a.shape[1]), np.nan)
    out[ids] = a
    return out


def _pnp_pose(obj: NDArray, uv: NDArray, cam: Camera) -> NDArray:
    """``T_cam_board`` (4, 4) of one view by ``solvePnP`` (iterative, from the planar start)."""
    _ok, rv, tv = cv2.solvePnP(obj, uv.reshape(-1, 1, 2), cam.K, cam.D, flags=cv2.SOLVEPNP_ITERATIVE)
    return make_T(cv2.Rodrigues(rv)[0], tv.ravel())


def _pnp_points(obj: NDArray, uv: NDArray, cam: Camera) -> NDArray:
    """The board corners in the camera frame ``(N, 3)`` from one image (the board pose by PnP)."""
    T = _pnp_pose(obj, uv, cam)
    return obj @ T[:3, :3].T + T[:3, 3]


def _tool_pose(o: SampleObservation, robot: Robot | None, tool_poses: str) -> NDArray:
    """``T_base_tool`` of a sample: recorded (pose session), else FK of its joints."""
    has_q = o.q is not None and np.asarray(o.q).size > 0
    if o.T_base_tool is not None and (tool_poses == "recorded" or not has_q):
        if tool_poses == "fk":
            raise InputError(
                f"sample {o.index}: `tool_poses` fk needs the robot's joints, the sample has only a pose"
            )
        return np.asarray(o.T_base_tool, dtype=float)
    if not has_q:
        raise InputError(f"sample {o.index}: neither joints nor a tool pose")
    if robot is None:
        raise InputError(f"sample {o.index}: joints without a robot model (give the workcell, or tool poses)")
    return robot.fk_tool(robot.check_q(o.q))


def _load_cameras(rig: StereoRig | Camera | str | Path) -> tuple[_Cams, str]:
    """The setup's cameras from a rig, a camera, or a ``stereo.yaml`` / ``camera.yaml`` file."""
    if isinstance(rig, str | Path):
        from pickplace.camera import read_camera_yaml, read_stereo_yaml

        path = Path(rig)
        text = path.read_text(errors="replace")[:20000] if path.is_file() else ""
        if "K1:" in text or not text:
            return _Cams(rig=read_stereo_yaml(path)), str(path)
        return _Cams(cam=read_camera_yaml(path).camera()), str(path)
    if isinstance(rig, StereoRig):
        return _Cams(rig=rig), "the stereo file"
    if isinstance(rig, Camera):
        return _Cams(cam=rig), "the camera file"
    raise TypeError(f"rig must be a StereoRig, a Camera or a path, not {type(rig).__name__}")
