"""Synthetic hand-eye observations without rendering: board corners projected by the true rig.

Joint configurations are random perturbations of a configuration that presents the board to the
default workcell's cameras, kept when the whole board is inside both images (margin), faces the
cameras (not too oblique) and the arm is collision-free. Corners get Gaussian pixel noise.
"""

from __future__ import annotations

import numpy as np

from pickplace.calibration.handeye import SampleObservation
from pickplace.geometry import invert

# board centre ~0.7 m in front of the left camera, board facing it (found once by IK)
Q_PRESENT = np.array([-0.306, -1.09, 1.826, -1.459, 1.658, 1.655])
SPREAD = np.array([0.15, 0.12, 0.12, 0.45, 0.45, 0.8])


def presenting_configs(
    wc, n: int, rng: np.random.Generator, margin_px: float = 25.0, max_tilt_deg: float = 55.0
) -> list[np.ndarray]:
    rig, T_base_cam, m = wc.stereo, wc.T_base_cam, wc.marker
    obj = m.object_points()
    w, h = rig.image_size
    out = []
    while len(out) < n:
        q = np.clip(Q_PRESENT + rng.uniform(-1, 1, 6) * SPREAD, wc.robot.lower, wc.robot.upper)
        T_cam_board = invert(T_base_cam) @ wc.robot.fk_tool(q) @ m.T_tool_board
        P = obj @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
        if np.any(P[:, 2] < 0.2):
            continue
        # the printed face looks along -z of the board: it must point back to the camera
        view = -P.mean(0) / np.linalg.norm(P.mean(0))
        if np.degrees(np.arccos(np.clip(-T_cam_board[:3, 2] @ view, -1, 1))) > max_tilt_deg:
            continue
        ul, ur = rig.project(P)
        ok = all(
            np.all(
                (u[:, 0] > margin_px)
                & (u[:, 0] < w - margin_px)
                & (u[:, 1] > margin_px)
                & (u[:, 1] < h - margin_px)
            )
            for u in (ul, ur)
        )
        if ok and not wc.robot.in_collision(q):
            out.append(q)
    return out


def synth_observations(
    wc, qs, rng: np.random.Generator, noise_px: float = 0.2, T_base_cam=None, T_tool_board=None, rig=None
) -> list[SampleObservation]:
    rig = rig or wc.stereo
    T_base_cam = wc.T_base_cam if T_base_cam is None else T_base_cam
    T_tool_board = wc.marker.T_tool_board if T_tool_board is None else T_tool_board
    obj = wc.marker.object_points()
    obs = []
    for i, q in enumerate(qs):
        T = invert(T_base_cam) @ wc.robot.fk_tool(q) @ T_tool_board
        ul, ur = rig.project(obj @ T[:3, :3].T + T[:3, 3])
        obs.append(
            SampleObservation(
                i,
                np.asarray(q, float),
                ul + rng.normal(0, noise_px, ul.shape),
                ur + rng.normal(0, noise_px, ur.shape),
            )
        )
    return obs
