"""Detection of every instance in cluttered simulated scenes (touching, partly hidden objects), the score,
and the options file, against ground truth placed by hand."""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, rotation_error_deg, rpy_to_R, translation_error
from pickplace.vision.detect import DetectOptions, Detector


@pytest.fixture(scope="module")
def wc():
    from pickplace.workcell import load_workcell

    return load_workcell("ur5_table", check_home=False)


@pytest.fixture(scope="module")
def detector(wc):
    n = cv2.getNumThreads()
    cv2.setNumThreads(1)
    yield Detector(wc.stereo, wc.T_base_cam, wc)
    cv2.setNumThreads(n)


@pytest.fixture(scope="module")
def renderers(wc):
    from pickplace.sim.render import Renderer, RenderOptions

    ro = RenderOptions(noise_sigma=2.0)
    return ro, (Renderer(wc.stereo.left, ro.supersample), Renderer(wc.stereo.right, ro.supersample))


def _place(wc, name, x, y, yaw_deg, instance=0):
    from pickplace.sim.scene import PlacedObject

    s = wc.object(name)
    h = s.size[2] if s.shape == "box" else s.size[1]
    T = make_T(rpy_to_R([0, 0, np.radians(yaw_deg)]), [x, y, wc.table.z_top + h / 2])
    return PlacedObject(s.name, s.shape, tuple(s.size), s.color_bgr, T, s, instance)


def _render(wc, renderers, objects, seed=0):
    from pickplace.sim.scene import Scene, render_scene, visible_fractions

    ro, rends = renderers
    scene = Scene(tuple(objects), ())
    (left, il), (right, ir) = render_scene(wc, scene, wc.stereo, rends, ro, [seed], return_ids=True)
    vis = visible_fractions(wc, scene, wc.stereo, rends, (il, ir), ro)
    return left, right, [min(v) for v in vis]


def _match(dets, truth):
    """Found detections matched to the truth of the same name (nearest within 25 mm): {truth index: det}."""
    out = {}
    for j, p in enumerate(truth):
        best = [
            (translation_error(d.T_base_obj, p.T_base_obj), k)
            for k, d in enumerate(dets)
            if d.found and d.name == p.name
        ]
        if best and min(best)[0] < 0.025:
            out[j] = dets[min(best)[1]]
    return out


def test_touching_instances_each_found_with_its_pose(wc, detector, renderers):
    # three red boxes (two touching, 1 mm apart, side by side as the camera at +x sees them), two
    # touching cans, a green box alone
    objs = [
        _place(wc, "red_box", 0.40, -0.25, 0, 0),
        _place(wc, "red_box", 0.40, -0.25 + 0.061, 0, 1),
        _place(wc, "red_box", 0.56, -0.36, 35, 2),
        _place(wc, "blue_can", 0.50, -0.05, 0, 0),
        _place(wc, "blue_can", 0.50, -0.05 + 0.061, 0, 1),
        _place(wc, "green_box", 0.34, -0.36, -20, 0),
    ]
    left, right, vis = _render(wc, renderers, objs, seed=3)
    assert min(vis) > 0.85  # all well visible (touching, not hiding one another)
    dets = detector.detect(left, right)
    found = [d for d in dets if d.found]
    counts = {n: sum(d.name == n for d in found) for n in ("red_box", "blue_can", "green_box")}
    assert counts == {"red_box": 3, "blue_can": 2, "green_box": 1}, [d.reason for d in dets]
    assert sorted(d.instance for d in found if d.name == "red_box") == [0, 1, 2]
    m = _match(dets, objs)
    assert len(m) == len(objs)
    for j, d in m.items():
        # measured: 0.2-0.9 mm, 0.1-0.6 deg; bounds with margin
        assert translation_error(d.T_base_obj, objs[j].T_base_obj) < 0.002, d.name
        if d.method == "texture":
            assert rotation_error_deg(d.T_base_obj, objs[j].T_base_obj) < 1.0
            assert d.symmetry_deg is None  # the texture tells the half turns apart
        assert 0.8 < d.score <= 1.0
    # instances are numbered by base-frame x (then y)
    reds = sorted((d for d in found if d.name == "red_box"), key=lambda d: d.instance)
    keys = [(round(1000 * d.T_base_obj[0, 3]), round(1000 * d.T_base_obj[1, 3])) for d in reds]
    assert keys == sorted(keys)


def test_partly_hidden_can_and_box_are_found(wc, detector, renderers):
    # the camera looks from +x+y-ish down at the table: objects nearer the camera hide those behind
    T_cam_base = invert(wc.T_base_cam)
    objs = [
        _place(wc, "green_box", 0.46, -0.16, 10),
        _place(wc, "blue_can", 0.0, 0.0, 0),
        _place(wc, "red_box", 0.0, 0.0, 60),
    ]
    # put the can and the red box right behind the green box as seen from the camera
    c = wc.T_base_cam[:3, 3]
    g = objs[0].T_base_obj[:3, 3]
    away = (g[:2] - c[:2]) / np.linalg.norm(g[:2] - c[:2])
    side = np.array([-away[1], away[0]])
    for k, (d, s) in enumerate(((0.075, 0.018), (0.068, -0.055)), start=1):
        xy = g[:2] + d * away + s * side
        T = objs[k].T_base_obj.copy()
        T[:2, 3] = xy
        objs[k] = replace(objs[k], T_base_obj=T)
    left, right, vis = _render(wc, renderers, objs, seed=5)
    assert 0.6 <= vis[1] < 0.95 and 0.6 <= vis[2] < 0.95, vis  # partly hidden
    assert np.all(np.isfinite(T_cam_base))
    dets = detector.detect(left, right)
    m = _match(dets, objs)
    assert set(m) == {0, 1, 2}, [(d.name, d.reason) for d in dets if not d.found] + [
        (d.name, d.reason) for d in detector.rejected
    ]
    for j in (1, 2):
        d = m[j]
        assert translation_error(d.T_base_obj, objs[j].T_base_obj) < 0.003
        # the score says how much is seen: below a fully visible object's
        assert 0.3 < d.score < 0.95


def test_nothing_reported_on_an_empty_table(wc, detector, renderers):
    from pickplace.sim.scene import PlacedObject

    # the table with distractor boxes of other colours only
    dis = [
        PlacedObject("d0", "box", (0.05, 0.04, 0.05), (128, 128, 128), make_T(t=[0.45, -0.2, 0.025])),
        PlacedObject("d1", "box", (0.06, 0.05, 0.03), (30, 200, 220), make_T(t=[0.35, 0.0, 0.015])),
    ]
    ro, rends = renderers
    from pickplace.sim.scene import Scene, render_scene

    z = wc.table.z_top
    dis = [replace(d, T_base_obj=make_T(t=[*d.T_base_obj[:2, 3], z + d.size[2] / 2])) for d in dis]
    left, right = render_scene(wc, Scene((), tuple(dis)), wc.stereo, rends, ro, [9])
    dets = detector.detect(left, right)
    assert not any(d.found for d in dets)
    assert {d.name for d in dets} == {o.name for o in wc.objects} and all(d.reason for d in dets)


def test_score_drops_for_a_wrong_pose(wc, detector, renderers):
    from pickplace.vision.detect_textured import _crops
    from pickplace.vision.refine import IdealView, photometric_refine

    objs = [_place(wc, "red_box", 0.45, -0.15, 25)]
    left, right, _ = _render(wc, renderers, objs, seed=11)
    d = next(d for d in detector.detect(left, right) if d.name == "red_box")
    assert d.found and d.score > 0.85
    tm = detector.templates["red_box"]
    ctx = detector._textured
    views = (IdealView(ctx.imaps[0], left), IdealView(ctx.imaps[1], right))
    spec = wc.object("red_box")
    evaluate = replace(detector.options.refine, photo_iters=0)

    def score(T):
        crops, cams = _crops(ctx, tm, T, views, spec)
        return photometric_refine(tm, T, crops, cams, evaluate).score

    T_true = invert(wc.T_base_cam) @ objs[0].T_base_obj
    s_true = score(T_true)
    assert s_true > 0.85
    wrong = [
        score(T_true @ make_T(t=[0.003, 0.0, 0.0])),  # 3 mm off
        score(T_true @ make_T(rpy_to_R([0, 0, np.radians(5.0)]))),  # 5 deg off
        score(T_true @ make_T(rpy_to_R([0, 0, np.pi]))),  # the half turn
    ]
    # measured: 0.90 true; 0.23, 0.34, 0.03 wrong
    assert max(wrong) < 0.5 * s_true


def test_options_by_stage_from_a_mapping():
    o = DetectOptions.from_dict(
        {"checks": {"min_score": 0.5}, "textured": {"min_inliers": 15}, "max_instances": 4}
    )
    assert o.checks.min_score == 0.5 and o.textured.min_inliers == 15 and o.max_instances == 4
    assert o.refine == DetectOptions().refine
    assert DetectOptions.from_dict(o.to_dict()) == o
    with pytest.raises(InputError, match="unknown key `checks.min_scor`"):
        DetectOptions.from_dict({"checks": {"min_scor": 0.5}})
    with pytest.raises(InputError, match="`textured.min_inliers` must be"):
        DetectOptions.from_dict({"textured": {"min_inliers": "many"}})


def test_detect_stage_reads_an_options_file(wc, renderers, tmp_path):
    from pickplace.stages import detect_stage

    left, right, _ = _render(wc, renderers, [_place(wc, "red_box", 0.45, -0.15, 25)], seed=2)
    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    (tmp_path / "opt.yaml").write_text("checks: {min_score: 0.99}\ntextured: {min_inliers: 14}\n")
    res = detect_stage(
        tmp_path / "l.png",
        tmp_path / "r.png",
        tmp_path / "d.json",
        "ur5_table",
        objects=["red_box"],
        options=tmp_path / "opt.yaml",
    )
    # a score of 0.99 is more than a visible box gets (0.9-0.97): nothing reported, the reason given
    assert not any(d.found for d in res.result) and "score" in res.result[0].reason
    import json

    rep = json.loads((tmp_path / "d.report.json").read_text())
    assert rep["options"]["checks"]["min_score"] == 0.99 and rep["options"]["textured"]["min_inliers"] == 14
    (tmp_path / "bad.yaml").write_text("checks: {min_scor: 0.5}\n")
    with pytest.raises(InputError, match="bad.yaml: unknown key `checks.min_scor`"):
        detect_stage(
            tmp_path / "l.png",
            tmp_path / "r.png",
            tmp_path / "e.json",
            "ur5_table",
            options=tmp_path / "bad.yaml",
        )
