"""Object detection and 6D pose from a stereo pair, in the robot base frame.

Per object of the workcell (``ObjectSpec``):

1. **Segmentation** (:mod:`pickplace.vision.segment`) of both images with the object's HSV range, on a
   downscaled copy for speed; each blob gives a region of interest (ROI).
2. **Textured object** (a texture image on the box's top face):
   ORB features of the left ROI (upsampled so the face is about as large as the template's working
   size, keypoints only inside the blob) matched with FLANN-LSH + ratio test against the template's
   features (computed once per workcell at several scales, :class:`Detector`), a USAC homography
   texture -> *ideal* (undistorted) pixels, refined photometrically (ECC, ``cv2.findTransformECC``,
   homography model, on the undistorted crop, occluders masked out by colour). The right image's
   homography is predicted from the left face's monocular pose and refined by ECC the same way (ORB runs
   in the right image only when that fails: ``DetectOptions.stereo_transfer``). A grid of face points
   mapped by both homographies is triangulated (:func:`pickplace.calibration.triangulate.triangulate`)
   and registered rigidly to the face's physical points (:func:`pickplace.geometry.rigid_register`);
   the pose is then refined by aligning the template with both images at once (6 DoF + gain/bias per
   image, Gauss-Newton; ``photometric=False`` minimises the grid's reprojection error in both images
   with ``scipy.optimize.least_squares`` instead).
3. **Untextured object**: the blob centroids triangulated give a first position; the object is then
   fitted to the segmented silhouettes of both images (its projected outline, convex hull of the
   projected top and bottom outlines), with its axis along the table normal. A cylinder's rotation
   about its axis is arbitrary (``symmetric_axis = "z"``); a box's is from the fit (180 deg ambiguous).

An object is reported as found only when every check passes (enough inliers, convex quads, a face of the
right physical size, left/right consistent depth, a small reprojection error); otherwise ``found=False``
with the reason. ``T_base_obj = T_base_cam @ T_cam_obj``.

Files: :func:`write_detections` writes ``detections.json`` (a JSON list of the found objects, the format
the planner reads) and a sidecar ``detections.report.json`` (every object with its reason, the options
and provenance).
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from pickplace.calibration.triangulate import triangulate, undistort_pixels
from pickplace.camera import Camera, StereoRig
from pickplace.errors import InputError
from pickplace.geometry import R_to_rpy, invert, make_T, rigid_register, rotvec_to_R, transform_points
from pickplace.io import atomic_write_json
from pickplace.vision.features import (
    DescriptorIndex,
    Features,
    find_homography,
    is_convex_quad,
    orb_features,
    perspective_transform,
)
from pickplace.vision.segment import Blob, SegmentOptions, hsv_mask, segment

if TYPE_CHECKING:
    from pickplace.workcell import ObjectSpec, Workcell

__all__ = [
    "DetectOptions",
    "Detection",
    "TemplateModel",
    "Detector",
    "detect_objects",
    "write_detections",
    "read_detections",
    "detections_report",
]


# ------------------------------------------------------------------------------------------ options
@dataclass(frozen=True)
class DetectOptions:
    """Detection parameters (defaults measured on simulated 1280x720 scenes at 0.8-1.2 m).

    Attributes
    ----------
    segment_scale : float
        Segmentation runs on the images resized by this factor (ROIs only; fine work is full size).
    segment : SegmentOptions
        Morphology and blob filters, in pixels of the *downscaled* image.
    max_candidates : int
        Blobs tried per object and image, largest first.
    roi_margin_px : int
        Margin around a blob's bounding box (full-size pixels).
    roi_target_px : float
        A ROI is upsampled so that the blob's longer side is about this many pixels.
    max_roi_upscale : float
    template_scales : tuple of float
        Scales of the texture image at which template features are computed.
    n_template_features : int
        ORB features per template scale.
    n_roi_features : int
        ORB features per ROI.
    n_levels : int
        ORB pyramid levels in the ROIs (the upsampling already brings the face near the template's
        scales).
    fast_threshold : int
        ORB FAST threshold (ROIs and template).
    ratio : float
        Lowe ratio.
    ransac_px : float
        RANSAC threshold in full-size image pixels.
    homography_method : int
        ``cv2.findHomography`` method: ``cv2.USAC_ACCURATE`` (GC-RANSAC with local optimisation) is
        about 8x faster than ``cv2.RANSAC`` on these match sets (0.27 vs 2.2 ms), same inliers.
    min_inliers : int
        RANSAC inliers needed in each image.
    stereo_transfer : bool
        Find the texture with ORB in the left image only and predict the right image's homography from
        the left face's monocular pose (``solvePnP``), then refine it by ECC; ORB runs in the right image
        only when that fails. Saves one ORB pass per object; the right ECC correlation still checks
        that the texture is there.
    transfer_max_shift_px : float
        How far ECC may move the predicted right face corners.
    ecc : bool
        Refine each homography photometrically (ECC).
    ecc_left : bool
        Also in the left image (where ORB found the face; the right one is always refined when
        predicted, since the prediction carries the monocular depth error).
    ecc_min_corr : float
        ECC correlation needed to accept the refined homography (else the RANSAC one is kept).
    ecc_max_shift_px : float
        The ECC result may move the face (inner points) at most this much from the RANSAC homography
        (a poor RANSAC fit on a small, blurred face can be 10+ px off; ECC recovers it).
    ecc_oversample : float
        Template pixels per image pixel in the ECC alignment.
    ecc_border_px : float
        Border of the face (image pixels) left out of the ECC alignment.
    ecc_iters : int
        ECC iterations at most.
    ecc_eps : float
        ECC stops when the correlation gains less than this.
    ecc_blur : int
        ECC's Gaussian pre-filter size (odd; 1 = none).
    photometric : bool
        Refine the face pose by aligning the template with both images at once (6 DoF, sub-pixel;
        far better conditioned than two independent 8-DoF homographies on a small face).
    photo_oversample : float
        Template samples per image pixel in that alignment.
    photo_iters : int
        Gauss-Newton iterations.
    grid : int
        ``grid x grid`` face points used for triangulation and pose refinement.
    max_reproj_px : float
        RMS reprojection error (each image) above which a detection is rejected.
    max_size_error : float
        Relative error allowed between the triangulated face's edge lengths and the physical size.
    max_register_rms_m : float
        RMS residual allowed of the rigid registration of the triangulated face points.
    silhouette_points : int
        Contour points per image used by the silhouette fit of untextured objects.
    outline_points : int
        Points per circle of a cylinder's model outline.
    silhouette_max_nfev : int
        Function evaluations of the silhouette fit at most.
    contour_offset_px : float
        How far inside the true outline the segmented contour's pixel centres lie (half a pixel in
        principle; 0.6-0.65 measured on anti-aliased renders, where mixed pixels fail the HSV test).
    max_silhouette_rms_px : float
        RMS silhouette residual above which an untextured detection is rejected.
    max_area_ratio : float
        Untextured: observed blob area / predicted silhouette area must lie within
        ``[1 / max_area_ratio, max_area_ratio]``.
    """

    segment_scale: float = 0.5
    segment: SegmentOptions = field(
        default_factory=lambda: SegmentOptions(
            open_px=3, close_px=7, min_area_px=60.0, min_solidity=0.5, max_aspect=5.0, max_blobs=3
        )
    )
    max_candidates: int = 2
    roi_margin_px: int = 12
    roi_target_px: float = 300.0
    max_roi_upscale: float = 4.0
    template_scales: tuple[float, ...] = (0.6, 0.35)
    n_template_features: int = 800
    n_roi_features: int = 600
    n_levels: int = 5
    fast_threshold: int = 7
    ratio: float = 0.85
    ransac_px: float = 2.0
    homography_method: int = cv2.USAC_ACCURATE
    min_inliers: int = 12
    stereo_transfer: bool = True
    transfer_max_shift_px: float = 10.0
    ecc: bool = True
    ecc_left: bool = True
    ecc_min_corr: float = 0.85
    ecc_max_shift_px: float = 20.0
    ecc_oversample: float = 1.5
    ecc_border_px: float = 1.0
    ecc_iters: int = 30
    ecc_eps: float = 1e-3
    ecc_blur: int = 3
    photometric: bool = True
    photo_oversample: float = 0.75
    photo_iters: int = 3
    grid: int = 5
    max_reproj_px: float = 1.5
    max_size_error: float = 0.10
    max_register_rms_m: float = 0.004
    silhouette_points: int = 30
    outline_points: int = 24
    silhouette_max_nfev: int = 12
    contour_offset_px: float = 0.6
    max_silhouette_rms_px: float = 2.0
    max_area_ratio: float = 1.35

    def to_dict(self) -> dict[str, Any]:
        """Plain values (infinite limits as None, so that the JSON stays standard)."""

        def clean(v: Any) -> Any:
            if isinstance(v, dict):
                return {k: clean(x) for k, x in v.items()}
            if isinstance(v, float) and not np.isfinite(v):
                return None
            return v

        return clean(asdict(self))


# ------------------------------------------------------------------------------------------ results
@dataclass(frozen=True)
class Detection:
    """One object's detection result.

    Attributes
    ----------
    name : str
    found : bool
    T_base_obj, T_cam_obj : ndarray, shape (4, 4) or None
        Object pose in the base / left camera frame (None when not found).
    position_m : ndarray, shape (3,) or None
        ``T_base_obj[:3, 3]``.
    rpy_deg : ndarray, shape (3,) or None
        Roll, pitch, yaw of ``T_base_obj`` (deg, URDF convention).
    score : float
        In [0, 1]: the ECC correlation (textured, the lower of both images) or the silhouette overlap
        (untextured); 0 when not found.
    inliers : tuple of int
        RANSAC inliers (left, right); (0, 0) for untextured objects.
    reproj_px : float
        RMS reprojection error (worst image) of the face points or silhouette.
    reason : str
        Why accepted or rejected.
    method : str
        ``"texture"`` or ``"silhouette"``.
    symmetric_axis : str or None
        ``"z"`` when the rotation about the object's z axis is arbitrary (cylinder).
    symmetry_deg : float or None
        For a symmetric shape, the period of its rotational ambiguity about ``symmetric_axis``
        (0 = continuous, 180 for an untextured box).
    quads : tuple of ndarray or None
        Left/right image positions (4, 2) of the textured face corners (for overlays).
    """

    name: str
    found: bool
    T_base_obj: NDArray[np.float64] | None = None
    T_cam_obj: NDArray[np.float64] | None = None
    score: float = 0.0
    inliers: tuple[int, int] = (0, 0)
    reproj_px: float = float("nan")
    reason: str = ""
    method: str = ""
    symmetric_axis: str | None = None
    symmetry_deg: float | None = None
    quads: tuple[NDArray[np.float64], NDArray[np.float64]] | None = field(default=None, compare=False)
    blobs: tuple[Blob | None, Blob | None] | None = field(default=None, compare=False, repr=False)

    @property
    def position_m(self) -> NDArray[np.float64] | None:
        """``T_base_obj[:3, 3]`` (3,) in metres; None when not found."""
        return None if self.T_base_obj is None else self.T_base_obj[:3, 3].copy()

    @property
    def rpy_deg(self) -> NDArray[np.float64] | None:
        """Roll, pitch, yaw (3,) of ``T_base_obj`` in degrees (URDF convention); None when not found."""
        return None if self.T_base_obj is None else np.degrees(R_to_rpy(self.T_base_obj[:3, :3]))

    def to_dict(self) -> dict[str, Any]:
        """The ``detections.json`` record (found objects) with the extra diagnostic keys."""
        d: dict[str, Any] = {"name": self.name}
        if self.found and self.T_base_obj is not None:
            d.update(
                {
                    "T_base_obj": self.T_base_obj.tolist(),
                    "position_m": self.position_m.tolist(),
                    "rpy_deg": self.rpy_deg.tolist(),
                    "score": round(float(self.score), 4),
                    "inliers": [int(self.inliers[0]), int(self.inliers[1])],
                    "reproj_px": round(float(self.reproj_px), 4),
                    "method": self.method,
                    "symmetric_axis": self.symmetric_axis,
                    "symmetry_deg": self.symmetry_deg,
                    "T_cam_obj": self.T_cam_obj.tolist() if self.T_cam_obj is not None else None,
                }
            )
        d["found"] = bool(self.found)
        d["reason"] = self.reason
        return d


def _not_found(
    name: str, reason: str, method: str = "", inliers: tuple[int, int] = (0, 0), blobs: tuple | None = None
) -> Detection:
    return Detection(name, False, inliers=inliers, reason=reason, method=method, blobs=blobs)


# ------------------------------------------------------------------------------------------ template
@dataclass(frozen=True)
class TemplateModel:
    """An object's texture template: its features (texture pixels) and the map to the object frame.

    Texture pixel ``(u, v)`` (OpenCV pixel centres, the image spanning ``[-0.5, W - 0.5]``) lies on the
    top face at ``x = (u + 0.5) / W * w - w / 2``, ``y = h / 2 - (v + 0.5) / H * h``, ``z = height / 2``
    (image x along the object's +x, image down along the object's -y, centre at the face centre).
    """

    name: str
    gray: NDArray[np.uint8]
    features: Features
    index: DescriptorIndex = field(repr=False, compare=False)
    size_m: tuple[float, float] = (0.0, 0.0)
    z_top: float = 0.0

    @property
    def size_px(self) -> tuple[int, int]:
        """``(width, height)`` of the texture image in pixels."""
        return int(self.gray.shape[1]), int(self.gray.shape[0])

    def corners_px(self) -> NDArray[np.float64]:
        """Texture image corners (4, 2): top-left, top-right, bottom-right, bottom-left."""
        w, h = self.size_px
        return np.array([[-0.5, -0.5], [w - 0.5, -0.5], [w - 0.5, h - 0.5], [-0.5, h - 0.5]])

    def grid_px(self, n: int, inset: float = 0.06) -> NDArray[np.float64]:
        """An ``n x n`` grid of texture points (n*n, 2), inset from the edges by a fraction."""
        w, h = self.size_px
        u = np.linspace(-0.5 + inset * w, w - 0.5 - inset * w, n)
        v = np.linspace(-0.5 + inset * h, h - 0.5 - inset * h, n)
        uu, vv = np.meshgrid(u, v)
        return np.column_stack([uu.ravel(), vv.ravel()])

    def to_object(self, uv: ArrayLike) -> NDArray[np.float64]:
        """Texture pixels (N, 2) -> points on the top face in the object frame (N, 3)."""
        uv = np.asarray(uv, dtype=float).reshape(-1, 2)
        w, h = self.size_px
        x = (uv[:, 0] + 0.5) / w * self.size_m[0] - self.size_m[0] / 2
        y = self.size_m[1] / 2 - (uv[:, 1] + 0.5) / h * self.size_m[1]
        return np.column_stack([x, y, np.full(len(uv), self.z_top)])

    @staticmethod
    def build(spec: ObjectSpec, options: DetectOptions | None = None) -> TemplateModel:
        """Template of an ``ObjectSpec`` with a texture (features at ``options.template_scales``)."""
        opt = options or DetectOptions()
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
            DescriptorIndex(feats.descriptors),
            (float(tex.size_m[0]), float(tex.size_m[1])),
            spec.height / 2.0,
        )


# ------------------------------------------------------------------------------------------ helpers
def _gray(img: NDArray) -> NDArray[np.uint8]:
    return cv2.cvtColor(img, cv2.COLOR_BGR2GRAY) if img.ndim == 3 else img


def _scale_blob_box(b: Blob, s: float, margin: int, shape: tuple[int, int]) -> tuple[int, int, int, int]:
    """Full-size ROI (x0, y0, x1, y1) of a blob found at scale ``s``."""
    x, y, w, h = b.bbox
    x0 = int(np.floor(x / s)) - margin
    y0 = int(np.floor(y / s)) - margin
    x1 = int(np.ceil((x + w) / s)) + margin
    y1 = int(np.ceil((y + h) / s)) + margin
    H, W = shape
    return max(0, x0), max(0, y0), min(W, x1), min(H, y1)


def _roi_features(
    gray: NDArray, blob_mask_small: NDArray, box: tuple[int, int, int, int], s_seg: float, opt: DetectOptions
) -> Features:
    """ORB features in a ROI (upsampled), keypoints inside the blob; returned in full-image pixels."""
    x0, y0, x1, y1 = box
    crop = gray[y0:y1, x0:x1]
    if crop.size == 0:
        return Features.empty()
    ext = max(x1 - x0, y1 - y0)
    f = float(np.clip(opt.roi_target_px / max(ext, 1), 1.0, opt.max_roi_upscale))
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
        opt.n_roi_features,
        fast_threshold=opt.fast_threshold,
        edge_threshold=15,
        patch_size=31,
        n_levels=opt.n_levels,
    )
    pts = np.column_stack(
        [(feats.points[:, 0] + 0.5) / fx - 0.5 + x0, (feats.points[:, 1] + 0.5) / fy - 0.5 + y0]
    )
    return Features(pts, feats.descriptors, feats.sizes / fx, feats.angles)


def _distort(cam: Camera, uv_ideal: NDArray) -> NDArray:
    """Ideal (undistorted) pixels (N, 2) of a camera -> its raw (distorted) pixels (N, 2).

    OpenCV's 5-coefficient model evaluated in numpy (``cv2.projectPoints`` gives the same to 1e-9 px
    but is far slower on the million points of a remap table).
    """
    uv = np.asarray(uv_ideal, dtype=np.float64).reshape(-1, 2)
    D = np.asarray(cam.D, dtype=np.float64).reshape(-1)
    if not np.any(D):
        return uv.copy()
    K = cam.K
    y = (uv[:, 1] - K[1, 2]) / K[1, 1]
    x = (uv[:, 0] - K[0, 2] - K[0, 1] * y) / K[0, 0]
    if D.size > 5 and np.any(D[5:]):
        p = np.column_stack([x, y, np.ones(len(x))])
        out, _ = cv2.projectPoints(p.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), K, D)
        return out.reshape(-1, 2)
    k1, k2, p1, p2, k3 = (list(D[:5]) + [0.0] * 5)[:5]
    r2 = x * x + y * y
    radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    return np.column_stack([K[0, 0] * xd + K[0, 1] * yd + K[0, 2], K[1, 1] * yd + K[1, 2]])


def _ideal_crop(gray: NDArray, cam: Camera, x0: int, y0: int, x1: int, y1: int) -> NDArray[np.float32]:
    """The region ``[x0, x1) x [y0, y1)`` of the *ideal* (distortion-free) image of a raw image.

    Homographies are exact only without lens distortion, so photometric alignment runs on this crop.
    """
    uu, vv = np.meshgrid(np.arange(x0, x1, dtype=np.float64), np.arange(y0, y1, dtype=np.float64))
    src = _distort(cam, np.column_stack([uu.ravel(), vv.ravel()]))
    mx = src[:, 0].reshape(uu.shape).astype(np.float32)
    my = src[:, 1].reshape(uu.shape).astype(np.float32)
    return cv2.remap(gray, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE).astype(np.float32)


_ELL3 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))
_ELL5 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5))


class _IdealMap:
    """Remap tables from a camera's ideal (distortion-free, same K) image to its raw image, over the
    image plus a margin (so that faces near the border still have their ideal crop). Built once.
    """

    def __init__(self, cam: Camera, margin: int = 64) -> None:
        w, h = cam.image_size
        self.margin = margin
        self.cam = cam
        uu, vv = np.meshgrid(
            np.arange(-margin, w + margin, dtype=np.float64), np.arange(-margin, h + margin, dtype=np.float64)
        )
        src = _distort(cam, np.column_stack([uu.ravel(), vv.ravel()]))
        self.mx = src[:, 0].reshape(uu.shape).astype(np.float32)
        self.my = src[:, 1].reshape(uu.shape).astype(np.float32)

    def crop(self, img: NDArray, x0: int, y0: int, x1: int, y1: int, as_float: bool = True) -> NDArray:
        """The region ``[x0, x1) x [y0, y1)`` of the ideal image (float32, or the input's dtype)."""
        m = self.margin
        H, W = self.mx.shape
        if x0 + m < 0 or y0 + m < 0 or x1 + m > W or y1 + m > H:
            out = _ideal_crop(img, self.cam, x0, y0, x1, y1)
            return out if as_float else np.clip(out, 0, 255).round().astype(img.dtype)
        sl = (slice(y0 + m, y1 + m), slice(x0 + m, x1 + m))
        out = cv2.remap(img, self.mx[sl], self.my[sl], cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        return out.astype(np.float32) if as_float else out

    def color_mask(
        self, bgr: NDArray, spec: ObjectSpec, x0: int, y0: int, x1: int, y1: int
    ) -> NDArray[np.uint8]:
        """Where the ideal crop shows the object's colour (255), closed over dark texture strokes and
        slightly dilated: pixels outside are other things (an occluder) and are not compared.
        """
        c = self.crop(bgr, x0, y0, x1, y1, as_float=False)
        m = hsv_mask(c, spec.hsv_lower, spec.hsv_upper)
        m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, _ELL5)
        return cv2.dilate(m, _ELL3)


def _ecc_refine(
    gray: NDArray,
    imap: _IdealMap,
    tm: TemplateModel,
    H: NDArray,
    opt: DetectOptions,
    max_shift_px: float | None = None,
    bgr: NDArray | None = None,
    spec: ObjectSpec | None = None,
) -> tuple[NDArray | None, float]:
    """Photometric (ECC) refinement of a texture -> *ideal* image pixel homography.

    Returns the refined H and its ECC correlation, or ``(None, corr)`` when ECC fails, correlates below
    ``opt.ecc_min_corr`` or moves a corner more than ``max_shift_px`` (default ``opt.ecc_max_shift_px``).
    """
    max_shift = opt.ecc_max_shift_px if max_shift_px is None else max_shift_px
    corners = perspective_transform(H, tm.corners_px())
    w, h = tm.size_px
    quad_area = cv2.contourArea(corners.astype(np.float32).reshape(-1, 1, 2))
    # the template at about the face's resolution in the image (oversampled, never above the texture's)
    s = float(np.clip(opt.ecc_oversample * np.sqrt(max(quad_area, 1.0) / (w * h)), 0.05, 1.0))
    small = cv2.resize(tm.gray, None, fx=s, fy=s, interpolation=cv2.INTER_AREA) if s < 1 else tm.gray
    sh, sw = small.shape
    sx, sy = sw / w, sh / h
    # texture px -> small px: p_s = (p + 0.5) * s - 0.5 ; a border is dropped (the face edge mixes
    # with the box's sides in the image)
    b = max(1, round(opt.ecc_border_px * s / np.sqrt(max(quad_area, 1.0) / (w * h))))
    S = np.array([[sx, 0, 0.5 * sx - 0.5 - b], [0, sy, 0.5 * sy - 0.5 - b], [0, 0, 1.0]])
    tmpl = small[b : sh - b, b : sw - b].astype(np.float32)
    W0 = H @ np.linalg.inv(S)
    x0, y0 = np.floor(corners.min(axis=0)).astype(int) - 6
    x1, y1 = np.ceil(corners.max(axis=0)).astype(int) + 6
    W_img, H_img = imap.cam.image_size
    if x1 <= 0 or y1 <= 0 or x0 >= W_img or y0 >= H_img or x1 - x0 < 8 or y1 - y0 < 8:
        return None, -1.0
    crop = imap.crop(gray, x0, y0, x1, y1)
    mask = imap.color_mask(bgr, spec, x0, y0, x1, y1) if bgr is not None else None
    Tsh = np.array([[1.0, 0, -x0], [0, 1.0, -y0], [0, 0, 1.0]])
    W = Tsh @ W0
    W = (W / W[2, 2]).astype(np.float32)
    try:
        crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, opt.ecc_iters, opt.ecc_eps)
        corr, W = cv2.findTransformECC(tmpl, crop, W, cv2.MOTION_HOMOGRAPHY, crit, mask, opt.ecc_blur)
        if corr < opt.ecc_min_corr:
            # a far start (a poor RANSAC fit) converges slowly: go on with a strict criterion first
            crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 4 * opt.ecc_iters, 1e-6)
            corr, W = cv2.findTransformECC(tmpl, crop, W, cv2.MOTION_HOMOGRAPHY, crit, mask, opt.ecc_blur)
    except cv2.error:
        return None, -1.0
    Hr = np.linalg.inv(Tsh) @ W.astype(np.float64) @ S
    Hr /= Hr[2, 2]
    # how far the face moved, measured inside it (the corners extrapolate the RANSAC fit)
    inner = tm.grid_px(3, 0.2)
    shift = np.linalg.norm(perspective_transform(Hr, inner) - perspective_transform(H, inner), axis=1).max()
    if not np.isfinite(corr) or corr < opt.ecc_min_corr or shift > max_shift:
        return None, float(corr) if np.isfinite(corr) else -1.0
    return Hr, float(corr)


def _project_cam(rig: StereoRig, T_cam_obj: NDArray, p_obj: NDArray) -> tuple[NDArray, NDArray]:
    return rig.project(transform_points(T_cam_obj, p_obj))


def _refine_pose_stereo(
    rig: StereoRig, T0: NDArray, p_obj: NDArray, uv_l: NDArray, uv_r: NDArray, iterate: bool = True
) -> tuple[NDArray, float, float]:
    """Pose (4, 4) minimising the reprojection error of object points in both images; returns
    (T_cam_obj, rms_left, rms_right).
    """
    x0 = np.concatenate([cv2.Rodrigues(T0[:3, :3])[0].ravel(), T0[:3, 3]])
    Kl, Dl, Kr, Dr = rig.left.K, rig.left.D, rig.right.K, rig.right.D
    rvec_rl = cv2.Rodrigues(rig.R)[0].ravel()
    obs = np.concatenate([uv_l.ravel(), uv_r.ravel()])
    P = np.ascontiguousarray(p_obj, dtype=np.float64).reshape(-1, 1, 3)

    def proj(x: NDArray) -> NDArray:
        rv, t = x[:3], x[3:]
        pl, _ = cv2.projectPoints(P, rv, t, Kl, Dl)
        # right camera: x_r = R (R_co p + t) + T
        R_co = cv2.Rodrigues(rv)[0]
        Rr = rig.R @ R_co
        tr = rig.R @ t + rig.T.reshape(3)
        pr, _ = cv2.projectPoints(P, cv2.Rodrigues(Rr)[0], tr, Kr, Dr)
        return np.concatenate([pl.ravel(), pr.ravel()])

    del rvec_rl
    x = x0
    if iterate:
        x = least_squares(lambda x: proj(x) - obs, x0, method="lm", x_scale="jac", max_nfev=200).x
    T = make_T(rotvec_to_R(x[:3]), x[3:])
    r = (proj(x) - obs).reshape(2, -1, 2)
    rms = np.sqrt((r**2).sum(axis=2).mean(axis=1))
    return T, float(rms[0]), float(rms[1])


def _skew(v: NDArray) -> NDArray:
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def _photometric_refine(
    tm: TemplateModel,
    T0: NDArray,
    crops: list[tuple[NDArray, int, int, NDArray]],
    cams: list[tuple[NDArray, NDArray, NDArray]],
    opt: DetectOptions,
) -> tuple[NDArray, float]:
    """Refine a face pose by aligning the template with both ideal images at once (6 DoF + gain/bias
    per image, Gauss-Newton with Huber weights).

    Parameters
    ----------
    tm : TemplateModel
    T0 : ndarray, shape (4, 4)
        Initial T_cam_obj.
    crops : list of (ndarray, int, int, ndarray)
        Per image: ideal-image crop (float32), its top-left corner (x0, y0) in ideal pixels and a mask
        (uint8, same size) of the pixels that may be compared (the object's colour: not an occluder).
    cams : list of (K, R, t)
        Per image: intrinsics and the pose of the left camera frame in that camera (``x_k = R x + t``).
    opt : DetectOptions

    Returns
    -------
    T_cam_obj : ndarray, shape (4, 4)
    corr : float
        The lower of the two images' normalised correlations at the solution.
    """
    w, h = tm.size_px
    # template samples at about the image's resolution: texel pitch from the initial pose
    K0, R0, t0 = cams[0]
    c = transform_points(T0, tm.to_object(tm.corners_px()))
    q = c @ K0.T
    uv = q[:, :2] / q[:, 2:3]
    side = np.linalg.norm(np.roll(uv, -1, axis=0) - uv, axis=1)
    s = float(np.clip(opt.photo_oversample * max(side[0], side[2]) / w, 0.02, 1.0))
    small = cv2.resize(tm.gray, None, fx=s, fy=s, interpolation=cv2.INTER_AREA).astype(np.float32)
    sh, sw = small.shape
    b = max(1, round(opt.ecc_border_px * opt.photo_oversample))
    jj, ii = np.mgrid[b : sh - b, b : sw - b]
    tvals = small[jj, ii].ravel().astype(np.float64)
    uv_t = np.column_stack([(ii.ravel() + 0.5) * (w / sw) - 0.5, (jj.ravel() + 0.5) * (h / sh) - 0.5])
    P = tm.to_object(uv_t)
    grads = []
    for img, _, _, _ in crops:
        gx = cv2.Sobel(img, cv2.CV_32F, 1, 0, ksize=3, scale=1 / 8)
        gy = cv2.Sobel(img, cv2.CV_32F, 0, 1, ksize=3, scale=1 / 8)
        grads.append((gx, gy))
    T = T0.copy()
    ab = [np.array([1.0, 0.0]) for _ in crops]
    corr = -1.0
    for it in range(opt.photo_iters + 1):
        last = it == opt.photo_iters
        JtJ = np.zeros((10, 10))
        Jtr = np.zeros(10)
        corrs = []
        X = transform_points(T, P)
        for k, ((img, x0, y0, vmask), (K, Rk, tk), (gx, gy)) in enumerate(
            zip(crops, cams, grads, strict=True)
        ):
            Xk = X @ Rk.T + tk
            Z = Xk[:, 2]
            iz = 1.0 / Z
            u = K[0, 0] * Xk[:, 0] * iz + K[0, 2] - x0
            v = K[1, 1] * Xk[:, 1] * iz + K[1, 2] - y0
            mx = u.astype(np.float32).reshape(-1, 1)
            my = v.astype(np.float32).reshape(-1, 1)
            val = (
                cv2.remap(img, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
                .ravel()
                .astype(np.float64)
            )
            inside = (u >= 1) & (v >= 1) & (u < img.shape[1] - 2) & (v < img.shape[0] - 2)
            inside &= cv2.remap(vmask, mx, my, cv2.INTER_NEAREST).ravel() > 0
            if inside.sum() < 10:
                return T, -1.0
            if it == 0:  # gain and bias of the image against the template, by regression
                A = np.column_stack([tvals[inside], np.ones(int(inside.sum()))])
                ab[k] = np.linalg.lstsq(A, val[inside], rcond=None)[0]
            if last:
                corrs.append(float(np.corrcoef(val[inside], tvals[inside])[0, 1]))
                continue
            r = val - (ab[k][0] * tvals + ab[k][1])
            Gx = cv2.remap(gx, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE).ravel()
            Gy = cv2.remap(gy, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE).ravel()
            # dI/dX_k through the pinhole, rotated back into the left camera frame; the perturbation
            # (v, w) moves X by v + w x (X - t) (a rotation about the object's origin t decouples the
            # two better than one about the camera's), so dI/dw = (X - t) x dI/dX
            fu = Gx * K[0, 0] * iz
            fv = Gy * K[1, 1] * iz
            gk = np.column_stack([fu, fv, -(fu * Xk[:, 0] + fv * Xk[:, 1]) * iz])
            gX = gk @ Rk
            J = np.empty((len(P), 10))
            J[:, 0:3] = gX
            J[:, 3:6] = np.cross(X - T[:3, 3], gX)
            J[:, 6:] = 0.0
            J[:, 6 + 2 * k] = -tvals
            J[:, 7 + 2 * k] = -1.0
            ar = np.abs(r)
            sig = 1.4826 * np.median(ar[inside]) + 1e-6
            wgt = np.where(ar <= 1.5 * sig, 1.0, 1.5 * sig / np.maximum(ar, 1e-12)) * inside
            Jw = J * wgt[:, None]
            JtJ += Jw.T @ J
            Jtr += Jw.T @ r
        if last:
            corr = min(corrs)
            break
        try:
            d = -np.linalg.solve(JtJ + 1e-9 * np.eye(10), Jtr)
        except np.linalg.LinAlgError:
            break
        dR = rotvec_to_R(d[3:6])
        T = make_T(dR @ T[:3, :3], T[:3, 3] + d[0:3])
        for k in range(len(crops)):
            ab[k] = ab[k] + d[6 + 2 * k : 8 + 2 * k]
        if np.linalg.norm(d[0:3]) < 2e-6 and np.linalg.norm(d[3:6]) < 2e-5:
            # converged: one more pass computes the correlations
            opt = replace(opt, photo_iters=it + 1)
    return T, corr


def _table_frame(workcell: Workcell) -> tuple[NDArray, float | None]:
    """The table normal in the base frame and its top height (None when the workcell has no table)."""
    if getattr(workcell, "table", None) is None:
        return np.array([0.0, 0.0, 1.0]), None
    obs = {o.name: o for o in workcell.obstacles}
    t = workcell.table
    n = obs[t.obstacle].T_base_obs[:3, 2] if t.obstacle in obs else np.array([0.0, 0.0, 1.0])
    return n / np.linalg.norm(n), float(t.z_top)


def _frame_from_normal(n: NDArray, yaw: float) -> NDArray:
    """A rotation whose z axis is ``n`` and whose x axis is the base x rotated by ``yaw`` about n."""
    z = n / np.linalg.norm(n)
    ref = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = ref - z * (z @ ref)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R0 = np.column_stack([x, y, z])
    c, s = np.cos(yaw), np.sin(yaw)
    return R0 @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _outline_points(spec: ObjectSpec, n: int = 32) -> NDArray:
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


# ------------------------------------------------------------------------------------------ detector
class Detector:
    """Detects a workcell's objects in stereo pairs; caches the template features (built once).

    Parameters
    ----------
    rig : StereoRig
        Calibrated rig (image size must match the images).
    T_base_cam : array-like, shape (4, 4)
        Left camera pose in the robot base frame (hand-eye result).
    workcell : Workcell
        Object definitions (and the table, for untextured objects).
    names : list of str, optional
        Objects to look for (default: all of the workcell's).
    options : DetectOptions, optional
    """

    def __init__(
        self,
        rig: StereoRig,
        T_base_cam: ArrayLike,
        workcell: Workcell,
        names: list[str] | None = None,
        options: DetectOptions | None = None,
    ) -> None:
        self.rig = rig
        self.T_base_cam = np.asarray(T_base_cam, dtype=float).reshape(4, 4)
        self.T_cam_base = invert(self.T_base_cam)
        self.workcell = workcell
        self.options = options or DetectOptions()
        specs = [workcell.object(n) for n in names] if names else list(workcell.objects)
        self.specs = specs
        self.templates: dict[str, TemplateModel] = {
            s.name: TemplateModel.build(s, self.options) for s in specs if s.texture is not None
        }
        self.table_normal_base, self.table_z = _table_frame(workcell)
        self._imaps = (_IdealMap(rig.left), _IdealMap(rig.right)) if self.templates else (None, None)
        self.timings: dict[str, float] = {}

    # -------------------------------------------------------------------------------------- API
    def detect(self, left: NDArray, right: NDArray) -> list[Detection]:
        """Detect every configured object in a stereo pair (BGR images of the rig's size).

        Returns
        -------
        list of Detection
            One per object, in the configured order (``found=False`` for absent objects).
        """
        self._check_images(left, right)
        opt = self.options
        t0 = time.perf_counter()
        s = opt.segment_scale
        small = [
            cv2.resize(im, None, fx=s, fy=s, interpolation=cv2.INTER_AREA) if s != 1 else im
            for im in (left, right)
        ]
        hsv = [cv2.cvtColor(im, cv2.COLOR_BGR2HSV) for im in small]
        gray = [_gray(left), _gray(right)]
        self.timings = {"prepare_s": time.perf_counter() - t0}
        out = []
        for spec in self.specs:
            t1 = time.perf_counter()
            blobs = [
                segment(small[i], spec.hsv_lower, spec.hsv_upper, opt.segment, hsv=hsv[i])[1] for i in (0, 1)
            ]
            if not blobs[0] or not blobs[1]:
                which = "left" if not blobs[0] else "right"
                if not blobs[0] and not blobs[1]:
                    which = "either"
                out.append(
                    _not_found(
                        spec.name,
                        f"no region of the object's colour in the {which} image",
                        "texture" if spec.name in self.templates else "silhouette",
                    )
                )
            elif spec.name in self.templates:
                out.append(self._detect_textured(spec, self.templates[spec.name], gray, (left, right), blobs))
            else:
                out.append(self._detect_untextured(spec, left, right, blobs))
            self.timings[spec.name + "_s"] = time.perf_counter() - t1
        self.timings["total_s"] = time.perf_counter() - t0
        return out

    def _check_images(self, left: NDArray, right: NDArray) -> None:
        for nm, im in (("left", left), ("right", right)):
            if im is None or not hasattr(im, "shape") or im.ndim != 3 or im.shape[2] != 3:
                raise InputError(
                    f"{nm} image: a BGR colour image is needed, got "
                    f"{None if im is None else getattr(im, 'shape', type(im))}"
                )
        if left.shape != right.shape:
            raise InputError(
                f"left and right images differ in size: {left.shape[1]}x{left.shape[0]} vs "
                f"{right.shape[1]}x{right.shape[0]}"
            )
        w, h = self.rig.image_size
        if (left.shape[1], left.shape[0]) != (w, h):
            raise InputError(
                f"images are {left.shape[1]}x{left.shape[0]} but the stereo calibration is for "
                f"{w}x{h} — use the calibration of this camera and resolution"
            )

    # ------------------------------------------------------------------------------- textured
    def _face_homography(
        self, tm: TemplateModel, gray: NDArray, k: int, bgr: NDArray, spec: ObjectSpec, blobs: list[Blob]
    ) -> tuple[NDArray | None, int, float, Blob | None, str]:
        """Best texture -> ideal-pixel homography over the candidate blobs of one image.

        Returns (H or None, RANSAC inliers, ECC correlation, blob, reason when None).
        """
        opt = self.options
        best: tuple[NDArray | None, int, float, Blob | None, str] = (None, 0, -1.0, None, "no blob")
        for b in blobs[: opt.max_candidates]:
            box = _scale_blob_box(b, opt.segment_scale, opt.roi_margin_px, gray.shape[:2])
            feats = _roi_features(gray, b.mask, box, opt.segment_scale, opt)
            m = tm.index.match(feats.descriptors, opt.ratio)
            if len(m) < opt.min_inliers:
                if best[0] is None and best[1] == 0:
                    best = (None, 0, -1.0, b, f"{len(m)} template matches in the region")
                continue
            dst = undistort_pixels(self.rig.left if k == 0 else self.rig.right, feats.points[m[:, 0]])
            hr = find_homography(
                tm.features.points[m[:, 1]], dst, opt.ransac_px, opt.min_inliers, method=opt.homography_method
            )
            if not hr.found:
                if best[0] is None and hr.n_inliers >= best[1]:
                    best = (None, hr.n_inliers, -1.0, b, hr.reason)
                continue
            quad = perspective_transform(hr.H, tm.corners_px())
            if not is_convex_quad(quad, min_area=20.0):
                if best[0] is None:
                    best = (None, hr.n_inliers, -1.0, b, "matched face is not a convex quadrilateral")
                continue
            if best[0] is not None and hr.n_inliers <= best[1]:
                continue
            H, corr = hr.H, -1.0
            if opt.ecc and (opt.ecc_left or k != 0):
                He, corr = _ecc_refine(gray, self._imaps[k], tm, hr.H, opt, None, bgr, spec)
                if He is None:
                    if best[0] is None:
                        best = (
                            None,
                            hr.n_inliers,
                            corr,
                            b,
                            f"ECC alignment rejected (correlation {corr:.2f}, or it moved the face too far)",
                        )
                    continue
                H = He
            best = (H, hr.n_inliers, corr, b, "")
        return best

    def _detect_textured(
        self,
        spec: ObjectSpec,
        tm: TemplateModel,
        gray: list[NDArray],
        bgr: tuple[NDArray, NDArray],
        blobs: list[list[Blob]],
    ) -> Detection:
        opt = self.options
        rig = self.rig
        HL, nl, cl, bl, why_l = self._face_homography(tm, gray[0], 0, bgr[0], spec, blobs[0])
        HR = None
        nr, cr, br, why_r = 0, -1.0, None, ""
        how = "ORB in both images"
        if opt.stereo_transfer and HL is not None and opt.ecc:
            HR, cr = _ecc_refine(
                gray[1],
                self._imaps[1],
                tm,
                self._transfer(tm, HL),
                opt,
                opt.transfer_max_shift_px,
                bgr[1],
                spec,
            )
            how = "ORB left, predicted + ECC right"
        if HR is None:
            HR, nr, cr, br, why_r = self._face_homography(tm, gray[1], 1, bgr[1], spec, blobs[1])
            how = "ORB in both images"
        inl = (nl, nr)
        bb = (bl, br)
        if HL is None or HR is None:
            side = "left" if HL is None else "right"
            return _not_found(
                spec.name,
                f"texture not found in the {side} image: {why_l if HL is None else why_r}",
                "texture",
                inl,
                bb,
            )
        # homographies are in ideal pixels; the rig's functions take raw (distorted) pixels
        g = tm.grid_px(opt.grid)
        uv_l = _distort(rig.left, perspective_transform(HL, g))
        uv_r = _distort(rig.right, perspective_transform(HR, g))
        p_obj = tm.to_object(g)
        X = triangulate(rig, uv_l, uv_r)
        if not np.all(np.isfinite(X)) or np.any(X[:, 2] <= 0):
            return _not_found(
                spec.name, "triangulated face behind the camera (left/right mismatch)", "texture", inl, bb
            )
        # physical size check before any model is imposed: face edge lengths from the corner points
        c_l = _distort(rig.left, perspective_transform(HL, tm.corners_px()))
        c_r = _distort(rig.right, perspective_transform(HR, tm.corners_px()))
        Xc = triangulate(rig, c_l, c_r)
        edges = np.linalg.norm(np.roll(Xc, -1, axis=0) - Xc, axis=1)
        expect = np.array([tm.size_m[0], tm.size_m[1], tm.size_m[0], tm.size_m[1]])
        size_err = float(np.max(np.abs(edges / expect - 1.0)))
        if size_err > opt.max_size_error:
            return _not_found(
                spec.name,
                f"face size off by {100 * size_err:.0f}% (edges "
                f"{np.round(edges * 1000, 1).tolist()} mm, expected "
                f"{np.round(expect * 1000, 1).tolist()} mm): left/right mismatch or another "
                "object",
                "texture",
                inl,
                bb,
            )
        T0 = rigid_register(p_obj, X)
        reg_rms = float(np.sqrt(np.mean(np.sum((transform_points(T0, p_obj) - X) ** 2, axis=1))))
        if reg_rms > opt.max_register_rms_m:
            return _not_found(
                spec.name,
                f"triangulated face not planar/rigid (RMS {reg_rms * 1000:.1f} mm)",
                "texture",
                inl,
                bb,
            )
        T = T0
        if not opt.photometric:
            T, el, er = _refine_pose_stereo(rig, T0, p_obj, uv_l, uv_r)
        else:
            T, cp = self._photometric(tm, T, gray, bgr, spec)
            if cp < opt.ecc_min_corr:
                return _not_found(
                    spec.name, f"texture does not correlate at the stereo pose ({cp:.2f})", "texture", inl, bb
                )
            _, el, er = _refine_pose_stereo(rig, T, p_obj, uv_l, uv_r, iterate=False)
            cl, cr = cp, cp
        reproj = max(el, er)
        if reproj > opt.max_reproj_px:
            return _not_found(
                spec.name,
                f"reprojection error {el:.2f} / {er:.2f} px (left/right) above {opt.max_reproj_px} px",
                "texture",
                inl,
                bb,
            )
        # the textured face must face the camera
        face_c = transform_points(T, [[0.0, 0.0, tm.z_top]])[0]
        if float(T[:3, 2] @ (-face_c)) <= 0:
            return _not_found(spec.name, "textured face points away from the camera", "texture", inl, bb)
        score = float(min(cl, cr)) if opt.ecc and min(cl, cr) > 0 else float(min(nl, nr) / max(nl, nr, 1))
        T_base = self.T_base_cam @ T
        return Detection(
            spec.name,
            True,
            T_base,
            T,
            score,
            inl,
            reproj,
            f"texture matched ({how}): {nl}/{nr} inliers, ECC {cl:.3f}/{cr:.3f}, face size "
            f"within {100 * size_err:.1f}%, reprojection {el:.2f}/{er:.2f} px",
            "texture",
            None,
            None,
            (c_l, c_r),
            bb,
        )

    def _photometric(
        self,
        tm: TemplateModel,
        T: NDArray,
        gray: list[NDArray],
        bgr: tuple[NDArray, NDArray],
        spec: ObjectSpec,
    ) -> tuple[NDArray, float]:
        rig = self.rig
        crops = []
        cams = [(rig.left.K, np.eye(3), np.zeros(3)), (rig.right.K, rig.R, rig.T.reshape(3))]
        Xc = transform_points(T, tm.to_object(tm.corners_px()))
        for (K, Rk, tk), imap, g, im in zip(cams, self._imaps, gray, bgr, strict=True):
            q = (Xc @ Rk.T + tk) @ K.T
            uv = q[:, :2] / q[:, 2:3]
            x0, y0 = np.floor(uv.min(axis=0)).astype(int) - 6
            x1, y1 = np.ceil(uv.max(axis=0)).astype(int) + 6
            crops.append(
                (imap.crop(g, x0, y0, x1, y1), int(x0), int(y0), imap.color_mask(im, spec, x0, y0, x1, y1))
            )
        return _photometric_refine(tm, T, crops, cams, self.options)

    def _transfer(self, tm: TemplateModel, H_left: NDArray) -> NDArray:
        """Right-image (ideal pixels) homography predicted from the left one: the face's monocular pose
        (IPPE on face points), projected into the right camera.
        """
        g = tm.grid_px(3, 0.0)
        uv = perspective_transform(H_left, g)
        p = tm.to_object(g)
        ok, rv, tv = cv2.solvePnP(p, uv, self.rig.left.K, np.zeros(5), flags=cv2.SOLVEPNP_IPPE)
        if not ok:
            return H_left
        X = p @ cv2.Rodrigues(rv)[0].T + tv.ravel()
        q = (X @ self.rig.R.T + self.rig.T.reshape(3)) @ self.rig.right.K.T
        uv_r = q[:, :2] / q[:, 2:3]
        H, _ = cv2.findHomography(g.reshape(-1, 1, 2), uv_r.reshape(-1, 1, 2), 0)
        return H if H is not None else H_left

    # ----------------------------------------------------------------------------- untextured
    def _detect_untextured(
        self, spec: ObjectSpec, left: NDArray, right: NDArray, blobs: list[list[Blob]]
    ) -> Detection:
        opt = self.options
        s = opt.segment_scale
        rig = self.rig
        F = rig.fundamental()
        # pair blobs by the epipolar constraint (undistortion is ignored: a coarse test)
        best = None
        for bl in blobs[0][: opt.max_candidates]:
            cl = (bl.centroid + 0.5) / s - 0.5
            for br in blobs[1][: opt.max_candidates]:
                cr = (br.centroid + 0.5) / s - 0.5
                line = F @ np.array([cl[0], cl[1], 1.0])
                d = abs(line @ np.array([cr[0], cr[1], 1.0])) / np.hypot(line[0], line[1])
                area_ratio = max(bl.area, br.area) / max(min(bl.area, br.area), 1e-9)
                cost = d / 10.0 + area_ratio
                if best is None or cost < best[0]:
                    best = (cost, bl, br, cl, cr)
        _, bl, br, cl, cr = best
        bb = (bl, br)
        X0 = triangulate(rig, cl.reshape(1, 2), cr.reshape(1, 2))[0]
        if not np.all(np.isfinite(X0)) or X0[2] <= 0:
            return _not_found(
                spec.name, "blob centroids do not triangulate in front of the camera", "silhouette", blobs=bb
            )
        # full-resolution contours of both blobs (the downscaled ones are coarse)
        contours = []
        areas = []
        for im, b in ((left, bl), (right, br)):
            box = _scale_blob_box(b, s, 6, im.shape[:2])
            x0, y0, x1, y1 = box
            hsv = cv2.cvtColor(im[y0:y1, x0:x1], cv2.COLOR_BGR2HSV)
            _, fb = segment(
                im[y0:y1, x0:x1],
                spec.hsv_lower,
                spec.hsv_upper,
                SegmentOptions(
                    open_px=3,
                    close_px=9,
                    min_area_px=4 * opt.segment.min_area_px,
                    min_solidity=0.0,
                    max_aspect=100.0,
                    max_blobs=1,
                ),
                hsv=hsv,
            )
            if not fb:
                return _not_found(spec.name, "region lost at full resolution", "silhouette", blobs=bb)
            c = fb[0].contour + np.array([x0, y0], float)
            k = max(1, len(c) // opt.silhouette_points)
            contours.append(c[::k])
            areas.append(fb[0].area)
        n = self.table_normal_base
        p_base0 = transform_points(self.T_base_cam, X0)
        yaw0 = 0.0
        if spec.shape == "box":
            yaw0 = self._yaw_from_rect(bl, s, n, p_base0)
        outline = _outline_points(spec, opt.outline_points)
        sym = spec.shape == "cylinder"

        R0 = _frame_from_normal(n, yaw0)

        def pose(x: NDArray) -> NDArray:
            if sym:
                return make_T(R0, x[:3])
            c, si = np.cos(x[3] - yaw0), np.sin(x[3] - yaw0)
            return make_T(R0 @ np.array([[c, -si, 0.0], [si, c, 0.0], [0.0, 0.0, 1.0]]), x[:3])

        def resid(x: NDArray) -> NDArray:
            T_cam = self.T_cam_base @ pose(x)
            pl, pr = _project_cam(rig, T_cam, outline)
            # boundary pixels' centres lie about half a pixel inside the true outline
            return (
                np.concatenate(
                    [_dist_to_polygon(contours[0], _hull(pl)), _dist_to_polygon(contours[1], _hull(pr))]
                )
                + opt.contour_offset_px
            )

        x0 = np.concatenate([p_base0, [] if sym else [yaw0]])
        res = least_squares(
            resid,
            x0,
            loss="soft_l1",
            f_scale=1.5,
            x_scale=np.r_[[0.01] * 3, [] if sym else [0.1]],
            diff_step=1e-4,
            max_nfev=opt.silhouette_max_nfev,
        )
        T_base = pose(res.x)
        T_cam = self.T_cam_base @ T_base
        r = resid(res.x)
        nl_ = len(contours[0])
        el = float(np.sqrt(np.mean(r[:nl_] ** 2)))
        er = float(np.sqrt(np.mean(r[nl_:] ** 2)))
        pl, pr = _project_cam(rig, T_cam, outline)
        pred_area = [cv2.contourArea(_hull(p).astype(np.float32).reshape(-1, 1, 2)) for p in (pl, pr)]
        ratios = [a / max(pa, 1e-9) for a, pa in zip(areas, pred_area, strict=True)]
        reproj = max(el, er)
        if reproj > opt.max_silhouette_rms_px:
            return _not_found(
                spec.name,
                f"silhouette does not fit the {spec.shape} model (RMS {el:.2f} / {er:.2f} px)",
                "silhouette",
                blobs=bb,
            )
        if any(rt > opt.max_area_ratio or rt < 1 / opt.max_area_ratio for rt in ratios):
            return _not_found(
                spec.name,
                f"region area {ratios[0]:.2f} / {ratios[1]:.2f} x the model's silhouette: wrong size",
                "silhouette",
                blobs=bb,
            )
        score = float(max(0.0, 1.0 - max(abs(1 - r_) for r_ in ratios)))
        return Detection(
            spec.name,
            True,
            T_base,
            T_cam,
            score,
            (0, 0),
            reproj,
            f"silhouette fit {el:.2f} / {er:.2f} px RMS, area ratio {ratios[0]:.2f} / {ratios[1]:.2f}",
            "silhouette",
            "z",
            0.0 if sym else 180.0,
            None,
            bb,
        )

    def _yaw_from_rect(self, b: Blob, s: float, n: NDArray, p_base: NDArray) -> float:
        """Yaw of a box's long side from the min-area rectangle, back-projected onto the table plane."""
        corners = (b.rect_corners() + 0.5) / s - 0.5
        e = (
            corners[1] - corners[0]
            if np.linalg.norm(corners[1] - corners[0]) >= np.linalg.norm(corners[2] - corners[1])
            else corners[2] - corners[1]
        )
        c = corners.mean(axis=0)
        pts = np.array([c - e / 2, c + e / 2])
        # rays through the two points intersected with the plane through p_base with normal n
        K = self.rig.left.K
        uv = cv2.undistortPoints(pts.reshape(-1, 1, 2), K, self.rig.left.D).reshape(-1, 2)
        rays_cam = np.column_stack([uv, np.ones(2)])
        R = self.T_base_cam[:3, :3]
        o = self.T_base_cam[:3, 3]
        rays = rays_cam @ R.T
        t = ((p_base - o) @ n) / (rays @ n)
        P = o + rays * t[:, None]
        d = P[1] - P[0]
        x_ref = _frame_from_normal(n, 0.0)
        return float(np.arctan2(d @ x_ref[:, 1], d @ x_ref[:, 0]))


def detect_objects(
    left: NDArray,
    right: NDArray,
    rig: StereoRig,
    T_base_cam: ArrayLike,
    workcell: Workcell,
    names: list[str] | None = None,
    options: DetectOptions | None = None,
) -> list[Detection]:
    """Detect the workcell's objects in one stereo pair (builds a :class:`Detector` each call; keep a
    Detector for a stream of pairs).

    Parameters
    ----------
    left, right : ndarray, shape (H, W, 3), uint8
        BGR images of the rig's size.
    rig : StereoRig
    T_base_cam : array-like, shape (4, 4)
    workcell : Workcell
    names : list of str, optional
        Objects to look for (default all).
    options : DetectOptions, optional

    Returns
    -------
    list of Detection
    """
    return Detector(rig, T_base_cam, workcell, names, options).detect(left, right)


# ------------------------------------------------------------------------------------------ files
def detections_report(detections: list[Detection], extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """Every object (found or not) with its reason, as written to the sidecar report."""
    rep: dict[str, Any] = {
        "objects": [d.to_dict() for d in detections],
        "found": [d.name for d in detections if d.found],
        "not_found": {d.name: d.reason for d in detections if not d.found},
    }
    if extra:
        rep.update(extra)
    return rep


def write_detections(
    path: str | Path, detections: list[Detection], report_extra: dict[str, Any] | None = None
) -> tuple[Path, Path]:
    """Write ``detections.json`` (found objects only) and ``<stem>.report.json`` (all, with reasons).

    ``detections.json`` is a JSON list of ``{name, T_base_obj, position_m, rpy_deg, score,
    inliers: [left, right], reproj_px, method, symmetric_axis, symmetry_deg, T_cam_obj, found, reason}``.

    Returns
    -------
    tuple of Path
        The detections file and the report file.
    """
    path = Path(path)
    found = [d.to_dict() for d in detections if d.found]
    rep_path = path.with_name(path.stem + ".report.json")
    atomic_write_json(rep_path, detections_report(detections, report_extra))
    atomic_write_json(path, found)
    return path, rep_path


def read_detections(path: str | Path) -> list[dict[str, Any]]:
    """Read ``detections.json``: a list of found objects, each with ``T_base_obj`` as a (4, 4) array.

    Raises
    ------
    InputError
        When the file is missing or not in the format :func:`write_detections` writes.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: detections file not found (run 'pickplace detect' first)")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: not valid JSON: {e}") from None
    if not isinstance(data, list):
        raise InputError(f"{path}: expected a JSON list of detections")
    out = []
    for i, d in enumerate(data):
        if not isinstance(d, dict) or "name" not in d or "T_base_obj" not in d:
            raise InputError(f"{path}: entry {i} needs 'name' and 'T_base_obj'")
        try:
            T = np.asarray(d["T_base_obj"], dtype=float)
        except (TypeError, ValueError):
            T = np.zeros(0)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise InputError(f"{path}: entry {i} ('{d['name']}'): T_base_obj must be a 4x4 matrix")
        R = T[:3, :3]
        if not np.allclose(R @ R.T, np.eye(3), atol=1e-4) or not np.allclose(T[3], [0, 0, 0, 1]):
            raise InputError(f"{path}: entry {i} ('{d['name']}'): T_base_obj is not a rigid transform")
        rec = dict(d)
        rec["T_base_obj"] = T
        if rec.get("T_cam_obj") is not None:
            rec["T_cam_obj"] = np.asarray(rec["T_cam_obj"], dtype=float)
        out.append(rec)
    return out
