"""The stereo calibration report: Markdown with PNG figures a person reads to judge a calibration.

:func:`write_stereo_report` writes ``R.md`` and beside it ``R_views.png`` (per-view errors),
``R_coverage.png`` (where the corners fell in each image, and where the image was never seen),
``R_rectified.png`` (row misalignment after rectification) and ``R_square.png`` (triangulated square
size per pair against the nominal one).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pickplace.calibration.checks import coverage_grid
from pickplace.calibration.stereo import StereoCalibration
from pickplace.calibration.triangulate import undistort_pixels
from pickplace.io import atomic_write_text
from pickplace.report import markdown_table, save_figure

__all__ = ["write_stereo_report", "rectified_row_errors"]


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def rectified_row_errors(calib: StereoCalibration) -> np.ndarray:
    """``y_left - y_right`` (px) of every used corner after rectification, shape (N,)."""
    rig, rect = calib.rig, calib.rectification
    if not calib.corners_left:
        return np.zeros(0)
    ul = np.vstack(calib.corners_left)
    ur = np.vstack(calib.corners_right)
    yl = undistort_pixels(rig.left, ul, P=rect.P1, R=rect.R1)[:, 1]
    yr = undistort_pixels(rig.right, ur, P=rect.P2, R=rect.R2)[:, 1]
    return yl - yr


def _fig_views(calib: StereoCalibration, path: Path) -> None:
    plt = _plt()
    v = calib.views
    x = np.arange(len(v))
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * len(v) + 2), 3.6))
    w = 0.27

    def val(key: str) -> np.ndarray:
        return np.array([np.nan if getattr(r, key) is None else getattr(r, key) for r in v], dtype=float)

    ax.bar(x - w, val("rms_left"), w, label="left mono", color="#4477aa")
    ax.bar(x, val("rms_right"), w, label="right mono", color="#ee6677")
    st = np.array([np.nan if r.rms_stereo is None else np.sqrt(np.mean(np.square(r.rms_stereo))) for r in v])
    ax.bar(x + w, st, w, label="stereo", color="#228833")
    for i, r in enumerate(v):
        if not r.used_stereo:
            ax.axvspan(i - 0.45, i + 0.45, color="0.85", zorder=0)
    ax.axhline(calib.rms_stereo, color="#228833", ls="--", lw=0.8)
    ax.set_xticks(x, [r.name for r in v], rotation=60 if len(v) > 12 else 0, fontsize=8)
    ax.set_ylabel("per-view RMS (px)")
    ax.set_title("Per-view reprojection error (grey: not used in the stereo calibration)")
    ax.legend(fontsize=8)
    save_figure(path, fig)


def _fig_coverage(calib: StereoCalibration, path: Path, cells: tuple[int, int] = (8, 6)) -> None:
    plt = _plt()
    w, h = calib.image_size
    fig, axes = plt.subplots(1, 2, figsize=(10, 10 * h / w / 2 + 0.8))
    for ax, corners, name in ((axes[0], calib.corners_left, "left"), (axes[1], calib.corners_right, "right")):
        g = coverage_grid(corners, (w, h), cells)
        ax.imshow(g == 0, extent=(0, w, h, 0), cmap="Reds", vmin=0, vmax=1.6, alpha=0.6, aspect="auto")
        for c in corners:
            ax.plot(c[:, 0], c[:, 1], ".", ms=1.5)
        ax.set_xlim(0, w)
        ax.set_ylim(h, 0)
        cov = np.mean(g > 0) * 100
        ax.set_title(
            f"{name}: corners of {len(corners)} views; red = no corner ({cov:.0f} % covered)", fontsize=9
        )
        ax.set_aspect("equal")
    save_figure(path, fig)


def _fig_rectified(dy: np.ndarray, path: Path) -> None:
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.4))
    ax.hist(dy, bins=60, color="#4477aa")
    ax.set_xlabel("y_left - y_right after rectification (px)")
    ax.set_ylabel("corners")
    ax.set_title(f"Rectified row alignment: mean |dy| = {np.mean(np.abs(dy)):.3f} px")
    save_figure(path, fig)


def _fig_square(calib: StereoCalibration, path: Path) -> None:
    plt = _plt()
    used = [v for v in calib.views if v.square_rel_err is not None]
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * len(used) + 2), 3.4))
    rel = np.array([v.square_rel_err * 100 for v in used])
    ax.plot(np.arange(len(used)), rel, "o", color="#4477aa", label="whole-board fit per pair")
    ax.axhline(0, color="k", lw=0.8)
    ax.axhline(calib.square_rel_err * 100, color="#4477aa", ls="--", lw=0.8, label="median (checked)")
    ax.axhline(
        (calib.square_size_neighbours / calib.square - 1) * 100,
        color="#228833",
        ls=":",
        lw=1.0,
        label="mean neighbour distance (noise-biased)",
    )
    lim = max(2.5, float(np.max(np.abs(rel))) * 1.2 if len(rel) else 2.5)
    ax.axhspan(-2, 2, color="#ccebc5", zorder=0, label="±2 % check")
    ax.set_ylim(-lim, lim)
    ax.set_xticks(
        np.arange(len(used)), [v.name for v in used], fontsize=8, rotation=60 if len(used) > 12 else 0
    )
    ax.set_ylabel("triangulated square size vs nominal (%)")
    ax.legend(fontsize=7)
    save_figure(path, fig)


def write_stereo_report(
    path: str | Path, calib: StereoCalibration, title: str = "Stereo calibration"
) -> Path:
    """Write the Markdown report and its PNG figures next to it.

    Parameters
    ----------
    path : str or Path
        The ``.md`` file; figures are ``<stem>_views.png`` etc. in the same folder.
    calib : StereoCalibration
    title : str

    Returns
    -------
    Path
        The Markdown file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    stem = path.stem
    figs = {k: path.parent / f"{stem}_{k}.png" for k in ("views", "coverage", "rectified", "square")}
    dy = rectified_row_errors(calib)
    _fig_views(calib, figs["views"])
    _fig_coverage(calib, figs["coverage"])
    _fig_rectified(dy, figs["rectified"])
    _fig_square(calib, figs["square"])

    rig = calib.rig
    unit = "m" if calib.square < 0.5 else "square units" if calib.square == 1.0 else "units of --square"
    s = calib.square
    rows = [
        ["pairs used / total", f"{len(calib.views_used())} / {len(calib.views)}", "≥ 10 recommended"],
        ["mono RMS left / right", f"{calib.rms_left:.3f} / {calib.rms_right:.3f} px", "≤ 1 px (error above)"],
        ["stereo RMS (intrinsics fixed)", f"{calib.rms_stereo:.3f} px", "≤ 1 px (error above)"],
        [
            "stereo RMS (joint refinement)",
            "not run" if calib.rms_stereo_joint is None else f"{calib.rms_stereo_joint:.3f} px",
            "final rig",
        ],
        ["epipolar error (mean per image)", f"{calib.epipolar_px:.3f} px", "point to epipolar line"],
        [
            "rectified row alignment",
            f"{np.mean(np.abs(dy)):.3f} px mean, {np.max(np.abs(dy)):.3f} px max",
            "mean abs(y_left - y_right)",
        ],
        [
            "triangulated square size",
            f"{calib.square_size:.6g} {unit} ({calib.square_rel_err * 100:+.3f} %)",
            f"whole-board fit, nominal {s:g}; error above ±2 %",
        ],
        [
            "mean neighbour distance",
            f"{calib.square_size_neighbours:.6g} ({(calib.square_size_neighbours / s - 1) * 100:+.3f} %)",
            "biased upwards by noise; not checked",
        ],
        [
            "corner coverage left / right",
            f"{calib.coverage_left * 100:.0f} % / {calib.coverage_right * 100:.0f} %",
            "of 8x6 image cells; warning below 50 %",
        ],
        ["baseline", f"{rig.baseline:.6g} {unit}", ""],
    ]
    cams = []
    for name, cam, std in (("left", rig.left, calib.std_left), ("right", rig.right, calib.std_right)):
        K, D = cam.K, cam.D
        sd = "" if std is None else f" (mono std {std[0]:.2f}, {std[1]:.2f}, {std[2]:.2f}, {std[3]:.2f})"
        cams.append(
            [
                name,
                f"{K[0, 0]:.2f}, {K[1, 1]:.2f}",
                f"{K[0, 2]:.2f}, {K[1, 2]:.2f}" + sd,
                ", ".join(f"{x:.4f}" for x in D),
            ]
        )
    views = []
    for v in calib.views:

        def f(x):
            return "–" if x is None else f"{x:.3f}"

        views.append(
            [
                v.name,
                "yes" if v.used_stereo else "**no**",
                f(v.rms_left),
                f(v.rms_right),
                "–" if v.rms_stereo is None else f"{v.rms_stereo[0]:.3f} / {v.rms_stereo[1]:.3f}",
                "–" if v.square_rel_err is None else f"{v.square_rel_err * 100:+.2f} %",
                v.reason or "",
            ]
        )
    w, h = calib.image_size
    lines = [
        f"# {title}",
        "",
        f"Board {calib.board[0]}x{calib.board[1]} inner corners, square {s:g}; images {w}x{h}.",
        "",
    ]
    if calib.errors:
        lines += ["## Errors — do not use this calibration", ""] + [f"- {e}" for e in calib.errors] + [""]
    if calib.warnings:
        lines += ["## Warnings", ""] + [f"- {e}" for e in calib.warnings] + [""]
    lines += [
        "## Figures",
        "",
        markdown_table(["figure", "value", "note"], rows),
        "",
        "## Cameras",
        "",
        markdown_table(["camera", "fx, fy (px)", "cx, cy (px)", "k1, k2, p1, p2, k3"], cams),
        "",
        f"R (rotation vector, deg): {np.degrees(_rotvec(rig.R)).round(4).tolist()}; "
        f"T: {np.round(rig.T, 6).tolist()} ({unit}).",
        "",
        "## Views",
        "",
        markdown_table(
            ["view", "used", "RMS left", "RMS right", "stereo L / R", "square", "why not used / note"], views
        ),
        "",
        f"![per-view errors]({figs['views'].name})",
        "",
        f"![corner coverage]({figs['coverage'].name})",
        "",
        f"![rectified rows]({figs['rectified'].name})",
        "",
        f"![square size]({figs['square'].name})",
        "",
    ]
    return atomic_write_text(path, "\n".join(lines))


def _rotvec(R: np.ndarray) -> np.ndarray:
    import cv2

    return cv2.Rodrigues(np.asarray(R, dtype=np.float64))[0].reshape(3)
