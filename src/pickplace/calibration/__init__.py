"""Calibration: chessboards, stereo calibration, triangulation, capture sessions, hand-eye.

``board`` finds chessboards (and makes left/right corner order agree); ``board_spec`` names boards
(chessboard or ChArUco, ``--board`` strings) and finds their corners, partly hidden ChArUco boards
included; ``images`` lists and pairs image files; ``checks`` holds the checks the camera calibrations
share (outlier views, coverage, view diversity, square size); ``mono`` calibrates one camera (pinhole
with 5 or 8 coefficients, or fisheye) into ``camera.yaml`` and ``mono_report`` writes its report;
``stereo`` (with ``stereo_io``; ``stereo_charuco`` for ChArUco pairs) calibrates a stereo pair into
``stereo.yaml`` and ``stereo_report`` writes its Markdown + PNG report; ``triangulate`` turns pixel pairs
into 3D points in the left camera frame; ``session`` reads and writes capture sessions, ``capture``
records board pairs from two cameras or videos, ``collect`` appends samples (image pair + joints or tool
pose) from a rig; ``pose_conventions`` parses and formats the tool poses controllers print (and finds a
wrongly stated convention), ``session_import`` makes a pose session of a folder of images plus poses
files; ``bag`` reads samples and tf pose pairs from ROS recordings, with ``tf`` as its frame-tree lookup;
``poses`` plans calibration poses; ``handeye`` estimates ``T_base_cam`` (eye-to-hand) from a session and
``handeye_report`` writes its report; ``pose_import`` reads pose pairs written by other hand-eye tools
and calibrates from them (:func:`calibrate_from_pose_pairs`); ``verify`` checks a calibration on a
validation session (board seen vs predicted, mm and deg apart).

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
from pickplace.calibration.board_spec import (
    ARUCO_DICTIONARIES,
    BoardPoints,
    BoardSpec,
    detect_board_points,
    parse_board_spec,
)
from pickplace.calibration.capture import (
    CaptureOptions,
    CaptureRecord,
    CaptureResult,
    capture_stereo,
    open_source,
)
from pickplace.calibration.checks import (
    coverage_grid,
    reject_outlier_views,
    similarity_scale,
    square_sizes,
    view_diversity,
)
from pickplace.calibration.collect import (
    CollectResult,
    FramePair,
    camera_pairs,
    collect_samples,
    ensure_session,
    file_pairs,
    parse_joint_line,
    parse_pose_line,
    session_board_found,
)
from pickplace.calibration.handeye import (
    MIN_CORNERS,
    OPENCV_METHODS,
    SETUPS,
    TOOL_POSE_SOURCES,
    HandEyeFile,
    HandEyeOptions,
    HandEyeResult,
    SampleObservation,
    board_poses_from_observations,
    calibrate_handeye,
    check_session_board,
    check_session_convention,
    check_session_joints,
    kinematics_check,
    observations_from_session,
    read_handeye,
)
from pickplace.calibration.handeye_report import (
    compare_to_truth,
    write_handeye_report,
)
from pickplace.calibration.images import (
    IMAGE_EXTENSIONS,
    as_pairs,
    find_image_pairs,
    list_images,
    load_image_pairs,
    natural_key,
    pair_name,
)
from pickplace.calibration.mono import (
    DISTORTION_MODELS,
    MonoCalibOptions,
    MonoCalibration,
    MonoView,
    calibrate_camera,
    calibrate_from_points,
    find_images,
    project_points,
    ros_mono_camera_info,
    write_camera_calibration,
)
from pickplace.calibration.mono_report import corner_residuals, write_camera_report
from pickplace.calibration.pose_conventions import (
    ALIASES,
    CANONICAL,
    CONVENTIONS,
    ConventionFit,
    PoseConvention,
    best_convention,
    check_convention_fit,
    check_pose_values,
    format_pose,
    get_convention,
    motion_consistency,
    motion_invariants,
    parse_pose,
    parse_poses,
    reinterpret_candidates,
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
    SAMPLE_COLUMNS_MONO,
    SESSION_CAMERAS,
    SESSION_SETUPS,
    CaptureSession,
    Sample,
    append_sample,
    image_paths,
    read_session,
    write_session,
)
from pickplace.calibration.session_import import (
    IMAGE_SUFFIXES,
    import_pose_session,
    read_pose_file,
    read_poses,
    stereo_image_lists,
)
from pickplace.calibration.stereo import (
    StereoCalibOptions,
    StereoCalibration,
    ViewRecord,
    calibrate_from_detections,
    calibrate_stereo,
    stereo_calibrate,
)
from pickplace.calibration.stereo_charuco import calibrate_stereo_board, calibrate_stereo_from_points
from pickplace.calibration.stereo_io import fs_safe, ros_camera_info, write_stereo_calibration
from pickplace.calibration.stereo_report import (
    rectified_row_errors,
    write_stereo_report,
)
from pickplace.calibration.tf import TfBuffer, TfEdge, frame_pair, normalize_frame
from pickplace.calibration.triangulate import (
    UNDISTORT_CRITERIA,
    correct_matches,
    epipolar_distances,
    reprojection_errors,
    triangulate,
    triangulate_ideal,
    triangulate_rectified,
    undistort_pixels,
)
from pickplace.calibration.verify import VerifyOptions, VerifyResult, verify_handeye, write_verify_report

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
    # board_spec
    "BoardSpec",
    "BoardPoints",
    "parse_board_spec",
    "detect_board_points",
    "ARUCO_DICTIONARIES",
    # mono
    "DISTORTION_MODELS",
    "MonoCalibOptions",
    "MonoView",
    "MonoCalibration",
    "calibrate_camera",
    "calibrate_from_points",
    "find_images",
    "project_points",
    "ros_mono_camera_info",
    "write_camera_calibration",
    # mono_report
    "write_camera_report",
    "corner_residuals",
    # images
    "IMAGE_EXTENSIONS",
    "natural_key",
    "list_images",
    "find_image_pairs",
    "pair_name",
    "as_pairs",
    "load_image_pairs",
    # checks
    "reject_outlier_views",
    "coverage_grid",
    "view_diversity",
    "square_sizes",
    "similarity_scale",
    # stereo
    "StereoCalibOptions",
    "ViewRecord",
    "StereoCalibration",
    "calibrate_stereo",
    "calibrate_from_detections",
    "stereo_calibrate",
    # stereo_charuco
    "calibrate_stereo_board",
    "calibrate_stereo_from_points",
    # stereo_io
    "write_stereo_calibration",
    "ros_camera_info",
    "fs_safe",
    # stereo_report
    "write_stereo_report",
    "rectified_row_errors",
    # triangulate
    "UNDISTORT_CRITERIA",
    "undistort_pixels",
    "correct_matches",
    "triangulate",
    "triangulate_ideal",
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
    "SAMPLE_COLUMNS_MONO",
    "SESSION_SETUPS",
    "SESSION_CAMERAS",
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
    "session_board_found",
    "parse_pose_line",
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
    "check_session_convention",
    "kinematics_check",
    "TOOL_POSE_SOURCES",
    "observations_from_session",
    "read_handeye",
    "HandEyeFile",
    "board_poses_from_observations",
    "OPENCV_METHODS",
    "SETUPS",
    "MIN_CORNERS",
    # handeye_report
    "write_handeye_report",
    "compare_to_truth",
    # verify
    "VerifyOptions",
    "VerifyResult",
    "verify_handeye",
    "write_verify_report",
    # pose_import
    "PosePairOptions",
    "read_pose_pairs",
    "calibrate_from_pose_pairs",
    # pose_conventions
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
    # session_import
    "IMAGE_SUFFIXES",
    "read_pose_file",
    "read_poses",
    "stereo_image_lists",
    "import_pose_session",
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
    "frame_pair",
]
