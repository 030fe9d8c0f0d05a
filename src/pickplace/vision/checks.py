"""The checks a detection must pass before it is reported, and the suppression of duplicates.

A candidate is reported only when its geometry is plausible (a face of about the right size, a rigid
triangulated face, a small reprojection or silhouette error) *and* its score, the fraction of the model
that the images confirm, reaches ``CheckOptions.min_score``. Two candidates of one object closer than
half its smallest dimension are one instance: the better scored is kept.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from pickplace.vision.detection import Detection

__all__ = ["CheckOptions", "face_size_error", "suppress_duplicates"]


@dataclass(frozen=True)
class CheckOptions:
    """Acceptance thresholds.

    Attributes
    ----------
    min_score : float
        Least score (fraction of the model confirmed by the images, mean of both) of a reported
        detection. A fully visible object scores 0.9-1; one 60 % visible about 0.5-0.6.
    max_reproj_px : float
        RMS distance (each image) between the face points the homographies give and those of the refined
        pose, above which a detection is rejected (a partly hidden face's homography extrapolates:
        1.6 px measured on a 70 %-visible one).
    max_size_error : float
        Relative error allowed between the edge lengths of the face triangulated from the two
        homographies and its physical size. Only a gross check (a left/right mismatch, another object):
        the homographies of a small or partly hidden face extrapolate to its corners, and the size
        error measured on correct faces reaches 30 % (a box 60 % visible); the refined pose then
        imposes the true size and the score decides.
    max_register_rms_m : float
        RMS residual allowed of the rigid registration of the triangulated face points.
    max_silhouette_rms_px : float
        RMS silhouette residual (contour points on the model's outline) above which an untextured
        detection is rejected.
    max_area_ratio : float
        Untextured: the region may exceed the model's silhouette by at most ``max_area_ratio - 1`` of
        the silhouette's area (more: objects of one colour merged, or a wrong size).
    max_height_error : float
        Untextured objects rest on the table: a fit whose centre is farther than this fraction of the
        object's height from its resting height is rejected.
    duplicate_fraction : float
        Candidates of one object closer than this fraction of its smallest dimension are duplicates.
    """

    min_score: float = 0.3
    max_reproj_px: float = 3.0
    max_size_error: float = 0.5
    max_register_rms_m: float = 0.012
    max_silhouette_rms_px: float = 2.0
    max_area_ratio: float = 1.35
    max_height_error: float = 0.1
    duplicate_fraction: float = 0.5


def face_size_error(corners_cam: NDArray, size_m: tuple[float, float]) -> tuple[float, NDArray, NDArray]:
    """Relative error of a triangulated rectangular face's edges against its physical size.

    Parameters
    ----------
    corners_cam : ndarray, shape (4, 3)
        The face's corners in order (top-left, top-right, bottom-right, bottom-left).
    size_m : tuple of float
        Physical (width, height) of the face (m).

    Returns
    -------
    error : float
        The largest ``|edge / expected - 1|``.
    edges, expected : ndarray, shape (4,)
        The measured and the expected edge lengths (m).
    """
    c = np.asarray(corners_cam, dtype=float)
    edges = np.linalg.norm(np.concatenate([c[1:], c[:1]]) - c, axis=1)
    expect = np.array([size_m[0], size_m[1], size_m[0], size_m[1]])
    return float(np.max(np.abs(edges / expect - 1.0))), edges, expect


def suppress_duplicates(candidates: list[Detection], min_dist_m: float) -> list[Detection]:
    """Found candidates of one object with no two closer than ``min_dist_m`` (the better scored kept).

    Parameters
    ----------
    candidates : list of Detection
        Found detections of one object.
    min_dist_m : float

    Returns
    -------
    list of Detection
        In decreasing score.
    """
    kept: list[Detection] = []
    for d in sorted(candidates, key=lambda d: -d.score):
        p = d.T_base_obj[:3, 3]
        if all(np.linalg.norm(p - k.T_base_obj[:3, 3]) >= min_dist_m for k in kept):
            kept.append(d)
    return kept
