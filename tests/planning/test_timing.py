"""Time parameterisation: limits kept along the samples, every waypoint passed at rest, exact durations.

The checks use only the samples (finite differences) and hand-computed trapezoids, not the module's
own segment arithmetic. A finite difference over a step is the mean velocity over it, and a second
divided difference is a weighted mean of the acceleration, so neither can exceed a limit that the
continuous trajectory keeps.
"""

import numpy as np
import pytest

from pickplace.planning.timing import time_parameterize

DT = 0.002


def _random_path(seed: int, n: int = 6, nq: int = 6):
    rng = np.random.default_rng(seed)
    W = np.cumsum(rng.uniform(-1.0, 1.0, size=(n, nq)), axis=0)
    W[2, 3] = W[1, 3]  # one joint at rest on a segment
    W = np.insert(W, 4, W[3], axis=0)  # a repeated waypoint: a zero-length segment
    vmax = rng.uniform(0.5, 3.0, nq)
    amax = rng.uniform(1.0, 6.0, nq)
    return W, vmax, amax


def _derivatives(t, q):
    h = np.diff(t)
    keep = np.append(True, h > 1e-6)  # an end time within 1 us of the last sample adds only round-off
    t, q = t[keep], q[keep]
    h = np.diff(t)
    v = np.diff(q, axis=0) / h[:, None]
    a = 2 * np.diff(v, axis=0) / (h[:-1] + h[1:])[:, None]
    return h, v, a


@pytest.mark.parametrize("seed", range(5))
def test_limits_hold_and_times_increase(seed):
    W, vmax, amax = _random_path(seed)
    t, q, dur = time_parameterize(W, vmax, amax, DT)
    assert t[0] == 0.0 and t[-1] == pytest.approx(dur, abs=1e-12) and dur > 0
    assert np.all(np.diff(t) > 0) and np.diff(t).max() <= DT + 1e-12
    assert q.shape == (len(t), W.shape[1])
    _, v, a = _derivatives(t, q)
    assert np.all(np.abs(v) <= vmax * (1 + 1e-9)), np.abs(v / vmax).max()
    assert np.all(np.abs(a) <= amax * (1 + 1e-6)), np.abs(a / amax).max()
    # every segment ramps at the limit of its pacing joint: the limit is reached, not just kept
    assert np.abs(a / amax).max() > 0.98


@pytest.mark.parametrize("seed", range(5))
def test_every_waypoint_passed_in_order_and_at_rest(seed):
    W, vmax, amax = _random_path(seed)
    t, q, _ = time_parameterize(W, vmax, amax, DT)
    np.testing.assert_allclose(q[0], W[0], atol=1e-12)
    np.testing.assert_allclose(q[-1], W[-1], atol=1e-12)
    # at rest at a waypoint, the nearest sample is within 1/2 amax dt^2 of it (per joint)
    near = 0.5 * amax.max() * DT**2 + 1e-12
    hit = []
    for w in W:
        err = np.abs(q - w).max(axis=1)
        hit.append(int(np.argmin(err)))
        assert err[hit[-1]] <= near, (w, err.min())
    assert hit == sorted(hit) and hit[0] == 0 and hit[-1] == len(t) - 1
    # start and end at rest: the first and last steps move at most 1/2 amax h^2
    h = np.diff(t)
    assert np.all(np.abs(q[1] - q[0]) <= 0.5 * amax * h[0] ** 2 + 1e-12)
    assert np.all(np.abs(q[-1] - q[-2]) <= 0.5 * amax * h[-1] ** 2 + 1e-12)


def test_samples_stay_on_the_straight_segments():
    W, vmax, amax = _random_path(7)
    t, q, _ = time_parameterize(W, vmax, amax, DT)
    # each sample lies on some segment W[i] -> W[i + 1], at a parameter in [0, 1]
    for x in q[:: max(1, len(q) // 400)]:
        dist = []
        for a, b in zip(W[:-1], W[1:], strict=True):
            d = b - a
            s = 0.0 if not d.any() else float(np.clip((x - a) @ d / (d @ d), 0.0, 1.0))
            dist.append(np.abs(a + s * d - x).max())
        assert min(dist) < 1e-9


# hand-computed trapezoids of one segment (joint 0 sets the pace, joint 1 follows on the line)
# - 1 rad at vmax 0.5 rad/s, amax 1 rad/s^2: ramps of 0.5 s cover 0.125 rad each, the 0.75 rad
#   between them takes 1.5 s at 0.5 rad/s: 2.5 s; at t = 0.5 s, q = 0.125; at 1.25 s, q = 0.5
# - 0.1 rad, same limits: 0.1 < vmax^2 / amax = 0.25, a triangle: 2 sqrt(0.1 / 1) = 0.63246 s,
#   the midpoint 0.05 rad at sqrt(0.1) s
CASES = [
    (1.0, 2.5, [(0.5, 0.125), (1.25, 0.5), (2.0, 0.875)]),
    (0.1, 2 * np.sqrt(0.1), [(np.sqrt(0.1), 0.05)]),
]


@pytest.mark.parametrize("dq,duration,points", CASES, ids=["trapezoid", "triangle"])
def test_one_segment_by_hand(dq, duration, points):
    W = np.array([[0.0, 0.0], [dq, -dq / 2]])
    vmax, amax = np.array([0.5, 0.5]), np.array([1.0, 1.0])
    t, q, dur = time_parameterize(W, vmax, amax, 0.001)
    assert dur == pytest.approx(duration, rel=1e-12)
    for ti, qi in points:
        k = int(np.argmin(np.abs(t - ti)))
        assert abs(t[k] - ti) <= 0.0005
        # within half a sample of the time, at most vmax * 0.5 ms away
        assert q[k, 0] == pytest.approx(qi, abs=0.5 * 0.0005 + 1e-12)
    np.testing.assert_allclose(q[:, 1], -q[:, 0] / 2, atol=1e-12)  # synchronised: one straight line
    _, v, a = _derivatives(t, q)
    peak = min(0.5, np.sqrt(1.0 * dq))  # cruise at vmax, or the top of the triangle
    assert np.abs(v[:, 0]).max() == pytest.approx(peak, abs=1e-3) and np.abs(v).max() <= 0.5 + 1e-9
    assert np.abs(a[:, 0]).max() == pytest.approx(1.0, abs=1e-6) and np.abs(a).max() <= 1.0 + 1e-6


def test_two_segments_stop_between():
    # 1 rad out and back: two 2.5 s trapezoids, at rest at 1 rad at t = 2.5 s
    W = np.array([[0.0], [1.0], [0.0]])
    t, q, dur = time_parameterize(W, [0.5], [1.0], 0.01)
    assert dur == pytest.approx(5.0, rel=1e-12)
    k = int(np.argmin(np.abs(t - 2.5)))
    assert t[k] == pytest.approx(2.5, abs=1e-9) and q[k, 0] == pytest.approx(1.0, abs=1e-12)
    assert q[:, 0].max() == pytest.approx(1.0, abs=1e-12)


def test_single_waypoint_and_no_motion():
    t, q, dur = time_parameterize([[0.1, 0.2]], [1.0, 1.0], [1.0, 1.0])
    assert dur == 0.0 and t.tolist() == [0.0] and q.tolist() == [[0.1, 0.2]]
    t, q, dur = time_parameterize([[0.1, 0.2], [0.1, 0.2]], [1.0, 1.0], [1.0, 1.0])
    assert dur == 0.0 and np.all(q == [0.1, 0.2])
