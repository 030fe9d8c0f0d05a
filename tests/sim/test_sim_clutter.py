"""Cluttered scenes: instances, touching footprints, visible fractions against a brute-force count, the
easy preset against the scenes made before the presets existed.
"""

from __future__ import annotations

import hashlib

import cv2
import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.geometry import invert
from pickplace.io import read_yaml
from pickplace.sim.clutter import footprint
from pickplace.sim.common import scaled_rig
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.robot_render import ROBOT_IDENT
from pickplace.sim.scene import (
    DIFFICULTIES,
    SceneSimOptions,
    object_prim,
    place_robot_and_light,
    render_scene,
    sample_scene,
    scene_preset,
    simulate_scene,
    visible_fractions,
)

QUIET = RenderOptions(noise_sigma=0.0)


def _preset(name: str, **kw) -> SceneSimOptions:
    p = scene_preset(name)
    p.pop("n_distractors", None)
    return SceneSimOptions(image_scale=0.25, render=QUIET, **{**p, **kw})


def _inside(poly: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Points (N, 2) inside a counter-clockwise convex polygon (M, 2)."""
    e = np.roll(poly, -1, axis=0) - poly
    rel = pts[:, None, :] - poly[None]
    return ((e[None, :, 0] * rel[:, :, 1] - e[None, :, 1] * rel[:, :, 0]) > 0).all(axis=1)


def _edge_points(poly: np.ndarray, n: int = 60) -> np.ndarray:
    t = np.linspace(0, 1, n, endpoint=False)[:, None]
    nxt = np.roll(poly, -1, axis=0)
    return np.vstack([a + t * (b - a) for a, b in zip(poly, nxt, strict=True)])


def test_difficulties_match_the_cli_choices():
    from pickplace.cli._common import SCENE_DIFFICULTIES

    assert tuple(DIFFICULTIES) == SCENE_DIFFICULTIES
    with pytest.raises(InputError, match="`difficulty`"):
        scene_preset("extreme")


def test_cluttered_instances_touching_and_apart(ur5_table):
    t = ur5_table.table
    touching = 0
    for seed in range(4):
        sc = sample_scene(ur5_table, np.random.default_rng(seed), _preset("cluttered"))
        names = [o.name for o in sc.objects]
        counts = {n: names.count(n) for n in set(names)}
        assert max(counts.values()) >= 3 and len(sc.objects) >= 5
        for n, c in counts.items():
            assert [o.instance for o in sc.objects if o.name == n] == list(range(c))
        # brute force: the footprints rasterised at 0.25 mm never share a cell
        polys = []
        for o in sc.objects:
            yaw = np.arctan2(o.T_base_obj[1, 0], o.T_base_obj[0, 0])
            polys.append(footprint(o.shape, o.size, *o.T_base_obj[:2, 3], yaw))
            assert (
                abs(o.T_base_obj[2, 3] - (t.z_top + (o.size[2] if o.shape == "box" else o.size[1]) / 2))
                < 1e-12
            )
        P = np.vstack(polys)
        assert P[:, 0].min() >= t.x_range[0] and P[:, 0].max() <= t.x_range[1]
        assert P[:, 1].min() >= t.y_range[0] and P[:, 1].max() <= t.y_range[1]
        # brute force: random points of the table region fall in at most one footprint
        pts = np.random.default_rng(seed).uniform(P.min(0), P.max(0), (50_000, 2))
        inside = np.array([_inside(p, pts) for p in polys])
        assert inside.sum(axis=0).max() == 1
        # touching: some pairs have edge points within 1 mm of each other
        edges = [_edge_points(p) for p in polys]
        for i in range(len(edges)):
            for j in range(i + 1, len(edges)):
                d = np.linalg.norm(edges[i][:, None] - edges[j][None], axis=2).min()
                touching += d < 0.001
    assert touching >= 3


def test_visible_fractions_agree_with_masks_rendered_alone(ur5_table):
    rig = scaled_rig(ur5_table.stereo, 0.25)
    rends = (Renderer(rig.left, 2), Renderer(rig.right, 2))
    T_cam_base = invert(ur5_table.T_base_cam)
    views = (T_cam_base, rig.T_right_left @ T_cam_base)
    seen_partial = robot_px = 0
    for seed in (3, 4):
        rng = np.random.default_rng(seed)
        opt = _preset("hard")
        sc = sample_scene(ur5_table, rng, opt)
        sc = place_robot_and_light(ur5_table, sc, opt, rng, ur5_table.T_base_cam)
        assert sc.q_robot is not None and sc.arm_over is not None and sc.light is not None
        out = render_scene(ur5_table, sc, rig, rends, QUIET, [seed], return_ids=True)
        ids = (out[0][1], out[1][1])
        robot_px += int((ids[0] == ROBOT_IDENT).sum())
        fr = visible_fractions(ur5_table, sc, rig, rends, ids, QUIET)
        for k, p in enumerate(sc.objects):
            for c in range(2):
                _, alone = rends[c].render([object_prim(p, k + 1)], views[c], QUIET, return_ids=True)
                n_alone = int((alone == k + 1).sum())
                expect = (ids[c] == k + 1).sum() / n_alone if n_alone else 1.0
                assert 0.0 <= fr[k][c] <= 1.0
                assert fr[k][c] == pytest.approx(expect, abs=1e-3)
                seen_partial += fr[k][c] < 0.9
    assert robot_px > 100 and seen_partial >= 2


def test_simulate_scene_hard_truth(ur5_table, tmp_path):
    opt = _preset("hard", n_distractors=1)
    gt = read_yaml(simulate_scene(ur5_table, 2, tmp_path / "s", opt) / "ground_truth.yaml")
    assert gt["difficulty"] == "hard" and gt["robot"]["drawn"] and gt["robot"]["over"] is not None
    assert len(gt["robot"]["q"]) == 6 and gt["lighting"]["spot_gain"] > 0
    objs = gt["objects"]
    assert len(objs) >= 7 and len(gt["distractors"]) == 1
    for o in objs:
        assert o["instance"] >= 0 and len(o["visible_fraction"]) == 2
        assert all(0.0 <= f <= 1.0 for f in o["visible_fraction"])
    over = gt["robot"]["over"]
    assert any(o["name"] == over["name"] and o["instance"] == over["instance"] for o in objs)


# sha1 (first 16 hex digits) of the left and right images of `simulate_scene(ur5_table, seed, ...,
# SceneSimOptions(image_scale=0.25, n_distractors=2))` made by the simulator before the presets and the
# robot drawing existed (commit 0f6dd5c)
_BEFORE = {5: ("e6cfb5c261f874fb", "53ee9cef143c1974"), 11: ("f3632724b8d5c7f1", "b272e59afc82ca40")}


def test_easy_preset_reproduces_the_earlier_scenes(ur5_table, tmp_path):
    for seed, (hl, hr) in _BEFORE.items():
        opt = SceneSimOptions(image_scale=0.25, n_distractors=2, draw_robot=False, **scene_preset("easy"))
        out = simulate_scene(ur5_table, seed, tmp_path / f"a{seed}", opt)
        left, right = cv2.imread(str(out / "left.png")), cv2.imread(str(out / "right.png"))
        assert hashlib.sha1(left.tobytes()).hexdigest()[:16] == hl
        assert hashlib.sha1(right.tobytes()).hexdigest()[:16] == hr
    # with the robot drawn: the same placements, and the arm at home in the picture
    a = read_yaml(out / "ground_truth.yaml")
    b = read_yaml(
        simulate_scene(ur5_table, 11, tmp_path / "b", SceneSimOptions(image_scale=0.25, n_distractors=2))
        / "ground_truth.yaml"
    )
    assert [o["T_base_obj"] for o in a["objects"]] == [o["T_base_obj"] for o in b["objects"]]
    assert not a["robot"]["drawn"] and b["robot"]["drawn"]
    assert b["robot"]["q"] == pytest.approx(list(ur5_table.home))
