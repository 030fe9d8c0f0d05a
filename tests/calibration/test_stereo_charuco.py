"""``calibrate stereo --board charuco:...``: rendered ChArUco pairs, half of them with a third of the board
hidden, calibrate to the rig that rendered them; a pair counts with the corners both images identify."""

from __future__ import annotations

import numpy as np
import pytest

from pickplace.calibration.board_spec import parse_board_spec
from pickplace.camera import read_stereo_yaml
from pickplace.cli import main
from pickplace.geometry import rotation_error_deg
from pickplace.sim.board_images import MonoSimOptions, render_board_image, sample_mono_board_poses
from pickplace.sim.common import scaled_rig, write_png
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.workcell import load_workcell

SPEC = "charuco:11x8:0.030:0.022:DICT_5X5_100"


@pytest.fixture(scope="module")
def pairs(tmp_path_factory):
    rig = scaled_rig(load_workcell("ur5_table").stereo, 0.5)
    spec = parse_board_spec(SPEC)
    rng = np.random.default_rng(0)
    poses = sample_mono_board_poses(rig.left, spec, 16, rng, MonoSimOptions(fill=(0.3, 0.55)))
    ro = RenderOptions(
        supersample=2, noise_sigma=1.5, ambient=0.75, diffuse=0.3, background_bgr=(110, 110, 110), gray=True
    )
    rl, rr = Renderer(rig.left, 2), Renderer(rig.right, 2)
    out = tmp_path_factory.mktemp("chs")
    for k, T in enumerate(poses):
        hide = (-0.03, 0.12) if k % 2 == 0 else None  # a third of the board behind a plate
        write_png(out / "left" / f"{k:04d}.png", render_board_image(rl, spec, T, ro, rng, hide))
        write_png(
            out / "right" / f"{k:04d}.png", render_board_image(rr, spec, rig.T_right_left @ T, ro, rng, hide)
        )
    return out, rig


def test_charuco_pairs_calibrate_to_the_rendering_rig(pairs, tmp_path, capsys):
    folder, rig = pairs
    out = tmp_path / "stereo.yaml"
    rc = main(
        [
            "calibrate",
            "stereo",
            "--images",
            str(folder),
            "--board",
            SPEC,
            "--out",
            str(out),
            "--report",
            str(tmp_path / "r" / "r.md"),
        ]
    )
    stdout = capsys.readouterr().out
    assert rc == 0, stdout
    got = read_stereo_yaml(out)
    # measured at seed 0: baseline -0.028 %, R 0.11 deg, fx 0.024 %, square size +0.026 %
    assert abs(got.baseline / rig.baseline - 1) < 2e-3
    assert rotation_error_deg(got.R, rig.R) < 0.3
    assert abs(got.left.K[0, 0] / rig.left.K[0, 0] - 1) < 2e-3
    assert got.extra["rms_stereo"] < 0.3
    used = got.extra["views_used"]
    assert len(used) >= 14  # the half-hidden pairs count too
    assert (tmp_path / "r" / "r_views.png").is_file()


def test_a_square_that_disagrees_with_the_spec_is_one_line(pairs, tmp_path, capsys):
    folder, _ = pairs
    rc = main(
        [
            "calibrate",
            "stereo",
            "--images",
            str(folder),
            "--board",
            SPEC,
            "--square",
            "0.025",
            "--out",
            str(tmp_path / "s.yaml"),
        ]
    )
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "differs" in err
