"""Chessboard detection on OpenCV's real sample pairs and on rendered boards with known corners."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import shared_data
from pickplace.calibration.board import (
    BoardDetection,
    BoardDetectOptions,
    board_points,
    board_symmetric,
    consistent_pair_order,
    detect_board,
    find_board_pattern,
    grid_orders,
    load_gray,
)
from pickplace.errors import InputError
from stereo_synth import BoardRenderer, board_poses, project_board, ur5_like_rig

PAIRS = ["01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"]


@pytest.fixture(scope="module")
def opencv_dets():
    d = shared_data("opencv_stereo")
    out = {}
    for k in PAIRS:
        out[k] = (detect_board(d / f"left{k}.jpg", (9, 6)), detect_board(d / f"right{k}.jpg", (9, 6)))
    return d, out


def test_detects_all_opencv_pairs(opencv_dets):
    _, dets = opencv_dets
    methods = []
    for left, right in dets.values():
        for det in (left, right):
            assert isinstance(det, BoardDetection)
            assert det.corners.shape == (54, 2) and det.corners.dtype == np.float64
            assert det.pattern == (9, 6)
            methods.append(det.method)
    # SB finds 25 of 26; right09 needs the classic fallback (measured)
    assert methods.count("sb") >= 24 and "classic" in methods


def test_classic_and_sb_agree_on_order(opencv_dets):
    d, _ = opencv_dets
    for k in ("01", "05", "13"):
        sb = detect_board(d / f"right{k}.jpg", (9, 6), BoardDetectOptions(use_classic=False))
        cl = detect_board(d / f"right{k}.jpg", (9, 6), BoardDetectOptions(use_sb=False))
        diff = np.linalg.norm(sb.corners - cl.corners, axis=1)
        # without the canonical order the classic detector starts at the opposite corner (~300 px)
        assert diff.max() < 5.0, k
        raw = detect_board(d / f"right{k}.jpg", (9, 6), BoardDetectOptions(use_sb=False, canonical=False))
        assert np.linalg.norm(raw.corners[::-1] - sb.corners, axis=1).max() < 5.0


def test_first_corner_order_matches_between_pair(opencv_dets):
    _, dets = opencv_dets
    for left, right in dets.values():
        # the rig is nearly parallel: the first-to-last corner vector points the same way in both
        vl = left.corners[-1] - left.corners[0]
        vr = right.corners[-1] - right.corners[0]
        assert vl @ vr / np.linalg.norm(vl) / np.linalg.norm(vr) > 0.9


def test_auto_pattern_and_wrong_size(opencv_dets):
    d, _ = opencv_dets
    det = detect_board(d / "left03.jpg", None)
    assert det is not None and det.pattern == (9, 6)
    imgs = [d / f"left{k}.jpg" for k in PAIRS[:5]]
    assert find_board_pattern(imgs) == (9, 6)
    # too small a pattern: SB "succeeds" on a sub-grid; check_larger reports the real board
    sub = detect_board(d / "left01.jpg", (6, 5), BoardDetectOptions(check_larger=True))
    assert sub is not None and sub.corners.shape == (30, 2)
    assert sub.larger_pattern is not None and sorted(sub.larger_pattern) == [6, 9]
    full = detect_board(d / "left01.jpg", (9, 6), BoardDetectOptions(check_larger=True))
    assert full.larger_pattern is None


def test_no_board():
    assert detect_board(np.full((240, 320), 128, np.uint8), (9, 6)) is None
    assert detect_board(np.full((240, 320, 3), 128, np.uint8), None) is None
    with pytest.raises(InputError):
        find_board_pattern([np.zeros((100, 100), np.uint8)])
    with pytest.raises(InputError):
        load_gray("/nonexistent/image.png")


def test_grid_orders_and_symmetry():
    assert board_symmetric((8, 6)) and board_symmetric((9, 7)) and not board_symmetric((9, 6))
    for pat, n in (((9, 6), 4), ((5, 5), 8)):
        orders = grid_orders(pat)
        assert len(orders) == n
        assert len({o.tobytes() for o in orders}) == n
        for o in orders:
            assert sorted(o.tolist()) == list(range(pat[0] * pat[1]))
    P = board_points((4, 3), 0.5)
    assert P.shape == (12, 3) and np.allclose(P[1], [0.5, 0, 0]) and np.allclose(P[4], [0, 0.5, 0])


def test_consistent_pair_order_real_flip(opencv_dets):
    import cv2

    _, dets = opencv_dets
    ul = np.vstack([v[0].corners for v in dets.values()])
    ur = np.vstack([v[1].corners for v in dets.values()])
    F, _ = cv2.findFundamentalMat(ul, ur, cv2.FM_8POINT)
    left, right = dets["04"]
    for p in grid_orders((9, 6))[1:]:
        flipped = BoardDetection(right.corners[p].copy(), right.pattern, right.method)
        for f in (None, F):
            fixed = consistent_pair_order(left, flipped, F=f)
            np.testing.assert_allclose(fixed.corners, right.corners)
    assert consistent_pair_order(left, right) is right


def test_symmetric_board_rendered_pair():
    """An 8x6 board (180-degree symmetric): after consistent_pair_order both images agree with truth."""
    rig = ur5_like_rig((640, 360))
    pattern, square = (8, 6), 0.04
    rl = BoardRenderer(rig.left, pattern, square)
    rr = BoardRenderer(rig.right, pattern, square)
    n_checked = 0
    for T in board_poses(4, seed=3, pattern=pattern, square=square):
        ul, ur, inside = project_board(rig, T, pattern, square)
        if not inside:
            continue
        dl = detect_board(rl.render(T), pattern)
        dr = detect_board(rr.render(rig.T_right_left @ T), pattern)
        if dl is None or dr is None:
            continue
        # align the left detection with the truth (the board frame itself is ambiguous), then the right
        best = min(grid_orders(pattern), key=lambda p: np.abs(dl.corners[p] - ul).max())
        dl = BoardDetection(dl.corners[best], pattern, dl.method)
        assert np.abs(dl.corners - ul).max() < 1.0
        for f in (None, rig.fundamental()):
            fixed = consistent_pair_order(dl, dr, F=f)
            assert np.abs(fixed.corners - ur).max() < 1.0
        n_checked += 1
    assert n_checked >= 2


def test_canonical_order_is_the_simulator_board_frame():
    """Both detectors return corner k at the board-frame point k of pickplace.sim's printed board."""
    sim = pytest.importorskip("pickplace.sim.render")
    rig = ur5_like_rig((640, 360))
    opts = sim.RenderOptions()
    r = sim.Renderer(rig.left, opts.supersample)
    for pattern in ((9, 6), (8, 5)):
        for T in board_poses(2, 2, pattern, 0.04, z_range=(0.7, 1.0), tilt_deg=30):
            ul, _, inside = project_board(rig, T, pattern, 0.04)
            if not inside:
                continue
            im = r.render([sim.BoardPrim(np.eye(4), pattern[0], pattern[1], 0.04)], T, opts)
            for opt in (BoardDetectOptions(use_classic=False), BoardDetectOptions(use_sb=False)):
                det = detect_board(im, pattern, opt)
                assert det is not None
                assert np.abs(det.corners - ul).max() < 0.5, (pattern, opt.use_sb)


@pytest.fixture(scope="module")
def large_board_images():
    """A 28x17 board (inner corners) rendered far and tilted (10-13 px squares), noisy, unevenly lit: SB's
    CALIB_CB_LARGER alone returned 8x3, 12x3, 14x3 or a broken 29x3 grid on such views (run to run)."""
    from pickplace.geometry import make_T, rpy_to_R
    from stereo_synth import BoardRenderer, ur5_like_rig

    pattern, sq = (28, 17), 0.02
    br = BoardRenderer(ur5_like_rig((1280, 720)).left, pattern, sq, px_per_square=24)
    centre = np.array([(pattern[0] - 1) * sq / 2, (pattern[1] - 1) * sq / 2, 0.0])
    rng = np.random.default_rng(0)
    out = []
    for k in range(7):
        rx, ry = rng.uniform(-0.6, 0.6, 2)
        z = rng.uniform(0.9, 1.8)
        R = rpy_to_R([rx, ry, rng.uniform(-0.4, 0.4)])
        t = np.array([rng.uniform(-0.1, 0.1), rng.uniform(-0.05, 0.05), z]) - R @ centre
        img = br.render(make_T(R, t), noise_sigma=6.0, rng=np.random.default_rng(k))
        light = np.linspace(0.55, 1.1, img.shape[1])[None, :]
        if k in (2, 6):  # views where CALIB_CB_LARGER alone stopped early
            out.append(np.clip(img * light, 0, 255).astype(np.uint8))
    return out


def test_auto_finds_the_whole_large_board(large_board_images):
    for img in large_board_images:
        det = detect_board(img, None)
        assert det is not None and det.pattern == (28, 17)
    assert find_board_pattern(large_board_images) == (28, 17)


def test_auto_says_when_it_cannot_tell_the_size(opencv_dets, large_board_images):
    d, _ = opencv_dets
    imgs = [large_board_images[0], d / "left01.jpg"]  # a 28x17 board and a 9x6 one: no answer
    with pytest.raises(
        InputError, match=r"cannot tell the board's size .*28x17 in 1, 9x6 in 1.*give the size"
    ):
        find_board_pattern(imgs)
