"""Photometric refinement of a textured face: ECC homographies and the stereo 6-DoF alignment.

Homographies are exact only without lens distortion, so every alignment here runs on crops of the
*ideal* image (the raw image remapped to the distortion-free camera with the same K, :class:`IdealMap`).

- :func:`ecc_refine`: one image, a texture -> ideal-pixel homography refined by ECC
  (``cv2.findTransformECC``, homography model; occluders masked out by colour), on the crops of an
  :class:`IdealView` (one image's ideal-image regions, made once per detection).
- :func:`photometric_refine`: both images at once, the face pose (6 DoF + gain/bias per image) by
  Gauss-Newton on the template's intensities; it also measures the fraction of the face that the images
  confirm (the detection score).
- :func:`refine_pose_stereo`: the pose minimising the reprojection error of face points in both images
  (``scipy.optimize.least_squares``), the non-photometric path.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import least_squares

from pickplace.camera import Camera, StereoRig
from pickplace.geometry import make_T, transform_points
from pickplace.vision._kernels import photo_image_pass
from pickplace.vision.features import perspective_transform
from pickplace.vision.segment import hsv_mask

if TYPE_CHECKING:
    from pickplace.vision.detect_template import TemplateModel
    from pickplace.workcell import ObjectSpec

__all__ = [
    "RefineOptions",
    "PhotometricResult",
    "IdealMap",
    "IdealView",
    "distort",
    "ecc_refine",
    "photometric_refine",
    "refine_pose_stereo",
]


@dataclass(frozen=True)
class RefineOptions:
    """Photometric refinement (ECC per image, then the stereo alignment of the template).

    Attributes
    ----------
    ecc : bool
        Refine each homography photometrically (ECC).
    ecc_left : bool
        Also in the left image (where ORB found the face; the right one is always refined when
        predicted, since the prediction carries the monocular depth error).
    ecc_min_corr : float
        ECC correlation needed to accept the refined homography (else the RANSAC one is kept).
    ecc_max_shift_px : float
        The ECC result may move the face (inner points) at most this much from the RANSAC homography
        (a poor RANSAC fit on a small, blurred face can be 10+ px off; ECC recovers it) ...
    ecc_sure_corr : float
        ... unless it correlates at least this well.
    ecc_oversample : float
        Template pixels per image pixel in the ECC alignment (1.0: the same poses as 1.5 after the
        photometric stereo refinement, to 0.01 mm in the median, at half the ECC time).
    ecc_border_px : float
        Border of the face (image pixels) left out of the ECC and photometric alignments.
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
        Gauss-Newton iterations (2: the same instances found as with 3 on the cluttered development
        seeds 300-319 and 400-429, position medians 0.18 / 0.16 mm either way).
    confirm_contrast : float
        A face sample is *confirmed* by an image when it shows the object's colour there and its
        intensity matches the template's (after gain and bias) within this fraction of the template's
        contrast (standard deviation); the score is the confirmed fraction of the face.
    half_turn_check : float
        A texture whose correlation with itself turned by half a turn exceeds this is also scored at
        the pose turned by half a turn (the better kept; both alike: ``symmetry_deg = 180``).
    """

    ecc: bool = True
    ecc_left: bool = True
    ecc_min_corr: float = 0.75
    ecc_sure_corr: float = 0.93
    ecc_max_shift_px: float = 20.0
    ecc_oversample: float = 1.0
    ecc_border_px: float = 1.0
    ecc_iters: int = 30
    ecc_eps: float = 1e-3
    ecc_blur: int = 3
    photometric: bool = True
    photo_oversample: float = 0.75
    photo_iters: int = 2
    confirm_contrast: float = 0.4
    half_turn_check: float = 0.3


@dataclass(frozen=True)
class PhotometricResult:
    """Result of :func:`photometric_refine`.

    Attributes
    ----------
    T_cam_obj : ndarray, shape (4, 4)
    corr : float
        The lower of the two images' normalised correlations over the compared (visible) samples.
    confirmed : tuple of float
        Per image, the fraction of the face's samples that image confirms, in [0, 1].
    """

    T_cam_obj: NDArray[np.float64]
    corr: float
    confirmed: tuple[float, ...]

    @property
    def score(self) -> float:
        """Mean confirmed fraction over the images, in [0, 1]."""
        # (plain arithmetic: numpy's mean of a pair, pairwise summed, is the same number)
        return sum(self.confirmed) / len(self.confirmed) if self.confirmed else 0.0


def distort(cam: Camera, uv_ideal: NDArray) -> NDArray:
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
    src = distort(cam, np.column_stack([uu.ravel(), vv.ravel()]))
    mx = src[:, 0].reshape(uu.shape).astype(np.float32)
    my = src[:, 1].reshape(uu.shape).astype(np.float32)
    return cv2.remap(gray, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE).astype(np.float32)


_ELL3 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))
_ELL5 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5))


class IdealMap:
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
        src = distort(cam, np.column_stack([uu.ravel(), vv.ravel()]))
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
        return _color_mask(self.crop(bgr, x0, y0, x1, y1, as_float=False), spec)


class IdealView:
    """One raw BGR image seen through its camera's :class:`IdealMap`, for one detection: the ideal-image
    regions asked for are remapped once (colour), with ``pad`` pixels more on each side, and a region
    inside one already made is cut from it (the same pixels). The ECC of a face and the stereo
    alignment after it ask for nearly the same region; the grey crop and every object's colour mask
    come from the one colour remap.

    Parameters
    ----------
    imap : IdealMap
        The camera's remap tables.
    image : ndarray, shape (H, W, 3), uint8
        The raw BGR image.
    pad : int
        Pixels added on each side of a region made.
    """

    def __init__(self, imap: IdealMap, image: NDArray, pad: int = 4) -> None:
        self.imap = imap
        self.image = image
        self.pad = int(pad)
        self._regions: list[tuple[tuple[int, int, int, int], NDArray, dict]] = []

    @property
    def cam(self) -> Camera:
        """The camera."""
        return self.imap.cam

    def _region(self, x0: int, y0: int, x1: int, y1: int) -> tuple[tuple[int, int, int, int], NDArray, dict]:
        for r in self._regions:
            a, b, c, d = r[0]
            if a <= x0 and b <= y0 and x1 <= c and y1 <= d:
                return r
        p = self.pad
        box = (x0 - p, y0 - p, x1 + p, y1 + p)
        r = (box, self.imap.crop(self.image, *box, as_float=False), {})
        self._regions.append(r)
        return r

    def crop(self, x0: int, y0: int, x1: int, y1: int) -> NDArray[np.float32]:
        """The grey region ``[x0, x1) x [y0, y1)`` of the ideal image (float32)."""
        box, bgr, made = self._region(x0, y0, x1, y1)
        if "gray" not in made:
            made["gray"] = cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY).astype(np.float32)
        return made["gray"][y0 - box[1] : y1 - box[1], x0 - box[0] : x1 - box[0]]

    def color_mask(self, spec: ObjectSpec, x0: int, y0: int, x1: int, y1: int) -> NDArray[np.uint8]:
        """:meth:`IdealMap.color_mask` of the region (made over the whole padded region, then cut)."""
        box, bgr, made = self._region(x0, y0, x1, y1)
        key = ("mask", tuple(spec.hsv_lower), tuple(spec.hsv_upper))
        if key not in made:
            made[key] = _color_mask(bgr, spec)
        return made[key][y0 - box[1] : y1 - box[1], x0 - box[0] : x1 - box[0]]


def _color_mask(bgr_ideal: NDArray, spec: ObjectSpec) -> NDArray[np.uint8]:
    m = hsv_mask(bgr_ideal, spec.hsv_lower, spec.hsv_upper)
    m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, _ELL5)
    return cv2.dilate(m, _ELL3)


def ecc_refine(
    view: IdealView,
    tm: TemplateModel,
    H: NDArray,
    opt: RefineOptions,
    max_shift_px: float | None = None,
    spec: ObjectSpec | None = None,
) -> tuple[NDArray | None, float]:
    """Photometric (ECC) refinement of a texture -> *ideal* image pixel homography.

    Parameters
    ----------
    view : IdealView
        The image (its ideal crops).
    tm : TemplateModel
    H : ndarray, shape (3, 3)
        Texture pixels -> ideal image pixels, the start.
    opt : RefineOptions
    max_shift_px : float, optional
        Default ``opt.ecc_max_shift_px``.
    spec : ObjectSpec, optional
        Given, only pixels of the object's colour are compared (occluders left out).

    Returns
    -------
    H : ndarray, shape (3, 3) or None
        The refined homography; None when ECC fails, correlates below ``opt.ecc_min_corr`` or moves
        the face more than ``max_shift_px``.
    corr : float
        The ECC correlation (-1 when it failed).
    """
    max_shift = opt.ecc_max_shift_px if max_shift_px is None else max_shift_px
    corners = perspective_transform(H, tm.corners_px())
    w, h = tm.size_px
    quad_area = cv2.contourArea(corners.astype(np.float32).reshape(-1, 1, 2))
    # the template at about the face's resolution in the image (oversampled, never above the texture's)
    # (Python's math on these scalars: numpy's scalar functions cost ~10 us each here, same numbers)
    s = min(max(opt.ecc_oversample * math.sqrt(max(quad_area, 1.0) / (w * h)), 0.05), 1.0)
    small = tm.resized(tm.size_at(s))
    sh, sw = small.shape
    sx, sy = sw / w, sh / h
    # texture px -> small px: p_s = (p + 0.5) * s - 0.5 ; a border is dropped (the face edge mixes
    # with the box's sides in the image)
    b = max(1, round(opt.ecc_border_px * s / math.sqrt(max(quad_area, 1.0) / (w * h))))
    S = np.array([[sx, 0, 0.5 * sx - 0.5 - b], [0, sy, 0.5 * sy - 0.5 - b], [0, 0, 1.0]])
    tmpl = small[b : sh - b, b : sw - b].astype(np.float32)
    # (S and the shift below are inverted in closed form: np.linalg.inv of a 3x3 costs more than ECC's
    # arithmetic around it)
    S_inv = np.array([[1.0 / sx, 0, -S[0, 2] / sx], [0, 1.0 / sy, -S[1, 2] / sy], [0, 0, 1.0]])
    W0 = H @ S_inv
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    x0, y0 = math.floor(lo[0]) - 6, math.floor(lo[1]) - 6
    x1, y1 = math.ceil(hi[0]) + 6, math.ceil(hi[1]) + 6
    W_img, H_img = view.cam.image_size
    if x1 <= 0 or y1 <= 0 or x0 >= W_img or y0 >= H_img or x1 - x0 < 8 or y1 - y0 < 8:
        return None, -1.0
    crop = view.crop(x0, y0, x1, y1)
    mask = view.color_mask(spec, x0, y0, x1, y1) if spec is not None else None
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
    Tsh_inv = np.array([[1.0, 0, x0], [0, 1.0, y0], [0, 0, 1.0]])
    Hr = Tsh_inv @ W.astype(np.float64) @ S
    Hr /= Hr[2, 2]
    # how far the face moved, measured inside it (the corners extrapolate the RANSAC fit)
    inner = tm.grid_px(3, 0.2)
    shift = np.linalg.norm(perspective_transform(Hr, inner) - perspective_transform(H, inner), axis=1).max()
    # a far move is a drift, unless the texture is plainly there (a poor RANSAC fit on a large region)
    if not np.isfinite(corr) or corr < opt.ecc_min_corr or (shift > max_shift and corr < opt.ecc_sure_corr):
        return None, float(corr) if np.isfinite(corr) else -1.0
    return Hr, float(corr)


def refine_pose_stereo(
    rig: StereoRig, T0: NDArray, p_obj: NDArray, uv_l: NDArray, uv_r: NDArray, iterate: bool = True
) -> tuple[NDArray, float, float]:
    """Pose (4, 4) minimising the reprojection error of object points in both images; returns
    (T_cam_obj, rms_left, rms_right).
    """
    x0 = np.concatenate([cv2.Rodrigues(T0[:3, :3])[0].ravel(), T0[:3, 3]])
    Kl, Dl, Kr, Dr = rig.left.K, rig.left.D, rig.right.K, rig.right.D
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

    x = x0
    if iterate:
        x = least_squares(lambda x: proj(x) - obs, x0, method="lm", x_scale="jac", max_nfev=200).x
    T = make_T(_rodrigues(x[:3]), x[3:])
    r = (proj(x) - obs).reshape(2, -1, 2)
    rms = np.sqrt((r**2).sum(axis=2).mean(axis=1))
    return T, float(rms[0]), float(rms[1])


def _rodrigues(v: NDArray) -> NDArray:
    return cv2.Rodrigues(np.asarray(v, dtype=np.float64).reshape(3, 1))[0]


def photometric_refine(
    tm: TemplateModel,
    T0: NDArray,
    crops: list[tuple[NDArray, int, int, NDArray]],
    cams: list[tuple[NDArray, NDArray, NDArray]],
    opt: RefineOptions,
) -> PhotometricResult:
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
    opt : RefineOptions

    Returns
    -------
    PhotometricResult
        The pose, the lower correlation of the two images (-1 when an image shows too little of the
        face) and the fraction of the face each image confirms (``opt.confirm_contrast``). With
        ``opt.photo_iters = 0`` the pose is only evaluated.
    """
    w, h = tm.size_px
    # template samples at about the image's resolution: texel pitch from the initial pose
    K0, R0, t0 = cams[0]
    c = transform_points(T0, tm.corners_obj())
    q = c @ K0.T
    uv = q[:, :2] / q[:, 2:3]
    side = np.linalg.norm(np.concatenate([uv[1:], uv[:1]]) - uv, axis=1)
    s = float(min(max(opt.photo_oversample * max(side[0], side[2]) / w, 0.02), 1.0))
    b = max(1, round(opt.ecc_border_px * opt.photo_oversample))
    tvals, P = tm.samples(tm.size_at(s), b)
    t_std = tm.samples_std(tm.size_at(s), b) + 1e-6
    grads = []
    for img, _, _, _ in crops:
        gx = cv2.Sobel(img, cv2.CV_32F, 1, 0, ksize=3, scale=1 / 8)
        gy = cv2.Sobel(img, cv2.CV_32F, 0, 1, ksize=3, scale=1 / 8)
        grads.append((gx, gy))
    cams = [tuple(np.ascontiguousarray(a, dtype=np.float64) for a in c) for c in cams]
    T = T0.copy()
    ab = [np.array([1.0, 0.0]) for _ in crops]  # gain, bias per image (updated in place)
    corr = -1.0
    confirmed: list[float] = []
    for it in range(opt.photo_iters + 1):
        last = it == opt.photo_iters
        JtJ = np.zeros((10, 10))
        Jtr = np.zeros(10)
        corrs = []
        X = np.ascontiguousarray(transform_points(T, P))
        t_obj = np.ascontiguousarray(T[:3, 3])
        for k, ((img, x0, y0, vmask), (K, Rk, tk), (gx, gy)) in enumerate(
            zip(crops, cams, grads, strict=True)
        ):
            # the gain and bias of the image against the template by regression first; the Huber
            # weights' scale from the median absolute residual; the perturbation (v, w) moves X by
            # v + w x (X - t) (a rotation about the object's origin t decouples the two better than
            # one about the camera's)
            n_in, c_k, n_conf = photo_image_pass(
                img, gx, gy, vmask, float(x0), float(y0), K, Rk, tk, X, t_obj, tvals, ab[k], k, it == 0,
                last, t_std, opt.confirm_contrast, JtJ, Jtr,
            )  # fmt: skip
            if n_in < 10:
                return PhotometricResult(T, -1.0, tuple(0.0 for _ in crops))
            if last:
                corrs.append(c_k)
                confirmed.append(n_conf / len(P))
        if last:
            corr = min(corrs) if np.all(np.isfinite(corrs)) else -1.0
            break
        try:
            d = -np.linalg.solve(JtJ + 1e-9 * np.eye(10), Jtr)
        except np.linalg.LinAlgError:
            break
        dR = _rodrigues(d[3:6])
        T = make_T(dR @ T[:3, :3], T[:3, 3] + d[0:3])
        for k in range(len(crops)):
            ab[k] += d[6 + 2 * k : 8 + 2 * k]
        if np.linalg.norm(d[0:3]) < 2e-6 and np.linalg.norm(d[3:6]) < 2e-5:
            # converged: one more pass computes the correlations
            opt = replace(opt, photo_iters=it + 1)
    return PhotometricResult(T, float(corr), tuple(confirmed) or tuple(0.0 for _ in crops))
