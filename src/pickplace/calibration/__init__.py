"""Calibration: chessboards, stereo calibration, triangulation, capture sessions, hand-eye.

``board`` finds chessboards (and makes left/right corner order agree); ``stereo`` calibrates a stereo
pair into ``stereo.yaml`` and ``stereo_report`` writes its Markdown + PNG report; ``triangulate`` turns
pixel pairs into 3D points in the left camera frame; ``session`` reads and writes capture sessions,
``capture`` records board pairs from two cameras or videos, ``collect`` appends samples (image pair +
joints) from a rig; ``bag`` reads samples and tf pose pairs from ROS recordings, with ``tf`` as its
frame-tree lookup; ``poses`` plans calibration poses; ``handeye`` estimates ``T_base_cam``
(eye-to-hand) from a session and ``handeye_report`` writes its report; ``pose_import`` reads pose pairs
written by other hand-eye tools and calibrates from them (:func:`calibrate_from_pose_pairs`).

Every public name of these modules is re-exported here.
"""

from pickplace.calibration.bag import (
    BagOptions,
    BagPair,
    BagPlan,
    PosePairs,
    bag_image_pairs,
    bag_topics,
    decode_image,
    plan_bag_samples,
    pose_pairs_from_bag,
    read_tf,
    still_periods,
    write_pose_pairs_csv,
)
from pickplace.calibration.board import (
    BoardDetection,
    BoardDetectOptions,
    board_points,
    board_symmetric,
    consistent_pair_order,
    detect_board,
    draw_detection,
    find_board_pattern,
    grid_orders,
    load_gray,
)
from pickplace.calibration.capture import (
    CaptureOptions,
    CaptureRecord,
    CaptureResult,
    capture_stereo,
    open_source,
)
from pickplace.calibration.collect import (
    CollectResult,
    FramePair,
    camera_pairs,
    collect_samples,
    ensure_session,
    file_pairs,
    parse_joint_line,
)
from pickplace.calibration.handeye import (
    OPENCV_METHODS,
    HandEyeFile,
    HandEyeOptions,
    HandEyeResult,
    SampleObservation,
    board_poses_from_observations,
    calibrate_handeye,
    check_session_board,
    check_session_joints,
    observations_from_session,
    read_handeye,
)
from pickplace.calibration.handeye_report import (
    compare_to_truth,
    write_handeye_report,
)
from pickplace.calibration.pose_import import (
    PosePairOptions,
    calibrate_from_pose_pairs,
    read_pose_pairs,
)
from pickplace.calibration.poses import (
    PosePlan,
    PosePlanOptions,
    board_view_check,
    plan_calibration_poses,
    read_poses_csv,
    write_poses_csv,
)
from pickplace.calibration.session import (
    SAMPLE_COLUMNS,
    CaptureSession,
    Sample,
    append_sample,
    image_paths,
    read_session,
    write_session,
)
from pickplace.calibration.stereo import (
    IMAGE_EXTENSIONS,
    StereoCalibOptions,
    StereoCalibration,
    ViewRecord,
    calibrate_from_detections,
    calibrate_stereo,
    coverage_grid,
    find_image_pairs,
    ros_camera_info,
    square_sizes,
    write_stereo_calibration,
)
from pickplace.calibration.stereo_report import (
    rectified_row_errors,
    write_stereo_report,
)
from pickplace.calibration.tf import TfBuffer, TfEdge, normalize_frame
from pickplace.calibration.triangulate import (
    UNDISTORT_CRITERIA,
    correct_matches,
    epipolar_distances,
    reprojection_errors,
    triangulate,
    triangulate_rectified,
    undistort_pixels,
)

__all__ = [
    # board
    "BoardDetection",
    "BoardDetectOptions",
    "detect_board",
    "board_points",
    "board_symmetric",
    "grid_orders",
    "consistent_pair_order",
    "find_board_pattern",
    "load_gray",
    "draw_detection",
    # stereo
    "IMAGE_EXTENSIONS",
    "StereoCalibOptions",
    "ViewRecord",
    "StereoCalibration",
    "find_image_pairs",
    "calibrate_stereo",
    "calibrate_from_detections",
    "write_stereo_calibration",
    "ros_camera_info",
    "square_sizes",
    "coverage_grid",
    # stereo_report
    "write_stereo_report",
    "rectified_row_errors",
    # triangulate
    "UNDISTORT_CRITERIA",
    "undistort_pixels",
    "correct_matches",
    "triangulate",
    "triangulate_rectified",
    "reprojection_errors",
    "epipolar_distances",
    # session
    "Sample",
    "CaptureSession",
    "read_session",
    "write_session",
    "append_sample",
    "image_paths",
    "SAMPLE_COLUMNS",
    # capture
    "CaptureOptions",
    "CaptureRecord",
    "CaptureResult",
    "open_source",
    "capture_stereo",
    # collect
    "parse_joint_line",
    "CollectResult",
    "collect_samples",
    "ensure_session",
    "camera_pairs",
    "file_pairs",
    "FramePair",
    # poses
    "PosePlanOptions",
    "PosePlan",
    "plan_calibration_poses",
    "write_poses_csv",
    "read_poses_csv",
    "board_view_check",
    # handeye
    "HandEyeOptions",
    "SampleObservation",
    "HandEyeResult",
    "calibrate_handeye",
    "check_session_board",
    "check_session_joints",
    "observations_from_session",
    "read_handeye",
    "HandEyeFile",
    "board_poses_from_observations",
    "OPENCV_METHODS",
    # handeye_report
    "write_handeye_report",
    "compare_to_truth",
    # pose_import
    "PosePairOptions",
    "read_pose_pairs",
    "calibrate_from_pose_pairs",
    # bag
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
    # tf
    "TfBuffer",
    "TfEdge",
    "normalize_frame",
]
