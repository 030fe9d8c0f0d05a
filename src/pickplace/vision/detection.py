"""Detection results and the ``detections.json`` file (the planner's input) with its report sidecar."""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import R_to_rpy
from pickplace.io import atomic_write_json
from pickplace.vision.segment import Blob

__all__ = [
    "Detection",
    "not_found",
    "number_instances",
    "detections_report",
    "write_detections",
    "read_detections",
]


@dataclass(frozen=True)
class Detection:
    """One object's detection result.

    Attributes
    ----------
    name : str
        The workcell object's name.
    found : bool
    T_base_obj, T_cam_obj : ndarray, shape (4, 4) or None
        Object pose in the base / left camera frame (None when not found).
    position_m : ndarray, shape (3,) or None
        ``T_base_obj[:3, 3]``.
    rpy_deg : ndarray, shape (3,) or None
        Roll, pitch, yaw of ``T_base_obj`` (deg, URDF convention).
    score : float
        In [0, 1]: the fraction of the model that the images confirm (textured: of the top face's
        texture samples, those that show the object's colour and match the template's intensity;
        untextured: of the model's projected silhouette, the part the segmented region covers), the
        mean of both images; 0 when not found.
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
    blobs : tuple of Blob or None
        The left/right regions the detection came from (for overlays).
    instance : int
        Which instance of the object: 0, 1, ... in the order of the position in the base frame
        (x, then y, rounded to 1 mm); ``name#instance`` names it in ``plan --object``.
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
    instance: int = 0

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
        d: dict[str, Any] = {"name": self.name, "instance": int(self.instance)}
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


def not_found(
    name: str, reason: str, method: str = "", inliers: tuple[int, int] = (0, 0), blobs: tuple | None = None
) -> Detection:
    """A ``found=False`` detection of ``name`` with the reason."""
    return Detection(name, False, inliers=inliers, reason=reason, method=method, blobs=blobs)


def number_instances(detections: list[Detection]) -> list[Detection]:
    """Found detections of one object numbered 0, 1, ... by their base-frame position (x, then y,
    rounded to 1 mm: the same scene gives the same numbers whatever the scores).
    """
    key = [
        (round(float(d.T_base_obj[0, 3]) * 1000), round(float(d.T_base_obj[1, 3]) * 1000), -d.score)
        for d in detections
    ]
    order = sorted(range(len(detections)), key=lambda i: key[i])
    return [replace(detections[i], instance=k) for k, i in enumerate(order)]


def detections_report(detections: list[Detection], extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """Every object (found or not) with its reason, as written to the sidecar report."""
    rep: dict[str, Any] = {
        "objects": [d.to_dict() for d in detections],
        "found": [f"{d.name}#{d.instance}" for d in detections if d.found],
        "not_found": {d.name: d.reason for d in detections if not d.found},
    }
    if extra:
        rep.update(extra)
    return rep


def write_detections(
    path: str | Path, detections: list[Detection], report_extra: dict[str, Any] | None = None
) -> tuple[Path, Path]:
    """Write ``detections.json`` (found objects only) and ``<stem>.report.json`` (all, with reasons).

    ``detections.json`` is a JSON list of ``{name, instance, T_base_obj, position_m, rpy_deg, score,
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
        inst = d.get("instance", 0)
        if not isinstance(inst, int) or isinstance(inst, bool) or inst < 0:
            raise InputError(f"{path}: entry {i} ('{d['name']}'): instance must be an integer >= 0")
        rec = dict(d)
        rec["instance"] = inst
        rec["T_base_obj"] = T
        if rec.get("T_cam_obj") is not None:
            rec["T_cam_obj"] = np.asarray(rec["T_cam_obj"], dtype=float)
        out.append(rec)
    return out
