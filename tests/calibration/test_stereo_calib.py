"""Stereo calibration: OpenCV's real sample pairs (reference table in ../shared/data/README.md) and
simulated corners with ground truth."""

from __future__ import annotations

import shutil

import cv2
import numpy as np
import pytest
import yaml

from conftest import shared_data
from pickplace.calibration.board import BoardDetection, BoardDetectOptions, grid_orders
from pickplace.calibration.images import find_image_pairs
from pickplace.calibration.stereo import StereoCalibOptions, calibrate_from_detections, calibrate_stereo
from pickplace.calibration.stereo_io import write_stereo_calibration
from pickplace.camera import read_stereo_yaml
from pickplace.errors import CheckFailed, InputError
from pickplace.geometry import rotation_angle
from stereo_synth import board_poses, project_board, ur5_like_rig

# OpenCV's C++ stereo_calib sample settings: classic detector, cornerSubPix 11x11, (COUNT+EPS, 30, 0.01)
REFERENCE_DETECT = BoardDetectOptions(
    use_sb=False,
    subpix_window=11,
    subpix_criteria=(cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 30, 0.01),
)


@pytest.fixture(scope="module")
def opencv_calib():
    return calibrate_stereo(shared_data("opencv_stereo"), (9, 6), 1.0)


@pytest.fixture(scope="module")
def opencv_reference_calib():
    # no rejection and no joint refinement: the method of the reference table
    opt = StereoCalibOptions(detect=REFERENCE_DETECT, max_reject_fraction=0.0, joint_refine=False)
    return calibrate_stereo(shared_data("opencv_stereo"), (9, 6), 1.0, opt)


def test_reference_method_reproduces_the_reference_table(opencv_reference_calib):
    c = opencv_reference_calib
    assert c.rms_left == pytest.approx(0.408, rel=0.10)
    assert c.rms_right == pytest.approx(0.458, rel=0.10)
    assert c.rms_stereo <= 0.50  # intrinsics fixed; table: 0.447
    assert c.epipolar_px <= 0.35
    assert abs(c.square_rel_err) <= 0.005
    assert len(c.views_used()) == 13


def test_default_pipeline_on_opencv_pairs(opencv_calib):
    c = opencv_calib
    assert c.ok, c.errors
    assert c.board == (9, 6) and c.image_size == (640, 480)
    # SB + cornerSubPix with a window fitted to the squares: better than the reference (measured
    # 0.179 / 0.219 / 0.216 px, epipolar 0.108 px, square +0.02 %)
    assert c.rms_left < 0.408 * 0.6 and c.rms_right < 0.458 * 0.6
    assert c.rms_stereo <= 0.30
    assert c.epipolar_px <= 0.2
    assert c.row_alignment_px <= 0.2
    assert abs(c.square_rel_err) <= 0.005
    assert abs(c.square_size_neighbours - 1.0) <= 0.005
    assert len(c.views_used()) == 13
    # the rig: right camera about 3.3 squares to the left-camera's +x (T = -R C_right)
    assert 3.0 < c.rig.baseline < 3.6
    assert c.rig.T[0] < 0 and abs(c.rig.T[0]) > 0.95 * c.rig.baseline
    for cam in (c.rig.left, c.rig.right):
        assert 520 < cam.K[0, 0] < 550 and 300 < cam.K[0, 2] < 360
    for v in c.views:
        assert v.rms_left is not None and v.rms_left < 0.6 and v.rms_stereo is not None


def test_written_file_reads_back(opencv_calib, tmp_path):
    out = tmp_path / "stereo.yaml"
    files = write_stereo_calibration(out, opencv_calib, ros_dir=tmp_path / "ros")
    assert out in files and (tmp_path / "ros" / "left.yaml") in files
    rig = read_stereo_yaml(out)
    np.testing.assert_allclose(rig.left.K, opencv_calib.rig.left.K)
    np.testing.assert_allclose(rig.T, opencv_calib.rig.T)
    assert rig.extra["rms_stereo"] == pytest.approx(opencv_calib.rms_stereo)
    fs = cv2.FileStorage(str(out), cv2.FILE_STORAGE_READ)
    try:
        for n in ("image_size", "K1", "D1", "K2", "D2", "R", "T", "E", "F", "R1", "R2", "P1", "P2", "Q"):
            assert not fs.getNode(n).empty(), n
        for n in ("rms_left", "rms_right", "rms_stereo", "epipolar_px"):
            assert fs.getNode(n).real() > 0, n
        assert fs.getNode("board").getNode("cols").real() == 9
        used = fs.getNode("views_used")
        assert used.size() == 13 and used.at(0).getNode("rms_left").real() > 0
        F = fs.getNode("F").mat()
    finally:
        fs.release()
    # F maps left ideal pixels to right epipolar lines
    ul = cv2.undistortPoints(
        opencv_calib.corners_left[0].reshape(-1, 1, 2), rig.left.K, rig.left.D, P=rig.left.K
    ).reshape(-1, 2)
    ur = cv2.undistortPoints(
        opencv_calib.corners_right[0].reshape(-1, 1, 2), rig.right.K, rig.right.D, P=rig.right.K
    ).reshape(-1, 2)
    r = np.sum(np.column_stack([ur, np.ones(54)]) * (np.column_stack([ul, np.ones(54)]) @ F.T), axis=1)
    assert np.abs(r).max() < 0.05 * np.abs(F[:2, 2]).max() * 640 + 1e-3
    ros = yaml.safe_load((tmp_path / "ros" / "right.yaml").read_text())
    assert ros["distortion_model"] == "plumb_bob" and ros["image_width"] == 640
    P2 = np.array(ros["projection_matrix"]["data"]).reshape(3, 4)
    np.testing.assert_allclose(P2, opencv_calib.rectification.P2)
    assert len(ros["distortion_coefficients"]["data"]) == 5


def test_wrong_board_fails_loudly():
    d = shared_data("opencv_stereo")
    # Usually the sub-grid check names the real board; in rare full-suite runs (seen once, under
    # heavy load) it saw the bigger grid in too few of the checked images and the view-rejection
    # error fired instead. Either way the run fails loudly, naming the board, and writes nothing.
    with pytest.raises(InputError, match=r"bigger board \(9x6|board 6x5"):
        calibrate_stereo(d, (6, 5), 1.0)
    # without the sub-grid check the sanity checks still refuse the result (7 pairs: a quicker test)
    opt = StereoCalibOptions(
        larger_checks=0, joint_refine=False, detect=BoardDetectOptions(use_classic=False)
    )
    # (which sub-grid SB picks varies with OpenCV's thread count: the view rejection may then leave
    # too few pairs, another loud failure)
    try:
        c = calibrate_stereo(find_image_pairs(d)[:7], (6, 5), 1.0, opt)
    except InputError as e:
        assert "board 6x5" in str(e)
    else:
        assert not c.ok and any("RMS" in e for e in c.errors)
        with pytest.raises(CheckFailed):
            c.check()


def test_pairing_layouts_and_bad_input(tmp_path):
    src = shared_data("opencv_stereo")
    a = tmp_path / "a"
    (a / "left").mkdir(parents=True)
    (a / "right").mkdir()
    for k in ("01", "02", "03"):
        shutil.copy(src / f"left{k}.jpg", a / "left" / f"{k}.jpg")
        shutil.copy(src / f"right{k}.jpg", a / "right" / f"{k}.jpg")
    pairs = find_image_pairs(a)
    assert [p[0].name for p in pairs] == ["01.jpg", "02.jpg", "03.jpg"]
    assert all(p[1].parent.name == "right" for p in pairs)
    assert len(find_image_pairs(src)) == 13
    with pytest.raises(InputError, match="at least 5 pairs"):
        calibrate_stereo(a, (9, 6), 1.0)
    blank = tmp_path / "blank"
    for side in ("left", "right"):
        (blank / side).mkdir(parents=True)
        for k in range(6):
            cv2.imwrite(str(blank / side / f"{k}.png"), np.full((48, 64), 128, np.uint8))
    with pytest.raises(InputError, match="found in 0/6 left images"):
        calibrate_stereo(blank, (9, 6), 1.0)
    (a / "left" / "04.jpg").write_bytes((src / "left04.jpg").read_bytes())
    with pytest.raises(InputError, match="unpaired"):
        find_image_pairs(a)
    (a / "left" / "04.jpg").unlink()
    small = cv2.resize(cv2.imread(str(src / "right03.jpg")), (320, 240))
    cv2.imwrite(str(a / "right" / "03.jpg"), small)
    # a pair of two sizes is dropped and named (here leaving too few pairs)
    with pytest.raises(InputError, match=r"at least 5 pairs.*pair 03 dropped: .*320x240"):
        calibrate_stereo(a, (9, 6), 1.0)
    with pytest.raises(InputError, match="no stereo images"):
        find_image_pairs(tmp_path / "a" / "left")
    with pytest.raises(InputError):
        find_image_pairs(tmp_path / "missing")


# ----------------------------------------------------------------------- simulated corners, ground truth
def _simulated(seed, n_views=20, sigma=0.2, pattern=(9, 6), square=0.06, flip_right=()):
    rig = ur5_like_rig()
    rng = np.random.default_rng(seed)
    dl, dr = [], []
    for T in board_poses(400, seed, pattern, square, z_range=(0.5, 1.2), tilt_deg=60, spread=(0.5, 0.35)):
        ul, ur, inside = project_board(rig, T, pattern, square)
        if not inside:
            continue
        ul = ul + rng.normal(0, sigma, ul.shape)
        ur = ur + rng.normal(0, sigma, ur.shape)
        if len(dl) in flip_right:
            ur = ur[grid_orders(pattern)[1]]  # what a detector may do with a symmetric board
        dl.append(BoardDetection(ul, pattern, "sb"))
        dr.append(BoardDetection(ur, pattern, "sb"))
        if len(dl) == n_views:
            break
    return rig, dl, dr


def _errors(truth, rig):
    f = max(
        abs(a.K[i, i] / b.K[i, i] - 1)
        for a, b in ((rig.left, truth.left), (rig.right, truth.right))
        for i in (0, 1)
    )
    pp = max(
        np.abs(rig.left.K[:2, 2] - truth.left.K[:2, 2]).max(),
        np.abs(rig.right.K[:2, 2] - truth.right.K[:2, 2]).max(),
    )
    b = abs(rig.baseline / truth.baseline - 1)
    rot = np.degrees(rotation_angle(rig.R @ truth.R.T))
    return f, pp, b, rot


def test_simulated_corners_ground_truth():
    """1280x720, 20 views, 0.2 px noise, over 8 seeds (view sets drawn at random, tilts up to 60 deg).

    Measured with the joint refinement (medians / max over seeds 0-7): focal 0.03 % / 0.07 %,
    principal point 0.76 / 1.43 px, baseline 0.017 % / 0.057 %, rotation 0.036 / 0.053 deg; with the
    intrinsics fixed after the mono calibrations: pp 1.7 / 2.3 px, rotation 0.08 / 0.19 deg.
    The principal point is the weakest figure: calibrateCamera's own standard deviation of cx is 1.0-1.4 px
    per camera on such view sets, so "within 1 px" holds for the median, not for every draw.
    """
    res = []
    for seed in range(8):
        truth, dl, dr = _simulated(seed)
        c = calibrate_from_detections(dl, dr, truth.image_size, (9, 6), 0.06)
        assert c.ok, c.errors
        assert c.rms_stereo_joint is not None and c.rms_stereo_joint <= c.rms_stereo + 1e-9
        assert 0.25 < c.rms_stereo < 0.31  # sqrt(2) * 0.2 px
        res.append(_errors(truth, c.rig))
    res = np.array(res)
    med, mx = np.median(res, axis=0), res.max(axis=0)
    assert mx[0] < 0.002 and mx[2] < 0.003  # focal 0.2 %, baseline 0.3 %: every seed
    assert med[1] < 1.0 and med[3] < 0.05  # principal point 1 px, rotation 0.05 deg: the median
    assert mx[1] < 2.0 and mx[3] < 0.1


def test_simulated_symmetric_board_with_flipped_detections():
    """8x6 board (180-degree symmetric): flipped right detections are put back in order."""
    truth, dl, dr = _simulated(11, n_views=14, pattern=(8, 6), flip_right=(1, 4, 9))
    c = calibrate_from_detections(dl, dr, truth.image_size, (8, 6), 0.06)
    assert c.ok, c.errors
    f, pp, b, rot = _errors(truth, c.rig)
    assert c.rms_stereo < 0.31 and f < 0.003 and b < 0.005 and rot < 0.2


def test_outlier_view_is_rejected_with_reason():
    truth, dl, dr = _simulated(5, n_views=16)
    bad = BoardDetection(
        dl[3].corners + np.random.default_rng(1).normal(0, 3.0, dl[3].corners.shape), (9, 6), "sb"
    )
    dl[3] = bad
    c = calibrate_from_detections(dl, dr, truth.image_size, (9, 6), 0.06, names=[f"v{i}" for i in range(16)])
    v = c.views[3]
    assert not v.used_stereo and not v.used_left and v.used_right
    assert "left view RMS" in v.reason and "median" in v.reason
    assert any("v3" in w for w in c.warnings)
    assert len(c.views_used()) == 15 and c.rms_left < 0.31


def test_cli_calibrate_stereo(tmp_path, capsys):
    from pickplace.cli import main

    src = shared_data("opencv_stereo")
    d = tmp_path / "pairs"
    d.mkdir()
    for k in ("01", "03", "04", "05", "06", "07"):
        for side in ("left", "right"):
            (d / f"{side}{k}.jpg").symlink_to(src / f"{side}{k}.jpg")
    out = tmp_path / "o" / "stereo.yaml"
    rc = main(
        [
            "calibrate",
            "stereo",
            "--images",
            str(d),
            "--board",
            "9x6",
            "--square",
            "0.025",
            "--out",
            str(out),
            "--report",
            str(tmp_path / "o" / "R.md"),
            "--ros",
            str(tmp_path / "ros"),
        ]
    )
    assert rc == 0
    rig = read_stereo_yaml(out)
    assert 0.07 < rig.baseline < 0.095  # ~3.3 squares of 25 mm
    assert (tmp_path / "ros" / "left.yaml").is_file()
    md = (tmp_path / "o" / "R.md").read_text()
    assert "stereo RMS (intrinsics fixed)" in md and "R_coverage.png" in md
    for k in ("views", "coverage", "rectified", "square"):
        assert (tmp_path / "o" / f"R_{k}.png").stat().st_size > 1000
    assert "only 6 pairs used" in capsys.readouterr().err
    out2 = tmp_path / "bad" / "stereo.yaml"
    rc = main(
        ["calibrate", "stereo", "--images", str(d), "--board", "6x5", "--square", "0.025", "--out", str(out2)]
    )
    assert rc == 2 and not out2.exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "bigger board (9x6" in err[0]


# ----------------------------------------------------------------------- rendered images (pickplace.sim)
def _sim_errors(out_dir, rig):
    gt = yaml.safe_load((out_dir / "ground_truth.yaml").read_text())
    K1, K2 = np.array(gt["left"]["K"]), np.array(gt["right"]["K"])
    f = max(abs(rig.left.K[i, i] / K1[i, i] - 1) for i in (0, 1))
    f = max(f, max(abs(rig.right.K[i, i] / K2[i, i] - 1) for i in (0, 1)))
    pp = max(np.abs(rig.left.K[:2, 2] - K1[:2, 2]).max(), np.abs(rig.right.K[:2, 2] - K2[:2, 2]).max())
    b = abs(rig.baseline / np.linalg.norm(gt["T"]) - 1)
    rot = np.degrees(rotation_angle(rig.R @ np.array(gt["R"]).T))
    return f, pp, b, rot


def _simulate(tmp_path, views, seed, scale):
    sim = pytest.importorskip("pickplace.sim.stereo")
    from pickplace.workcell import load_workcell

    wc = load_workcell("ur5_table")
    out = sim.simulate_stereo_calibration(
        wc, views, seed, tmp_path / f"sim{seed}", sim.StereoSimOptions(image_scale=scale)
    )
    return wc, out


def test_rendered_pairs_end_to_end(tmp_path):
    """pickplace.sim images of the ur5_table rig (8x5 board, 2 cm squares) at half scale (640x360),
    12 views, through detection and calibration: a fast end-to-end check, with tolerances far looser
    than the 1280x720 targets (the slow test below) because its squares are 5-10 px wide and 12 views
    of a 14 x 8 cm board pin the principal point down poorly. Measured (seeds 0, 1, 2): focal 0.47 /
    0.52 / 0.39 %, pp 3.4 / 1.1 / 3.0 px, baseline 0.06 / 0.06 / 0.08 %, rotation 0.057 / 0.033 / 0.020 deg.
    """
    wc, out = _simulate(tmp_path, 12, 0, 0.5)
    c = calibrate_stereo(out, None, wc.marker.square_m)  # --board auto
    assert c.board == (8, 5)
    assert c.ok, c.errors
    assert c.rms_stereo_joint is not None and c.rms_stereo_joint < 0.15 and c.rms_left < 0.15
    assert abs(c.square_rel_err) < 0.005
    f, pp, b, rot = _sim_errors(out, c.rig)
    assert f < 0.01 and pp < 5.0 and b < 0.003 and rot < 0.15, (f, pp, b, rot)


@pytest.mark.slow
def test_rendered_pairs_full_size_done_when(tmp_path):
    """The issue's targets on 1280x720 rendered pairs, 20 views. Measured (seeds 0, 1, 2): focal
    0.055 / 0.053 / 0.078 %, principal point 0.34 / 0.42 / 0.73 px, baseline 0.002 / 0.011 / 0.021 %,
    rotation 0.009 / 0.008 / 0.009 deg; with the intrinsics fixed after the mono calibrations the
    same data give pp 6.4 / 3.9 / 4.4 px and rotation 0.46 / 0.18 / 0.28 deg (why joint_refine is on).
    """
    for seed in (0, 1, 2):
        wc, out = _simulate(tmp_path, 20, seed, 1.0)
        c = calibrate_stereo(out, (8, 5), wc.marker.square_m)
        assert c.ok, c.errors
        f, pp, b, rot = _sim_errors(out, c.rig)
        assert f < 0.002 and pp < 1.0 and b < 0.003 and rot < 0.05, (seed, f, pp, b, rot)


def test_copies_of_one_view_are_an_error():
    """12 captures of a board that never moved (independent 0.2 px noise each): the RMS is fine, the
    calibration is not (seen: focal 15 % off, baseline direction wrong, exit 0)."""
    truth, dl, dr = _simulated(3, n_views=1)
    rng = np.random.default_rng(0)
    copies_l = [
        BoardDetection(dl[0].corners + rng.normal(0, 0.2, dl[0].corners.shape), (9, 6), "sb")
        for _ in range(12)
    ]
    copies_r = [
        BoardDetection(dr[0].corners + rng.normal(0, 0.2, dr[0].corners.shape), (9, 6), "sb")
        for _ in range(12)
    ]
    c = calibrate_from_detections(copies_l, copies_r, truth.image_size, (9, 6), 0.06)
    assert not c.ok
    assert any("1 distinct views among 12" in e for e in c.errors), c.errors


def test_boards_in_parallel_planes_are_an_error():
    rig = ur5_like_rig()
    rng = np.random.default_rng(2)
    dl, dr = [], []
    for T in board_poses(400, 4, (9, 6), 0.06, z_range=(0.5, 1.2), tilt_deg=0, spread=(0.5, 0.35)):
        ul, ur, inside = project_board(rig, T, (9, 6), 0.06)
        if inside:
            dl.append(BoardDetection(ul + rng.normal(0, 0.2, ul.shape), (9, 6), "sb"))
            dr.append(BoardDetection(ur + rng.normal(0, 0.2, ur.shape), (9, 6), "sb"))
        if len(dl) == 12:
            break
    from pickplace.calibration.board import board_points
    from pickplace.calibration.checks import view_diversity

    distinct, spread = view_diversity(board_points((9, 6), 0.06), [d.corners for d in dl], rig.left)
    assert distinct == 12 and spread < 2.0
    c = calibrate_from_detections(dl, dr, rig.image_size, (9, 6), 0.06)
    assert any("never tilted" in e for e in c.errors), c.errors


def _copy_pairs(src, dst, keys):
    (dst / "left").mkdir(parents=True)
    (dst / "right").mkdir()
    for k in keys:
        shutil.copy(src / f"left{k}.jpg", dst / "left" / f"{k}.jpg")
        shutil.copy(src / f"right{k}.jpg", dst / "right" / f"{k}.jpg")


def test_one_bad_pair_is_dropped_and_named(tmp_path):
    src = shared_data("opencv_stereo")
    d = tmp_path / "set"
    _copy_pairs(src, d, ("01", "02", "03", "04", "05", "06", "07", "08"))
    corrupt = d / "left" / "03.jpg"
    corrupt.write_bytes(corrupt.read_bytes()[:200])  # truncated: not decodable
    small = d / "right" / "05.jpg"
    cv2.imwrite(str(small), cv2.resize(cv2.imread(str(small)), (320, 240)))
    opt = StereoCalibOptions(joint_refine=False, larger_checks=0)
    c = calibrate_stereo(d, (9, 6), 1.0, opt)
    dropped = [w for w in c.warnings if "dropped" in w]
    assert len(dropped) == 2, c.warnings
    assert str(corrupt) in dropped[0] and "cannot read" in dropped[0]
    assert str(small) in dropped[1] and "320x240" in dropped[1] and "640x480" in dropped[1]
    assert len(c.views_used()) + len(c.views_rejected()) == 6 and c.image_size == (640, 480)


def test_a_set_of_two_sizes_names_a_file_of_each(tmp_path):
    src = shared_data("opencv_stereo")
    d = tmp_path / "set"
    _copy_pairs(src, d, ("01", "02", "03", "04", "05", "06"))
    for side in ("left", "right"):
        p = d / side / "04.jpg"
        cv2.imwrite(str(p), cv2.resize(cv2.imread(str(p)), (320, 240)))
    with pytest.raises(InputError) as e:
        calibrate_stereo(d, (9, 6), 1.0)
    msg = str(e.value)
    assert str(d / "left" / "04.jpg") in msg and "320x240" in msg
    assert str(d / "left" / "01.jpg") in msg and "640x480" in msg
