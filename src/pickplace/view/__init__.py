"""The 3D viewer: ``pickplace view`` shows a workcell and its results in the browser.

``scene`` builds what is drawn as plain data (meshes, lines, frames, cameras, the animated trajectory)
from a workcell, a plan, detections, a hand-eye calibration and a capture session, testable without a
browser; ``serve`` hands that scene to viser (the optional extra ``pickplace[view]``), imported only
when a server is started.

Every public name of these modules is re-exported here.
"""

from pickplace.view.scene import (
    BOARD_RGB,
    CAMERA_RGB,
    OBSTACLE_RGB,
    PATH_RGB,
    ROBOT_RGB,
    VIEW_FOV_RAD,
    Animation,
    CameraItem,
    FrameItem,
    LineItem,
    MeshItem,
    Scene,
    build_scene,
    frustum_corners,
    robot_mesh_poses,
    simplify_mesh,
)
from pickplace.view.serve import ViewServer, is_loopback, start_view_server, viser_available

__all__ = [
    "BOARD_RGB",
    "CAMERA_RGB",
    "OBSTACLE_RGB",
    "PATH_RGB",
    "ROBOT_RGB",
    "VIEW_FOV_RAD",
    "Animation",
    "CameraItem",
    "FrameItem",
    "LineItem",
    "MeshItem",
    "Scene",
    "build_scene",
    "frustum_corners",
    "robot_mesh_poses",
    "simplify_mesh",
    "ViewServer",
    "is_loopback",
    "start_view_server",
    "viser_available",
]
