"""Texture templates of the workcell's objects: ORB features of a face image and the map from its
pixels to the object frame; ORB features of an image region of interest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError
from pickplace.vision.features import DescriptorIndex, Features, orb_features
from pickplace.vision.segment import Blob

if TYPE_CHECKING:
    from pickplace.vision.detect_textured import TexturedOptions
    from pickplace.workcell import ObjectSpec

__all__ = ["TemplateModel", "gray_image", "blob_box", "roi_features"]

_MEMO_MAX = 512  # grids and resized textures kept per template (a few MB at most)


@dataclass(frozen=True)
class TemplateModel:
    """An object's texture template: its features (texture pixels) and the map to the object frame.

    Texture pixel ``(u, v)`` (OpenCV pixel centres, the image spanning ``[-0.5, W - 0.5]``) lies on the
    top face at ``x = (u + 0.5) / W * w - w / 2``, ``y = h / 2 - (v + 0.5) / H * h``, ``z = height / 2``
    (image x along the object's +x, image down along the object's -y, centre at the face centre).
    ``half_turn_corr`` is the texture's correlation with itself turned by half a turn: low, and a match
    cannot mistake one for the other. Grids and resized copies of the texture are computed once and kept
    (:meth:`grid_px`, :meth:`resized`): the detection asks for the same ones for every face.
    """

    name: str
    gray: NDArray[np.uint8]
    features: Features
    index: DescriptorIndex = field(repr=False, compare=False)
    size_m: tuple[float, float] = (0.0, 0.0)
    z_top: float = 0.0
    half_turn_corr: float = 1.0
    _memo: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def _cached(self, key: tuple, make):
        out = self._memo.get(key)
        if out is None:
            if len(self._memo) >= _MEMO_MAX:  # many sizes seen: start again rather than grow
                self._memo.clear()
            out = make()
            for a in out if isinstance(out, tuple) else (out,):
                a.setflags(write=False)  # shared by every caller
            self._memo[key] = out
        return out

    @property
    def size_px(self) -> tuple[int, int]:
        """``(width, height)`` of the texture image in pixels."""
        return int(self.gray.shape[1]), int(self.gray.shape[0])

    def corners_px(self) -> NDArray[np.float64]:
        """Texture image corners (4, 2): top-left, top-right, bottom-right, bottom-left (read-only)."""
        w, h = self.size_px
        return self._cached(
            ("corners",),
            lambda: np.array([[-0.5, -0.5], [w - 0.5, -0.5], [w - 0.5, h - 0.5], [-0.5, h - 0.5]]),
        )

    def grid_px(self, n: int, inset: float = 0.06) -> NDArray[np.float64]:
        """An ``n x n`` grid of texture points (n*n, 2), inset from the edges by a fraction (read-only)."""

        def make() -> NDArray[np.float64]:
            w, h = self.size_px
            u = np.linspace(-0.5 + inset * w, w - 0.5 - inset * w, n)
            v = np.linspace(-0.5 + inset * h, h - 0.5 - inset * h, n)
            uu, vv = np.meshgrid(u, v)
            return np.column_stack([uu.ravel(), vv.ravel()])

        return self._cached(("grid", int(n), float(inset)), make)

    def grid_obj(self, n: int, inset: float = 0.06) -> NDArray[np.float64]:
        """:meth:`to_object` of :meth:`grid_px` (n*n, 3) (read-only, made once)."""
        return self._cached(
            ("grid_obj", int(n), float(inset)), lambda: self.to_object(self.grid_px(n, inset))
        )

    def corners_obj(self) -> NDArray[np.float64]:
        """:meth:`to_object` of :meth:`corners_px` (4, 3) (read-only, made once)."""
        return self._cached(("corners_obj",), lambda: self.to_object(self.corners_px()))

    def size_at(self, scale: float, step: int = 4) -> tuple[int, int]:
        """``(width, height)`` of the texture resized by about ``scale``: the width rounded to a multiple
        of ``step`` pixels (so that the faces of a stream of images ask for a few sizes, each made
        once: :meth:`resized`), the height keeping the aspect; at most the texture's own size.
        """
        w, h = self.size_px
        sw = min(w, max(step, step * round(w * scale / step)))
        return sw, (h if sw == w else max(1, round(sw * h / w)))

    def resized(self, size: tuple[int, int]) -> NDArray[np.uint8]:
        """The grey texture resized to ``size`` = ``(width, height)`` pixels (``INTER_AREA``; read-only)."""
        sw, sh = int(size[0]), int(size[1])
        if (sw, sh) == self.size_px:
            return self.gray
        return self._cached(
            ("resized", sw, sh), lambda: cv2.resize(self.gray, (sw, sh), interpolation=cv2.INTER_AREA)
        )

    def samples(self, size: tuple[int, int], border: int) -> tuple[NDArray, NDArray]:
        """The texture resized to ``size`` = ``(width, height)`` without a border of ``border`` pixels:
        its values (N,) float64 and their points on the face in the object frame (N, 3) (read-only).
        """

        def make() -> tuple[NDArray, NDArray]:
            w, h = self.size_px
            b = int(border)
            small = self.resized(size)
            sh, sw = small.shape
            jj, ii = np.mgrid[b : sh - b, b : sw - b]
            vals = small[jj, ii].ravel().astype(np.float64)
            uv = np.column_stack([(ii.ravel() + 0.5) * (w / sw) - 0.5, (jj.ravel() + 0.5) * (h / sh) - 0.5])
            return vals, np.ascontiguousarray(self.to_object(uv))

        return self._cached(("samples", int(size[0]), int(size[1]), int(border)), make)

    def samples_std(self, size: tuple[int, int], border: int) -> float:
        """The standard deviation of :meth:`samples`' values (made once per size and border)."""
        key = ("samples_std", int(size[0]), int(size[1]), int(border))
        out = self._memo.get(key)
        if out is None:
            vals = self.samples(size, border)[0]
            if len(self._memo) >= _MEMO_MAX:
                self._memo.clear()
            out = self._memo[key] = float(np.std(vals))
        return out

    def to_object(self, uv: ArrayLike) -> NDArray[np.float64]:
        """Texture pixels (N, 2) -> points on the top face in the object frame (N, 3)."""
        uv = np.asarray(uv, dtype=float).reshape(-1, 2)
        w, h = self.size_px
        x = (uv[:, 0] + 0.5) / w * self.size_m[0] - self.size_m[0] / 2
        y = self.size_m[1] / 2 - (uv[:, 1] + 0.5) / h * self.size_m[1]
        return np.column_stack([x, y, np.full(len(uv), self.z_top)])

    @staticmethod
    def build(spec: ObjectSpec, options: TexturedOptions | None = None) -> TemplateModel:
        """Template of an ``ObjectSpec`` with a texture (features at ``options.template_scales``)."""
        if options is None:
            from pickplace.vision.detect_textured import TexturedOptions

            options = TexturedOptions()
        opt = options
        tex = spec.texture
        if tex is None:
            raise InputError(f"object '{spec.name}': no texture to build a template from")
        if tex.size_m is None or len(tex.size_m) != 2 or min(tex.size_m) <= 0:
            raise InputError(
                f"object '{spec.name}': texture {tex.image} has no physical size — "
                "give texture.size_m: [width, height] in the workcell"
            )
        img = cv2.imread(str(tex.image), cv2.IMREAD_COLOR)
        if img is None:
            raise InputError(f"{tex.image}: cannot read the texture image of object '{spec.name}'")
        gray = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
        parts = []
        for s in opt.template_scales:
            small = gray if s == 1.0 else cv2.resize(gray, None, fx=s, fy=s, interpolation=cv2.INTER_AREA)
            f = orb_features(
                small,
                None,
                opt.n_template_features,
                fast_threshold=opt.fast_threshold,
                edge_threshold=15,
                patch_size=31,
            )
            # back to texture pixels: x_orig = (x_small + 0.5) / s - 0.5
            parts.append(f.transformed(1.0 / s, (0.5 / s - 0.5, 0.5 / s - 0.5)))
        feats = Features.concatenate(parts)
        if len(feats) < 8:
            raise InputError(
                f"{tex.image}: only {len(feats)} ORB features in the texture of "
                f"'{spec.name}' — use a texture with more detail"
            )
        return TemplateModel(
            spec.name,
            gray,
            feats,
            DescriptorIndex(feats.descriptors, exact=opt.exact_matching),
            (float(tex.size_m[0]), float(tex.size_m[1])),
            spec.height / 2.0,
            _half_turn_corr(gray),
        )


def _half_turn_corr(gray: NDArray) -> float:
    """Correlation of a texture with itself turned by half a turn (1: the turn cannot be told)."""
    g = cv2.resize(gray, (64, 64), interpolation=cv2.INTER_AREA).astype(np.float64)
    a, b = g.ravel(), g[::-1, ::-1].ravel()
    if a.std() < 1e-9:
        return 1.0
    return float(np.corrcoef(a, b)[0, 1])


def gray_image(img: NDArray) -> NDArray[np.uint8]:
    """A grey copy of a BGR image (a grey image as it is)."""
    return cv2.cvtColor(img, cv2.COLOR_BGR2GRAY) if img.ndim == 3 else img


def blob_box(b: Blob, s: float, margin: int, shape: tuple[int, int]) -> tuple[int, int, int, int]:
    """Full-size ROI (x0, y0, x1, y1) of a blob found at scale ``s``."""
    x, y, w, h = b.bbox
    x0 = math.floor(x / s) - margin
    y0 = math.floor(y / s) - margin
    x1 = math.ceil((x + w) / s) + margin
    y1 = math.ceil((y + h) / s) + margin
    H, W = shape
    return max(0, x0), max(0, y0), min(W, x1), min(H, y1)


def roi_features(
    image: NDArray,
    blob_mask_small: NDArray,
    box: tuple[int, int, int, int],
    s_seg: float,
    opt: TexturedOptions,
    object_px: float | None = None,
) -> Features:
    """ORB features in a ROI (upsampled), keypoints inside the blob; returned in full-image pixels
    (points and descriptors: sizes and angles NaN).

    ``image`` is grey (H, W) or BGR (H, W, 3) (then only the ROI is converted). ``object_px``: the
    expected size of one object in the image (pixels), when known; a region holding several touching
    objects is then upsampled as one holding one, with more features.
    """
    x0, y0, x1, y1 = box
    crop = image[y0:y1, x0:x1]
    if crop.size == 0:
        return Features.empty()
    crop = gray_image(crop)  # only the region is converted
    # the upsampling is set by one object's size, and the feature count grows with the region
    ext = long = max(x1 - x0, y1 - y0)
    if object_px is not None and object_px > 0:
        ext = min(long, object_px)
    f = float(min(max(opt.roi_target_px / max(ext, 1), 1.0), opt.max_roi_upscale))
    # a face the largest upsampling does not bring to the working size is blurred by it: more
    # features, found on more (coarser) levels
    small = opt.roi_target_px / max(ext, 1) > opt.max_roi_upscale
    n_base, n_levels = (
        (opt.small_roi_features, opt.small_roi_levels) if small else (opt.n_roi_features, opt.n_levels)
    )
    n_feat = int(n_base * min(max(long / max(ext, 1), 1.0), 3.0) ** 2)
    if f > 1.0:
        crop = cv2.resize(crop, (round((x1 - x0) * f), round((y1 - y0) * f)), interpolation=cv2.INTER_LINEAR)
    hh, ww = crop.shape[:2]
    fx, fy = ww / (x1 - x0), hh / (y1 - y0)
    # ROI pixel -> full image: X = (x_r + 0.5) / fx - 0.5 + x0; full -> segmentation image:
    # x_s = (X + 0.5) * s - 0.5. The blob mask is pulled onto the ROI grid with that map, dilated a bit.
    s = s_seg
    M = np.array([[s / fx, 0.0, (0.5 / fx + x0) * s - 0.5], [0.0, s / fy, (0.5 / fy + y0) * s - 0.5]])
    m = cv2.warpAffine(blob_mask_small, M, (ww, hh), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP)
    m = cv2.dilate(m, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (9, 9)))
    feats = orb_features(
        crop,
        m,
        n_feat,
        fast_threshold=opt.fast_threshold,
        edge_threshold=15,
        patch_size=31,
        n_levels=n_levels,
        geometry=False,  # (the detection uses points and descriptors only)
    )
    pts = np.column_stack(
        [(feats.points[:, 0] + 0.5) / fx - 0.5 + x0, (feats.points[:, 1] + 0.5) / fy - 0.5 + y0]
    )
    return Features(pts, feats.descriptors, feats.sizes / fx, feats.angles)
