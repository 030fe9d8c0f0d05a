"""Object detection and 6D pose from simulated stereo pairs (pickplace.sim) with known ground truth."""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.geometry import (
    invert,
    make_T,
    rotation_error_deg,
    rpy_to_R,
    transform_points,
    translation_error,
)
from pickplace.vision import detect as D
from pickplace.vision.detect import DetectOptions, Detector, read_detections, write_detections
from pickplace.vision.refine import refine_pose_stereo

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def wc():
    from pickplace.workcell import load_workcell

    return load_workcell("ur5_table", check_home=False)


@pytest.fixture(scope="module")
def detector(wc):
    n = cv2.getNumThreads()
    cv2.setNumThreads(1)
    yield Detector(wc.stereo, wc.T_base_cam, wc)
    cv2.setNumThreads(n)  # OpenCV's thread count is process-global: leave it as found


@pytest.fixture(scope="module")
def renderers(wc):
    from pickplace.sim.render import Renderer, RenderOptions

    ro = RenderOptions(noise_sigma=2.0)
    return ro, (Renderer(wc.stereo.left, ro.supersample), Renderer(wc.stereo.right, ro.supersample))


def _render(wc, renderers, seed, objects=None, distractors=1, extra=()):
    from pickplace.sim.scene import Scene, SceneSimOptions, render_scene, sample_scene

    ro, rends = renderers
    scene = sample_scene(
        wc,
        np.random.default_rng(seed),
        SceneSimOptions(render=ro, objects=objects, n_distractors=distractors),
    )
    if extra:
        scene = Scene(scene.objects, scene.distractors + tuple(extra))
    left, right = render_scene(wc, scene, wc.stereo, rends, ro, [seed])
    return left, right, {p.name: p.T_base_obj for p in scene.objects}


@pytest.mark.parametrize("seed", [3, 11, 17])
def test_simulated_scene_poses(wc, detector, renderers, seed):
    left, right, truth = _render(wc, renderers, seed)
    dets = {d.name: d for d in detector.detect(left, right)}
    assert set(dets) == set(truth)
    for name in ("red_box", "green_box"):
        d = dets[name]
        assert d.found, d.reason
        # measured over 12 seeds: median 0.3 mm / 0.3 deg, max 1.2 mm / 0.9 deg; bounds with margin
        assert translation_error(d.T_base_obj, truth[name]) < 0.002
        assert rotation_error_deg(d.T_base_obj, truth[name]) < 1.5
        assert d.inliers[0] >= DetectOptions().textured.min_inliers
        assert 0 < d.reproj_px < DetectOptions().checks.max_reproj_px and 0.8 < d.score <= 1.0
        assert np.allclose(d.T_base_obj, wc.T_base_cam @ d.T_cam_obj)
        assert d.symmetric_axis is None and d.method == "texture"
        assert np.allclose(d.position_m, d.T_base_obj[:3, 3])
    can = dets["blue_can"]
    if can.found:  # may be hidden behind a box: then reported, never guessed
        assert can.symmetric_axis == "z" and can.symmetry_deg == 0.0
        assert translation_error(can.T_base_obj, truth["blue_can"]) < 0.005  # measured median 0.8 mm
        assert np.degrees(np.arccos(np.clip(can.T_base_obj[2, 2], -1, 1))) < 0.5
    else:
        assert can.reason


def test_segmentation_downscale_is_inter_area(wc, renderers):
    # half size with even sides by INTER_LINEAR_EXACT: INTER_AREA's pixels, bit for bit; other scales
    # and odd sides are INTER_AREA itself
    left, _, _ = _render(wc, renderers, 4)
    rng = np.random.default_rng(2)
    imgs = [left, rng.integers(0, 256, (360, 642, 3), dtype=np.uint8), np.full((4, 6, 3), 255, np.uint8)]
    v = np.array([0, 1, 2, 3, 127, 128, 253, 254, 255], np.uint8)  # every 2x2 block of these values
    blocks = np.array(np.meshgrid(v, v, v, v)).reshape(4, -1).T
    im = np.zeros((2, 2 * len(blocks), 3), np.uint8)
    im[0, 0::2], im[0, 1::2] = blocks[:, [0]], blocks[:, [1]]
    im[1, 0::2], im[1, 1::2] = blocks[:, [2]], blocks[:, [3]]
    imgs.append(im)
    for im in imgs:
        ref = cv2.resize(im, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)
        assert np.array_equal(D._downscale(im, 0.5), ref)
    odd = rng.integers(0, 256, (361, 641, 3), dtype=np.uint8)
    for im, s in ((odd, 0.5), (left, 0.4), (left, 0.25)):
        assert np.array_equal(
            D._downscale(im, s), cv2.resize(im, None, fx=s, fy=s, interpolation=cv2.INTER_AREA)
        )
    assert D._downscale(left, 1.0) is left


def test_absent_objects_are_not_found(wc, detector, renderers):
    left, right, truth = _render(wc, renderers, 5, objects=("green_box",), distractors=2)
    assert set(truth) == {"green_box"}
    dets = {d.name: d for d in detector.detect(left, right)}
    assert dets["green_box"].found
    for name in ("red_box", "blue_can"):
        assert not dets[name].found and dets[name].T_base_obj is None and dets[name].reason


def test_same_colour_impostor_without_texture_is_rejected(wc, detector, renderers):
    from pickplace.sim.scene import PlacedObject

    spec = wc.object("red_box")
    # a plain box of the red box's colour and size, no texture, where the table is free
    T = make_T(rpy_to_R([0, 0, 0.4]), [0.60, -0.35, wc.table.z_top + spec.height / 2])
    imp = PlacedObject("impostor", "box", spec.size, spec.color_bgr, T, None)
    left, right, truth = _render(wc, renderers, 8, objects=("green_box",), distractors=0, extra=(imp,))
    d = {d.name: d for d in detector.detect(left, right)}["red_box"]
    assert not d.found, "a red box without the texture must not be reported as red_box"
    assert "texture" in d.reason


def test_template_mapping_and_stereo_pose_math(wc):
    spec = wc.object("red_box")
    tm = D.TemplateModel.build(spec)
    w, h = tm.size_px
    # texture corners -> object frame: image x along +x, image down along -y, centre at face centre
    c = tm.to_object(tm.corners_px())
    sx, sy = spec.texture.size_m
    assert np.allclose(
        c,
        [[-sx / 2, sy / 2, 0.02], [sx / 2, sy / 2, 0.02], [sx / 2, -sy / 2, 0.02], [-sx / 2, -sy / 2, 0.02]],
    )
    assert np.allclose(tm.to_object([[(w - 1) / 2, (h - 1) / 2]]), [[0, 0, 0.02]])
    # the samples of the photometric alignment and their spread, made once per size
    vals, pts = tm.samples(tm.size_at(0.3), 1)
    assert len(vals) == len(pts) > 100 and tm.samples_std(tm.size_at(0.3), 1) == float(np.std(vals)) > 10
    # pose from noisy projections of face points (0.2 px): stereo reprojection refinement
    rng = np.random.default_rng(0)
    rig = wc.stereo
    errs_t, errs_r = [], []
    for _ in range(10):
        T_base_obj = make_T(
            rpy_to_R([0, 0, rng.uniform(-np.pi, np.pi)]),
            [rng.uniform(0.3, 0.6), rng.uniform(-0.4, 0.1), 0.02],
        )
        T_cam = invert(wc.T_base_cam) @ T_base_obj
        p = tm.to_object(tm.grid_px(5))
        ul, ur = rig.project(transform_points(T_cam, p))
        ul += rng.normal(0, 0.2, ul.shape)
        ur += rng.normal(0, 0.2, ur.shape)
        T0 = T_cam @ make_T(rpy_to_R([0.03, -0.02, 0.05]), [0.004, -0.003, 0.01])
        T, el, er = refine_pose_stereo(rig, T0, p, ul, ur)
        assert el < 0.4 and er < 0.4
        errs_t.append(translation_error(T, T_cam))
        errs_r.append(rotation_error_deg(T, T_cam))
    # measured: median 1.0 mm / 0.6 deg from 25 points at 0.2 px (the photometric refinement does better)
    assert np.median(errs_t) < 0.003 and np.median(errs_r) < 1.5


def test_bad_inputs(wc, detector, tmp_path):
    img = np.zeros((720, 1280, 3), np.uint8)
    with pytest.raises(InputError, match="differ in size"):
        detector.detect(img, img[:700])
    with pytest.raises(InputError, match="stereo calibration is for 1280x720"):
        detector.detect(img[:480, :640], img[:480, :640])
    with pytest.raises(InputError, match="BGR"):
        detector.detect(img[..., 0], img[..., 0])
    with pytest.raises(InputError, match="no object 'teapot'"):
        Detector(wc.stereo, wc.T_base_cam, wc, names=["teapot"])
    from pickplace.workcell import Texture

    spec = wc.object("red_box")
    bad = replace(spec, texture=Texture(spec.texture.image, (0.0, 0.0)))
    with pytest.raises(InputError, match="physical size"):
        D.TemplateModel.build(bad)
    # a blank pair: nothing found, every object with a reason
    dets = detector.detect(img, img)
    assert all(not d.found and d.reason for d in dets)


def test_detections_file_roundtrip_and_planner_reader(wc, detector, renderers, tmp_path):
    left, right, truth = _render(wc, renderers, 21, objects=("red_box", "blue_can"))
    dets = detector.detect(left, right)
    path, rep = write_detections(tmp_path / "detections.json", dets, {"note": "test"})
    data = json.loads(path.read_text())
    assert isinstance(data, list) and {d["name"] for d in data} == {d.name for d in dets if d.found}
    for d in data:
        assert {"name", "T_base_obj", "position_m", "rpy_deg", "score", "inliers", "reproj_px"} <= set(d)
    back = read_detections(path)
    found = {d.name: d for d in dets if d.found}
    for r in back:
        assert np.allclose(r["T_base_obj"], found[r["name"]].T_base_obj)
    text = rep.read_text()
    assert "Infinity" not in text and "NaN" not in text  # standard JSON
    report = json.loads(text)
    assert "green_box" in report["not_found"] and report["note"] == "test"
    from pickplace.planning.task import load_detections

    assert {d.name for d in load_detections(path)} == set(found)


class _Run:
    def __init__(self, returncode: int, stdout: str, stderr: str) -> None:
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


@pytest.fixture
def cli(capsys, monkeypatch):
    """Run ``pickplace ...`` in this process (a subprocess would re-import pinocchio & co: slow)."""
    from pickplace.cli import main

    def run(*args: str, cwd: Path) -> _Run:
        monkeypatch.chdir(cwd)
        capsys.readouterr()
        rc = main(list(args))
        out = capsys.readouterr()
        return _Run(rc, out.out, out.err)

    return run


def test_cli_detect_on_simulated_scene(tmp_path, cli):
    from pickplace.sim.scene import simulate_scene
    from pickplace.workcell import load_workcell

    wc = load_workcell("ur5_table", check_home=False)
    scene = simulate_scene(wc, 4, tmp_path / "scene")
    gt = __import__("yaml").safe_load((scene / "ground_truth.yaml").read_text())
    he = tmp_path / "handeye.yaml"
    he.write_text(json.dumps({"T_base_cam": gt["T_base_cam"]}))
    r = cli(
        "detect",
        "--left",
        str(scene / "left.png"),
        "--right",
        str(scene / "right.png"),
        "--handeye",
        str(he),
        "--object",
        "red_box",
        "--object",
        "green_box",
        "--out",
        "det.json",
        "--overlay",
        "ov.png",
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    data = json.loads((tmp_path / "det.json").read_text())
    truth = {o["name"]: np.asarray(o["T_base_obj"]) for o in gt["objects"]}
    assert {d["name"] for d in data} == {"red_box", "green_box"}
    for d in data:
        assert translation_error(np.asarray(d["T_base_obj"]), truth[d["name"]]) < 0.002
    ov = cv2.imread(str(tmp_path / "ov.png"))
    assert ov is not None and ov.shape == (720, 1280, 3)
    # bad input: exit 2 with one line, nothing written
    cv2.imwrite(str(tmp_path / "small.png"), np.zeros((100, 100, 3), np.uint8))
    (tmp_path / "junk.png").write_bytes(b"not an image")
    for args, msg in (
        (["--left", "junk.png", "--right", str(scene / "right.png")], "cannot read"),
        (["--left", "small.png", "--right", str(scene / "right.png")], "differ in size"),
        (["--left", "small.png", "--right", "small.png"], "stereo calibration is for"),
        (
            ["--left", str(scene / "left.png"), "--right", str(scene / "right.png"), "--object", "x"],
            "no object 'x'",
        ),
    ):
        r = cli("detect", *args, "--out", "bad.json", cwd=tmp_path)
        assert r.returncode == 2 and msg in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert not (tmp_path / "bad.json").exists()


def test_cli_stream_prints_one_json_line_per_pair(tmp_path, cli):
    from pickplace.sim.scene import SceneSimOptions, simulate_scene
    from pickplace.workcell import load_workcell

    wc = load_workcell("ur5_table", check_home=False)
    scene = simulate_scene(wc, 9, tmp_path / "scene", SceneSimOptions(objects=("green_box",)))
    for side in ("left", "right"):
        im = cv2.imread(str(scene / f"{side}.png"))
        w = cv2.VideoWriter(str(tmp_path / f"{side}.avi"), cv2.VideoWriter_fourcc(*"FFV1"), 5, (1280, 720))
        if not w.isOpened():
            pytest.skip("this OpenCV build cannot write FFV1 video")
        for _ in range(2):
            w.write(im)
        w.release()
    r = cli(
        "detect",
        "--left",
        "left.avi",
        "--right",
        "right.avi",
        "--stream",
        "--object",
        "green_box",
        "--object",
        "red_box",
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    lines = [json.loads(x) for x in r.stdout.strip().splitlines()]
    assert [x["frame"] for x in lines] == [0, 1]
    for x in lines:
        assert [d["name"] for d in x["detections"]] == ["green_box"] and "red_box" in x["not_found"]
    r = cli("detect", "--left", "nope.avi", "--right", "right.avi", "--stream", cwd=tmp_path)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1


def test_add_template_rectifies_a_photo(tmp_path, wc, cli):
    spec = wc.object("green_box")
    tex = cv2.imread(str(spec.texture.image))
    h, w = tex.shape[:2]
    corners = np.array([[210.3, 95.8], [505.1, 130.2], [470.6, 330.9], [180.2, 300.4]])
    src = np.array([[-0.5, -0.5], [w - 0.5, -0.5], [w - 0.5, h - 0.5], [-0.5, h - 0.5]], np.float32)
    M = cv2.getPerspectiveTransform(src, corners.astype(np.float32))
    photo = cv2.warpPerspective(tex, M, (640, 480), flags=cv2.INTER_LINEAR, borderValue=(90, 90, 90))
    cv2.imwrite(str(tmp_path / "photo.png"), photo)
    cs = " ".join(f"{x},{y}" for x, y in corners)
    r = cli(
        "object",
        "add-template",
        "--object",
        "green_box",
        "--image",
        "photo.png",
        "--corners",
        cs,
        "--size-mm",
        "70",
        "50",
        "--out",
        "tpl.png",
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    assert "size_m: [0.0700, 0.0500]" in r.stdout
    tpl = cv2.imread(str(tmp_path / "tpl.png"))
    ref = cv2.resize(tex, (tpl.shape[1], tpl.shape[0]), interpolation=cv2.INTER_AREA)
    g1 = cv2.cvtColor(tpl, cv2.COLOR_BGR2GRAY)[4:-4, 4:-4].astype(float)
    g2 = cv2.cvtColor(ref, cv2.COLOR_BGR2GRAY)[4:-4, 4:-4].astype(float)
    assert np.corrcoef(g1.ravel(), g2.ravel())[0, 1] > 0.9
    r = cli(
        "object",
        "add-template",
        "--object",
        "green_box",
        "--image",
        "photo.png",
        "--corners",
        "1,1 2,2 3,3",
        "--out",
        "t2.png",
        cwd=tmp_path,
    )
    assert r.returncode == 2 and "four" in r.stderr


@pytest.mark.slow
def test_fifty_seed_benchmark():
    sys.path.insert(0, str(ROOT / "scripts"))
    from bench_detect import run

    res = run(50, "easy", drop=0.25, distractors=2)
    for name in ("red_box", "green_box"):
        o = res["objects"][name]
        assert o["found"] == o["visible"] and o["false_positives"] == 0
        assert o["pos_mm"]["median"] < 2.0 and o["pos_mm"]["p95"] < 5.0
        assert o["rot_deg"]["median"] < 1.0 and o["rot_deg"]["p95"] < 3.0
    assert res["objects"]["blue_can"]["false_positives"] == 0
