"""Image files of a calibration: listing in natural order, stereo pairing by name, loading with checks.

Stereo pairs come as ``DIR/left/*`` + ``DIR/right/*`` matched by file stem, or ``DIR/leftNN.*`` +
``DIR/rightNN.*`` (OpenCV's sample naming); :func:`load_image_pairs` reads them and refuses a set of two
sizes (two cameras' images mixed), dropping and naming a pair with an unreadable image.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pickplace.calibration.board import load_gray
from pickplace.errors import InputError

__all__ = [
    "IMAGE_EXTENSIONS",
    "natural_key",
    "list_images",
    "find_image_pairs",
    "pair_name",
    "as_pairs",
    "load_image_pairs",
]

IMAGE_EXTENSIONS = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm")


def natural_key(s: str) -> list[Any]:
    """Sort key: digit runs compared as numbers (``img2`` before ``img10``)."""
    return [int(t) if t.isdigit() else t.lower() for t in re.split(r"(\d+)", s)]


def list_images(d: Path) -> list[Path]:
    """The image files directly in ``d`` (by extension), in natural order."""
    return sorted(
        (p for p in d.iterdir() if p.is_file() and p.suffix.lower() in IMAGE_EXTENSIONS),
        key=lambda p: natural_key(p.name),
    )


def find_image_pairs(directory: str | Path) -> list[tuple[Path, Path]]:
    """Stereo image pairs in a folder.

    Either ``DIR/left/*`` + ``DIR/right/*`` matched by file stem, or ``DIR/leftNN.*`` +
    ``DIR/rightNN.*`` matched by what follows ``left``/``right`` (OpenCV's sample naming).

    Returns
    -------
    list of (Path, Path)
        (left, right) in natural order of the names.

    Raises
    ------
    InputError
        No pairs, or an image without its partner.
    """
    d = Path(directory)
    if not d.is_dir():
        raise InputError(
            f"{d}: not a folder (give `images` DIR holding left/ and right/, or leftNN/rightNN images)"
        )
    if (d / "left").is_dir() and (d / "right").is_dir():
        left = {p.stem: p for p in list_images(d / "left")}
        right = {p.stem: p for p in list_images(d / "right")}
        where = (f"{d / 'left'}", f"{d / 'right'}")
    else:
        left, right = {}, {}
        for p in list_images(d):
            m = re.match(r"^(left|right)[_\-]?(.*)$", p.stem, re.IGNORECASE)
            if m:
                (left if m.group(1).lower() == "left" else right)[m.group(2)] = p
        where = (f"{d}/left*", f"{d}/right*")
    if not left and not right:
        raise InputError(
            f"{d}: no stereo images found — expected {d}/left/* + {d}/right/* "
            f"or {d}/leftNN.* + {d}/rightNN.* ({', '.join(IMAGE_EXTENSIONS[:3])} ...)"
        )
    only_l = sorted(set(left) - set(right), key=natural_key)
    only_r = sorted(set(right) - set(left), key=natural_key)
    if only_l or only_r:
        what = [f"{left[k].name} has no partner in {where[1]}" for k in only_l[:3]]
        what += [f"{right[k].name} has no partner in {where[0]}" for k in only_r[:3]]
        n = len(only_l) + len(only_r)
        raise InputError(
            f"{d}: {n} unpaired image(s): {'; '.join(what)} — every left image needs a right "
            "image of the same name"
        )
    return [(left[k], right[k]) for k in sorted(left, key=natural_key)]


def pair_name(left: Path, right: Path) -> str:
    """The name of a pair: the common stem (``0003``) or what follows ``left`` (``01``)."""
    if left.parent.name == "left" and right.parent.name == "right":
        return left.stem
    m = re.match(r"^left[_\-]?(.*)$", left.stem, re.IGNORECASE)
    return m.group(1) if m and m.group(1) else left.stem


def as_pairs(pairs: str | Path | Sequence[tuple[str | Path, str | Path]]) -> list[tuple[Path, Path]]:
    """A folder paired by :func:`find_image_pairs`, or given pairs checked to exist."""
    if isinstance(pairs, str | Path):
        return find_image_pairs(pairs)
    out = [(Path(a), Path(b)) for a, b in pairs]
    if not out:
        raise InputError("no image pairs given")
    for a, b in out:
        for p in (a, b):
            if not p.is_file():
                raise InputError(f"{p}: image not found")
    return out


def load_image_pairs(
    plist: list[tuple[Path, Path]],
) -> tuple[list[tuple[Path, Path]], list[NDArray[np.uint8]], list[NDArray[np.uint8]], list[str]]:
    """Read every pair; drop (and name) a pair with an unreadable image or with two image sizes.

    Returns the kept pairs, their left and right gray images, and one warning per dropped pair.
    InputError when nothing is left, or when whole pairs come in two sizes (two cameras' sets mixed).
    """
    kept, gl, gr, dropped = [], [], [], []
    for a, b in plist:
        try:
            im_a, im_b = load_gray(a), load_gray(b)
        except InputError as e:
            dropped.append(f"pair {pair_name(a, b)} dropped: {e}")
            continue
        if im_a.shape[:2] != im_b.shape[:2]:
            dropped.append(
                f"pair {pair_name(a, b)} dropped: {a} is {im_a.shape[1]}x{im_a.shape[0]} but {b} is "
                f"{im_b.shape[1]}x{im_b.shape[0]}"
            )
            continue
        kept.append((a, b))
        gl.append(im_a)
        gr.append(im_b)
    if not kept:
        raise InputError(
            f"no readable image pair among {len(plist)} ({'; '.join(dropped[:3])}) — check the images"
        )
    sizes: dict[tuple[int, int], Path] = {}
    for (a, _), g in zip(kept, gl, strict=True):
        sizes.setdefault((g.shape[1], g.shape[0]), a)
    if len(sizes) > 1:
        (s0, p0), (s1, p1) = list(sizes.items())[:2]
        raise InputError(
            f"{p1}: image is {s1[0]}x{s1[1]} but {p0} is {s0[0]}x{s0[1]} — all images of a calibration "
            "must have one size (images of another camera or resolution mixed in?)"
        )
    return kept, gl, gr, dropped
