"""Test helpers (not a test module): a known stereo rig, board poses, exact corner projections and a
small ray-cast renderer of a chessboard seen through a distorted camera.
"""

from __future__ import annotations

import cv2
import numpy as np

from pickplace.calibration.board import board_points
from pickplace.camera import Camera, StereoRig
from pickplace.geometry import make_T, rpy_to_R


def ur5_like_rig(size=(1280, 720)) -> StereoRig:
    """The nominal rig of workcells/ur5_table.yaml (x_right = R x_left + T, baseline 0.12 m)."""
    s = size[0] / 1280.0
    L = Camera.from_intrinsics(
        1100 * s, 1100 * s, 642 * s, 358 * s, [-0.12, 0.09, 0.0004, -0.0003, -0.02], size
    )
    Rc = Camera.from_intrinsics(
        1104 * s, 1103 * s, 636 * s, 362 * s, [-0.11, 0.08, -0.0003, 0.0002, -0.015], size
    )
    R_left_right = rpy_to_R(np.deg2rad([0.3, -0.8, 0.2]))
    # right camera centre at +0.12 m along the left x axis; x_r = R x_l + T
    R = R_left_right.T
    T = -R @ np.array([0.12, 0.0, 0.0])
    return StereoRig(L, Rc, R, T)


def board_poses(
    n: int, seed: int, pattern=(9, 6), square=0.03, z_range=(0.6, 1.3), tilt_deg=40.0, spread=(0.35, 0.2)
) -> list[np.ndarray]:
    """``n`` poses T_cam_board spread over the view, tilted up to ``tilt_deg``, ``z_range`` m away."""
    rng = np.random.default_rng(seed)
    cols, rows = pattern
    centre = np.array([(cols - 1) * square / 2, (rows - 1) * square / 2, 0.0])
    out = []
    while len(out) < n:
        z = rng.uniform(*z_range)
        target = np.array([rng.uniform(-spread[0], spread[0]) * z, rng.uniform(-spread[1], spread[1]) * z, z])
        tilt = np.deg2rad(rng.uniform(-tilt_deg, tilt_deg, 2))
        R = rpy_to_R([tilt[0], tilt[1], rng.uniform(-0.4, 0.4)])  # facing the camera
        T = make_T(R, target - R @ centre)
        out.append(T)
    return out


def project_board(rig: StereoRig, T_cam_board: np.ndarray, pattern, square):
    """Exact left/right pixels of the inner corners (N, 2) each, and whether all lie inside both images."""
    P = board_points(pattern, square)
    Pc = P @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
    ul, ur = rig.project(Pc)
    w, h = rig.image_size
    inside = all(
        ((u[:, 0] > 15) & (u[:, 0] < w - 15) & (u[:, 1] > 15) & (u[:, 1] < h - 15)).all() for u in (ul, ur)
    )
    return ul, ur, inside


def board_texture(pattern, px_per_square=40, margin_squares=1.0):
    """Gray chessboard image; returns (image, pixel position of the first inner corner, px per square)."""
    cols, rows = pattern
    nx, ny = cols + 1, rows + 1
    m = int(round(margin_squares * px_per_square))
    img = np.full((ny * px_per_square + 2 * m, nx * px_per_square + 2 * m), 255, np.uint8)
    for j in range(ny):
        for i in range(nx):
            if (i + j) % 2 == 0:
                y0, x0 = m + j * px_per_square, m + i * px_per_square
                img[y0 : y0 + px_per_square, x0 : x0 + px_per_square] = 0
    origin = np.array([m + px_per_square, m + px_per_square], dtype=float) - 0.5
    return img, origin, px_per_square


class BoardRenderer:
    """Ray-casts a chessboard texture into a distorted camera (pixel rays computed once per camera)."""

    def __init__(self, cam: Camera, pattern, square, px_per_square=40):
        self.cam = cam
        self.pattern = pattern
        self.square = square
        self.tex, self.origin, self.pps = board_texture(pattern, px_per_square)
        w, h = cam.image_size
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        pts = np.column_stack([u.ravel(), v.ravel()]).reshape(-1, 1, 2)
        crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 30, 1e-10)
        n = cv2.undistortPoints(pts, cam.K, cam.D, criteria=crit).reshape(-1, 2)
        self.rays = np.column_stack([n, np.ones(len(n))])  # (HW, 3)

    def render(self, T_cam_board: np.ndarray, noise_sigma=2.0, rng=None) -> np.ndarray:
        w, h = self.cam.image_size
        R, t = T_cam_board[:3, :3], T_cam_board[:3, 3]
        nrm = R[:, 2]
        s = (nrm @ t) / (self.rays @ nrm)  # ray parameter to the board plane
        X = self.rays * s[:, None] - t
        B = X @ R  # board coordinates (R^T (X - t))
        mx = (B[:, 0] / self.square * self.pps + self.origin[0]).reshape(h, w).astype(np.float32)
        my = (B[:, 1] / self.square * self.pps + self.origin[1]).reshape(h, w).astype(np.float32)
        bad = (s <= 0).reshape(h, w)
        mx[bad] = -1e4
        img = cv2.remap(self.tex, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=128)
        img = cv2.GaussianBlur(img, (0, 0), 0.7)
        if noise_sigma > 0:
            rng = rng or np.random.default_rng(0)
            img = np.clip(img + rng.normal(0, noise_sigma, img.shape), 0, 255).astype(np.uint8)
        return img
