"""Eye-to-hand calibration: ``T_base_cam`` (and the board mount ``T_tool_board``) from paired samples.

Each sample is one stereo pair of the chessboard on the robot's tool plus the robot's joints or the
tool pose its controller reported (a pose session, :mod:`pickplace.calibration.session`). The
estimation runs in stages:

1. Per sample: board corners in both images, triangulated in the left camera frame; the recorded
   tool pose, or FK of the joints, gives ``T_base_tool`` (a pose session's convention is first checked
   against the board motions the camera saw, :func:`check_session_convention`); with the mount
   ``T_tool_board`` the corners are known in the base frame.
2. Closed-form start: SVD registration (Kabsch, no scale) of all corners of all samples (known mount),
   or ``AX = ZB`` (OpenCV ``calibrateRobotWorldHandEye``, Shah) from the per-sample board poses when
   the mount is unknown.
3. Robustness: RANSAC over samples (minimal sets of samples), then rejection by residual against a
   MAD-based threshold; each rejected sample is named with its reason.
4. Refinement (always): ``scipy.optimize.least_squares`` of ``T_base_cam`` (and ``T_tool_board`` when
   estimated) minimising the reprojection error of the board corners in BOTH images. Triangulated
   points have anisotropic (depth) errors, so the registration alone is an order of magnitude less
   accurate than this refinement.
5. Validation: per-sample residuals (mm and px), RMS, leave-one-out prediction errors and the predicted
   uncertainty of ``T_base_cam`` from the Jacobian at the solution (``sigma^2 (J^T J)^-1``).
6. Comparison with OpenCV's ``calibrateHandEye`` (eye-to-hand adaptation) and
   ``calibrateRobotWorldHandEye`` on the same samples (per-sample ``T_cam_board`` from ``solvePnP``).

Parametrisation of the refinement: ``R = exp([dr]) R0`` (rotation vector applied in the base frame for
``T_base_cam``, in the tool frame for ``T_tool_board``) and ``t = t0 + dt``; the covariance of
``dt`` is therefore directly that of the camera position in the base frame.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from pickplace.camera import Camera, StereoRig
from pickplace.errors import CheckFailed, InputError
from pickplace.geometry import invert, make_T, rigid_register, rotation_error_deg, rotvec_to_R

if TYPE_CHECKING:
    from pickplace.calibration.session import CaptureSession
    from pickplace.robot import Robot
    from pickplace.workcell import Workcell

__all__ = [
    "HandEyeOptions",
    "SampleObservation",
    "HandEyeResult",
    "calibrate_handeye",
    "observations_from_session",
    "read_handeye",
    "HandEyeFile",
    "board_poses_from_observations",
    "OPENCV_METHODS",
    "check_session_board",
    "check_session_joints",
    "check_session_convention",
    "kinematics_check",
    "TOOL_POSE_SOURCES",
    "SETUPS",
]

#: Where the camera is: on a stand watching the board on the tool, or on the tool watching a fixed board.
SETUPS = ("eye-to-hand", "eye-in-hand")

#: Where ``T_base_tool`` comes from (:attr:`HandEyeOptions.tool_poses`).
TOOL_POSE_SOURCES = ("recorded", "fk")

#: OpenCV solvers compared in the report: name -> (function kind, method flag).
OPENCV_METHODS: dict[str, tuple[str, int]] = {
    "opencv_rwhe_shah": ("rwhe", cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH),
    "opencv_rwhe_li": ("rwhe", cv2.CALIB_ROBOT_WORLD_HAND_EYE_LI),
    "opencv_he_tsai": ("he", cv2.CALIB_HAND_EYE_TSAI),
    "opencv_he_park": ("he", cv2.CALIB_HAND_EYE_PARK),
    "opencv_he_horaud": ("he", cv2.CALIB_HAND_EYE_HORAUD),
    "opencv_he_andreff": ("he", cv2.CALIB_HAND_EYE_ANDREFF),
    "opencv_he_daniilidis": ("he", cv2.CALIB_HAND_EYE_DANIILIDIS),
}


@dataclass(frozen=True)
class HandEyeOptions:
    """Settings of :func:`calibrate_handeye`.

    Attributes
    ----------
    estimate_mount : bool
        Estimate ``T_tool_board`` jointly (closed-form ``AX = ZB`` start, then refinement). When False
        the mount is taken as known (from the workcell or the ``T_tool_board`` argument).
    mount_prior_sigma_m, mount_prior_sigma_deg : float or None
        With a known mount: refine the mount too, held to the given value by a Gaussian prior of these
        standard deviations. None (default): the known mount is held fixed.
    corner_sigma_px : float
        Expected corner noise; only used to weigh the mount prior against the reprojection residuals.
    ransac_iterations : int
        Random minimal sets tried (all of them when there are fewer).
    ransac_threshold_px : float
        A sample is an inlier of a hypothesis when its RMS reprojection error is below this.
    reject_k : float
        After the fit a sample is rejected when its RMS reprojection error exceeds
        ``max(reject_floor_px, median + reject_k * 1.4826 * MAD)`` of the used samples.
    reject_floor_px : float
        Never reject below this residual (px).
    loss : str
        ``least_squares`` loss of the refinement (``linear``, ``soft_l1``, ``huber``, ``cauchy``).
    f_scale_px : float
        Scale of a robust loss (px).
    leave_one_out : bool
        Compute leave-one-out prediction errors (one refit per used sample).
    compare_opencv : bool
        Also solve with OpenCV's hand-eye functions (see :data:`OPENCV_METHODS`).
    min_samples : int
        Fewest usable samples accepted (>= 3).
    try_reversed_order : bool
        For an asymmetric board, also try every sample's corners in reversed order (a detector whose
        board origin is the opposite corner) and keep the order that fits (with a known mount) or
        whose mount is nearer the given one (estimated mount).
    min_rotation_spread_deg : float
        Samples whose tool rotations span less than this (largest pairwise angle; with an estimated
        mount also the second rotation axis) are rejected as degenerate.
    seed : int
        Seed of the RANSAC sampling.
    gate_max_rms_px : float
        Default 2.5 px. The result is refused (:class:`~pickplace.errors.CheckFailed`) when the RMS
        reprojection error of the used samples (both images) is above this. Measured on simulated sessions
        (``tests/_handeye_synth.py``, 20 samples, seeds 0-1): 0.28 px at 0.2 px corner noise, 1.41 px at 1.0
        px noise, 0.06 px on the rendered 640x360 session, 0.6-0.8 px with a CAD mount 1 mm off; a stereo
        baseline 5 % off gave 3.5-4.0 px (12-20 mm error), a focal length 10 % off 4.7-10 px, R turned by 2
        deg or a baseline 20-25 % off 15-19 px, all samples mispaired 144-183 px.
    gate_max_rms_mm : float
        Default 20 mm. Refused when the RMS distance of triangulated to predicted corners (used samples) is
        above this (mm). Measured: 1.2 mm at 0.2 px noise, 6.2 mm at 1.0 px, 0.8 mm rendered; 19-28 mm with a
        baseline 5 % off or a focal length 10 % off, 75-140 mm for the larger errors above, 150-680 mm
        mispaired. (It grows with the camera distance: the triangulation's depth noise.)
    gate_min_inlier_fraction : float
        Default 0.5. Refused when RANSAC's best hypothesis explains fewer than this fraction of the usable
        samples, or fewer than this fraction are used in the end. Measured: 1.0 on good sessions, 0.82 on the
        rendered one with 2 mispaired samples; 0 with all samples mispaired; 0.25 with a focal length 10 % off
        and the mount estimated.
    gate_max_sigma_mm, gate_max_sigma_deg : float
        Defaults 5 mm, 0.25 deg. Refused when the predicted 1-sigma of ``T_base_cam`` (translation norm,
        rotation norm) is above these: an ill-conditioned or inconsistent problem. Measured: 0.03-0.5 mm /
        0.002-0.03 deg on good sessions (0.2-1.0 px noise); 1.0-1.3 mm with a baseline 5 % off, 3.7-110 mm for
        the larger errors above.
    force : bool
        Return the result even when a gate above fails; the failed checks are then listed in
        ``HandEyeResult.stats["checks_failed"]`` (the CLI's ``--force``).
    tool_poses : str
        ``recorded`` (default): the tool poses a pose session records, FK of the joints for a joint
        session; ``fk``: FK of the joints even when the session records poses (they are then compared
        as the kinematics check). See :data:`TOOL_POSE_SOURCES`.
    check_convention : bool
        Refuse a pose session whose stated pose convention does not fit the board motions while
        another one does (:func:`check_session_convention`).
    """

    estimate_mount: bool = False
    mount_prior_sigma_m: float | None = None
    mount_prior_sigma_deg: float | None = None
    corner_sigma_px: float = 0.2
    ransac_iterations: int = 300
    ransac_threshold_px: float = 8.0
    reject_k: float = 6.0
    reject_floor_px: float = 1.0
    loss: str = "linear"
    f_scale_px: float = 1.0
    leave_one_out: bool = True
    compare_opencv: bool = True
    min_samples: int = 3
    min_rotation_spread_deg: float = 10.0
    try_reversed_order: bool = True
    seed: int = 0
    gate_max_rms_px: float = 2.5
    gate_max_rms_mm: float = 20.0
    gate_min_inlier_fraction: float = 0.5
    gate_max_sigma_mm: float = 5.0
    gate_max_sigma_deg: float = 0.25
    force: bool = False
    tool_poses: str = "recorded"
    check_convention: bool = True

    def __post_init__(self) -> None:
        if self.loss not in ("linear", "soft_l1", "huber", "cauchy", "arctan"):
            raise InputError(f"hand-eye loss '{self.loss}': use linear, soft_l1, huber, cauchy or arctan")
        if self.min_samples < 3 or self.ransac_iterations < 1 or self.ransac_threshold_px <= 0:
            raise InputError("hand-eye options: min_samples >= 3, ransac_iterations >= 1, threshold > 0")
        if self.tool_poses not in TOOL_POSE_SOURCES:
            raise InputError(f"`tool_poses` {self.tool_poses}: use {' or '.join(TOOL_POSE_SOURCES)}")


@dataclass(frozen=True)
class SampleObservation:
    """One sample: joints and/or the tool pose, and the board corners found in both images.

    Attributes
    ----------
    index : int
        The sample's index in its session.
    q : ndarray, shape (nq,) or (0,)
        Joint values (rad), robot model order; empty when the sample has only a tool pose.
    uv_left, uv_right : ndarray, shape (N, 2), or None
        Board corners (OpenCV row-major order, the same order in both images); None when not found.
    problem : str or None
        Why the sample cannot be used (e.g. ``"board not found in left image"``), None when usable.
    T_base_tool : ndarray, shape (4, 4), optional
        The recorded tool pose (metres) of a pose session; None: FK of ``q``.
    """

    index: int
    q: NDArray[np.float64]
    uv_left: NDArray[np.float64] | None
    uv_right: NDArray[np.float64] | None
    problem: str | None = None
    T_base_tool: NDArray[np.float64] | None = None


@dataclass(frozen=True)
class HandEyeResult:
    """Result of :func:`calibrate_handeye` (see the module docstring for the method).

    Attributes
    ----------
    T_base_cam, T_tool_board : ndarray, shape (4, 4)
        The left camera in the base frame; the board on the tool (estimated or as given).
    method : str
        Short description of the estimator that produced ``T_base_cam``.
    mount_estimated : bool
    used : tuple of int
        Indices of the samples used in the final fit.
    rejected : tuple of (int, str)
        Rejected samples with their reasons.
    samples : tuple of dict
        Per sample: ``index, used, residual_mm, residual_px, loo_mm, loo_px`` (None where not computed).
    stats : dict
        Residual statistics (RMS / median / max in mm and px, leave-one-out RMS).
    uncertainty : dict
        Predicted 1-sigma of ``T_base_cam``: ``t_mm`` (x, y, z), ``rot_deg`` (about base x, y, z),
        ``t_mm_norm`` and ``rot_deg_norm`` (root of the summed variances), and the same for the mount
        when estimated.
    alternatives : dict
        Other estimators on the same samples (``svd_corners``, ``svd_centroids``, OpenCV methods): each
        with ``T_base_cam``, ``T_tool_board``, ``rms_px``, ``rms_mm`` and the difference from this
        result (``d_mm``, ``d_deg``); a method that failed (e.g. returned a reflection) has
        ``T_base_cam: None`` and ``failed`` (the reason) instead.
    inputs : dict
        Input file hashes and provenance (filled in by the caller writing the file).
    setup : str
        ``eye-to-hand`` or ``eye-in-hand``. Eye-in-hand, the two transforms are X = ``T_tool_cam`` and
        Y = ``T_base_board`` (the same equations); use :attr:`T_tool_cam` and :attr:`T_base_board`, which
        is what ``handeye.yaml`` names them.
    camera : str
        ``stereo`` or ``mono``.
    """

    T_base_cam: NDArray[np.float64]
    T_tool_board: NDArray[np.float64]
    method: str
    mount_estimated: bool
    used: tuple[int, ...]
    rejected: tuple[tuple[int, str], ...]
    samples: tuple[dict[str, Any], ...]
    stats: dict[str, Any]
    uncertainty: dict[str, Any]
    alternatives: dict[str, dict[str, Any]] = field(default_factory=dict)
    inputs: dict[str, Any] = field(default_factory=dict)
    setup: str = "eye-to-hand"
    camera: str = "stereo"

    @property
    def names(self) -> tuple[str, str]:
        """The names of the two estimated transforms in this setup."""
        if self.setup == "eye-to-hand":
            return "T_base_cam", "T_tool_board"
        return "T_tool_cam", "T_base_board"

    @property
    def T_tool_cam(self) -> NDArray[np.float64]:
        """Eye-in-hand: the camera on the tool (left camera of a stereo head)."""
        if self.setup != "eye-in-hand":
            raise AttributeError("T_tool_cam: an eye-to-hand result has T_base_cam")
        return self.T_base_cam

    @property
    def T_base_board(self) -> NDArray[np.float64]:
        """Eye-in-hand: the fixed board in the base frame."""
        if self.setup != "eye-in-hand":
            raise AttributeError("T_base_board: an eye-to-hand result has T_tool_board")
        return self.T_tool_board

    def to_dict(self) -> dict[str, Any]:
        """The result as plain data, the body of ``handeye.yaml``.

        Transforms (4, 4) become nested lists (rounded to 1e-12); the keys are ``T_base_cam, T_tool_board,
        method, mount_estimated, samples_used, samples_rejected, residuals, uncertainty, per_sample,
        alternatives, inputs``.
        """

        def T(a: NDArray) -> list:
            return [[float(round(v, 12)) for v in row] for row in np.asarray(a)]

        x, y = self.names
        alts = {}
        for k, v in self.alternatives.items():
            d = dict(v)
            for key, name in (("T_base_cam", x), ("T_tool_board", y)):
                val = d.pop(key, None)
                d[name] = None if val is None else T(val)
            alts[k] = d
        return {
            x: T(self.T_base_cam),
            y: T(self.T_tool_board),
            "setup": self.setup,
            "camera": self.camera,
            "method": self.method,
            "mount_estimated": self.mount_estimated,
            "samples_used": list(self.used),
            "samples_rejected": [{"index": i, "reason": r} for i, r in self.rejected],
            "residuals": self.stats,
            "uncertainty": self.uncertainty,
            "per_sample": [dict(s) for s in self.samples],
            "alternatives": alts,
            "inputs": self.inputs,
        }

    def with_inputs(self, inputs: dict[str, Any]) -> HandEyeResult:
        """A copy with ``inputs`` (hashes, provenance) set."""
        return dataclasses.replace(self, inputs=dict(inputs))

    def write(self, path: str | Path) -> Path:
        """Write ``handeye.yaml`` (plain YAML, atomically)."""
        from pickplace.io import atomic_write_yaml

        return atomic_write_yaml(path, self.to_dict())


@dataclass(frozen=True)
class HandEyeFile:
    """What :func:`read_handeye` returns: the transforms and the rest of the file as a dict.

    Eye-to-hand files have ``T_base_cam`` (and ``T_tool_board``); eye-in-hand files ``T_tool_cam`` and
    ``T_base_board`` (``T_base_cam`` is then None: the camera moves with the tool).
    """

    T_base_cam: NDArray[np.float64] | None
    T_tool_board: NDArray[np.float64] | None
    data: dict[str, Any]
    setup: str = "eye-to-hand"
    T_tool_cam: NDArray[np.float64] | None = None
    T_base_board: NDArray[np.float64] | None = None


def read_handeye(path: str | Path) -> HandEyeFile:
    """Read ``handeye.yaml`` written by :meth:`HandEyeResult.write`.

    Returns
    -------
    HandEyeFile
        ``T_base_cam`` (4, 4), ``T_tool_board`` (4, 4) or None, and the whole file as ``data``.
    """
    from pickplace.io import read_yaml

    path = Path(path)
    d = read_yaml(path)
    if not isinstance(d, dict) or ("T_base_cam" not in d and "T_tool_cam" not in d):
        raise InputError(f"{path}: not a hand-eye file (no T_base_cam) — run 'pickplace calibrate handeye'")
    setup = d.get("setup", "eye-to-hand")
    if setup not in SETUPS:
        raise InputError(f"{path}: setup '{setup}' is not one of {', '.join(SETUPS)}")

    def mat(key: str) -> NDArray[np.float64] | None:
        if d.get(key) is None:
            return None
        try:
            m = np.asarray(d[key], dtype=float).reshape(4, 4)
        except (TypeError, ValueError):
            raise InputError(f"{path}: {key} must be a 4x4 matrix (nested lists)") from None
        R = m[:3, :3]
        if (
            not np.allclose(R @ R.T, np.eye(3), atol=1e-6)
            or abs(np.linalg.det(R) - 1) > 1e-6
            or not (np.allclose(m[3], [0, 0, 0, 1]))
        ):
            raise InputError(f"{path}: {key} is not a rigid transform")
        return m

    if setup == "eye-in-hand":
        if mat("T_tool_cam") is None:
            raise InputError(f"{path}: an eye-in-hand file needs T_tool_cam")
        return HandEyeFile(None, None, d, setup, mat("T_tool_cam"), mat("T_base_board"))
    T_base_cam = mat("T_base_cam")
    if T_base_cam is None:
        raise InputError(f"{path}: an eye-to-hand file needs T_base_cam")
    return HandEyeFile(T_base_cam, mat("T_tool_board"), d)


# ------------------------------------------------------------------------------------ observations
def observations_from_session(
    session: CaptureSession | str | Path,
    rig: StereoRig | Camera,
    pattern: tuple[int, int],
    joint_names: Sequence[str] | None = None,
) -> list[SampleObservation]:
    """Detect the board in every sample of a capture session.

    Parameters
    ----------
    session : CaptureSession or path
        A session read by :func:`pickplace.calibration.session.read_session` (or its folder).
    rig : StereoRig or Camera
        Only its image size is checked here (and the pair's corner order by the rig's epipolar
        geometry); a mono session takes the one camera.
    pattern : tuple of int
        ``(cols, rows)`` inner corners.
    joint_names : sequence of str, optional
        The robot's joint order; the session's joints are reordered to it (InputError on a mismatch;
        in a pose session a mismatch only drops the joints: the poses do not need the robot model).

    Returns
    -------
    list of SampleObservation
    """
    from pickplace.calibration.board import consistent_pair_order, detect_board
    from pickplace.calibration.session import read_session

    if isinstance(session, str | Path):
        session = read_session(session)
    try:
        perm = _joint_permutation(session, joint_names)
    except InputError:
        if not getattr(session, "has_poses", False):
            raise
        perm = np.zeros(0, dtype=int)  # joints of another robot: the recorded poses are used
    # a size mismatch is bad input: check one image before the (slow) detection of all of them
    what = "stereo file" if isinstance(rig, StereoRig) else "camera file"
    if session.samples:
        first = cv2.imread(str(session.samples[0].left_path), cv2.IMREAD_GRAYSCALE)
        if first is not None and (first.shape[1], first.shape[0]) != tuple(rig.image_size):
            raise InputError(
                f"{session.samples[0].left_path}: image is {first.shape[1]}x{first.shape[0]} "
                f"but the {what} is for {rig.image_size[0]}x{rig.image_size[1]} — use "
                "the calibration of this camera at this resolution"
            )

    def detect(side: str, p: Path) -> tuple[Any, str | None]:
        img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
        if img is None:
            return None, f"cannot read {side} image {p}"
        h, w = img.shape[:2]
        if (w, h) != tuple(rig.image_size):
            return None, f"{side} image is {w}x{h}, the {what} is for {rig.image_size[0]}x{rig.image_size[1]}"
        det = detect_board(img, pattern)
        return det, None if det is not None else f"board not found in {side} image"

    from concurrent.futures import ThreadPoolExecutor

    stereo = isinstance(rig, StereoRig)
    sides = (("left", "left_path"), ("right", "right_path")) if stereo else (("the", "left_path"),)
    jobs = [(side, getattr(smp, attr)) for smp in session.samples for side, attr in sides]
    with ThreadPoolExecutor() as ex:  # OpenCV's detectors release the GIL
        found = list(ex.map(lambda a: detect(*a), jobs))
    out = []
    for k, smp in enumerate(session.samples):
        q = np.asarray(smp.q, dtype=float)[perm]
        if not stereo:
            dl, pl = found[k]
            uv_l = None if dl is None else np.asarray(dl.corners, float).reshape(-1, 2)
            T_bt = getattr(smp, "T_base_tool", None)
            out.append(SampleObservation(int(smp.index), q, uv_l, None, pl, T_bt))
            continue
        (dl, pl), (dr, pr) = found[2 * k], found[2 * k + 1]
        problem = pl or pr
        uv_l = None if dl is None else np.asarray(dl.corners, float).reshape(-1, 2)
        uv_r = None if dr is None else np.asarray(dr.corners, float).reshape(-1, 2)
        if dl is not None and dr is not None:
            # corner k must be the same board corner in both images
            uv_r = np.asarray(consistent_pair_order(dl, dr, rig.fundamental()).corners, float).reshape(-1, 2)
        T_bt = getattr(smp, "T_base_tool", None)
        out.append(SampleObservation(int(smp.index), q, uv_l, uv_r, problem, T_bt))
    return out


def _joint_permutation(session: CaptureSession, joint_names: Sequence[str] | None) -> NDArray[np.int64]:
    names = list(getattr(session, "joint_names", None) or [])
    if joint_names is None or not names:
        return np.arange(len(session.samples[0].q) if session.samples else 0)
    missing = [n for n in joint_names if n not in names]
    if missing or len(names) != len(joint_names):
        where = getattr(session, "path", "session")
        raise InputError(
            f"{where}: session joints {names} do not match the robot's {list(joint_names)} "
            "— pass the robot the session was recorded with (`robot`)"
        )
    return np.array([names.index(n) for n in joint_names])


# ------------------------------------------------------------------------------------ internals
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
    ``T_tool_cam``, Y = ``T_base_board``): the two setups are one problem.
    """

    index: NDArray[np.int64]  # (S,)
    T_base_tool: NDArray[np.float64]  # (S, 4, 4): A_i
    uv: tuple[NDArray[np.float64], ...]  # per image of the setup: (S, N, 2)
    P_cam: NDArray[np.float64]  # (S, N, 3) triangulated (stereo) or from the board pose (mono)
    obj: NDArray[np.float64]  # (N, 3)

    def reversed(self) -> _Data:
        """The same samples with every image's corner order reversed (a 180-degree turn of the grid)."""
        return _Data(
            self.index,
            self.T_base_tool,
            tuple(u[:, ::-1].copy() for u in self.uv),
            self.P_cam[:, ::-1].copy(),
            self.obj,
        )

    def sub(self, m: NDArray) -> _Data:
        uv = tuple(u[m] for u in self.uv)
        return _Data(self.index[m], self.T_base_tool[m], uv, self.P_cam[m], self.obj)

    def __len__(self) -> int:
        return len(self.index)


def _predict_cam(T_base_cam: NDArray, T_tool_board: NDArray, d: _Data) -> NDArray:
    """Predicted corners in the camera frame (S, N, 3)."""
    A = invert(T_base_cam)[None] @ d.T_base_tool @ T_tool_board[None]
    return np.einsum("sij,nj->sni", A[:, :3, :3], d.obj) + A[:, None, :3, 3]


def _per_sample_px(cams: _Cams, T_base_cam: NDArray, T_tool_board: NDArray, d: _Data) -> NDArray:
    """RMS reprojection error (px) per sample over its images (S,)."""
    P = _predict_cam(T_base_cam, T_tool_board, d)
    bad = P[..., 2] <= 1e-3
    proj = cams.project(np.where(bad[..., None], np.array([0.0, 0.0, 1.0]), P))
    e = np.concatenate([np.sum((u - o) ** 2, -1) for u, o in zip(proj, d.uv, strict=True)], 1)
    e[np.concatenate([bad] * len(proj), 1)] = 1e8
    return np.sqrt(np.mean(e, 1))


def _per_sample_mm(T_base_cam: NDArray, T_tool_board: NDArray, d: _Data) -> NDArray:
    """RMS distance (mm) per sample of triangulated and predicted corners (S,)."""
    P = _predict_cam(T_base_cam, T_tool_board, d)
    return 1000.0 * np.sqrt(np.mean(np.sum((P - d.P_cam) ** 2, -1), 1))


def board_poses_from_observations(d: _Data) -> NDArray[np.float64]:
    """Per-sample ``T_cam_board`` (S, 4, 4) by registering the board model to the triangulated corners."""
    return np.stack([rigid_register(d.obj, P) for P in d.P_cam])


def _svd_known_mount(d: _Data, T_tool_board: NDArray, centroids: bool = False) -> NDArray:
    """Plain SVD registration of triangulated corners (or their centroids) to their base positions."""
    P_base = (
        np.einsum("sij,nj->sni", (d.T_base_tool @ T_tool_board)[:, :3, :3], d.obj)
        + (d.T_base_tool @ T_tool_board)[:, None, :3, 3]
    )
    if centroids:
        return rigid_register(d.P_cam.mean(1), P_base.mean(1))
    return rigid_register(d.P_cam.reshape(-1, 3), P_base.reshape(-1, 3))


def _rwhe(T_cam_board: NDArray, T_base_tool: NDArray, method: int) -> tuple[NDArray, NDArray]:
    """OpenCV ``calibrateRobotWorldHandEye`` adapted to eye-to-hand.

    ``T_cam_board_i = T_cam_base T_base_tool_i T_tool_board`` is OpenCV's ``cTw = cTg gTb bTw`` with
    OpenCV's world = our board, gripper = our base, base = our tool: pass ``T_cam_board`` as
    world2cam and ``T_base_tool`` as base2gripper; base2world is then ``T_board_tool`` and
    gripper2cam ``T_cam_base``.
    """
    Rw = [T[:3, :3] for T in T_cam_board]
    tw = [T[:3, 3].reshape(3, 1) for T in T_cam_board]
    Rb = [T[:3, :3] for T in T_base_tool]
    tb = [T[:3, 3].reshape(3, 1) for T in T_base_tool]
    R1, t1, R2, t2 = cv2.calibrateRobotWorldHandEye(Rw, tw, Rb, tb, method=method)
    T_board_tool = make_T(R1, t1)
    T_cam_base = make_T(R2, t2)
    return invert(T_cam_base), invert(T_board_tool)


def _he(T_cam_board: NDArray, T_base_tool: NDArray, method: int) -> tuple[NDArray, NDArray]:
    """OpenCV ``calibrateHandEye`` adapted to eye-to-hand (DESIGN.md, known traps): pass
    ``T_tool_base`` in place of gripper2base; cam2gripper is then ``T_base_cam``. The mount follows
    as the (chordal) mean of ``T_tool_base_i T_base_cam T_cam_board_i``.
    """
    Tgb = [invert(T) for T in T_base_tool]
    R, t = cv2.calibrateHandEye(
        [T[:3, :3] for T in Tgb],
        [T[:3, 3].reshape(3, 1) for T in Tgb],
        [T[:3, :3] for T in T_cam_board],
        [T[:3, 3].reshape(3, 1) for T in T_cam_board],
        method=method,
    )
    T_base_cam = make_T(R, t)
    mounts = np.stack([invert(Tb) @ T_base_cam @ Tc for Tb, Tc in zip(T_base_tool, T_cam_board, strict=True)])
    return T_base_cam, _mean_pose(mounts)


def _mean_pose(Ts: NDArray) -> NDArray:
    U, _, Vt = np.linalg.svd(Ts[:, :3, :3].sum(0))
    R = U @ np.diag([1, 1, np.linalg.det(U @ Vt)]) @ Vt
    return make_T(R, Ts[:, :3, 3].mean(0))


def _closed_form(d: _Data, T_tool_board: NDArray | None) -> tuple[NDArray, NDArray]:
    """Closed-form start: SVD registration (known mount) or AX=ZB (Shah) from board poses."""
    if T_tool_board is not None:
        return _svd_known_mount(d, T_tool_board), T_tool_board
    return _rwhe(board_poses_from_observations(d), d.T_base_tool, cv2.CALIB_ROBOT_WORLD_HAND_EYE_SHAH)


def _compose(T0: NDArray, dr: NDArray, dt: NDArray, left: bool) -> NDArray:
    R = rotvec_to_R(dr) @ T0[:3, :3] if left else T0[:3, :3] @ rotvec_to_R(dr)
    return make_T(R, T0[:3, 3] + dt)


@dataclass
class _Fit:
    T_base_cam: NDArray
    T_tool_board: NDArray
    cov: NDArray | None
    sigma_px: float
    nfev: int


def _refine(
    rig: _Cams,
    d: _Data,
    T_bc0: NDArray,
    T_tb0: NDArray,
    mode: str,
    opts: HandEyeOptions,
    T_tb_prior: NDArray | None = None,
    want_cov: bool = False,
) -> _Fit:
    """Minimise the reprojection error of the corners in every image over T_base_cam (and the mount).

    ``mode``: ``fixed`` (mount held), ``free`` (mount estimated), ``prior`` (mount estimated with a
    Gaussian prior around ``T_tb_prior``).
    """
    n = 6 if mode == "fixed" else 12
    obs = np.concatenate([u.reshape(-1, 2) for u in d.uv]).ravel()
    T_tb_prior = T_tb0 if T_tb_prior is None else T_tb_prior
    if mode == "prior":
        w_t = opts.corner_sigma_px / (opts.mount_prior_sigma_m or 1e-3)
        w_r = opts.corner_sigma_px / np.radians(opts.mount_prior_sigma_deg or 0.1)

    def unpack(x: NDArray) -> tuple[NDArray, NDArray]:
        Tbc = _compose(T_bc0, x[:3], x[3:6], left=True)
        Ttb = T_tb0 if n == 6 else _compose(T_tb0, x[6:9], x[9:12], left=False)
        return Tbc, Ttb

    def fun(x: NDArray) -> NDArray:
        Tbc, Ttb = unpack(x)
        P = _predict_cam(Tbc, Ttb, d)
        r = np.concatenate([u.reshape(-1, 2) for u in rig.project(P)]).ravel() - obs
        if mode == "prior":
            D = invert(T_tb_prior) @ Ttb
            rv = cv2.Rodrigues(D[:3, :3])[0].ravel()
            r = np.concatenate([r, w_r * rv, w_t * D[:3, 3]])
        return r

    x0 = np.zeros(n)
    # MINPACK's LM (QR) for the plain loss: trf's SVD of the whole Jacobian per step costs more than
    # the residuals themselves
    kw = (
        {"method": "lm"}
        if opts.loss == "linear"
        else {"method": "trf", "loss": opts.loss, "f_scale": opts.f_scale_px}
    )
    sol = least_squares(
        fun, x0, x_scale="jac", jac="2-point", xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=60 * (n + 1), **kw
    )
    Tbc, Ttb = unpack(sol.x)
    m = len(obs)
    r = sol.fun[:m]
    dof = max(m - n, 1)
    sigma = float(np.sqrt(np.sum(r**2) / dof))
    cov = None
    if want_cov:
        # central differences at a fixed step: least_squares' relative steps vanish near x = 0
        h = 1e-6
        J = np.stack([(fun(sol.x + h * e) - fun(sol.x - h * e)) / (2 * h) for e in np.eye(n)], 1)[:m]
        try:
            cov = sigma**2 * np.linalg.inv(J.T @ J)
        except np.linalg.LinAlgError:
            cov = None
    return _Fit(Tbc, Ttb, cov, sigma, int(sol.nfev))


def _rotation_spread(T_base_tool: NDArray) -> tuple[float, float]:
    """Largest pairwise tool rotation (deg) and the spread about the second axis (deg)."""
    R = T_base_tool[:, :3, :3]
    R0 = _mean_pose(T_base_tool)[:3, :3]
    rv = np.stack([cv2.Rodrigues(r @ R0.T)[0].ravel() for r in R])
    rv -= rv.mean(0)
    s = np.linalg.svd(rv, compute_uv=False) / np.sqrt(max(len(rv), 1))
    best = 0.0
    for i in range(len(R)):
        for j in range(i + 1, len(R)):
            best = max(best, rotation_error_deg(R[i], R[j]))
    return best, float(np.degrees(2 * s[1])) if len(s) > 1 else 0.0


def _fit(
    rig: _Cams,
    d: _Data,
    T_tb_given: NDArray | None,
    opts: HandEyeOptions,
    want_cov: bool = False,
    start: tuple[NDArray, NDArray] | None = None,
) -> _Fit:
    """Closed form (unless ``start``) + refinement on the samples of ``d``."""
    if start is None:
        T_bc0, T_tb0 = _closed_form(d, None if opts.estimate_mount else T_tb_given)
    else:
        T_bc0, T_tb0 = start
    if opts.estimate_mount:
        mode = "free"
    elif opts.mount_prior_sigma_m is not None or opts.mount_prior_sigma_deg is not None:
        mode = "prior"
    else:
        mode = "fixed"
    if mode == "free" and start is None:
        # a bad closed-form rotation can leave the refinement in a wrong basin: refine the camera with
        # the mount held first, then both
        f0 = _refine(rig, d, T_bc0, T_tb0, "fixed", opts)
        T_bc0 = f0.T_base_cam
    return _refine(rig, d, T_bc0, T_tb0, mode, opts, T_tb_prior=T_tb_given, want_cov=want_cov)


def _ransac(rig: _Cams, d: _Data, T_tb_given: NDArray | None, opts: HandEyeOptions) -> NDArray:
    """Inlier mask (S,) of the best hypothesis from minimal sets of samples."""
    S = len(d)
    k = 3 if opts.estimate_mount else 2
    rng = np.random.default_rng(opts.seed)
    if S <= k:
        return np.ones(S, bool)
    from itertools import combinations
    from math import comb

    if comb(S, k) <= opts.ransac_iterations:
        sets = [np.array(c) for c in combinations(range(S), k)]
    else:
        sets = [rng.choice(S, k, replace=False) for _ in range(opts.ransac_iterations)]
    best, best_score = np.ones(S, bool), (-1, np.inf)
    for idx in sets:
        sub = d.sub(idx)
        try:
            with np.errstate(all="ignore"):
                T_bc, T_tb = _closed_form(sub, None if opts.estimate_mount else T_tb_given)
        except (cv2.error, np.linalg.LinAlgError, ValueError):
            continue
        if not (np.all(np.isfinite(T_bc)) and np.all(np.isfinite(T_tb))):
            continue
        e = _per_sample_px(rig, T_bc, T_tb, d)
        inl = e < opts.ransac_threshold_px
        score = (int(inl.sum()), float(np.sum(np.minimum(e, opts.ransac_threshold_px))))
        if score[0] > best_score[0] or (score[0] == best_score[0] and score[1] < best_score[1]):
            best, best_score = inl, score
    return best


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

    keep = []
    n = len(obj)
    stereo = rig.kind == "stereo"
    for o in obs:
        if o.problem is not None or o.uv_left is None or (stereo and o.uv_right is None):
            rejected.append((o.index, o.problem or "board not found"))
            continue
        if len(o.uv_left) != n or (stereo and len(o.uv_right) != n):  # type: ignore[arg-type]
            found = f"{len(o.uv_left)}/{len(o.uv_right)}" if stereo else f"{len(o.uv_left)}"  # type: ignore[arg-type]
            rejected.append((o.index, f"{found} corners found, the board has {n}"))
            continue
        keep.append(o)
    if not keep:
        where = "both images" if stereo else "the image"
        raise InputError(
            f"no usable sample: the board was found in {where} of none of "
            f"{len(obs)} samples ({_reasons(rejected)}) — check the board size and the images"
        )
    T_bt = np.stack([_tool_pose(o, robot, tool_poses) for o in keep])
    if setup == "eye-in-hand":
        T_bt = np.stack([invert(T) for T in T_bt])
    uv_l = np.stack([np.asarray(o.uv_left, float) for o in keep])
    if stereo:
        uv_r = np.stack([np.asarray(o.uv_right, float) for o in keep])
        P = np.stack([triangulate(rig.rig, a, b) for a, b in zip(uv_l, uv_r, strict=True)])  # type: ignore[arg-type]
        uv: tuple[NDArray[np.float64], ...] = (uv_l, uv_r)
    else:
        P = np.stack([_pnp_points(obj, u, rig.left) for u in uv_l])
        uv = (uv_l,)
    return _Data(np.array([o.index for o in keep]), T_bt, uv, P, obj)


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


def kinematics_check(
    obs: Sequence[SampleObservation], robot: Robot | None, note: str | None = None
) -> dict[str, Any]:
    """FK of the recorded joints against the recorded tool poses: the kinematic error, apart from the
    camera's.

    Parameters
    ----------
    obs : sequence of SampleObservation
        Samples with joints (robot order) and ``T_base_tool``.
    robot : Robot or None
        The model; None when there is none for the session's joints.
    note : str, optional
        Why no comparison is possible (overrides the default reasons).

    Returns
    -------
    dict
        ``available`` (bool), ``note``; when available also ``n``, ``rms_mm``, ``max_mm``,
        ``rms_deg``, ``max_deg`` (FK tool pose minus recorded, per sample: position distance and
        rotation angle).
    """
    both = [
        o
        for o in obs
        if o.T_base_tool is not None and o.q is not None and np.asarray(o.q).size > 0 and robot is not None
    ]
    if note is None and not both:
        has_pose = any(o.T_base_tool is not None for o in obs)
        note = (
            "poses only: without joints and a robot model the kinematic error cannot be told from the "
            "camera error (both are in the residuals)"
            if has_pose
            else "joints only: T_base_tool is FK of the model, its error is inside the residuals"
        )
    if note is not None or robot is None:
        return {"available": False, "note": note}
    dm, dd = [], []
    for o in both:
        T_fk = robot.fk_tool(robot.check_q(o.q))
        dm.append(1000 * float(np.linalg.norm(T_fk[:3, 3] - np.asarray(o.T_base_tool)[:3, 3])))
        dd.append(rotation_error_deg(T_fk, o.T_base_tool))
    dm_, dd_ = np.array(dm), np.array(dd)
    return {
        "available": True,
        "note": "FK of the recorded joints minus the recorded tool pose: the kinematic model's error "
        "(the hand-eye residuals hold the camera's)",
        "n": len(both),
        "rms_mm": round(float(np.sqrt(np.mean(dm_**2))), 5),
        "max_mm": round(float(dm_.max()), 5),
        "rms_deg": round(float(np.sqrt(np.mean(dd_**2))), 6),
        "max_deg": round(float(dd_.max()), 6),
    }


def _reasons(rejected: list[tuple[int, str]]) -> str:
    from collections import Counter

    c = Counter(r for _, r in rejected)
    return "; ".join(f"{v}x {k}" for k, v in c.most_common(3)) or "no samples"


def _uncertainty(cov: NDArray | None, mount: bool) -> dict[str, Any]:
    if cov is None:
        return {}
    sd = np.sqrt(np.clip(np.diag(cov), 0, None))
    out = {
        "t_mm": (1000 * sd[3:6]).round(5).tolist(),
        "rot_deg": np.degrees(sd[:3]).round(6).tolist(),
        "t_mm_norm": float(round(1000 * np.sqrt(np.sum(sd[3:6] ** 2)), 5)),
        "rot_deg_norm": float(round(np.degrees(np.sqrt(np.sum(sd[:3] ** 2))), 6)),
    }
    if mount and len(sd) >= 12:
        out["mount_t_mm_norm"] = float(round(1000 * np.sqrt(np.sum(sd[9:12] ** 2)), 5))
        out["mount_rot_deg_norm"] = float(round(np.degrees(np.sqrt(np.sum(sd[6:9] ** 2))), 6))
    return out


def _gate(stats: dict[str, Any], unc: dict[str, Any], opts: HandEyeOptions) -> list[str]:
    """The result's own checks (see ``HandEyeOptions.gate_*``): the reasons it is wrong, if any."""
    out = []
    if not stats["rms_px"] <= opts.gate_max_rms_px:
        out.append(
            f"reprojection RMS {stats['rms_px']:.2f} px (max {stats['max_px']:.2f} px) is above "
            f"{opts.gate_max_rms_px:g} px"
        )
    if not stats["rms_mm"] <= opts.gate_max_rms_mm:
        out.append(f"corner residual RMS {stats['rms_mm']:.1f} mm is above {opts.gate_max_rms_mm:g} mm")
    n = stats["n_usable"]
    frac = opts.gate_min_inlier_fraction
    if stats["ransac_inliers"] < frac * n:
        out.append(f"RANSAC found only {stats['ransac_inliers']} of {n} samples consistent")
    elif stats["n_used"] < frac * n:
        out.append(f"only {stats['n_used']} of {n} samples used")
    if unc and not (
        unc["t_mm_norm"] <= opts.gate_max_sigma_mm and unc["rot_deg_norm"] <= opts.gate_max_sigma_deg
    ):
        out.append(
            f"predicted 1-sigma {unc['t_mm_norm']:.2f} mm / {unc['rot_deg_norm']:.3f} deg is above "
            f"{opts.gate_max_sigma_mm:g} mm / {opts.gate_max_sigma_deg:g} deg (ill-conditioned)"
        )
    return out


def _diff(A: NDArray, B: NDArray) -> tuple[float, float]:
    return float(1000 * np.linalg.norm(A[:3, 3] - B[:3, 3])), rotation_error_deg(A, B)


def _not_rigid(T: NDArray) -> str | None:
    """Why ``T`` is not a rigid transform (a reflection, non-finite, not orthonormal), or None."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        return "non-finite result"
    R = T[:3, :3]
    det = float(np.linalg.det(R))
    if det < 0:
        return f"returned a reflection (det R = {det:.3g})"
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or abs(det - 1) > 1e-6:
        return f"returned a non-rotation (det R = {det:.3g})"
    return None


def _opencv_solutions(rig: _Cams, d: _Data) -> dict[str, tuple[NDArray, NDArray] | str]:
    """Every OpenCV method on the samples of ``d``, board poses by solvePnP on the left image.

    A method that fails (an OpenCV error, or a reflection: ``calibrateRobotWorldHandEye`` can return
    ``det(R) = -1`` on bad input) gives the reason instead of the transforms. With ``d.T_base_tool``
    holding the setup's robot poses (inverted for eye-in-hand), each adapter is OpenCV's intended use.
    """
    Tcb = np.stack([_pnp_pose(d.obj, uv, rig.left) for uv in d.uv[0]])
    out = {}
    for name, (kind, flag) in OPENCV_METHODS.items():
        try:
            with np.errstate(all="ignore"):
                Tbc, Ttb = (_rwhe if kind == "rwhe" else _he)(Tcb, d.T_base_tool, flag)
        except (cv2.error, np.linalg.LinAlgError, ValueError) as e:
            out[name] = f"failed: {type(e).__name__}"
            continue
        why = _not_rigid(Tbc) or _not_rigid(Ttb)
        out[name] = f"failed: {why}" if why else (Tbc, Ttb)
    return out


# ------------------------------------------------------------------------------- session's facts
def _session_file(session: CaptureSession, name: str) -> str:
    return str(session.path / name) if session.path is not None else f"the session's {name}"


def check_session_board(
    session: CaptureSession,
    workcell: Workcell,
    rig: StereoRig | None = None,
    stereo_name: str = "the stereo file",
) -> None:
    """Refuse a session whose board differs from the workcell's marker or from the stereo file's board.

    Parameters
    ----------
    session : CaptureSession
        Its ``session.yaml`` records the board (cols, rows, square_m) the images show.
    workcell : Workcell
        Its ``marker`` gives the mount; its board must be the session's.
    rig : StereoRig, optional
        When its file records the calibration board (``board: {cols, rows, square}``, as
        :func:`pickplace.calibration.stereo_io.write_stereo_calibration` writes it), the square sizes must
        agree to 0.5 %: the baseline, so every triangulated distance, is in the unit of that square.
    stereo_name : str
        The stereo file's name for the message.

    Raises
    ------
    InputError
        Naming both files and both values.
    """
    sfile = _session_file(session, "session.yaml")
    m = workcell.marker
    if m is not None and (
        (m.cols, m.rows) != session.pattern or abs(m.square_m - session.square_m) > 1e-3 * session.square_m
    ):
        wfile = workcell.path or f"workcell {workcell.name}"
        raise InputError(
            f"{sfile}: board {session.cols}x{session.rows}, square {session.square_m:g} m, but {wfile} "
            f"has marker {m.cols}x{m.rows}, square {m.square_m:g} m — the session was recorded with "
            "another board: use the session's workcell or correct its marker section"
        )
    board = (rig.extra.get("board") if rig is not None else None) or {}
    sq = board.get("square") if isinstance(board, dict) else None
    if isinstance(sq, int | float) and sq > 0 and abs(sq - session.square_m) > 5e-3 * session.square_m:
        raise InputError(
            f"{stereo_name}: calibrated with square {sq:g} (board: square) but {sfile} records "
            f"square_m {session.square_m:g} m — the stereo baseline is in the unit of its square: "
            "recalibrate the stereo rig with the board's square size in metres"
        )


def check_session_joints(session: CaptureSession, robot: Robot) -> None:
    """Refuse joint values outside the robot's limits (or beyond 2 pi: degrees) in a session.

    Raises
    ------
    InputError
        Naming ``samples.csv``, the sample, the joint and its value, with "degrees? the file must hold
        radians".
    """
    names = list(session.joint_names)
    if sorted(names) != sorted(robot.joint_names):
        return  # reported by observations_from_session, with the robot to use
    perm = [names.index(n) for n in robot.joint_names]
    tol = 1e-6
    for k, smp in enumerate(session.samples):
        q = np.asarray(smp.q, dtype=float)[perm]
        for j, (v, lo, hi) in enumerate(zip(q, robot.lower, robot.upper, strict=True)):
            if v < lo - tol or v > hi + tol:
                raise InputError(
                    f"{_session_file(session, 'samples.csv')} (row {k + 1}, sample {smp.index}): joint "
                    f"{robot.joint_names[j]} = {v:g} is outside the limits [{lo:.4f}, {hi:.4f}] rad of "
                    f"robot {robot.name} — degrees? the file must hold radians"
                )


def check_session_convention(
    session: CaptureSession, d: _Data, setup: str = "eye_to_hand"
) -> list[dict[str, Any]]:
    """Refuse a pose session whose stated convention does not fit the board motions the camera saw.

    The recorded numbers of the usable samples are read under every convention of the same width
    (both units); the rotation angle and screw pitch of the relative motions between every pair of
    samples, invariant to the unknown hand-eye transform, are compared with those of the triangulated
    board poses (:func:`pickplace.calibration.pose_conventions.check_convention_fit`).

    Returns
    -------
    list of dict
        ``{name, rot_deg, pitch_mm}`` per candidate, best first (empty for a joint session).

    Raises
    ------
    InputError
        Naming ``samples.csv``, the stated convention and the one that fits.
    """
    from pickplace.calibration.pose_conventions import check_convention_fit

    if not session.has_poses:
        return []
    by_index = {s.index: s for s in session.samples}
    vals = np.stack([np.asarray(by_index[int(i)].pose, float) for i in d.index])
    fits = check_convention_fit(
        vals,
        session.pose_convention,
        board_poses_from_observations(d),
        _session_file(session, "samples.csv"),
        setup,
    )
    return [{"name": f.name, "rot_deg": round(f.rot_deg, 4), "pitch_mm": round(f.pitch_mm, 3)} for f in fits]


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


def _resolve_setup(setup: str | None, session: CaptureSession | None) -> str:
    """The setup asked for, checked against the one the session recorded."""
    recorded = getattr(session, "setup", None) if session is not None else None
    if setup is not None and setup not in SETUPS:
        raise InputError(f"`setup` {setup}: use {' or '.join(SETUPS)}")
    if setup is not None and recorded is not None and setup != recorded:
        raise InputError(
            f"{_session_file(session, 'session.yaml')}: the session was recorded {recorded}, "  # type: ignore[arg-type]
            f"not {setup} — give `setup` {recorded} (or record the session again)"
        )
    return setup or recorded or "eye-to-hand"


# ------------------------------------------------------------------------------------ entry point
def calibrate_handeye(
    data: CaptureSession | str | Path | Sequence[SampleObservation],
    rig: StereoRig | Camera | str | Path,
    workcell: Workcell,
    options: HandEyeOptions | None = None,
    T_tool_board: ArrayLike | None = None,
    *,
    setup: str | None = None,
    board_points: ArrayLike | None = None,
) -> HandEyeResult:
    """Estimate the camera's pose from a capture session or per-sample observations.

    Eye-to-hand (a fixed camera watching the board on the tool) gives ``T_base_cam`` and the mount
    ``T_tool_board``; eye-in-hand (the camera on the tool watching a fixed board) gives ``T_tool_cam``
    and the board's pose ``T_base_board`` (always estimated) — the same equations with the robot poses
    inverted (:class:`_Data`). One camera (``rig`` a :class:`~pickplace.camera.Camera`) or two.

    Parameters
    ----------
    data : CaptureSession, path or sequence of SampleObservation
        A session (its images are searched for the board) or observations made elsewhere (mono:
        ``uv_right`` None).
    rig : StereoRig, Camera or path
        The calibrated stereo rig, or one camera (mono), or its ``stereo.yaml`` / ``camera.yaml``
        (then named in messages).
    workcell : Workcell
        Gives the robot (FK, tool frame) and, eye-to-hand, the marker (board geometry, nominal mount).
    options : HandEyeOptions, optional
    T_tool_board : array-like, shape (4, 4), optional
        The mount, overriding the workcell's (a start value only when ``options.estimate_mount``);
        eye-in-hand: unused (the board's pose is estimated).
    setup : str, optional
        ``eye-to-hand`` or ``eye-in-hand`` (:data:`SETUPS`); default the session's, else eye-to-hand. A
        session recorded in another setup is refused.
    board_points : array-like, shape (N, 3), optional
        The board corners in the board frame (default: the session's board, else the marker's).

    Returns
    -------
    HandEyeResult

    Raises
    ------
    InputError
        No usable sample, fewer than ``options.min_samples``, degenerate rotations, images of another
        size than the stereo file, joint names that do not match the robot; for a session also a board
        that differs from the workcell's marker or a square size that differs from the stereo file's
        (:func:`check_session_board`), joints outside the robot's limits (:func:`check_session_joints`).
    CheckFailed
        The result's own residuals or conditioning say it is wrong (``HandEyeOptions.gate_*``), unless
        ``options.force``.
    """
    from pickplace.calibration.board import board_points as grid_points
    from pickplace.calibration.session import read_session

    opts = options or HandEyeOptions()
    cams, stereo_name = _load_cameras(rig)
    rig = cams.rig if cams.rig is not None else cams.cam  # type: ignore[assignment]
    session = None
    if isinstance(data, str | Path) or hasattr(data, "samples"):
        session = read_session(data) if isinstance(data, str | Path) else data
    setup = _resolve_setup(setup, session)
    marker = workcell.marker
    if marker is None and setup == "eye-to-hand":
        raise InputError(f"workcell {workcell.name}: no 'marker' section (board size and mount needed)")
    if setup == "eye-in-hand":
        # the board's pose in the base is unknown: estimated jointly (its start from the closed form)
        opts = dataclasses.replace(opts, estimate_mount=True)
    robot = workcell.robot
    T_tb_default = marker.T_tool_board if marker is not None and setup == "eye-to-hand" else np.eye(4)
    T_tb_given = np.asarray(T_tb_default if T_tool_board is None else T_tool_board, dtype=float)
    if T_tb_given.shape != (4, 4):
        raise InputError("T_tool_board must be a 4x4 matrix")
    kin_note = None
    if session is not None:
        # the session's own facts, checked before the (slow) detection
        if setup == "eye-to-hand":
            check_session_board(session, workcell, cams.rig, stereo_name)
        if session.has_joints and sorted(session.joint_names) == sorted(robot.joint_names):
            check_session_joints(session, robot)
        elif session.has_poses and session.has_joints:
            kin_note = (
                f"the session's joints {list(session.joint_names)} are not those of robot {robot.name}: "
                "no kinematics check (pass the robot they belong to)"
            )
        sess_camera = getattr(session, "camera", "stereo")
        if sess_camera != cams.kind:
            need = "its stereo.yaml" if sess_camera == "stereo" else "its camera.yaml (calibrate camera)"
            raise InputError(
                f"{_session_file(session, 'session.yaml')}: a {sess_camera} session, but {stereo_name} "
                f"is a {cams.kind} calibration — give {need}"
            )
        pattern, obj = session.pattern, grid_points(session.pattern, session.square_m)
        obs = observations_from_session(
            session,
            cams.rig if cams.rig is not None else cams.cam,
            pattern,
            robot.joint_names,  # type: ignore[arg-type]
        )
    else:
        obs = list(data)
        if board_points is None and marker is None:
            raise InputError("observations without a board: give `board_points` or a workcell marker")
        obj = marker.object_points() if board_points is None else np.asarray(board_points, float)  # type: ignore[union-attr]
        pattern = (marker.cols, marker.rows) if marker is not None and board_points is None else None
    if board_points is not None:
        obj = np.asarray(board_points, dtype=float).reshape(-1, 3)
    rejected: list[tuple[int, str]] = []
    d_all = _stack(obs, cams, robot, obj, rejected, opts.tool_poses, setup)
    rig = cams  # type: ignore[assignment]  # the fit's functions take the cameras of the setup
    convention_fits = (
        check_session_convention(session, d_all, setup.replace("-", "_"))
        if session is not None and session.has_poses and opts.check_convention and len(d_all) >= 3
        else []
    )
    need = max(3, opts.min_samples)
    if len(d_all) < need:
        raise InputError(
            f"only {len(d_all)} usable samples (need at least {need}; {_reasons(rejected)}) "
            "— capture more poses with the board visible in both images"
        )
    spread, second = _rotation_spread(d_all.T_base_tool)
    if spread < opts.min_rotation_spread_deg or (
        opts.estimate_mount and second < opts.min_rotation_spread_deg / 4
    ):
        raise InputError(
            f"degenerate samples: the tool rotations span only {spread:.1f} deg (second axis "
            f"{second:.1f} deg) — T_base_cam is ill-determined; re-capture with the board "
            "tilted +-20-40 deg about different axes (pickplace calibrate plan-poses)"
        )

    # robust: RANSAC over samples, then residual-based rejection on the refined fit; an asymmetric
    # board's detected corner order may start at either end of the grid (detectors and printed
    # layouts differ): both orders are tried and the consistent one is kept
    starts = [(False, d_all)]
    # eye-in-hand: the board's frame only moves T_base_board, the camera's pose does not depend on it
    if (
        setup == "eye-to-hand"
        and pattern is not None
        and (pattern[0] + pattern[1]) % 2 == 1
        and opts.try_reversed_order
    ):
        starts.append((True, d_all.reversed()))
    best = None
    for rev, d_try in starts:
        inl_t = _ransac(rig, d_try, T_tb_given, opts)
        n_ransac = int(inl_t.sum())
        if inl_t.sum() < need:
            inl_t = np.ones(len(d_try), bool)
        fit_t = _fit(rig, d_try.sub(inl_t), T_tb_given, opts)
        score = float(np.median(_per_sample_px(rig, fit_t.T_base_cam, fit_t.T_tool_board, d_try)))
        # equal fits (estimated mount): the order whose mount is nearer the given one (pose distance,
        # rotation weighted by a 0.1 m lever), i.e. the given mount says where the board origin is
        mount_dist = float(
            np.linalg.norm(fit_t.T_tool_board[:3, 3] - T_tb_given[:3, 3])
            + 0.1 * np.radians(rotation_error_deg(fit_t.T_tool_board, T_tb_given))
        )
        key = (
            round(score / max(opts.corner_sigma_px, 1e-3), 0) if score > 2 * opts.corner_sigma_px else 0,
            mount_dist,
        )
        if best is None or key < best[0]:
            best = (key, rev, d_try, inl_t, fit_t, n_ransac)
    _, reversed_order, d_all, inl, fit, n_ransac = best
    for _ in range(6):
        e = _per_sample_px(rig, fit.T_base_cam, fit.T_tool_board, d_all)
        med = float(np.median(e[inl]))
        mad = float(np.median(np.abs(e[inl] - med)))
        thr = max(opts.reject_floor_px, med + opts.reject_k * 1.4826 * mad)
        new = e <= thr
        if new.sum() < need:
            break
        if np.array_equal(new, inl):
            break
        inl = new
        fit = _fit(rig, d_all.sub(inl), T_tb_given, opts, start=(fit.T_base_cam, fit.T_tool_board))
    d = d_all.sub(inl)
    if len(d) < need:
        raise InputError(
            f"only {len(d)} consistent samples (need {need}) — the samples disagree; check "
            "the pairing of images and joints and that the board did not move on the tool"
        )
    fit = _fit(rig, d, T_tb_given, opts, want_cov=True, start=(fit.T_base_cam, fit.T_tool_board))
    e_px = _per_sample_px(rig, fit.T_base_cam, fit.T_tool_board, d_all)
    e_mm = _per_sample_mm(fit.T_base_cam, fit.T_tool_board, d_all)
    for k in np.flatnonzero(~inl):
        rejected.append(
            (
                int(d_all.index[k]),
                f"residual {e_mm[k]:.1f} mm / {e_px[k]:.1f} px — probably mispaired or moved",
            )
        )
    rejected.sort()

    loo_px = np.full(len(d_all), np.nan)
    loo_mm = np.full(len(d_all), np.nan)
    if opts.leave_one_out and len(d) > need:
        pos = np.flatnonzero(inl)
        for j, k in enumerate(pos):
            m = np.ones(len(d), bool)
            m[j] = False
            f = _fit(rig, d.sub(m), T_tb_given, opts, start=(fit.T_base_cam, fit.T_tool_board))
            one = d_all.sub(np.array([k]))
            loo_px[k] = _per_sample_px(rig, f.T_base_cam, f.T_tool_board, one)[0]
            loo_mm[k] = _per_sample_mm(f.T_base_cam, f.T_tool_board, one)[0]

    samples = []
    for k in range(len(d_all)):
        samples.append(
            {
                "index": int(d_all.index[k]),
                "used": bool(inl[k]),
                "residual_mm": round(float(e_mm[k]), 4),
                "residual_px": round(float(e_px[k]), 4),
                "loo_mm": None if np.isnan(loo_mm[k]) else round(float(loo_mm[k]), 4),
                "loo_px": None if np.isnan(loo_px[k]) else round(float(loo_px[k]), 4),
            }
        )
    u = inl

    def rms(a: NDArray) -> float:
        return float(round(np.sqrt(np.mean(a**2)), 5)) if a.size else float("nan")

    stats = {
        "n_used": int(u.sum()),
        "n_usable": len(d_all),
        "ransac_inliers": n_ransac,
        "n_rejected": len(rejected),
        "rms_px": rms(e_px[u]),
        "median_px": float(round(np.median(e_px[u]), 5)),
        "max_px": float(round(e_px[u].max(), 5)),
        "rms_mm": rms(e_mm[u]),
        "median_mm": float(round(np.median(e_mm[u]), 5)),
        "max_mm": float(round(e_mm[u].max(), 5)),
        "reprojection_sigma_px": round(fit.sigma_px, 5),
        "rotation_spread_deg": round(spread, 3),
        "corner_order": (
            "reversed: the detector's first corner is the board frame's last — its board "
            "origin convention differs from the mount's"
            if reversed_order
            else "as detected"
        ),
    }
    if np.any(~np.isnan(loo_px)):
        stats["loo_rms_px"] = rms(loo_px[~np.isnan(loo_px)])
        stats["loo_rms_mm"] = rms(loo_mm[~np.isnan(loo_mm)])
    used_idx = set(int(i) for i in d.index)
    stats["tool_poses"] = (
        "recorded tool poses"
        if any(o.T_base_tool is not None for o in obs) and opts.tool_poses == "recorded"
        else "FK of the joints"
    )
    if session is not None and session.has_poses:
        stats["pose_convention"] = session.pose_convention
        stats["pose_convention_fits"] = convention_fits
    stats["kinematics_check"] = kinematics_check(
        [o for o in obs if o.index in used_idx], robot if kin_note is None else None, kin_note
    )

    alts: dict[str, dict[str, Any]] = {}

    def alt(name: str, Tbc: NDArray, Ttb: NDArray | None) -> None:
        dm, dd = _diff(Tbc, fit.T_base_cam)
        rec: dict[str, Any] = {
            "T_base_cam": Tbc,
            "T_tool_board": Ttb,
            "d_mm": round(dm, 5),
            "d_deg": round(dd, 6),
        }
        if Ttb is not None:
            rec["rms_px"] = rms(_per_sample_px(rig, Tbc, Ttb, d))
            rec["rms_mm"] = rms(_per_sample_mm(Tbc, Ttb, d))
        alts[name] = rec

    T_mount_for_svd = fit.T_tool_board if opts.estimate_mount else T_tb_given
    alt("svd_corners", _svd_known_mount(d, T_mount_for_svd), T_mount_for_svd)
    alt("svd_centroids", _svd_known_mount(d, T_mount_for_svd, centroids=True), T_mount_for_svd)
    if opts.estimate_mount:
        Tbc, Ttb = _closed_form(d, None)
        alt("closed_form_shah_triangulated", Tbc, Ttb)
    else:
        # is the given mount consistent with the data? refit with the mount free and compare
        free = _refine(rig, d, fit.T_base_cam, T_tb_given, "free", opts, want_cov=True)
        alt("refined_mount_estimated", free.T_base_cam, free.T_tool_board)
        um = _uncertainty(free.cov, True)
        dm_mm, dm_deg = _diff(free.T_tool_board, T_tb_given)
        off = bool(um) and (
            dm_mm > 3 * um["mount_t_mm_norm"] + 0.05 or dm_deg > 3 * um["mount_rot_deg_norm"] + 0.005
        )
        stats["mount_check"] = {
            "estimated_minus_given_mm": round(dm_mm, 4),
            "estimated_minus_given_deg": round(dm_deg, 5),
            "sigma_mm": um.get("mount_t_mm_norm"),
            "sigma_deg": um.get("mount_rot_deg_norm"),
            "given_mount_inconsistent": off,
        }
    if opts.compare_opencv:
        for name, sol in _opencv_solutions(rig, d).items():
            if isinstance(sol, str):
                alts[name] = {"T_base_cam": None, "T_tool_board": None, "failed": sol}
            else:
                alt(name, *sol)

    uncertainty = _uncertainty(fit.cov, fit.cov is not None and fit.cov.shape[0] == 12)
    failed = _gate(stats, uncertainty, opts)
    if failed:
        if not opts.force:
            raise CheckFailed(
                "hand-eye result refused: " + "; ".join(failed) + " — check the pairing of images and "
                "joints, the stereo file (square size, calibration of this rig) and the board size; "
                "force=True keeps the result"
            )
        stats["checks_failed"] = failed
    if opts.estimate_mount:
        method = "AX=ZB (Shah, triangulated board poses) + reprojection refinement of T_base_cam and mount"
    elif opts.mount_prior_sigma_m is not None or opts.mount_prior_sigma_deg is not None:
        method = "SVD registration of corners + reprojection refinement (mount with a prior)"
    else:
        method = "SVD registration of corners + reprojection refinement of T_base_cam (mount fixed)"
    if setup == "eye-in-hand":
        method = method.replace("T_base_cam and mount", "T_tool_cam and T_base_board")
    method = f"{setup}, {cams.kind}: {method}"
    return HandEyeResult(
        T_base_cam=fit.T_base_cam,
        T_tool_board=fit.T_tool_board,
        method=method,
        mount_estimated=bool(opts.estimate_mount or method.endswith("prior)")),
        used=tuple(int(i) for i in d.index),
        rejected=tuple(rejected),
        samples=tuple(samples),
        stats=stats,
        uncertainty=uncertainty,
        alternatives=alts,
        setup=setup,
        camera=cams.kind,
    )
