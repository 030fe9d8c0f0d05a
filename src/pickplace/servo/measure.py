"""Stereo measurement of the tool and the target in the robot base frame, for the servo loop.

- **Tool**: the chessboard on the tool (:func:`servo_marker`) is found in both images
  (:func:`pickplace.calibration.board.detect_board`, searched near where it was last seen), its corners
  triangulated (:func:`pickplace.calibration.triangulate.triangulate`) and the board's model fitted to
  them rigidly (:func:`pickplace.geometry.rigid_register`): ``T_cam_board``, hence
  ``T_base_tool = T_base_cam @ T_cam_board @ inv(T_tool_board)``.
- **Target**: the project's detector (:class:`pickplace.vision.detect.Detector`, the target object
  only) gives ``T_base_obj``; the goal is a top grasp of it (:func:`pickplace.grasp.grasp_candidates`)
  backed off by a standoff along the tool's approach axis.

Both go through the same ``T_base_cam`` (the calibration the measurer believes). An error in it moves
both measurements alike, so the difference between them, which the loop drives to zero, is nearly free
of it (see ``docs/methods.md``, "Visual servoing").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.calibration.board import BoardDetectOptions, detect_board
from pickplace.calibration.triangulate import triangulate
from pickplace.camera import StereoRig
from pickplace.geometry import as_transform, invert, make_T, rigid_register, rotvec_to_R
from pickplace.workcell import Marker, Workcell

_ROI_OPTIONS = BoardDetectOptions(use_sb=False)

__all__ = [
    "servo_marker",
    "perturb_transform",
    "ToolMeasurement",
    "StereoMeasurer",
    "pose_error",
]


def servo_marker(cols: int = 8, rows: int = 5, square_m: float = 0.02, height_m: float = 0.16) -> Marker:
    """The board the servo loop tracks: a plate on the tool, printed face looking back along the tool's
    -z (up when the tool points down, towards the fixed rig), centred on the tool axis ``height_m``
    behind the TCP (a collar between the flange and the gripper).

    The default pattern is the shipped workcell's calibration board (8x5 inner corners, 20 mm squares,
    a 10 mm margin); its mount there (at the TCP, facing along +z) would face the table at a grasp and
    sit where the object goes. At 1.1 m from the default rig this board gives the TCP to 0.1-0.4 mm
    (a 6x5 board of 15 mm squares: 0.1-0.65 mm; the board's tilt error times its 16 cm lever to the TCP
    dominates).
    """
    cx, cy = (cols - 1) * square_m / 2, (rows - 1) * square_m / 2
    return Marker(cols, rows, square_m, make_T(np.eye(3), [-cx, -cy, -height_m]), margin_m=0.01)


def perturb_transform(
    T: ArrayLike, trans_m: float, rot_rad: float, rng: np.random.Generator
) -> NDArray[np.float64]:
    """``T @ dT``: ``dT`` translates by ``trans_m`` and turns by ``rot_rad``, each along a random
    direction (uniform on the sphere), expressed in ``T``'s child frame (for ``T_base_cam``: the camera
    centre moves by ``trans_m``, the camera turns about its centre by ``rot_rad``).

    Parameters
    ----------
    T : array-like, shape (4, 4)
    trans_m, rot_rad : float
        Sizes of the error, >= 0.
    rng : numpy.random.Generator

    Returns
    -------
    ndarray, shape (4, 4)
    """
    T = as_transform(T, "T_base_cam")
    a, b = rng.standard_normal(3), rng.standard_normal(3)
    a /= np.linalg.norm(a)
    b /= np.linalg.norm(b)
    return T @ make_T(rotvec_to_R(b * rot_rad), a * trans_m)


def pose_error(T_tool: NDArray, T_goal: NDArray, axis_only: bool = False) -> NDArray[np.float64]:
    """The 6-vector error from the tool to the goal in the base frame: ``[p_goal - p_tool, rotvec]``.

    ``rotvec`` is the rotation (axis * angle, base frame) that takes the tool's orientation to the
    goal's; with ``axis_only`` only the tool's z axis must align (a grasp that leaves the turn about the
    approach axis free, a cylinder's top grasp).
    """
    ep = T_goal[:3, 3] - T_tool[:3, 3]
    if axis_only:
        zt, zg = T_tool[:3, 2], T_goal[:3, 2]
        c = np.cross(zt, zg)
        s = float(np.linalg.norm(c))
        ang = float(np.arctan2(s, float(zt @ zg)))
        er = c / s * ang if s > 1e-12 else np.zeros(3)
    else:
        import cv2

        R = T_goal[:3, :3] @ T_tool[:3, :3].T
        er = cv2.Rodrigues(R)[0].reshape(3)
    return np.concatenate([ep, er])


@dataclass(frozen=True)
class ToolMeasurement:
    """The tool's pose measured through its board.

    Attributes
    ----------
    T_base_tool : ndarray, shape (4, 4)
        Through the measurer's ``T_base_cam``.
    T_cam_board : ndarray, shape (4, 4)
        The fitted board pose in the left camera frame.
    rms_m : float
        RMS distance of the triangulated corners to the fitted board model.
    """

    T_base_tool: NDArray[np.float64]
    T_cam_board: NDArray[np.float64]
    rms_m: float


class StereoMeasurer:
    """Measures the tool (its board) and the target object in stereo pairs.

    Parameters
    ----------
    rig : StereoRig
        The rig that took the images (its size must match them).
    T_base_cam : array-like, shape (4, 4)
        The calibration the measurements go through (possibly wrong: see :func:`perturb_transform`).
    workcell : Workcell
        Objects (the detector's models) and the table.
    target : str
        Name of the target object.
    marker : Marker
        The board on the tool (:func:`servo_marker`).
    roi_margin_px : float
        The board is searched within this margin (plus half its size) around where it was last seen,
        by OpenCV's classic detector (6 ms against 110 ms for SB on a 1280x720 pair's crops); in the
        whole image by SB when that fails or at the first step.
    """

    def __init__(
        self,
        rig: StereoRig,
        T_base_cam: ArrayLike,
        workcell: Workcell,
        target: str,
        marker: Marker,
        roi_margin_px: float = 40.0,
    ) -> None:
        from pickplace.vision.detect import Detector

        self.rig = rig
        self.T_base_cam = as_transform(T_base_cam, "T_base_cam")
        self.spec = workcell.object(target)
        self.marker = marker
        self.T_board_tool = invert(marker.T_tool_board)
        self.detector = Detector(rig, self.T_base_cam, workcell, [target])
        self.roi_margin_px = float(roi_margin_px)
        self._roi: list[tuple[int, int, int, int] | None] = [None, None]
        self._model = marker.object_points()

    def _corners(self, image: NDArray, k: int) -> NDArray[np.float64] | None:
        pattern = (self.marker.cols, self.marker.rows)
        roi = self._roi[k]
        det = None
        if roi is not None:
            x0, y0, x1, y1 = roi
            # near the last sighting the classic detector is enough and 20x faster than SB
            det = detect_board(image[y0:y1, x0:x1], pattern, _ROI_OPTIONS)
            if det is not None:
                c = det.corners + [x0, y0]
        if det is None:
            det = detect_board(image, pattern)
            if det is None:
                self._roi[k] = None
                return None
            c = det.corners
        h, w = image.shape[:2]
        lo, hi = c.min(axis=0), c.max(axis=0)
        m = self.roi_margin_px + 0.5 * float(np.max(hi - lo))
        self._roi[k] = (
            max(0, int(lo[0] - m)),
            max(0, int(lo[1] - m)),
            min(w, int(hi[0] + m) + 1),
            min(h, int(hi[1] + m) + 1),
        )
        return c

    def measure_tool(self, left: NDArray, right: NDArray) -> ToolMeasurement | None:
        """The tool's pose from its board in a stereo pair; None when either image misses the board."""
        cl = self._corners(left, 0)
        cr = self._corners(right, 1) if cl is not None else None
        if cl is None or cr is None:
            return None
        P = triangulate(self.rig, cl, cr)
        T_cam_board = rigid_register(self._model, P)
        res = P - (self._model @ T_cam_board[:3, :3].T + T_cam_board[:3, 3])
        rms = float(np.sqrt(np.mean(np.sum(res * res, axis=1))))
        return ToolMeasurement(self.T_base_cam @ T_cam_board @ self.T_board_tool, T_cam_board, rms)

    def measure_target(self, left: NDArray, right: NDArray) -> NDArray[np.float64] | None:
        """``T_base_obj`` (4, 4) of the target from the detector; None when it is not found."""
        d = self.detector.detect(left, right)[0]
        return None if not d.found else np.asarray(d.T_base_obj, float)
