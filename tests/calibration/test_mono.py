"""One camera's intrinsics (``calibrate camera``): simulated views with known K and D, ChArUco boards
partly hidden, OpenCV's real left images against the stereo calibration, and bad input through the CLI.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from conftest import shared_data
from pickplace.calibration.board_spec import BoardPoints, detect_board_points, parse_board_spec
from pickplace.calibration.mono import MonoCalibOptions, calibrate_camera, calibrate_from_points
from pickplace.calibration.stereo import StereoCalibOptions, calibrate_stereo
from pickplace.camera import Camera, read_camera_yaml
from pickplace.cli import main
from pickplace.errors import InputError
from pickplace.sim.board_images import MonoSimOptions, simulate_camera_calibration
from pickplace.sim.render import RenderOptions

CHARUCO = "charuco:11x8:0.030:0.022:DICT_5X5_100"
CAM = Camera.from_intrinsics(1000.0, 1000.0, 640.0, 360.0, (-0.1, 0.05, 0.0, 0.0, 0.0), (1280, 720))
RENDER = RenderOptions(
    supersample=2, noise_sigma=1.5, ambient=0.75, diffuse=0.3, background_bgr=(110, 110, 110), gray=True
)


# ------------------------------------------------------------------------------ board specs
@pytest.mark.parametrize(
    "text",
    [
        "9x6",
        "chessboard:9x6:0.025",
        CHARUCO,
        "charuco:5x7:0.04:0.03:DICT_4X4_50:legacy",
        "charuco:12x9:0.06:0.045:DICT_APRILTAG_36h11",
    ],
)
def test_board_spec_round_trip(text):
    spec = parse_board_spec(text)
    assert parse_board_spec(spec.text()) == spec


def test_board_spec_sizes():
    c = parse_board_spec(CHARUCO)
    assert c.inner == (10, 7) and c.n_corners == 70
    obj = c.object_points()
    assert obj.shape == (70, 3)
    # OpenCV's ChArUco frame: the first inner corner one square from the outer corner, row-major
    np.testing.assert_allclose(obj[0], [0.03, 0.03, 0.0])
    np.testing.assert_allclose(obj[1] - obj[0], [0.03, 0.0, 0.0])
    np.testing.assert_allclose(obj[10] - obj[0], [0.0, 0.03, 0.0])
    ch = parse_board_spec("9x6", 0.025)
    assert ch.object_points().shape == (54, 3) and ch.square_m == 0.025


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("9by6", "COLSxROWS"),
        ("2x6", "at least 3x3"),
        ("charuco:11x8:0.030:0.022", "charuco:COLSxROWS"),
        ("charuco:11x8:0.030:0.040:DICT_5X5_100", "smaller than the square"),
        ("charuco:11x8:0.030:0.022:DICT_5X5_77", "unknown ArUco dictionary"),
        ("charuco:30x30:0.030:0.022:DICT_4X4_50", "has 50 markers"),
        ("chessboard:9x6:-1", "positive"),
        ("charuco:11x8:0.030:0.022:DICT_5X5_100:old", "legacy"),
    ],
)
def test_bad_board_spec_says_what_is_wrong(text, words):
    with pytest.raises(InputError, match=words):
        parse_board_spec(text)


def test_square_given_twice_must_agree():
    with pytest.raises(InputError, match="differs"):
        parse_board_spec("chessboard:9x6:0.025", 0.03)


# ------------------------------------------------------------------------------ simulated views
@pytest.fixture(scope="module")
def charuco_hidden(tmp_path_factory) -> tuple[Path, dict]:
    out = tmp_path_factory.mktemp("charuco")
    opt = MonoSimOptions(n_views=20, hide_fraction=1 / 3, render=RENDER)
    truth = simulate_camera_calibration(out, CAM, parse_board_spec(CHARUCO), seed=0, options=opt)
    return out, truth


def test_charuco_with_a_third_hidden_recovers_the_focal_length(charuco_hidden):
    folder, truth = charuco_hidden
    spec = parse_board_spec(CHARUCO)
    c = calibrate_camera(folder, spec)
    assert c.ok, c.errors
    assert len(c.views_used()) == 20
    # every view lost about a third of its corners to the plate, and was used with the rest
    assert max(v.corners for v in c.views) < spec.n_corners
    assert np.median([v.corners for v in c.views]) < 0.8 * spec.n_corners
    K = np.asarray(truth["K"])
    assert abs(c.K[0, 0] / K[0, 0] - 1) < 1e-3
    assert abs(c.K[1, 1] / K[1, 1] - 1) < 1e-3
    assert np.abs(c.K[:2, 2] - K[:2, 2]).max() < 1.5
    assert c.rms < 0.2
    # the uncertainty it reports covers the error it made
    assert abs(c.K[0, 0] - K[0, 0]) < 4 * c.std[0]


def test_charuco_corners_are_where_the_truth_projects_them(charuco_hidden):
    folder, truth = charuco_hidden
    spec = parse_board_spec(CHARUCO)
    obj = spec.object_points()
    for v in truth["views"][:3]:
        bp = detect_board_points(folder / v["image"], spec)
        T = np.asarray(v["T_cam_board"])
        uv, _ = cv2.projectPoints(obj[bp.ids], cv2.Rodrigues(T[:3, :3])[0], T[:3, 3], CAM.K, CAM.D)
        err = np.linalg.norm(uv.reshape(-1, 2) - bp.uv, axis=1)
        assert np.sqrt(np.mean(err**2)) < 0.2


def _projected_views(model: str, K, D, n: int, rng, noise: float = 0.2) -> list[BoardPoints]:
    spec = parse_board_spec(CHARUCO)
    obj = spec.object_points()
    views = []
    for _ in range(n):
        rvec = rng.normal(size=3) * 0.35
        tvec = np.array([rng.uniform(-0.12, 0.0), rng.uniform(-0.1, 0.0), rng.uniform(0.35, 0.6)])
        if model == "fisheye":
            uv, _ = cv2.fisheye.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, K, D)
        else:
            uv, _ = cv2.projectPoints(obj, rvec, tvec, K, D)
        uv = uv.reshape(-1, 2) + rng.normal(scale=noise, size=(len(obj), 2))
        keep = rng.random(len(obj)) > 0.2  # ChArUco: any subset of the corners
        views.append(BoardPoints(np.flatnonzero(keep), uv[keep]))
    return views


@pytest.mark.parametrize(
    ("model", "D"),
    [
        ("rational", np.array([0.2, -0.1, 0.0005, -0.0003, 0.01, 0.5, -0.05, 0.02])),
        ("fisheye", np.array([0.05, -0.02, 0.01, -0.003])),
    ],
)
def test_rational_and_fisheye_models_recover_the_truth(model, D):
    K = np.array([[700.0, 0, 650], [0, 702.0, 370], [0, 0, 1]])
    views = _projected_views(model, K, D, 25, np.random.default_rng(3))
    c = calibrate_from_points(views, (1280, 720), parse_board_spec(CHARUCO), MonoCalibOptions(model=model))
    assert c.ok, c.errors
    assert c.D.size == D.size
    assert np.abs(c.K[:2, 2] - K[:2, 2]).max() < 1.5
    assert abs(c.K[0, 0] / 700 - 1) < 1e-3
    assert 0.24 < c.rms < 0.3  # the 0.2 px per coordinate put in (0.28 px per corner), no more
    # the model predicts: noise-free boards at new poses, their pose found with the estimated model,
    # reproject within 0.1 px
    obj = parse_board_spec(CHARUCO).object_points()
    for v in _projected_views(model, K, D, 5, np.random.default_rng(99), noise=0.0):
        o = obj[v.ids]
        if model == "fisheye":
            _, rv, tv = cv2.fisheye.solvePnP(o.reshape(-1, 1, 3), v.uv.reshape(-1, 1, 2), c.K, c.D)
            uv, _ = cv2.fisheye.projectPoints(o.reshape(-1, 1, 3), rv, tv, c.K, c.D)
        else:
            _, rv, tv = cv2.solvePnP(o, v.uv, c.K, c.D, flags=cv2.SOLVEPNP_ITERATIVE)
            uv, _ = cv2.projectPoints(o, rv, tv, c.K, c.D)
        assert np.sqrt(np.mean(np.sum((uv.reshape(-1, 2) - v.uv) ** 2, axis=1))) < 0.1


def test_a_view_with_few_corners_is_left_out_and_named():
    views = _projected_views("plumb_bob", CAM.K, CAM.D, 12, np.random.default_rng(1))
    views[4] = BoardPoints(views[4].ids[:5], views[4].uv[:5])
    views[7] = None
    c = calibrate_from_points(views, CAM.image_size, parse_board_spec(CHARUCO))
    reasons = {v.name: v.reason for v in c.views_rejected()}
    assert reasons == {"view0004": "5 corners, fewer than 8", "view0007": "board not found"}


def test_a_mismeasured_view_is_rejected_with_its_error():
    views = _projected_views("plumb_bob", CAM.K, CAM.D, 15, np.random.default_rng(2))
    v = views[6]
    views[6] = BoardPoints(v.ids, v.uv + np.random.default_rng(0).normal(scale=4.0, size=v.uv.shape))
    c = calibrate_from_points(views, CAM.image_size, parse_board_spec(CHARUCO))
    assert [r.name for r in c.views_rejected()] == ["view0006"]
    assert "RMS" in c.views_rejected()[0].reason
    assert abs(c.K[0, 0] / 1000 - 1) < 2e-3


def test_copies_of_one_view_fail_the_diversity_check():
    views = _projected_views("plumb_bob", CAM.K, CAM.D, 1, np.random.default_rng(5)) * 8
    c = calibrate_from_points(views, CAM.image_size, parse_board_spec(CHARUCO))
    assert not c.ok
    assert any("distinct views" in e for e in c.errors)


# ------------------------------------------------------------------------------ real images
def test_left_images_agree_with_the_stereo_calibration():
    d = shared_data("opencv_stereo")
    lefts = sorted(d.glob("left*.jpg"))
    spec = parse_board_spec("9x6", 1.0)
    mono = calibrate_camera(lefts, spec)
    assert mono.ok and len(mono.views_used()) == len(lefts)
    # the stereo calibration's first step is this mono calibration: the same numbers
    fixed = calibrate_stereo(d, (9, 6), 1.0, StereoCalibOptions(joint_refine=False))
    np.testing.assert_allclose(mono.K, fixed.rig.left.K, rtol=1e-6)
    np.testing.assert_allclose(mono.D, fixed.rig.left.D, rtol=1e-5, atol=1e-8)
    # after the joint refinement with the right camera, within 3 sigma of the mono uncertainty
    stereo = calibrate_stereo(d, (9, 6), 1.0)
    Ks = stereo.rig.left.K
    got = np.array([mono.K[0, 0], mono.K[1, 1], mono.K[0, 2], mono.K[1, 2]])
    ref = np.array([Ks[0, 0], Ks[1, 1], Ks[0, 2], Ks[1, 2]])
    assert (np.abs(got - ref) < 3 * mono.std[:4]).all(), (got - ref, mono.std[:4])


# ------------------------------------------------------------------------------ CLI
def run(argv, capsys) -> tuple[int, str, str]:
    capsys.readouterr()
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def test_cli_writes_camera_yaml_ros_and_report(charuco_hidden, tmp_path, capsys):
    folder, truth = charuco_hidden
    out = tmp_path / "camera.yaml"
    rc, stdout, err = run(
        [
            "calibrate",
            "camera",
            "--images",
            folder,
            "--board",
            CHARUCO,
            "--out",
            out,
            "--report",
            tmp_path / "rep" / "r.md",
            "--ros",
            tmp_path / "ros",
        ],
        capsys,
    )
    assert rc == 0, err
    assert "20/20 views used" in stdout
    cal = read_camera_yaml(out)
    assert cal.model == "plumb_bob" and cal.image_size == (1280, 720)
    assert abs(cal.K[0, 0] / 1000 - 1) < 1e-3
    assert cal.extra["views_used"][0]["corners"] > 0
    ros = __import__("yaml").safe_load((tmp_path / "ros" / "camera.yaml").read_text())
    np.testing.assert_allclose(np.reshape(ros["camera_matrix"]["data"], (3, 3)), cal.K)
    assert ros["distortion_model"] == "plumb_bob"
    assert (tmp_path / "rep" / "r_residuals.png").stat().st_size > 1000


def test_cli_wrong_dictionary_names_the_one_in_the_images(charuco_hidden, tmp_path, capsys):
    folder, _ = charuco_hidden
    rc, _, err = run(
        [
            "calibrate",
            "camera",
            "--images",
            folder,
            "--board",
            CHARUCO.replace("5X5", "4X4"),
            "--out",
            tmp_path / "c.yaml",
        ],
        capsys,
    )
    assert rc == 2
    assert len(err.strip().splitlines()) == 1
    assert "DICT_5X5_" in err and "--board" in err
    assert not (tmp_path / "c.yaml").exists()


def test_cli_images_of_two_sizes_and_bad_spec(charuco_hidden, tmp_path, capsys):
    folder, _ = charuco_hidden
    mixed = tmp_path / "mixed"
    mixed.mkdir()
    for p in sorted((folder / "images").glob("*.png"))[:6]:
        (mixed / p.name).write_bytes(p.read_bytes())
    small = cv2.resize(cv2.imread(str(mixed / "0000.png")), (640, 360))
    cv2.imwrite(str(mixed / "0003.png"), small)
    rc, _, err = run(
        ["calibrate", "camera", "--images", mixed, "--board", CHARUCO, "--out", tmp_path / "c.yaml"], capsys
    )
    assert rc == 2 and len(err.strip().splitlines()) == 1
    assert str(mixed / "0003.png") in err and "640x360" in err
    rc, _, err = run(
        ["calibrate", "camera", "--images", mixed, "--board", "charuco:11x8", "--out", tmp_path / "c.yaml"],
        capsys,
    )
    assert rc == 2 and "charuco:COLSxROWS" in err
    rc, _, err = run(
        ["calibrate", "camera", "--images", mixed, "--board", "9x6", "--out", tmp_path / "c.yaml"], capsys
    )
    assert rc == 2 and "--square" in err


def test_cli_failed_check_writes_nothing_and_keeps_the_earlier_file(tmp_path, capsys):
    # eight copies of one image: the views constrain nothing, exit 1, the earlier camera.yaml survives
    src = sorted(shared_data("opencv_stereo").glob("left*.jpg"))[0]
    same = tmp_path / "same"
    same.mkdir()
    for k in range(8):
        (same / f"{k:02d}.jpg").write_bytes(src.read_bytes())
    out = tmp_path / "camera.yaml"
    out.write_text("earlier result\n")
    rc, _, err = run(
        ["calibrate", "camera", "--images", same, "--board", "9x6", "--square", "1", "--out", out], capsys
    )
    assert rc == 1
    assert "distinct views" in err
    assert out.read_text() == "earlier result\n"
