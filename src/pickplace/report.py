"""Human-readable reports: Markdown tables and matplotlib figures (PNG, headless Agg backend).

Stage-specific reports (stereo, hand-eye) live beside their stages; this module holds the shared
pieces and the workcell/plan figures used by ``pickplace demo``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from pickplace.geometry import transform_points

if TYPE_CHECKING:
    from pickplace.workcell import ObjectSpec, Workcell

__all__ = ["markdown_table", "save_figure", "plot_joint_paths", "plot_workcell_3d", "box_corners"]


def markdown_table(headers: Sequence[str], rows: Sequence[Sequence[Any]]) -> str:
    """A GitHub-flavoured Markdown table; floats are printed as given (format them first)."""
    out = [
        "| " + " | ".join(str(h) for h in headers) + " |",
        "| " + " | ".join("---" for _ in headers) + " |",
    ]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def save_figure(path: str | Path, fig, dpi: int = 110) -> Path:
    """Save a matplotlib figure atomically as PNG and close it."""
    import io

    import matplotlib.pyplot as plt

    from pickplace.io import atomic_write_bytes

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return atomic_write_bytes(path, buf.getvalue())


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_joint_paths(
    path: str | Path,
    times: NDArray,
    q: NDArray,
    joint_names: Sequence[str],
    segment_bounds: Sequence[tuple[float, str]] = (),
) -> Path:
    """Joint angles (deg) over time, one line per joint; segment starts marked and labelled.

    Parameters
    ----------
    path : str or Path
        The PNG written.
    times : ndarray, shape (M,)
    q : ndarray, shape (M, nq), radians
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(9, 4))
    for k, n in enumerate(joint_names):
        ax.plot(times, np.degrees(q[:, k]), label=n, lw=1.4)
    for t0, name in segment_bounds:
        ax.axvline(t0, color="0.7", lw=0.8, ls="--")
        ax.text(t0, ax.get_ylim()[1], f" {name}", rotation=90, va="top", fontsize=7, color="0.4")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("joint angle (deg)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=min(len(joint_names), 4), loc="lower right")
    return save_figure(path, fig)


def box_corners(size: Sequence[float], T: NDArray) -> NDArray[np.float64]:
    """The 8 corners (8, 3) of a box of ``size`` [x, y, z] centred at pose ``T``."""
    s = np.asarray(size, dtype=float) / 2
    c = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * s
    return transform_points(T, c)


_EDGES = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)]


def plot_workcell_3d(
    path: str | Path,
    workcell: Workcell,
    tool_path: NDArray | None = None,
    q_show: Sequence[NDArray] = (),
    objects: Sequence[tuple[ObjectSpec, NDArray]] = (),
    T_base_cam: NDArray | None = None,
    title: str = "",
) -> Path:
    """A 3D view of the workcell (base frame): obstacles, the robot's joint chain at some
    configurations, objects, the camera, and a tool path (M, 3).
    """
    import pinocchio as pin

    plt = _plt()
    fig = plt.figure(figsize=(8, 7))
    ax = fig.add_subplot(projection="3d")
    focus: list[NDArray] = []  # points the view is framed on (not the floor or far fixtures)
    for o in workcell.obstacles:
        if o.type == "box":
            c = box_corners(o.size, o.T_base_obs)
            for a, b in _EDGES:
                ax.plot(*zip(c[a], c[b], strict=True), color="0.55", lw=0.6)
        elif o.type == "cylinder":
            r, h = o.size
            t = np.linspace(0, 2 * np.pi, 24)
            for z in (-h / 2, h / 2):
                ring = transform_points(
                    o.T_base_obs, np.column_stack([r * np.cos(t), r * np.sin(t), np.full_like(t, z)])
                )
                ax.plot(*ring.T, color="0.55", lw=0.6)
    for obj, T in objects:
        size = obj.size if obj.shape == "box" else (2 * obj.size[0], 2 * obj.size[0], obj.size[1])
        c = box_corners(size, T)
        col = np.asarray(obj.color_bgr[::-1]) / 255.0
        for a, b in _EDGES:
            ax.plot(*zip(c[a], c[b], strict=True), color=col, lw=1.2)
        focus.append(c)
    r = workcell.robot
    for k, q in enumerate(q_show):
        pin.forwardKinematics(r.model, r.data, np.asarray(q, float))
        pin.updateFramePlacements(r.model, r.data)
        pts = [r.data.oMi[j].translation for j in range(r.model.njoints)]
        pts.append(r.data.oMf[r.tool_frame_id].translation)
        pts = np.array(pts)
        focus.append(pts)
        ax.plot(*pts.T, "-o", color=plt.cm.viridis(k / max(1, len(q_show) - 1)), lw=2.2, ms=3)
    if tool_path is not None and len(tool_path):
        ax.plot(*np.asarray(tool_path).T, color="crimson", lw=1.6, label="tool path")
        focus.append(np.asarray(tool_path))
    if T_base_cam is not None:
        o = T_base_cam[:3, 3]
        for k, col in enumerate(("r", "g", "b")):
            ax.plot(*zip(o, o + 0.12 * T_base_cam[:3, k], strict=True), color=col, lw=2)
        ax.text(*o, " camera", fontsize=8)
        focus.append(o[None])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    if focus:
        P = np.vstack(focus)
        lims = np.column_stack([P.min(axis=0) - 0.15, P.max(axis=0) + 0.15])
    else:
        lims = np.array([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()])
    centre, half = lims.mean(axis=1), (lims[:, 1] - lims[:, 0]).max() / 2
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(max(centre[2] - half, -0.1), centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    if title:
        ax.set_title(title)
    if tool_path is not None:
        ax.legend(loc="upper left", fontsize=8)
    return save_figure(path, fig)
