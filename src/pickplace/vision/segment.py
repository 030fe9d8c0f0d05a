"""Colour segmentation: HSV thresholds (with hue wrap-around), morphology, contours filtered by shape.

OpenCV's HSV scale: H 0-179, S and V 0-255. A range whose lower hue is above its upper hue wraps through
0 (red: ``lower H = 170, upper H = 8`` keeps 170..179 and 0..8). Contours are returned as ``(N, 2)``
float64 arrays (OpenCV's ``(N, 1, 2)`` int32 is converted here).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["SegmentOptions", "Blob", "hsv_mask", "hsv_masks", "clean_mask", "find_blobs", "segment"]


@dataclass(frozen=True)
class SegmentOptions:
    """Segmentation parameters.

    Attributes
    ----------
    open_px, close_px : int
        Sizes of the elliptic structuring elements of the opening (removes specks) and the closing
        (fills holes left by dark texture strokes); 0 skips the step.
    min_area_px, max_area_px : float
        Accepted contour area range (pixels of the image given).
    min_solidity : float
        Minimum contour area / convex hull area (a box or a can seen from any side is convex).
    max_aspect : float
        Maximum long / short side of the min-area rectangle.
    max_blobs : int
        Keep at most this many blobs, largest first.
    fill_holes : bool
        Fill the holes of each kept contour in its mask.
    """

    open_px: int = 3
    close_px: int = 9
    min_area_px: float = 150.0
    max_area_px: float = float("inf")
    min_solidity: float = 0.80
    max_aspect: float = 6.0
    max_blobs: int = 5
    fill_holes: bool = True


@dataclass(frozen=True)
class Blob:
    """One segmented region.

    Attributes
    ----------
    contour : ndarray, shape (N, 2), float64
        Outer contour (pixels).
    area : float
        Contour area (pixels).
    centroid : ndarray, shape (2,)
        Centroid of the filled contour (image moments).
    rect_center : ndarray, shape (2,)
    rect_size : ndarray, shape (2,)
        ``(width, height)`` of the min-area rectangle.
    rect_angle_deg : float
        Its angle, as ``cv2.minAreaRect`` gives it.
    solidity : float
        Area over convex hull area.
    bbox : tuple of int
        ``(x, y, w, h)`` bounding box.
    mask : ndarray, shape (H, W), uint8
        255 inside the (hole-filled) contour.
    """

    contour: NDArray[np.float64]
    area: float
    centroid: NDArray[np.float64]
    rect_center: NDArray[np.float64]
    rect_size: NDArray[np.float64]
    rect_angle_deg: float
    solidity: float
    bbox: tuple[int, int, int, int]
    mask: NDArray[np.uint8]

    @property
    def aspect(self) -> float:
        """Long side over short side of the min-area rectangle (>= 1)."""
        s = np.sort(self.rect_size)
        return float(s[1] / max(s[0], 1e-9))

    def rect_corners(self) -> NDArray[np.float64]:
        """Corners of the min-area rectangle (4, 2)."""
        r = (
            (float(self.rect_center[0]), float(self.rect_center[1])),
            (float(self.rect_size[0]), float(self.rect_size[1])),
            self.rect_angle_deg,
        )
        return cv2.boxPoints(r).astype(np.float64).reshape(4, 2)

    def to_dict(self) -> dict:
        """The blob as plain data (arrays as lists)."""
        return {
            "area": self.area,
            "centroid": self.centroid.tolist(),
            "rect_center": self.rect_center.tolist(),
            "rect_size": self.rect_size.tolist(),
            "rect_angle_deg": self.rect_angle_deg,
            "solidity": self.solidity,
            "bbox": list(self.bbox),
        }


def hsv_mask(
    image_bgr: NDArray, lower: ArrayLike, upper: ArrayLike, *, hsv: NDArray | None = None
) -> NDArray[np.uint8]:
    """Pixels inside an HSV range (255) with hue wrap-around.

    Parameters
    ----------
    image_bgr : ndarray, shape (H, W, 3), uint8
    lower, upper : array-like, shape (3,)
        ``(H, S, V)`` bounds, inclusive; ``lower[0] > upper[0]`` wraps the hue through 0.
    hsv : ndarray, shape (H, W, 3), optional
        The image already converted with ``cv2.COLOR_BGR2HSV`` (saves the conversion per object).

    Returns
    -------
    ndarray, shape (H, W), uint8
    """
    if hsv is None:
        img = np.asarray(image_bgr)
        if img.ndim != 3 or img.shape[2] != 3:
            raise ValueError(f"colour segmentation needs a BGR image (H, W, 3), got {img.shape}")
        hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    lo = np.asarray(lower, dtype=np.int64).reshape(3)
    hi = np.asarray(upper, dtype=np.int64).reshape(3)
    if lo[0] <= hi[0]:
        return cv2.inRange(hsv, lo.astype(np.uint8), hi.astype(np.uint8))
    a = cv2.inRange(hsv, np.array([lo[0], lo[1], lo[2]], np.uint8), np.array([179, hi[1], hi[2]], np.uint8))
    b = cv2.inRange(hsv, np.array([0, lo[1], lo[2]], np.uint8), np.array([hi[0], hi[1], hi[2]], np.uint8))
    return cv2.bitwise_or(a, b)


def hsv_masks(
    hsv: NDArray, ranges: list[tuple[ArrayLike, ArrayLike]], *, boxes: bool = False
) -> list[NDArray[np.uint8]] | tuple[list[NDArray[np.uint8]], list[tuple[int, int, int, int]]]:
    """The masks of several HSV ranges, each as :func:`hsv_mask` gives it, from one pass over the image
    per eight ranges (a compiled loop over three lookup tables: one test per pixel for all objects,
    where ``cv2.inRange`` passes over the image once per range, twice for a hue wrapping through 0).

    Parameters
    ----------
    hsv : ndarray, shape (H, W, 3), uint8
        The image converted with ``cv2.COLOR_BGR2HSV``.
    ranges : list of (lower, upper)
        HSV bounds as for :func:`hsv_mask`.
    boxes : bool
        Also return each mask's bounding box, found in the same pass (then :func:`segment` need not
        search the whole mask for it: ``raw_box``).

    Returns
    -------
    masks : list of ndarray, shape (H, W), uint8
        One mask per range.
    boxes : list of tuple of int
        With ``boxes``: per mask ``(x, y, w, h)`` as ``cv2.boundingRect`` gives it (zeros when empty).
    """
    from pickplace.vision._kernels import hsv_lut_masks

    hsv = np.ascontiguousarray(hsv, dtype=np.uint8)
    # the bounds as hsv_mask casts them
    bounds = [
        tuple(int(x) for x in np.r_[np.asarray(lo, np.int64).reshape(3), np.asarray(hi, np.int64).reshape(3)])
        for lo, hi in ranges
    ]
    out: list[NDArray[np.uint8]] = []
    bbs: list[tuple[int, int, int, int]] = []
    for g in range(0, len(bounds), 8):
        group = tuple(bounds[g : g + 8])
        masks, bb = hsv_lut_masks(hsv, _range_lut(group), len(group))
        out.extend(masks)
        bbs.extend((int(b[0]), int(b[1]), int(b[2]), int(b[3])) for b in bb)
    return (out, bbs) if boxes else out


@functools.lru_cache(maxsize=64)
def _range_lut(group: tuple[tuple[int, ...], ...]) -> NDArray[np.uint8]:
    """The lookup table (256, 3) of up to 8 HSV ranges ``(h0, s0, v0, h1, s1, v1)``: bit ``j`` of
    ``lut[x, c]`` is set where value ``x`` of channel ``c`` lies in range ``j`` (made once per set of
    ranges, shared: not to be written; left writable so that the compiled kernel keeps the one
    specialisation ``_kernels.warm_up`` makes).
    """
    v = np.arange(256)
    lut = np.zeros((256, 3), np.uint8)
    for j, b in enumerate(group):
        lo = np.array(b[:3], np.int64).astype(np.uint8).astype(np.int64)
        hi = np.array(b[3:], np.int64).astype(np.uint8).astype(np.int64)
        if lo[0] <= hi[0]:
            h_ok = (v >= lo[0]) & (v <= hi[0])
        else:  # through 0: lo..179 or 0..hi
            h_ok = ((v >= lo[0]) & (v <= 179)) | (v <= hi[0])
        for c, ok in enumerate((h_ok, (v >= lo[1]) & (v <= hi[1]), (v >= lo[2]) & (v <= hi[2]))):
            lut[ok, c] |= np.uint8(1 << j)
    return lut


def _kernel(n: int) -> NDArray[np.uint8]:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (int(n), int(n)))


def clean_mask(mask: NDArray, open_px: int = 3, close_px: int = 9) -> NDArray[np.uint8]:
    """Opening then closing with elliptic kernels (sizes in pixels, 0 skips)."""
    m = (np.asarray(mask) > 0).astype(np.uint8) * 255
    if open_px and open_px > 1:
        m = cv2.morphologyEx(m, cv2.MORPH_OPEN, _kernel(open_px))
    if close_px and close_px > 1:
        m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, _kernel(close_px))
    return m


def find_blobs(mask: NDArray, options: SegmentOptions | None = None) -> list[Blob]:
    """Outer contours of a binary mask that pass the area and shape filters, largest first.

    Parameters
    ----------
    mask : ndarray, shape (H, W)
        Non-zero = foreground.
    options : SegmentOptions, optional

    Returns
    -------
    list of Blob
    """
    return _find_blobs(mask, options or SegmentOptions())


def _find_blobs(
    mask: NDArray, opt: SegmentOptions, within: tuple[int, int, int, int] | None = None
) -> list[Blob]:
    """:func:`find_blobs`; ``within``: ``(x, y, w, h)`` holding every non-zero pixel, when known (the
    bounding box is then looked for in it, not in the whole mask).
    """
    m = np.asarray(mask)
    if m.dtype != np.uint8:
        m = (m > 0).astype(np.uint8)
    # contours of the part holding the foreground only (a pixel of background around it: the same
    # contours as of the whole image, found in a fraction of its pixels); only that part is made binary
    x, y, w, h = _grown_box(m, 1, within)
    if w == 0:
        return []
    sub = (m[y : y + h, x : x + w] > 0).astype(np.uint8)
    contours, _ = cv2.findContours(sub, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE, offset=(x, y))
    cands = []
    for c in contours:
        area = float(cv2.contourArea(c))
        if area < opt.min_area_px or area > opt.max_area_px:
            continue
        hull_area = float(cv2.contourArea(cv2.convexHull(c)))
        solidity = area / hull_area if hull_area > 0 else 0.0
        if solidity < opt.min_solidity:
            continue
        (cx, cy), (w, h), ang = cv2.minAreaRect(c)
        if max(w, h) / max(min(w, h), 1e-9) > opt.max_aspect:
            continue
        cands.append((area, c, solidity, (cx, cy), (w, h), ang))
    cands.sort(key=lambda t: -t[0])
    out = []
    for area, c, solidity, rc, rs, ang in cands[: opt.max_blobs]:
        bm = np.zeros(m.shape, np.uint8)
        if opt.fill_holes:
            cv2.drawContours(bm, [c], -1, 255, thickness=cv2.FILLED)
        else:
            cv2.drawContours(bm, [c], -1, 1, thickness=cv2.FILLED)
            bm[y : y + h, x : x + w] &= sub
            bm *= 255
        mom = cv2.moments(c)
        cen = (
            np.array([mom["m10"] / mom["m00"], mom["m01"] / mom["m00"]])
            if mom["m00"] > 0
            else np.asarray(rc, dtype=float)
        )
        out.append(
            Blob(
                c.reshape(-1, 2).astype(np.float64),
                area,
                cen,
                np.asarray(rc, dtype=float),
                np.asarray(rs, dtype=float),
                float(ang),
                solidity,
                tuple(int(v) for v in cv2.boundingRect(c)),
                bm,
            )
        )
    return out


def segment(
    image_bgr: NDArray,
    lower: ArrayLike,
    upper: ArrayLike,
    options: SegmentOptions | None = None,
    *,
    hsv: NDArray | None = None,
    raw: NDArray | None = None,
    raw_box: tuple[int, int, int, int] | None = None,
) -> tuple[NDArray[np.uint8], list[Blob]]:
    """HSV threshold + morphology + contour filtering for one colour range.

    Parameters
    ----------
    image_bgr : ndarray, shape (H, W, 3), uint8
    lower, upper : array-like, shape (3,)
        HSV range (see :func:`hsv_mask`).
    options : SegmentOptions, optional
    hsv : ndarray, shape (H, W, 3), optional
        Precomputed HSV image.
    raw : ndarray, shape (H, W), uint8, optional
        The range's mask already made (:func:`hsv_masks`); then ``hsv`` is not needed.
    raw_box : tuple of int, optional
        ``raw``'s bounding box ``(x, y, w, h)`` (``hsv_masks(boxes=True)``), when known.

    Returns
    -------
    mask : ndarray, shape (H, W), uint8
        The cleaned mask (all blobs, before the shape filter).
    blobs : list of Blob
        Accepted regions, largest first.
    """
    opt = options or SegmentOptions()
    if raw is None:
        raw, raw_box = hsv_mask(image_bgr, lower, upper, hsv=hsv), None
    # the morphology on the part that holds the colour only: with a margin of the opening's size plus
    # twice the closing's, the result is the whole image's (outside it both steps give background)
    margin = max(opt.open_px, 0) + 2 * max(opt.close_px, 0) + 2
    if raw_box is None:
        x, y, w, h = _grown_box(raw, margin)
    else:
        x, y, w, h = _grow(raw_box, margin, raw.shape)
    m = np.zeros_like(raw)
    if w == 0:
        return m, []
    m[y : y + h, x : x + w] = clean_mask(raw[y : y + h, x : x + w], opt.open_px, opt.close_px)
    return m, _find_blobs(m, opt, (x, y, w, h))


def _grown_box(
    mask: NDArray, margin: int, within: tuple[int, int, int, int] | None = None
) -> tuple[int, int, int, int]:
    """``(x, y, w, h)`` of the non-zero pixels of a mask (H, W), grown by ``margin`` within the image
    (empty when there are none); ``within``: a box known to hold them all (searched instead of the mask).
    """
    if within is None:
        x, y, w, h = cv2.boundingRect(mask)
    else:
        a, b, c, d = within
        x, y, w, h = cv2.boundingRect(mask[b : b + d, a : a + c])
        x, y = x + a, y + b
    return _grow((x, y, w, h), margin, mask.shape)


def _grow(box: tuple[int, int, int, int], margin: int, shape: tuple[int, ...]) -> tuple[int, int, int, int]:
    """A box ``(x, y, w, h)`` grown by ``margin`` within an image of ``shape`` (empty stays empty)."""
    x, y, w, h = box
    if w == 0 or h == 0:
        return 0, 0, 0, 0
    H, W = shape[:2]
    x0, y0 = max(0, x - margin), max(0, y - margin)
    return x0, y0, min(W, x + w + margin) - x0, min(H, y + h + margin) - y0
