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
