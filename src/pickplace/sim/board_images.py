"""Images of a calibration board (chessboard or ChArUco) seen by one camera, with exact ground truth.

:func:`sample_mono_board_poses` draws board poses that a person would hold in front of a camera (tilted,
rolled, spread over the image); :func:`render_board_image` draws one view (:class:`Renderer`: the
camera's distortion, anti-aliasing, noise), optionally with an occluder plate hiding part of the board;
:func:`simulate_camera_calibration` writes a folder of such images and ``ground_truth.yaml`` — what
``pickplace calibrate camera`` reads.

The board frame is the one of :meth:`pickplace.calibration.board_spec.BoardSpec.object_points`
(chessboard: origin at the first inner corner; ChArUco: OpenCV's, origin at the outer corner of the
square grid), x along the columns, y along the rows, z into the board (the printed face looks along -z).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.board_spec import BoardSpec
from pickplace.camera import Camera
from pickplace.sim.common import write_png
from pickplace.sim.render import BoardPrim, BoxPrim, Renderer, RenderOptions

__all__ = [
    "MonoSimOptions",
    "board_prims",
    "charuco_texture",
    "occluder_band",
    "sample_mono_board_poses",
    "render_board_image",
    "simulate_camera_calibration",
]

_R_X180 = np.diag([1.0, -1.0, -1.0])


@dataclass(frozen=True)
class MonoSimOptions:
    """Options of :func:`simulate_camera_calibration`.

    Attributes
    ----------
    n_views : int
    fill : tuple of float
        Range of the board's width as a fraction of the image width.
    max_tilt_deg : float
        Largest angle between the board normal and the line of sight.
    hide_fraction : float
        Fraction of the board's columns hidden by a plate in front of it (0: none), on a random side.
    margin_px : float
        Every corner at least this far inside the image (hidden ones too).
    render : RenderOptions
    """

    n_views: int = 15
    fill: tuple[float, float] = (0.35, 0.65)
    max_tilt_deg: float = 40.0
    hide_fraction: float = 0.0
    margin_px: float = 8.0
    render: RenderOptions = RenderOptions(
        supersample=3, noise_sigma=1.5, ambient=0.75, diffuse=0.3, background_bgr=(110, 110, 110), gray=True
    )


@lru_cache(maxsize=8)
def charuco_texture(
    spec: BoardSpec, px_per_square: int = 120
) -> tuple[NDArray[np.uint8], tuple[float, float]]:
    """The printed ChArUco board (BGR) with a white margin of half a square, and its physical size
    (width, height) in m, margin included (cached: a session draws it once per sample; do not modify).
    """
    m = px_per_square // 2
    w, h = (spec.cols + 1) * px_per_square, (spec.rows + 1) * px_per_square
    img = spec.charuco_board.generateImage((w, h), marginSize=m, borderBits=1)
    sq = float(spec.square_m)
    return cv2.cvtColor(img, cv2.COLOR_GRAY2BGR), ((spec.cols + 1) * sq, (spec.rows + 1) * sq)


def board_prims(
    spec: BoardSpec, T_cam_board: NDArray[np.float64], hide: tuple[float, float] | None = None
) -> list:
    """Primitives of a board at ``T_cam_board`` (camera frame as the reference), and of an occluder.

    Parameters
    ----------
    spec : BoardSpec
    T_cam_board : ndarray, shape (4, 4)
    hide : (float, float), optional
        ``(x0, x1)`` in the board frame (m): a gray plate 5 mm in front of the board covers that band of
        it over its whole height.
    """
    sq = float(spec.square_m)
    prims: list = []
    if spec.kind == "charuco":
        tex, (W, H) = charuco_texture(spec)
        # the textured top face (+z) of a thin box is the printed face (board -z); texture x = board x;
        # the squares span (0, 0)-(cols, rows) * square, the margin lies around them
        T_board_obj = np.eye(4)
        T_board_obj[:3, :3] = _R_X180
        T_board_obj[:3, 3] = (spec.cols * sq / 2, spec.rows * sq / 2, 0.001)
        prims.append(BoxPrim(T_cam_board @ T_board_obj, (W, H, 0.002), (235, 235, 235), tex, (W, H)))
        y_lo, y_hi = -sq / 2, spec.rows * sq + sq / 2
    else:
        prims.append(BoardPrim(T_cam_board, spec.cols, spec.rows, sq, margin_m=sq))
        y_lo, y_hi = -2 * sq, (spec.rows + 1) * sq
    if hide is not None:
        x0, x1 = hide
        T_board_occ = np.eye(4)
        T_board_occ[:3, :3] = _R_X180
        T_board_occ[:3, 3] = ((x0 + x1) / 2, (y_lo + y_hi) / 2, -0.006)
        size = (x1 - x0, (y_hi - y_lo) + 0.02, 0.002)
        prims.append(BoxPrim(T_cam_board @ T_board_occ, size, (128, 128, 128)))
    return prims


def occluder_band(spec: BoardSpec, fraction: float, rng: np.random.Generator) -> tuple[float, float]:
    """A band ``(x0, x1)`` of the board frame (m) covering ``fraction`` of the board's width (its squares),
    on a random side: what :func:`board_prims` hides with its plate.
    """
    obj = spec.object_points()
    sq = float(spec.square_m)  # type: ignore[arg-type]
    x_min, x_max = float(obj[:, 0].min()), float(obj[:, 0].max())
    band = (x_max - x_min + 2 * sq) * fraction
    lo = x_min - sq
    return (lo, lo + band) if rng.random() < 0.5 else (x_max + sq - band, x_max + sq)


def _rotation(axis: NDArray[np.float64], angle: float) -> NDArray[np.float64]:
    return cv2.Rodrigues(np.asarray(axis, float) * angle)[0]


def sample_mono_board_poses(
    camera: Camera, spec: BoardSpec, n: int, rng: np.random.Generator, options: MonoSimOptions | None = None
) -> list[NDArray[np.float64]]:
    """``n`` board poses ``T_cam_board`` (4, 4) with every corner inside the image.

    The board faces the camera, tilted by up to ``max_tilt_deg`` about a random in-plane axis, rolled at
    random, its width a random ``fill`` fraction of the image width, its centre spread over the image.
    """
    opt = options or MonoSimOptions()
    obj = spec.object_points()
    centre = obj.mean(axis=0)
    width = float(np.ptp(obj[:, 0])) + 2 * float(spec.square_m)
    w, h = camera.image_size
    fx = float(camera.K[0, 0])
    out: list[NDArray[np.float64]] = []
    for _ in range(200 * n):
        if len(out) == n:
            break
        dist = fx * width / (rng.uniform(*opt.fill) * w)
        u, v = rng.uniform(0.15 * w, 0.85 * w), rng.uniform(0.15 * h, 0.85 * h)
        ray = np.linalg.solve(camera.K, [u, v, 1.0])
        p = ray / np.linalg.norm(ray) * dist
        tilt_axis = rng.normal(size=2)
        tilt_axis = np.array([*tilt_axis / np.linalg.norm(tilt_axis), 0.0])
        R = _rotation(tilt_axis, np.radians(rng.uniform(5.0, opt.max_tilt_deg)))
        R = R @ _rotation(np.array([0.0, 0.0, 1.0]), rng.uniform(-np.pi, np.pi))
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = p - R @ centre
        pc = obj @ R.T + T[:3, 3]
        if (pc[:, 2] < 0.05).any():
            continue
        uv, _ = cv2.projectPoints(pc.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), camera.K, camera.D)
        uv = uv.reshape(-1, 2)
        m = opt.margin_px
        if (
            (uv[:, 0] < m).any()
            or (uv[:, 0] > w - 1 - m).any()
            or (uv[:, 1] < m).any()
            or (uv[:, 1] > h - 1 - m).any()
        ):
            continue
        out.append(T)
    if len(out) < n:
        raise ValueError(f"found {len(out)} of {n} board poses inside the image; a smaller `fill` may help")
    return out


def render_board_image(
    renderer: Renderer,
    spec: BoardSpec,
    T_cam_board: NDArray[np.float64],
    options: RenderOptions | None = None,
    rng: np.random.Generator | None = None,
    hide: tuple[float, float] | None = None,
) -> NDArray[np.uint8]:
    """One image of the board (see :func:`board_prims` for ``hide``)."""
    opt = options or RenderOptions(supersample=renderer.s, gray=True)
    with np.errstate(divide="ignore", invalid="ignore"):  # the occluder's side faces, seen edge-on
        return renderer.render(board_prims(spec, T_cam_board, hide), np.eye(4), opt, rng)


def simulate_camera_calibration(
    out: str | Path,
    camera: Camera,
    spec: BoardSpec,
    seed: int = 0,
    options: MonoSimOptions | None = None,
) -> dict[str, Any]:
    """Write ``out/images/NNNN.png`` and ``out/ground_truth.yaml`` (K, D, image size, board, poses).

    Returns
    -------
    dict
        The ground truth as written (``T_cam_board`` per view, ``hidden`` band per view or None).
    """
    from pickplace.io import atomic_write_yaml, to_builtin

    opt = options or MonoSimOptions()
    rng = np.random.default_rng(seed)
    out = Path(out)
    renderer = Renderer(camera, opt.render.supersample)
    poses = sample_mono_board_poses(camera, spec, opt.n_views, rng, opt)
    views = []
    for k, T in enumerate(poses):
        hide = occluder_band(spec, opt.hide_fraction, rng) if opt.hide_fraction > 0 else None
        img = render_board_image(renderer, spec, T, opt.render, rng, hide)
        write_png(out / "images" / f"{k:04d}.png", img)
        views.append({"image": f"images/{k:04d}.png", "T_cam_board": T, "hidden_x_m": hide})
    truth = {
        "K": camera.K,
        "D": camera.D,
        "image_size": list(camera.image_size),
        "board": spec.to_dict(),
        "views": views,
        "seed": seed,
    }
    atomic_write_yaml(out / "ground_truth.yaml", truth)
    return to_builtin(truth)
