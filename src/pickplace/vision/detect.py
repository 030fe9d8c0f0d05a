"""Object detection and 6D pose from a stereo pair, in the robot base frame: the entry point.

Per object of the workcell (``ObjectSpec``), every instance in view:

1. **Segmentation** (:mod:`pickplace.vision.segment`) of both images with the object's HSV range, on a
   downscaled copy for speed; each region (blob) gives a region of interest.
2. **Textured object** (a texture image on the box's top face, :mod:`pickplace.vision.detect_textured`
   with the templates of :mod:`pickplace.vision.detect_template`): ORB matches and homographies per
   region, several faces per region, the right face predicted from the left, a stereo pose refined
   photometrically (:mod:`pickplace.vision.refine`).
3. **Untextured object** (:mod:`pickplace.vision.detect_silhouette`): regions paired left/right, the
   object fitted to both silhouettes, occlusion edges tolerated.
4. **Checks** (:mod:`pickplace.vision.checks`): plausible geometry and a score (the fraction of the
   model the images confirm) of at least ``CheckOptions.min_score``; candidates closer than half the
   object's smallest dimension are one instance.

Found instances of an object are numbered 0, 1, ... by their position in the base frame
(:func:`pickplace.vision.detection.number_instances`); an object with none found is reported once,
``found=False``, with the reason. ``T_base_obj = T_base_cam @ T_cam_obj``. Options are grouped by
stage (:class:`DetectOptions`), from code or from a YAML mapping of the same shape
(:meth:`DetectOptions.from_dict`).

Files: :func:`write_detections` writes ``detections.json`` (the found instances, the format the planner
reads) and a sidecar ``detections.report.json`` (every object with its reason, the rejected candidates,
the options and provenance).
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.camera import StereoRig
from pickplace.errors import InputError
from pickplace.geometry import invert
from pickplace.vision.checks import CheckOptions, suppress_duplicates
from pickplace.vision.detect_silhouette import (
    SilhouetteContext,
    SilhouetteOptions,
    fit_silhouette,
    pair_regions,
    table_frame,
)
from pickplace.vision.detect_template import TemplateModel
from pickplace.vision.detect_textured import TexturedContext, TexturedOptions, find_textured
from pickplace.vision.detection import (
    Detection,
    detections_report,
    not_found,
    number_instances,
    read_detections,
    write_detections,
)
from pickplace.vision.refine import IdealMap, IdealView, RefineOptions
from pickplace.vision.segment import SegmentOptions, hsv_masks, segment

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


@dataclass(frozen=True)
class DetectOptions:
    """Detection parameters, grouped by stage (defaults measured on simulated 1280x720 scenes at
    0.8-1.2 m).

    Attributes
    ----------
    segment_scale : float
        Segmentation runs on the images resized by this factor (regions only; fine work is full size).
    segment : SegmentOptions
        Morphology and region filters, in pixels of the *downscaled* image.
    max_instances : int
        Regions tried per object and image, largest first (each may hold several touching instances
        of a textured object: ``TexturedOptions.max_faces_per_region``).
    roi_margin_px : int
        Margin around a region's bounding box (full-size pixels).
    textured : TexturedOptions
        Template features, matching and homographies.
    refine : RefineOptions
        ECC and the photometric stereo alignment.
    silhouette : SilhouetteOptions
        The silhouette fit of untextured objects.
    checks : CheckOptions
        Acceptance thresholds, the score threshold among them.
    """

    segment_scale: float = 0.5
    segment: SegmentOptions = field(
        default_factory=lambda: SegmentOptions(
            open_px=3, close_px=7, min_area_px=60.0, min_solidity=0.5, max_aspect=5.0, max_blobs=8
        )
    )
    max_instances: int = 6
    roi_margin_px: int = 12
    textured: TexturedOptions = field(default_factory=TexturedOptions)
    refine: RefineOptions = field(default_factory=RefineOptions)
    silhouette: SilhouetteOptions = field(default_factory=SilhouetteOptions)
    checks: CheckOptions = field(default_factory=CheckOptions)

    def to_dict(self) -> dict[str, Any]:
        """Plain values by stage (infinite limits as None, so that the JSON stays standard)."""

        def clean(v: Any) -> Any:
            if isinstance(v, dict):
                return {k: clean(x) for k, x in v.items()}
            if isinstance(v, tuple | list):
                return [clean(x) for x in v]
            if isinstance(v, float) and not np.isfinite(v):
                return None
            return v

        return clean(asdict(self))

    @classmethod
    def from_dict(cls, data: dict[str, Any] | None, what: str = "detect options") -> DetectOptions:
        """Options from a mapping of the :meth:`to_dict` shape (a YAML file's); missing keys keep their
        defaults.

        Raises
        ------
        InputError
            An unknown key or a value of the wrong kind, named with its path (``checks.min_score``).
        """
        return _from_dict(cls, data or {}, what, "")


def _from_dict(cls: type, data: Any, what: str, prefix: str) -> Any:
    if not isinstance(data, dict):
        raise InputError(f"{what}: `{prefix.rstrip('.') or 'options'}` must be a mapping")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    default = cls()
    kw: dict[str, Any] = {}
    for k, v in data.items():
        if k not in fields:
            raise InputError(f"{what}: unknown key `{prefix}{k}` (known: {', '.join(sorted(fields))})")
        cur = getattr(default, k)
        if dataclasses.is_dataclass(cur):
            kw[k] = _from_dict(type(cur), v, what, f"{prefix}{k}.")
            continue
        try:
            if isinstance(cur, bool):
                if not isinstance(v, bool):
                    raise TypeError
                kw[k] = v
            elif isinstance(cur, int):
                if isinstance(v, bool) or int(v) != v:
                    raise TypeError
                kw[k] = int(v)
            elif isinstance(cur, float):
                kw[k] = float("inf") if v is None else float(v)
            elif isinstance(cur, tuple):
                kw[k] = tuple(float(x) for x in v)
            else:
                kw[k] = v
        except (TypeError, ValueError):
            raise InputError(f"{what}: `{prefix}{k}` must be like {cur!r}, got {v!r}") from None
    return dataclasses.replace(default, **kw)


def _downscale(im: NDArray, s: float) -> NDArray:
    """The image resized by ``s`` with ``INTER_AREA`` (as the segmentation expects it).

    At ``s = 0.5`` with even sides each output pixel is the rounded mean of a 2x2 block, which
    ``INTER_LINEAR_EXACT`` computes too, bit for bit (checked on rendered and random images and on
    every 2x2 block of extreme values), in 0.36 instead of 0.49 ms per 1280x720 image.
    """
    if s == 1:
        return im
    h, w = im.shape[:2]
    if s == 0.5 and w % 2 == 0 and h % 2 == 0:
        return cv2.resize(im, (w // 2, h // 2), interpolation=cv2.INTER_LINEAR_EXACT)
    return cv2.resize(im, None, fx=s, fy=s, interpolation=cv2.INTER_AREA)


def _min_dimension(spec: ObjectSpec) -> float:
    if spec.shape == "box":
        return float(min(spec.size))
    return float(min(2.0 * spec.size[0], spec.size[1]))


class Detector:
    """Detects every instance of a workcell's objects in stereo pairs; caches the template features
    and the ideal-image maps (built once).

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

    Attributes
    ----------
    timings : dict of str to float
        Seconds of the last :meth:`detect`: ``prepare_s``, ``<name>_s`` per object, ``total_s``.
    rejected : list of Detection
        The candidates the last :meth:`detect` rejected, with their reasons.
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
            s.name: TemplateModel.build(s, self.options.textured) for s in specs if s.texture is not None
        }
        self.table_normal_base, self.table_z = table_frame(workcell)
        self._textured = (
            TexturedContext(rig, (IdealMap(rig.left), IdealMap(rig.right)), self.T_base_cam, self.table_z)
            if self.templates
            else None
        )
        self._silhouette = SilhouetteContext(
            rig, self.T_base_cam, self.T_cam_base, self.table_normal_base, self.table_z
        )
        self.timings: dict[str, float] = {}
        self.rejected: list[Detection] = []

    def detect(self, left: NDArray, right: NDArray) -> list[Detection]:
        """Detect every instance of the configured objects in a stereo pair (BGR images of the rig's
        size).

        Returns
        -------
        list of Detection
            Per object in the configured order: its found instances (``instance`` 0, 1, ...), or one
            ``found=False`` record with the reason when none was found.
        """
        self._check_images(left, right)
        opt = self.options
        t0 = time.perf_counter()
        s = opt.segment_scale
        small = [_downscale(im, s) for im in (left, right)]
        hsv = [cv2.cvtColor(im, cv2.COLOR_BGR2HSV) for im in small]
        # every object's colour mask of an image in one pass
        ranges = [(sp.hsv_lower, sp.hsv_upper) for sp in self.specs]
        raw = [hsv_masks(h, ranges, boxes=True) for h in hsv]  # (the masks, their bounding boxes)
        # the textured objects' ideal-image crops, made as they are asked for and shared
        views = (
            (IdealView(self._textured.imaps[0], left), IdealView(self._textured.imaps[1], right))
            if self._textured is not None
            else None
        )
        self.timings = {"prepare_s": time.perf_counter() - t0}
        self.rejected = []
        out: list[Detection] = []
        for j, spec in enumerate(self.specs):
            t1 = time.perf_counter()
            textured = spec.name in self.templates
            method = "texture" if textured else "silhouette"
            blobs = [
                segment(
                    small[i],
                    spec.hsv_lower,
                    spec.hsv_upper,
                    opt.segment,
                    raw=raw[i][0][j],
                    raw_box=raw[i][1][j],
                )[1][: opt.max_instances]
                for i in (0, 1)
            ]
            found: list[Detection] = []
            rejected: list[Detection] = []
            if not blobs[0] or not blobs[1]:
                which = "either" if not blobs[0] and not blobs[1] else "left" if not blobs[0] else "right"
                rejected.append(
                    not_found(spec.name, f"no region of the object's colour in the {which} image", method)
                )
            elif textured:
                found, rejected = find_textured(
                    self._textured,
                    spec,
                    self.templates[spec.name],
                    views,
                    blobs,
                    s,
                    opt.roi_margin_px,
                    opt.textured,
                    opt.refine,
                    opt.checks,
                )
            else:
                pairs = pair_regions(self._silhouette, spec, blobs[0], blobs[1], s, opt.silhouette)
                if not pairs:
                    rejected.append(
                        not_found(spec.name, "no left/right pair of regions (epipolar constraint)", method)
                    )
                for bl, br, shared in pairs:
                    for d in fit_silhouette(
                        self._silhouette,
                        spec,
                        (left, right),
                        (bl, br),
                        s,
                        4 * opt.segment.min_area_px,
                        opt.silhouette,
                        opt.checks,
                        shared,
                    ):
                        (found if d.found else rejected).append(d)
            kept = suppress_duplicates(found, opt.checks.duplicate_fraction * _min_dimension(spec))
            out.extend(number_instances(kept) if kept else rejected[:1])
            self.rejected.extend(rejected)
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
