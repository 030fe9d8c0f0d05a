"""Template rectification bounds its output before allocating it (issue 14: --px-per-mm 1000 used 24 GB)."""

from __future__ import annotations

import resource

import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.vision.template import rectify_template

PHOTO = np.full((480, 640, 3), 120, np.uint8)
CORNERS = [[210.3, 95.8], [505.1, 130.2], [470.6, 330.9], [180.2, 300.4]]


def test_huge_resolution_refused_with_the_size_it_would_make():
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(InputError) as e:
        rectify_template(PHOTO, CORNERS, (0.07, 0.05), px_per_m=1000 * 1000.0)  # 1000 px/mm
    msg = str(e.value)
    assert msg.startswith("px_per_m 1e+06") and "70000x50000 px" in msg and "4096" in msg
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 200_000  # kB: nothing allocated


@pytest.mark.parametrize("px_per_m", [0.0, -5.0, float("nan"), float("inf")])
def test_resolution_must_be_positive_and_finite(px_per_m):
    with pytest.raises(InputError, match="px_per_m"):
        rectify_template(PHOTO, CORNERS, (0.07, 0.05), px_per_m=px_per_m)


def test_large_but_bounded_template_is_made():
    # 4000x2857 px (11.4 Mpx): under both bounds
    r = rectify_template(PHOTO, CORNERS, (0.07, 0.05), px_per_m=4000 / 0.07)
    assert r.image.shape[:2] == (2857, 4000)
    with pytest.raises(InputError, match="4200x3000 px"):
        rectify_template(PHOTO, CORNERS, (0.07, 0.05), px_per_m=60_000.0)
