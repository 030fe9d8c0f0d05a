"""The ``object add-template`` stage: a rectified texture template of an object's face from a photo."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, guard_output, load
from pickplace.stages._result import StageResult

if TYPE_CHECKING:
    from numpy.typing import ArrayLike

__all__ = ["object_template_stage"]


def object_template_stage(
    image: PathLike,
    object_name: str,
    corners: ArrayLike | str,
    out: PathLike,
    workcell: WorkcellArg = None,
    *,
    size_mm: tuple[float, float] | None = None,
    px_per_mm: float | None = None,
) -> StageResult:
    """``object add-template``: rectify an object's face in a photo -> a texture template PNG.

    Parameters
    ----------
    image : path
        Photo showing the face.
    object_name : str
        The workcell object the template is for.
    corners : array-like, shape (4, 2), or str
        The face's corners in the photo, pixels, TL TR BR BL (or ``"x1,y1 x2,y2 x3,y3 x4,y4"``).
    out : path
        The PNG to write; refused up front when it is the photo or the workcell file.
    workcell : str or path, optional
        Workcell YAML or shipped name.
    size_mm : (float, float), optional
        The face's physical size, mm (default: a box object's x and y size).
    px_per_mm : float, optional
        Template resolution (default: the photo's).

    Returns
    -------
    StageResult
        ``outputs["template"]``; ``lines`` end with the workcell YAML snippet that uses it.
    """
    import cv2
    import numpy as np

    from pickplace.io import atomic_write_bytes
    from pickplace.stages._common import workcell_input
    from pickplace.vision.template import parse_corners, rectify_template, template_yaml_snippet

    wc = load(workcell, check_home=False)
    spec = wc.object(object_name)
    if size_mm is not None:
        size_m = (size_mm[0] / 1000.0, size_mm[1] / 1000.0)
    elif spec.shape == "box":
        size_m = (spec.size[0], spec.size[1])
    else:
        raise InputError(
            f"`size_mm`: object '{spec.name}' is a {spec.shape}; give the template's physical size"
        )
    if min(size_m) <= 0:
        raise InputError(f"`size_mm`: the template needs a positive physical size, got {size_mm}")
    pts = parse_corners(corners) if isinstance(corners, str) else np.asarray(corners, dtype=float)
    if pts.shape != (4, 2) or not np.isfinite(pts).all():
        raise InputError(f"`corners`: expected 4 finite (x, y) pixel pairs, got shape {pts.shape}")
    out = guard_output(out, [Path(image), *workcell_input(wc)])
    photo = cv2.imread(str(image), cv2.IMREAD_COLOR)
    if photo is None:
        raise InputError(f"`image` {image}: cannot read as an image")
    res = rectify_template(photo, pts, size_m, None if px_per_mm is None else px_per_mm * 1000.0)
    warnings = ()
    if res.n_features < 30:
        warnings = (
            f"only {res.n_features} ORB features in the template; matching needs texture "
            "(>= ~100 features is comfortable)",
        )
    ok, buf = cv2.imencode(".png", res.image)
    if not ok:
        raise InputError(f"`out` {out}: cannot encode a PNG")
    atomic_write_bytes(out, buf.tobytes())
    h, w = res.image.shape[:2]
    rel = Path(out)
    if wc.path is not None:
        try:
            rel = Path(out).resolve().relative_to(Path(wc.path).resolve().parent)
        except ValueError:
            rel = Path(out).resolve()
    lines = (
        f"template {w}x{h} px, {res.n_features} ORB features -> {out}",
        *template_yaml_snippet(spec.name, rel, size_m).splitlines(),
    )
    return StageResult({"template": out}, lines, warnings, res)
