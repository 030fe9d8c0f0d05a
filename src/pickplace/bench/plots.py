"""Box plots of benchmark runs (matplotlib, headless Agg backend, PNG files)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from pickplace.bench.records import MbmRun, QueryRun
from pickplace.io import atomic_write_bytes

__all__ = ["planners_boxplots", "mbm_boxplots"]


def _figure(ncols: int, nrows: int = 1, w: float = 4.2, h: float = 3.6):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows), squeeze=False)
    return fig, axes.ravel()


def _save(path: Path, fig) -> Path:
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    plt.close(fig)
    return atomic_write_bytes(path, buf.getvalue())


def _box(ax, labels: list[str], data: list[list[float]], title: str, ylabel: str, log: bool) -> None:
    clean = [[v for v in d if np.isfinite(v) and (v > 0 or not log)] for d in data]
    keep = [i for i, d in enumerate(clean) if d]
    if keep:
        ax.boxplot([clean[i] for i in keep], tick_labels=[labels[i] for i in keep], showfliers=True)
    else:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
    if log and keep:
        ax.set_yscale("log")
    ax.set_title(title)
    ax.set_ylabel(ylabel)
    ax.tick_params(axis="x", labelrotation=30)
    ax.grid(True, axis="y", alpha=0.3)


def planners_boxplots(path: str | Path, runs: Sequence[QueryRun]) -> Path:
    """One PNG with box plots per planner: creation time, query time, configurations, length, checks."""
    planners = list(dict.fromkeys(r.planner for r in runs))
    fig, ax = _figure(5)

    def col(f, pred):
        return [[f(r) for r in runs if r.planner == p and pred(r)] for p in planners]

    _box(
        ax[0], planners, col(lambda r: r.construct_s, lambda r: r.query == 0), "creation (per run)", "s", True
    )
    has_later = any(r.query >= 1 for r in runs)
    _box(
        ax[1],
        planners,
        col(lambda r: r.query_s * 1000, lambda r: r.solved and (r.query >= 1 or not has_later)),
        "query (reused roadmap / scratch)",
        "ms",
        True,
    )
    _box(
        ax[2],
        planners,
        col(lambda r: r.states_before, lambda r: r.solved),
        "configurations before simplify",
        "states",
        False,
    )
    _box(ax[3], planners, col(lambda r: r.length_rad, lambda r: r.solved), "path length", "rad", False)
    _box(
        ax[4],
        planners,
        col(lambda r: r.collision_checks, lambda r: r.solved and r.collision_checks >= 0),
        "collision checks per query",
        "checks",
        True,
    )
    fig.tight_layout()
    return _save(Path(path), fig)


def mbm_boxplots(path: str | Path, runs: Sequence[MbmRun]) -> Path:
    """One PNG: planning time per (set, planner) of solved problems, and path length."""
    keys = list(dict.fromkeys((r.set, r.planner) for r in runs))
    labels = [f"{s}\n{p}" for s, p in keys]
    fig, ax = _figure(2, w=max(4.2, 0.9 * len(keys) + 1.5))
    _box(
        ax[0],
        labels,
        [[r.plan_s * 1000 for r in runs if (r.set, r.planner) == k and r.solved] for k in keys],
        "planning time (solved)",
        "ms",
        True,
    )
    _box(
        ax[1],
        labels,
        [[r.length for r in runs if (r.set, r.planner) == k and r.solved] for k in keys],
        "path length (solved)",
        "rad",
        False,
    )
    fig.tight_layout()
    return _save(Path(path), fig)
