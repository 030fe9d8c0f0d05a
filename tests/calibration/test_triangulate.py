"""Triangulation against known 3D points (the rig of workcells/ur5_table.yaml, with its distortion)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pickplace.calibration.triangulate import (
    correct_matches,
    epipolar_distances,
    reprojection_errors,
    triangulate,
    triangulate_ideal,
    triangulate_rectified,
    undistort_pixels,
)
from pickplace.camera import Camera, StereoRig
from stereo_synth import ur5_like_rig


@pytest.fixture(scope="module")
def scene():
    rig = ur5_like_rig()
    rng = np.random.default_rng(7)
    n = 1500
    X = np.column_stack([rng.uniform(-0.6, 0.6, n), rng.uniform(-0.35, 0.35, n), rng.uniform(0.6, 2.0, n)])
    ul, ur = rig.project(X)
    return rig, X, ul, ur, rng


def test_exact_pixels_give_exact_points(scene):
    rig, X, ul, ur, _ = scene
    for correct in (True, False):
        Y = triangulate(rig, ul, ur, correct=correct)
        assert Y.shape == X.shape and Y.dtype == np.float64
        assert np.abs(Y - X).max() < 1e-7
    np.testing.assert_allclose(reprojection_errors(rig, X, ul, ur), 0.0, atol=1e-7)
    assert epipolar_distances(rig, ul, ur).max() < 1e-6


def test_ideal_pixels_triangulate_as_the_raw_ones(scene):
    rig, X, ul, ur, rng = scene
    nl, nr = ul + rng.normal(0, 0.3, ul.shape), ur + rng.normal(0, 0.3, ur.shape)
    il, ir = undistort_pixels(rig.left, nl), undistort_pixels(rig.right, nr)
    for correct in (True, False):
        Y = triangulate_ideal(rig, il, ir, correct=correct)
        assert np.abs(Y - triangulate(rig, nl, nr, correct=correct)).max() < 1e-12
    Y = triangulate_ideal(rig, undistort_pixels(rig.left, ul), undistort_pixels(rig.right, ur))
    assert np.abs(Y - X).max() < 1e-7
    assert triangulate_ideal(rig, np.zeros((0, 2)), np.zeros((0, 2))).shape == (0, 3)
    with pytest.raises(ValueError, match="differ in shape"):
        triangulate_ideal(rig, il[:3], ir[:2])


def test_noisy_pixels(scene):
    rig, X, ul, ur, rng = scene
    sigma = 0.3
    nl = ul + rng.normal(0, sigma, ul.shape)
    nr = ur + rng.normal(0, sigma, ur.shape)
    Y = triangulate(rig, nl, nr)
    # depth error of a stereo point: z^2 / (f b) * disparity error; 2 m, f 1100, b 0.12 -> ~1.3 cm/px
    depth_err = np.abs(Y[:, 2] - X[:, 2])
    expected = X[:, 2] ** 2 / (1100 * 0.12) * sigma * np.sqrt(2)
    assert np.median(depth_err / expected) < 1.0
    # corrected matches lie on the epipolar lines: reprojection of X is consistent with both images
    err = reprojection_errors(rig, Y, nl, nr)
    assert 0.5 * sigma < np.sqrt(np.mean(err**2)) * np.sqrt(2) < 1.5 * sigma
    d = epipolar_distances(rig, nl, nr)
    assert 0.3 * sigma < d.mean() < 1.5 * sigma


def test_niter2_equals_opencv_correct_matches(scene):
    rig, _, ul, ur, rng = scene
    il = undistort_pixels(rig.left, ul + rng.normal(0, 1.0, ul.shape))
    ir = undistort_pixels(rig.right, ur + rng.normal(0, 1.0, ur.shape))
    F = rig.fundamental()
    a1, b1 = correct_matches(F, il, ir, "niter2")
    a2, b2 = correct_matches(F, il, ir, "opencv")
    assert np.abs(a1 - a2).max() < 1e-6 and np.abs(b1 - b2).max() < 1e-6
    h1 = np.column_stack([a1, np.ones(len(a1))])
    h2 = np.column_stack([b1, np.ones(len(b1))])
    assert np.abs(np.sum(h2 * (h1 @ F.T), axis=1)).max() < 1e-9
    with pytest.raises(ValueError):
        correct_matches(F, il, ir, "nope")


def test_compiled_correction_equals_the_numpy_one(scene):
    # triangulate_ideal corrects point by point in compiled code: the numpy correct_matches and
    # cv2.triangulatePoints give the same points
    rig, _, ul, ur, rng = scene
    il = undistort_pixels(rig.left, ul) + rng.normal(0, 0.7, ul.shape)
    ir = undistort_pixels(rig.right, ur) + rng.normal(0, 0.7, ur.shape)
    cl, cr = correct_matches(rig.fundamental(), il, ir)
    assert np.isfinite(cl).all() and np.abs(cl - il).max() > 0.1  # (the correction moved them)
    P1 = rig.left.K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    P2 = rig.right.K @ np.hstack([rig.R, rig.T.reshape(3, 1)])
    Xh = cv2.triangulatePoints(P1, P2, cl.T.copy(), cr.T.copy())
    ref = (Xh[:3] / Xh[3]).T
    got = triangulate_ideal(rig, il, ir)
    assert np.abs(got - ref).max() < 1e-12 * max(1.0, np.abs(ref).max())


def test_rig_matrices_made_once_follow_the_rig():
    # the fundamental and projection matrices are kept per rig while its values hold; a caller's copy
    # may be written, and a rig changed in place is asked again
    rig = ur5_like_rig()
    F = rig.fundamental()
    ref = np.linalg.inv(rig.right.K).T @ rig.essential() @ np.linalg.inv(rig.left.K)
    assert np.allclose(F, ref / ref[2, 2], rtol=1e-12, atol=0)
    F[:] = 0.0
    assert np.array_equal(rig.fundamental(), ref / ref[2, 2])
    X = np.array([[0.1, -0.05, 1.1], [-0.2, 0.1, 0.9]])

    def ideal():
        ul, ur = rig.project(X)
        return undistort_pixels(rig.left, ul), undistort_pixels(rig.right, ur)

    assert np.abs(triangulate_ideal(rig, *ideal()) - X).max() < 1e-9
    rig.T[0] += 0.01  # a changed baseline: new matrices, the same points from the new projections
    ref2 = np.linalg.inv(rig.right.K).T @ rig.essential() @ np.linalg.inv(rig.left.K)
    assert np.array_equal(rig.fundamental(), ref2 / ref2[2, 2]) and not np.allclose(
        ref2 / ref2[2, 2], ref / ref[2, 2]
    )
    assert np.abs(triangulate_ideal(rig, *ideal()) - X).max() < 1e-9


def test_undistort_criterion_converges_with_strong_distortion():
    cam = Camera.from_intrinsics(600, 600, 640, 360, [-0.42, 0.25, 0.001, -0.001, -0.08], (1280, 720))
    g = np.mgrid[-0.95:0.96:0.1, -0.5:0.51:0.1].reshape(2, -1).T
    p = np.column_stack([g, np.ones(len(g))])
    uv = cam.project(p)
    ideal = g * 600 + [640, 360]
    ours = np.abs(undistort_pixels(cam, uv) - ideal).max()
    default = np.abs(
        cv2.undistortPoints(uv.reshape(-1, 1, 2), cam.K, cam.D, P=cam.K).reshape(-1, 2) - ideal
    ).max()
    assert ours < 1e-6
    assert default > 100 * ours  # OpenCV's 5 fixed iterations stop short near the corners


def test_rectified_forms_and_the_rectified_frame_trap(scene):
    rig, X, ul, ur, _ = scene
    rect = rig.rectification()
    lr = undistort_pixels(rig.left, ul, P=rect.P1, R=rect.R1)
    rr = undistort_pixels(rig.right, ur, P=rect.P2, R=rect.R2)
    assert np.abs(lr[:, 1] - rr[:, 1]).max() < 1e-6  # rows aligned
    disp = lr[:, 0] - rr[:, 0]
    for M in (rect.P2, rect.Q):
        np.testing.assert_allclose(triangulate_rectified(rect.P1, M, lr, disp, R1=rect.R1), X, atol=1e-7)
    # without R1 the points are in the rectified left frame, R1 @ x_cam
    Xr = triangulate_rectified(rect.P1, rect.P2, lr, disp)
    np.testing.assert_allclose(Xr, X @ rect.R1.T, atol=1e-7)
    # the same trap through plain cv2.triangulatePoints with P1, P2
    h = cv2.triangulatePoints(rect.P1, rect.P2, lr.T.copy(), rr.T.copy())
    np.testing.assert_allclose((h[:3] / h[3]).T, X @ rect.R1.T, atol=1e-7)
    assert np.abs(Xr - X).max() > 1e-3  # the rig has a real rotation, so the trap is visible


def test_shapes_and_errors(scene):
    rig = scene[0]
    assert triangulate(rig, np.zeros((0, 2)), np.zeros((0, 2))).shape == (0, 3)
    one = triangulate(rig, scene[2][:1].reshape(1, 1, 2), scene[3][:1])  # OpenCV's (N, 1, 2) accepted
    assert one.shape == (1, 3)
    with pytest.raises(ValueError):
        triangulate(rig, scene[2][:3], scene[3][:4])
    with pytest.raises(ValueError):
        triangulate_rectified(np.eye(3, 4), np.eye(3), np.zeros((2, 2)), np.zeros(2))


def test_units_follow_the_baseline():
    rig = ur5_like_rig()
    mm = StereoRig(rig.left, rig.right, rig.R, rig.T * 1000.0)
    X = np.array([[0.1, -0.05, 1.2], [0.0, 0.0, 0.8]])
    ul, ur = rig.project(X)
    np.testing.assert_allclose(triangulate(mm, ul, ur), X * 1000.0, atol=1e-6)
