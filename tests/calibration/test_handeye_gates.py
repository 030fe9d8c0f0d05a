"""Hand-eye results gated on their own residuals, and the session's own facts checked up front (issue 14).

Corner-level synthetic data (``tests/_handeye_synth.py``, 0.2 px noise); the thresholds and the values
measured behind them are in :class:`pickplace.calibration.handeye.HandEyeOptions`.
"""

from __future__ import annotations

import dataclasses
import time

import cv2
import numpy as np
import pytest

from _handeye_synth import presenting_configs, synth_observations
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
from pickplace.calibration.handeye_report import write_handeye_report
from pickplace.calibration.session import CaptureSession, Sample, image_paths, read_session, write_session
from pickplace.camera import StereoRig, write_stereo_yaml
from pickplace.errors import CheckFailed, InputError
from pickplace.geometry import rotvec_to_R

FAST = {"leave_one_out": False, "compare_opencv": False}


@pytest.fixture(scope="module")
def data(ur5_table):
    rng = np.random.default_rng(0)
    qs = presenting_configs(ur5_table, 20, rng)
    return synth_observations(ur5_table, qs, rng, noise_px=0.2)


def mispaired(data):
    """Every sample carries the joints of the next one."""
    return [dataclasses.replace(o, q=data[(i + 1) % len(data)].q) for i, o in enumerate(data)]


@pytest.mark.parametrize("estimate_mount", [False, True])
def test_all_mispaired_is_refused(ur5_table, data, estimate_mount):
    # estimating the mount (the old warning's advice) must not make a wrong answer pass
    opts = HandEyeOptions(estimate_mount=estimate_mount, **FAST)
    with pytest.raises(CheckFailed, match=r"reprojection RMS \d+\.\d+ px .* above 2.5 px") as e:
        calibrate_handeye(mispaired(data), ur5_table.stereo, ur5_table, opts)
    msg = str(e.value)
    assert "RANSAC found only" in msg and "pairing of images and joints" in msg and "force" in msg


def test_force_keeps_the_result_and_records_the_failed_checks(ur5_table, data):
    r = calibrate_handeye(mispaired(data), ur5_table.stereo, ur5_table, HandEyeOptions(force=True, **FAST))
    assert any("reprojection RMS" in c for c in r.stats["checks_failed"])
    assert r.to_dict()["residuals"]["checks_failed"]


@pytest.mark.parametrize(
    "what",
    ["square 25 % too large in the stereo calibration", "square 20 % too small", "R turned by 2 deg"],
)
def test_wrong_or_corrupt_stereo_file_is_refused(ur5_table, data, what):
    rig = ur5_table.stereo
    if what.startswith("R"):
        bad = StereoRig(rig.left, rig.right, rotvec_to_R([0, np.radians(2), 0]) @ rig.R, rig.T)
    else:  # a stereo calibration made with the wrong square size scales its baseline
        bad = StereoRig(rig.left, rig.right, rig.R, rig.T * (1.25 if "large" in what else 0.8))
    with pytest.raises(CheckFailed, match=r"px .* above 2.5 px.*corner residual RMS") as e:
        calibrate_handeye(data, bad, ur5_table, HandEyeOptions(**FAST))
    assert "stereo file" in str(e.value)


def test_good_and_noisy_sessions_pass(ur5_table, data):
    # 1 px corner noise (5x the default) is not refused
    rng = np.random.default_rng(1)
    qs = [o.q for o in data]
    noisy = synth_observations(ur5_table, qs, rng, noise_px=1.0)
    for est in (False, True):
        r = calibrate_handeye(noisy, ur5_table.stereo, ur5_table, HandEyeOptions(estimate_mount=est, **FAST))
        assert "checks_failed" not in r.stats and r.stats["ransac_inliers"] == 20


def test_opencv_reflection_reported_as_failed(ur5_table, data, tmp_path, monkeypatch):
    real = cv2.calibrateRobotWorldHandEye

    def reflected(*a, **kw):
        R1, t1, R2, t2 = real(*a, **kw)
        return R1, t1, R2 @ np.diag([1.0, 1.0, -1.0]), t2  # det(R) = -1, as OpenCV gives on bad input

    monkeypatch.setattr(cv2, "calibrateRobotWorldHandEye", reflected)
    r = calibrate_handeye(data, ur5_table.stereo, ur5_table, HandEyeOptions(leave_one_out=False))
    alt = r.alternatives["opencv_rwhe_shah"]
    assert alt["T_base_cam"] is None and "reflection" in alt["failed"]
    assert r.alternatives["opencv_he_park"]["T_base_cam"] is not None
    truth = {"T_base_cam": ur5_table.T_base_cam, "T_tool_board": ur5_table.marker.T_tool_board}
    rep = write_handeye_report(tmp_path / "report.md", r, truth=truth)
    assert "reflection" in rep.read_text()
    r.write(tmp_path / "handeye.yaml")


# ------------------------------------------------------------------------- the session's own facts
def fake_session(tmp_path, ur5_table, board=None, q=None, n=4):
    """A session on disk with blank images (nothing to detect): the checks must come first."""
    m = ur5_table.marker
    cols, rows, sq = board or (m.cols, m.rows, m.square_m)
    r = ur5_table.robot
    folder = tmp_path / "session"
    w, h = ur5_table.stereo.image_size
    samples = []
    for i in range(n):
        lp, rp = image_paths(folder, i)
        for p in (lp, rp):
            p.parent.mkdir(parents=True, exist_ok=True)
            cv2.imwrite(str(p), np.zeros((h, w), np.uint8))
        qi = np.array([-0.3, -1.09, 1.83, -1.46, 1.66, 1.66]) if q is None else np.asarray(q, float)
        samples.append(Sample(i, 0.0, 0.0, 0.0, qi, lp, rp))
    s = CaptureSession(cols, rows, sq, r.name, r.tool_link, tuple(r.joint_names), samples=tuple(samples))
    write_session(folder, s)
    return folder


@pytest.fixture
def no_detection(monkeypatch):
    import pickplace.calibration.board as board

    def boom(*a, **kw):
        raise AssertionError("board detection ran before the session's facts were checked")

    monkeypatch.setattr(board, "detect_board", boom)


def test_session_board_differs_from_workcell(tmp_path, ur5_table, no_detection):
    folder = fake_session(tmp_path, ur5_table, board=(9, 6, 0.025))
    t = time.perf_counter()
    with pytest.raises(InputError) as e:
        calibrate_handeye(folder, ur5_table.stereo, ur5_table)
    assert time.perf_counter() - t < 1.0
    msg = str(e.value)
    assert str(folder / "session.yaml") in msg and str(ur5_table.path) in msg
    assert "9x6" in msg and "0.025" in msg and "8x5" in msg and "0.02 m" in msg


def test_session_square_differs_from_stereo_file(tmp_path, ur5_table, no_detection):
    folder = fake_session(tmp_path, ur5_table)
    extra = {"board": {"cols": 8, "rows": 5, "square": 0.025}}
    stereo = write_stereo_yaml(tmp_path / "stereo.yaml", ur5_table.stereo, extra=extra)
    with pytest.raises(InputError) as e:
        calibrate_handeye(folder, stereo, ur5_table)
    msg = str(e.value)
    assert str(stereo) in msg and str(folder / "session.yaml") in msg and "0.025" in msg and "0.02" in msg
    # the same square (any board) passes this check and reaches the detection
    ok = write_stereo_yaml(tmp_path / "ok.yaml", ur5_table.stereo, extra={"board": {"square": 0.02}})
    with pytest.raises(AssertionError, match="board detection ran"):
        calibrate_handeye(folder, ok, ur5_table)


def test_session_joints_in_degrees(tmp_path, ur5_table, no_detection):
    folder = fake_session(tmp_path, ur5_table, q=[-17.0, -62.0, 105.0, -84.0, 95.0, 95.0])
    with pytest.raises(InputError) as e:
        read_session(folder)
    msg = str(e.value)
    assert str(folder / "samples.csv") in msg and "line 2" in msg and "shoulder_pan_joint" in msg
    assert "degrees? the file must hold radians" in msg
    with pytest.raises(InputError, match="degrees"):
        calibrate_handeye(folder, ur5_table.stereo, ur5_table)


def test_session_joints_outside_the_robot_limits(tmp_path, ur5_table, no_detection):
    # shoulder_lift_joint of the workcell's UR5 is limited to [-pi, 0]
    folder = fake_session(tmp_path, ur5_table, q=[-0.3, 1.09, 1.83, -1.46, 1.66, 1.66])
    with pytest.raises(InputError) as e:
        calibrate_handeye(folder, ur5_table.stereo, ur5_table)
    msg = str(e.value)
    assert str(folder / "samples.csv") in msg and "row 1" in msg and "shoulder_lift_joint = 1.09" in msg
    assert "degrees? the file must hold radians" in msg
