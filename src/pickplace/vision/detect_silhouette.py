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

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from pickplace.calibration.triangulate import triangulate
from pickplace.camera import StereoRig
from pickplace.geometry import make_T, transform_points
from pickplace.vision._kernels import silhouette_fit, silhouette_jacobian, silhouette_residuals
from pickplace.vision.checks import CheckOptions
from pickplace.vision.detect_template import blob_box
from pickplace.vision.detection import Detection, not_found
from pickplace.vision.segment import Blob, hsv_mask

if TYPE_CHECKING:
    from pickplace.workcell import ObjectSpec, Workcell

__all__ = [
    "SilhouetteOptions",
    "SilhouetteContext",
    "table_frame",
    "frame_from_normal",
    "outline_points",
    "pair_regions",
    "fit_silhouette",
]

_DIFF_STEP = 1e-4  # relative finite-difference step of the fit's Jacobian (0.05 mm at 0.5 m)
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
    max_per_region : int
        Objects fitted jointly to one region at most (touching objects of one colour make one region).
    gate_px : float
        In a right region shared with other objects, contour points farther than about this outside
        the model are taken as theirs.
    rest_px_per_mm : float
        Weight of the prior that the object rests on the table (its centre at the table top + half its
        height): a residual of this many pixels per mm off (0: no prior).
    """

    points: int = 40
    outline_points: int = 24
    max_nfev: int = 30
    contour_offset_px: float = 0.6
    occlusion_px: float = 1.5
    max_epipolar_px: float = 40.0
    max_pair_area_ratio: float = 3.0
    max_per_region: int = 3
    gate_px: float = 6.0
    rest_px_per_mm: float = 1.0


@dataclass(frozen=True)
class SilhouetteContext:
    """What the fit needs of the rig and the cell: the rig, ``T_base_cam``, the table normal and the
    table top's height (None: no table).
    """

    rig: StereoRig
    T_base_cam: NDArray[np.float64]
    T_cam_base: NDArray[np.float64]
    table_normal_base: NDArray[np.float64]
    table_z: float | None = None
    _memo: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def memo(self, key: tuple, make: Callable[[], Any]) -> Any:
        """``make()``, made once per ``key`` (an object's outline points, the frame of the table
        normal, the cameras' distortion as the compiled fit takes it: the same for every fit); not to be
        written by the caller.
        """
        out = self._memo.get(key)
        if out is None:
            if len(self._memo) >= 256:  # (a box's yaw is a key too: start again rather than grow)
                self._memo.clear()
            out = self._memo[key] = make()
        return out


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
    """Signed distance (N,) of points (N, 2) to a convex polygon (M, 2), negative inside: the largest
    signed distance to its edges' lines (exact inside and off the edges; off a vertex it is the
    distance to the nearer edge line, a little less than the true one, which at a hull of many short
    edges such as a cylinder's hardly matters). One matrix product: the fit calls it 40 times.
    """
    a = poly
    e = np.roll(poly, -1, axis=0) - a
    ln = np.hypot(e[:, 0], e[:, 1])
    ok = ln > 1e-9
    a, e, ln = a[ok], e[ok], ln[ok]
    area2 = float(np.sum(a[:, 0] * (a[:, 1] + e[:, 1]) - (a[:, 0] + e[:, 0]) * a[:, 1]))
    # outward normals: rotate the edge by -90 deg for a counter-clockwise polygon (area > 0)
    sgn = 1.0 if area2 > 0 else -1.0
    nrm = sgn * np.column_stack([e[:, 1], -e[:, 0]]) / ln[:, None]
    off = np.sum(nrm * a, axis=1)
    return (p @ nrm.T - off[None, :]).max(axis=1)


def _hull(uv: NDArray) -> NDArray:
    return cv2.convexHull(uv.astype(np.float32).reshape(-1, 1, 2)).reshape(-1, 2).astype(np.float64)


def pair_regions(
    ctx: SilhouetteContext,
    spec: ObjectSpec,
    left: list[Blob],
    right: list[Blob],
    scale: float,
    opt: SilhouetteOptions,
) -> list[tuple[Blob, Blob, bool]]:
    """Left/right regions of one colour paired by the epipolar constraint on their centroids, their
    areas and, with a table, the height of their triangulated centroids (greedy, best pairs first;
    each region in one pair at most).

    Parameters
    ----------
    ctx : SilhouetteContext
    spec : ObjectSpec
    left, right : list of Blob
        Regions found at ``scale`` (pixels of the downscaled images).
    scale : float
    opt : SilhouetteOptions

    Returns
    -------
    list of (Blob, Blob, bool)
        Left region, right region, and whether the right region is shared (it holds more than the
        left one's object: see :func:`fit_silhouette`).
    """
    rig = ctx.rig
    F = rig.fundamental()
    h = float(spec.size[2] if spec.shape == "box" else spec.size[1])
    cands, ends = [], []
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
            ends.append((cl, cr))
    if cands and ctx.table_z is not None:
        # a region's centroid lies within the object, which rests on the table (all the pairs'
        # centroids triangulated in one call)
        X = triangulate(rig, np.array([e[0] for e in ends]), np.array([e[1] for e in ends]))
        z = transform_points(ctx.T_base_cam, X)[:, 2]
        ok = np.isfinite(X).all(axis=1) & (z >= ctx.table_z - 0.3 * h) & (z <= ctx.table_z + 1.3 * h)
        cands = [c for c, k in zip(cands, ok, strict=True) if k]
    cands.sort()
    used_l, used_r, out = set(), set(), []
    for _, i, j in cands:
        if i in used_l or j in used_r:
            continue
        used_l.add(i)
        used_r.add(j)
        out.append((left[i], right[j], False))
    if ctx.table_z is None:
        return out
    # a left region left over: its object may be merged with another in the right view (objects of one
    # colour touching there); the right region at the place its centroid's ray meets the objects'
    # centre height serves it too
    for i, bl in enumerate(left):
        if i in used_l:
            continue
        p = _plane_point(ctx, (bl.centroid + 0.5) / scale - 0.5, ctx.table_z + h / 2)
        pr = rig.right.project(transform_points(rig.T_right_left, transform_points(ctx.T_cam_base, p)))
        ps = (np.asarray(pr, float).reshape(2) + 0.5) * scale - 0.5
        for br in right:
            x, y = int(round(ps[0])), int(round(ps[1]))
            if 0 <= y < br.mask.shape[0] and 0 <= x < br.mask.shape[1] and br.mask[y, x]:
                out.append((bl, br, True))
                break
    return out


def _plane_point(ctx: SilhouetteContext, uv: NDArray, z_base: float) -> NDArray:
    """Where the left camera's ray through raw pixel ``uv`` (2,) meets the plane ``z = z_base`` (base)."""
    cam = ctx.rig.left
    n = cv2.undistortPoints(np.asarray(uv, float).reshape(1, 1, 2), cam.K, cam.D).reshape(2)
    ray = ctx.T_base_cam[:3, :3] @ np.array([n[0], n[1], 1.0])
    o = ctx.T_base_cam[:3, 3]
    return o + (z_base - o[2]) / ray[2] * ray


def _full_res_region(
    im: NDArray, b: Blob, scale: float, spec: ObjectSpec, min_area: float
) -> tuple[tuple[NDArray, NDArray], tuple[int, int, int, int]] | None:
    """The region at full resolution around a downscaled blob: its outer contour (N, 2) (ROI pixels)
    and filled mask (ROI-sized), and the ROI.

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
    region = _outer_region(m, min_area)
    return None if region is None else (region, (x0, y0, x1, y1))


def _outer_region(m: NDArray, min_area: float, max_parts: int = 6) -> tuple[NDArray, NDArray] | None:
    """The outer contours of a binary mask (H, W) with at least ``min_area`` pixels and a min-area
    rectangle's sides within 1:100, the ``max_parts`` largest: their points stacked (N, 2) float64 and
    their filled mask (H, W) uint8 (None when there is none). Objects the downscaled region merged may
    part at full resolution: all parts are kept as one region. What
    ``segment.find_blobs(m, SegmentOptions(min_area_px=min_area, min_solidity=0, max_aspect=100,
    max_blobs=max_parts))`` finds, joined, without the shape measures the fit does not use.
    """
    contours, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    parts = []
    for c in contours:
        area = float(cv2.contourArea(c))
        if area < min_area:
            continue
        _, (w, h), _ = cv2.minAreaRect(c)
        if max(w, h) / max(min(w, h), 1e-9) > 100.0:
            continue
        parts.append((area, c))
    if not parts:
        return None
    parts.sort(key=lambda t: -t[0])  # (stable: as find_blobs orders them)
    parts = parts[:max_parts]
    mask = np.zeros(m.shape, np.uint8)
    for _, c in parts:
        cv2.drawContours(mask, [c], -1, 255, thickness=cv2.FILLED)
    return np.vstack([c.reshape(-1, 2) for _, c in parts]).astype(np.float64), mask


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


def _poly_mask(shape: tuple[int, ...], roi: tuple[int, int, int, int], hull_uv: NDArray) -> NDArray:
    poly = np.zeros(shape[:2], np.uint8)
    pts = np.round((hull_uv - [roi[0], roi[1]]) * 16).astype(np.int32).reshape(-1, 1, 2)
    cv2.fillPoly(poly, [pts], 255, shift=4)
    return poly


def _coverage(region_mask: NDArray, roi: tuple[int, int, int, int], hull_uv: NDArray) -> tuple[float, float]:
    """(fraction of the model silhouette the region covers, model area in pixels)."""
    model = float(cv2.contourArea(hull_uv.astype(np.float32).reshape(-1, 1, 2)))
    if model <= 1.0:
        return 0.0, model
    poly = _poly_mask(region_mask.shape, roi, hull_uv)
    inside = float(np.count_nonzero(cv2.bitwise_and(poly, region_mask)))
    # pixels of the model outside the ROI cannot be confirmed: they count as not covered
    return min(1.0, inside / model), model


def _unexplained(regions: list, hulls: list[tuple[NDArray, NDArray]]) -> float:
    """The largest (over both images) region area outside the union of the model outlines, over the
    models' area.
    """
    worst = 0.0
    for i, (m, roi) in enumerate(regions):
        union = np.zeros_like(m)
        area = 0.0
        for h in hulls:
            union |= _poly_mask(m.shape, roi, h[i])
            area += float(cv2.contourArea(h[i].astype(np.float32).reshape(-1, 1, 2)))
        # the model's outline is a little larger than the segmented region (anti-aliased edge pixels)
        grown = cv2.dilate(union, _ELL[5])
        outside = float(np.count_nonzero(cv2.bitwise_and(m, cv2.bitwise_not(grown))))
        worst = max(worst, outside / max(area, 1.0))
    return worst


def _split_inits(
    ctx: SilhouetteContext, mask: NDArray, roi: tuple[int, int, int, int], k: int, z_base: float
) -> list[NDArray]:
    """``k`` first positions (base frame) from a left region: k-means of its pixels, each cluster's
    centroid's ray met with the plane ``z = z_base`` (the objects' centre height on the table).
    """
    ys, xs = np.nonzero(mask)
    pts = np.column_stack([xs + roi[0], ys + roi[1]]).astype(np.float32)
    crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 20, 0.5)
    _, _, centres = cv2.kmeans(pts[:: max(1, len(pts) // 2000)], k, None, crit, 2, cv2.KMEANS_PP_CENTERS)
    cam = ctx.rig.left
    uv = cv2.undistortPoints(centres.reshape(-1, 1, 2).astype(np.float64), cam.K, cam.D).reshape(-1, 2)
    rays = np.column_stack([uv, np.ones(len(uv))]) @ ctx.T_base_cam[:3, :3].T
    o = ctx.T_base_cam[:3, 3]
    t = (z_base - o[2]) / rays[:, 2]
    return [o + ti * r for ti, r in zip(t, rays, strict=True)]


def fit_silhouette(
    ctx: SilhouetteContext,
    spec: ObjectSpec,
    images: tuple[NDArray, NDArray],
    pair: tuple[Blob, Blob],
    scale: float,
    min_area_px: float,
    opt: SilhouetteOptions,
    checks: CheckOptions,
    shared: bool = False,
) -> list[Detection]:
    """Fit the untextured objects of one left/right region pair: one object, or, when the region is
    larger than one object's silhouette (objects of one colour touching), up to
    ``SilhouetteOptions.max_per_region`` fitted jointly (the region's outline is the union of theirs).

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
    shared : bool
        The right region holds other objects too: the first position is where the left centroid's
        ray meets the objects' centre height, right contour points far outside the model are another
        object's (bounded residual), and only the left region must be explained.

    Returns
    -------
    list of Detection
        Found ones, or ``found=False`` ones with the reason a check failed.
    """
    rig = ctx.rig
    bl, br = pair
    bb = (bl, br)
    h = spec.size[2] if spec.shape == "box" else spec.size[1]
    cl = (bl.centroid + 0.5) / scale - 0.5
    cr = (br.centroid + 0.5) / scale - 0.5
    if shared and ctx.table_z is not None:
        X0 = transform_points(ctx.T_cam_base, _plane_point(ctx, cl, ctx.table_z + h / 2))
    else:
        X0 = triangulate(rig, cl.reshape(1, 2), cr.reshape(1, 2))[0]
    if not np.all(np.isfinite(X0)) or X0[2] <= 0:
        return [
            not_found(
                spec.name,
                "region centroids do not triangulate in front of the camera",
                "silhouette",
                blobs=bb,
            )
        ]
    contours, regions, full, steps = [], [], [], []
    step = 1
    for i, (im, b) in enumerate(zip(images, pair, strict=True)):
        reg = _full_res_region(im, b, scale, spec, min_area_px)
        if reg is None:
            return [not_found(spec.name, "region lost at full resolution", "silhouette", blobs=bb)]
        (contour, mask), roi = reg
        c = contour + np.array([roi[0], roi[1]], float)
        if i == 0 or not shared:  # a shared right region keeps the left's spacing: more points
            step = max(1, len(c) // opt.points)
        contours.append(c[::step])
        full.append(c)
        steps.append(step)
        regions.append((mask, roi))
    n = ctx.table_normal_base
    p_base0 = transform_points(ctx.T_base_cam, X0)
    yaw0 = _yaw_from_rect(ctx, bl, scale, n, p_base0) if spec.shape == "box" else 0.0
    fit = _Fit(ctx, spec, contours, opt, yaw0, shared)
    fit.regions = regions  # the score: coverage in both images
    if shared:  # only the left region must be explained by the model
        regions = regions[:1]
    x = fit.solve([p_base0])
    dets, extra = fit.judge(x, regions, checks, bb)
    z_c = ctx.table_z + h / 2 if ctx.table_z is not None else float(x[2])
    for kk in range(2, opt.max_per_region + 1):
        if all(d.found for d in dets) and extra <= checks.max_area_ratio - 1.0:
            break
        # more region than the models explain, or a failed fit: objects of one colour touching; fit kk
        # jointly
        inits = _split_inits(ctx, regions[0][0], regions[0][1], kk, z_c)
        # as many contour points per object as for one
        fk = _Fit(
            ctx, spec, [c[:: max(1, st // kk)] for c, st in zip(full, steps, strict=True)], opt, yaw0, shared
        )
        fk.regions = fit.regions
        xk = fk.solve(inits)
        dk, ek = fk.judge(xk, regions, checks, bb)
        if sum(d.found for d in dk) > sum(d.found for d in dets) or (
            ek < extra and sum(d.found for d in dk) == sum(d.found for d in dets)
        ):
            dets, extra = dk, ek
    return dets


def _five_coefficients(rig: StereoRig) -> list[NDArray]:
    """Both cameras' distortion as OpenCV's 5 coefficients (5,) each; empty when a camera has more."""
    Ds = []
    for cam in (rig.left, rig.right):
        D = np.asarray(cam.D, dtype=np.float64).reshape(-1)
        if D.size > 5 and np.any(D[5:]):
            return []
        Ds.append(np.r_[D[:5], np.zeros(5 - min(5, D.size))])
    return Ds


class _Fit:
    """The silhouette fit of ``k`` objects of one kind to one region pair's contours."""

    def __init__(
        self,
        ctx: SilhouetteContext,
        spec: ObjectSpec,
        contours: list[NDArray],
        opt: SilhouetteOptions,
        yaw0: float,
        shared: bool = False,
    ) -> None:
        self.ctx, self.spec, self.contours, self.opt, self.yaw0 = ctx, spec, contours, opt, yaw0
        self.shared = shared
        self.regions: list = []
        # (made once per context: the same for every fit of the object)
        self.outline = ctx.memo(
            ("outline", spec.shape, tuple(spec.size), opt.outline_points),
            lambda: outline_points(spec, opt.outline_points),
        )
        self.sym = spec.shape == "cylinder"
        self.R0 = ctx.memo(("R0", float(yaw0)), lambda: frame_from_normal(ctx.table_normal_base, yaw0))
        self.npar = 3 if self.sym else 4
        self.height = float(spec.size[2] if spec.shape == "box" else spec.size[1])
        self._kargs = self._kernel_args()

    def _kernel_args(self) -> tuple | None:
        """The compiled residuals' arguments after ``x`` (None: a distortion model beyond OpenCV's
        5 coefficients, which only the numpy path projects).
        """
        rig, ctx, opt = self.ctx.rig, self.ctx, self.opt
        Ds = ctx.memo(("D5",), lambda: _five_coefficients(rig))
        if not Ds:
            return None
        rest = ctx.table_z is not None and opt.rest_px_per_mm > 0
        par = np.array(
            [
                opt.contour_offset_px,
                opt.occlusion_px,
                opt.gate_px if self.shared else 0.0,
                1000.0 * opt.rest_px_per_mm if rest else 0.0,
                (ctx.table_z + self.height / 2) if rest else 0.0,
                0.0,
            ]
        )
        c = np.ascontiguousarray
        f = np.float64
        return (
            self.npar,
            float(self.yaw0),
            c(self.R0, f),
            c(self.outline, f),
            c(ctx.T_cam_base[:3, :3], f),
            c(ctx.T_cam_base[:3, 3], f),
            c(rig.left.K, f),
            Ds[0],
            c(rig.right.K, f),
            Ds[1],
            c(rig.R, f),
            c(np.asarray(rig.T, f).reshape(3)),
            c(self.contours[0], f),
            c(self.contours[1], f),
            par,
            c(ctx.table_normal_base, f),
        )

    def pose(self, x: NDArray) -> NDArray:
        """Base-frame pose (4, 4) of one object's parameters."""
        if self.sym:
            return make_T(self.R0, x[:3])
        c, si = np.cos(x[3] - self.yaw0), np.sin(x[3] - self.yaw0)
        return make_T(self.R0 @ np.array([[c, -si, 0.0], [si, c, 0.0], [0.0, 0.0, 1.0]]), x[:3])

    def hulls(self, x: NDArray) -> list[tuple[NDArray, NDArray]]:
        """Per object, its projected outline (left, right)."""
        out = []
        for xi in x.reshape(-1, self.npar):
            pl, pr = self.ctx.rig.project(transform_points(self.ctx.T_cam_base @ self.pose(xi), self.outline))
            out.append((_hull(pl), _hull(pr)))
        return out

    def dists(
        self, x: NDArray, hs: list[tuple[NDArray, NDArray]] | None = None
    ) -> tuple[list[NDArray], list[NDArray]]:
        """Per image: the signed distance of each contour point to the union of the outlines (min over
        the objects, + the contour offset), and which object is nearest (``hs``: the outlines,
        :meth:`hulls` of ``x``, when already made).
        """
        hs = self.hulls(x) if hs is None else hs
        r, who = [], []
        for i in (0, 1):
            d = np.stack([_dist_to_polygon(self.contours[i], h[i]) for h in hs])
            r.append(d.min(axis=0) + self.opt.contour_offset_px)
            who.append(d.argmin(axis=0))
        return r, who

    def resid(self, x: NDArray) -> NDArray:
        """The fit's residuals (contour points of both images, then the rest prior per object)."""
        if self._kargs is not None:
            return silhouette_residuals(np.asarray(x, np.float64), *self._kargs)
        return self._resid_numpy(x)

    def _jac(self, x: NDArray) -> NDArray:
        return silhouette_jacobian(np.asarray(x, np.float64), *self._kargs, _DIFF_STEP)

    def _resid_numpy(self, x: NDArray) -> NDArray:
        tau = self.opt.occlusion_px
        rl, rr = self.dists(x)[0]
        if self.shared:  # right contour points far outside: another object's outline
            g = self.opt.gate_px
            rr = np.where(rr > g, g * (1.0 + np.tanh(rr / g - 1.0)), rr)
        r = np.concatenate([rl, rr])
        # inside the model: perhaps an occlusion edge, so bounded; outside: a plain error
        r = np.where(r < 0, tau * np.tanh(r / tau), r)
        if self.ctx.table_z is None or self.opt.rest_px_per_mm <= 0:
            return r
        # the objects rest on the table: their centre height is known (a partly hidden one's outline
        # alone would let it rise towards the camera)
        z = x.reshape(-1, self.npar)[:, :3] @ self.ctx.table_normal_base
        rest = self.ctx.table_z + self.height / 2
        return np.concatenate([r, 1000.0 * self.opt.rest_px_per_mm * (z - rest)])

    def solve(self, inits: list[NDArray]) -> NDArray:
        x0 = np.concatenate([np.r_[p[:3], [] if self.sym else [self.yaw0]] for p in inits])
        scale = np.tile(np.r_[[0.01] * 3, [] if self.sym else [0.1]], len(inits))
        # 0.1 mm and 0.1 % of the cost are far below what the contours resolve
        xtol, ftol, max_nfev = 2e-4, 1e-3, self.opt.max_nfev * len(inits)
        if self._kargs is not None:  # the same method compiled
            return silhouette_fit(x0, scale, 1.5, xtol, ftol, max_nfev, _DIFF_STEP, *self._kargs)
        res = least_squares(
            self.resid,
            x0,
            jac="2-point",
            loss="soft_l1",
            f_scale=1.5,
            x_scale=scale,
            diff_step=_DIFF_STEP,
            xtol=xtol,
            ftol=ftol,
            max_nfev=max_nfev,
        )
        return res.x

    def judge(
        self, x: NDArray, regions: list, checks: CheckOptions, bb: tuple
    ) -> tuple[list[Detection], float]:
        """Detections of the fitted objects (each checked) and the region's share left unexplained."""
        spec, tau = self.spec, self.opt.occlusion_px
        hs = self.hulls(x)
        r, who = self.dists(x, hs)
        covs = [[_coverage(m, roi, h[i]) for i, (m, roi) in enumerate(self.regions)] for h in hs]
        extra = _unexplained(regions, hs)
        out = []
        for j, xi in enumerate(x.reshape(-1, self.npar)):
            T_base = self.pose(xi)
            rms = []
            for i in (0, 1):
                a = r[i][who[i] == j]
                if self.shared and i == 1:
                    a = a[a < self.opt.gate_px]
                # the contour points on (or outside) the outline; those well inside are occlusion
                # edges, and the score counts what they hide
                on = a[a > -2.0 * tau]
                rms.append(float(np.sqrt(np.mean(on**2))) if len(on) >= 8 else float("inf"))
            el, er = rms
            cov = [c[0] for c in covs[j]]
            score = float(np.mean(cov))
            z_off = (
                abs(float(T_base[:3, 3] @ self.ctx.table_normal_base) - self.ctx.table_z - self.height / 2)
                if self.ctx.table_z is not None
                else 0.0
            )
            if max(el, er) > checks.max_silhouette_rms_px:
                why = f"silhouette does not fit the {spec.shape} model (RMS {el:.2f} / {er:.2f} px)"
            elif z_off > checks.max_height_error * self.height:
                why = f"the fitted {spec.shape} is {1000 * z_off:.0f} mm off its place on the table"
            elif extra > checks.max_area_ratio - 1.0:
                why = (
                    f"region {100 * extra:.0f}% larger than the model's silhouette: wrong size, or objects "
                    "of one colour merged"
                )
            elif score < checks.min_score:
                why = (
                    f"score {score:.2f} below {checks.min_score}: the regions confirm too little of the model"
                )
            else:
                why = ""
            if why:
                out.append(not_found(spec.name, why, "silhouette", blobs=bb))
                continue
            out.append(
                Detection(
                    spec.name,
                    True,
                    T_base,
                    self.ctx.T_cam_base @ T_base,
                    score,
                    (0, 0),
                    max(el, er),
                    f"silhouette fit {el:.2f} / {er:.2f} px RMS, model covered {100 * cov[0]:.0f}% / "
                    f"{100 * cov[1]:.0f}%" + (f" ({len(hs)} fitted in one region)" if len(hs) > 1 else ""),
                    "silhouette",
                    "z",
                    0.0 if self.sym else 180.0,
                    None,
                    bb,
                )
            )
        return out, extra
