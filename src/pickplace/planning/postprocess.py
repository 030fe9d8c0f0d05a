"""Path post-processing with our own edge checks: shortcutting."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.planning.collision import CollisionChecker

__all__ = ["shortcut_path", "path_length"]


def path_length(waypoints: ArrayLike) -> float:
    """Joint-space length of a path: the sum of its Euclidean segment lengths.

    Parameters
    ----------
    waypoints : array-like, shape (M, nq)
        Joint configurations along the path (rad).

    Returns
    -------
    float
        Length in rad; 0 for fewer than two waypoints.
    """
    W = np.atleast_2d(np.asarray(waypoints, float))
    return float(np.sum(np.linalg.norm(np.diff(W, axis=0), axis=1))) if len(W) > 1 else 0.0


def shortcut_path(
    checker: CollisionChecker, W: NDArray, resolution: float, iters: int, rng: np.random.Generator
) -> NDArray:
    """Shortcut a path: drop intermediate waypoints whose neighbours connect directly (greedy from
    the start), then ``iters`` random shortcuts between points on segments.
    """
    W = np.asarray(W, float)
    out = [W[0]]
    i = 0
    while i < len(W) - 1:
        j = len(W) - 1
        while j > i + 1 and not checker.edge_free(W[i], W[j], resolution):
            j -= 1
        out.append(W[j])
        i = j
    W = np.array(out)
    for _ in range(iters):
        if len(W) < 3:
            break
        a, b = sorted(rng.choice(len(W) - 1, 2, replace=False))
        if b - a < 1:
            continue
        ta, tb = rng.random(2)
        pa = W[a] + ta * (W[a + 1] - W[a])
        pb = W[b] + tb * (W[b + 1] - W[b])
        old = path_length(np.vstack([pa, W[a + 1 : b + 1], pb]))
        # the pieces W[a] -> pa and pb -> W[b+1] are checked too: a part of a checked segment is
        # sampled at other points than the segment was (a graze between its samples can land on one)
        if (
            np.linalg.norm(pb - pa) < old - 1e-6
            and checker.edge_free(pa, pb, resolution)
            and checker.edge_free(W[a], pa, resolution)
            and checker.edge_free(pb, W[b + 1], resolution)
        ):
            W = np.vstack([W[: a + 1], pa, pb, W[b + 1 :]])
    return W
