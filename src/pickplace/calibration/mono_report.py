"""The camera calibration report: Markdown with PNG figures (per-view errors, corner coverage, residuals).

:func:`write_camera_report` writes ``R.md`` and beside it ``R_views.png`` (per-view RMS, rejected views
greyed), ``R_coverage.png`` (where the corners fell; red where the image was never seen) and
``R_residuals.png`` (every corner's reprojection error vector, magnified, over the image: a pattern in it
means a wrong model).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pickplace.calibration.checks import coverage_grid
from pickplace.calibration.mono import DISTORTION_MODELS, MonoCalibration, project_points
from pickplace.io import atomic_write_text
from pickplace.report import _plt, markdown_table, save_figure

__all__ = ["write_camera_report", "corner_residuals"]


def corner_residuals(calib: MonoCalibration) -> tuple[np.ndarray, np.ndarray]:
    """Detected corners ``(N, 2)`` of the views used and their residuals (detected - projected, px)."""
    obj = calib.board.object_points()
    uv, res = [], []
    for bp, r, t in zip(calib.corners, calib.rvecs, calib.tvecs, strict=True):
        proj = project_points(obj[bp.ids], r, t, calib.K, calib.D, calib.model)
        uv.append(bp.uv)
        res.append(bp.uv - proj)
    if not uv:
        return np.zeros((0, 2)), np.zeros((0, 2))
    return np.vstack(uv), np.vstack(res)


def _fig_views(calib: MonoCalibration, path: Path) -> None:
    plt = _plt()
    v = calib.views
    x = np.arange(len(v))
    fig, ax = plt.subplots(figsize=(max(6.0, 0.35 * len(v) + 2), 3.4))
    ax.bar(x, [np.nan if r.rms is None else r.rms for r in v], 0.7, color="#4477aa")
    for i, r in enumerate(v):
        if not r.used:
            ax.axvspan(i - 0.45, i + 0.45, color="0.85", zorder=0)
    ax.axhline(calib.rms, color="#228833", ls="--", lw=0.8)
    ax.set_xticks(x, [r.name for r in v], rotation=60 if len(v) > 12 else 0, fontsize=8)
    ax.set_ylabel("per-view RMS (px)")
    ax.set_title("Per-view reprojection error (grey: not used)")
    save_figure(path, fig)


def _fig_coverage(calib: MonoCalibration, path: Path, cells: tuple[int, int] = (8, 6)) -> None:
    plt = _plt()
    w, h = calib.image_size
    fig, ax = plt.subplots(figsize=(6.4, 6.4 * h / w + 0.6))
    g = coverage_grid([bp.uv for bp in calib.corners], (w, h), cells)
    ax.imshow(g == 0, extent=(0, w, h, 0), cmap="Reds", vmin=0, vmax=1.6, alpha=0.6, aspect="auto")
    for bp in calib.corners:
        ax.plot(bp.uv[:, 0], bp.uv[:, 1], ".", ms=1.5)
    ax.set_xlim(0, w)
    ax.set_ylim(h, 0)
    ax.set_aspect("equal")
    ax.set_title(
        f"corners of {len(calib.corners)} views; red = no corner ({calib.coverage:.0%} covered)", fontsize=9
    )
    save_figure(path, fig)


def _fig_residuals(uv: np.ndarray, res: np.ndarray, size: tuple[int, int], path: Path) -> None:
    plt = _plt()
    w, h = size
    fig, ax = plt.subplots(figsize=(6.4, 6.4 * h / w + 0.6))
    mag = float(np.percentile(np.linalg.norm(res, axis=1), 95)) if len(res) else 1.0
    scale = 0.04 * w / max(mag, 1e-6)
    ax.quiver(
        uv[:, 0],
        uv[:, 1],
        res[:, 0] * scale,
        res[:, 1] * scale,
        angles="xy",
        scale_units="xy",
        scale=1,
        width=0.002,
    )
    ax.set_xlim(0, w)
    ax.set_ylim(h, 0)
    ax.set_aspect("equal")
    ax.set_title(f"reprojection residuals x{scale:.0f} (95th percentile {mag:.3f} px)", fontsize=9)
    save_figure(path, fig)


def write_camera_report(path: str | Path, calib: MonoCalibration, title: str = "Camera calibration") -> Path:
    """Write the Markdown report and its PNG figures next to it.

    Parameters
    ----------
    path : str or Path
        The ``.md`` file; figures are ``<stem>_views.png`` etc. in the same folder.
    calib : MonoCalibration
    title : str

    Returns
    -------
    Path
        The Markdown file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figs = {k: path.parent / f"{path.stem}_{k}.png" for k in ("views", "coverage", "residuals")}
    uv, res = corner_residuals(calib)
    _fig_views(calib, figs["views"])
    _fig_coverage(calib, figs["coverage"])
    _fig_residuals(uv, res, calib.image_size, figs["residuals"])
    K, s = calib.K, calib.std

    def pm(i: int) -> str:
        return "" if s is None else f" ± {s[i]:.2f}"

    n_coef, ros = DISTORTION_MODELS[calib.model]
    rows = [
        ["views used / total", f"{len(calib.views_used())} / {len(calib.views)}", "≥ 10 recommended"],
        ["RMS reprojection error", f"{calib.rms:.3f} px", "≤ 1 px (error above)"],
        ["fx, fy", f"{K[0, 0]:.2f}{pm(0)}, {K[1, 1]:.2f}{pm(1)} px", "± one standard deviation"],
        ["cx, cy", f"{K[0, 2]:.2f}{pm(2)}, {K[1, 2]:.2f}{pm(3)} px", ""],
        [f"distortion ({calib.model}, {n_coef})", ", ".join(f"{x:.5g}" for x in calib.D), f"ROS: {ros}"],
        ["corner coverage", f"{calib.coverage:.0%}", "of 8x6 image cells; warning below 50 %"],
        ["distinct views", str(calib.distinct_views), "error below 4"],
        [
            "tilt spread",
            f"{calib.tilt_spread_deg:.1f} deg",
            "largest angle between board normals; error below 10",
        ],
    ]
    views = [
        [
            v.name,
            "yes" if v.used else "**no**",
            str(v.corners),
            "–" if v.rms is None else f"{v.rms:.3f}",
            v.reason or "",
        ]
        for v in calib.views
    ]
    w, h = calib.image_size
    lines = [f"# {title}", "", f"Board {calib.board.text()}; images {w}x{h}.", ""]
    if calib.errors:
        lines += ["## Errors — do not use this calibration", ""] + [f"- {e}" for e in calib.errors] + [""]
    if calib.warnings:
        lines += ["## Warnings", ""] + [f"- {e}" for e in calib.warnings] + [""]
    lines += [
        "## Figures",
        "",
        markdown_table(["figure", "value", "note"], rows),
        "",
        "## Views",
        "",
        markdown_table(["view", "used", "corners", "RMS (px)", "why not used"], views),
        "",
        f"![per-view errors]({figs['views'].name})",
        "",
        f"![corner coverage]({figs['coverage'].name})",
        "",
        f"![residuals]({figs['residuals'].name})",
        "",
    ]
    return atomic_write_text(path, "\n".join(lines))
