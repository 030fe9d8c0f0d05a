"""Stereo measurement of the tool and the target for the servo loop, in the left camera's frame.

- **Tool**: the chessboard on the tool (:func:`servo_marker`) is found in both images
  (:func:`pickplace.calibration.board.detect_board`, searched near where it was last seen), its corners
  triangulated (:func:`pickplace.calibration.triangulate.triangulate`) and the board's model fitted to
  them rigidly (:func:`pickplace.geometry.rigid_register`), then to the corners of both images by their
  reprojection error (:func:`pickplace.vision.refine.refine_pose_stereo`): ``T_cam_board``. The TCP is
  16 cm from the board, so the board's tilt error counts 16 cm over: the rigid fit of triangulated
  points weighs the depth error (9 times the lateral one at 1.1 m and a 12 cm baseline) like the
  lateral, and tilts the board by up to 0.3 deg (0.56 mm at the TCP); the reprojection fit keeps it
  under 0.05 deg (0.15 mm).
- **Table in the camera frame**: the arm's joints give the board's pose in the base frame by forward
  kinematics, so each tool measurement also gives the base frame, and the table known in it (the
  workcell's), in the camera frame: ``T_cam_base = T_cam_board @ inv(T_base_tool @ T_tool_board)``,
  averaged over the steps (:class:`TablePlane`). Unlike the calibration ``T_base_cam``, it comes from
  the same images as the tool's measurement.
- **Target**: the project's detector (:class:`pickplace.vision.detect.Detector`, the target only)
  gives ``T_cam_obj``, resting on that table: an untextured object (the can) is fitted with its axis
  along the table normal and its centre at its resting height, the detector given the table through
  the tool (not through ``T_base_cam``); a textured box's pose from its texture is put on the table
  (:func:`snap_to_table`: its top face slid along its line of sight, where stereo is weakest, onto its
  height above the table, its axis along the normal). The goal is a top grasp of it
  (:func:`pickplace.grasp.grasp_candidates`) backed off by a standoff along the tool's approach axis.

Both are reported in the base frame through the same ``T_base_cam`` (the calibration the measurer
believes). An error in it moves both alike, so the difference between them, which the loop drives to
zero, is free of it but for a turn of the difference by its rotation error (see ``docs/methods.md``,
"Visual servoing"). Nothing here uses the simulator's truth.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.calibration.board import BoardDetectOptions, detect_board
from pickplace.calibration.triangulate import triangulate
from pickplace.camera import StereoRig
from pickplace.errors import InputError
from pickplace.geometry import as_transform, invert, make_T, rigid_register, rotvec_to_R
from pickplace.workcell import Marker, ObjectSpec, Workcell

_ROI_OPTIONS = BoardDetectOptions(use_sb=False)

__all__ = [
    "TABLE_SOURCES",
    "servo_marker",
    "perturb_transform",
    "mean_pose",
    "TablePlane",
    "snap_to_table",
    "ToolMeasurement",
    "StereoMeasurer",
    "pose_error",
]

TABLE_SOURCES: tuple[str, ...] = ("tool", "calibration")
"""Where :class:`StereoMeasurer` takes the table plane in the camera frame from: the tool's board and
the arm's kinematics (``tool``), or ``T_base_cam`` (``calibration``: the detector's own way, which lets
the calibration error into the target's measurement)."""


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


def mean_pose(Ts: list[NDArray]) -> NDArray[np.float64]:
    """Mean of poses (4, 4): mean translation, chordal mean rotation (SVD projection of the mean matrix)."""
    R = np.mean([T[:3, :3] for T in Ts], axis=0)
    U, _, Vt = np.linalg.svd(R)
    Rm = U @ np.diag([1.0, 1.0, np.linalg.det(U @ Vt)]) @ Vt
    return make_T(Rm, np.mean([T[:3, 3] for T in Ts], axis=0))


@dataclass(frozen=True)
class TablePlane:
    """The table's top face in the left camera frame.

    Attributes
    ----------
    normal_cam : ndarray, shape (3,)
        Unit normal, pointing up (away from the table).
    point_cam : ndarray, shape (3,)
        A point of the top face.
    """

    normal_cam: NDArray[np.float64]
    point_cam: NDArray[np.float64]

    @classmethod
    def from_base(cls, T_cam_base: ArrayLike, workcell: Workcell) -> TablePlane:
        """The workcell's table (known in the base frame) seen through ``T_cam_base`` (4, 4)."""
        from pickplace.vision.detect_silhouette import table_frame

        n_base, z_top = table_frame(workcell)
        if z_top is None:
            raise InputError(f"workcell {workcell.name}: no 'table' section (the objects' resting plane)")
        T = as_transform(T_cam_base, "T_cam_base")
        return cls(T[:3, :3] @ n_base, T[:3, :3] @ (n_base * z_top) + T[:3, 3])

    def height(self, p_cam: ArrayLike) -> NDArray[np.float64]:
        """Signed heights (N,) of camera-frame points (N, 3) above the table."""
        p = np.asarray(p_cam, float).reshape(-1, 3)
        return (p - self.point_cam) @ self.normal_cam


def snap_to_table(
    T_cam_obj: ArrayLike, spec: ObjectSpec, plane: TablePlane, max_offset_m: float
) -> NDArray[np.float64] | None:
    """A box's pose put on the table: its z axis turned onto the table normal (the least rotation) and
    its top face's centre moved along the left camera's ray through it (the direction stereo resolves
    worst) to the box's height above the table.

    Parameters
    ----------
    T_cam_obj : array-like, shape (4, 4)
        The measured pose (object frame: centre, z up).
    spec : ObjectSpec
        A box.
    plane : TablePlane
    max_offset_m : float
        None when the measured top face is farther than this from its resting height, or the axis more
        than 10 deg from the normal (the box does not rest on the table: keep the measurement).

    Returns
    -------
    ndarray, shape (4, 4) or None
    """
    T = as_transform(T_cam_obj, "T_cam_obj")
    h = float(spec.size[2])
    n = plane.normal_cam
    z = T[:3, 2]
    top = T[:3, 3] + z * h / 2
    if abs(float(plane.height(top)[0]) - h) > max_offset_m or float(z @ n) < np.cos(np.radians(10.0)):
        return None
    c = np.cross(z, n)
    s = float(np.linalg.norm(c))
    R = T[:3, :3] if s < 1e-12 else rotvec_to_R(c / s * np.arctan2(s, float(z @ n))) @ T[:3, :3]
    # top' = t * top on the ray, with (top' - point) . n = h
    top = top * (float(plane.point_cam @ n) + h) / float(top @ n)
    return make_T(R, top - n * h / 2)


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
        RMS distance of the triangulated corners to the fitted board.
    reproj_px : float
        RMS reprojection error of the fitted board's corners (worse image).
    T_cam_base : ndarray, shape (4, 4) or None
        The base frame in the camera frame through this measurement and the arm's kinematics (None when
        the arm's tool pose was not given).
    """

    T_base_tool: NDArray[np.float64]
    T_cam_board: NDArray[np.float64]
    rms_m: float
    reproj_px: float = float("nan")
    T_cam_base: NDArray[np.float64] | None = None


class StereoMeasurer:
    """Measures the tool (its board) and the target object in stereo pairs.

    Parameters
    ----------
    rig : StereoRig
        The rig that took the images (its size must match them).
    T_base_cam : array-like, shape (4, 4)
        The calibration the measurements are reported through (possibly wrong: see
        :func:`perturb_transform`).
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
    table_from : {"tool", "calibration"}
        Where the table plane in the camera frame comes from (:data:`TABLE_SOURCES`): the tool
        measurements given the arm's tool pose (:meth:`measure_tool`), averaged; or ``T_base_cam``
        (the detector as it is: no textured box is put on the table, since through a wrong calibration
        that would move it along its line of sight by 1.5 times the table's height error).
    snap_offset_m : float
        A textured box whose measured top face lies within this of its resting height is put on the
        table (:func:`snap_to_table`); the untextured fit's own limit is the detector's
        (``CheckOptions.max_height_error``).
    """

    def __init__(
        self,
        rig: StereoRig,
        T_base_cam: ArrayLike,
        workcell: Workcell,
        target: str,
        marker: Marker,
        roi_margin_px: float = 40.0,
        table_from: str = "tool",
        snap_offset_m: float = 0.01,
    ) -> None:
        from pickplace.vision.detect import Detector

        if table_from not in TABLE_SOURCES:
            raise InputError(f"`table_from` '{table_from}': use one of {', '.join(TABLE_SOURCES)}")
        self.rig = rig
        self.workcell = workcell
        self.T_base_cam = as_transform(T_base_cam, "T_base_cam")
        self.spec = workcell.object(target)
        self.marker = marker
        self.T_board_tool = invert(marker.T_tool_board)
        self.table_from = table_from
        self.snap_offset_m = float(snap_offset_m)
        self.textured = self.spec.texture is not None
        # the textured detector's table use is only an expected size; its pose is the texture's
        self.detector = Detector(rig, self.T_base_cam, workcell, [target])
        self.roi_margin_px = float(roi_margin_px)
        self._roi: list[tuple[int, int, int, int] | None] = [None, None]
        self._model = marker.object_points()
        self._T_cam_base: list[NDArray] = []
        if table_from == "calibration":
            self._T_cam_base.append(invert(self.T_base_cam))

    @property
    def table(self) -> TablePlane | None:
        """The table in the camera frame as now estimated (None before the first tool measurement)."""
        T = self.T_cam_base
        return None if T is None else TablePlane.from_base(T, self.workcell)

    @property
    def T_cam_base(self) -> NDArray[np.float64] | None:
        """The base frame in the camera frame the table is taken through (4, 4): the mean over the tool
        measurements so far (``table_from="tool"``) or ``inv(T_base_cam)``; None before any.
        """
        return mean_pose(self._T_cam_base) if self._T_cam_base else None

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

    def measure_tool(
        self, left: NDArray, right: NDArray, T_base_tool: ArrayLike | None = None
    ) -> ToolMeasurement | None:
        """The tool's pose from its board in a stereo pair; None when either image misses the board.

        Parameters
        ----------
        left, right : ndarray, shape (H, W, 3), uint8
        T_base_tool : array-like, shape (4, 4), optional
            The arm's tool pose by forward kinematics at the pair (joint readings): the measurement then
            also gives ``T_cam_base``, which the table estimate averages (``table_from="tool"``).
        """
        from pickplace.vision.refine import refine_pose_stereo

        cl = self._corners(left, 0)
        cr = self._corners(right, 1) if cl is not None else None
        if cl is None or cr is None:
            return None
        P = triangulate(self.rig, cl, cr)
        T0 = rigid_register(self._model, P)
        # the rigid fit weighs depth errors like lateral ones: the reprojection fit weighs each right
        T_cam_board, el, er = refine_pose_stereo(self.rig, T0, self._model, cl, cr)
        res = P - (self._model @ T_cam_board[:3, :3].T + T_cam_board[:3, 3])
        rms = float(np.sqrt(np.mean(np.sum(res * res, axis=1))))
        T_cam_base = None
        if T_base_tool is not None:
            T_base_board = as_transform(T_base_tool, "T_base_tool") @ self.marker.T_tool_board
            T_cam_base = T_cam_board @ invert(T_base_board)
            if self.table_from == "tool":
                self._T_cam_base.append(T_cam_base)
        return ToolMeasurement(
            self.T_base_cam @ T_cam_board @ self.T_board_tool, T_cam_board, rms, max(el, er), T_cam_base
        )

    def measure_target(self, left: NDArray, right: NDArray) -> NDArray[np.float64] | None:
        """``T_base_obj`` (4, 4) of the target, resting on the table as estimated (:attr:`table`);
        None when it is not found or there is no table estimate yet.
        """
        from pickplace.vision.detect import Detector

        plane = self.table
        if plane is None:
            return None
        if self.textured:
            d = self.detector.detect(left, right)[0]
            if not d.found:
                return None
            T_cam_obj = np.asarray(d.T_cam_obj, float)
            if self.spec.shape == "box" and self.table_from == "tool":
                snapped = snap_to_table(T_cam_obj, self.spec, plane, self.snap_offset_m)
                T_cam_obj = T_cam_obj if snapped is None else snapped
        else:
            # the detector's table prior (resting height, axis along the normal) in the camera frame as
            # estimated: a detector through the T_base_cam that puts the table there (cheap to build
            # for an untextured object)
            det = Detector(self.rig, invert(self.T_cam_base), self.workcell, [self.spec.name])
            d = det.detect(left, right)[0]
            if not d.found:
                return None
            T_cam_obj = np.asarray(d.T_cam_obj, float)
        return self.T_base_cam @ T_cam_obj
