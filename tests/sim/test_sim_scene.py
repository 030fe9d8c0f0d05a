"""simulate_scene: placements on the table, masks against projected silhouettes, distractors, determinism."""

from __future__ import annotations

import cv2
import numpy as np

from pickplace.geometry import invert
from pickplace.io import read_yaml
from pickplace.sim.common import scaled_rig
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import SceneSimOptions, render_scene, sample_scene, simulate_scene

QUIET = RenderOptions(noise_sigma=0.0)


def _surface_points(shape, size):
    if shape == "box":
        g = np.linspace(-0.5, 0.5, 21)
        A, B = np.meshgrid(g, g)
        pts = []
        for ax in range(3):
            for sgn in (-0.5, 0.5):
                f = np.zeros((A.size, 3))
                o = [k for k in range(3) if k != ax]
                f[:, o[0]], f[:, o[1]], f[:, ax] = A.ravel(), B.ravel(), sgn
                pts.append(f * size)
        return np.vstack(pts)
    r, h = size
    ang = np.linspace(0, 2 * np.pi, 360, endpoint=False)
    ring = np.column_stack([r * np.cos(ang), r * np.sin(ang), np.zeros_like(ang)])
    return np.vstack([ring + [0, 0, z] for z in np.linspace(-h / 2, h / 2, 11)])


def _silhouette(cam, T_cam_obj, shape, size):
    p = _surface_points(shape, size) @ T_cam_obj[:3, :3].T + T_cam_obj[:3, 3]
    hull = cv2.convexHull(cam.project(p).astype(np.float32)).reshape(-1, 2)
    # fillPoly fills every pixel the polygon touches (~0.5 px too wide): fill 8x finer, average down
    w, h = cam.image_size
    m = np.zeros((8 * h, 8 * w), np.uint8)
    cv2.fillPoly(m, [np.rint(((hull + 0.5) * 8 - 0.5) * 16).astype(np.int32)], 255, cv2.LINE_8, 4)
    return cv2.resize(m, (w, h), interpolation=cv2.INTER_AREA) > 127


def test_placements_on_table(ur5_table):
    t = ur5_table.table
    for seed in range(5):
        sc = sample_scene(ur5_table, np.random.default_rng(seed), SceneSimOptions(n_distractors=4))
        things = list(sc.objects) + list(sc.distractors)
        assert [o.name for o in sc.objects] == [o.name for o in ur5_table.objects]
        for o in things:
            x, y, z = o.T_base_obj[:3, 3]
            r = np.hypot(*o.size[:2]) / 2 if o.shape == "box" else o.size[0]
            h = o.size[2] if o.shape == "box" else o.size[1]
            assert t.x_range[0] + r <= x <= t.x_range[1] - r and t.y_range[0] + r <= y <= t.y_range[1] - r
            assert abs(z - (t.z_top + h / 2)) < 1e-12 and abs(o.T_base_obj[2, 2] - 1) < 1e-12
        for i, a in enumerate(things):
            for b in things[i + 1 :]:
                ra = np.hypot(*a.size[:2]) / 2 if a.shape == "box" else a.size[0]
                rb = np.hypot(*b.size[:2]) / 2 if b.shape == "box" else b.size[0]
                assert np.linalg.norm(a.T_base_obj[:2, 3] - b.T_base_obj[:2, 3]) >= ra + rb


def test_masks_match_projected_silhouettes(ur5_table):
    wc = ur5_table
    rig = scaled_rig(wc.stereo, 0.5)
    rends = (Renderer(rig.left), Renderer(rig.right))
    T_cam_base = invert(wc.T_base_cam)
    ious, hsv_ious = [], []
    for seed in range(3):
        sc = sample_scene(wc, np.random.default_rng(seed), SceneSimOptions(n_distractors=2))
        (img, ids), _ = render_scene(wc, sc, rig, rends, QUIET, [seed], return_ids=True)
        things = list(sc.objects) + list(sc.distractors)
        sils = [_silhouette(rig.left, T_cam_base @ o.T_base_obj, o.shape, o.size) for o in things]
        for k, o in enumerate(sc.objects):
            if any((sils[k] & s).any() for j, s in enumerate(sils) if j != k):
                continue  # overlaps another object in the image: occlusion makes the masks differ
            m = ids == k + 1
            ious.append((m & sils[k]).sum() / (m | sils[k]).sum())
            if o.spec.texture is None:  # plain colour: the HSV range of the object finds it too
                hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
                c = cv2.inRange(hsv, o.spec.hsv_lower, o.spec.hsv_upper) > 0
                hsv_ious.append((c & sils[k]).sum() / (c | sils[k]).sum())
    # measured: id-mask IoU 0.98-0.996, HSV-mask IoU 0.97 at half size (objects ~35 px across)
    assert len(ious) >= 5 and min(ious) > 0.95, ious
    assert hsv_ious and min(hsv_ious) > 0.9, hsv_ious


def test_distractors_match_no_object(ur5_table):
    wc = ur5_table
    rig = scaled_rig(wc.stereo, 0.5)
    rends = (Renderer(rig.left), Renderer(rig.right))
    sc = sample_scene(wc, np.random.default_rng(7), SceneSimOptions(n_distractors=6))
    (img, ids), _ = render_scene(wc, sc, rig, rends, RenderOptions(), [7], return_ids=True)
    hsv = cv2.cvtColor(img, cv2.COLOR_BGR2HSV)
    n = len(sc.objects)
    for k in range(len(sc.distractors)):
        m = ids == n + 1 + k
        if m.sum() < 50:
            continue
        for o in wc.objects:
            lo, hi = o.hsv_lower, o.hsv_upper
            if lo[0] > hi[0]:  # red wraps through 0
                hit = cv2.inRange(hsv, lo, (179, *hi[1:])) | cv2.inRange(hsv, (0, *lo[1:]), hi)
            else:
                hit = cv2.inRange(hsv, lo, hi)
            assert (hit[m] > 0).mean() < 0.02, (k, o.name)


def test_simulate_scene_files_and_determinism(ur5_table, tmp_path):
    opt = SceneSimOptions(image_scale=0.25, objects=("red_box", "blue_can"), n_distractors=1)
    a = simulate_scene(ur5_table, 5, tmp_path / "a", opt)
    b = simulate_scene(ur5_table, 5, tmp_path / "b", opt)
    c = simulate_scene(ur5_table, 6, tmp_path / "c", opt)
    assert (a / "left.png").read_bytes() == (b / "left.png").read_bytes()
    assert (a / "right.png").read_bytes() != (c / "right.png").read_bytes()
    gt = read_yaml(a / "ground_truth.yaml")
    assert [o["name"] for o in gt["objects"]] == ["red_box", "blue_can"] and len(gt["distractors"]) == 1
    assert np.array(gt["objects"][0]["T_base_obj"]).shape == (4, 4)
    assert np.allclose(gt["T_base_cam"], ur5_table.T_base_cam)
    assert gt["left"]["image_size"] == [320, 180] and len(gt["right"]["D"]) == 5
    img = cv2.imread(str(a / "left.png"), cv2.IMREAD_UNCHANGED)
    assert img.shape == (180, 320, 3)
    assert all(min(o["pixels"]) > 20 for o in gt["objects"])
