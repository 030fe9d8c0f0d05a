"""Vision: colour segmentation, ORB + FLANN-LSH features, object pose detection from a stereo pair.

``segment`` finds candidate regions by HSV colour; ``features`` wraps ORB, FLANN-LSH matching and
RANSAC homographies (every OpenCV edge case handled there); ``template`` rectifies a photo of an
object face into a texture template; ``detect`` turns a stereo pair into the 6D poses of every
instance of the workcell's objects in the robot base frame, through its stages ``detect_template``
(template features), ``detect_textured`` (textured faces), ``refine`` (ECC and photometric
refinement), ``detect_silhouette`` (untextured objects) and ``checks`` (acceptance, duplicates);
``detection`` holds the results and ``detections.json``; ``overlay`` draws detections on an image
(returns the image, shows nothing).

Every public name of these modules is re-exported here.
"""

from pickplace.vision.checks import (
    CheckOptions,
    face_size_error,
    suppress_duplicates,
)
from pickplace.vision.detect import (
    DetectOptions,
    Detector,
    detect_objects,
)
from pickplace.vision.detect_silhouette import (
    SilhouetteContext,
    SilhouetteOptions,
    fit_silhouette,
    frame_from_normal,
    outline_points,
    pair_regions,
    table_frame,
)
from pickplace.vision.detect_template import (
    TemplateModel,
    blob_box,
    gray_image,
    roi_features,
)
from pickplace.vision.detect_textured import (
    FaceHit,
    TexturedContext,
    TexturedOptions,
    find_faces,
    find_textured,
)
from pickplace.vision.detection import (
    Detection,
    detections_report,
    not_found,
    number_instances,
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
from pickplace.vision.segment import (
    Blob,
    SegmentOptions,
    clean_mask,
    find_blobs,
    hsv_mask,
    hsv_masks,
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
    "hsv_masks",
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
    "Detector",
    "detect_objects",
    # detect_template
    "TemplateModel",
    "gray_image",
    "blob_box",
    "roi_features",
    # detect_textured
    "TexturedOptions",
    "TexturedContext",
    "FaceHit",
    "find_faces",
    "find_textured",
    # refine
    "RefineOptions",
    "PhotometricResult",
    "IdealMap",
    "IdealView",
    "distort",
    "ecc_refine",
    "photometric_refine",
    "refine_pose_stereo",
    # detect_silhouette
    "SilhouetteOptions",
    "SilhouetteContext",
    "table_frame",
    "frame_from_normal",
    "outline_points",
    "pair_regions",
    "fit_silhouette",
    # checks
    "CheckOptions",
    "face_size_error",
    "suppress_duplicates",
    # detection
    "Detection",
    "not_found",
    "number_instances",
    "detections_report",
    "write_detections",
    "read_detections",
    # overlay
    "draw_overlay",
]
