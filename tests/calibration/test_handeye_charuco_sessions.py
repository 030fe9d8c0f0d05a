"""Rendered ChArUco sessions in the four setups through the CLI: ``simulate calibration --board charuco:...
--occlude`` hides a third of the board on some samples, ``calibrate handeye`` reads the board from
``session.yaml`` and recovers the ground truth with the mispaired and hidden samples named; a dictionary
the images do not show, an occluded chessboard and a session board that is not the workcell's marker are
one line, exit 2.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from pickplace.calibration.handeye import read_handeye
from pickplace.calibration.session import read_session
from pickplace.camera import Camera, StereoRig, write_camera_yaml, write_stereo_yaml
from pickplace.cli import main
from pickplace.geometry import rotation_error_deg
from pickplace.workcell import copy_workcell, load_workcell

BOARD = "charuco:7x5:0.035:0.026:DICT_4X4_50"  # 6x4 inner corners, 24.5 x 17.5 cm
SIM = ["--image-scale", "0.5", "--board", BOARD, "--occlude", "0.4", "--poses", "9", "--mispaired", "2"]


def run(argv, capsys) -> tuple[int, str, str]:
    capsys.readouterr()
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def charuco_workcell(folder: Path, board: str = BOARD) -> Path:
    """The shipped workcell with its marker block made the ChArUco board ``board`` (same mount)."""
    p = copy_workcell("ur5_table", folder)
    text = p.read_text()
    new = re.sub(r"  cols: 8.*?\n  rows: 5.*?\n  square_m: 0.02\n", f"  board: {board}\n", text)
    assert new != text
    p.write_text(new)
    return p


def _calib_file(session: Path, out: Path, camera: str) -> list:
    gt = yaml.safe_load((session / "ground_truth.yaml").read_text())
    cams = [
        Camera(np.array(gt[s]["K"]), np.array(gt[s]["D"]), tuple(gt[s]["image_size"]))
        for s in ("left", "right")
    ]
    if camera == "mono":
        return [
            "--intrinsics",
            write_camera_yaml(out / "camera.yaml", cams[0].K, cams[0].D, cams[0].image_size),
        ]
    return [
        "--stereo",
        write_stereo_yaml(out / "stereo.yaml", StereoRig(*cams, np.array(gt["R"]), np.array(gt["T"]))),
    ]


@pytest.fixture(scope="module")
def wc_path(tmp_path_factory):
    return charuco_workcell(tmp_path_factory.mktemp("wc"))


@pytest.fixture(scope="module")
def eih_mono(tmp_path_factory):
    d = tmp_path_factory.mktemp("eih") / "mono"
    argv = ["simulate", "calibration", "--setup", "eye-in-hand", "--camera", "mono", *SIM, "--out", d]
    assert main([str(a) for a in argv]) == 0
    return d


def test_the_workcell_marker_may_be_a_charuco_board(wc_path):
    m = load_workcell(wc_path).marker
    assert m.is_charuco and (m.cols, m.rows, m.square_m) == (6, 4, 0.035)
    assert m.spec.text() == BOARD
    # OpenCV's ChArUco frame: the first inner corner one square from the origin
    np.testing.assert_allclose(m.object_points()[0], [0.035, 0.035, 0.0], atol=1e-7)
    np.testing.assert_allclose(m.object_points(), m.board.object_points())


@pytest.mark.parametrize(
    ("setup", "camera"),
    [
        ("eye-in-hand", "mono"),
        ("eye-to-hand", "stereo"),
        ("eye-in-hand", "stereo"),
        ("eye-to-hand", "mono"),
    ],
)
def test_a_partly_hidden_charuco_session_calibrates_to_the_truth(
    eih_mono, wc_path, tmp_path, capsys, setup, camera
):
    if (setup, camera) == ("eye-in-hand", "mono"):
        session = eih_mono
    else:
        session = tmp_path / "s"
        extra = ["--not-visible", "1"] if setup == "eye-to-hand" else []
        argv = ["simulate", "calibration", "--setup", setup, "--camera", camera, *SIM, *extra]
        rc, _, err = run([*argv, "--workcell", wc_path, "--seed", "1", "--out", session], capsys)
        assert rc == 0, err
    s = read_session(session)
    assert s.board == BOARD and (s.cols, s.rows) == (6, 4) and (s.setup, s.camera) == (setup, camera)
    assert "board: " + BOARD in (session / "session.yaml").read_text()
    gt = yaml.safe_load((session / "ground_truth.yaml").read_text())
    assert gt["board"]["spec"] == BOARD
    hidden = {x["index"] for x in gt["samples"] if x["hidden_x_m"] is not None}
    assert len(hidden) >= 3
    out = tmp_path / "handeye.yaml"
    argv = ["calibrate", "handeye", "--session", session, *_calib_file(session, tmp_path, camera)]
    rc, stdout, err = run([*argv, "--workcell", wc_path, "--out", out, "--no-loo"], capsys)
    assert rc == 0, err
    he = read_handeye(out)
    bad = {x["index"]: x["bad"] for x in gt["samples"] if x["bad"]}
    rejected = {r["index"]: r["reason"] for r in he.data["samples_rejected"]}
    assert sorted(rejected) == sorted(bad)
    for i, why in bad.items():
        assert ("mispaired" if why == "mispaired" else "board not found") in rejected[i]
        assert f"rejected sample {i}: " in stdout
    # samples with a third of the board hidden are used, with the corners they show
    assert hidden - set(bad) <= set(he.data["samples_used"])
    if setup == "eye-in-hand":
        X, Y, T, T_y = (
            np.array(gt["T_tool_cam"]),
            np.array(gt["T_base_board"]),
            he.T_tool_cam,
            he.T_base_board,
        )
    else:
        X, Y, T, T_y = (
            np.array(gt["T_base_cam"]),
            np.array(gt["T_tool_board"]),
            he.T_base_cam,
            he.T_tool_board,
        )
    mm, deg = 1000 * np.linalg.norm(T[:3, 3] - X[:3, 3]), rotation_error_deg(T, X)
    # 7-8 samples of 640x360 images, 24 corners, half of them on the hidden samples
    assert mm < 1.0 and deg < 0.1, (mm, deg)
    u = he.data["uncertainty"]
    assert mm < 4 * u["t_mm_norm"] and deg < 4 * u["rot_deg_norm"], (mm, deg, u)
    assert 1000 * np.linalg.norm(T_y[:3, 3] - Y[:3, 3]) < 2.0


def test_a_dictionary_the_images_do_not_show_is_one_line(eih_mono, tmp_path, capsys):
    calib = _calib_file(eih_mono, tmp_path, "mono")
    out = tmp_path / "h.yaml"
    wrong = BOARD.replace("DICT_4X4_50", "DICT_5X5_100")
    rc, _, err = run(
        ["calibrate", "handeye", "--session", eih_mono, *calib, "--out", out, "--board", wrong], capsys
    )
    assert rc == 2 and len(err.strip().splitlines()) == 1
    assert "DICT_5X5_100" in err and "the images show DICT_4X4" in err and "--board" in err
    assert not out.exists()
    rc, _, err = run(
        ["calibrate", "handeye", "--session", eih_mono, *calib, "--out", out, "--board", "charuco:7x5"],
        capsys,
    )
    assert rc == 2 and "board 'charuco:7x5'" in err and len(err.strip().splitlines()) == 1


def test_bad_charuco_inputs_are_one_line(eih_mono, wc_path, tmp_path, capsys):
    # an occluded chessboard would not be found: refused before rendering
    out = tmp_path / "s"
    rc, _, err = run(["simulate", "calibration", "--poses", "3", "--occlude", "0.5", "--out", out], capsys)
    assert rc == 2 and "--occlude needs a ChArUco board" in err and not out.exists()
    rc, _, err = run(
        ["simulate", "calibration", "--board", "charuco:7x5:0.03:0.04:DICT_4X4_50", "--out", out], capsys
    )
    assert rc == 2 and "smaller than the square" in err
    # an eye-to-hand ChArUco session against a workcell whose marker is the chessboard
    sess = tmp_path / "e2h"
    sess.mkdir()
    (sess / "session.yaml").write_text(
        (eih_mono / "session.yaml").read_text().replace("setup: eye-in-hand\n", "")
    )
    (sess / "samples.csv").write_text((eih_mono / "samples.csv").read_text())
    (sess / "images").symlink_to(eih_mono / "images")
    calib = _calib_file(eih_mono, tmp_path, "mono")
    rc, _, err = run(
        ["calibrate", "handeye", "--session", sess, *calib, "--out", tmp_path / "h.yaml"], capsys
    )
    assert rc == 2 and len(err.strip().splitlines()) == 1
    assert f"board {BOARD}, but" in err and "has marker chessboard:8x5:0.02" in err
    # a marker given both ways
    bad_wc = tmp_path / "wc.yaml"
    bad_wc.write_text(wc_path.read_text().replace(f"  board: {BOARD}\n", f"  board: {BOARD}\n  cols: 6\n"))
    rc, _, err = run(["workcell", "check", bad_wc], capsys)
    assert rc == 2 and "marker.cols" in err and "not both" in err
    rc, out, _ = run(["workcell", "check", wc_path], capsys)
    assert f"marker  ChArUco {BOARD}" in out


def test_verify_reads_a_charuco_session(eih_mono, tmp_path, capsys):
    calib = _calib_file(eih_mono, tmp_path, "mono")
    he, v = tmp_path / "h.yaml", tmp_path / "v.json"
    rc, _, err = run(["calibrate", "handeye", "--session", eih_mono, *calib, "--out", he, "--no-loo"], capsys)
    assert rc == 0, err
    # the calibration's own session as the validation: its mispaired samples fail the check (exit 1)
    rc, _, err = run(
        ["calibrate", "verify", "--session", eih_mono, "--handeye", he, *calib, "--out", v], capsys
    )
    assert rc == 1
    import json

    bad = {
        x["index"]
        for x in yaml.safe_load((eih_mono / "ground_truth.yaml").read_text())["samples"]
        if x["bad"]
    }
    per = {s["index"]: s for s in json.loads(v.read_text())["samples"]}
    assert len(per) == 9 and all(per[i]["mm"] > 20 for i in bad)
    # a single view's board rotation from 12-24 corners of a 640x360 image: a few tenths of a degree
    assert all(s["mm"] < 1.0 and s["deg"] < 0.6 for i, s in per.items() if i not in bad)
