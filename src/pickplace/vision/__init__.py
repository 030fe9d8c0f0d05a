"""Vision: colour segmentation, ORB + FLANN-LSH features, object pose detection from a stereo pair.

``segment`` finds candidate regions by HSV colour; ``features`` wraps ORB, FLANN-LSH matching and
RANSAC homographies (every OpenCV edge case handled there); ``template`` rectifies a photo of an
object face into a texture template; ``detect`` turns a stereo pair into the 6D poses of the
workcell's objects in the robot base frame (``detections.json``); ``overlay`` draws detections on
an image (returns the image, shows nothing).

Every public name of these modules is re-exported here.
"""

from pickplace.vision.detect import (
    Detection,
    DetectOptions,
    Detector,
    TemplateModel,
    detect_objects,
    detections_report,
    read_detections,
    write_detections,
)
from pickplace.vision.features import (
    FLANN_INDEX_LSH,
    DescriptorIndex,
    Features,
    HomographyResult,
    find_homography,
    is_convex_quad,
    make_matcher,
    match,
    orb_features,
    perspective_transform,
)
from pickplace.vision.overlay import (
    draw_overlay,
)
from pickplace.vision.segment import (
    Blob,
    SegmentOptions,
    clean_mask,
    find_blobs,
    hsv_mask,
    segment,
)
from pickplace.vision.template import (
    TemplateResult,
    parse_corners,
    rectify_template,
    template_yaml_snippet,
)

__all__ = [
    # segment
    "SegmentOptions",
    "Blob",
    "hsv_mask",
    "clean_mask",
    "find_blobs",
    "segment",
    # features
    "FLANN_INDEX_LSH",
    "Features",
    "HomographyResult",
    "orb_features",
    "make_matcher",
    "match",
    "DescriptorIndex",
    "find_homography",
    "perspective_transform",
    "is_convex_quad",
    # template
    "TemplateResult",
    "rectify_template",
    "parse_corners",
    "template_yaml_snippet",
    # detect
    "DetectOptions",
    "Detection",
    "TemplateModel",
    "Detector",
    "detect_objects",
    "write_detections",
    "read_detections",
    "detections_report",
    # overlay
    "draw_overlay",
]
