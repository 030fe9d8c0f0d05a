"""Eye-to-hand calibration: ``T_base_cam`` (and the board mount ``T_tool_board``) from paired samples.

Each sample is one stereo pair of the chessboard on the robot's tool plus the robot's joints or the
tool pose its controller reported (a pose session, :mod:`pickplace.calibration.session`). The
estimation runs in stages:

1. Per sample: board corners in both images (a ChArUco board: the corners both identify, so a partly
   hidden board counts; fewer than six and the sample is rejected, named), triangulated in the left
   camera frame (one camera: the board pose by PnP); the recorded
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

The module holds the options, the result and its file, and the entry point; the pieces live beside it:
:mod:`~pickplace.calibration.handeye_model` (the cameras of a setup and the samples in the equations'
form), :mod:`~pickplace.calibration.handeye_solvers` (closed forms, OpenCV adapters, RANSAC, refinement)
and :mod:`~pickplace.calibration.handeye_session` (detection in a session and its checks).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.calibration.handeye_model import (
    MIN_CORNERS,
    SETUPS,
    _load_cameras,
    _per_sample_mm,
    _per_sample_px,
    _reasons,
    _stack,
    board_poses_from_observations,
)
from pickplace.calibration.handeye_session import (
    _resolve_setup,
    _session_file,
    check_session_board,
    check_session_convention,
    check_session_joints,
    kinematics_check,
    observations_from_session,
)
from pickplace.calibration.handeye_solvers import (
    OPENCV_METHODS,
    _closed_form,
    _diff,
    _fit,
    _opencv_solutions,
    _ransac,
    _refine,
    _rotation_spread,
    _svd_known_mount,
    _uncertainty,
)
from pickplace.camera import Camera, StereoRig
from pickplace.errors import CheckFailed, InputError
from pickplace.geometry import rotation_error_deg

if TYPE_CHECKING:
    from pickplace.calibration.session import CaptureSession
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
    "MIN_CORNERS",
]

#: Where ``T_base_tool`` comes from (:attr:`HandEyeOptions.tool_poses`).
TOOL_POSE_SOURCES = ("recorded", "fk")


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
    ids_left, ids_right : ndarray, shape (N,), int, optional
        Which board corners (indices into the board's object points) ``uv_left`` / ``uv_right`` are:
        a ChArUco board partly hidden gives a subset (a stereo sample then counts with the corners both
        images identify). None: every corner, in order (a chessboard).
    """

    index: int
    q: NDArray[np.float64]
    uv_left: NDArray[np.float64] | None
    uv_right: NDArray[np.float64] | None
    problem: str | None = None
    T_base_tool: NDArray[np.float64] | None = None
    ids_left: NDArray[np.intp] | None = None
    ids_right: NDArray[np.intp] | None = None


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


# ------------------------------------------------------------------------------------ internals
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
        spec = session.board_spec
        if spec.kind == "charuco":
            # corners identified by their markers: a partly hidden board counts, no order to guess
            pattern, obj, find = None, spec.object_points(), spec
        else:
            pattern, obj = session.pattern, grid_points(session.pattern, session.square_m)
            find = pattern
        obs = observations_from_session(
            session,
            cams.rig if cams.rig is not None else cams.cam,
            find,
            robot.joint_names,  # type: ignore[arg-type]
        )
    else:
        obs = list(data)
        if board_points is None and marker is None:
            raise InputError("observations without a board: give `board_points` or a workcell marker")
        obj = marker.object_points() if board_points is None else np.asarray(board_points, float)  # type: ignore[union-attr]
        chess = marker is not None and not marker.is_charuco and board_points is None
        pattern = (marker.cols, marker.rows) if chess else None  # type: ignore[union-attr]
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
