"""Hand-eye in the four setups (eye-to-hand / eye-in-hand x stereo / mono) against ground truth and
against OpenCV's methods on the same synthetic corners; mispaired samples named; eye-in-hand files name
their transforms; pose pairs in either setup.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from _handeye_setups import T_BASE_BOARD, T_TOOL_CAM, setup_observations
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye, read_handeye
from pickplace.calibration.pose_import import calibrate_from_pose_pairs
from pickplace.errors import InputError
from pickplace.geometry import invert, rotation_error_deg
from pickplace.workcell import load_workcell

OPTS = HandEyeOptions(estimate_mount=True, leave_one_out=False)
SETUPS = [(s, c) for s in ("eye-to-hand", "eye-in-hand") for c in ("stereo", "mono")]


@pytest.fixture(scope="module")
def wc():
    return load_workcell("ur5_table")


def _err(T, X):
    return 1000 * float(np.linalg.norm(T[:3, 3] - X[:3, 3])), rotation_error_deg(T, X)


@pytest.mark.parametrize(("setup", "camera"), SETUPS)
def test_each_setup_recovers_the_truth_better_than_opencv(wc, setup, camera):
    ours, theirs = [], {}
    for seed in range(6):
        obs, (X, Y), cam, _ = setup_observations(wc, setup, camera, 20, np.random.default_rng(seed))
        r = calibrate_handeye(obs, cam, wc, OPTS, setup=setup)
        assert (r.setup, r.camera) == (setup, camera)
        mm, deg = _err(r.T_base_cam, X)
        ymm, ydeg = _err(r.T_tool_board, Y)
        # 0.2 px corners: about a tenth of a millimetre, a hundredth of a degree
        assert mm < 0.4 and deg < 0.03, (seed, mm, deg)
        assert ymm < 1.0 and ydeg < 0.05, (seed, ymm, ydeg)
        # the predicted uncertainty covers the error made
        assert mm < 4 * r.uncertainty["t_mm_norm"] and deg < 4 * r.uncertainty["rot_deg_norm"]
        ours.append((mm, deg))
        for k, v in r.alternatives.items():
            if k.startswith("opencv") and v.get("T_base_cam") is not None:
                theirs.setdefault(k, []).append(_err(v["T_base_cam"], X))
    assert len(theirs) >= 5
    # the figure: median over the seeds, at most 0.8x the best OpenCV method's median
    med = np.median(np.array(ours), axis=0)
    best = np.min([np.median(np.array(v), axis=0) for v in theirs.values()], axis=0)
    assert med[0] <= 0.8 * best[0], (med, best)
    assert med[1] <= 0.8 * best[1], (med, best)


@pytest.mark.parametrize(("setup", "camera"), SETUPS)
def test_mispaired_samples_are_rejected_and_named(wc, setup, camera):
    obs, (X, _), cam, bad = setup_observations(wc, setup, camera, 20, np.random.default_rng(11), mispaired=3)
    r = calibrate_handeye(obs, cam, wc, OPTS, setup=setup)
    assert sorted(i for i, _ in r.rejected) == bad
    assert all("mispaired" in why for _, why in r.rejected)
    mm, deg = _err(r.T_base_cam, X)
    assert mm < 0.5 and deg < 0.05


def test_eye_in_hand_file_names_its_transforms(wc, tmp_path):
    obs, (X, Y), cam, _ = setup_observations(wc, "eye-in-hand", "stereo", 15, np.random.default_rng(3))
    r = calibrate_handeye(obs, cam, wc, OPTS, setup="eye-in-hand")
    np.testing.assert_array_equal(r.T_tool_cam, r.T_base_cam)
    with pytest.raises(AttributeError):
        _ = calibrate_handeye(
            *setup_observations(wc, "eye-to-hand", "stereo", 12, np.random.default_rng(3))[::2][:1],
            wc.stereo,
            wc,
            OPTS,
        ).T_tool_cam
    p = r.write(tmp_path / "handeye.yaml")
    d = yaml.safe_load(p.read_text())
    assert d["setup"] == "eye-in-hand" and "T_base_cam" not in d and "T_tool_board" not in d
    assert set(d["alternatives"]["opencv_he_park"]) >= {"T_tool_cam", "T_base_board"}
    f = read_handeye(p)
    assert f.setup == "eye-in-hand" and f.T_base_cam is None
    np.testing.assert_allclose(f.T_tool_cam, r.T_tool_cam, atol=1e-11)
    np.testing.assert_allclose(f.T_base_board, Y, atol=2e-3)


def test_a_session_of_one_setup_given_as_another_is_refused(wc, tmp_path):
    from pickplace.calibration.handeye_session import _resolve_setup

    class S:  # the setup a session records
        setup = "eye-to-hand"
        path = tmp_path

    assert _resolve_setup(None, S()) == "eye-to-hand"
    with pytest.raises(InputError, match="recorded eye-to-hand, not eye-in-hand"):
        _resolve_setup("eye-in-hand", S())
    with pytest.raises(InputError, match="use eye-to-hand or eye-in-hand"):
        _resolve_setup("on-the-wrist", None)


def test_pose_pairs_in_either_setup(wc):
    rng = np.random.default_rng(5)
    obs, (X, Y), cam, _ = setup_observations(wc, "eye-in-hand", "stereo", 20, rng)
    T_bt = np.stack([o.T_base_tool for o in obs])
    T_cm = np.stack([invert(X) @ invert(T) @ Y for T in T_bt])
    r = calibrate_from_pose_pairs(T_bt, T_cm, setup="eye-in-hand")
    assert r.setup == "eye-in-hand"
    assert _err(r.T_tool_cam, T_TOOL_CAM)[0] < 1e-6
    assert _err(r.T_base_board, T_BASE_BOARD)[1] < 1e-6
    assert r.stats["rms_mm"] < 1e-6 and not r.rejected
    # the same pairs read as eye-to-hand do not fit: the residuals say so
    wrong = calibrate_from_pose_pairs(T_bt, T_cm)
    assert wrong.stats["rms_mm"] > 0.1 or wrong.rejected
