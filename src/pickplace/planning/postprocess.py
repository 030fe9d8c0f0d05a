"""Path post-processing with our own edge checks: shortcutting, simplification."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.planning.collision import CollisionChecker

__all__ = ["shortcut_path", "simplify_path", "path_length"]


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
    W = _reduce_vertices(checker, np.asarray(W, float), resolution)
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


def _reduce_vertices(checker: CollisionChecker, W: NDArray, resolution: float) -> NDArray:
    """From each kept waypoint, jump to the farthest later one it connects to directly."""
    out = [W[0]]
    i = 0
    while i < len(W) - 1:
        j = len(W) - 1
        while j > i + 1 and not checker.edge_free(W[i], W[j], resolution):
            j -= 1
        out.append(W[j])
        i = j
    return np.array(out)


def simplify_path(
    checker: CollisionChecker,
    W: ArrayLike,
    resolution: float,
    rng: np.random.Generator,
    tries: int = 8,
    patience: int = 4,
    min_gain: float = 0.001,
) -> NDArray:
    """Shorten a collision-free path with a bounded number of edge checks.

    1. Waypoints: from each kept waypoint, the farthest later waypoint it connects to directly.
    2. ``tries`` attempts, alternately: a shortcut between two random points of the path (by arc
       length), and a cut of the corner that would gain the most, between the points at a fraction
       of its two legs (half, then halved again each time that corner's cut is blocked). An attempt
       is kept when the new edge is shorter and free, and so are the two pieces of the segments it
       cuts (they are sampled at other points than their segments were). An attempt that would
       shorten the path by less than ``min_gain`` of its length is not checked and counts as failed;
       stops after ``patience`` failed attempts in a row.

    Every edge of the result has been checked by ``checker.edge_free`` at ``resolution``.

    Parameters
    ----------
    W : (M, nq) array-like
        A path whose edges are free.
    rng : numpy Generator
        The source of the random shortcuts (a seed reproduces the result).

    Returns
    -------
    (K, nq) array
        The shortened path, same end points.
    """
    W = np.asarray(W, float)
    if len(W) < 3:
        return W
    W = _reduce_vertices(checker, W, resolution)
    frac: dict[bytes, float] = {}  # corner -> fraction of its legs to cut next
    failed = 0
    for k in range(tries):
        if len(W) < 3 or failed >= patience:
            break
        seg = np.linalg.norm(np.diff(W, axis=0), axis=1)
        least = max(1e-6, min_gain * float(seg.sum()))
        if k % 2:
            # the corner with the most to gain: legs l1 + l2 against the chord, times the fraction
            gain = [
                frac.get(W[i].tobytes(), 0.5) * (seg[i - 1] + seg[i] - np.linalg.norm(W[i + 1] - W[i - 1]))
                for i in range(1, len(W) - 1)
            ]
            i = 1 + int(np.argmax(gain))
            f = frac.get(W[i].tobytes(), 0.5)
            a, b = i - 1, i
            pa, pb = W[i] + f * (W[i - 1] - W[i]), W[i] + f * (W[i + 1] - W[i])
            gained = gain[i - 1] > least
        else:
            cum = np.concatenate([[0.0], np.cumsum(seg)])
            s1, s2 = np.sort(rng.random(2) * cum[-1])
            a = min(int(np.searchsorted(cum, s1, side="right")) - 1, len(W) - 2)
            b = min(int(np.searchsorted(cum, s2, side="right")) - 1, len(W) - 2)
            pa = W[a] + (s1 - cum[a]) / max(seg[a], 1e-12) * (W[a + 1] - W[a])
            pb = W[b] + (s2 - cum[b]) / max(seg[b], 1e-12) * (W[b + 1] - W[b])
            gained = a != b and np.linalg.norm(pb - pa) < (s2 - s1) - least
        if not gained or not (
            checker.edge_free(pa, pb, resolution)
            and checker.edge_free(W[a], pa, resolution)
            and checker.edge_free(pb, W[b + 1], resolution)
        ):
            if k % 2 and gained:
                frac[W[i].tobytes()] = f / 2
            failed += 1
            continue
        failed = 0
        W = np.vstack([W[: a + 1], pa, pb, W[b + 1 :]])
    return _drop_collinear(checker, W, resolution)


def _drop_collinear(checker: CollisionChecker, W: NDArray, resolution: float) -> NDArray:
    """Drop waypoints that (nearly) lie on the segment of their neighbours, where that segment is
    free (it is then the same motion, give or take the tolerance).
    """
    out = [W[0]]
    for i in range(1, len(W) - 1):
        u, v = W[i] - out[-1], W[i + 1] - W[i]
        nu, nv = np.linalg.norm(u), np.linalg.norm(v)
        if nu < 1e-9 or (
            nv > 1e-9 and u @ v / (nu * nv) > 1 - 1e-9 and checker.edge_free(out[-1], W[i + 1], resolution)
        ):
            continue
        out.append(W[i])
    out.append(W[-1])
    return np.array(out)
