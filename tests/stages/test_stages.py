"""The stage layer: a stage function called from Python writes the files the CLI writes, refuses an
``out`` that is (or lies in) an input before it computes, and the library never imports the CLI."""

import ast
import contextlib
import io
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import pickplace
from pickplace import stages
from pickplace.cli import main
from pickplace.errors import InputError, OutputError
from pickplace.geometry import make_T, rpy_to_R
from pickplace.workcell import load_workcell

SRC = Path(pickplace.__file__).parent


def run_cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def without_provenance(d):
    """A file's content without what differs between two runs (time, command line)."""
    if isinstance(d, dict):
        return {
            k: without_provenance(v) for k, v in d.items() if k not in ("provenance", "created", "command")
        }
    if isinstance(d, list):
        return [without_provenance(v) for v in d]
    return d


# ------------------------------------------------------------------------------ no arrow back up
def test_library_never_imports_the_cli():
    offenders = []
    for path in SRC.rglob("*.py"):
        rel = path.relative_to(SRC)
        if rel.parts[0] == "cli" or rel.name == "__main__.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            if any(n == "pickplace.cli" or n.startswith("pickplace.cli.") for n in names):
                offenders.append(f"{rel}:{node.lineno}")
    assert not offenders, f"library modules import pickplace.cli: {offenders}"


def test_demo_and_stages_load_without_the_cli():
    code = "import sys, pickplace.demo, pickplace.stages; print('pickplace.cli' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_every_top_level_stage_name_is_a_stage():
    for name in stages.__all__:
        if name.endswith("_stage") or name == "StageResult":
            assert getattr(pickplace, name) is getattr(stages, name), name


# --------------------------------------------------------------------- same files as the CLI
def test_workcell_copy_and_check_same_as_cli(tmp_path):
    rc, out, _ = run_cli(["workcell", "copy", "ur5_table", tmp_path / "cli"])
    assert rc == 0
    res = stages.workcell_copy_stage("ur5_table", tmp_path / "py")
    assert out.splitlines() == [
        line.replace(str(tmp_path / "py"), str(tmp_path / "cli")) for line in res.lines
    ]
    cli_files = sorted(p.relative_to(tmp_path / "cli") for p in (tmp_path / "cli").rglob("*") if p.is_file())
    py_files = sorted(p.relative_to(tmp_path / "py") for p in (tmp_path / "py").rglob("*") if p.is_file())
    assert cli_files == py_files and cli_files
    for f in cli_files:
        assert (tmp_path / "cli" / f).read_bytes() == (tmp_path / "py" / f).read_bytes(), f
    wc_path = res.outputs["workcell"]
    rc, out, _ = run_cli(["workcell", "check", wc_path])
    chk = stages.workcell_check_stage(wc_path)
    assert rc == 0 and chk.ok and out.splitlines() == list(chk.lines)
    assert (
        chk.lines[-1].startswith("  hash    ")
        and "  ok   home: within limits and collision-free" in chk.lines
    )


def test_workcell_check_reports_a_bad_home(tmp_path):
    src = stages.workcell_copy_stage("ur5_table", tmp_path / "w").outputs["workcell"]
    wc = yaml.safe_load(src.read_text())
    wc["robot"]["home"] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]  # the arm lies in the table
    src.write_text(yaml.safe_dump(wc))
    chk = stages.workcell_check_stage(src)
    rc, out, _ = run_cli(["workcell", "check", src])
    assert not chk.ok and rc == 1 and out.splitlines() == list(chk.lines)
    assert any(line.startswith("  FAIL home:") for line in chk.lines)


def test_simulate_scene_same_files_as_cli(tmp_path):
    argv = ["simulate", "scene", "--seed", "4", "--image-scale", "0.25", "--out", tmp_path / "cli"]
    rc, out, _ = run_cli(argv)
    assert rc == 0
    res = stages.simulate_scene_stage(tmp_path / "py", seed=4, image_scale=0.25)
    assert res.outputs["scene"] == tmp_path / "py"
    for name in ("left.png", "right.png"):
        assert (tmp_path / "cli" / name).read_bytes() == (tmp_path / "py" / name).read_bytes()
    gt = [yaml.safe_load((tmp_path / d / "ground_truth.yaml").read_text()) for d in ("cli", "py")]
    assert without_provenance(gt[0]) == without_provenance(gt[1])
    assert out.strip() == res.lines[0].replace(str(tmp_path / "py"), str(tmp_path / "cli"))


def test_roadmap_build_same_file_as_cli(tmp_path):
    rc, _, _ = run_cli(
        ["roadmap", "build", "--milestones", "15", "--k", "4", "--seed", "7", "--out", tmp_path / "c.npz"]
    )
    assert rc == 0
    res = stages.roadmap_build_stage(tmp_path / "p.npz", milestones=15, k=4, seed=7)
    assert res.outputs["roadmap"] == tmp_path / "p.npz" and res.result.stats()["vertices"] == 15
    with np.load(tmp_path / "c.npz") as c, np.load(tmp_path / "p.npz") as p:
        for k in ("vertices", "edges", "edge_valid", "vertex_valid"):
            np.testing.assert_array_equal(c[k], p[k])


def _detections(wc):
    z = wc.table.z_top
    return [
        {"name": "red_box", "T_base_obj": make_T(rpy_to_R([0, 0, 0.3]), [0.45, -0.2, z + 0.02]).tolist()},
        {"name": "blue_can", "T_base_obj": make_T(np.eye(3), [0.35, -0.32, z + 0.05]).tolist()},
    ]


@pytest.fixture(scope="module")
def dets_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("stages") / "detections.json"
    p.write_text(json.dumps(_detections(load_workcell())))
    return p


def test_plan_same_files_as_cli(dets_file, tmp_path):
    common = ["--detections", dets_file, "--object", "red_box", "--place", "bin_a", "--planner", "rrtconnect"]
    rc, out, _ = run_cli(["plan", *common, "--out", tmp_path / "c.json", "--csv", tmp_path / "c.csv"])
    assert rc == 0
    res = stages.plan_stage(
        dets_file, "red_box", "bin_a", tmp_path / "p.json", planner="rrtconnect", csv=tmp_path / "p.csv"
    )
    assert set(res.outputs) == {"plan", "csv"}
    assert (tmp_path / "c.csv").read_text() == (tmp_path / "p.csv").read_text()
    assert (tmp_path / "p.csv").read_text() == stages.plan_csv_text(res.result)
    c, p = (json.loads((tmp_path / f).read_text()) for f in ("c.json", "p.json"))
    assert [g["waypoints"] for g in c["segments"]] == [g["waypoints"] for g in p["segments"]]
    assert c["workcell"] == p["workcell"] and p["provenance"]["inputs"]["detections"]["sha256"]
    assert out.strip().startswith("plan red_box -> bin_a: grasp ")


# ------------------------------------------------------------------- out refused before the work
def test_plan_refuses_out_equal_to_its_detections_before_planning(dets_file, monkeypatch, capsys):
    import pickplace.planning.task as task

    before = dets_file.read_bytes()
    monkeypatch.setattr(task, "plan_pick_place", lambda *a, **k: pytest.fail("planned before refusing"))
    with pytest.raises(OutputError, match="would replace the input"):
        stages.plan_stage(dets_file, "red_box", "bin_a", dets_file)
    rc, _, err = run_cli(
        ["plan", "--detections", dets_file, "--object", "red_box", "--place", "bin_a", "--out", dets_file]
    )
    assert rc == 2 and "would replace the input" in err and err.count("\n") == 1
    assert dets_file.read_bytes() == before


def test_calibrate_stereo_refuses_out_in_its_images_before_calibrating(tmp_path, monkeypatch):
    import pickplace.calibration.stereo as st

    images = tmp_path / "imgs"
    (images / "left").mkdir(parents=True)
    (images / "right").mkdir()
    img = images / "left" / "0000.png"
    img.write_bytes(b"not really a png, but an input all the same")
    before = img.read_bytes()
    monkeypatch.setattr(st, "calibrate_stereo", lambda *a, **k: pytest.fail("calibrated before refusing"))
    with pytest.raises(OutputError, match="inside the input folder"):
        stages.calibrate_stereo_stage(images, 0.03, img)
    with pytest.raises(OutputError, match="would replace the input"):
        stages.calibrate_stereo_stage(images, 0.03, images)
    assert img.read_bytes() == before


def test_roadmap_refuses_out_equal_to_its_workcell(tmp_path):
    src = stages.workcell_copy_stage("ur5_table", tmp_path / "w").outputs["workcell"]
    before = src.read_bytes()
    with pytest.raises(OutputError, match="would replace the input"):
        stages.roadmap_build_stage(src, src, milestones=5)
    assert src.read_bytes() == before


# ------------------------------------------------------------------ parameters, not flags
def test_library_errors_name_parameters_and_the_cli_shows_flags(tmp_path, capsys):
    with pytest.raises(InputError, match="`square`: must be positive") as e:
        stages.calibrate_stereo_stage(tmp_path, -1.0, tmp_path / "s.yaml")
    assert "--square" not in str(e.value)
    rc, _, err = run_cli(
        ["calibrate", "stereo", "--images", tmp_path, "--square", "-1", "--out", tmp_path / "s.yaml"]
    )
    assert rc == 2 and "--square: must be positive" in err and "`" not in err
    with pytest.raises(InputError, match="`time_s`"):
        stages.roadmap_build_stage(tmp_path / "r.npz")
    rc, _, err = run_cli(["roadmap", "build", "--out", tmp_path / "r.npz"])
    assert rc == 2 and "--time SEC or --milestones N" in err


def test_flag_mapping():
    from pickplace.cli._common import flags

    assert (
        flags("`time_s` and `estimate_mount` and `object_name`") == "--time and --estimate-mount and --object"
    )
    assert flags("no parameter here") == "no parameter here"


def test_every_demo_stage_calls_a_stage_function_and_its_command_parses():
    from pickplace.cli import build_parser
    from pickplace.demo import DemoOptions, demo_stages

    parser = build_parser()
    for st in demo_stages(DemoOptions(image_scale=0.5), "red_box", "bin_a", "9x6", 0.025):
        assert callable(st.call), st.title
        args = parser.parse_args(list(st.argv))  # the "rerun this stage alone" line is a valid command
        assert callable(args.func), st.title
        assert st.command.startswith("pickplace ") and "demo" not in st.command.split()[1]


def test_demo_stage_failure_names_the_stage_and_its_command(monkeypatch):
    from pickplace.demo import DemoStage, _run_stage

    def boom():
        raise InputError("`square`: must be positive, got -1")

    st = DemoStage("calibrate stereo", ("calibrate", "stereo", "--square", "-1"), ("stereo.yaml",), boom)
    with pytest.raises(
        InputError, match="demo stage 'calibrate stereo' failed: .*rerun it alone: pickplace calib"
    ):
        _run_stage(st)
