"""Import a folder of images plus robot poses as a pose session (``pickplace session import``).

The layouts of published hand-eye data sets:

- images: ``DIR/left/*`` and ``DIR/right/*`` (PNG, JPEG, BMP, TIFF), paired in sorted order;
- poses: one file for all (one pose per line, or per 4x4 block) or a folder with one file per image
  (paired with the left images by file stem when every stem matches, else in sorted order).

A poses file is text/CSV (``.txt``, ``.csv``, anything else), YAML (``.yaml``, ``.yml``) or JSON
(``.json``). Text: numbers separated by commas, spaces, tabs or semicolons; brackets are ignored; ``#``
starts a comment; lines before the first numeric line (a header) are skipped, and a leading
non-numeric field on a line (an image name) is ignored. Each line holds one pose in the convention's
width (6, 7 or 16 numbers), or, for a ``*_matrix`` convention, rows of 4 (four lines a pose) or of 12
(a 3x4 ``[R | t]``, ``0 0 0 1`` added). YAML/JSON: a list of poses, a mapping with one list of poses
(``poses: [...]``), or a mapping with the convention's column names (``{x: .., y: .., qx: ..}``); a
pose is a list of numbers or a nested 4x4 (or 3x4) list. A per-image file holds one pose.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.pose_conventions import (
    PoseConvention,
    check_pose_values,
    get_convention,
    parse_pose,
)
from pickplace.errors import InputError

__all__ = ["IMAGE_SUFFIXES", "read_pose_file", "read_poses", "stereo_image_lists", "import_pose_session"]

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")
_SEP = re.compile(r"[,\s;\[\]()]+")


def _is_number(tok: str) -> bool:
    try:
        float(tok)
    except ValueError:
        return False
    return True


def _text_rows(path: Path) -> list[tuple[int, list[float]]]:
    rows: list[tuple[int, list[float]]] = []
    for k, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), start=1):
        toks = [t for t in _SEP.split(line.split("#", 1)[0]) if t]
        if not toks:
            continue
        if not _is_number(toks[0]) and all(_is_number(t) for t in toks[1:]) and len(toks) > 1:
            toks = toks[1:]  # a label (image name) before the numbers
        if not all(_is_number(t) for t in toks):
            if rows:
                raise InputError(f"{path} (line {k}): expected numbers, got '{line.strip()}'")
            continue  # a header line
        rows.append((k, [float(t) for t in toks]))
    return rows


def _group_rows(rows: list[tuple[int, list[float]]], conv: PoseConvention, path: Path) -> list[NDArray]:
    if not rows:
        raise InputError(f"{path}: no poses found (expected {conv.width} numbers per line)")
    widths = {len(r) for _, r in rows}
    if widths == {conv.width}:
        return [np.array(r) for _, r in rows]
    if conv.rotation == "matrix" and widths == {12}:
        return [np.array([*r, 0.0, 0.0, 0.0, 1.0]) for _, r in rows]
    if conv.rotation == "matrix" and widths == {4} and len(rows) % 4 == 0:
        return [np.array([v for _, r in rows[i : i + 4] for v in r]) for i in range(0, len(rows), 4)]
    if conv.rotation == "matrix" and widths == {4} and len(rows) % 3 == 0:
        return [
            np.array([*(v for _, r in rows[i : i + 3] for v in r), 0.0, 0.0, 0.0, 1.0])
            for i in range(0, len(rows), 3)
        ]
    flat = [v for _, r in rows for v in r]
    if len(flat) == conv.width:
        return [np.array(flat)]
    k, r = next((k, r) for k, r in rows if len(r) != conv.width)
    hint = " (4x4 matrices: use a *_matrix convention)" if len(r) in (4, 12, 16) and conv.width != 16 else ""
    raise InputError(
        f"{path} (line {k}): {len(r)} numbers, pose convention {conv.name} has {conv.width} "
        f"({','.join(conv.columns)}){hint}"
    )


def _numbers(obj: Any) -> list[float] | None:
    """A flat list of numbers from a list, a nested 4x4 / 3x4 list; None if it is not one."""
    if isinstance(obj, (int, float)) and not isinstance(obj, bool):
        return [float(obj)]
    if isinstance(obj, list) and obj:
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in obj):
            return [float(v) for v in obj]
        if all(isinstance(v, list) and len(v) == 4 for v in obj) and len(obj) in (3, 4):
            flat = [float(x) for v in obj for x in v if isinstance(x, (int, float))]
            if len(flat) == 4 * len(obj):
                return flat + ([0.0, 0.0, 0.0, 1.0] if len(obj) == 3 else [])
    return None


def _data_poses(obj: Any, conv: PoseConvention, path: Path) -> list[NDArray]:
    if isinstance(obj, dict):
        if all(c in obj for c in conv.columns):
            try:
                return [np.array([float(obj[c]) for c in conv.columns])]
            except (TypeError, ValueError):
                raise InputError(f"{path}: {','.join(conv.columns)} must be numbers") from None
        lists = [v for v in obj.values() if isinstance(v, list | dict)]
        if len(lists) == 1:
            return _data_poses(lists[0], conv, path)
        raise InputError(
            f"{path}: expected a list of poses, a mapping with one list (poses: [...]) or the "
            f"columns {','.join(conv.columns)}"
        )
    one = _numbers(obj)
    if one is not None:
        return [np.array(one)]
    if isinstance(obj, list) and obj:
        out = []
        for k, item in enumerate(obj):
            if isinstance(item, dict):
                out += _data_poses(item, conv, path)
                continue
            v = _numbers(item)
            if v is None:
                raise InputError(f"{path}: pose {k} is not a list of numbers or a 4x4 matrix")
            out.append(np.array(v))
        return out
    raise InputError(f"{path}: no poses found")


def read_pose_file(path: str | Path, convention: str | PoseConvention) -> list[NDArray[np.float64]]:
    """The poses of one file (see the module docstring for the formats), as written.

    Parameters
    ----------
    path : path
    convention : str or PoseConvention

    Returns
    -------
    list of ndarray, shape (width,)
        Each validated by :func:`~pickplace.calibration.pose_conventions.parse_pose`.

    Raises
    ------
    InputError
        Naming the file (and line): unreadable, no poses, a pose of the wrong width or that does not
        parse.
    """
    from pickplace.io import read_yaml

    conv = get_convention(convention)
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: poses file not found")
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        poses = _data_poses(read_yaml(path), conv, path)
    elif suffix == ".json":
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise InputError(f"{path}: not valid JSON ({e})") from None
        poses = _data_poses(data, conv, path)
    else:
        poses = _group_rows(_text_rows(path), conv, path)
    for k, v in enumerate(poses):
        if v.size != conv.width:
            raise InputError(
                f"{path}: pose {k} has {v.size} numbers, pose convention {conv.name} has {conv.width} "
                f"({','.join(conv.columns)})"
            )
        parse_pose(v, conv, f"{path} (pose {k})")
    return poses


def _files(folder: Path, suffixes: tuple[str, ...] | None = None) -> list[Path]:
    return sorted(
        p
        for p in folder.iterdir()
        if p.is_file() and not p.name.startswith(".") and (suffixes is None or p.suffix.lower() in suffixes)
    )


def stereo_image_lists(images: str | Path) -> tuple[list[Path], list[Path]]:
    """The left and right image files of ``images/left`` and ``images/right``, paired in sorted order.

    Raises
    ------
    InputError
        A missing folder, no images, or different counts.
    """
    images = Path(images)
    sides = []
    for side in ("left", "right"):
        d = images / side
        if not d.is_dir():
            raise InputError(f"{images}: expected the folders left/ and right/ of a stereo rig ({d} missing)")
        files = _files(d, IMAGE_SUFFIXES)
        if not files:
            raise InputError(f"{d}: no images ({', '.join(IMAGE_SUFFIXES)})")
        sides.append(files)
    if len(sides[0]) != len(sides[1]):
        raise InputError(
            f"{images}: {len(sides[0])} left images but {len(sides[1])} right — the pairs must match"
        )
    return sides[0], sides[1]


def read_poses(
    poses: str | Path, convention: str | PoseConvention, image_stems: list[str] | None = None
) -> NDArray[np.float64]:
    """The poses of a file, or of a folder with one file per image.

    Parameters
    ----------
    poses : path
        A poses file, or a folder of one-pose files (sorted; paired by stem when ``image_stems`` all
        have a file of the same stem).
    convention : str or PoseConvention
    image_stems : list of str, optional
        The images' file stems, in order.

    Returns
    -------
    ndarray, shape (N, width)
    """
    conv = get_convention(convention)
    poses = Path(poses)
    if poses.is_dir():
        files = _files(poses)
        if not files:
            raise InputError(f"{poses}: no pose files")
        by_stem = {p.stem: p for p in files}
        if image_stems is not None and len(by_stem) == len(files) and all(s in by_stem for s in image_stems):
            files = [by_stem[s] for s in image_stems]
        out = []
        for f in files:
            one = read_pose_file(f, conv)
            if len(one) != 1:
                raise InputError(f"{f}: {len(one)} poses, a per-image file holds one")
            out.append(one[0])
        return np.stack(out)
    return np.stack(read_pose_file(poses, conv))


def import_pose_session(
    images: str | Path,
    poses: str | Path,
    convention: str | PoseConvention,
    out: str | Path,
    board: tuple[int, int, float],
    *,
    tool_frame: str = "",
    robot: str = "",
    inputs: list[str | Path] | None = None,
    board_spec: str | None = None,
) -> Path:
    """Write a pose session from a folder of stereo images and their tool poses.

    Parameters
    ----------
    images : path
        Folder with ``left/`` and ``right/`` (see :func:`stereo_image_lists`).
    poses : path
        A poses file or a folder of one file per image (:func:`read_poses`).
    convention : str or PoseConvention
        The poses' convention; written as the session's ``pose_convention`` (the numbers as given).
    out : path
        The session folder to write (atomically; never an input, never a folder pickplace did not
        write).
    board : (int, int, float)
        ``(cols, rows, square_m)`` of the chessboard.
    tool_frame, robot : str
        Recorded in ``session.yaml`` (the frame the poses are of; informative).
    inputs : list of path, optional
        Further inputs the output may not replace.
    board_spec : str, optional
        A ChArUco board's spec (``charuco:...``; ``board`` then holds its inner corners), recorded as the
        session's ``board``.

    Returns
    -------
    Path
        ``out``. The capture times are unknown and recorded as 0.

    Raises
    ------
    InputError
        Bad images or poses (named with the file), different counts of image pairs and poses, or
        pose numbers that fail the cheap checks
        (:func:`~pickplace.calibration.pose_conventions.check_pose_values`).
    """
    import cv2

    from pickplace.calibration.session import CaptureSession, Sample, _encode_png, image_paths, write_session
    from pickplace.io import atomic_output_dir, atomic_write_bytes, check_output_path

    conv = get_convention(convention)
    left, right = stereo_image_lists(images)
    V = read_poses(poses, conv, [p.stem for p in left])
    if len(V) != len(left):
        raise InputError(
            f"{poses}: {len(V)} poses for {len(left)} image pairs in {images} — one pose per image pair"
        )
    check_pose_values(V, conv, str(poses))
    ins = [images, poses, *(inputs or [])]
    check_output_path(out, ins, folder=True)
    cols, rows, square = board
    samples = []
    with atomic_output_dir(out, ins, kind="session import") as tmp:
        for i, (a, b, v) in enumerate(zip(left, right, V, strict=True)):
            for src, dst in zip((a, b), image_paths(tmp, i), strict=True):
                img = cv2.imread(str(src), cv2.IMREAD_UNCHANGED)
                if img is None:
                    raise InputError(f"{src}: cannot read the image")
                atomic_write_bytes(dst, _encode_png(img, str(src)))
            T = parse_pose(v, conv, f"{poses} (pose {i})")
            samples.append(Sample(i, 0.0, 0.0, 0.0, np.zeros(0), *image_paths(out, i), T, v))
        sess = CaptureSession(
            int(cols),
            int(rows),
            float(square),
            robot,
            tool_frame,
            (),
            notes=f"imported by pickplace session import from {images} and {poses} (no capture times)",
            samples=tuple(samples),
            pose_convention=conv.name,
            board=board_spec,
        )
        write_session(tmp, sess)
    return Path(out)
