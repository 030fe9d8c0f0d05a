"""Untextured objects (a can, a plain box): pose from the segmented silhouettes of both images.

Each left region is paired with a right one by the epipolar constraint on their centroids; the pair's
triangulated centroid is the first position. The object is then fitted to both regions' full-resolution
contours: its projected outline (convex hull of the projected top and bottom outlines), axis along the
table normal. The fit is occlusion-tolerant: a contour point *outside* the model's outline is an error,
one *inside* it may be where an occluder cuts the region (a box in front of a can), so its residual is
bounded (``tanh``); a can is then fitted from its top ellipse and the sides that are seen. A cylinder's
rotation about its axis is arbitrary (``symmetric_axis = "z"``); a box's is from the fit (180 deg
ambiguous without texture).

The score is the fraction of the model's projected silhouette that the region covers (mean of both
images); a region much larger than the model (two objects of one colour merged, a wrong size) is
rejected.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from pickplace.calibration.triangulate import triangulate
from pickplace.camera import StereoRig
from pickplace.geometry import make_T, transform_points
from pickplace.vision.checks import CheckOptions
from pickplace.vision.detect_template import blob_box
from pickplace.vision.detection import Detection, not_found
from pickplace.vision.segment import Blob, SegmentOptions, find_blobs, hsv_mask

if TYPE_CHECKING:
    from pickplace.workcell import ObjectSpec, Workcell

__all__ = [
    "SilhouetteOptions",
    "SilhouetteContext",
    "table_frame",
    "frame_from_normal",
    "outline_points",
    "pair_regions",
    "detect_silhouette",
]

_ELL = {n: cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (n, n)) for n in (3, 5, 9)}


@dataclass(frozen=True)
class SilhouetteOptions:
    """The silhouette fit of untextured objects.

    Attributes
    ----------
    points : int
        Contour points per image used by the fit.
    outline_points : int
        Points per circle of a cylinder's model outline.
    max_nfev : int
        Function evaluations of the fit at most.
    contour_offset_px : float
        How far inside the true outline the segmented contour's pixel centres lie (half a pixel in
        principle; 0.6-0.65 measured on anti-aliased renders, where mixed pixels fail the HSV test).
    occlusion_px : float
        Scale of the bounded residual of contour points inside the model's outline (occlusion edges).
    max_epipolar_px : float
        Left/right region centroids farther than this from each other's epipolar line are not paired
        (occlusion moves a region's centroid differently in the two views).
    max_pair_area_ratio : float
        Nor are regions whose areas differ by more than this factor.
    """

    points: int = 40
    outline_points: int = 24
    max_nfev: int = 30
    contour_offset_px: float = 0.6
    occlusion_px: float = 1.5
    max_epipolar_px: float = 40.0
    max_pair_area_ratio: float = 3.0


@dataclass(frozen=True)
class SilhouetteContext:
    """What the fit needs of the rig and the cell: the rig, ``T_base_cam`` and the table normal."""

    rig: StereoRig
    T_base_cam: NDArray[np.float64]
    T_cam_base: NDArray[np.float64]
    table_normal_base: NDArray[np.float64]


def table_frame(workcell: Workcell) -> tuple[NDArray, float | None]:
    """The table normal (3,) in the base frame and its top height (None when the workcell has no table)."""
    if getattr(workcell, "table", None) is None:
        return np.array([0.0, 0.0, 1.0]), None
    obs = {o.name: o for o in workcell.obstacles}
    t = workcell.table
    n = obs[t.obstacle].T_base_obs[:3, 2] if t.obstacle in obs else np.array([0.0, 0.0, 1.0])
    return n / np.linalg.norm(n), float(t.z_top)


def frame_from_normal(n: NDArray, yaw: float) -> NDArray:
    """A rotation (3, 3) whose z axis is ``n`` and whose x axis is the base x rotated by ``yaw`` about n."""
    z = n / np.linalg.norm(n)
    ref = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = ref - z * (z @ ref)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R0 = np.column_stack([x, y, z])
    c, s = np.cos(yaw), np.sin(yaw)
    return R0 @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def outline_points(spec: ObjectSpec, n: int = 32) -> NDArray:
    """Points (M, 3) on the outline of the shape in its frame: the silhouette is their projections'
    convex hull (exact for a box, to 1 - cos(pi/n) of the radius for a cylinder).
    """
    if spec.shape == "box":
        a, b, c = (s / 2 for s in spec.size)
        return np.array([[x, y, z] for x in (-a, a) for y in (-b, b) for z in (-c, c)], float)
    r, h = spec.size[0], spec.size[1]
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    ring = np.column_stack([r * np.cos(t), r * np.sin(t)])
    return np.vstack(
        [np.column_stack([ring, np.full(n, h / 2)]), np.column_stack([ring, np.full(n, -h / 2)])]
    )


def _dist_to_polygon(p: NDArray, poly: NDArray) -> NDArray:
    """Signed distance (N,) of points (N, 2) to the boundary of a convex polygon (M, 2): negative
    inside.
    """
    a = poly
    b = np.concatenate([poly[1:], poly[:1]])
    ab = b - a
    ap = p[:, None, :] - a[None, :, :]
    t = np.clip((ap * ab[None]).sum(-1) / np.maximum((ab**2).sum(-1), 1e-12)[None], 0.0, 1.0)
    d = ap - t[..., None] * ab[None]
    dist = np.sqrt((d**2).sum(-1)).min(axis=1)
    cross = ab[None, :, 0] * ap[..., 1] - ab[None, :, 1] * ap[..., 0]
    area2 = float(np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]))
    inside = np.all(cross * np.sign(area2) >= 0, axis=1)
    return np.where(inside, -dist, dist)


def _hull(uv: NDArray) -> NDArray:
    return cv2.convexHull(uv.astype(np.float32).reshape(-1, 1, 2)).reshape(-1, 2).astype(np.float64)


def pair_regions(
    rig: StereoRig, left: list[Blob], right: list[Blob], scale: float, opt: SilhouetteOptions
) -> list[tuple[Blob, Blob]]:
    """Left/right regions of one colour paired by the epipolar constraint on their centroids and their
    areas (greedy, best pairs first; each region in one pair at most).

    Parameters
    ----------
    rig : StereoRig
    left, right : list of Blob
        Regions found at ``scale`` (pixels of the downscaled images).
    scale : float
    opt : SilhouetteOptions

    Returns
    -------
    list of (Blob, Blob)
    """
    F = rig.fundamental()
    cands = []
    for i, bl in enumerate(left):
        cl = (bl.centroid + 0.5) / scale - 0.5
        line = F @ np.array([cl[0], cl[1], 1.0])
        nrm = np.hypot(line[0], line[1])
        for j, br in enumerate(right):
            cr = (br.centroid + 0.5) / scale - 0.5
            d = abs(line @ np.array([cr[0], cr[1], 1.0])) / max(nrm, 1e-12)
            ratio = max(bl.area, br.area) / max(min(bl.area, br.area), 1e-9)
            if d > opt.max_epipolar_px or ratio > opt.max_pair_area_ratio:
                continue
            cands.append((d / 10.0 + ratio, i, j))
    cands.sort()
    used_l, used_r, out = set(), set(), []
    for _, i, j in cands:
        if i in used_l or j in used_r:
            continue
        used_l.add(i)
        used_r.add(j)
        out.append((left[i], right[j]))
    return out


def _full_res_region(
    im: NDArray, b: Blob, scale: float, spec: ObjectSpec, min_area: float
) -> tuple[NDArray, tuple[int, int, int, int]] | None:
    """The region at full resolution around a downscaled blob: its filled mask (ROI-sized) and ROI.

    Only pixels near the downscaled blob count (a neighbour of the same colour is another region).
    """
    x0, y0, x1, y1 = blob_box(b, scale, 6, im.shape[:2])
    if x1 - x0 < 3 or y1 - y0 < 3:
        return None
    raw = hsv_mask(im[y0:y1, x0:x1], spec.hsv_lower, spec.hsv_upper)
    # the downscaled blob's mask on the ROI's grid (x_s = (X + 0.5) * s - 0.5), dilated
    hh, ww = raw.shape
    M = np.array([[scale, 0.0, (0.5 + x0) * scale - 0.5], [0.0, scale, (0.5 + y0) * scale - 0.5]])
    near = cv2.warpAffine(b.mask, M, (ww, hh), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP)
    near = cv2.dilate(near, _ELL[9])
    m = cv2.morphologyEx(cv2.bitwise_and(raw, near), cv2.MORPH_OPEN, _ELL[3])
    m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, _ELL[9])
    fb = find_blobs(m, SegmentOptions(min_area_px=min_area, min_solidity=0.0, max_aspect=100.0, max_blobs=1))
    if not fb:
        return None
    return fb[0], (x0, y0, x1, y1)


def _yaw_from_rect(ctx: SilhouetteContext, b: Blob, s: float, n: NDArray, p_base: NDArray) -> float:
    """Yaw of a box's long side from the min-area rectangle, back-projected onto the table plane."""
    corners = (b.rect_corners() + 0.5) / s - 0.5
    e = (
        corners[1] - corners[0]
        if np.linalg.norm(corners[1] - corners[0]) >= np.linalg.norm(corners[2] - corners[1])
        else corners[2] - corners[1]
    )
    c = corners.mean(axis=0)
    pts = np.array([c - e / 2, c + e / 2])
    K = ctx.rig.left.K
    uv = cv2.undistortPoints(pts.reshape(-1, 1, 2), K, ctx.rig.left.D).reshape(-1, 2)
    rays = np.column_stack([uv, np.ones(2)]) @ ctx.T_base_cam[:3, :3].T
    o = ctx.T_base_cam[:3, 3]
    t = ((p_base - o) @ n) / (rays @ n)
    P = o + rays * t[:, None]
    d = P[1] - P[0]
    x_ref = frame_from_normal(n, 0.0)
    return float(np.arctan2(d @ x_ref[:, 1], d @ x_ref[:, 0]))


def _coverage(region_mask: NDArray, roi: tuple[int, int, int, int], hull_uv: NDArray) -> tuple[float, float]:
    """(fraction of the model silhouette the region covers, region area outside it / model area)."""
    x0, y0, x1, y1 = roi
    poly = np.zeros_like(region_mask)
    cv2.fillPoly(poly, [np.round((hull_uv - [x0, y0]) * 16).astype(np.int32).reshape(-1, 1, 2)], 255, shift=4)
    model = float(cv2.contourArea(hull_uv.astype(np.float32).reshape(-1, 1, 2)))
    if model <= 1.0:
        return 0.0, np.inf
    inside = float(np.count_nonzero(cv2.bitwise_and(poly, region_mask)))
    # the model's outline is a little larger than the segmented region (anti-aliased edge pixels)
    grown = cv2.dilate(poly, _ELL[5])
    outside = float(np.count_nonzero(cv2.bitwise_and(region_mask, cv2.bitwise_not(grown))))
    return min(1.0, inside / model), outside / model


def detect_silhouette(
    ctx: SilhouetteContext,
    spec: ObjectSpec,
    images: tuple[NDArray, NDArray],
    pair: tuple[Blob, Blob],
    scale: float,
    min_area_px: float,
    opt: SilhouetteOptions,
    checks: CheckOptions,
) -> Detection:
    """Fit one untextured object to a left/right region pair.

    Parameters
    ----------
    ctx : SilhouetteContext
    spec : ObjectSpec
    images : tuple of ndarray, shape (H, W, 3), uint8
        The left and right BGR images.
    pair : tuple of Blob
        Left and right regions (found at ``scale``).
    scale : float
        The segmentation scale.
    min_area_px : float
        Least area of the full-resolution region (pixels).
    opt : SilhouetteOptions
    checks : CheckOptions

    Returns
    -------
    Detection
        ``found=False`` with the reason when a check fails.
    """
    rig = ctx.rig
    bl, br = pair
    bb = (bl, br)
    cl = (bl.centroid + 0.5) / scale - 0.5
    cr = (br.centroid + 0.5) / scale - 0.5
    X0 = triangulate(rig, cl.reshape(1, 2), cr.reshape(1, 2))[0]
    if not np.all(np.isfinite(X0)) or X0[2] <= 0:
        return not_found(
            spec.name, "region centroids do not triangulate in front of the camera", "silhouette", blobs=bb
        )
    contours, regions = [], []
    for im, b in zip(images, pair, strict=True):
        reg = _full_res_region(im, b, scale, spec, min_area_px)
        if reg is None:
            return not_found(spec.name, "region lost at full resolution", "silhouette", blobs=bb)
        fb, roi = reg
        c = fb.contour + np.array([roi[0], roi[1]], float)
        k = max(1, len(c) // opt.points)
        contours.append(c[::k])
        regions.append((fb.mask, roi))
    n = ctx.table_normal_base
    p_base0 = transform_points(ctx.T_base_cam, X0)
    yaw0 = _yaw_from_rect(ctx, bl, scale, n, p_base0) if spec.shape == "box" else 0.0
    outline = outline_points(spec, opt.outline_points)
    sym = spec.shape == "cylinder"
    R0 = frame_from_normal(n, yaw0)
    tau = opt.occlusion_px

    def pose(x: NDArray) -> NDArray:
        if sym:
            return make_T(R0, x[:3])
        c, si = np.cos(x[3] - yaw0), np.sin(x[3] - yaw0)
        return make_T(R0 @ np.array([[c, -si, 0.0], [si, c, 0.0], [0.0, 0.0, 1.0]]), x[:3])

    def hulls(x: NDArray) -> tuple[NDArray, NDArray]:
        pl, pr = rig.project(transform_points(ctx.T_cam_base @ pose(x), outline))
        return _hull(pl), _hull(pr)

    def raw_resid(x: NDArray) -> NDArray:
        hl, hr = hulls(x)
        # boundary pixels' centres lie about half a pixel inside the true outline
        return (
            np.concatenate([_dist_to_polygon(contours[0], hl), _dist_to_polygon(contours[1], hr)])
            + opt.contour_offset_px
        )

    def resid(x: NDArray) -> NDArray:
        r = raw_resid(x)
        # inside the model: perhaps an occlusion edge, so bounded; outside: a plain error
        return np.where(r < 0, tau * np.tanh(r / tau), r)

    x0 = np.concatenate([p_base0, [] if sym else [yaw0]])
    res = least_squares(
        resid,
        x0,
        loss="soft_l1",
        f_scale=1.5,
        x_scale=np.r_[[0.01] * 3, [] if sym else [0.1]],
        diff_step=1e-4,
        max_nfev=opt.max_nfev,
    )
    T_base = pose(res.x)
    T_cam = ctx.T_cam_base @ T_base
    r = raw_resid(res.x)
    nl_ = len(contours[0])
    # the fit's error over the contour points on (or outside) the model's outline; those well inside
    # are occlusion edges, and the score counts what they hide
    rms = []
    for a in (r[:nl_], r[nl_:]):
        on = a[a > -2.0 * tau]
        rms.append(float(np.sqrt(np.mean(on**2))) if len(on) >= 0.25 * len(a) else float("inf"))
    el, er = rms
    hl, hr = hulls(res.x)
    cov = [_coverage(m, roi, h) for (m, roi), h in zip(regions, (hl, hr), strict=True)]
    reproj = max(el, er)
    if reproj > checks.max_silhouette_rms_px:
        return not_found(
            spec.name,
            f"silhouette does not fit the {spec.shape} model (RMS {el:.2f} / {er:.2f} px)",
            "silhouette",
            blobs=bb,
        )
    extra = max(c[1] for c in cov)
    if extra > checks.max_area_ratio - 1.0:
        return not_found(
            spec.name,
            f"region {100 * extra:.0f}% larger than the model's silhouette: wrong size, or objects of one "
            "colour merged",
            "silhouette",
            blobs=bb,
        )
    score = float(np.mean([c[0] for c in cov]))
    if score < checks.min_score:
        return not_found(
            spec.name,
            f"score {score:.2f} below {checks.min_score}: the regions confirm too little of the model",
            "silhouette",
            blobs=bb,
        )
    return Detection(
        spec.name,
        True,
        T_base,
        T_cam,
        score,
        (0, 0),
        reproj,
        f"silhouette fit {el:.2f} / {er:.2f} px RMS, model covered {100 * cov[0][0]:.0f}% / "
        f"{100 * cov[1][0]:.0f}%",
        "silhouette",
        "z",
        0.0 if sym else 180.0,
        None,
        bb,
    )
