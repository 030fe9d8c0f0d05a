"""Sessions in the other setups through the CLI: rendered eye-in-hand (stereo and mono) and eye-to-hand
mono sessions calibrate to their ground truth with the mispaired samples named; a session of one setup or
camera given as another is one line, exit 2; an eye-in-hand result exports as the tool-to-camera frame.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from pickplace.calibration.handeye import read_handeye
from pickplace.calibration.session import read_session
from pickplace.camera import write_camera_yaml
from pickplace.cli import main
from pickplace.geometry import rotation_error_deg

SCALE = "0.5"  # 640x360: board detection costs a quarter of full size


def run(argv, capsys) -> tuple[int, str, str]:
    capsys.readouterr()
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def _camera_yaml(session: Path, out: Path) -> Path:
    """The left camera of the simulated rig as camera.yaml (what 'calibrate camera' would write)."""
    left = yaml.safe_load((session / "ground_truth.yaml").read_text())["left"]
    return write_camera_yaml(out, np.array(left["K"]), np.array(left["D"]), tuple(left["image_size"]))


def _stereo_yaml(session: Path, out: Path) -> Path:
    from pickplace.camera import Camera, StereoRig, write_stereo_yaml

    gt = yaml.safe_load((session / "ground_truth.yaml").read_text())
    cams = [
        Camera(np.array(gt[s]["K"]), np.array(gt[s]["D"]), tuple(gt[s]["image_size"]))
        for s in ("left", "right")
    ]
    return write_stereo_yaml(out, StereoRig(cams[0], cams[1], np.array(gt["R"]), np.array(gt["T"])))


@pytest.fixture(scope="module")
def eih_mono(tmp_path_factory):
    d = tmp_path_factory.mktemp("eih") / "mono"
    rc = main(
        [
            "simulate",
            "calibration",
            "--setup",
            "eye-in-hand",
            "--camera",
            "mono",
            "--poses",
            "12",
            "--mispaired",
            "2",
            "--image-scale",
            SCALE,
            "--out",
            str(d),
        ]
    )
    assert rc == 0
    return d


@pytest.mark.parametrize("camera", ["mono", "stereo"])
def test_eye_in_hand_session_calibrates_to_the_truth(eih_mono, tmp_path, capsys, camera):
    if camera == "mono":
        session = eih_mono
        calib = ["--intrinsics", _camera_yaml(session, tmp_path / "camera.yaml")]
    else:
        session = tmp_path / "stereo"
        assert (
            main(
                [
                    "simulate",
                    "calibration",
                    "--setup",
                    "eye-in-hand",
                    "--poses",
                    "12",
                    "--mispaired",
                    "2",
                    "--image-scale",
                    SCALE,
                    "--seed",
                    "1",
                    "--out",
                    str(session),
                ]
            )
            == 0
        )
        calib = ["--stereo", _stereo_yaml(session, tmp_path / "stereo.yaml")]
    s = read_session(session)
    assert (s.setup, s.camera, s.has_poses, s.has_joints) == ("eye-in-hand", camera, True, False)
    out = tmp_path / "handeye.yaml"
    rc, stdout, err = run(
        ["calibrate", "handeye", "--session", session, *calib, "--out", out, "--no-loo"], capsys
    )
    assert rc == 0, err
    assert "T_tool_cam: camera at" in stdout and "tool frame" in stdout
    gt = yaml.safe_load((session / "ground_truth.yaml").read_text())
    he = read_handeye(out)
    assert he.setup == "eye-in-hand" and he.T_base_cam is None
    X = np.array(gt["T_tool_cam"])
    assert 1000 * np.linalg.norm(he.T_tool_cam[:3, 3] - X[:3, 3]) < 0.5
    assert rotation_error_deg(he.T_tool_cam, X) < 0.05
    Y = np.array(gt["T_base_board"])
    assert 1000 * np.linalg.norm(he.T_base_board[:3, 3] - Y[:3, 3]) < 1.0
    bad = sorted(x["index"] for x in gt["samples"] if x["bad"])
    assert sorted(r["index"] for r in he.data["samples_rejected"]) == bad
    assert he.data["camera"] == camera


def test_eye_to_hand_mono_session(tmp_path, capsys):
    session = tmp_path / "s"
    assert (
        main(
            [
                "simulate",
                "calibration",
                "--camera",
                "mono",
                "--poses",
                "10",
                "--mispaired",
                "1",
                "--image-scale",
                SCALE,
                "--out",
                str(session),
            ]
        )
        == 0
    )
    assert (session / "images" / "0000.png").is_file() and not (session / "left").exists()
    assert (session / "samples.csv").read_text().startswith("index,t_image,t_robot,")
    cam = _camera_yaml(session, tmp_path / "camera.yaml")
    out = tmp_path / "handeye.yaml"
    rc, _, err = run(
        [
            "calibrate",
            "handeye",
            "--session",
            session,
            "--intrinsics",
            cam,
            "--out",
            out,
            "--estimate-mount",
            "--no-loo",
        ],
        capsys,
    )
    assert rc == 0, err
    gt = yaml.safe_load((session / "ground_truth.yaml").read_text())
    he = read_handeye(out)
    X = np.array(gt["T_base_cam"])
    assert 1000 * np.linalg.norm(he.T_base_cam[:3, 3] - X[:3, 3]) < 1.0
    assert rotation_error_deg(he.T_base_cam, X) < 0.05
    assert [r["index"] for r in he.data["samples_rejected"]] == [
        x["index"] for x in gt["samples"] if x["bad"]
    ]


def test_a_session_given_as_another_setup_or_camera_is_one_line(eih_mono, tmp_path, capsys):
    cam = _camera_yaml(eih_mono, tmp_path / "camera.yaml")
    out = tmp_path / "h.yaml"
    cases = [
        (["--intrinsics", cam, "--setup", "eye-to-hand"], "recorded eye-in-hand, not eye-to-hand"),
        (["--intrinsics", cam, "--camera", "stereo"], "a mono session, not stereo"),
        (
            ["--stereo", _stereo_yaml(eih_mono, tmp_path / "stereo.yaml")],
            "a mono session — give --intrinsics",
        ),
        (["--stereo", cam, "--intrinsics", cam], "not both"),
    ]
    for extra, words in cases:
        rc, _, err = run(["calibrate", "handeye", "--session", eih_mono, *extra, "--out", out], capsys)
        assert rc == 2, (extra, err)
        assert len(err.strip().splitlines()) == 1 and words in err, (extra, err)
        assert not out.exists()


def test_eye_in_hand_result_exports_from_the_tool(eih_mono, tmp_path, capsys):
    cam = _camera_yaml(eih_mono, tmp_path / "camera.yaml")
    he = tmp_path / "handeye.yaml"
    assert (
        run(
            ["calibrate", "handeye", "--session", eih_mono, "--intrinsics", cam, "--out", he, "--no-loo"],
            capsys,
        )[0]
        == 0
    )
    rc, stdout, err = run(["export", "handeye", "--handeye", he, "--out", tmp_path / "ros"], capsys)
    assert rc == 0, err
    assert "tool0 -> " in stdout
    easy = yaml.safe_load((tmp_path / "ros" / "easy_handeye.yaml").read_text())
    assert easy["eye_on_hand"] is True and easy["robot_effector_frame"] == "tool0"
    # detection needs a fixed camera: refused, one line
    rc, _, err = run(
        ["detect", "--left", cam, "--right", cam, "--handeye", he, "--out", tmp_path / "d.json"], capsys
    )
    assert rc == 2 and "eye-in-hand" in err


def test_eye_in_hand_plan_poses_then_a_joint_session(tmp_path, capsys):
    from pickplace.sim.eye_in_hand import DEFAULT_T_TOOL_CAM, default_board_pose
    from pickplace.workcell import load_workcell

    nominal = tmp_path / "nominal.yaml"
    T_board = default_board_pose(load_workcell("ur5_table"))
    nominal.write_text(
        yaml.safe_dump({"T_tool_cam": DEFAULT_T_TOOL_CAM.tolist(), "T_base_board": T_board.tolist()})
    )
    poses = tmp_path / "poses.csv"
    rc, out, err = run(
        [
            "calibrate",
            "plan-poses",
            "--setup",
            "eye-in-hand",
            "--nominal",
            nominal,
            "--n",
            "8",
            "--out",
            poses,
        ],
        capsys,
    )
    assert rc == 0, err
    session = tmp_path / "s"
    assert (
        main(
            [
                "simulate",
                "calibration",
                "--setup",
                "eye-in-hand",
                "--joints-from",
                str(poses),
                "--image-scale",
                SCALE,
                "--out",
                str(session),
            ]
        )
        == 0
    )
    s = read_session(session)
    assert s.setup == "eye-in-hand" and s.has_joints and not s.has_poses and len(s.samples) == 8
    he = tmp_path / "h.yaml"
    rc, _, err = run(
        [
            "calibrate",
            "handeye",
            "--session",
            session,
            "--stereo",
            _stereo_yaml(session, tmp_path / "st.yaml"),
            "--out",
            he,
            "--no-loo",
        ],
        capsys,
    )
    assert rc == 0, err
    X = np.array(yaml.safe_load((session / "ground_truth.yaml").read_text())["T_tool_cam"])
    T = read_handeye(he).T_tool_cam
    assert 1000 * np.linalg.norm(T[:3, 3] - X[:3, 3]) < 0.5 and rotation_error_deg(T, X) < 0.05
    # eye-in-hand planning without the nominal mount and board: one line, exit 2
    rc, _, err = run(
        ["calibrate", "plan-poses", "--setup", "eye-in-hand", "--out", tmp_path / "p2.csv"], capsys
    )
    assert rc == 2 and "--nominal" in err


def test_detect_joints_with_an_eye_to_hand_file_is_one_line(tmp_path, capsys):
    he = tmp_path / "h.yaml"
    he.write_text(yaml.safe_dump({"T_base_cam": np.eye(4).tolist(), "setup": "eye-to-hand"}))
    img = tmp_path / "l.png"
    import cv2

    cv2.imwrite(str(img), np.zeros((10, 10), np.uint8))
    rc, _, err = run(
        [
            "detect",
            "--left",
            img,
            "--right",
            img,
            "--handeye",
            he,
            "--joints",
            "0,0,0,0,0,0",
            "--out",
            tmp_path / "d.json",
        ],
        capsys,
    )
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "eye-to-hand" in err
    assert not (tmp_path / "d.json").exists()
