"""Vision: colour segmentation, ORB + FLANN-LSH features, object pose detection from a stereo pair.

``segment`` finds candidate regions by HSV colour; ``features`` wraps ORB, FLANN-LSH matching and
RANSAC homographies (every OpenCV edge case handled there); ``detect`` turns a stereo pair into the
6D poses of the workcell's objects in the robot base frame (``detections.json``).
"""

from pickplace.vision.detect import (
    Detection,
    DetectOptions,
    Detector,
    detect_objects,
    read_detections,
    write_detections,
)
from pickplace.vision.features import DescriptorIndex, find_homography, match, orb_features
from pickplace.vision.segment import SegmentOptions, segment

__all__ = [
    "DetectOptions",
    "Detection",
    "Detector",
    "detect_objects",
    "read_detections",
    "write_detections",
    "orb_features",
    "match",
    "DescriptorIndex",
    "find_homography",
    "segment",
    "SegmentOptions",
]
