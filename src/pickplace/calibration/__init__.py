"""Calibration: chessboard detection, stereo calibration, triangulation, capture sessions, hand-eye.

``board`` finds chessboards (and makes left/right corner order agree), ``stereo`` calibrates a stereo
pair into ``stereo.yaml``, ``triangulate`` turns pixel pairs into 3D points in the left camera frame,
``session`` reads and writes capture sessions, ``handeye`` estimates ``T_base_cam`` (eye-to-hand) from
a session, ``poses`` plans calibration poses, ``collect`` appends samples from a rig, ``pose_import``
reads pose pairs written by other hand-eye tools.
"""

from pickplace.calibration.board import BoardDetection, detect_board, find_board_pattern
from pickplace.calibration.handeye import HandEyeOptions, HandEyeResult, calibrate_handeye, read_handeye
from pickplace.calibration.poses import plan_calibration_poses
from pickplace.calibration.session import CaptureSession, Sample, read_session, write_session
from pickplace.calibration.stereo import (
    StereoCalibOptions,
    StereoCalibration,
    calibrate_stereo,
    find_image_pairs,
    write_stereo_calibration,
)
from pickplace.calibration.triangulate import reprojection_errors, triangulate, triangulate_rectified

__all__ = [
    "BoardDetection",
    "detect_board",
    "find_board_pattern",
    "StereoCalibOptions",
    "StereoCalibration",
    "calibrate_stereo",
    "find_image_pairs",
    "write_stereo_calibration",
    "triangulate",
    "triangulate_rectified",
    "reprojection_errors",
    "CaptureSession",
    "Sample",
    "read_session",
    "write_session",
    "HandEyeOptions",
    "HandEyeResult",
    "calibrate_handeye",
    "read_handeye",
    "plan_calibration_poses",
]
