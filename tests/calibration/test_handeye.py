"""Hand-eye estimation math on corner-level synthetic data (no rendering, no detection).

The board corners of random presenting configurations of the default workcell are projected into both
cameras of the true rig (``StereoRig.project`` = ``cv2.projectPoints``) with 0.2 px Gaussian noise.
Tolerances: the issue's targets (0.2 mm / 0.01 deg known mount, 0.3 mm / 0.015 deg unknown); over
seeds 0-5 the known-mount errors measured 0.02-0.11 mm / 0.002-0.008 deg and the predicted 1-sigma
norms 0.07-0.09 mm / 0.006-0.007 deg.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from _handeye_synth import presenting_configs, synth_observations
from pickplace.calibration.handeye import (
    HandEyeOptions,
    SampleObservation,
    calibrate_handeye,
    read_handeye,
)
from pickplace.errors import InputError
from pickplace.geometry import make_T, rotation_error_deg, translation_error


def err(T, T_true):
    return 1000 * translation_error(T, T_true), rotation_error_deg(T, T_true)


@pytest.fixture(scope="module")
def data(ur5_table):
    rng = np.random.default_rng(0)
    qs = presenting_configs(ur5_table, 20, rng)
    return synth_observations(ur5_table, qs, rng, noise_px=0.2)


@pytest.fixture(scope="module")
def known(ur5_table, data):
    return calibrate_handeye(data, ur5_table.stereo, ur5_table, HandEyeOptions())


def test_known_mount_accuracy_and_svd_baseline(ur5_table, known):
    dt, dr = err(known.T_base_cam, ur5_table.T_base_cam)
    assert dt < 0.2 and dr < 0.01, (dt, dr)
    assert not known.rejected and len(known.used) == 20
    # the plain registration of triangulated corners pays for the anisotropic depth errors
    st, sr = err(known.alternatives["svd_corners"]["T_base_cam"], ur5_table.T_base_cam)
    assert st > 2 * dt, (st, dt)
    np.testing.assert_allclose(known.T_tool_board, ur5_table.marker.T_tool_board)
    # residuals: 0.2 px per coordinate is 0.28 px per corner over both images
    assert 0.24 < known.stats["rms_px"] < 0.33
    assert 0.18 < known.stats["reprojection_sigma_px"] < 0.22


def test_no_worse_than_best_opencv(ur5_table, known):
    ours = err(known.T_base_cam, ur5_table.T_base_cam)
    cv = {
        k: err(v["T_base_cam"], ur5_table.T_base_cam)
        for k, v in known.alternatives.items()
        if k.startswith("opencv_")
    }
    assert {"opencv_rwhe_shah", "opencv_rwhe_li", "opencv_he_park", "opencv_he_tsai"} <= set(cv)
    assert ours[0] <= min(v[0] for v in cv.values())
    assert ours[1] <= min(v[1] for v in cv.values())


def test_predicted_uncertainty_and_loo(ur5_table, known):
    u = known.uncertainty
    dt, dr = err(known.T_base_cam, ur5_table.T_base_cam)
    assert 0.02 < u["t_mm_norm"] < 0.3 and 0.001 < u["rot_deg_norm"] < 0.03
    assert dt < 3 * u["t_mm_norm"] and dr < 3 * u["rot_deg_norm"]
    s = known.stats
    # held-out samples are predicted about as well as the fitted ones (no overfitting, no outlier)
    assert s["rms_px"] <= s["loo_rms_px"] < 1.3 * s["rms_px"]
    assert all(p["loo_px"] is not None for p in known.samples)


def test_uncertainty_is_calibrated_over_seeds(ur5_table):
    ratios_t, ratios_r = [], []
    for seed in range(1, 5):
        rng = np.random.default_rng(seed)
        obs = synth_observations(ur5_table, presenting_configs(ur5_table, 15, rng), rng, 0.2)
        r = calibrate_handeye(
            obs, ur5_table.stereo, ur5_table, HandEyeOptions(leave_one_out=False, compare_opencv=False)
        )
        dt, dr = err(r.T_base_cam, ur5_table.T_base_cam)
        ratios_t.append(dt / r.uncertainty["t_mm_norm"])
        ratios_r.append(dr / r.uncertainty["rot_deg_norm"])
    # error norms of a 3-D Gaussian are about its predicted norm: RMS ratio near 1
    assert 0.3 < np.sqrt(np.mean(np.square(ratios_t))) < 2.0, ratios_t
    assert 0.3 < np.sqrt(np.mean(np.square(ratios_r))) < 2.0, ratios_r


def test_unknown_mount_from_5cm_off(ur5_table, data):
    T_true = ur5_table.marker.T_tool_board
    guess = make_T(np.eye(3), T_true[:3, 3] + [0.05, 0.0, 0.0])  # identity rotation, 5 cm off
    r = calibrate_handeye(
        data,
        ur5_table.stereo,
        ur5_table,
        HandEyeOptions(estimate_mount=True, leave_one_out=False),
        T_tool_board=guess,
    )
    dt, dr = err(r.T_base_cam, ur5_table.T_base_cam)
    assert dt < 0.3 and dr < 0.015, (dt, dr)
    mt, mr = err(r.T_tool_board, T_true)
    assert mt < 0.3 and mr < 0.015, (mt, mr)
    assert r.mount_estimated and "mount_rot_deg_norm" in r.uncertainty
    assert mr < 3 * r.uncertainty["mount_rot_deg_norm"]


def test_mispaired_samples_rejected_and_named(ur5_table, data):
    bad = {2: 9, 5: 13, 11: 17}  # sample a carries the joints of sample b
    obs = [dataclasses.replace(o, q=data[bad[o.index]].q) if o.index in bad else o for o in data]
    for est in (False, True):
        r = calibrate_handeye(
            obs,
            ur5_table.stereo,
            ur5_table,
            HandEyeOptions(estimate_mount=est, leave_one_out=False, compare_opencv=False),
        )
        assert sorted(i for i, _ in r.rejected) == sorted(bad)
        assert all("mispaired" in why and "mm" in why for _, why in r.rejected)
        dt, dr = err(r.T_base_cam, ur5_table.T_base_cam)
        assert dt < 0.3 and dr < 0.015, (est, dt, dr)


def test_unusable_samples_named(ur5_table, data):
    obs = list(data)
    obs[4] = dataclasses.replace(obs[4], uv_left=None, problem="board not found in left image")
    obs[7] = dataclasses.replace(obs[7], uv_right=obs[7].uv_right[:10])
    r = calibrate_handeye(obs, ur5_table.stereo, ur5_table, HandEyeOptions(leave_one_out=False))
    why = dict(r.rejected)
    assert why[4] == "board not found in left image"
    assert "corners" in why[7] and len(r.used) == 18


def test_bad_input(ur5_table, data):
    rig = ur5_table.stereo
    none = [dataclasses.replace(o, uv_left=None, problem="board not found in left image") for o in data]
    with pytest.raises(InputError, match="no usable sample"):
        calibrate_handeye(none, rig, ur5_table)
    with pytest.raises(InputError, match="only 2 usable samples"):
        calibrate_handeye(data[:2], rig, ur5_table)
    same = [
        dataclasses.replace(o, q=data[0].q, uv_left=data[0].uv_left, uv_right=data[0].uv_right)
        for o in data[:8]
    ]
    with pytest.raises(InputError, match="degenerate"):
        calibrate_handeye(same, rig, ur5_table)
    short = [SampleObservation(o.index, o.q[:5], o.uv_left, o.uv_right) for o in data]
    with pytest.raises(InputError, match="6 joints"):
        calibrate_handeye(short, rig, ur5_table)


def test_write_and_read_back(tmp_path, known):
    p = known.write(tmp_path / "handeye.yaml")
    f = read_handeye(p)
    np.testing.assert_allclose(f.T_base_cam, known.T_base_cam, atol=1e-11)
    np.testing.assert_allclose(f.T_tool_board, known.T_tool_board, atol=1e-11)
    assert f.data["samples_used"] == list(known.used)
    assert f.data["alternatives"]["svd_corners"]["d_mm"] > 0
    (tmp_path / "bad.yaml").write_text("foo: 1\n")
    with pytest.raises(InputError, match="T_base_cam"):
        read_handeye(tmp_path / "bad.yaml")


def test_mount_check_flags_a_wrong_cad_mount(ur5_table, data, known):
    assert known.stats["mount_check"]["given_mount_inconsistent"] is False
    T = ur5_table.marker.T_tool_board
    cad = T @ make_T(None, [0.001, 0.0, 0.0])  # 1 mm off
    r = calibrate_handeye(
        data,
        ur5_table.stereo,
        ur5_table,
        HandEyeOptions(leave_one_out=False, compare_opencv=False),
        T_tool_board=cad,
    )
    mc = r.stats["mount_check"]
    assert mc["given_mount_inconsistent"] is True and 0.8 < mc["estimated_minus_given_mm"] < 1.2
    # with the mount estimated the CAD error does not leak into T_base_cam
    f = r.alternatives["refined_mount_estimated"]
    assert err(f["T_base_cam"], ur5_table.T_base_cam)[0] < 0.3


def test_robust_loss_option(ur5_table, data, known):
    r = calibrate_handeye(
        data,
        ur5_table.stereo,
        ur5_table,
        HandEyeOptions(loss="soft_l1", leave_one_out=False, compare_opencv=False),
    )
    assert err(r.T_base_cam, known.T_base_cam)[0] < 0.05
    with pytest.raises(InputError, match="loss"):
        HandEyeOptions(loss="l2")
