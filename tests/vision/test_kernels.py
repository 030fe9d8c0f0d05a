"""The compiled detection kernels (pickplace.vision._kernels) against plain numpy/scipy computations of
the same quantities, and the silhouette fit through them against a known pose."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import map_coordinates
from scipy.optimize._numdiff import approx_derivative

from pickplace.geometry import make_T, rotvec_to_R, transform_points
from pickplace.vision._kernels import photo_image_pass
from pickplace.vision.detect_silhouette import (
    SilhouetteContext,
    SilhouetteOptions,
    _Fit,
    frame_from_normal,
    outline_points,
    table_frame,
)


@pytest.fixture(scope="module")
def wc():
    from pickplace.workcell import load_workcell

    return load_workcell("ur5_table", check_home=False)


def _ctx(wc):
    n, z = table_frame(wc)
    return SilhouetteContext(wc.stereo, wc.T_base_cam, np.linalg.inv(wc.T_base_cam), n, z)


def _contours(ctx, spec, T_base_objs, per_edge=6):
    """Points along the projected outline (convex hull) of each object, both images: a region's contour
    as the segmentation would give it, without noise."""
    import cv2

    out = []
    for i in (0, 1):
        pts = []
        for T in T_base_objs:
            uv = ctx.rig.project(transform_points(ctx.T_cam_base @ T, outline_points(spec, 24)))[i]
            h = cv2.convexHull(uv.astype(np.float32).reshape(-1, 1, 2)).reshape(-1, 2).astype(float)
            for a, b in zip(h, np.roll(h, -1, axis=0), strict=True):
                t = np.linspace(0, 1, per_edge, endpoint=False)[:, None]
                pts.append(a + t * (b - a))
        out.append(np.vstack(pts))
    return out


@pytest.mark.parametrize(
    ("name", "shared", "k"), [("blue_can", False, 1), ("red_box", True, 1), ("blue_can", False, 2)]
)
def test_silhouette_residuals_and_jacobian_match_numpy(wc, name, shared, k):
    ctx, spec = _ctx(wc), wc.object(name)
    h = spec.size[2] if spec.shape == "box" else spec.size[1]
    R = frame_from_normal(ctx.table_normal_base, 0.4)
    truth = [make_T(R, [0.45 + 0.09 * j, -0.1, wc.table.z_top + h / 2]) for j in range(k)]
    fit = _Fit(ctx, spec, _contours(ctx, spec, truth), SilhouetteOptions(), 0.4, shared)
    assert fit._kargs is not None
    rng = np.random.default_rng(5)
    for _ in range(4):
        x = np.concatenate([np.r_[T[:3, 3], [] if fit.sym else [0.4]] for T in truth])
        x = x + rng.normal(0, 0.004, x.size)
        r_kernel, r_numpy = fit.resid(x), fit._resid_numpy(x)
        # the numpy path builds its hulls in float32 (cv2.convexHull): 1e-4 px apart
        assert r_kernel.shape == r_numpy.shape
        assert np.abs(r_kernel - r_numpy).max() < 1e-3
        J = fit._jac(x)
        J_ref = approx_derivative(fit.resid, x, rel_step=1e-4, method="2-point")
        assert np.allclose(J, J_ref, rtol=1e-9, atol=1e-6)


def test_silhouette_fit_recovers_the_pose_through_the_kernel(wc):
    ctx, spec = _ctx(wc), wc.object("red_box")
    R = frame_from_normal(ctx.table_normal_base, 0.3)
    T = make_T(R, [0.5, -0.05, wc.table.z_top + spec.size[2] / 2])
    # the synthetic contour lies on the outline itself, not 0.6 px inside it as a segmented one
    fit = _Fit(ctx, spec, _contours(ctx, spec, [T]), SilhouetteOptions(contour_offset_px=0.0), 0.25)
    x = fit.solve([T[:3, 3] + [0.006, -0.004, 0.0]])
    assert np.linalg.norm(x[:3] - T[:3, 3]) < 2e-4 and abs(x[3] - 0.3) < np.radians(0.2)


@pytest.mark.parametrize(("name", "k"), [("blue_can", 1), ("red_box", 1), ("blue_can", 2)])
def test_silhouette_fit_kernel_takes_scipys_steps(wc, name, k):
    from scipy.optimize import least_squares

    from pickplace.vision.detect_silhouette import _DIFF_STEP

    ctx, spec = _ctx(wc), wc.object(name)
    h = spec.size[2] if spec.shape == "box" else spec.size[1]
    R = frame_from_normal(ctx.table_normal_base, 0.4)
    truth = [make_T(R, [0.45 + 0.09 * j, -0.1, wc.table.z_top + h / 2]) for j in range(k)]
    # a contour with noise and a bite out of it (an occluder), a start a few mm off
    rng = np.random.default_rng(3)
    cs = [c + rng.normal(0, 0.4, c.shape) for c in _contours(ctx, spec, truth)]
    cs[0] = cs[0][len(cs[0]) // 6 :]
    fit = _Fit(ctx, spec, cs, SilhouetteOptions(), 0.35)
    inits = [T[:3, 3] + rng.normal(0, 0.004, 3) for T in truth]
    x = fit.solve(inits)
    x0 = np.concatenate([np.r_[p, [] if fit.sym else [0.35]] for p in inits])
    scale = np.tile(np.r_[[0.01] * 3, [] if fit.sym else [0.1]], k)
    ref = least_squares(
        fit.resid, x0, jac=fit._jac, loss="soft_l1", f_scale=1.5, x_scale=scale, diff_step=_DIFF_STEP,
        xtol=2e-4, ftol=1e-3, max_nfev=fit.opt.max_nfev * k,
    ).x  # fmt: skip
    assert np.abs(x - ref).max() < 1e-7  # the same iterates, to rounding
    assert np.abs(x - x0).max() > 1e-3  # (and the fit moved)


def _numpy_pass(img, gx, gy, vmask, x0, y0, K, R, t, X, t_obj, tvals, ab, k, fit_gain, t_std, confirm):
    """The photometric pass written with numpy/scipy (bilinear = map_coordinates order 1, border
    replicated), as refine.photometric_refine computed it before the kernel."""
    Xk = X @ R.T + t
    u = K[0, 0] * Xk[:, 0] / Xk[:, 2] + K[0, 2] - x0
    v = K[1, 1] * Xk[:, 1] / Xk[:, 2] + K[1, 2] - y0
    val = map_coordinates(img.astype(np.float64), [v, u], order=1, mode="nearest")
    inside = (u >= 1) & (v >= 1) & (u < img.shape[1] - 2) & (v < img.shape[0] - 2)
    vi = np.clip(np.floor(v + 0.5).astype(int), 0, img.shape[0] - 1)
    ui = np.clip(np.floor(u + 0.5).astype(int), 0, img.shape[1] - 1)
    inside &= vmask[vi, ui] > 0
    ab = ab.copy()
    if fit_gain:
        A = np.column_stack([tvals[inside], np.ones(int(inside.sum()))])
        ab = np.linalg.lstsq(A, val[inside], rcond=None)[0]
    r = val - (ab[0] * tvals + ab[1])
    corr = float(np.corrcoef(val[inside], tvals[inside])[0, 1])
    confirmed = int(np.count_nonzero(inside & (np.abs(r) < confirm * max(ab[0], 0.0) * t_std)))
    Gx = map_coordinates(gx.astype(np.float64), [v, u], order=1, mode="nearest")
    Gy = map_coordinates(gy.astype(np.float64), [v, u], order=1, mode="nearest")
    iz = 1.0 / Xk[:, 2]
    fu, fv = Gx * K[0, 0] * iz, Gy * K[1, 1] * iz
    gX = np.column_stack([fu, fv, -(fu * Xk[:, 0] + fv * Xk[:, 1]) * iz]) @ R
    J = np.zeros((len(X), 10))
    J[:, 0:3] = gX
    J[:, 3:6] = np.cross(X - t_obj, gX)
    J[:, 6 + 2 * k] = -tvals
    J[:, 7 + 2 * k] = -1.0
    ar = np.abs(r)
    sig = 1.4826 * np.median(ar[inside]) + 1e-6
    wgt = np.where(ar <= 1.5 * sig, 1.0, 1.5 * sig / np.maximum(ar, 1e-12)) * inside
    Jw = J * wgt[:, None]
    return int(inside.sum()), ab, corr, confirmed, Jw.T @ J, Jw.T @ r


def test_photometric_pass_matches_numpy():
    import cv2

    rng = np.random.default_rng(2)
    img = cv2.GaussianBlur(rng.uniform(0, 255, (90, 120)).astype(np.float32), (0, 0), 2.0)
    gx = cv2.Sobel(img, cv2.CV_32F, 1, 0, ksize=3, scale=1 / 8)
    gy = cv2.Sobel(img, cv2.CV_32F, 0, 1, ksize=3, scale=1 / 8)
    vmask = np.full(img.shape, 255, np.uint8)
    vmask[30:50, 60:90] = 0  # an occluder
    K = np.array([[1100.0, 0, 640], [0, 1100.0, 360], [0, 0, 1]])
    x0, y0 = 600.0, 320.0
    T = make_T(rotvec_to_R([0.2, -0.1, 0.3]), [0.0, 0.0, 1.0])
    uv = np.column_stack([rng.uniform(-0.03, 0.03, 2000), rng.uniform(-0.025, 0.025, 2000)])
    X = transform_points(T, np.column_stack([uv, np.zeros(len(uv))]))
    tvals = rng.uniform(0, 200, len(X))
    tvals.setflags(write=False)  # as the detection passes them (the template's shared samples)
    t_std = float(np.std(tvals))
    for k, (R, t) in enumerate(
        [(np.eye(3), np.zeros(3)), (rotvec_to_R([0, 0.05, 0]), np.array([-0.01, 0, 0]))]
    ):
        for fit_gain in (True, False):
            ab = np.array([0.9, 12.0])
            JtJ, Jtr = np.zeros((10, 10)), np.zeros(10)
            ref = _numpy_pass(
                img, gx, gy, vmask, x0, y0, K, R, t, X, T[:3, 3], tvals, ab, k, fit_gain, t_std, 0.4
            )
            n_in, _, _ = photo_image_pass(
                img, gx, gy, vmask, x0, y0, K, R, t, X, T[:3, 3].copy(), tvals, ab, k, fit_gain, False,
                t_std, 0.4, JtJ, Jtr,
            )  # fmt: skip
            assert n_in == ref[0] and 300 < n_in < len(X)
            assert np.allclose(ab, ref[1], rtol=1e-9)
            assert np.allclose(JtJ, ref[4], rtol=1e-7, atol=1e-6 * np.abs(ref[4]).max())
            assert np.allclose(Jtr, ref[5], rtol=1e-7, atol=1e-6 * np.abs(ref[5]).max())
            # measuring: the correlation and the confirmed count, the gain and bias as given
            m_in, corr, conf = photo_image_pass(
                img, gx, gy, vmask, x0, y0, K, R, t, X, T[:3, 3].copy(), tvals, ab, k, False, True,
                t_std, 0.4, JtJ, Jtr,
            )  # fmt: skip
            assert m_in == n_in and abs(corr - ref[2]) < 1e-9 and conf == ref[3]


def test_warm_up_compiles_what_detection_calls():
    from pickplace.vision import _kernels

    _kernels.warm_up()  # the demo runs it in a second process, where an error would go unseen
    assert _kernels.silhouette_residuals.signatures and _kernels.photo_image_pass.signatures
    assert len(_kernels.photo_image_pass.signatures) == 1  # one specialisation: the detection's types


def test_full_resolution_region_is_find_blobs_joined():
    # the silhouette's lean region (outer contours, area and aspect filters, largest six, filled) is
    # what segment.find_blobs finds with the options it stood for, its parts joined
    import cv2

    from pickplace.vision.detect_silhouette import _outer_region
    from pickplace.vision.segment import SegmentOptions, find_blobs

    rng = np.random.default_rng(5)
    m = np.zeros((120, 160), np.uint8)
    cv2.ellipse(m, (50, 60), (30, 20), 20, 0, 360, 255, -1)
    cv2.rectangle(m, (100, 10), (150, 50), 255, -1)
    cv2.rectangle(m, (110, 20), (120, 30), 0, -1)  # a hole: filled in the region's mask
    cv2.line(m, (0, 110), (159, 110), 255, 1)  # a line: 1:100 sides and more, left out
    m[0:3, 150:160] = 255  # at the border
    for x, y in rng.integers(0, 120, (30, 2)):
        m[y, x + 20] = 255  # specks: below the area
    for min_area in (5.0, 40.0, 2000.0):
        fb = find_blobs(
            m, SegmentOptions(min_area_px=min_area, min_solidity=0.0, max_aspect=100.0, max_blobs=6)
        )
        got = _outer_region(m, min_area)
        if not fb:
            assert got is None
            continue
        contour, mask = got
        assert np.array_equal(contour, np.vstack([b.contour for b in fb]))
        ref = np.zeros_like(m)
        for b in fb:
            ref |= b.mask
        assert np.array_equal(mask, ref)
    assert len(find_blobs(m, SegmentOptions(min_area_px=5.0, min_solidity=0.0, max_aspect=100.0))) == 3
