"""Time parameterisation of joint paths: synchronised trapezoidal velocity profiles per segment.

Every straight joint-space segment between two waypoints is run with a trapezoidal (or triangular)
profile of the path parameter, scaled so that no joint exceeds its velocity or acceleration limit; the
robot stops at each waypoint (simple, and exact on the straight segments the collision check covered).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["segment_duration", "time_parameterize"]


def segment_duration(dq: NDArray, vmax: NDArray, amax: NDArray) -> tuple[float, float, float]:
    """Duration ``T``, cruise speed ``s_dot`` and acceleration ``s_ddot`` of the path parameter
    s in [0, 1] for the straight segment ``dq`` (nq,) under per-joint limits.
    """
    a = np.abs(dq)
    if not np.any(a > 0):
        return 0.0, 0.0, 0.0
    nz = a > 0
    v = float(np.min(vmax[nz] / a[nz]))  # ds/dt limit
    acc = float(np.min(amax[nz] / a[nz]))  # d2s/dt2 limit
    if v * v / acc >= 1.0:  # triangular: never reaches cruise speed
        t_a = np.sqrt(1.0 / acc)
        return 2 * t_a, acc * t_a, acc
    return 1.0 / v + v / acc, v, acc


def _s_of_t(t: NDArray, T: float, v: float, acc: float) -> NDArray:
    t_a = v / acc
    s = np.empty_like(t)
    up, down = t < t_a, t > T - t_a
    mid = ~up & ~down
    s[up] = 0.5 * acc * t[up] ** 2
    s[mid] = 0.5 * acc * t_a**2 + v * (t[mid] - t_a)
    s[down] = 1.0 - 0.5 * acc * (T - t[down]) ** 2
    return np.clip(s, 0.0, 1.0)


def time_parameterize(
    waypoints: ArrayLike, vmax: ArrayLike, amax: ArrayLike, dt: float = 0.01
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """Sample a path (M, nq) in time under joint velocity ``vmax`` and acceleration ``amax`` (nq,).

    Returns
    -------
    t : ndarray, shape (K,)
        Sample times (s), period ``dt``, plus the exact end time.
    q : ndarray, shape (K, nq)
    duration : float
    """
    W = np.atleast_2d(np.asarray(waypoints, float))
    vmax, amax = np.asarray(vmax, float), np.asarray(amax, float)
    segs = []
    total = 0.0
    for i in range(len(W) - 1):
        T, v, acc = segment_duration(W[i + 1] - W[i], vmax, amax)
        segs.append((total, T, v, acc))
        total += T
    t = np.arange(0.0, total, dt)
    t = np.append(t, total) if (len(t) == 0 or t[-1] < total - 1e-12) else t
    q = np.repeat(W[:1], len(t), axis=0)
    for i, (t0, T, v, acc) in enumerate(segs):
        if T <= 0:
            continue
        sel = (t >= t0) & (t <= t0 + T)
        s = _s_of_t(t[sel] - t0, T, v, acc)
        q[sel] = W[i] + s[:, None] * (W[i + 1] - W[i])
    return t, q, total
