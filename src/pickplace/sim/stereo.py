"""Synthetic stereo-calibration images: a hand-held chessboard seen by the workcell's stereo rig."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from pickplace.camera import StereoRig
from pickplace.errors import InputError
from pickplace.geometry import make_T, rotvec_to_R
from pickplace.io import atomic_output_dir, atomic_write_yaml, check_output_path, provenance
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
from pickplace.sim.render import BoardPrim, Renderer, RenderOptions
from pickplace.workcell import Marker, Workcell

__all__ = [
    "StereoSimOptions",
    "BoardView",
    "sample_board_views",
    "simulate_stereo_calibration",
    "board_prim",
    "marker_prims",
    "view_ok",
]


# light from behind the camera, slightly from the upper left (left camera frame)
_LIGHT = (0.3, 0.4, 1.0)


@dataclass(frozen=True)
class StereoSimOptions:
    """Options of :func:`simulate_stereo_calibration`.

    Attributes
    ----------
    image_scale : float
        Render the rig scaled by this factor (``Camera.scaled``), e.g. 0.5 for small test images.
    render : RenderOptions
        Look of the images (noise, blur, lighting; ``gray`` for single-channel images). The light
        direction is in the left camera frame here.
    distance_range : tuple of float
        Board distances as multiples of the rig's working distance (camera to table).
    max_tilt_deg, max_roll_deg : float
        Largest tilt of the board away from facing the camera, and largest turn about its normal.
    margin_px : float
        Every square's corner stays this many pixels (at scale 1) inside both images.
    board : Marker, optional
        The board to use; default the workcell's marker.
    max_attempts : int
        Pose samples tried per view before giving up.
    """

    image_scale: float = 1.0
    render: RenderOptions = field(default_factory=lambda: RenderOptions(gray=True, light_dir=_LIGHT))
    distance_range: tuple[float, float] = (0.5, 1.5)
    max_tilt_deg: float = 45.0
    max_roll_deg: float = 30.0
    margin_px: float = 6.0
    board: Marker | None = None
    max_attempts: int = 4000


@dataclass(frozen=True)
class BoardView:
    """One sampled board pose in the left camera frame."""

    index: int
    T_cam_board: NDArray[np.float64]

    def to_dict(self) -> dict:
        """The view as plain data (``T_cam_board`` (4, 4) as nested lists)."""
        return {"index": self.index, "T_cam_board": self.T_cam_board.tolist()}


# 3x3 image cells, corners first: the distortion fit needs corners near the image corners and edges
_CELLS = [(0, 0), (2, 2), (2, 0), (0, 2), (1, 0), (1, 2), (0, 1), (2, 1), (1, 1)]


def _facing_rotation(ray: NDArray, tilt: float, tilt_dir: float, roll: float) -> NDArray:
    """Board rotation in the camera frame: z along ``ray`` (printed face towards the camera), x near
    the image's x, then turned by ``roll`` about the normal and tilted by ``tilt`` about an in-plane
    axis at angle ``tilt_dir``.
    """
    z = ray / np.linalg.norm(ray)
    x = np.array([1.0, 0.0, 0.0]) - z[0] * z
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R0 = np.column_stack([x, y, z]) @ rotvec_to_R([0.0, 0.0, roll])
    axis = np.cos(tilt_dir) * x + np.sin(tilt_dir) * y
    return rotvec_to_R(axis * tilt) @ R0


def view_ok(
    rig: StereoRig, m: Marker, T_cam_board: NDArray, margin: float, max_view_deg: float = 70.0
) -> bool:
    """The whole grid of squares inside both images (``margin`` px) and its printed face towards both
    cameras at less than ``max_view_deg`` from the viewing ray.
    """
    out = board_outline(m) @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
    c = T_cam_board[:3, :3] @ board_center(m) + T_cam_board[:3, 3]
    n = -T_cam_board[:3, 2]
    cos_max = np.cos(np.radians(max_view_deg))
    for cam, T in ((rig.left, np.eye(4)), (rig.right, rig.T_right_left)):
        p = out @ T[:3, :3].T + T[:3, 3]
        if np.any(p[:, 2] < 0.05):
            return False
        cc = T[:3, :3] @ c + T[:3, 3]
        nn = T[:3, :3] @ n
        if -(nn @ cc) / np.linalg.norm(cc) < cos_max:
            return False
        if not points_in_image(cam.project(p), cam.image_size, margin):
            return False
    return True


def sample_board_views(
    rig: StereoRig,
    board: Marker,
    n: int,
    rng: np.random.Generator,
    distance: tuple[float, float],
    max_tilt_deg: float = 45.0,
    max_roll_deg: float = 30.0,
    margin_px: float = 6.0,
    max_attempts: int = 4000,
) -> list[BoardView]:
    """Board poses in the left camera frame, fully visible in both images, spread over the image.

    Parameters
    ----------
    rig : StereoRig
    board : Marker
    n : int
        Number of views.
    rng : numpy.random.Generator
    distance : tuple of float
        Range of board distances (m).
    max_tilt_deg, max_roll_deg, margin_px, max_attempts
        See :class:`StereoSimOptions`.

    Returns
    -------
    list of BoardView
    """
    w, h = rig.left.image_size
    Kinv = np.linalg.inv(rig.left.K)
    views = []
    for k in range(n):
        ci, cj = _CELLS[k % len(_CELLS)]
        for attempt in range(max_attempts):
            # after many misses, widen the target cell to the whole image
            cell = 3 if attempt < max_attempts // 2 else 1
            ui = (ci + rng.uniform()) / 3 if cell == 3 else rng.uniform()
            vj = (cj + rng.uniform()) / 3 if cell == 3 else rng.uniform()
            ray = Kinv @ np.array([ui * (w - 1), vj * (h - 1), 1.0])
            d = rng.uniform(*distance)
            centre = ray / ray[2] * d
            tilt = np.radians(max_tilt_deg) * np.sqrt(rng.uniform())
            R = _facing_rotation(
                centre, tilt, rng.uniform(0, 2 * np.pi), np.radians(rng.uniform(-max_roll_deg, max_roll_deg))
            )
            T = make_T(R, centre - R @ board_center(board))
            if view_ok(rig, board, T, margin_px):
                if (ci, cj) != (1, 1):
                    T = _slide_out(rig, board, T, ui, vj, ci, cj, d, margin_px)
                views.append(BoardView(k, T))
                break
        else:
            raise InputError(
                f"no board pose fits both images after {max_attempts} tries (view {k}): "
                "the rig's images overlap too little for this board at these distances"
            )
    return views


def _slide_out(
    rig: StereoRig,
    board: Marker,
    T: NDArray,
    ui: float,
    vj: float,
    ci: int,
    cj: int,
    d: float,
    margin_px: float,
) -> NDArray:
    """Move a valid board pose (at constant depth) towards the image border of its cell as far as it
    stays valid, so that the corners reach the image corners and edges (binary search).
    """
    w, h = rig.left.image_size
    Kinv = np.linalg.inv(rig.left.K)
    tu = ui if ci == 1 else ci / 2.0
    tv = vj if cj == 1 else cj / 2.0
    c0 = T[:3, :3] @ board_center(board) + T[:3, 3]
    lo, hi, best = 0.0, 1.0, T
    for _ in range(10):
        f = 0.5 * (lo + hi)
        uu, vv = ui + f * (tu - ui), vj + f * (tv - vj)
        ray = Kinv @ np.array([uu * (w - 1), vv * (h - 1), 1.0])
        c = ray / ray[2] * d
        Tn = T.copy()
        Tn[:3, 3] = T[:3, 3] + (c - c0)
        if view_ok(rig, board, Tn, margin_px):
            lo, best = f, Tn
        else:
            hi = f
    return best


def board_prim(m: Marker, T_ref_board: NDArray, ident: int = 0) -> BoardPrim:
    """The renderer's primitive of the calibration board ``m`` at ``T_ref_board``.

    Parameters
    ----------
    m : Marker
        The workcell's board (squares, margin).
    T_ref_board : array-like, shape (4, 4)
        Board pose in the frame the renderer draws in.
    ident : int
        Identifier of the primitive in the renderer's hit buffer.
    """
    return BoardPrim(np.asarray(T_ref_board, float), m.cols, m.rows, m.square_m, m.margin_m, ident=ident)


def marker_prims(
    m: Marker, T_ref_board: NDArray, hide: tuple[float, float] | None = None, ident: int = 0
) -> list:
    """The renderer's primitives of the marker ``m`` at ``T_ref_board``: a chessboard
    (:func:`board_prim`) or a printed ChArUco board, and, with ``hide`` (a band ``(x0, x1)`` of the board
    frame, m), a gray plate in front of that band (:func:`pickplace.sim.board_images.board_prims`).
    ``ident`` > 0 labels the board's pixels in the renderer's id buffer.
    """
    from dataclasses import replace

    from pickplace.sim.board_images import board_prims

    T = np.asarray(T_ref_board, float)
    if m.is_charuco:
        prims = board_prims(m.board, T, hide)  # type: ignore[arg-type]
        return [replace(prims[0], ident=ident), *prims[1:]] if ident else prims
    prims: list = [board_prim(m, T, ident=ident)]
    if hide is not None:
        prims += board_prims(m.spec, T, hide)[1:]
    return prims


def simulate_stereo_calibration(
    workcell: Workcell, views: int, seed: int, out_dir: str | Path, options: StereoSimOptions | None = None
) -> Path:
    """Write ``views`` stereo pairs of a hand-held chessboard with ground truth.

    Output (atomic): ``out_dir/left/NNNN.png``, ``out_dir/right/NNNN.png`` and
    ``out_dir/ground_truth.yaml`` (rig: left/right K, D, image_size, R, T, T_base_cam; board;
    ``views: [{index, T_cam_board}]``, board poses in the left camera frame).

    Parameters
    ----------
    workcell : Workcell
        Gives the rig (scaled by ``options.image_scale``) and the board (``marker``).
    views : int
        Number of stereo pairs, >= 1.
    seed : int
        Everything (poses and noise) is determined by it.
    out_dir : path
    options : StereoSimOptions, optional

    Returns
    -------
    Path
        ``out_dir``.
    """
    out_dir = check_output_path(out_dir, [workcell.path], folder=True)  # before rendering, not after
    opt = options or StereoSimOptions()
    if views < 1:
        raise InputError(f"`views`: need at least 1 view, got {views}")
    base_rig = require_rig(workcell, "simulate stereo-calibration")
    board = opt.board or workcell.marker
    if board is None:
        raise InputError(f"workcell {workcell.name}: no 'marker' (chessboard) to simulate with")
    rig = scaled_rig(base_rig, opt.image_scale)
    d0 = working_distance(workcell)
    rng = np.random.default_rng(seed)
    vs = sample_board_views(
        rig,
        board,
        views,
        rng,
        (opt.distance_range[0] * d0, opt.distance_range[1] * d0),
        opt.max_tilt_deg,
        opt.max_roll_deg,
        opt.margin_px * opt.image_scale,
        opt.max_attempts,
    )
    s = opt.render.supersample
    rl, rr = Renderer(rig.left, s), Renderer(rig.right, s)
    T_rl = rig.T_right_left
    with atomic_output_dir(out_dir, [workcell.path], kind="simulate stereo") as tmp:
        for v in vs:
            prim = marker_prims(board, v.T_cam_board)
            for side, r, T in (("left", rl, np.eye(4)), ("right", rr, T_rl)):
                img = r.render(prim, T, opt.render, np.random.default_rng([seed, v.index, side == "right"]))
                write_png(tmp / side / f"{v.index:04d}.png", img)
        gt = rig_truth(rig, workcell.T_base_cam)
        gt["board"] = {
            "cols": board.cols,
            "rows": board.rows,
            "square_m": board.square_m,
            "margin_m": board.margin_m,
            "origin_square": "white",
        }
        if board.is_charuco:
            gt["board"] = {**board.board.to_dict(), "margin_m": board.margin_m}  # type: ignore[union-attr]
        gt["image_scale"] = opt.image_scale
        gt["seed"] = int(seed)
        gt["views"] = [v.to_dict() for v in vs]
        gt["provenance"] = provenance({"workcell": workcell.path} if workcell.path else None)
        atomic_write_yaml(tmp / "ground_truth.yaml", gt)
    return out_dir
