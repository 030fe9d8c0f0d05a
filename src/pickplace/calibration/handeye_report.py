"""Markdown + PNG report of a hand-eye calibration (:class:`~pickplace.calibration.handeye.HandEyeResult`)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from pickplace.geometry import R_to_rpy, rotation_error_deg, translation_error
from pickplace.io import atomic_write_text
from pickplace.report import _plt, markdown_table, save_figure

if TYPE_CHECKING:
    from pickplace.calibration.handeye import HandEyeResult

__all__ = ["write_handeye_report", "compare_to_truth"]


def compare_to_truth(
    result: HandEyeResult, T_base_cam_true: ArrayLike, T_tool_board_true: ArrayLike | None = None
) -> dict[str, dict[str, float]]:
    """Errors (mm, deg) of the result and of every alternative against ground truth.

    An alternative that failed (``T_base_cam`` None, e.g. an OpenCV method that returned a reflection)
    gets NaN errors and its ``failed`` reason.
    """
    Tt = np.asarray(T_base_cam_true, float)
    out = {
        "ours": {
            "mm": 1000 * translation_error(result.T_base_cam, Tt),
            "deg": rotation_error_deg(result.T_base_cam, Tt),
        }
    }
    if T_tool_board_true is not None:
        out["ours"]["mount_mm"] = 1000 * translation_error(result.T_tool_board, T_tool_board_true)
        out["ours"]["mount_deg"] = rotation_error_deg(result.T_tool_board, T_tool_board_true)
    for k, v in result.alternatives.items():
        if v.get("T_base_cam") is None:  # a method that failed (e.g. returned a reflection)
            out[k] = {"mm": float("nan"), "deg": float("nan"), "failed": v.get("failed", "failed")}
            continue
        out[k] = {
            "mm": 1000 * translation_error(v["T_base_cam"], Tt),
            "deg": rotation_error_deg(v["T_base_cam"], Tt),
        }
    return out


def _fmt(v: Any, nd: int = 3) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{nd}f}"
    return str(v)


def write_handeye_report(
    path: str | Path,
    result: HandEyeResult,
    truth: dict[str, Any] | None = None,
    title: str = "Hand-eye calibration",
) -> Path:
    """Write ``path`` (Markdown) and its figures ``<stem>_residuals.png``, ``<stem>_methods.png``.

    Parameters
    ----------
    path : str or Path
        The Markdown file; the PNGs go beside it.
    result : HandEyeResult
    truth : dict, optional
        ``{"T_base_cam": (4, 4), "T_tool_board": (4, 4)}``: add errors against ground truth.
    """
    path = Path(path)
    stem = path.with_suffix("")
    plt = _plt()
    xyz = result.T_base_cam[:3, 3]
    rpy = np.degrees(R_to_rpy(result.T_base_cam[:3, :3]))
    u = result.uncertainty
    s = result.stats
    X = result.names[0]
    images = "both images" if result.camera == "stereo" else "the image"
    lines = [
        f"# {title}",
        "",
        f"Method: {result.method}.",
        "",
        f"- `{X}` ({result.setup}, {result.camera}): position {np.round(1000 * xyz, 3).tolist()} mm, rpy "
        f"{np.round(rpy, 4).tolist()} deg",
        f"- samples used {s['n_used']}, rejected {s['n_rejected']}; tool rotation spread "
        f"{s['rotation_spread_deg']:.1f} deg",
        f"- residuals: RMS {_fmt(s.get('rms_px'))} px ({_fmt(s.get('rms_mm'))} mm), max "
        f"{_fmt(s.get('max_px'))} px ({_fmt(s.get('max_mm'))} mm); leave-one-out RMS "
        f"{_fmt(s.get('loo_rms_px'))} px ({_fmt(s.get('loo_rms_mm'))} mm). px: reprojection in {images}; "
        "mm: corners in the camera frame (triangulated, or from the board pose of one image) to predicted "
        "ones (mostly their depth noise): a position residual, not mixed with rotation",
    ]
    if u:
        lines.append(
            f"- predicted 1-sigma of `{X}`: {u['t_mm_norm']:.4f} mm (x, y, z: {u['t_mm']}), "
            f"{u['rot_deg_norm']:.5f} deg"
        )
        if "mount_t_mm_norm" in u:
            lines.append(
                f"- predicted 1-sigma of the mount: {u['mount_t_mm_norm']:.4f} mm, "
                f"{u['mount_rot_deg_norm']:.5f} deg"
            )
    kc = s.get("kinematics_check") or {}
    if "pose_convention" in s or kc.get("available"):
        lines += ["", "## Tool poses and kinematics", ""]
        if "pose_convention" in s:
            fits = s.get("pose_convention_fits") or []
            alt = next((f for f in fits if f["name"] != s["pose_convention"]), None)
            own = next((f for f in fits if f["name"] == s["pose_convention"]), None)
            fit = (
                f"; board motions match the robot's to {own['rot_deg']:.3f} deg / {own['pitch_mm']:.3f} mm "
                f"(next best convention {alt['name']}: {alt['rot_deg']:.3f} deg / {alt['pitch_mm']:.3f} mm)"
                if own and alt
                else ""
            )
            lines.append(f"- {s['tool_poses']}, pose convention `{s['pose_convention']}`{fit}")
        if kc.get("available"):
            lines.append(
                f"- kinematic error (FK of the joints minus the recorded tool pose, {kc['n']} samples): "
                f"RMS {kc['rms_mm']:.3f} mm / {kc['rms_deg']:.4f} deg, max {kc['max_mm']:.3f} mm / "
                f"{kc['max_deg']:.4f} deg; the residuals above are the camera's"
            )
        elif kc.get("note"):
            lines.append(f"- {kc['note']}")
    if result.rejected:
        lines += [
            "",
            "## Rejected samples",
            "",
            markdown_table(["sample", "reason"], [[i, r] for i, r in result.rejected]),
        ]
    errs = None
    if truth is not None:
        errs = compare_to_truth(result, truth["T_base_cam"], truth.get("T_tool_board"))
        o = errs["ours"]
        lines += ["", "## Against ground truth", "", f"- `T_base_cam`: {o['mm']:.4f} mm, {o['deg']:.5f} deg"]
        if "mount_mm" in o:
            lines.append(f"- `T_tool_board`: {o['mount_mm']:.4f} mm, {o['mount_deg']:.5f} deg")
    rows = [
        ["**ours** (refined)", "0", "0", _fmt(s.get("rms_px")), _fmt(s.get("rms_mm"))]
        + ([f"{errs['ours']['mm']:.4f}", f"{errs['ours']['deg']:.5f}"] if errs else [])
    ]
    for k, v in result.alternatives.items():
        if v.get("T_base_cam") is None:
            rows.append([k, v.get("failed", "failed"), "-", "-", "-"] + (["-", "-"] if errs else []))
            continue
        rows.append(
            [k, f"{v['d_mm']:.4f}", f"{v['d_deg']:.5f}", _fmt(v.get("rms_px")), _fmt(v.get("rms_mm"))]
            + ([f"{errs[k]['mm']:.4f}", f"{errs[k]['deg']:.5f}"] if errs else [])
        )
    hdr = ["estimator", "differs from ours (mm)", "(deg)", "RMS px", "RMS mm"]
    if errs:
        hdr += ["error vs truth (mm)", "(deg)"]
    lines += [
        "",
        "## Estimators on the same samples",
        "",
        "`svd_corners` is the plain SVD registration of all triangulated corners, `svd_centroids` "
        "one point per sample; OpenCV methods use per-sample `solvePnP` board poses of the left "
        "image (`rwhe` = `calibrateRobotWorldHandEye`, `he` = `calibrateHandEye` adapted to "
        "eye-to-hand). RMS px is the reprojection error in both images with each estimate's "
        "mount.",
        "",
        markdown_table(hdr, rows),
    ]
    lines += [
        "",
        "## Per sample",
        "",
        markdown_table(
            ["sample", "used", "residual px", "residual mm", "LOO px", "LOO mm"],
            [
                [
                    p["index"],
                    "yes" if p["used"] else "**no**",
                    _fmt(p["residual_px"]),
                    _fmt(p["residual_mm"]),
                    _fmt(p["loo_px"]),
                    _fmt(p["loo_mm"]),
                ]
                for p in result.samples
            ],
        ),
    ]
    lines += ["", f"![residuals]({stem.name}_residuals.png)", "", f"![methods]({stem.name}_methods.png)", ""]

    # figures
    idx = np.array([p["index"] for p in result.samples])
    used = np.array([p["used"] for p in result.samples])
    unit = "px" if all(p["residual_px"] is not None for p in result.samples) else "mm"
    px = np.array([p[f"residual_{unit}"] for p in result.samples], dtype=float)
    loo = np.array([np.nan if p[f"loo_{unit}"] is None else p[f"loo_{unit}"] for p in result.samples])
    fig, ax = plt.subplots(figsize=(8, 3.2))
    ax.bar(idx[used] - 0.2, px[used], 0.4, label="residual (used)", color="tab:blue")
    ax.bar(idx[~used] - 0.2, px[~used], 0.4, label="residual (rejected)", color="tab:red")
    ax.bar(idx + 0.2, loo, 0.4, label="leave-one-out", color="tab:orange")
    ax.set_yscale("log")
    ax.set_xlabel("sample")
    ax.set_ylabel("RMS reprojection error (px)" if unit == "px" else "pose residual (mm)")
    ax.legend(fontsize=8)
    ax.set_title("Residual per sample" + (" (both images)" if unit == "px" else ""))
    save_figure(f"{stem}_residuals.png", fig)
    names = ["ours"] + list(result.alternatives)
    fig, ax = plt.subplots(figsize=(8, 3.2))
    if errs:
        vals = [errs[n]["mm"] for n in names]
        ax.set_ylabel("T_base_cam error vs truth (mm)")
    else:
        key = "rms_px" if s.get("rms_px") is not None else "rms_mm"
        vals = [s.get(key) or np.nan] + [v.get(key, np.nan) or np.nan for v in result.alternatives.values()]
        ax.set_ylabel("RMS reprojection error (px)" if key == "rms_px" else "RMS pose residual (mm)")
    ax.bar(range(len(names)), np.maximum(vals, 1e-4), color=["tab:green"] + ["tab:gray"] * (len(names) - 1))
    ax.set_yscale("log")
    ax.set_xticks(range(len(names)), names, rotation=35, ha="right", fontsize=8)
    ax.set_title("Estimators on the same samples")
    save_figure(f"{stem}_methods.png", fig)
    return atomic_write_text(path, "\n".join(lines))
