"""Textured objects (a texture image on a box's top face): every instance from ORB matches, a stereo
pose refined photometrically.

Per region of the object's colour in the left image: ORB features of the region (upsampled so the face
is about as large as the template's working size, keypoints only inside the region) matched with
FLANN-LSH + ratio test against the template's features, and a USAC homography texture -> *ideal*
(undistorted) pixels, refined by ECC (:mod:`pickplace.vision.refine`). The matches inside a found face
are then removed and the search repeats, so that touching boxes of one kind (one region) give one face
each. The right image's homography is predicted from the left face's monocular pose and refined by ECC
(ORB runs in the right image only when that fails). A grid of face points mapped by both homographies
is triangulated and registered rigidly to the face's physical points; the pose is then refined by
aligning the template with both images at once, which also measures the score: the fraction of the
face that the images confirm. The pose turned by half a turn about the face normal is scored too, so a
wrong match of a nearly symmetric texture is corrected, and a texture that cannot tell the two apart is
reported with ``symmetry_deg = 180``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.triangulate import triangulate_ideal, undistort_pixels
from pickplace.camera import StereoRig
from pickplace.geometry import make_T, rigid_register, transform_points
from pickplace.vision.checks import CheckOptions, face_size_error
from pickplace.vision.detect_template import TemplateModel, blob_box, roi_features
from pickplace.vision.detection import Detection, not_found
from pickplace.vision.features import find_homography, is_convex_quad, perspective_transform
from pickplace.vision.refine import (
    IdealMap,
    IdealView,
    PhotometricResult,
    RefineOptions,
    distort,
    ecc_refine,
    photometric_refine,
    refine_pose_stereo,
)
from pickplace.vision.segment import Blob

if TYPE_CHECKING:
    from pickplace.workcell import ObjectSpec

__all__ = ["TexturedOptions", "TexturedContext", "FaceHit", "find_faces", "find_textured"]

_RZ_PI = make_T(np.diag([-1.0, -1.0, 1.0]))
_D0 = np.zeros(5)
_ELL3 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))


@dataclass(frozen=True)
class TexturedOptions:
    """Template features, matching and the face homographies of textured objects.

    Attributes
    ----------
    roi_target_px : float
        A region of interest is upsampled so that the region's longer side is about this many pixels.
    max_roi_upscale : float
    template_scales : tuple of float
        Scales of the texture image at which template features are computed.
    n_template_features : int
        ORB features per template scale.
    n_roi_features : int
        ORB features per region of interest (400: as many instances found as with 600 on the
        cluttered development seeds 300-319 and 400-429, with exact matching, in two thirds of ORB's
        and the matching's time; 300 found as many there but lost the lone green box of
        ``tests/vision/test_detect_clutter.py``: too few matches for a good first homography).
    n_levels : int
        ORB pyramid levels in the regions (the upsampling already brings the face near the template's
        scales; 3 found as many as 5).
    small_roi_features, small_roi_levels : int
        The same for a region that even ``max_roi_upscale`` does not bring to ``roi_target_px`` (a
        small face, blurred by the upsampling: 640x360 images): there 600 features on 5 levels find
        more faces than 400 on 3 (easy seeds 0-9 at half scale: 23 vs 20 of 29).
    fast_threshold : int
        ORB FAST threshold (regions and template).
    ratio : float
        Lowe ratio.
    exact_matching : bool
        Match against the template by exact nearest neighbours (compiled brute-force Hamming search,
        ~1 ms for 600 queries against a template's ~900 descriptors, where FLANN-LSH and its ratio
        test take ~3 ms) instead of FLANN-LSH. Off: the ratio test against the true second neighbour
        is stricter than LSH's and keeps fewer matches, and a face with few loses its homography
        (cluttered development seeds 500-579: 403 of 411 found exact, 404 with LSH; held-out
        1000-1049, branch detect-fast: 262/268 exact, below the issue's 98 %).
    ransac_px : float
        RANSAC threshold in full-size image pixels.
    homography_method : int
        ``cv2.findHomography`` method: ``cv2.USAC_ACCURATE`` (GC-RANSAC with local optimisation) is
        about 8x faster than ``cv2.RANSAC`` on these match sets (0.27 vs 2.2 ms), same inliers.
    min_inliers : int
        RANSAC inliers needed in each image.
    max_faces_per_region : int
        Faces looked for in one region (touching boxes of one colour make one region).
    min_unexplained : float
        After a face is found, its box's outline is taken out of the region; another face is looked for
        in what is left when that is at least this fraction of the box's outline.
    stereo_transfer : bool
        Find the texture with ORB in the left image only and predict the right image's homography from
        the left face's monocular pose (``solvePnP``), then refine it by ECC; ORB runs in the right image
        only when that fails.
    transfer_max_shift_px : float
        How far ECC may move the predicted right face corners.
    grid : int
        ``grid x grid`` face points used for triangulation and pose refinement.
    min_corr : float
        Least correlation of the template with the visible part of the face at the stereo pose.
    """

    roi_target_px: float = 300.0
    max_roi_upscale: float = 4.0
    template_scales: tuple[float, ...] = (0.6, 0.35)
    n_template_features: int = 800
    n_roi_features: int = 400
    n_levels: int = 3
    small_roi_features: int = 600
    small_roi_levels: int = 5
    fast_threshold: int = 7
    ratio: float = 0.85
    exact_matching: bool = False
    ransac_px: float = 2.0
    homography_method: int = cv2.USAC_ACCURATE
    min_inliers: int = 10
    max_faces_per_region: int = 3
    min_unexplained: float = 0.35
    stereo_transfer: bool = True
    transfer_max_shift_px: float = 10.0
    grid: int = 5
    min_corr: float = 0.3


@dataclass(frozen=True)
class TexturedContext:
    """What the textured stage needs of the rig: the rig, its ideal-image maps and ``T_base_cam``."""

    rig: StereoRig
    imaps: tuple[IdealMap, IdealMap]
    T_base_cam: NDArray[np.float64]
    table_z: float | None = None

    def object_px(self, k: int, uv: NDArray, spec: ObjectSpec) -> float | None:
        """Expected size (pixels) in image ``k`` of the object whose region's centroid is at raw pixel
        ``uv`` (2,), resting on the table; None without a table.
        """
        if self.table_z is None:
            return None
        cam = self.rig.left if k == 0 else self.rig.right
        T = self.T_base_cam if k == 0 else self.T_base_cam @ np.linalg.inv(self.rig.T_right_left)
        n = cv2.undistortPoints(np.asarray(uv, float).reshape(1, 1, 2), cam.K, cam.D).reshape(2)
        ray = T[:3, :3] @ np.array([n[0], n[1], 1.0])
        if abs(ray[2]) < 1e-9:
            return None
        t = (self.table_z + spec.size[-1] - T[2, 3]) / ray[2]
        if t <= 0:
            return None
        return float(cam.K[0, 0] * 1.3 * max(spec.size) / (t * np.linalg.norm(ray) + 1e-9))


@dataclass(frozen=True)
class FaceHit:
    """A textured face found in one image.

    Attributes
    ----------
    H : ndarray, shape (3, 3)
        Texture pixels -> ideal (undistorted) image pixels.
    inliers : int
        RANSAC inliers (0 when predicted from the other image).
    corr : float
        ECC correlation (-1 when not refined).
    blob : Blob or None
        The region it was found in.
    mono_pose : tuple of ndarray or None
        The face's pose in that image's camera from ``H`` (rvec (3, 1), tvec (3, 1); IPPE), when made.
    """

    H: NDArray[np.float64]
    inliers: int
    corr: float
    blob: Blob | None
    mono_pose: tuple[NDArray, NDArray] | None = None


def _inside_quad(p: NDArray, quad: NDArray, margin: float) -> NDArray:
    """Which points (N, 2) lie inside a convex quad (4, 2) grown by ``margin`` pixels."""
    c = quad.mean(axis=0)
    q = c + (quad - c) * (1.0 + margin / max(np.linalg.norm(quad - c, axis=1).min(), 1e-9))
    a, b = q, np.roll(q, -1, axis=0)
    cross = (b[None, :, 0] - a[None, :, 0]) * (p[:, None, 1] - a[None, :, 1]) - (
        b[None, :, 1] - a[None, :, 1]
    ) * (p[:, None, 0] - a[None, :, 0])
    return np.all(cross >= 0, axis=1) | np.all(cross <= 0, axis=1)


def find_faces(
    ctx: TexturedContext,
    tm: TemplateModel,
    view: IdealView,
    k: int,
    spec: ObjectSpec,
    blobs: list[Blob],
    scale: float,
    margin_px: int,
    opt: TexturedOptions,
    refine: RefineOptions,
) -> tuple[list[FaceHit], str]:
    """Every textured face of one object in one image (several per region when they touch).

    Parameters
    ----------
    ctx : TexturedContext
    tm : TemplateModel
    view : IdealView
        The image (BGR, ``view.image``) and its ideal crops.
    k : int
        0 for the left image, 1 for the right.
    spec : ObjectSpec
    blobs : list of Blob
        The object's colour regions in that image (found at ``scale``).
    scale : float
    margin_px : int
        Margin around a region's bounding box (full-size pixels).
    opt : TexturedOptions
    refine : RefineOptions

    Returns
    -------
    faces : list of FaceHit
    reason : str
        Why nothing was found (the most advanced failure), when ``faces`` is empty.
    """
    cam = ctx.rig.left if k == 0 else ctx.rig.right
    faces: list[FaceHit] = []
    why, stage = "no region of the object's colour", 0
    for b in blobs:
        box = blob_box(b, scale, margin_px, view.image.shape[:2])
        mask = b.mask.copy()
        bx, by, bw, bh = b.bbox
        wx0, wy0 = max(0, bx - 1), max(0, by - 1)
        wx1, wy1 = min(mask.shape[1], bx + bw + 1), min(mask.shape[0], by + bh + 1)
        obj_px = ctx.object_px(k, (b.centroid + 0.5) / scale - 0.5, spec)
        obj_px = None if obj_px is None else obj_px + 2 * margin_px  # as the region's box has
        for _ in range(opt.max_faces_per_region):
            # features of what the faces found so far do not explain (touching boxes make one region)
            feats = roi_features(view.image, mask, box, scale, opt, obj_px)
            m = tm.index.match(feats.descriptors, opt.ratio)
            if len(m) < opt.min_inliers:
                if stage <= 1:
                    why, stage = f"{len(m)} template matches in the region", 1
                break
            pts = undistort_pixels(cam, feats.points[m[:, 0]])
            src = tm.features.points[m[:, 1]]
            hit, why_h, stage_h = _one_face(tm, view, k, spec, src, pts, opt, refine)
            if hit is None:
                if stage <= stage_h:
                    why, stage = why_h, stage_h
                break
            pose = _mono_pose(cam.K, tm, hit[0])
            faces.append(FaceHit(hit[0], hit[1], hit[2], b, pose))
            hull = _box_silhouette(cam.K, spec, pose)
            if hull is None:
                break
            hs = (hull + 0.5) * scale - 0.5
            cv2.fillPoly(mask, [np.round(hs * 16).astype(np.int32).reshape(-1, 1, 2)], 0, shift=4)
            # eroded in the region's box and a pixel around it (the mask is empty outside): the same
            # as the whole mask's erosion
            win = mask[wy0:wy1, wx0:wx1]
            win[:] = cv2.erode(win, _ELL3)
            left = float(np.count_nonzero(win))
            if left < opt.min_unexplained * cv2.contourArea(hs.astype(np.float32).reshape(-1, 1, 2)):
                break
    return faces, why


def _one_face(
    tm: TemplateModel,
    view: IdealView,
    k: int,
    spec: ObjectSpec,
    src: NDArray,
    pts: NDArray,
    opt: TexturedOptions,
    refine: RefineOptions,
) -> tuple[tuple[NDArray, int, float] | None, str, int]:
    """One face from matches (template points ``src``, ideal image points ``pts``): (H, inliers, ECC
    correlation), or None with the reason and how far it got. A hypothesis ECC rejects gives way to a
    second one from the other matches.
    """
    corners = tm.corners_px()
    keep = np.ones(len(src), bool)
    why, stage = "", 1
    for _ in range(2):
        idx = np.flatnonzero(keep)
        if len(idx) < opt.min_inliers:
            break
        hr = find_homography(src[idx], pts[idx], opt.ransac_px, opt.min_inliers, method=opt.homography_method)
        if not hr.found:
            return None, (why or hr.reason), max(stage, 2)
        quad = perspective_transform(hr.H, corners)
        if not is_convex_quad(quad, min_area=20.0):
            return None, (why or "matched face is not a convex quadrilateral"), max(stage, 3)
        if not (refine.ecc and (refine.ecc_left or k != 0)):
            return (hr.H, hr.n_inliers, -1.0), "", 5
        He, corr = ecc_refine(view, tm, hr.H, refine, None, spec)
        if He is not None:
            return (He, hr.n_inliers, corr), "", 5
        why, stage = f"ECC alignment rejected (correlation {corr:.2f}, or it moved the face too far)", 4
        keep[idx[hr.inliers]] = False
        keep &= ~_inside_quad(pts, quad, 2.0)
    return None, why or f"{int(keep.sum())} template matches in the region", stage


def _mono_pose(K: NDArray, tm: TemplateModel, H: NDArray) -> tuple[NDArray, NDArray] | None:
    """The face's pose (rvec, tvec) in one camera from its homography (IPPE on face points)."""
    g = tm.grid_px(3, 0.0)
    ok, rv, tv = cv2.solvePnP(
        tm.grid_obj(3, 0.0), perspective_transform(H, g), K, _D0, flags=cv2.SOLVEPNP_IPPE
    )
    return (rv, tv) if ok else None


def _box_silhouette(K: NDArray, spec: ObjectSpec, pose: tuple[NDArray, NDArray] | None) -> NDArray | None:
    """The whole box's outline (M, 2) in the image, from the top face's monocular pose."""
    if pose is None or spec.shape != "box":
        return None
    a, b, c = (v / 2 for v in spec.size)
    P = np.array([[x, y, z] for x in (-a, a) for y in (-b, b) for z in (-c, c)], float)
    uv, _ = cv2.projectPoints(P, pose[0], pose[1], K, np.zeros(5))
    return cv2.convexHull(uv.reshape(-1, 1, 2).astype(np.float32)).reshape(-1, 2).astype(np.float64)


def _transfer(
    rig: StereoRig, tm: TemplateModel, H_left: NDArray, pose: tuple[NDArray, NDArray] | None = None
) -> NDArray:
    """Right-image (ideal pixels) homography predicted from the left one: the face's monocular pose
    (IPPE on face points; ``pose`` when already made), projected into the right camera.
    """
    g = tm.grid_px(3, 0.0)
    p = tm.grid_obj(3, 0.0)
    pose = _mono_pose(rig.left.K, tm, H_left) if pose is None else pose
    if pose is None:
        return H_left
    X = p @ cv2.Rodrigues(pose[0])[0].T + pose[1].ravel()
    q = (X @ rig.R.T + rig.T.reshape(3)) @ rig.right.K.T
    uv_r = q[:, :2] / q[:, 2:3]
    H, _ = cv2.findHomography(g.reshape(-1, 1, 2), uv_r.reshape(-1, 1, 2), 0)
    return H if H is not None else H_left


def _crops(
    ctx: TexturedContext, tm: TemplateModel, T: NDArray, views: tuple[IdealView, IdealView], spec: ObjectSpec
) -> tuple[list, list]:
    """The ideal crops (and colour masks) around the face at pose ``T`` in both images, and the
    cameras, as :func:`photometric_refine` takes them.
    """
    rig = ctx.rig
    cams = [(rig.left.K, np.eye(3), np.zeros(3)), (rig.right.K, rig.R, rig.T.reshape(3))]
    Xc = transform_points(T, tm.corners_obj())
    crops = []
    for (K, Rk, tk), view in zip(cams, views, strict=True):
        q = (Xc @ Rk.T + tk) @ K.T
        uv = q[:, :2] / q[:, 2:3]
        lo, hi = uv.min(axis=0), uv.max(axis=0)
        x0, y0 = math.floor(lo[0]) - 6, math.floor(lo[1]) - 6
        x1, y1 = math.ceil(hi[0]) + 6, math.ceil(hi[1]) + 6
        c = np.ascontiguousarray
        crops.append((c(view.crop(x0, y0, x1, y1)), x0, y0, c(view.color_mask(spec, x0, y0, x1, y1))))
    return crops, cams


def _right_face(
    ctx: TexturedContext,
    tm: TemplateModel,
    HL: NDArray,
    right_faces: list[FaceHit],
    pose: tuple[NDArray, NDArray] | None = None,
) -> FaceHit | None:
    """The right face (found by ORB) that the left one predicts: nearest centre within 40 px."""
    c = perspective_transform(_transfer(ctx.rig, tm, HL, pose), tm.grid_px(1, 0.5))[0]
    best, dmin = None, 40.0
    for f in right_faces:
        d = float(np.linalg.norm(perspective_transform(f.H, tm.grid_px(1, 0.5))[0] - c))
        if d < dmin:
            best, dmin = f, d
    return best


def find_textured(
    ctx: TexturedContext,
    spec: ObjectSpec,
    tm: TemplateModel,
    views: tuple[IdealView, IdealView],
    blobs: list[list[Blob]],
    scale: float,
    margin_px: int,
    opt: TexturedOptions,
    refine: RefineOptions,
    checks: CheckOptions,
) -> tuple[list[Detection], list[Detection]]:
    """Every instance of one textured object in a stereo pair.

    Parameters
    ----------
    ctx : TexturedContext
    spec : ObjectSpec
    tm : TemplateModel
    views : tuple of IdealView
        The left and right BGR images (``view.image``) and their ideal crops (shared by the objects of
        one detection).
    blobs : list of list of Blob
        The object's colour regions, left and right (found at ``scale``).
    scale : float
    margin_px : int
    opt : TexturedOptions
    refine : RefineOptions
    checks : CheckOptions

    Returns
    -------
    found : list of Detection
        Accepted candidates (duplicates not yet removed, instances not numbered).
    rejected : list of Detection
        ``found=False`` candidates with their reasons (one when no face was found at all).
    """
    faces_l, why_l = find_faces(ctx, tm, views[0], 0, spec, blobs[0], scale, margin_px, opt, refine)
    if not faces_l:
        return [], [not_found(spec.name, f"texture not found in the left image: {why_l}", "texture")]
    found, rejected = [], []
    right_faces: list[FaceHit] | None = None
    why_r = ""
    for fl in faces_l:
        fr, how = None, "ORB left, predicted + ECC right"
        if opt.stereo_transfer and refine.ecc:
            HR, cr = ecc_refine(
                views[1],
                tm,
                _transfer(ctx.rig, tm, fl.H, fl.mono_pose),
                refine,
                opt.transfer_max_shift_px,
                spec,
            )
            if HR is not None:
                fr = FaceHit(HR, 0, cr, None)
        if fr is None:
            if right_faces is None:
                right_faces, why_r = find_faces(
                    ctx, tm, views[1], 1, spec, blobs[1], scale, margin_px, opt, refine
                )
            fr, how = _right_face(ctx, tm, fl.H, right_faces, fl.mono_pose), "ORB in both images"
        if fr is None:
            rejected.append(
                not_found(
                    spec.name,
                    f"texture not found in the right image: {why_r or 'no face where the left one predicts'}",
                    "texture",
                    (fl.inliers, 0),
                    (fl.blob, None),
                )
            )
            continue
        d = _stereo_pose(ctx, spec, tm, fl, fr, how, views, opt, refine, checks)
        (found if d.found else rejected).append(d)
    return found, rejected


def _stereo_pose(
    ctx: TexturedContext,
    spec: ObjectSpec,
    tm: TemplateModel,
    fl: FaceHit,
    fr: FaceHit,
    how: str,
    views: tuple[IdealView, IdealView],
    opt: TexturedOptions,
    refine: RefineOptions,
    checks: CheckOptions,
) -> Detection:
    """The pose of one face seen in both images, refined and checked."""
    rig = ctx.rig
    inl = (fl.inliers, fr.inliers)
    bb = (fl.blob, fr.blob)

    def reject(reason: str) -> Detection:
        return not_found(spec.name, reason, "texture", inl, bb)

    # homographies are in ideal pixels; the rig's functions take raw (distorted) pixels
    # the grid and the corners (for a gross size check before any model is imposed: face edge
    # lengths) in one triangulation
    g = tm.grid_px(opt.grid)
    gc = np.vstack([g, tm.corners_px()])
    n = len(g)
    ideal_l, ideal_r = perspective_transform(fl.H, gc), perspective_transform(fr.H, gc)
    uvc_l, uvc_r = distort(rig.left, ideal_l), distort(rig.right, ideal_r)
    uv_l, uv_r, c_l, c_r = uvc_l[:n], uvc_r[:n], uvc_l[n:], uvc_r[n:]
    p_obj = tm.grid_obj(opt.grid)
    Xc = triangulate_ideal(rig, ideal_l, ideal_r)
    X = Xc[:n]
    if not np.all(np.isfinite(X)) or np.any(X[:, 2] <= 0):
        return reject("triangulated face behind the camera (left/right mismatch)")
    size_err, edges, expect = face_size_error(Xc[n:], tm.size_m)
    if size_err > checks.max_size_error:
        return reject(
            f"face size off by {100 * size_err:.0f}% (edges {np.round(edges * 1000, 1).tolist()} mm, "
            f"expected {np.round(expect * 1000, 1).tolist()} mm): left/right mismatch or another object"
        )
    T = rigid_register(p_obj, X)
    reg_rms = float(np.sqrt(np.mean(np.sum((transform_points(T, p_obj) - X) ** 2, axis=1))))
    if reg_rms > checks.max_register_rms_m:
        return reject(f"triangulated face not planar/rigid (RMS {reg_rms * 1000:.1f} mm)")
    sym = None
    if not refine.photometric:
        T, el, er = refine_pose_stereo(rig, T, p_obj, uv_l, uv_r)
        crops, cams = _crops(ctx, tm, T, views, spec)
        pr = photometric_refine(tm, T, crops, cams, replace(refine, photo_iters=0))
    else:
        crops, cams = _crops(ctx, tm, T, views, spec)
        pr = photometric_refine(tm, T, crops, cams, refine)
        if tm.half_turn_corr > refine.half_turn_check:
            # half a turn about the face normal: the same footprint, the texture decides
            flip = photometric_refine(tm, pr.T_cam_obj @ _RZ_PI, crops, cams, replace(refine, photo_iters=0))
            if flip.score > pr.score + 0.1:
                pr = photometric_refine(tm, flip.T_cam_obj, crops, cams, refine)
            elif flip.score > pr.score - 0.1:
                sym = 180.0
        T = pr.T_cam_obj
        _, el, er = refine_pose_stereo(rig, T, p_obj, uv_l, uv_r, iterate=False)
    if pr.corr < opt.min_corr:
        return reject(f"texture does not correlate at the stereo pose ({pr.corr:.2f})")
    reproj = max(el, er)
    if reproj > checks.max_reproj_px:
        return reject(
            f"reprojection error {el:.2f} / {er:.2f} px (left/right) above {checks.max_reproj_px} px"
        )
    face_c = transform_points(T, [[0.0, 0.0, tm.z_top]])[0]
    if float(T[:3, 2] @ (-face_c)) <= 0:
        return reject("textured face points away from the camera")
    score = _score(pr)
    if score < checks.min_score:
        return reject(
            f"score {score:.2f} below {checks.min_score}: the images confirm too little of the face "
            f"({100 * pr.confirmed[0]:.0f}% / {100 * pr.confirmed[1]:.0f}%)"
        )
    return Detection(
        spec.name,
        True,
        ctx.T_base_cam @ T,
        T,
        score,
        inl,
        reproj,
        f"texture matched ({how}): {inl[0]}/{inl[1]} inliers, face confirmed {100 * pr.confirmed[0]:.0f}% / "
        f"{100 * pr.confirmed[1]:.0f}%, correlation {pr.corr:.3f}, face size within {100 * size_err:.1f}%, "
        f"reprojection {el:.2f}/{er:.2f} px",
        "texture",
        "z" if sym else None,
        sym,
        (c_l, c_r),
        bb,
    )


def _score(pr: PhotometricResult) -> float:
    return float(min(max(pr.score, 0.0), 1.0))
