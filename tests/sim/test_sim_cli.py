"""pickplace simulate ...: outputs, one-line errors (exit 2), nothing written by a failed run."""

from __future__ import annotations

import numpy as np

from pickplace.calibration.session import read_session
from pickplace.cli import main
from pickplace.io import read_yaml


def test_simulate_verbs(tmp_path, capsys):
    assert (
        main(
            [
                "simulate",
                "stereo-calibration",
                "--views",
                "2",
                "--seed",
                "1",
                "--image-scale",
                "0.25",
                "--out",
                str(tmp_path / "sc"),
            ]
        )
        == 0
    )
    assert len(read_yaml(tmp_path / "sc" / "ground_truth.yaml")["views"]) == 2
    assert (tmp_path / "sc" / "right" / "0001.png").is_file()
    assert (
        main(
            [
                "simulate",
                "scene",
                "--seed",
                "2",
                "--image-scale",
                "0.25",
                "--objects",
                "blue_can",
                "--distractors",
                "1",
                "--out",
                str(tmp_path / "scene"),
            ]
        )
        == 0
    )
    gt = read_yaml(tmp_path / "scene" / "ground_truth.yaml")
    assert [o["name"] for o in gt["objects"]] == ["blue_can"]
    assert (
        main(
            [
                "simulate",
                "calibration",
                "--poses",
                "3",
                "--seed",
                "3",
                "--image-scale",
                "0.25",
                "--joint-noise-deg",
                "0.01",
                "--not-visible",
                "1",
                "--out",
                str(tmp_path / "sess"),
            ]
        )
        == 0
    )
    s = read_session(tmp_path / "sess")
    gt = read_yaml(tmp_path / "sess" / "ground_truth.yaml")
    assert len(s.samples) == 4 and sum(g["bad"] == "not_visible" for g in gt["samples"]) == 1
    # --joints-from: the configurations of a poses.csv
    q = np.array([g["q_true"] for g in gt["samples"] if g["bad"] is None])
    csv = tmp_path / "poses.csv"
    rows = [",".join(s.joint_names)] + [",".join(repr(float(v)) for v in r) for r in q]
    csv.write_text("\n".join(rows) + "\n")
    assert (
        main(
            [
                "simulate",
                "calibration",
                "--joints-from",
                str(csv),
                "--image-scale",
                "0.25",
                "--out",
                str(tmp_path / "sess2"),
            ]
        )
        == 0
    )
    assert np.allclose([x.q for x in read_session(tmp_path / "sess2").samples], q)


def test_simulate_bad_input(tmp_path, capsys):
    out = tmp_path / "keep"
    assert main(["simulate", "scene", "--seed", "1", "--image-scale", "0.25", "--out", str(out)]) == 0
    before = (out / "left.png").read_bytes()
    for argv, msg in (
        (["simulate", "scene", "--objects", "nope"], "no object 'nope'"),
        (["simulate", "scene", "--noise", "-1"], "--noise: must be >= 0"),
        (["simulate", "calibration", "--poses", "2", "--mispaired", "5"], "--mispaired 5"),
        (["simulate", "stereo-calibration", "--views", "0"], "--views"),
        (["simulate", "stereo-calibration", "--board", "9x6"], "--board and --square"),
        (["simulate", "scene", "--workcell", str(tmp_path / "missing.yaml")], "workcell not found"),
    ):
        capsys.readouterr()
        assert main([*argv, "--image-scale", "0.25", "--out", str(out)]) == 2, argv
        err = capsys.readouterr().err
        assert msg in err and err.count("\n") == 1, err
        assert (out / "left.png").read_bytes() == before  # the earlier result is untouched
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary leftovers
