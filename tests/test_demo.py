"""The demo at reduced size: every stage runs through its verb, the report and its numbers check out."""

import json

import pytest

from pickplace.demo import DemoOptions, run_demo


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "run"
    lines: list[str] = []
    res = run_demo(
        out,
        DemoOptions(seed=3, stereo_views=10, handeye_poses=10, image_scale=0.5, roadmap_milestones=120),
        log=lines.append,
    )
    return res, lines


def test_demo_writes_every_stage_file_and_report(demo):
    res, lines = demo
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
    assert any(line.startswith("  hand-eye") for line in lines)
    # each stage file records the command of that stage, not "pickplace demo"
    assert json.loads((root / "plan.json").read_text())["provenance"]["command"].startswith("pickplace plan ")
    gt = (root / "scene" / "ground_truth.yaml").read_text()
    assert "command: pickplace simulate scene" in gt


def test_demo_numbers_against_ground_truth(demo):
    res, _ = demo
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
    res, _ = demo
    out = tmp_path / "keep"
    out.mkdir()
    (out / "old.txt").write_text("earlier result")
    with pytest.raises(Exception, match="object"):
        run_demo(out, DemoOptions(object="no_such_object"), log=lambda s: None)
    assert (out / "old.txt").read_text() == "earlier result"
