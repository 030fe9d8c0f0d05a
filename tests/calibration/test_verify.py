"""``calibrate verify``: a calibration checked on a validation session it was not made from, in the
eye-to-hand stereo and eye-in-hand mono setups; a calibration 5 mm off fails by about 5 mm; a session of
another setup is one line, exit 2.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from pickplace.camera import write_camera_yaml
from pickplace.cli import main

SCALE = "0.5"


def run(argv, capsys):
    capsys.readouterr()
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.fixture(scope="module")
def eye_to_hand(tmp_path_factory):
    d = tmp_path_factory.mktemp("e2h")
    for name, seed in (("cal", "0"), ("val", "1")):
        assert (
            main(
                [
                    "simulate",
                    "calibration",
                    "--poses",
                    "10",
                    "--seed",
                    seed,
                    "--image-scale",
                    SCALE,
                    "--out",
                    str(d / name),
                ]
            )
            == 0
        )
    gt = yaml.safe_load((d / "cal" / "ground_truth.yaml").read_text())
    from pickplace.camera import Camera, StereoRig, write_stereo_yaml

    cams = [
        Camera(np.array(gt[s]["K"]), np.array(gt[s]["D"]), tuple(gt[s]["image_size"]))
        for s in ("left", "right")
    ]
    write_stereo_yaml(d / "stereo.yaml", StereoRig(cams[0], cams[1], np.array(gt["R"]), np.array(gt["T"])))
    assert (
        main(
            [
                "calibrate",
                "handeye",
                "--session",
                str(d / "cal"),
                "--stereo",
                str(d / "stereo.yaml"),
                "--out",
                str(d / "handeye.yaml"),
                "--no-loo",
            ]
        )
        == 0
    )
    return d


def test_a_good_calibration_holds_on_another_session(eye_to_hand, tmp_path, capsys):
    d = eye_to_hand
    rc, out, err = run(
        [
            "calibrate",
            "verify",
            "--session",
            d / "val",
            "--handeye",
            d / "handeye.yaml",
            "--stereo",
            d / "stereo.yaml",
            "--out",
            tmp_path / "v.json",
            "--report",
            tmp_path / "r" / "v.md",
        ],
        capsys,
    )
    assert rc == 0, err
    v = json.loads((tmp_path / "v.json").read_text())
    assert v["stats"]["n"] == 10 and v["setup"] == "eye-to-hand"
    assert v["stats"]["median_mm"] < 0.5 and v["stats"]["median_deg"] < 0.1
    assert "holds" in out
    assert (tmp_path / "r" / "v_errors.png").stat().st_size > 1000


def test_a_calibration_5_mm_off_fails_by_5_mm(eye_to_hand, tmp_path, capsys):
    d = eye_to_hand
    he = yaml.safe_load((d / "handeye.yaml").read_text())
    he["T_base_cam"][0][3] += 0.005
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(he))
    rc, out, _ = run(
        [
            "calibrate",
            "verify",
            "--session",
            d / "val",
            "--handeye",
            bad,
            "--stereo",
            d / "stereo.yaml",
            "--max-mm",
            "2",
            "--out",
            tmp_path / "v.json",
        ],
        capsys,
    )
    assert rc == 1 and "FAILED" in out
    st = json.loads((tmp_path / "v.json").read_text())["stats"]
    assert 4.0 < st["median_mm"] < 6.0
    assert st["median_deg"] < 0.1  # a shift is a position error, not a rotation


def test_eye_in_hand_mono_and_a_session_of_another_setup(eye_to_hand, tmp_path, capsys):
    for name, seed in (("cal", "0"), ("val", "1")):
        assert (
            main(
                [
                    "simulate",
                    "calibration",
                    "--setup",
                    "eye-in-hand",
                    "--camera",
                    "mono",
                    "--poses",
                    "10",
                    "--seed",
                    seed,
                    "--image-scale",
                    SCALE,
                    "--out",
                    str(tmp_path / name),
                ]
            )
            == 0
        )
    left = yaml.safe_load((tmp_path / "cal" / "ground_truth.yaml").read_text())["left"]
    cam = write_camera_yaml(
        tmp_path / "camera.yaml", np.array(left["K"]), np.array(left["D"]), tuple(left["image_size"])
    )
    assert (
        main(
            [
                "calibrate",
                "handeye",
                "--session",
                str(tmp_path / "cal"),
                "--intrinsics",
                str(cam),
                "--out",
                str(tmp_path / "h.yaml"),
                "--no-loo",
            ]
        )
        == 0
    )
    rc, out, err = run(
        [
            "calibrate",
            "verify",
            "--session",
            tmp_path / "val",
            "--handeye",
            tmp_path / "h.yaml",
            "--intrinsics",
            cam,
        ],
        capsys,
    )
    assert rc == 0, err
    assert "eye-in-hand, mono: 10 samples" in out
    # an eye-to-hand session against an eye-in-hand calibration: one line, exit 2
    rc, _, err = run(
        [
            "calibrate",
            "verify",
            "--session",
            eye_to_hand / "val",
            "--handeye",
            tmp_path / "h.yaml",
            "--stereo",
            eye_to_hand / "stereo.yaml",
        ],
        capsys,
    )
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "eye-to-hand session" in err


def test_verify_bad_input_is_one_line_and_writes_nothing(eye_to_hand, tmp_path, capsys):
    d = eye_to_hand
    out = tmp_path / "v.json"
    out.write_text("earlier\n")
    cases = [
        (
            ["--stereo", d / "stereo.yaml", "--intrinsics", d / "stereo.yaml"],
            "or --intrinsics",
        ),
        ([], "--stereo"),
        (["--stereo", d / "stereo.yaml", "--max-mm", "-1"], "--max-mm"),
        (["--stereo", d / "missing.yaml"], "missing.yaml"),
    ]
    for extra, words in cases:
        rc, _, err = run(
            [
                "calibrate",
                "verify",
                "--session",
                d / "val",
                "--handeye",
                d / "handeye.yaml",
                *extra,
                "--out",
                out,
            ],
            capsys,
        )
        assert rc == 2 and len(err.strip().splitlines()) == 1 and words in err, (extra, err)
        assert out.read_text() == "earlier\n"
    # the output may not be one of the inputs
    rc, _, err = run(
        [
            "calibrate",
            "verify",
            "--session",
            d / "val",
            "--handeye",
            d / "handeye.yaml",
            "--stereo",
            d / "stereo.yaml",
            "--out",
            d / "handeye.yaml",
        ],
        capsys,
    )
    assert rc == 2 and "handeye.yaml" in err
