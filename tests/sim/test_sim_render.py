"""Renderer: geometry consistent with cv2.projectPoints, anti-aliased edges, textures, determinism."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pickplace.camera import Camera
from pickplace.geometry import make_T, rotvec_to_R
from pickplace.sim.render import BoardPrim, BoxPrim, CylinderPrim, Renderer, RenderOptions

UR5_D = [-0.12, 0.09, 0.0004, -0.0003, -0.02]
FLAT = RenderOptions(noise_sigma=0.0, ambient=1.0, diffuse=0.0)


def test_distortion_map_matches_projectpoints():
    cam = Camera.from_intrinsics(1100, 1100, 642, 358, UR5_D, (1280, 720)).scaled(0.5)
    r = Renderer(cam, 2)
    mx, my = r._map_float
    vv, uu = np.mgrid[0 : mx.shape[0] : 7, 0 : mx.shape[1] : 9]
    y = (my[vv, uu] - r.K1[1, 2]) / r.K1[1, 1]
    x = (mx[vv, uu] - r.K1[0, 2] - r.K1[0, 1] * y) / r.K1[0, 0]
    uv = cam.project(np.column_stack([x.ravel(), y.ravel(), np.ones(x.size)]))
    err = np.abs(uv - np.column_stack([uu.ravel(), vv.ravel()]))
    # float32 maps: ~1e-4 px; the geometry itself is exact
    assert err.max() < 2e-3


@pytest.mark.parametrize("s", [1, 2])
def test_edges_at_projected_positions(s):
    # fronto-parallel board, no distortion: the area-weighted edge position of every square edge in a
    # row equals its projection (no averaging over a slanted edge can hide a bias here)
    cam = Camera.from_intrinsics(900, 900, 320.3, 240.1, image_size=(640, 480))
    r = Renderer(cam, s)
    T = make_T(np.eye(3), [-0.0537, -0.031, 0.6])
    prim = BoardPrim(T, 8, 5, 0.02, 0.02, black_bgr=(0, 0, 0), white_bgr=(200, 200, 200))
    img = (
        r.render(
            [prim],
            np.eye(4),
            RenderOptions(noise_sigma=0, gray=True, ambient=1.0, diffuse=0.0, supersample=s),
        ).astype(float)
        / 200.0
    )
    v = int(round(240.1 + 900 * (-0.031 + 0.01) / 0.6))  # a row through the middle of square row 0
    errs = []
    for k in range(0, 8):
        ue = 320.3 + 900 * (-0.0537 + 0.02 * k) / 0.6
        a = int(ue) - 5
        seg = img[v, a : a + 11]
        left_black = seg[0] < 0.5
        est = a - 0.5 + np.sum(1 - seg if left_black else seg)  # count of pixels on the left side
        errs.append(est - ue)
    assert np.max(np.abs(errs)) < 0.01, errs


def test_textured_face_matches_homography():
    # distortion-free camera looking down at a box; the top face equals the texture warped by the
    # ground-truth homography K [r1 r2 t] A (A: texture pixel -> face coordinates)
    cam = Camera.from_intrinsics(800, 800, 319.5, 239.5, image_size=(640, 480))
    rng = np.random.default_rng(3)
    tex = cv2.GaussianBlur(rng.integers(0, 256, (120, 160, 3), dtype=np.uint8), (0, 0), 2.0)
    tex = cv2.normalize(tex, None, 0, 255, cv2.NORM_MINMAX)
    size = (0.16, 0.12, 0.05)
    T_cam_obj = make_T(rotvec_to_R([np.pi, 0, 0]) @ rotvec_to_R([0.25, -0.15, 0.6]), [0.01, -0.02, 0.55])
    box = BoxPrim(T_cam_obj, size, (50, 60, 70), tex, (0.16, 0.12))
    img = Renderer(cam, 2).render([box], np.eye(4), FLAT)
    Ht, Wt = tex.shape[:2]
    # texture pixel (c, r) -> object (x, y, z_top): x = ((c+.5)/W - .5) sx, y = -((r+.5)/H - .5) sy
    A = np.array(
        [
            [size[0] / Wt, 0, -size[0] / 2 + 0.5 * size[0] / Wt],
            [0, -size[1] / Ht, size[1] / 2 - 0.5 * size[1] / Ht],
            [0, 0, 1.0],
        ]
    )
    top = T_cam_obj @ make_T(np.eye(3), [0, 0, size[2] / 2])
    H = cam.K @ np.column_stack([top[:3, 0], top[:3, 1], top[:3, 3]]) @ A
    warped = cv2.warpPerspective(tex, H, (640, 480), flags=cv2.INTER_LINEAR)
    mask = cv2.warpPerspective(np.full((Ht, Wt), 255, np.uint8), H, (640, 480), flags=cv2.INTER_NEAREST)
    mask = cv2.erode(mask, np.ones((7, 7), np.uint8)) > 0
    assert mask.sum() > 20000
    diff = np.abs(img.astype(float) - warped.astype(float))[mask]
    assert np.median(diff) < 2.0 and np.mean(diff) < 3.0, (np.median(diff), np.mean(diff))


def test_cylinder_silhouette_and_ids():
    cam = Camera.from_intrinsics(700, 700, 320, 240, UR5_D, (640, 480))
    T = make_T(rotvec_to_R([2.2, 0.3, 0.1]), [0.02, 0.01, 0.6])
    cyl = CylinderPrim(T, 0.04, 0.12, (200, 90, 20), ident=7)
    img, ids = Renderer(cam, 2).render([cyl], np.eye(4), FLAT, return_ids=True)
    ang = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    ring = np.column_stack([0.04 * np.cos(ang), 0.04 * np.sin(ang), np.zeros_like(ang)])
    pts = np.vstack([ring + [0, 0, z] for z in np.linspace(-0.06, 0.06, 25)])
    uv = cam.project(pts @ T[:3, :3].T + T[:3, 3])
    hull = cv2.convexHull(uv.astype(np.float32))
    sil = np.zeros((480, 640), np.uint8)
    cv2.fillPoly(sil, [np.rint(hull.reshape(-1, 2) * 16).astype(np.int32)], 1, cv2.LINE_8, 4)
    m = ids == 7
    iou = (m & (sil > 0)).sum() / (m | (sil > 0)).sum()
    assert iou > 0.98, iou
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    colour = cv2.inRange(hsv, (100, 150, 60), (120, 255, 255)) > 0
    assert (colour & m).sum() / (colour | m).sum() > 0.97


def test_occlusion_and_determinism():
    cam = Camera.from_intrinsics(600, 600, 160, 120, image_size=(320, 240))
    near = BoxPrim(make_T(np.eye(3), [0, 0, 0.5]), (0.05, 0.05, 0.05), (0, 0, 255), ident=1)
    far = BoxPrim(make_T(np.eye(3), [0.01, 0, 0.8]), (0.2, 0.2, 0.05), (255, 0, 0), ident=2)
    r = Renderer(cam, 2)
    opt = RenderOptions(noise_sigma=3.0, vignetting=0.2, blur_sigma=0.5)
    for order in ([near, far], [far, near]):
        img, ids = r.render(order, np.eye(4), opt, np.random.default_rng(5), return_ids=True)
        assert ids[120, 160] == 1 and ids[120, 110] == 2 and ids[120, 20] == 0
        assert img[120, 160, 2] > 100 and img[120, 160, 0] < 40
    a = r.render([near, far], np.eye(4), opt, np.random.default_rng(5))
    b = r.render([near, far], np.eye(4), opt, np.random.default_rng(5))
    c = r.render([near, far], np.eye(4), opt, np.random.default_rng(6))
    assert np.array_equal(a, b) and not np.array_equal(a, c)
