"""Hand-eye with a ChArUco board partly hidden, in the four setups, on synthetic corners with ground truth:
each sample counts with the corners it saw (a stereo pair: those both images identify); the mispaired and
the too-hidden samples are rejected and named; leave-one-out and the predicted uncertainty carry over.
"""

from __future__ import annotations

import numpy as np
import pytest

from _handeye_setups import setup_observations, with_board
from pickplace.calibration.board_spec import parse_board_spec
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
from pickplace.errors import InputError
from pickplace.geometry import rotation_error_deg
from pickplace.workcell import load_workcell

SPEC = "charuco:9x6:0.020:0.015:DICT_4X4_50"  # 8x5 inner corners: the size of the workcell's chessboard
OPTS = HandEyeOptions(estimate_mount=True, leave_one_out=False)
SETUPS = [(s, c) for s in ("eye-to-hand", "eye-in-hand") for c in ("stereo", "mono")]


@pytest.fixture(scope="module")
def wc():
    return with_board(load_workcell("ur5_table"), parse_board_spec(SPEC))


def _err(T, X):
    return 1000 * float(np.linalg.norm(T[:3, 3] - X[:3, 3])), rotation_error_deg(T, X)


@pytest.mark.parametrize(("setup", "camera"), SETUPS)
def test_a_partly_hidden_board_calibrates_and_names_the_bad_samples(wc, setup, camera):
    ours, best = [], []
    for seed in (3,):
        obs, (X, Y), cam, bad = setup_observations(
            wc, setup, camera, 20, np.random.default_rng(seed), mispaired=3, hide=0.5, few=1
        )
        assert sum(len(o.ids_left) < 40 for o in obs) >= 10  # a third hidden on half the samples
        r = calibrate_handeye(obs, cam, wc, OPTS, setup=setup)
        rejected = dict(r.rejected)
        assert sorted(rejected) == sorted(bad), (rejected, bad)
        mispaired, few = bad[:3], bad[3]
        assert all("mispaired" in rejected[i] for i in mispaired)
        assert "4 board corners" in rejected[few] and "at least 6" in rejected[few]
        mm, deg = _err(r.T_base_cam, X)
        ymm, _ = _err(r.T_tool_board, Y)
        # 0.2 px corners, 16 samples, a third of the board hidden on half of them
        assert mm < 0.5 and deg < 0.03 and ymm < 1.5, (seed, mm, deg, ymm)
        assert mm < 4 * r.uncertainty["t_mm_norm"] and deg < 4 * r.uncertainty["rot_deg_norm"]
        ours.append((mm, deg))
        cv = [
            _err(v["T_base_cam"], X)
            for k, v in r.alternatives.items()
            if k.startswith("opencv") and v["T_base_cam"] is not None
        ]
        assert len(cv) >= 5
        best.append(np.min(np.array(cv), axis=0))
    # the bar, on the corners each sample saw: at most 0.8x the best OpenCV method's error
    assert np.all(np.median(ours, axis=0) <= 0.8 * np.median(best, axis=0)), (ours, best)


def test_leave_one_out_and_a_fixed_mount_with_corner_subsets(wc):
    obs, (X, Y), cam, bad = setup_observations(
        wc, "eye-to-hand", "stereo", 12, np.random.default_rng(8), hide=0.5
    )
    r = calibrate_handeye(obs, cam, wc, HandEyeOptions(leave_one_out=True))
    assert not bad and not r.rejected
    assert all(s["loo_px"] is not None and s["loo_px"] < 1.0 for s in r.samples)
    assert _err(r.T_base_cam, X)[0] < 0.3
    assert not r.stats["mount_check"]["given_mount_inconsistent"]


def test_a_pair_whose_images_share_too_few_corners_is_named(wc):
    from dataclasses import replace

    obs, _, cam, _ = setup_observations(wc, "eye-to-hand", "stereo", 10, np.random.default_rng(2))
    ids = np.arange(40)
    o = obs[5]  # left sees the first half of the corners, right the second half but for 3
    obs[5] = replace(
        o, uv_left=o.uv_left[:20], ids_left=ids[:20], uv_right=o.uv_right[17:], ids_right=ids[17:]
    )
    o = obs[6]  # a visible subset all on one row of the board
    obs[6] = replace(
        o, uv_left=o.uv_left[8:16], ids_left=ids[8:16], uv_right=o.uv_right[8:16], ids_right=ids[8:16]
    )
    r = calibrate_handeye(obs, cam, wc, OPTS)
    why = dict(r.rejected)
    assert sorted(why) == [5, 6]
    assert why[5].startswith("3 board corners seen by both images")
    assert "one line" in why[6]
    with pytest.raises(InputError, match="no usable sample"):
        calibrate_handeye([obs[5]] * 4, cam, wc, OPTS)
