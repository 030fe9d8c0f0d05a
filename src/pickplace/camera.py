"""Camera and stereo rig models, projection, and the ``stereo.yaml`` / ``camera.yaml`` files (FileStorage).

A :class:`Camera` is OpenCV's pinhole model with the 5-coefficient distortion ``[k1, k2, p1, p2, k3]``.
A :class:`StereoRig` holds two cameras and the pose of the right camera relative to the left,
``x_right = R @ x_left + T`` (OpenCV's ``stereoCalibrate`` convention); the rig's reference frame
``cam`` is the left camera's unrectified optical frame (x right, y down, z forward). A
:class:`CameraCalibration` is one camera as ``pickplace calibrate camera`` writes it, with any of its
distortion models (plumb_bob, rational, fisheye).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError
from pickplace.geometry import as_rotation, make_T
from pickplace.io import atomic_write_bytes, excerpt

__all__ = [
    "Camera",
    "StereoRig",
    "Rectification",
    "CameraCalibration",
    "read_stereo_yaml",
    "write_stereo_yaml",
    "read_camera_yaml",
    "write_camera_yaml",
]

#: Distortion model -> number of coefficients (``camera.yaml``'s ``distortion_model``).
_MODEL_COEFFS = {"plumb_bob": 5, "rational": 8, "fisheye": 4}


@dataclass(frozen=True)
class Camera:
    """Pinhole camera with OpenCV distortion.

    Attributes
    ----------
    K : ndarray, shape (3, 3)
    D : ndarray, shape (5,)
        ``[k1, k2, p1, p2, k3]``.
    image_size : tuple of int
        ``(width, height)`` in pixels.
    """

    K: NDArray[np.float64]
    D: NDArray[np.float64]
    image_size: tuple[int, int]

    @staticmethod
    def from_intrinsics(
        fx: float,
        fy: float,
        cx: float,
        cy: float,
        dist: ArrayLike = (0, 0, 0, 0, 0),
        image_size: tuple[int, int] = (1280, 720),
    ) -> Camera:
        """A camera from its focal lengths, principal point and distortion.

        Parameters
        ----------
        fx, fy, cx, cy : float
            Pinhole intrinsics in pixels.
        dist : array-like, shape (<= 5,)
            ``[k1, k2, p1, p2, k3]``; missing coefficients are zero.
        image_size : tuple of int
            ``(width, height)`` in pixels.
        """
        K = np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
        D = np.zeros(5)
        d = np.asarray(dist, dtype=float).reshape(-1)
        D[: min(5, d.size)] = d[:5]
        return Camera(K, D, (int(image_size[0]), int(image_size[1])))

    def scaled(self, factor: float) -> Camera:
        """The same camera for images resized by ``factor`` (pixel-centre convention of OpenCV)."""
        K = self.K.copy()
        K[0, 0] *= factor
        K[1, 1] *= factor
        K[0, 2] = (K[0, 2] + 0.5) * factor - 0.5
        K[1, 2] = (K[1, 2] + 0.5) * factor - 0.5
        w, h = self.image_size
        return Camera(K, self.D.copy(), (round(w * factor), round(h * factor)))

    def project(self, p_cam: ArrayLike) -> NDArray[np.float64]:
        """Project points in this camera's optical frame (N, 3) to distorted pixels (N, 2)."""
        p = np.asarray(p_cam, dtype=float).reshape(-1, 3)
        uv, _ = cv2.projectPoints(p, np.zeros(3), np.zeros(3), self.K, self.D)
        return uv.reshape(-1, 2)

    def to_dict(self) -> dict[str, Any]:
        """The camera as plain data: ``K`` (3, 3) and ``D`` (5,) as lists, ``image_size`` (width, height)."""
        return {"K": self.K.tolist(), "D": self.D.tolist(), "image_size": list(self.image_size)}


@dataclass(frozen=True)
class Rectification:
    """Output of ``cv2.stereoRectify`` for a rig."""

    R1: NDArray[np.float64]
    R2: NDArray[np.float64]
    P1: NDArray[np.float64]
    P2: NDArray[np.float64]
    Q: NDArray[np.float64]


@dataclass(frozen=True)
class StereoRig:
    """Two cameras and the right camera's pose relative to the left (``x_r = R x_l + T``)."""

    left: Camera
    right: Camera
    R: NDArray[np.float64]
    T: NDArray[np.float64]
    extra: dict[str, Any] = field(default_factory=dict, compare=False)
    _derived: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def derived(self, name: str, make: Callable[[StereoRig], Any]) -> Any:
        """``make(self)``, kept under ``name`` while the cameras' matrices, ``R`` and ``T`` hold the
        values it was made from (the detection asks for the fundamental matrix and the projection
        matrices several times per pair). The value is shared: not to be written.
        """
        key = (
            self.left.K.tobytes(),
            np.asarray(self.left.D).tobytes(),
            self.right.K.tobytes(),
            np.asarray(self.right.D).tobytes(),
            np.asarray(self.R).tobytes(),
            np.asarray(self.T).tobytes(),
        )
        hit = self._derived.get(name)
        if hit is None or hit[0] != key:
            hit = self._derived[name] = (key, make(self))
        return hit[1]

    @property
    def T_right_left(self) -> NDArray[np.float64]:
        """Pose of the left camera frame in the right camera frame (4, 4)."""
        return make_T(self.R, self.T)

    @property
    def baseline(self) -> float:
        """Distance between the two optical centres (m)."""
        return float(np.linalg.norm(self.T))

    @property
    def image_size(self) -> tuple[int, int]:
        """``(width, height)`` of both cameras' images in pixels (the left camera's)."""
        return self.left.image_size

    def rectification(self, alpha: float = 0.0) -> Rectification:
        """Rectifying rotations and projections (``cv2.stereoRectify``, zero-disparity)."""
        R1, R2, P1, P2, Q, _, _ = cv2.stereoRectify(
            self.left.K,
            self.left.D,
            self.right.K,
            self.right.D,
            self.left.image_size,
            self.R,
            self.T.reshape(3, 1),
            flags=cv2.CALIB_ZERO_DISPARITY,
            alpha=alpha,
        )
        return Rectification(R1, R2, P1, P2, Q)

    def essential(self) -> NDArray[np.float64]:
        """Essential matrix (3, 3), ``E = [T]x R``: ``x_right^T E x_left = 0`` for normalised image points."""
        t = self.T.reshape(3)
        tx = np.array([[0, -t[2], t[1]], [t[2], 0, -t[0]], [-t[1], t[0], 0]])
        return tx @ self.R

    def fundamental(self) -> NDArray[np.float64]:
        """Fundamental matrix (3, 3), scaled so that ``F[2, 2] = 1`` when it is not zero.

        ``u_right^T F u_left = 0`` for homogeneous, undistorted pixel coordinates.
        """
        return self.derived("F", StereoRig._fundamental).copy()

    def _fundamental(self) -> NDArray[np.float64]:
        F = np.linalg.inv(self.right.K).T @ self.essential() @ np.linalg.inv(self.left.K)
        return F / F[2, 2] if abs(F[2, 2]) > 1e-15 else F

    def project(self, p_cam: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Project points in the left camera frame (N, 3) to left and right pixels (N, 2) each."""
        p = np.asarray(p_cam, dtype=float).reshape(-1, 3)
        return self.left.project(p), self.right.project(p @ self.R.T + self.T.reshape(3))


def write_stereo_yaml(path: str | Path, rig: StereoRig, extra: dict[str, Any] | None = None) -> Path:
    """Write a rig as OpenCV FileStorage YAML (readable by ``cv2.FileStorage`` in any language).

    Nodes: ``image_size, K1, D1, K2, D2, R, T, E, F, R1, R2, P1, P2, Q``, then every entry of
    ``extra`` (numbers, strings, arrays, or lists/dicts of those). Written atomically.
    """
    path = Path(path)
    rect = rig.rectification()
    # FileStorage writes into memory: a file written by OpenCV itself would fail silently on a full disk
    fs = cv2.FileStorage(".yaml", cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY)
    fs.write("image_size", np.array(rig.image_size, dtype=np.int32).reshape(1, 2))
    for name, val in (
        ("K1", rig.left.K),
        ("D1", rig.left.D.reshape(1, -1)),
        ("K2", rig.right.K),
        ("D2", rig.right.D.reshape(1, -1)),
        ("R", rig.R),
        ("T", rig.T.reshape(3, 1)),
        ("E", rig.essential()),
        ("F", rig.fundamental()),
        ("R1", rect.R1),
        ("R2", rect.R2),
        ("P1", rect.P1),
        ("P2", rect.P2),
        ("Q", rect.Q),
    ):
        fs.write(name, np.asarray(val, dtype=np.float64))
    for k, v in (extra or {}).items():
        _fs_write(fs, k, v)
    return atomic_write_bytes(path, fs.releaseAndGetString().encode("utf-8"))


@dataclass(frozen=True)
class CameraCalibration:
    """One camera as ``camera.yaml`` holds it: any of the distortion models.

    Attributes
    ----------
    K : ndarray, shape (3, 3)
    D : ndarray, shape (n,)
        5 (``plumb_bob``), 8 (``rational``) or 4 (``fisheye``) coefficients.
    image_size : tuple of int
        ``(width, height)``.
    model : str
    extra : dict
        The file's other nodes.
    """

    K: NDArray[np.float64]
    D: NDArray[np.float64]
    image_size: tuple[int, int]
    model: str = "plumb_bob"
    extra: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    def camera(self) -> Camera:
        """The pinhole :class:`Camera` (plumb_bob only: the model the rest of the toolkit projects with)."""
        if self.model != "plumb_bob":
            raise InputError(
                f"this step needs a plumb_bob (5-coefficient) camera; the file holds a {self.model} model"
            )
        return Camera(self.K, _d5(self.D), self.image_size)


def write_camera_yaml(
    path: str | Path,
    K: ArrayLike,
    D: ArrayLike,
    image_size: tuple[int, int],
    model: str = "plumb_bob",
    extra: dict[str, Any] | None = None,
) -> Path:
    """Write one camera as OpenCV FileStorage YAML: ``image_size, K, D, distortion_model``, then ``extra``.

    Written atomically (FileStorage writes into memory first).
    """
    if model not in _MODEL_COEFFS:
        raise ValueError(f"model must be one of {', '.join(_MODEL_COEFFS)}")
    fs = cv2.FileStorage(".yaml", cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY)
    fs.write("image_size", np.array(image_size, dtype=np.int32).reshape(1, 2))
    fs.write("K", np.asarray(K, dtype=np.float64).reshape(3, 3))
    fs.write("D", np.asarray(D, dtype=np.float64).reshape(1, -1))
    fs.write("distortion_model", model)
    for k, v in (extra or {}).items():
        _fs_write(fs, k, v)
    return atomic_write_bytes(Path(path), fs.releaseAndGetString().encode("utf-8"))


def _open_fs(path: Path, what: str) -> cv2.FileStorage:
    try:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except Exception as e:  # cv2.error, or SystemError for a truncated file
        err = getattr(e, "err", None) or type(e).__name__
        raise InputError(
            f"{path}: not a readable OpenCV FileStorage file ({err}); is it truncated?"
        ) from None
    if not fs.isOpened():
        raise InputError(f"{path}: cannot open as OpenCV FileStorage YAML ({what})")
    return fs


def read_camera_yaml(path: str | Path) -> CameraCalibration:
    """Read ``camera.yaml`` written by :func:`write_camera_yaml` (``pickplace calibrate camera``)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: camera file not found (run 'pickplace calibrate camera' first)")
    fs = _open_fs(path, "a camera file")
    try:
        vals = {}
        for n in ("image_size", "K", "D"):
            node = fs.getNode(n)
            if node.empty() or node.mat() is None:
                raise InputError(f"{path}: missing matrix node '{n}' (a camera file needs image_size, K, D)")
            vals[n] = node.mat()
        node = fs.getNode("distortion_model")
        model = node.string() if not node.empty() and node.isString() else "plumb_bob"
        root = fs.root()
        extra = {k: _fs_read(root.getNode(k)) for k in root.keys() if k not in (*vals, "distortion_model")}
    finally:
        fs.release()
    if model not in _MODEL_COEFFS:
        raise InputError(f"{path}: distortion_model '{model}' is not one of {', '.join(_MODEL_COEFFS)}")
    d = np.asarray(vals["D"], dtype=float).reshape(-1)
    if not np.isfinite(d).all():
        raise InputError(f"{path}: node D (distortion) is not finite (NaN or inf)")
    n = _MODEL_COEFFS[model]
    if d.size > n and np.any(d[n:]):
        raise InputError(f"{path}: node D has {d.size} coefficients, a {model} model has {n}")
    D = np.zeros(n)
    D[: min(n, d.size)] = d[:n]
    K = _camera_matrix(vals["K"], path, "K")
    return CameraCalibration(K, D, _image_size(vals["image_size"], path), model, extra)


def _fs_write(fs: cv2.FileStorage, key: str, v: Any) -> None:
    if isinstance(v, np.ndarray):
        fs.write(key, v.astype(np.float64) if v.dtype.kind == "f" else v)
    elif isinstance(v, bool):
        fs.write(key, int(v))
    elif isinstance(v, int | float | str):
        fs.write(key, v)
    elif isinstance(v, dict):
        fs.startWriteStruct(key, cv2.FILE_NODE_MAP)
        for k2, v2 in v.items():
            _fs_write(fs, str(k2), v2)
        fs.endWriteStruct()
    elif isinstance(v, list | tuple):
        if v and all(isinstance(x, int | float) and not isinstance(x, bool) for x in v):
            fs.write(key, np.asarray(v, dtype=np.float64).reshape(1, -1))
        else:
            fs.startWriteStruct(key, cv2.FILE_NODE_SEQ)
            for x in v:
                _fs_write(fs, "", x)
            fs.endWriteStruct()
    elif v is None:
        fs.write(key, "null")
    else:
        fs.write(key, str(v))


def _fs_read(node: cv2.FileNode) -> Any:
    if node.isMap():
        return {k: _fs_read(node.getNode(k)) for k in node.keys()}
    if node.isSeq():
        return [_fs_read(node.at(i)) for i in range(node.size())]
    if node.isString():
        return node.string()
    if node.isInt():
        return int(node.real())
    if node.isReal():
        return node.real()
    m = node.mat()
    return m


def read_stereo_yaml(path: str | Path) -> StereoRig:
    """Read ``stereo.yaml`` written by :func:`write_stereo_yaml` (or any FileStorage file with
    ``image_size, K1, D1, K2, D2, R, T``). Other nodes are returned in ``rig.extra``.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: stereo file not found (run 'pickplace calibrate stereo' first)")
    try:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except Exception as e:  # cv2.error, or SystemError for a truncated file
        err = getattr(e, "err", None) or type(e).__name__
        raise InputError(
            f"{path}: not a readable OpenCV FileStorage file ({err}); is it truncated?"
        ) from None
    try:
        if not fs.isOpened():
            raise InputError(f"{path}: cannot open as OpenCV FileStorage YAML")
        need = ["image_size", "K1", "D1", "K2", "D2", "R", "T"]
        vals = {}
        for n in need:
            node = fs.getNode(n)
            if node.empty():
                raise InputError(f"{path}: missing node '{n}' (a stereo file needs {', '.join(need)})")
            vals[n] = node.mat()
            if vals[n] is None:
                raise InputError(f"{path}: node '{n}' is not a matrix")
        extra = {}
        root = fs.root()
        for k in root.keys():
            if k not in need:
                extra[k] = _fs_read(root.getNode(k))
    finally:
        fs.release()
    size = _image_size(vals["image_size"], path)
    left = Camera(_camera_matrix(vals["K1"], path, "K1"), _distortion(vals["D1"], path, "D1"), size)
    right = Camera(_camera_matrix(vals["K2"], path, "K2"), _distortion(vals["D2"], path, "D2"), size)
    try:
        R = np.asarray(vals["R"], dtype=float)
        R = as_rotation(R.reshape(3, 3) if R.size == 9 else R, "R")
    except ValueError as e:
        raise InputError(f"{path}: node {e}; the rotation between the cameras is damaged") from None
    T = np.asarray(vals["T"], dtype=float).reshape(-1)
    if T.size != 3 or not np.isfinite(T).all() or np.linalg.norm(T) < 1e-6:
        raise InputError(
            f"{path}: node T must be 3 finite numbers, not all zero (the baseline); got {excerpt(T.tolist())}"
        )
    return StereoRig(left, right, R, T, extra)


def _image_size(v: Any, path: Path) -> tuple[int, int]:
    a = np.asarray(v, dtype=float).reshape(-1)
    if a.size != 2 or not np.isfinite(a).all() or (a < 1).any() or (a != np.round(a)).any():
        raise InputError(
            f"{path}: node image_size must be [width, height] in whole pixels >= 1, got {excerpt(a.tolist())}"
        )
    return int(a[0]), int(a[1])


def _camera_matrix(v: Any, path: Path, name: str) -> NDArray[np.float64]:
    K = np.asarray(v, dtype=float)
    if K.size != 9:
        raise InputError(f"{path}: node {name} must be a 3x3 camera matrix, got {K.size} numbers")
    K = K.reshape(3, 3)
    if not np.isfinite(K).all():
        raise InputError(f"{path}: node {name} is not finite (NaN or inf)")
    if K[0, 0] <= 0 or K[1, 1] <= 0:
        raise InputError(
            f"{path}: node {name}: focal lengths must be positive, got fx={K[0, 0]:g}, fy={K[1, 1]:g}"
        )
    if np.abs(K[2] - [0, 0, 1]).max() > 1e-9 or abs(K[1, 0]) > 1e-9:
        raise InputError(f"{path}: node {name} is not a camera matrix (last row must be 0 0 1)")
    return K


def _distortion(v: Any, path: Path, name: str) -> NDArray[np.float64]:
    d = np.asarray(v, dtype=float).reshape(-1)
    if not np.isfinite(d).all():
        raise InputError(f"{path}: node {name} (distortion) is not finite (NaN or inf)")
    return _d5(d)


def _d5(d: NDArray) -> NDArray[np.float64]:
    d = np.asarray(d, dtype=float).reshape(-1)
    out = np.zeros(max(5, d.size))
    out[: d.size] = d
    return out[:5] if d.size <= 5 else out
