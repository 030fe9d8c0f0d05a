"""Simulator: synthetic stereo images of a workcell with exact ground truth.

``simulate_stereo_calibration`` (hand-held chessboard pairs), ``simulate_calibration_session`` (the
marker on the robot's tool, a capture session) and ``simulate_scene`` (objects on the table) write
folders with PNG images and ``ground_truth.yaml``; :class:`Renderer` is the ray-casting renderer
behind them (OpenCV's pinhole + distortion model).
"""

from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import SceneSimOptions, simulate_scene
from pickplace.sim.session import SessionSimOptions, simulate_calibration_session
from pickplace.sim.stereo import StereoSimOptions, simulate_stereo_calibration

__all__ = [
    "simulate_stereo_calibration",
    "StereoSimOptions",
    "simulate_calibration_session",
    "SessionSimOptions",
    "simulate_scene",
    "SceneSimOptions",
    "Renderer",
    "RenderOptions",
]
