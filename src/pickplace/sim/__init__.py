"""Simulator: synthetic stereo images of a workcell with exact ground truth.

``simulate_camera_calibration`` (one camera, chessboard or ChArUco views, optionally partly hidden),
``simulate_stereo_calibration`` (hand-held chessboard pairs), ``simulate_calibration_session`` (the
marker on the robot's tool, a capture session; ``simulate_eye_in_hand_session``: the camera on the tool,
the board on the table) and ``simulate_scene`` (objects on the table) write
folders with PNG images and ``ground_truth.yaml``; :class:`Renderer` is the ray-casting renderer
behind them (OpenCV's pinhole + distortion model); ``common`` holds the pieces they share.

Every public name of these modules is re-exported here.
"""

from pickplace.sim.board_images import (
    MonoSimOptions,
    board_prims,
    charuco_texture,
    render_board_image,
    sample_mono_board_poses,
    simulate_camera_calibration,
)
from pickplace.sim.clutter import (
    camera_light_options,
    footprint,
    footprints_apart,
    hover_configuration,
    place_footprint,
    sample_cluttered_scene,
    sample_light,
)
from pickplace.sim.common import (
    board_center,
    board_outline,
    points_in_image,
    require_rig,
    rig_truth,
    scaled_rig,
    working_distance,
    write_png,
)
from pickplace.sim.eye_in_hand import (
    DEFAULT_T_TOOL_CAM,
    EyeInHandSimOptions,
    default_board_pose,
    look_configuration,
    simulate_eye_in_hand_session,
)
from pickplace.sim.render import (
    BoardPrim,
    BoxPrim,
    CylinderPrim,
    MeshPrim,
    Renderer,
    RenderOptions,
    SpherePrim,
    board_square_is_black,
)
from pickplace.sim.robot_render import LINK_BGR, ROBOT_IDENT, TOOL_BGR, RobotDrawing, robot_drawing
from pickplace.sim.scene import (
    DIFFICULTIES,
    PlacedObject,
    Scene,
    SceneLight,
    SceneSimOptions,
    distractor_color_ok,
    object_prim,
    obstacle_prims,
    place_robot_and_light,
    render_scene,
    sample_scene,
    scene_preset,
    scene_prims,
    simulate_scene,
    visible_fractions,
)
from pickplace.sim.session import (
    SessionPose,
    SessionSimOptions,
    board_geometry_attached,
    board_occluded,
    corners_hidden,
    read_joints_csv,
    sample_session_poses,
    simulate_calibration_session,
)
from pickplace.sim.stereo import (
    BoardView,
    StereoSimOptions,
    board_prim,
    sample_board_views,
    simulate_stereo_calibration,
    view_ok,
)

__all__ = [
    # board_images
    "MonoSimOptions",
    "board_prims",
    "charuco_texture",
    "sample_mono_board_poses",
    "render_board_image",
    "simulate_camera_calibration",
    # eye_in_hand
    "DEFAULT_T_TOOL_CAM",
    "EyeInHandSimOptions",
    "default_board_pose",
    "look_configuration",
    "simulate_eye_in_hand_session",
    # render
    "RenderOptions",
    "BoxPrim",
    "CylinderPrim",
    "SpherePrim",
    "MeshPrim",
    "BoardPrim",
    "Renderer",
    "board_square_is_black",
    # robot_render
    "ROBOT_IDENT",
    "LINK_BGR",
    "TOOL_BGR",
    "RobotDrawing",
    "robot_drawing",
    # clutter
    "footprint",
    "footprints_apart",
    "place_footprint",
    "sample_cluttered_scene",
    "hover_configuration",
    "sample_light",
    "camera_light_options",
    # common
    "scaled_rig",
    "rig_truth",
    "board_outline",
    "board_center",
    "working_distance",
    "points_in_image",
    "write_png",
    "require_rig",
    # stereo
    "StereoSimOptions",
    "BoardView",
    "sample_board_views",
    "simulate_stereo_calibration",
    "board_prim",
    "view_ok",
    # session
    "SessionSimOptions",
    "SessionPose",
    "sample_session_poses",
    "simulate_calibration_session",
    "board_geometry_attached",
    "board_occluded",
    "corners_hidden",
    "read_joints_csv",
    # scene
    "SceneSimOptions",
    "PlacedObject",
    "Scene",
    "sample_scene",
    "scene_prims",
    "obstacle_prims",
    "object_prim",
    "render_scene",
    "simulate_scene",
    "distractor_color_ok",
    "DIFFICULTIES",
    "SceneLight",
    "scene_preset",
    "visible_fractions",
    "place_robot_and_light",
]
