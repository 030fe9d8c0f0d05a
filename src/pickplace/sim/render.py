"""Renderer: what a pinhole camera with OpenCV distortion sees of boxes, cylinders and chessboards.

How an image is made (per camera, see :class:`Renderer`):

1. An *ideal* (distortion-free) canvas, ``supersample`` times finer than the image and wide enough to
   hold every ray of the distorted image, is rendered by casting one ray per canvas pixel centre:
   planar faces (box faces, the chessboard) are intersected through their exact plane homography,
   cylinders analytically (quadratic for the side, planes for the caps). A z-buffer (inverse depth)
   resolves occlusion. Large "ground" faces (the table) are filled with ``cv2.fillPoly`` below
   everything else, where sub-pixel accuracy does not matter and speed does.
2. The canvas is box-averaged down to the image's pixel pitch (``INTER_AREA``, anti-aliasing).
3. ``cv2.remap`` maps it into the distorted image: the map holds, for every distorted pixel centre, the
   undistorted ray (``cv2.undistortPoints`` with a tight criterion, checked against
   ``cv2.projectPoints``), so the image is consistent with ``cv2.projectPoints`` to far below 0.01 px.
4. Uneven lighting (vignetting, gradient), blur, and Gaussian sensor noise, then rounding to uint8.

Conventions: pixel centres at integer coordinates (OpenCV's); colours BGR uint8 triplets; every pose
of a primitive is given in a common reference frame ``ref`` and the camera pose as ``T_cam_ref``.
Lambertian shading with one directional light (given in ``ref``) plus ambient light.

Triangle meshes (:class:`MeshPrim`: the robot's links, convex or not) are rasterised with
``cv2.fillPoly`` into a label image, far triangles first, and each pixel's depth is then taken from its
triangle's plane, so meshes take part in the same z-buffer as the ray-cast primitives; spheres are
ray-cast analytically. :mod:`pickplace.sim.robot_render` turns a robot's collision geometry into these
primitives.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.camera import Camera

__all__ = [
    "RenderOptions",
    "BoxPrim",
    "CylinderPrim",
    "SpherePrim",
    "MeshPrim",
    "BoardPrim",
    "Renderer",
    "board_square_is_black",
]

_NEAR = 0.01  # m: near clipping plane


@dataclass(frozen=True)
class RenderOptions:
    """How images look.

    Attributes
    ----------
    supersample : int
        Canvas pixels per image pixel along each axis (anti-aliasing), >= 1.
    noise_sigma : float
        Standard deviation of the Gaussian sensor noise, grey levels (0 = none).
    blur_sigma : float
        Gaussian blur of the final image, pixels (0 = none).
    vignetting : float
        Relative brightness loss at the image corners (0 = none, 0.3 = 30 % darker).
    gradient : float
        Relative brightness change across the image along ``gradient_dir`` (0 = none).
    gradient_dir : tuple of float
        Image direction (u, v) of the brightness gradient.
    ambient, diffuse : float
        Lambertian shading: intensity = ambient + diffuse * max(0, n . -light).
    light_dir : tuple of float
        Direction the light travels, in the reference frame of the primitives.
    background_bgr : tuple of int
        Colour where no primitive is hit.
    gray : bool
        Return a single-channel image.
    spot_uv : tuple of float, optional
        Centre (u, v) of a spot light's bright patch, image pixels (None = no spot).
    spot_radius_px : float
        Standard deviation of the spot's Gaussian brightness bump, pixels.
    spot_gain : float
        Relative brightening at the spot's centre (0.4 = 40 % brighter).
    """

    supersample: int = 2
    noise_sigma: float = 2.0
    blur_sigma: float = 0.0
    vignetting: float = 0.0
    gradient: float = 0.0
    gradient_dir: tuple[float, float] = (1.0, 0.3)
    ambient: float = 0.45
    diffuse: float = 0.55
    light_dir: tuple[float, float, float] = (-0.25, 0.2, -1.0)
    background_bgr: tuple[int, int, int] = (95, 100, 105)
    gray: bool = False
    spot_uv: tuple[float, float] | None = None
    spot_radius_px: float = 150.0
    spot_gain: float = 0.0


@dataclass(frozen=True)
class BoxPrim:
    """A box: centre pose ``T_ref_obj`` (4, 4), ``size`` (x, y, z) in m, a colour and an optional
    texture (BGR uint8 image, physical ``texture_size_m`` (width, height)) on the top (+z) face.

    Texture layout: image x along the object's +x, image down along the object's -y, centred on the face.
    ``ground`` boxes are drawn first without depth test (the table); ``ident`` > 0 labels the id buffer.
    """

    T_ref_obj: NDArray[np.float64]
    size: tuple[float, float, float]
    color_bgr: tuple[int, int, int]
    texture: NDArray[np.uint8] | None = None
    texture_size_m: tuple[float, float] | None = None
    ground: bool = False
    ident: int = 0


@dataclass(frozen=True)
class CylinderPrim:
    """A cylinder: centre pose ``T_ref_obj`` (axis = z), ``radius`` and ``height`` in m, a colour."""

    T_ref_obj: NDArray[np.float64]
    radius: float
    height: float
    color_bgr: tuple[int, int, int]
    ident: int = 0


@dataclass(frozen=True)
class SpherePrim:
    """A sphere: centre pose ``T_ref_obj`` (only its translation matters), ``radius`` in m, a colour."""

    T_ref_obj: NDArray[np.float64]
    radius: float
    color_bgr: tuple[int, int, int]
    ident: int = 0


@dataclass(frozen=True)
class MeshPrim:
    """A triangle mesh: ``vertices`` (V, 3) float64 in the mesh's own frame, ``faces`` (F, 3) int vertex
    indices, placed at ``T_ref_obj`` (4, 4), one colour, flat-shaded per triangle.

    Triangles are drawn two-sided (no winding convention is assumed) in far-to-near order of their
    centroids; the z-buffer then resolves the mesh against everything else. Exact for convex meshes;
    for non-convex ones a triangle that overlaps a nearer one of the same mesh in depth cyclically may
    show through (rare for link meshes).
    """

    T_ref_obj: NDArray[np.float64]
    vertices: NDArray[np.float64]
    faces: NDArray[np.int64]
    color_bgr: tuple[int, int, int]
    ident: int = 0


@dataclass(frozen=True)
class BoardPrim:
    """A chessboard of ``cols`` x ``rows`` inner corners, pose ``T_ref_board`` in OpenCV's board frame
    (origin at the first inner corner, x along the columns, y along the rows, z into the board), with a
    white margin of ``margin_m`` around the squares. The printed face looks along the board's -z; seen
    from behind it is a plain plate of ``back_bgr``. With ``origin_black=False`` (default) the outer
    square at the origin's (-x, -y) side is white (:func:`board_square_is_black`): the layout for which
    ``cv2.findChessboardCornersSB`` returns the corners in the board frame's order (nearly always; a
    detector that ignores colour, like ``findChessboardCorners``, may start at the opposite corner).
    """

    T_ref_board: NDArray[np.float64]
    cols: int
    rows: int
    square_m: float
    margin_m: float = 0.02
    black_bgr: tuple[int, int, int] = (25, 25, 25)
    white_bgr: tuple[int, int, int] = (235, 235, 235)
    back_bgr: tuple[int, int, int] = (70, 70, 70)
    origin_black: bool = False
    ident: int = 0


def board_square_is_black(i: ArrayLike, j: ArrayLike, origin_black: bool = False) -> NDArray[np.bool_]:
    """Whether square (column ``i``, row ``j``) is black; squares are numbered from -1 (the outer
    square at the board frame's (-x, -y) side) to ``cols - 1`` / ``rows - 1``.
    """
    even = (np.asarray(i) + np.asarray(j)) % 2 == 0
    return even if origin_black else ~even


# --------------------------------------------------------------------------------------------- helpers
def _gray_of(bgr: ArrayLike) -> float:
    b, g, r = (float(c) for c in bgr)
    return 0.114 * b + 0.587 * g + 0.299 * r


def _clip_near(poly: NDArray[np.float64]) -> NDArray[np.float64]:
    """Clip a convex polygon (N, 3) in the camera frame against the plane z = _NEAR."""
    out = []
    n = len(poly)
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        ina, inb = a[2] >= _NEAR, b[2] >= _NEAR
        if ina:
            out.append(a)
        if ina != inb:
            s = (_NEAR - a[2]) / (b[2] - a[2])
            out.append(a + s * (b - a))
    return np.array(out).reshape(-1, 3)


@dataclass
class _Face:
    """A planar rectangle: corner ``o``, unit edge vectors ``e1``, ``e2``, lengths ``la``, ``lb``,
    outward normal ``n`` (all in the camera frame).
    """

    o: NDArray[np.float64]
    e1: NDArray[np.float64]
    e2: NDArray[np.float64]
    la: float
    lb: float
    n: NDArray[np.float64]

    def corners(self) -> NDArray[np.float64]:
        return np.array(
            [
                self.o,
                self.o + self.la * self.e1,
                self.o + self.la * self.e1 + self.lb * self.e2,
                self.o + self.lb * self.e2,
            ]
        )


def _box_faces(T_cam_obj: NDArray[np.float64], size: tuple[float, float, float]) -> list[_Face]:
    """The six faces of a box; index 0 is the top (+z) face with e1 = +x, e2 = -y, o at (-x, +y)."""
    R, t = T_cam_obj[:3, :3], T_cam_obj[:3, 3]
    hx, hy, hz = (s / 2 for s in size)
    ex, ey, ez = R[:, 0], R[:, 1], R[:, 2]
    c = t
    return [
        _Face(c - hx * ex + hy * ey + hz * ez, ex, -ey, 2 * hx, 2 * hy, ez),
        _Face(c - hx * ex - hy * ey - hz * ez, ex, ey, 2 * hx, 2 * hy, -ez),
        _Face(c + hx * ex - hy * ey - hz * ez, ey, ez, 2 * hy, 2 * hz, ex),
        _Face(c - hx * ex - hy * ey - hz * ez, ey, ez, 2 * hy, 2 * hz, -ex),
        _Face(c - hx * ex + hy * ey - hz * ez, ex, ez, 2 * hx, 2 * hz, ey),
        _Face(c - hx * ex - hy * ey - hz * ez, ex, ez, 2 * hx, 2 * hz, -ey),
    ]


def _distort(xy: NDArray[np.float64], D: NDArray) -> NDArray[np.float64]:
    """OpenCV's distortion of normalised points (N, 2) with ``D = [k1, k2, p1, p2, k3]``."""
    k1, k2, p1, p2, k3 = (float(v) for v in D[:5])
    x, y = xy[:, 0], xy[:, 1]
    r2 = x * x + y * y
    rad = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
    return np.column_stack(
        [x * rad + 2 * p1 * x * y + p2 * (r2 + 2 * x * x), y * rad + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y]
    )


def _newton_undistort(target: NDArray, xy: NDArray, D: NDArray, iters: int) -> NDArray[np.float64]:
    """Newton iterations solving ``_distort(xy) = target`` (both (N, 2))."""
    k1, k2, p1, p2, k3 = (float(v) for v in D[:5])
    tx, ty = np.ascontiguousarray(target[:, 0]), np.ascontiguousarray(target[:, 1])
    x, y = np.ascontiguousarray(xy[:, 0]), np.ascontiguousarray(xy[:, 1])
    for _ in range(iters):
        xx, yy, xy2 = x * x, y * y, 2 * x * y
        r2 = xx + yy
        rad = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
        drad2 = 2 * (k1 + r2 * (2 * k2 + 3 * k3 * r2))  # 2 d rad / d r2
        ex = tx - (x * rad + p1 * xy2 + p2 * (r2 + 2 * xx))
        ey = ty - (y * rad + p1 * (r2 + 2 * yy) + p2 * xy2)
        j11 = rad + xx * drad2 + 2 * p1 * y + 6 * p2 * x
        j12 = 0.5 * xy2 * drad2 + 2 * p1 * x + 2 * p2 * y
        j22 = rad + yy * drad2 + 6 * p1 * y + 2 * p2 * x
        inv = 1.0 / (j11 * j22 - j12 * j12)
        x = x + (j22 * ex - j12 * ey) * inv
        y = y + (j11 * ey - j12 * ex) * inv
    return np.column_stack([x, y])


# -------------------------------------------------------------------------------------------- renderer
class Renderer:
    """Renders images of one camera (maps are computed once and reused).

    Parameters
    ----------
    camera : Camera
        The camera (K, D, image size) of the images to produce.
    supersample : int
        Canvas pixels per image pixel along each axis.
    """

    def __init__(self, camera: Camera, supersample: int = 2) -> None:
        if supersample < 1:
            raise ValueError("supersample must be >= 1")
        self.camera = camera
        self.s = int(supersample)
        w, h = camera.image_size
        K, D = np.asarray(camera.K, float), np.asarray(camera.D, float)
        uu, vv = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        pix = np.column_stack([uu.ravel(), vv.ravel()])
        xy = self._undistort(pix, K, D)
        m = 2.0  # canvas margin, image pixels
        xmin, ymin = xy.min(axis=0)
        xmax, ymax = xy.max(axis=0)
        fx, fy, skew = K[0, 0], K[1, 1], K[0, 1]
        # the 1x canvas camera: same focal lengths, principal point shifted so that every ray fits
        K1 = K.copy()
        K1[1, 2] = -ymin * fy + m
        ux = fx * xy[:, 0] + skew * xy[:, 1]
        K1[0, 2] = -ux.min() + m
        W1 = int(np.ceil(ux.max() - ux.min() + 2 * m)) + 1
        H1 = int(np.ceil((ymax - ymin) * fy + 2 * m)) + 1
        self.K1, self.size1 = K1, (W1, H1)
        s = self.s
        Ks = K1.copy()
        Ks[0, 0] *= s
        Ks[0, 1] *= s
        Ks[1, 1] *= s
        Ks[0, 2] = (K1[0, 2] + 0.5) * s - 0.5
        Ks[1, 2] = (K1[1, 2] + 0.5) * s - 0.5
        self.Ks, self.size_s = Ks, (W1 * s, H1 * s)
        self.Ks_inv = np.linalg.inv(Ks)
        mx = (K1[0, 0] * xy[:, 0] + K1[0, 1] * xy[:, 1] + K1[0, 2]).reshape(h, w).astype(np.float32)
        my = (K1[1, 1] * xy[:, 1] + K1[1, 2]).reshape(h, w).astype(np.float32)
        self._map_float = (mx, my)
        self.map1, self.map2 = cv2.convertMaps(mx, my, cv2.CV_16SC2)
        self._gain_cache: dict[tuple, NDArray[np.float32]] = {}

    @staticmethod
    def _undistort(pix: NDArray[np.float64], K: NDArray, D: NDArray) -> NDArray[np.float64]:
        """Normalised undistorted coordinates (N, 2) of distorted pixels (N, 2), to ~1e-12.

        Newton's method on OpenCV's distortion model, started at the distorted coordinates; points that
        do not converge (strong distortion) start again from ``cv2.undistortPoints`` with a tight
        criterion.
        """
        Kinv = np.linalg.inv(K)
        target = (np.column_stack([pix, np.ones(len(pix))]) @ Kinv.T)[:, :2]
        if not np.any(D):
            return target
        xy = _newton_undistort(target, target, D, 6)
        res = np.abs(_distort(xy, D) - target).max(axis=1)
        bad = ~(res < 1e-12)
        if bad.any():
            crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-15)
            start = cv2.undistortPoints(pix[bad].reshape(-1, 1, 2), K, D, None, None, criteria=crit).reshape(
                -1, 2
            )
            xy[bad] = _newton_undistort(target[bad], start, D, 5)
        return xy

    # ---------------------------------------------------------------------------------- public
    def project_canvas(self, p_cam: ArrayLike) -> NDArray[np.float64]:
        """Ideal (undistorted) supersampled-canvas coordinates (N, 2) of camera-frame points (N, 3)."""
        p = np.asarray(p_cam, float).reshape(-1, 3)
        q = p @ self.Ks.T
        return q[:, :2] / q[:, 2:3]

    def render(
        self,
        prims: list,
        T_cam_ref: ArrayLike,
        options: RenderOptions | None = None,
        rng: np.random.Generator | None = None,
        return_ids: bool = False,
    ):
        """Render primitives seen from this camera.

        Parameters
        ----------
        prims : list of BoxPrim, CylinderPrim, BoardPrim
            Primitives, poses in the frame ``ref``.
        T_cam_ref : array-like, shape (4, 4)
            Pose of ``ref`` in the camera frame.
        options : RenderOptions, optional
        rng : numpy.random.Generator, optional
            Source of the sensor noise (default: seeded 0).
        return_ids : bool
            Also return the id buffer: (H, W) int32, the ``ident`` of the primitive that covers more than
            half of each pixel (0 = none or unlabelled).

        Returns
        -------
        image : ndarray, shape (H, W, 3) or (H, W), uint8
        ids : ndarray, shape (H, W), int32
            Only with ``return_ids``.
        """
        opt = options or RenderOptions()
        if opt.supersample != self.s:
            raise ValueError(f"renderer built for supersample {self.s}, options ask {opt.supersample}")
        rng = rng if rng is not None else np.random.default_rng(0)
        T = np.asarray(T_cam_ref, float)
        C = 1 if opt.gray else 3
        light = T[:3, :3] @ np.asarray(opt.light_dir, float)
        light /= np.linalg.norm(light)
        Ws, Hs = self.size_s
        bg = _gray_of(opt.background_bgr) if opt.gray else opt.background_bgr
        canvas = np.empty((Hs, Ws, C), np.uint8)
        canvas[:] = np.asarray(bg, np.float64).round().astype(np.uint8).reshape(1, 1, C)
        zbuf = np.zeros((Hs, Ws), np.float32)
        ids = np.zeros((Hs, Ws), np.int16) if return_ids else None
        ctx = _Ctx(self, canvas, zbuf, ids, light, opt, C)
        ground = [p for p in prims if isinstance(p, BoxPrim) and p.ground]
        ground.sort(key=lambda p: -np.linalg.norm((T @ p.T_ref_obj)[:3, 3]))
        for p in ground:
            ctx.ground_box(T @ p.T_ref_obj, p)
        self._draw(ctx, prims, T)
        img = self._finish(canvas, opt, rng)
        if not return_ids:
            return img
        return img, self._ids_out(ids, ctx.idents)

    def render_ids(self, prims: list, T_cam_ref: ArrayLike, options: RenderOptions | None = None) -> NDArray:
        """The id buffer alone (H, W) int32 of primitives seen from this camera (as ``render`` with
        ``return_ids``; no image, no ground faces): e.g. an object rendered alone, for its visible
        fraction.
        """
        opt = options or RenderOptions()
        T = np.asarray(T_cam_ref, float)
        light = T[:3, :3] @ np.asarray(opt.light_dir, float)
        light /= np.linalg.norm(light)
        Ws, Hs = self.size_s
        C = 1 if opt.gray else 3
        canvas = np.zeros((Hs, Ws, C), np.uint8)
        zbuf = np.zeros((Hs, Ws), np.float32)
        ids = np.zeros((Hs, Ws), np.int16)
        ctx = _Ctx(self, canvas, zbuf, ids, light, opt, C)
        self._draw(ctx, [p for p in prims if not (isinstance(p, BoxPrim) and p.ground)], T)
        return self._ids_out(ids, ctx.idents)

    def _draw(self, ctx: _Ctx, prims: list, T: NDArray) -> None:
        for p in prims:
            if isinstance(p, BoxPrim) and not p.ground:
                ctx.box(T @ p.T_ref_obj, p)
            elif isinstance(p, CylinderPrim):
                ctx.cylinder(T @ p.T_ref_obj, p)
            elif isinstance(p, BoardPrim):
                ctx.board(T @ p.T_ref_board, p)
            elif isinstance(p, MeshPrim):
                ctx.mesh(T @ p.T_ref_obj, p)
            elif isinstance(p, SpherePrim):
                ctx.sphere(T @ p.T_ref_obj, p)
            elif not isinstance(p, BoxPrim):
                raise TypeError(f"unknown primitive {type(p).__name__}")

    # ------------------------------------------------------------------------------- internals
    def _to_image(self, canvas: NDArray) -> NDArray:
        W1, H1 = self.size1
        small = cv2.resize(canvas, (W1, H1), interpolation=cv2.INTER_AREA) if self.s > 1 else canvas
        return cv2.remap(small, self.map1, self.map2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)

    def _gain(self, opt: RenderOptions) -> NDArray[np.float32] | None:
        spot = opt.spot_uv is not None and opt.spot_gain != 0
        if opt.vignetting == 0 and opt.gradient == 0 and not spot:
            return None
        key = (
            opt.vignetting,
            opt.gradient,
            tuple(opt.gradient_dir),
            (tuple(opt.spot_uv), opt.spot_radius_px, opt.spot_gain) if spot else None,
        )
        if key not in self._gain_cache:
            w, h = self.camera.image_size
            cx, cy = self.camera.K[0, 2], self.camera.K[1, 2]
            u = (np.arange(w) - cx)[None, :]
            v = (np.arange(h) - cy)[:, None]
            rmax2 = max(cx, w - cx) ** 2 + max(cy, h - cy) ** 2
            g = 1.0 - opt.vignetting * (u * u + v * v) / rmax2
            d = np.asarray(opt.gradient_dir, float)
            d /= np.linalg.norm(d)
            lin = (u * d[0] + v * d[1]) / (abs(d[0]) * w + abs(d[1]) * h)
            g = g * (1.0 + opt.gradient * lin)
            if spot:
                su, sv = (float(c) for c in opt.spot_uv)
                r2 = (u + cx - su) ** 2 + (v + cy - sv) ** 2
                g = g * (1.0 + opt.spot_gain * np.exp(-0.5 * r2 / opt.spot_radius_px**2))
            if len(self._gain_cache) > 16:
                self._gain_cache.clear()
            self._gain_cache[key] = g.astype(np.float32)
        return self._gain_cache[key]

    def _finish(self, canvas: NDArray, opt: RenderOptions, rng: np.random.Generator) -> NDArray[np.uint8]:
        img = self._to_image(canvas)
        if img.ndim == 2:
            img = img[:, :, None]
        gain = self._gain(opt)
        if gain is None and opt.blur_sigma <= 0 and opt.noise_sigma <= 0:
            out = img
        else:
            f = img.astype(np.float32)
            if gain is not None:
                f *= gain[:, :, None]
            if opt.blur_sigma > 0:
                f = cv2.GaussianBlur(f, (0, 0), opt.blur_sigma).reshape(f.shape)
            if opt.noise_sigma > 0:
                noise = rng.standard_normal(f.shape, dtype=np.float32)
                noise *= np.float32(opt.noise_sigma)
                f += noise
            # round and saturate in one pass
            out = cv2.convertScaleAbs(np.maximum(f, 0, out=f)).reshape(f.shape)
        return out[:, :, 0] if opt.gray else out

    def _ids_out(self, ids: NDArray[np.int16], idents: set[int]) -> NDArray[np.int32]:
        w, h = self.camera.image_size
        out = np.zeros((h, w), np.int32)
        for k in sorted(idents):
            cov = self._to_image((ids == k).astype(np.uint8) * 255)
            out[cov > 127] = int(k)
        return out


class _Ctx:
    """State of one render call: canvas, z-buffer, shading."""

    def __init__(self, r: Renderer, canvas, zbuf, ids, light, opt: RenderOptions, C: int) -> None:
        self.r, self.canvas, self.zbuf, self.ids = r, canvas, zbuf, ids
        self.light, self.opt, self.C = light, opt, C
        self.idents: set[int] = set()  # idents written to the id buffer

    def shade(self, n: NDArray) -> float:
        return self.opt.ambient + self.opt.diffuse * max(0.0, float(-n @ self.light))

    def color(self, bgr, k: float = 1.0) -> NDArray[np.float64]:
        c = np.array([_gray_of(bgr)] if self.C == 1 else bgr, float)
        return np.clip(c * k, 0, 255)

    def roi(self, pts_cam: NDArray[np.float64]) -> tuple[int, int, int, int] | None:
        """Canvas pixel box (u0, v0, u1, v1) covering camera-frame points (already near-clipped)."""
        if len(pts_cam) == 0:
            return None
        uv = self.r.project_canvas(pts_cam)
        Ws, Hs = self.r.size_s
        u0 = max(0, int(np.floor(uv[:, 0].min())) - 1)
        v0 = max(0, int(np.floor(uv[:, 1].min())) - 1)
        u1 = min(Ws, int(np.ceil(uv[:, 0].max())) + 2)
        v1 = min(Hs, int(np.ceil(uv[:, 1].max())) + 2)
        if u0 >= u1 or v0 >= v1:
            return None
        return u0, v0, u1, v1

    def rays(self, box: tuple[int, int, int, int]) -> tuple[NDArray, NDArray]:
        """Normalised ray coordinates x (1, w) ... as broadcastable arrays x (h, w), y (h, 1)."""
        u0, v0, u1, v1 = box
        Ki = self.r.Ks_inv
        U = np.arange(u0, u1, dtype=np.float64)[None, :]
        V = np.arange(v0, v1, dtype=np.float64)[:, None]
        y = Ki[1, 1] * V + Ki[1, 2]
        x = Ki[0, 0] * U + Ki[0, 1] * V + Ki[0, 2]
        return x, y

    def write(self, box, invz: NDArray, alpha: NDArray, col: NDArray, ident: int) -> None:
        """Depth-tested write of colours ``col`` ((h, w, C) or (C,)) with coverage ``alpha`` (h, w) in
        [0, 1]: blended over what is drawn; the depth (and id) is set where ``alpha >= 0.5``.
        """
        u0, v0, u1, v1 = box
        zb = self.zbuf[v0:v1, u0:u1]
        a = np.where(invz > zb, alpha, np.float32(0)).astype(np.float32, copy=False)
        solid = a >= 0.5
        if not (a > 0).any():
            return
        np.copyto(zb, invz, where=solid, casting="unsafe")
        cv = self.canvas[v0:v1, u0:u1]
        a3 = a[:, :, None]
        c = np.asarray(col, np.float32)
        if c.ndim == 1:
            c = c[None, None, :]
        cv[:] = (cv * (np.float32(1) - a3) + c * a3 + np.float32(0.5)).astype(np.uint8)
        if self.ids is not None:
            np.copyto(self.ids[v0:v1, u0:u1], ident, where=solid, casting="unsafe")
            if ident and solid.any():
                self.idents.add(int(ident))

    def plane(self, f: _Face, box) -> tuple[NDArray, ...]:
        """Face coordinates (a, b) of every ray in ``box``, their gradients' norms (m per canvas pixel,
        taken at the face centre: the coverage ramp's width, which does not move the edges) and the
        inverse depth; invz <= 0 where the ray misses the plane in front of the camera.
        """
        u0, v0, u1, v1 = box
        H = np.column_stack([f.e1, f.e2, f.o])
        shift = np.array([[1.0, 0, u0], [0, 1.0, v0], [0, 0, 1.0]])
        M = self.r.Ks_inv @ shift  # ROI pixel (U, V, 1) -> ray (x, y, 1)
        G = np.linalg.inv(H) @ M
        # gradients at the face centre
        pc = f.o + 0.5 * f.la * f.e1 + 0.5 * f.lb * f.e2
        uc = np.linalg.solve(M, pc / pc[2])
        wc = G[2] @ uc
        ac, bc = (G[0] @ uc) / wc, (G[1] @ uc) / wc
        ga = float(np.hypot(G[0, 0] - ac * G[2, 0], G[0, 1] - ac * G[2, 1]) / abs(wc))
        gb = float(np.hypot(G[1, 0] - bc * G[2, 0], G[1, 1] - bc * G[2, 1]) / abs(wc))
        G = G.astype(np.float32)
        U = np.arange(u1 - u0, dtype=np.float32)[None, :]
        V = np.arange(v1 - v0, dtype=np.float32)[:, None]
        w = G[2, 0] * U + (G[2, 1] * V + G[2, 2])
        a = (G[0, 0] * U + (G[0, 1] * V + G[0, 2])) / w
        b = (G[1, 0] * U + (G[1, 1] * V + G[1, 2])) / w
        nM = (f.n @ M / float(f.n @ f.o)).astype(np.float32)
        invz = nM[0] * U + (nM[1] * V + nM[2])
        return a, b, ga, gb, invz

    @staticmethod
    def ramp(d_px: NDArray) -> NDArray:
        """Coverage of a pixel by a half-plane whose edge is ``d_px`` pixels from its centre (box filter
        of a straight edge, exact for edges along the pixel grid, unbiased otherwise).
        """
        return np.clip(d_px + np.float32(0.5), np.float32(0), np.float32(1))

    def rect_alpha(self, a, b, ga, gb, la, lb, invz) -> NDArray:
        al = self.ramp(np.minimum(a, np.float32(la) - a) * np.float32(1 / ga))
        al *= self.ramp(np.minimum(b, np.float32(lb) - b) * np.float32(1 / gb))
        al[invz <= 0] = 0
        return al

    # ---------------------------------------------------------------------------- primitives
    def ground_box(self, T_cam_obj: NDArray, p: BoxPrim) -> None:
        """Faces of a ground box, filled without depth test (sub-pixel edges do not matter here)."""
        faces = [f for f in _box_faces(T_cam_obj, p.size) if f.n @ f.o < 0]
        faces.sort(key=lambda f: -np.linalg.norm(f.o + 0.5 * f.la * f.e1 + 0.5 * f.lb * f.e2))
        for f in faces:
            poly = _clip_near(f.corners())
            if len(poly) < 3:
                continue
            uv = self.r.project_canvas(poly)
            uv = np.clip(uv, -1e6, 1e6)
            pts = np.rint(uv * 16).astype(np.int32).reshape(-1, 1, 2)
            col = self.color(p.color_bgr, self.shade(f.n))
            cv2.fillPoly(self.canvas, [pts], [float(c) for c in np.rint(col)], cv2.LINE_8, 4)

    def box(self, T_cam_obj: NDArray, p: BoxPrim) -> None:
        for k, f in enumerate(_box_faces(T_cam_obj, p.size)):
            if f.n @ f.o >= 0:  # back face
                continue
            box = self.roi(_clip_near(f.corners()))
            if box is None:
                continue
            a, b, ga, gb, invz = self.plane(f, box)
            alpha = self.rect_alpha(a, b, ga, gb, f.la, f.lb, invz)
            if not (alpha > 0).any():
                continue
            k_shade = self.shade(f.n)
            if k == 0 and p.texture is not None:
                col = self._textured(a - f.la / 2, b - f.lb / 2, p, k_shade, box)
            else:
                col = self.color(p.color_bgr, k_shade)
            self.write(box, invz, alpha, col, p.ident)

    def _textured(self, ac: NDArray, bc: NDArray, p: BoxPrim, k_shade: float, box) -> NDArray:
        tex = p.texture if self.C == 3 else cv2.cvtColor(p.texture, cv2.COLOR_BGR2GRAY)
        tw, th = p.texture_size_m if p.texture_size_m is not None else (1.0, 1.0)
        Ht, Wt = tex.shape[:2]
        # choose a texture resolution near the canvas pitch (minification without aliasing)
        pitch = float(
            np.hypot(
                np.diff(ac, axis=1).mean() if ac.shape[1] > 1 else 0,
                np.diff(bc, axis=1).mean() if bc.shape[1] > 1 else 0,
            )
        )
        texel = tw / Wt
        if pitch > 1.5 * texel:
            f = texel / pitch
            Wn, Hn = max(2, round(Wt * f)), max(2, round(Ht * f))
            tex = cv2.resize(tex, (Wn, Hn), interpolation=cv2.INTER_AREA)
            Ht, Wt = tex.shape[:2]
        col_map = ((ac / tw + 0.5) * Wt - 0.5).astype(np.float32)
        row_map = ((bc / th + 0.5) * Ht - 0.5).astype(np.float32)
        sampled = cv2.remap(tex, col_map, row_map, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        sampled = sampled.reshape(sampled.shape[0], sampled.shape[1], -1).astype(np.float32)
        inside = (np.abs(ac) <= tw / 2) & (np.abs(bc) <= th / 2)
        face = self.color(p.color_bgr, 1.0).astype(np.float32)
        out = np.where(inside[:, :, None], sampled, face[None, None, :])
        return out * np.float32(k_shade)

    def cylinder(self, T_cam_obj: NDArray, p: CylinderPrim) -> None:
        R, t = T_cam_obj[:3, :3], T_cam_obj[:3, 3]
        r, hh = p.radius, p.height / 2
        ang = np.linspace(0, 2 * np.pi, 48, endpoint=False)
        ring = np.column_stack([r * np.cos(ang), r * np.sin(ang), np.zeros_like(ang)]) * [1.02, 1.02, 1.0]
        zs = np.linspace(-hh, hh, 2)
        pc = (np.vstack([ring + [0, 0, z] for z in zs])) @ R.T + t
        if np.any(pc[:, 2] < _NEAR):
            # crosses the near plane: bound what lies in front by a dense sampling of the surface
            zs = np.linspace(-hh, hh, 64)
            pc = (np.vstack([ring + [0, 0, z] for z in zs])) @ R.T + t
            pc = pc[pc[:, 2] >= _NEAR]
        box = self.roi(pc)
        if box is None:
            return
        x, y = self.rays(box)
        shape = np.broadcast_shapes(x.shape, y.shape)
        x = np.broadcast_to(x, shape)
        y = np.broadcast_to(y, shape)
        # ray s * d (d = (x, y, 1), s = depth) in the cylinder frame: c + s e
        c = -R.T @ t
        ex = R[0, 0] * x + R[1, 0] * y + R[2, 0]
        ey = R[0, 1] * x + R[1, 1] * y + R[2, 1]
        ez = R[0, 2] * x + R[1, 2] * y + R[2, 2]
        A = ex * ex + ey * ey
        B = 2 * (c[0] * ex + c[1] * ey)
        Cq = c[0] ** 2 + c[1] ** 2 - r * r
        disc = B * B - 4 * A * Cq
        hit = disc >= 0
        with np.errstate(invalid="ignore", divide="ignore"):
            s_side = (-B - np.sqrt(np.where(hit, disc, 0))) / (2 * np.where(A > 0, A, 1))
            zs = c[2] + s_side * ez
            side_ok = hit & (A > 0) & (s_side > _NEAR) & (np.abs(zs) <= hh) & (Cq > 0)
            cap_z = hh if c[2] > hh else (-hh if c[2] < -hh else None)
            if cap_z is not None:
                s_cap = (cap_z - c[2]) / np.where(ez != 0, ez, 1e-30)
                xc, yc = c[0] + s_cap * ex, c[1] + s_cap * ey
                cap_ok = (ez != 0) & (s_cap > _NEAR) & (xc * xc + yc * yc <= r * r)
            else:
                s_cap = np.full(shape, np.inf)
                cap_ok = np.zeros(shape, bool)
        use_cap = cap_ok & (~side_ok | (s_cap < s_side))
        valid = side_ok | cap_ok
        if not valid.any():
            return
        s = np.where(use_cap, s_cap, s_side)
        invz = np.where(valid, 1.0 / np.where(valid, s, 1.0), 0.0)
        # per-pixel Lambertian shading of the side, flat shading of the cap
        nx = (c[0] + s_side * ex) / r
        ny = (c[1] + s_side * ey) / r
        lo = R.T @ self.light  # light direction in the cylinder frame
        k_side = self.opt.ambient + self.opt.diffuse * np.maximum(0.0, -(nx * lo[0] + ny * lo[1]))
        k_cap = self.shade(R[:, 2] * np.sign(cap_z or 1.0))
        k = np.where(use_cap, k_cap, k_side)
        base = self.color(p.color_bgr, 1.0)
        col = k[:, :, None] * base[None, None, :]
        self.write(box, invz, valid, col, p.ident)

    def board(self, T_cam_board: NDArray, p: BoardPrim) -> None:
        R, t = T_cam_board[:3, :3], T_cam_board[:3, 3]
        sq, mg = p.square_m, p.margin_m
        x0, y0 = -sq - mg, -sq - mg
        la, lb = (p.cols + 1) * sq + 2 * mg, (p.rows + 1) * sq + 2 * mg
        o = t + R @ np.array([x0, y0, 0.0])
        n = -R[:, 2]  # the printed face looks along -z of the board
        front = float(n @ o) < 0
        f = _Face(o, R[:, 0], R[:, 1], la, lb, n if front else -n)
        box = self.roi(_clip_near(f.corners()))
        if box is None:
            return
        a, b, ga, gb, invz = self.plane(f, box)
        alpha = self.rect_alpha(a, b, ga, gb, la, lb, invz)
        if not (alpha > 0).any():
            return
        k_shade = self.shade(f.n)
        if not front:
            self.write(box, invz, alpha, self.color(p.back_bgr, k_shade), p.ident)
            return
        # anti-aliased checker: (-1)^floor(g) smoothed across each grid line over one pixel, the
        # product of the two (exact box filter for a grid aligned with the pixels)
        gx, gy = (a + x0) / sq, (b + y0) / sq
        nx, ny = np.rint(gx), np.rint(gy)
        sx = np.where(nx % 2 == 0, 1.0, -1.0) * (2 * self.ramp((gx - nx) * sq / ga) - 1)
        sy = np.where(ny % 2 == 0, 1.0, -1.0) * (2 * self.ramp((gy - ny) * sq / gb) - 1)
        black = 0.5 * (1 + sx * sy) if p.origin_black else 0.5 * (1 - sx * sy)
        # the squares occupy g in [-1, cols] x [-1, rows]; the white margin lies around them
        ix = self.ramp(np.minimum(gx + 1, p.cols - gx) * sq / ga)
        iy = self.ramp(np.minimum(gy + 1, p.rows - gy) * sq / gb)
        black *= ix * iy
        cb = self.color(p.black_bgr, k_shade)
        cw = self.color(p.white_bgr, k_shade)
        col = cw[None, None, :] + black[:, :, None] * (cb - cw)[None, None, :]
        self.write(box, invz, alpha, col, p.ident)

    def sphere(self, T_cam_obj: NDArray, p: SpherePrim) -> None:
        c, r = T_cam_obj[:3, 3], float(p.radius)
        if c[2] + r < _NEAR:
            return
        cube = c + r * np.array([[a, b, e] for a in (-1, 1) for b in (-1, 1) for e in (-1, 1)], float)
        if c[2] - r < _NEAR:  # crosses the near plane: bound what lies in front by surface samples
            g = np.linspace(0, np.pi, 13)
            th, ph = np.meshgrid(g, 2 * g)
            sph = np.column_stack(
                [
                    np.sin(th).ravel() * np.cos(ph).ravel(),
                    np.sin(th).ravel() * np.sin(ph).ravel(),
                    np.cos(th).ravel(),
                ]
            )
            cube = c + 1.05 * r * sph
            cube = cube[cube[:, 2] >= _NEAR]
        box = self.roi(cube)
        if box is None:
            return
        x, y = self.rays(box)
        shape = np.broadcast_shapes(x.shape, y.shape)
        x = np.broadcast_to(x, shape)
        y = np.broadcast_to(y, shape)
        A = x * x + y * y + 1.0
        B = -2.0 * (c[0] * x + c[1] * y + c[2])
        Cq = float(c @ c) - r * r
        disc = B * B - 4 * A * Cq
        hit = disc >= 0
        s = (-B - np.sqrt(np.where(hit, disc, 0.0))) / (2 * A)
        valid = hit & (s > _NEAR) & (Cq > 0)
        if not valid.any():
            return
        invz = np.where(valid, 1.0 / np.where(valid, s, 1.0), 0.0)
        nx, ny, nz = (s * x - c[0]) / r, (s * y - c[1]) / r, (s - c[2]) / r
        L = self.light
        k = self.opt.ambient + self.opt.diffuse * np.maximum(0.0, -(nx * L[0] + ny * L[1] + nz * L[2]))
        base = self.color(p.color_bgr, 1.0)
        self.write(box, invz, valid, k[:, :, None] * base[None, None, :], p.ident)

    def mesh(self, T_cam_obj: NDArray, p: MeshPrim) -> None:
        """Triangles filled far to near into a label image (``cv2.fillConvexPoly``, 1/16 px vertices),
        each labelled pixel's depth from its triangle's plane, then one depth-tested write.
        """
        V = np.asarray(p.vertices, np.float64) @ T_cam_obj[:3, :3].T + T_cam_obj[:3, 3]
        tri = V[np.asarray(p.faces, np.int64)]  # (F, 3, 3)
        z = tri[:, :, 2]
        tri = tri[z.max(axis=1) >= _NEAR]
        if len(tri) == 0:
            return
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        c = np.einsum("ij,ij->i", n, tri[:, 0])  # plane n . p = c
        ok = np.abs(c) > 1e-12 * np.linalg.norm(n, axis=1) + 1e-18  # not seen edge-on
        tri, n, c = tri[ok], n[ok], c[ok]
        if len(tri) == 0:
            return
        n = n / np.linalg.norm(n, axis=1, keepdims=True)
        c = np.einsum("ij,ij->i", n, tri[:, 0])
        flip = c > 0  # two-sided: the normal of the side that faces the camera (c < 0)
        n[flip] *= -1
        c[flip] *= -1
        crossing = tri[:, :, 2].min(axis=1) < _NEAR
        polys: list[NDArray[np.float64]] = []
        if crossing.any():
            polys = [_clip_near(t) for t in tri[crossing]]
        pts_front = np.vstack([tri[~crossing].reshape(-1, 3), *polys]) if polys else tri.reshape(-1, 3)
        box = self.roi(pts_front)
        if box is None:
            return
        u0, v0, u1, v1 = box
        order = np.argsort(-np.linalg.norm(tri.mean(axis=1), axis=1), kind="stable")
        uv = np.empty((len(tri), 3, 2))
        uv[~crossing] = self.r.project_canvas(tri[~crossing].reshape(-1, 3)).reshape(-1, 3, 2)
        P = np.rint((np.clip(uv, -1e6, 1e6) - [u0, v0]) * 16).astype(np.int32)
        clipped = {}
        for j, poly in zip(np.flatnonzero(crossing), polys, strict=True):
            if len(poly) >= 3:
                q = np.clip(self.r.project_canvas(poly), -1e6, 1e6) - [u0, v0]
                clipped[int(j)] = np.rint(q * 16).astype(np.int32)
        label = np.full((v1 - v0, u1 - u0), -1, np.int32)
        for j in order.tolist():
            if crossing[j]:
                if j not in clipped:
                    continue
                cv2.fillConvexPoly(label, clipped[j], j, cv2.LINE_8, 4)
            else:
                cv2.fillConvexPoly(label, P[j], j, cv2.LINE_8, 4)
        hit = label >= 0
        if not hit.any():
            return
        # only the labelled pixels: depth from the triangle's plane, depth test, then plain writes (the
        # coverage is 0 or 1, so blending is replacing)
        vv, uu = np.nonzero(hit)
        lab = label[vv, uu]
        Ki = self.r.Ks_inv
        V, U = vv + float(v0), uu + float(u0)
        x = Ki[0, 0] * U + Ki[0, 1] * V + Ki[0, 2]
        y = Ki[1, 1] * V + Ki[1, 2]
        A = n / c[:, None]  # inverse depth of ray (x, y, 1): A . (x, y, 1)
        invz = A[lab, 0] * x + A[lab, 1] * y + A[lab, 2]
        zb = self.zbuf[v0:v1, u0:u1]
        ok = (invz > 0) & (invz > zb[vv, uu])
        if not ok.any():
            return
        vv, uu, lab, invz = vv[ok], uu[ok], lab[ok], invz[ok]
        zb[vv, uu] = invz
        k = self.opt.ambient + self.opt.diffuse * np.maximum(0.0, -(n @ self.light))
        cols = np.floor(k[:, None] * self.color(p.color_bgr, 1.0)[None, :] + 0.5).astype(np.uint8)
        self.canvas[v0:v1, u0:u1][vv, uu] = cols[lab]
        if self.ids is not None:
            self.ids[v0:v1, u0:u1][vv, uu] = p.ident
            if p.ident:
                self.idents.add(int(p.ident))
