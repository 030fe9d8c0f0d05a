"""The demo at reduced size, run as ``pickplace demo``: every stage runs through its verb, the flags
reach the stages, the report and its numbers check out."""

import contextlib
import io
import json

import cv2
import numpy as np
import pytest
import yaml

import pickplace.demo
from pickplace.cli import main
from pickplace.demo import DemoOptions, run_demo
from pickplace.workcell import load_workcell

SIZE = dict(seed=3, stereo_views=10, handeye_poses=10, image_scale=0.5, roadmap_milestones=120)


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    # one run serves every test: through the CLI (flags -> DemoOptions -> run_demo), keeping what
    # run_demo was given and returned beside what the command printed
    out = tmp_path_factory.mktemp("demo") / "run"
    real, calls = pickplace.demo.run_demo, []

    def keep(out_dir, options=None, log=print):
        calls.append((options, real(out_dir, options, log=log)))
        return calls[-1][1]

    argv = ["demo", "--out", str(out), "--seed", "3", "--views", "10", "--poses", "10"]
    argv += ["--image-scale", "0.5", "--milestones", "120"]
    printed = io.StringIO()
    with pytest.MonkeyPatch.context() as mp, contextlib.redirect_stdout(printed):
        mp.setattr(pickplace.demo, "run_demo", keep)
        assert main(argv) == 0
    assert len(calls) == 1
    opts, res = calls[0]
    return res, printed.getvalue().splitlines(), opts


def test_demo_flags_reach_the_stages(demo):
    res, lines, opts = demo
    assert opts == DemoOptions(**SIZE)
    root = res.out_dir
    for side in ("left", "right"):
        assert len(list((root / "stereo_images" / side).glob("*.png"))) == 10  # --views
    samples = (root / "session" / "samples.csv").read_text().strip().splitlines()
    assert len(samples) == 1 + 10  # header + --poses
    w, h = load_workcell().stereo.image_size
    assert cv2.imread(str(root / "scene" / "left.png")).shape[:2] == (round(h * 0.5), round(w * 0.5))
    with np.load(root / "roadmap.npz") as z:
        assert z["vertices"].shape[0] == 120  # --milestones
    # what the command printed: the stages, then the summary against ground truth and the report path
    assert lines[0].startswith("[1/") and any(line.startswith("  stereo    focal") for line in lines)
    assert lines[-1] == f"report: {root / 'report.md'}"


def test_every_demo_flag_maps_to_its_option(monkeypatch, tmp_path):
    # distinct values, so that two flags swapped show (the run above has 10 views and 10 poses)
    got = []
    monkeypatch.setattr(
        pickplace.demo, "run_demo", lambda out, options=None, log=print: got.append((out, options))
    )
    argv = ["demo", "-w", "lab6r_bench", "--seed", "5", "--out", str(tmp_path / "d"), "--views", "7"]
    argv += ["--poses", "9", "--image-scale", "0.3", "--milestones", "33", "--object", "o", "--place", "p"]
    assert main(argv) == 0
    assert got == [
        (
            str(tmp_path / "d"),
            DemoOptions(
                workcell="lab6r_bench",
                seed=5,
                stereo_views=7,
                handeye_poses=9,
                image_scale=0.3,
                roadmap_milestones=33,
                object="o",
                place="p",
            ),
        )
    ]


def test_demo_writes_every_stage_file_and_report(demo):
    res, lines, _ = demo
    root = res.out_dir
    for f in (
        "stereo_images/ground_truth.yaml",
        "stereo.yaml",
        "stereo_report.md",
        "poses.csv",
        "session/samples.csv",
        "handeye.yaml",
        "scene/left.png",
        "detections.json",
        "overlay.png",
        "roadmap.npz",
        "plan.json",
        "plan.csv",
        "report.md",
        "joint_paths.png",
        "workcell_3d.png",
        "summary.json",
    ):
        assert (root / f).is_file(), f
    report = (root / "report.md").read_text()
    assert "pickplace calibrate handeye --session session" in report  # rerun commands are printed
    assert "![joint paths](joint_paths.png)" in report
    # the report's viewer command, and the demo's own files make a scene (the page itself: tests/view)
    view = "pickplace view --workcell ur5_table --plan plan.json --detections detections.json"
    assert view + " --handeye handeye.yaml --session session" in report
    from pickplace.stages import view_stage

    scene = view_stage(
        "ur5_table", *(root / f for f in ("plan.json", "detections.json", "handeye.yaml", "session"))
    ).result
    assert scene.animation is not None and len(scene.of_kind("object")) >= 1
    assert sum(f.name.startswith("/session/") for f in scene.frames) == 10  # --poses 10
    assert any(line.startswith("  hand-eye") for line in lines)
    # each stage file records the command of that stage, not "pickplace demo"
    assert json.loads((root / "plan.json").read_text())["provenance"]["command"].startswith("pickplace plan ")
    gt = (root / "scene" / "ground_truth.yaml").read_text()
    assert "command: pickplace simulate scene" in gt


def test_demo_numbers_against_ground_truth(demo):
    res, _, _ = demo
    s = json.loads((res.out_dir / "summary.json").read_text())
    assert s == json.loads(json.dumps(res.summary))  # the file holds what the run returned
    # Half-size images, 10 views, 10 samples: far looser than the full-size targets (measured at
    # seed 3: focal 0.43 %, baseline 0.23 %, T_base_cam 2.5 mm / 0.07 deg, red_box 1.9 mm / 0.5 deg),
    # but each figure is a real comparison with the simulator's ground truth.
    assert s["stereo"]["left_focal_pct"] < 1.0 and s["stereo"]["right_focal_pct"] < 1.0
    assert s["stereo"]["baseline_pct"] < 1.0
    assert s["stereo"]["rotation_deg"] < 0.1
    assert s["handeye"]["T_base_cam_mm"] < 5.0 and s["handeye"]["T_base_cam_deg"] < 0.2
    found = {n: d for n, d in s["detection"].items() if d["found"] and not d.get("false_positive")}
    assert s["object"] in found
    assert found[s["object"]]["position_mm"] < 5.0 and found[s["object"]]["rotation_deg"] < 3.0
    assert not any(d.get("false_positive") for d in s["detection"].values())
    for d in found.values():
        assert d["position_mm"] < 30.0 and d["rotation_deg"] < 10.0
    assert s["plan"]["length_rad"] > 0 and len(s["plan"]["segments"]) >= 6


def test_failed_demo_keeps_the_earlier_result(demo, tmp_path):
    res, _, _ = demo
    out = tmp_path / "keep"
    out.mkdir()
    (out / "old.txt").write_text("earlier result")
    with pytest.raises(Exception, match="object"):
        run_demo(out, DemoOptions(object="no_such_object"), log=lambda s: None)
    assert (out / "old.txt").read_text() == "earlier result"


def test_eye_in_hand_demo_runs_to_the_end(tmp_path, capsys):
    # the stereo head on the tool: calibrated eye-in-hand, the scene seen and detected from the wrist
    out = tmp_path / "eih"
    argv = ["demo", "--setup", "eye-in-hand", "--out", str(out), "--seed", "3", "--views", "10"]
    argv += ["--poses", "10", "--image-scale", "0.5", "--milestones", "120"]
    assert main(argv) == 0
    s = json.loads((out / "summary.json").read_text())
    he = s["handeye"]
    assert he["setup"] == "eye-in-hand" and he["transform"] == "T_tool_cam"
    # half-size images and a 10-view stereo calibration: a few mm (measured 2.6 mm / 0.41 deg at seed 0)
    assert he["T_tool_cam_mm"] < 6.0 and he["T_tool_cam_deg"] < 0.8
    sess = yaml.safe_load((out / "session" / "session.yaml").read_text())
    assert sess["setup"] == "eye-in-hand"
    # its poses planned by plan-poses --setup eye-in-hand: a joint session at those configurations
    assert (out / "nominal.yaml").is_file() and sess["joint_names"] and "pose_convention" not in sess
    planned = (out / "poses.csv").read_text().splitlines()
    assert len(planned) == 11 and (out / "session" / "samples.csv").read_text().count("\n") == 11
    gt = yaml.safe_load((out / "scene" / "ground_truth.yaml").read_text())
    assert gt["setup"] == "eye-in-hand" and len(gt["joints"]) == 6
    found = {n: d for n, d in s["detection"].items() if d["found"] and not d.get("false_positive")}
    assert s["object"] in found and found[s["object"]]["position_mm"] < 5.0
    assert s["plan"]["length_rad"] > 0 and len(s["plan"]["segments"]) >= 6
    assert "T_tool_cam" in capsys.readouterr().out
