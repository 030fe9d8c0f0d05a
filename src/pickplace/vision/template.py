"""Texture templates from photos: crop and rectify an object's face given its four corners."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError
from pickplace.vision.features import is_convex_quad, orb_features

__all__ = ["TemplateResult", "rectify_template", "parse_corners", "template_yaml_snippet"]

#: Largest template :func:`rectify_template` makes: pixels a side, and pixels in all.
_MAX_SIDE_PX = 4096
_MAX_PIXELS = 16_000_000


@dataclass(frozen=True)
class TemplateResult:
    """A rectified template.

    Attributes
    ----------
    image : ndarray, shape (h, w, 3), uint8
        The face, upright: image x along the object's +x, image down along its -y.
    size_m : tuple of float
        Physical (width, height) of the face (m).
    n_features : int
        ORB features found in the template (a template needs texture to be matched).
    """

    image: NDArray[np.uint8]
    size_m: tuple[float, float]
    n_features: int

    def to_dict(self) -> dict:
        """Size of the template (pixels and metres) and its feature count, as plain data."""
        return {
            "size_px": [int(self.image.shape[1]), int(self.image.shape[0])],
            "size_m": list(self.size_m),
            "n_features": self.n_features,
        }


def parse_corners(text: str) -> NDArray[np.float64]:
    """``"x1,y1 x2,y2 x3,y3 x4,y4"`` -> (4, 2) pixels."""
    try:
        pts = [tuple(float(v) for v in p.split(",")) for p in text.replace(";", " ").split()]
    except ValueError:
        raise InputError(f"`corners`: expected 'x1,y1 x2,y2 x3,y3 x4,y4', got '{text}'") from None
    if len(pts) != 4 or any(len(p) != 2 for p in pts):
        raise InputError(f"`corners`: expected four 'x,y' pairs separated by spaces, got '{text}'")
    return np.asarray(pts, dtype=np.float64)


def rectify_template(
    photo: NDArray,
    corners: ArrayLike,
    size_m: tuple[float, float],
    px_per_m: float | None = None,
    max_width_px: int = 400,
) -> TemplateResult:
    """Rectify the face given by four corners of a photo into an upright template.

    Parameters
    ----------
    photo : ndarray, shape (H, W, 3), uint8
    corners : array-like, shape (4, 2)
        The face's corners in the photo, in the order top-left, top-right, bottom-right, bottom-left
        of the template (the object's (-x, +y), (+x, +y), (+x, -y), (-x, -y) corners of its top face).
    size_m : tuple of float
        Physical width (along the object's x) and height (along its y) of the face, m.
    px_per_m : float, optional
        Template resolution; default: about the photo's resolution of the face, at most
        ``max_width_px`` wide.
    max_width_px : int

    Returns
    -------
    TemplateResult

    Raises
    ------
    InputError
        Corners that are not a convex quadrilateral inside the photo, a non-positive size, a
        ``px_per_m`` that is not positive or would make a template above 4096 px a side or 16 Mpx in
        all (the message gives the size it would make).
    """
    c = np.asarray(corners, dtype=np.float64).reshape(-1, 2)
    if c.shape != (4, 2):
        raise InputError(f"`corners`: need 4 corners, got {len(c)}")
    w_m, h_m = (float(v) for v in size_m)
    if not (w_m > 0 and h_m > 0):
        raise InputError(f"`size_m`: the template needs a positive physical size, got {size_m}")
    H, W = photo.shape[:2]
    if np.any(c < -0.5) or np.any(c[:, 0] > W - 0.5) or np.any(c[:, 1] > H - 0.5):
        raise InputError(f"`corners`: {c.tolist()} lie outside the {W}x{H} photo")
    if not is_convex_quad(c, min_area=16.0):
        raise InputError(
            "--corners: the four corners must form a convex quadrilateral, in the order "
            "top-left, top-right, bottom-right, bottom-left"
        )
    if px_per_m is None:
        edge = max(np.linalg.norm(c[1] - c[0]), np.linalg.norm(c[2] - c[3]))
        px_per_m = min(edge / w_m, max_width_px / w_m)
    px_per_m = float(px_per_m)
    if not (np.isfinite(px_per_m) and px_per_m > 0):
        raise InputError(f"px_per_m: the template resolution must be a positive number, got {px_per_m}")
    # bound the image before allocating it: --px-per-mm 1000 on a 30 cm face asked for 300,000 px a side
    tw_f, th_f = w_m * px_per_m, h_m * px_per_m
    if max(tw_f, th_f) > _MAX_SIDE_PX or tw_f * th_f > _MAX_PIXELS:
        raise InputError(
            f"px_per_m {px_per_m:g} ({px_per_m / 1000:g} px/mm) would make a {tw_f:.0f}x{th_f:.0f} px "
            f"template for a {w_m * 1000:g}x{h_m * 1000:g} mm face; at most {_MAX_SIDE_PX} px a side and "
            f"{_MAX_PIXELS // 1_000_000} Mpx — lower the resolution (a few px per mm is plenty)"
        )
    tw = max(8, round(tw_f))
    th = max(8, round(th_f))
    dst = np.array([[-0.5, -0.5], [tw - 0.5, -0.5], [tw - 0.5, th - 0.5], [-0.5, th - 0.5]], np.float32)
    M = cv2.getPerspectiveTransform(c.astype(np.float32), dst)
    img = photo if photo.ndim == 3 else cv2.cvtColor(photo, cv2.COLOR_GRAY2BGR)
    out = cv2.warpPerspective(img, M, (tw, th), flags=cv2.INTER_AREA, borderMode=cv2.BORDER_REPLICATE)
    n = len(orb_features(out, None, 1000))
    return TemplateResult(out, (w_m, h_m), n)


def template_yaml_snippet(name: str, image_path: str | Path, size_m: tuple[float, float]) -> str:
    """The workcell YAML lines that attach a texture to object ``name``."""
    return (
        f"# in the workcell's objects list, under '- name: {name}':\n"
        f"    texture: {{image: {image_path}, size_m: [{size_m[0]:.4f}, {size_m[1]:.4f}]}}  # top face\n"
    )
