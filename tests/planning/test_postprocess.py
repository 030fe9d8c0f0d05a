"""Path shortcutting keeps every segment of its output checked."""

import numpy as np

from pickplace.planning.collision import interpolate_edge
from pickplace.planning.postprocess import shortcut_path


class SampledChecker:
    """An edge is free when none of its samples (``interpolate_edge``) falls in a ball: a part of a
    free segment may then be blocked, as with any check at a finite resolution."""

    def __init__(self, balls):
        self.balls = [(np.asarray(c, float), r) for c, r in balls]

    def edge_free(self, q1, q2, resolution):
        Q = interpolate_edge(q1, q2, resolution)
        return all(np.all(np.linalg.norm(Q - c, axis=1) > r) for c, r in self.balls)


def test_shortcut_output_has_only_checked_segments():
    # a graze at x = 0.55 between the 0.1-spaced samples of the first segment, and a ball inside the
    # corner so that only cuts from x >= 0.6 to the second segment shorten the path
    chk = SampledChecker([([0.55, 0.0], 0.02), ([0.4, 0.6], 0.55)])
    W = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    assert chk.edge_free(W[0], W[1], 0.1) and chk.edge_free(W[1], W[2], 0.1)
    assert not chk.edge_free(W[0], W[2], 0.1) and not chk.edge_free(W[0], [0.65, 0.0], 0.1)
    shortened = 0
    for seed in range(10):
        out = shortcut_path(chk, W, 0.1, 100, np.random.default_rng(seed))
        assert np.allclose(out[0], W[0]) and np.allclose(out[-1], W[-1])
        assert all(chk.edge_free(a, b, 0.1) for a, b in zip(out[:-1], out[1:], strict=True)), seed
        shortened += len(out) > len(W)
    assert shortened >= 5  # corner cuts were made


class CountingChecker(SampledChecker):
    def __init__(self, balls):
        super().__init__(balls)
        self.calls = 0

    def edge_free(self, q1, q2, resolution):
        self.calls += 1
        return super().edge_free(q1, q2, resolution)


def test_simplify_keeps_only_checked_segments():
    """The graze between samples of the first segment (see above): a cut that starts on it must have
    its piece of that segment checked, and simplify_path's output has only checked segments."""
    from pickplace.planning.postprocess import simplify_path

    chk = SampledChecker([([0.55, 0.0], 0.02), ([0.4, 0.6], 0.55)])
    W = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    for seed in range(10):
        out = simplify_path(chk, W, 0.1, np.random.default_rng(seed))
        assert np.allclose(out[0], W[0]) and np.allclose(out[-1], W[-1])
        assert all(chk.edge_free(a, b, 0.1) for a, b in zip(out[:-1], out[1:], strict=True)), seed


def test_simplify_around_a_disk_comes_near_the_shortest_path_with_few_checks():
    """From (-1, 0) to (1, 0) past a disk of radius 0.3 at the origin, starting from a detour of
    length 4: the shortest path (two tangents and an arc) is 2.091; the simplified one is within 12 %
    of it at the median over seeds (20 % at worst), never longer than the input, in a bounded number
    of checks, and the same for the same seed. Without the disk it is the straight segment."""
    from pickplace.planning.postprocess import path_length, simplify_path

    r, d = 0.3, 1.0
    best = 2 * np.sqrt(d * d - r * r) + r * (np.pi - 2 * np.arccos(r / d))
    W = np.array([[-1.0, 0.0], [-1.0, 1.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]])
    ratios = []
    for seed in range(20):
        chk = CountingChecker([([0.0, 0.0], r)])
        out = simplify_path(chk, W, 0.005, np.random.default_rng(seed))
        assert all(chk.edge_free(a, b, 0.005) for a, b in zip(out[:-1], out[1:], strict=True))
        n = len(W)
        assert chk.calls - (len(out) - 1) <= n * (n - 1) // 2 + 3 * 8 + n  # vertices, tries, collinear
        ratios.append(path_length(out) / best)
        again = simplify_path(SampledChecker([([0.0, 0.0], r)]), W, 0.005, np.random.default_rng(seed))
        assert np.array_equal(out, again)
    assert min(ratios) >= 1.0 - 1e-9  # nothing beats the shortest path (the check is honest)
    assert np.median(ratios) <= 1.12 and max(ratios) <= 1.2, np.round(ratios, 3)
    free = simplify_path(SampledChecker([]), W, 0.005, np.random.default_rng(0))
    assert free.shape == (2, 2) and np.allclose(free, [[-1.0, 0.0], [1.0, 0.0]])
