"""Drawing of detections on an image (masks, matched face quads, object axes); returns images, never
shows them.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.camera import Camera
from pickplace.geometry import transform_points

__all__ = ["draw_overlay"]


def draw_overlay(
    image: NDArray,
    detections: list,
    camera: Camera | None = None,
    *,
    segment_scale: float = 0.5,
    axis_m: float = 0.04,
    alpha: float = 0.35,
) -> NDArray[np.uint8]:
    """Draw detections on the left image.

    Parameters
    ----------
    image : ndarray, shape (H, W, 3) or (H, W), uint8
        The left image (not modified).
    detections : list of Detection
        From :func:`pickplace.vision.detect.detect_objects`.
    camera : Camera, optional
        The left camera; needed to draw the object axes (x red, y green, z blue) of found objects.
    segment_scale : float
        The scale the blobs were segmented at (``DetectOptions.segment_scale``).
    axis_m : float
        Length of the drawn axes (m).
    alpha : float
        Opacity of the region masks.

    Returns
    -------
    ndarray, shape (H, W, 3), uint8
    """
    img = image.copy() if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    h, w = img.shape[:2]
    tint = np.zeros_like(img)
    for d in detections:
        blob = d.blobs[0] if d.blobs else None
        if blob is not None:
            m = cv2.resize(blob.mask, (w, h), interpolation=cv2.INTER_NEAREST) > 0
            tint[m] = (0, 255, 0) if d.found else (0, 0, 255)
    img = cv2.addWeighted(img, 1.0, tint, alpha, 0.0)
    for d in detections:
        col = (0, 255, 0) if d.found else (0, 0, 255)
        label_at = None
        if d.quads is not None:
            q = np.round(d.quads[0] * 16).astype(np.int32).reshape(-1, 1, 2)
            cv2.polylines(img, [q], True, (255, 255, 0), 1, cv2.LINE_AA, shift=4)
            label_at = d.quads[0].min(axis=0)
        if d.found and camera is not None and d.T_cam_obj is not None:
            pts = transform_points(
                d.T_cam_obj, np.array([[0, 0, 0], [axis_m, 0, 0], [0, axis_m, 0], [0, 0, axis_m]], float)
            )
            if np.all(pts[:, 2] > 0):
                uv = camera.project(pts)
                o = tuple(np.round(uv[0]).astype(int))
                for k, c in ((1, (0, 0, 255)), (2, (0, 255, 0)), (3, (255, 0, 0))):
                    cv2.line(img, o, tuple(np.round(uv[k]).astype(int)), c, 2, cv2.LINE_AA)
                label_at = uv[0] if label_at is None else label_at
        if label_at is None and d.blobs and d.blobs[0] is not None:
            label_at = (d.blobs[0].centroid + 0.5) / segment_scale - 0.5
        if label_at is None:
            continue
        text = d.name
        if d.found and d.position_m is not None:
            p = d.position_m * 1000
            text += f" ({p[0]:.0f}, {p[1]:.0f}, {p[2]:.0f}) mm"
        else:
            text += " not found"
        x, y = int(label_at[0]), max(12, int(label_at[1]) - 6)
        cv2.putText(img, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 3, cv2.LINE_AA)
        cv2.putText(img, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, 0.45, col, 1, cv2.LINE_AA)
    return img
