"""The viewer in a real headless browser: Debian's Chromium (installed here with apt where missing, the test
skipped with the reason where it cannot be) loads the page of a scene served on a free loopback port, and
the screenshot shows the robot, the obstacles and the tool path in their colours where they project.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from pickplace.view import VIEW_FOV_RAD
from view._view_inputs import write_inputs

W, H = 1280, 800
NOTES = Path("/tmp/notes")


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, ur5_table):
    return write_inputs(tmp_path_factory.mktemp("view"), ur5_table)


@pytest.fixture(scope="module")
def scene(inputs):
    from pickplace.stages import view_stage

    return view_stage("ur5_table", **inputs).result


def _hsv(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hue (deg), saturation and value (0..1) of an (H, W, 3) uint8 image."""
    c = rgb.astype(float) / 255
    mx, mn = c.max(axis=2), c.min(axis=2)
    d = np.where(mx > mn, mx - mn, 1.0)
    r, g, b = c[..., 0], c[..., 1], c[..., 2]
    h = np.where(mx == r, (g - b) / d % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4)) * 60
    return h, np.where(mx > 0, (mx - mn) / np.where(mx > 0, mx, 1), 0), mx


def _masks(rgb: np.ndarray) -> dict[str, np.ndarray]:
    """Pixels of each kind's colour (robot orange, obstacle steel blue, path magenta), shading allowed."""
    h, s, v = _hsv(rgb)
    return {
        "robot": (h > 15) & (h < 45) & (s > 0.5) & (v > 0.3),
        "obstacle": (h > 205) & (h < 235) & (s > 0.35) & (v > 0.15),
        "path": (h > 285) & (h < 315) & (s > 0.5) & (v > 0.4),
    }


def _project(scene, p: np.ndarray) -> np.ndarray:
    """Pixel coordinates (N, 2) of base-frame points (N, 3) in the page's initial view (z up, the scene's
    eye and target, vertical field of view VIEW_FOV_RAD, the canvas filling the window).
    """
    fwd = scene.target - scene.eye
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, [0, 0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    d = np.asarray(p, float) - scene.eye
    f = (H / 2) / np.tan(VIEW_FOV_RAD / 2)
    z = d @ fwd
    return np.c_[W / 2 + f * (d @ right) / z, H / 2 - f * (d @ up) / z]


def _box_mask(uv: np.ndarray, pad: int) -> np.ndarray:
    m = np.zeros((H, W), bool)
    (x0, y0), (x1, y1) = np.floor(uv.min(0)).astype(int) - pad, np.ceil(uv.max(0)).astype(int) + pad
    m[max(y0, 0) : max(y1, 0), max(x0, 0) : max(x1, 0)] = True
    return m


def _near_mask(uv: np.ndarray, radius: int) -> np.ndarray:
    m = np.zeros((H, W), bool)
    for u, v in np.round(uv).astype(int):
        m[max(v - radius, 0) : v + radius + 1, max(u - radius, 0) : u + radius + 1] = True
    return m


def _hull_mask(uv: np.ndarray) -> np.ndarray:
    """Pixels inside the convex hull of projected points: a box's exact silhouette."""
    from matplotlib.path import Path as Polygon
    from scipy.spatial import ConvexHull

    poly = Polygon(uv[ConvexHull(uv).vertices])
    yy, xx = np.mgrid[0:H, 0:W]
    return poly.contains_points(np.c_[xx.ravel() + 0.5, yy.ravel() + 0.5]).reshape(H, W)


def _regions(scene) -> dict[str, np.ndarray]:
    robot = np.vstack([m.points_base() for m in scene.of_kind("robot")])
    table = [m for m in scene.of_kind("obstacle") if m.name == "/obstacles/table"][0].points_base()
    path = scene.animation.tool_path
    dense = np.vstack([np.linspace(a, b, 5) for a, b in zip(path[:-1], path[1:], strict=True)])
    return {
        "robot": _box_mask(_project(scene, robot), 8),
        "obstacle": _hull_mask(_project(scene, table)),
        "path": _near_mask(_project(scene, dense), 10),
    }


def _drawn(rgb: np.ndarray, regions: dict[str, np.ndarray]) -> dict[str, tuple[int, float]]:
    """Per kind: pixels of its colour inside its projected region, and a share: of all the pixels of its
    colour that lie there (robot, path: nothing else has their colour), of the region that has its colour
    (the table top, under the robot, bins and objects on it).
    """
    out = {}
    for k, m in _masks(rgb).items():
        inside = int((m & regions[k]).sum())
        whole = regions[k].sum() if k == "obstacle" else m.sum()
        out[k] = (inside, inside / max(int(whole), 1))
    return out


def _ok(d: dict[str, tuple[int, float]]) -> bool:
    need = {"robot": (1500, 0.9), "obstacle": (20000, 0.7), "path": (60, 0.9)}
    return all(d[k][0] >= n and d[k][1] > share for k, (n, share) in need.items())


@pytest.fixture(scope="module")
def chromium():
    pytest.importorskip("viser", reason="the viewer's extra is not installed: pip install 'pickplace[view]'")
    from view.browser_driver import find_chromium

    path, why = find_chromium()
    if path is None:
        pytest.skip(why)
    return path


def test_page_shows_robot_obstacles_and_path(scene, chromium):
    from pickplace.view import start_view_server
    from view.browser_driver import Browser

    regions = _regions(scene)
    assert all(r.sum() > 0 for r in regions.values())  # each kind projects into the window
    view = start_view_server(scene, "127.0.0.1", 0)
    browser = None
    try:
        t0 = time.monotonic()
        browser = Browser(chromium, view.url + "/", W, H)
        png, rgb, held = browser.wait_for(lambda im: _ok(_drawn(im, regions)), timeout=120)
        took = time.monotonic() - t0
        print(f"drawn after {took:.1f} s: {_drawn(rgb, regions)}")
    finally:
        if browser is not None:
            browser.close()
        view.stop()
    try:
        NOTES.mkdir(parents=True, exist_ok=True)
        (NOTES / "view_screenshot.png").write_bytes(png)
    except OSError:
        pass  # the copy for the notes is a courtesy; the check below is the test
    d = _drawn(rgb, regions)
    assert held, f"after {took:.0f} s: {d} (pixels inside each kind's projection, share of its colour there)"
    # the check is not satisfied by any page: a blank one, or this one mirrored, fail it
    assert not _ok(_drawn(np.full_like(rgb, 255), regions))
    assert not _ok(_drawn(rgb[:, ::-1].copy(), regions))
