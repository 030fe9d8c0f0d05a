"""Compiled (numba) inner loops of the detection stages.

- :func:`silhouette_residuals` / :func:`silhouette_jacobian`: the residuals of the silhouette fit of
  :mod:`pickplace.vision.detect_silhouette` (the objects' outlines projected through both cameras with
  OpenCV's 5-coefficient distortion, their convex hulls, the signed distance of each contour point to
  the union of the hulls, bounded as that module describes) and their forward-difference Jacobian with
  the step rule of ``scipy.optimize.least_squares(diff_step=...)``, in one call each: the numpy version
  spent 1 ms of Python per residual evaluation, and the fit makes ~40.
- :func:`silhouette_fit`: the fit itself, scipy's trust-region least squares step for step.
- :func:`photo_image_pass`: one image's part of an iteration of ``refine.photometric_refine``.
- :func:`hamming_knn2`: exact two nearest neighbours of binary descriptors (``features.DescriptorIndex``
  with ``exact=True``); :func:`lsh_knn2` FLANN's LSH search, result for result (the default).
- :func:`hsv_lut_masks`: several objects' HSV range masks in one pass (``segment.hsv_masks``).

Compiled once per machine (numba's on-disk cache next to this file, or in ``NUMBA_CACHE_DIR``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

__all__: list[str] = []  # compiled helpers of the vision modules; nothing public here


@njit(cache=True)
def _project(P, R, t, K, D):  # pragma: no cover - compiled
    """Points (N, 3) in the left camera frame -> distorted pixels (N, 2) of a camera at ``x = R p + t``."""
    n = P.shape[0]
    out = np.empty((n, 2))
    k1, k2, p1, p2, k3 = D[0], D[1], D[2], D[3], D[4]
    for i in range(n):
        X = R[0, 0] * P[i, 0] + R[0, 1] * P[i, 1] + R[0, 2] * P[i, 2] + t[0]
        Y = R[1, 0] * P[i, 0] + R[1, 1] * P[i, 1] + R[1, 2] * P[i, 2] + t[1]
        Z = R[2, 0] * P[i, 0] + R[2, 1] * P[i, 1] + R[2, 2] * P[i, 2] + t[2]
        iz = 1.0 / Z if Z != 0.0 else 1.0
        x = X * iz
        y = Y * iz
        r2 = x * x + y * y
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
        yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
        out[i, 0] = K[0, 0] * xd + K[0, 1] * yd + K[0, 2]
        out[i, 1] = K[1, 1] * yd + K[1, 2]
    return out


@njit(cache=True, inline="always")
def _turn(h, k, p, i):  # pragma: no cover - compiled
    """Cross product of the hull's last edge ``h[k-2] -> h[k-1]`` with ``h[k-2] -> p[i]`` (> 0: left)."""
    return (h[k - 1, 0] - h[k - 2, 0]) * (p[i, 1] - h[k - 2, 1]) - (h[k - 1, 1] - h[k - 2, 1]) * (
        p[i, 0] - h[k - 2, 0]
    )


@njit(cache=True)
def _hull(uv):  # pragma: no cover - compiled
    """Convex hull (M, 2) of points (N, 2), counter-clockwise in (x, y) (Andrew's monotone chain)."""
    n = uv.shape[0]
    o1 = np.argsort(uv[:, 1], kind="mergesort")
    o2 = np.argsort(uv[o1, 0], kind="mergesort")  # stable: by x, then y
    p = uv[o1[o2]]
    h = np.empty((2 * n, 2))
    k = 0
    for i in range(n):  # lower chain
        while k >= 2 and _turn(h, k, p, i) <= 0.0:
            k -= 1
        h[k, 0] = p[i, 0]
        h[k, 1] = p[i, 1]
        k += 1
    lo = k + 1
    for i in range(n - 2, -1, -1):  # upper chain
        while k >= lo and _turn(h, k, p, i) <= 0.0:
            k -= 1
        h[k, 0] = p[i, 0]
        h[k, 1] = p[i, 1]
        k += 1
    return h[: max(k - 1, 1)].copy()


@njit(cache=True)
def _dist_to_hull(c, hull, out):  # pragma: no cover - compiled
    """``out[i] = min(out[i], signed distance of c[i] to the convex hull)`` (negative inside): the
    largest signed distance to the edge lines, as ``detect_silhouette._dist_to_polygon``.
    """
    m = hull.shape[0]
    nx = np.empty(m)
    ny = np.empty(m)
    off = np.empty(m)
    q = 0
    for j in range(m):
        ax, ay = hull[j, 0], hull[j, 1]
        bx, by = hull[(j + 1) % m, 0], hull[(j + 1) % m, 1]
        ex, ey = bx - ax, by - ay
        ln = math.hypot(ex, ey)
        if ln <= 1e-9:
            continue
        # outward normal of a counter-clockwise (x, y) polygon
        nx[q] = ey / ln
        ny[q] = -ex / ln
        off[q] = nx[q] * ax + ny[q] * ay
        q += 1
    for i in range(c.shape[0]):
        d = -1e300
        for j in range(q):
            v = nx[j] * c[i, 0] + ny[j] * c[i, 1] - off[j]
            if v > d:
                d = v
        if q == 0:
            d = math.hypot(c[i, 0] - hull[0, 0], c[i, 1] - hull[0, 1])
        if d < out[i]:
            out[i] = d


@njit(cache=True)
def silhouette_residuals(
    x, npar, yaw0, R0, outline, R_cb, t_cb, Kl, Dl, Kr, Dr, R_rl, t_rl, c_left, c_right, par, normal
):  # pragma: no cover - compiled
    """Residuals of the silhouette fit of ``k = len(x) // npar`` objects of one kind.

    Parameters
    ----------
    x : ndarray, shape (k * npar,)
        Per object its base-frame position (3) and, for a box (``npar = 4``), its yaw.
    npar : int
        3 (cylinder: the rotation about the axis is arbitrary) or 4.
    yaw0 : float
    R0 : ndarray, shape (3, 3)
        The objects' rotation in the base frame at yaw ``yaw0`` (z along the table normal).
    outline : ndarray, shape (M, 3)
        Outline points in the object frame (``detect_silhouette.outline_points``).
    R_cb, t_cb : ndarray, shape (3, 3), (3,)
        ``T_cam_base`` (left camera).
    Kl, Dl, Kr, Dr : ndarray, shape (3, 3), (5,)
        Intrinsics and distortion of both cameras.
    R_rl, t_rl : ndarray, shape (3, 3), (3,)
        The left camera frame in the right one.
    c_left, c_right : ndarray, shape (N, 2), (N', 2)
        Contour points.
    par : ndarray, shape (6,)
        ``contour_offset_px, occlusion_px, gate_px (<= 0: right region not shared), rest weight
        (px per m; 0: no prior), rest height, 0``.
    normal : ndarray, shape (3,)
        Table normal in the base frame.

    Returns
    -------
    ndarray, shape (N + N' [+ k],)
    """
    k = x.shape[0] // npar
    nl, nr = c_left.shape[0], c_right.shape[0]
    dl = np.full(nl, 1e300)
    dr = np.full(nr, 1e300)
    M = outline.shape[0]
    P = np.empty((M, 3))
    I3 = np.eye(3)
    z3 = np.zeros(3)
    for o in range(k):
        xo = x[o * npar : (o + 1) * npar]
        if npar == 4:
            c, s = math.cos(xo[3] - yaw0), math.sin(xo[3] - yaw0)
        else:
            c, s = 1.0, 0.0
        # R_base_obj = R0 @ Rz; camera points: R_cb @ (R_base_obj @ p + x) + t_cb
        Rb = np.empty((3, 3))
        for a in range(3):
            Rb[a, 0] = R0[a, 0] * c + R0[a, 1] * s
            Rb[a, 1] = -R0[a, 0] * s + R0[a, 1] * c
            Rb[a, 2] = R0[a, 2]
        Rc = np.empty((3, 3))
        tc = np.empty(3)
        for a in range(3):
            for b in range(3):
                Rc[a, b] = R_cb[a, 0] * Rb[0, b] + R_cb[a, 1] * Rb[1, b] + R_cb[a, 2] * Rb[2, b]
            tc[a] = R_cb[a, 0] * xo[0] + R_cb[a, 1] * xo[1] + R_cb[a, 2] * xo[2] + t_cb[a]
        for i in range(M):
            for a in range(3):
                P[i, a] = (
                    Rc[a, 0] * outline[i, 0] + Rc[a, 1] * outline[i, 1] + Rc[a, 2] * outline[i, 2] + tc[a]
                )
        _dist_to_hull(c_left, _hull(_project(P, I3, z3, Kl, Dl)), dl)
        _dist_to_hull(c_right, _hull(_project(P, R_rl, t_rl, Kr, Dr)), dr)
    offset, tau, gate, w_rest, rest = par[0], par[1], par[2], par[3], par[4]
    n_rest = k if w_rest > 0.0 else 0
    r = np.empty(nl + nr + n_rest)
    for i in range(nl + nr):
        v = (dl[i] if i < nl else dr[i - nl]) + offset
        if i >= nl and gate > 0.0 and v > gate:  # a shared right region: another object's outline
            v = gate * (1.0 + math.tanh(v / gate - 1.0))
        if v < 0.0:  # inside the model: perhaps an occlusion edge, so bounded
            v = tau * math.tanh(v / tau)
        r[i] = v
    for o in range(n_rest):
        z = x[o * npar] * normal[0] + x[o * npar + 1] * normal[1] + x[o * npar + 2] * normal[2]
        r[nl + nr + o] = w_rest * (z - rest)
    return r


@njit(cache=True)
def silhouette_jacobian(
    x, npar, yaw0, R0, outline, R_cb, t_cb, Kl, Dl, Kr, Dr, R_rl, t_rl, c_left, c_right, par, normal, rel_step
):  # pragma: no cover - compiled
    """Forward-difference Jacobian (len(r), len(x)) of :func:`silhouette_residuals`, with the steps of
    ``scipy.optimize.least_squares(diff_step=rel_step)``: ``rel_step * sign(x) * |x|`` (``sign(0) = 1``),
    ``sqrt(eps) * max(1, |x|)`` where that step vanishes.
    """
    args = (npar, yaw0, R0, outline, R_cb, t_cb, Kl, Dl, Kr, Dr, R_rl, t_rl, c_left, c_right, par, normal)
    return _jacobian_at(x, silhouette_residuals(x, *args), args, rel_step)


@njit(cache=True)
def _jacobian_at(x, f0, args, rel_step):  # pragma: no cover - compiled
    """:func:`silhouette_jacobian` at ``x`` whose residuals ``f0`` are known."""
    n = x.shape[0]
    J = np.empty((f0.shape[0], n))
    x1 = x.copy()
    for j in range(n):
        sg = 1.0 if x[j] >= 0.0 else -1.0
        h = rel_step * sg * abs(x[j])
        if (x[j] + h) - x[j] == 0.0:
            h = 1.4901161193847656e-08 * sg * max(1.0, abs(x[j]))
        x1[j] = x[j] + h
        dx = x1[j] - x[j]
        f1 = silhouette_residuals(x1, *args)
        for i in range(f0.shape[0]):
            J[i, j] = (f1[i] - f0[i]) / dx
        x1[j] = x[j]
    return J


@njit(cache=True)
def _soft_l1_cost(f, f_scale):  # pragma: no cover - compiled
    c = 0.0
    for v in f:
        c += 2.0 * (math.sqrt(1.0 + (v / f_scale) ** 2) - 1.0)
    return 0.5 * f_scale * f_scale * c


@njit(cache=True)
def _soft_l1_scale(f, J, f_scale):  # pragma: no cover - compiled
    """The residuals and Jacobian scaled for the soft-L1 loss as scipy's
    ``scale_for_robust_loss_function`` does (new arrays).
    """
    eps = 2.220446049250313e-16
    fs2 = f_scale * f_scale
    fr = np.empty_like(f)
    Jr = np.empty_like(J)
    for i in range(f.shape[0]):
        t = 1.0 + (f[i] / f_scale) ** 2
        r1 = t**-0.5
        r2 = -0.5 * t**-1.5 / fs2
        js = r1 + 2.0 * r2 * f[i] * f[i]
        if js < eps:
            js = eps
        js = math.sqrt(js)
        fr[i] = f[i] * (r1 / js)
        for j in range(J.shape[1]):
            Jr[i, j] = J[i, j] * js
    return fr, Jr


@njit(cache=True)
def _tr_step(n, m, uf, s, V, Delta, alpha):  # pragma: no cover - compiled
    """The step of scipy's ``solve_lsq_trust_region`` (More's method on one SVD, rtol 0.01, 10
    iterations) and the Levenberg-Marquardt parameter.
    """
    eps = 2.220446049250313e-16
    suf = s * uf
    full_rank = m >= n and s[-1] > eps * m * s[0]
    if full_rank:
        p = -(V @ (uf / s))
        if np.linalg.norm(p) <= Delta:
            return p, 0.0
    alpha_upper = np.linalg.norm(suf) / Delta
    alpha_lower = 0.0
    if full_rank:
        denom = s**2
        p_norm = np.linalg.norm(suf / denom)
        alpha_lower = -(p_norm - Delta) / (-np.sum(suf**2 / denom**3) / p_norm)
    if not full_rank and alpha == 0.0:
        alpha = max(0.001 * alpha_upper, math.sqrt(alpha_lower * alpha_upper))
    for _ in range(10):
        if alpha < alpha_lower or alpha > alpha_upper:
            alpha = max(0.001 * alpha_upper, math.sqrt(alpha_lower * alpha_upper))
        denom = s**2 + alpha
        p_norm = np.linalg.norm(suf / denom)
        phi = p_norm - Delta
        phi_prime = -np.sum(suf**2 / denom**3) / p_norm
        if phi < 0:
            alpha_upper = alpha
        ratio = phi / phi_prime
        alpha_lower = max(alpha_lower, alpha - ratio)
        alpha -= (phi + Delta) * ratio / Delta
        if abs(phi) < 0.01 * Delta:
            break
    p = -(V @ (suf / (s**2 + alpha)))
    p *= Delta / np.linalg.norm(p)
    return p, alpha


@njit(cache=True)
def silhouette_fit(
    x0, x_scale, f_scale, xtol, ftol, max_nfev, rel_step,
    npar, yaw0, R0, outline, R_cb, t_cb, Kl, Dl, Kr, Dr, R_rl, t_rl, c_left, c_right, par, normal,
):  # pragma: no cover - compiled  # fmt: skip
    """The silhouette fit: ``scipy.optimize.least_squares(silhouette_residuals, x0, jac=
    silhouette_jacobian, method="trf", loss="soft_l1", f_scale=f_scale, x_scale=x_scale, xtol=xtol,
    ftol=ftol, max_nfev=max_nfev).x`` (no bounds): scipy's ``trf_no_bounds`` with its exact (SVD)
    trust-region solver and gtol 1e-8, step for step, compiled (scipy's checks and wrappers took three
    times the residuals' time on a few dozen residuals and 3-4 parameters). The arguments after
    ``rel_step`` are :func:`silhouette_residuals`'.
    """
    args = (npar, yaw0, R0, outline, R_cb, t_cb, Kl, Dl, Kr, Dr, R_rl, t_rl, c_left, c_right, par, normal)
    x = x0.copy()
    f = silhouette_residuals(x, *args)
    cost = _soft_l1_cost(f, f_scale)
    fr, J = _soft_l1_scale(f, _jacobian_at(x, f, args, rel_step), f_scale)
    g = J.T @ fr
    m, n = J.shape
    d = x_scale
    Delta = np.linalg.norm(x / d)
    if Delta == 0.0:
        Delta = 1.0
    nfev = 1
    alpha = 0.0
    done = False
    while True:
        if np.max(np.abs(g)) < 1e-8:
            done = True
        if done or nfev == max_nfev:
            break
        g_h = d * g
        J_h = J * d
        U, sv, Vt = np.linalg.svd(J_h, full_matrices=False)
        V = np.ascontiguousarray(Vt.T)
        uf = U.T @ fr
        actual = -1.0
        x_new = x
        f_new = f
        cost_new = cost
        while actual <= 0.0 and nfev < max_nfev:
            step_h, alpha = _tr_step(n, m, uf, sv, V, Delta, alpha)
            Js = J_h @ step_h
            predicted = -(0.5 * (Js @ Js) + g_h @ step_h)
            step = d * step_h
            x_new = x + step
            f_new = silhouette_residuals(x_new, *args)
            nfev += 1
            step_h_norm = np.linalg.norm(step_h)
            if not np.all(np.isfinite(f_new)):
                Delta = 0.25 * step_h_norm
                continue
            cost_new = _soft_l1_cost(f_new, f_scale)
            actual = cost - cost_new
            if predicted > 0.0:
                ratio = actual / predicted
            elif predicted == 0.0 and actual == 0.0:
                ratio = 1.0
            else:
                ratio = 0.0
            Delta_new = Delta
            if ratio < 0.25:
                Delta_new = 0.25 * step_h_norm
            elif ratio > 0.75 and step_h_norm > 0.95 * Delta:
                Delta_new = 2.0 * Delta
            ftol_ok = actual < ftol * cost and ratio > 0.25
            xtol_ok = np.linalg.norm(step) < xtol * (xtol + np.linalg.norm(x))
            if ftol_ok or xtol_ok:
                done = True
                break
            alpha *= Delta / Delta_new
            Delta = Delta_new
        if actual > 0.0:
            x = x_new
            f = f_new
            cost = cost_new
            if not done:  # (scipy makes the last point's Jacobian too, unused)
                fr, J = _soft_l1_scale(f, _jacobian_at(x, f, args, rel_step), f_scale)
                g = J.T @ fr
    return x


@njit(cache=True)
def _bilinear(img, x, y):  # pragma: no cover - compiled
    """``img`` (H, W) at (x, y), bilinear, coordinates clamped to the image (border replicated)."""
    h, w = img.shape
    xf = math.floor(x)
    yf = math.floor(y)
    ax = x - xf
    ay = y - yf
    x0 = min(max(int(xf), 0), w - 1)
    x1 = min(max(int(xf) + 1, 0), w - 1)
    y0 = min(max(int(yf), 0), h - 1)
    y1 = min(max(int(yf) + 1, 0), h - 1)
    top = img[y0, x0] + ax * (img[y0, x1] - img[y0, x0])
    bot = img[y1, x0] + ax * (img[y1, x1] - img[y1, x0])
    return top + ay * (bot - top)


@njit(cache=True)
def photo_image_pass(
    img, gx, gy, vmask, x0, y0, K, R, t, X, t_obj, tvals, ab, k, fit_gain, measure, t_std, confirm, JtJ, Jtr
):  # pragma: no cover - compiled
    """One image's part of one iteration of ``refine.photometric_refine``.

    The template's samples, at points ``X`` (N, 3) of the left camera frame, are seen by the camera at
    ``x = R X + t`` on its ideal-image crop ``img`` (float32, top-left corner ``(x0, y0)``; ``gx, gy``
    its gradients, ``vmask`` the pixels that may be compared). A sample is compared when it lies at
    least a pixel inside the crop (two from the far edges) and on the mask (nearest pixel); its image
    value is bilinear (border replicated).

    ``fit_gain``: first fit the image's gain and bias ``ab`` (2,) to the template values ``tvals``
    (N,) by regression (``ab`` is updated). Then, with ``measure``, only measure; otherwise add the
    Huber-weighted Gauss-Newton terms to ``JtJ`` (10, 10) and ``Jtr`` (10,): 6 pose terms
    (translation, then rotation about the object's origin ``t_obj``, both in the left camera frame)
    and a gain and bias per image (``6 + 2k``, ``7 + 2k``).

    Returns
    -------
    n_inside : int
        Samples compared.
    corr : float
        Their correlation with the template (with ``measure``; else 0).
    confirmed : int
        Compared samples whose residual is below ``confirm * gain * t_std`` (with ``measure``; else 0).
    """
    n = X.shape[0]
    h, w = img.shape
    u = np.empty(n)
    v = np.empty(n)
    val = np.empty(n)
    inside = np.zeros(n, np.bool_)
    n_in = 0
    for i in range(n):
        Xk = R[0, 0] * X[i, 0] + R[0, 1] * X[i, 1] + R[0, 2] * X[i, 2] + t[0]
        Yk = R[1, 0] * X[i, 0] + R[1, 1] * X[i, 1] + R[1, 2] * X[i, 2] + t[1]
        Zk = R[2, 0] * X[i, 0] + R[2, 1] * X[i, 1] + R[2, 2] * X[i, 2] + t[2]
        iz = 1.0 / Zk
        ui = K[0, 0] * Xk * iz + K[0, 2] - x0
        vi = K[1, 1] * Yk * iz + K[1, 2] - y0
        u[i] = ui
        v[i] = vi
        val[i] = _bilinear(img, ui, vi)
        if ui >= 1.0 and vi >= 1.0 and ui < w - 2 and vi < h - 2:
            if vmask[int(math.floor(vi + 0.5)), int(math.floor(ui + 0.5))] != 0:
                inside[i] = True
                n_in += 1
    if n_in < 10:
        return n_in, 0.0, 0
    if fit_gain or measure:
        st = sv = stt = stv = svv = 0.0
        for i in range(n):
            if inside[i]:
                a, b = tvals[i], val[i]
                st += a
                sv += b
                stt += a * a
                stv += a * b
                svv += b * b
        ct = stt - st * st / n_in
        cv = stv - st * sv / n_in
        cvv = svv - sv * sv / n_in
        if fit_gain:
            gain = cv / ct if ct > 0.0 else 0.0
            ab[0] = gain
            ab[1] = (sv - gain * st) / n_in
        if measure:
            corr = cv / math.sqrt(ct * cvv) if ct > 0.0 and cvv > 0.0 else math.nan
            tol = confirm * max(ab[0], 0.0) * t_std
            nc = 0
            for i in range(n):
                if inside[i] and abs(val[i] - (ab[0] * tvals[i] + ab[1])) < tol:
                    nc += 1
            return n_in, corr, nc
    r = np.empty(n)
    ar = np.empty(n_in)
    q = 0
    for i in range(n):
        r[i] = val[i] - (ab[0] * tvals[i] + ab[1])
        if inside[i]:
            ar[q] = abs(r[i])
            q += 1
    sig = 1.4826 * np.median(ar) + 1e-6
    ig = 6 + 2 * k
    idx = np.array([0, 1, 2, 3, 4, 5, ig, ig + 1])
    J = np.empty(8)
    H = np.zeros((8, 8))
    g = np.zeros(8)
    for i in range(n):
        if not inside[i]:
            continue
        ri = r[i]
        ari = abs(ri)
        wi = 1.0 if ari <= 1.5 * sig else 1.5 * sig / max(ari, 1e-12)
        Xk = R[0, 0] * X[i, 0] + R[0, 1] * X[i, 1] + R[0, 2] * X[i, 2] + t[0]
        Yk = R[1, 0] * X[i, 0] + R[1, 1] * X[i, 1] + R[1, 2] * X[i, 2] + t[1]
        Zk = R[2, 0] * X[i, 0] + R[2, 1] * X[i, 1] + R[2, 2] * X[i, 2] + t[2]
        iz = 1.0 / Zk
        # dI/dX_k through the pinhole, rotated back into the left camera frame
        fu = _bilinear(gx, u[i], v[i]) * K[0, 0] * iz
        fv = _bilinear(gy, u[i], v[i]) * K[1, 1] * iz
        g0, g1, g2 = fu, fv, -(fu * Xk + fv * Yk) * iz
        a0 = g0 * R[0, 0] + g1 * R[1, 0] + g2 * R[2, 0]
        a1 = g0 * R[0, 1] + g1 * R[1, 1] + g2 * R[2, 1]
        a2 = g0 * R[0, 2] + g1 * R[1, 2] + g2 * R[2, 2]
        d0, d1, d2 = X[i, 0] - t_obj[0], X[i, 1] - t_obj[1], X[i, 2] - t_obj[2]
        J[0], J[1], J[2] = a0, a1, a2
        J[3] = d1 * a2 - d2 * a1
        J[4] = d2 * a0 - d0 * a2
        J[5] = d0 * a1 - d1 * a0
        J[6] = -tvals[i]
        J[7] = -1.0
        for p in range(8):
            jp = J[p] * wi
            g[p] += jp * ri
            for q in range(p, 8):
                H[p, q] += jp * J[q]
    for p in range(8):
        Jtr[idx[p]] += g[p]
        for q in range(p, 8):
            JtJ[idx[p], idx[q]] += H[p, q]
            if q != p:
                JtJ[idx[q], idx[p]] += H[p, q]
    return n_in, 0.0, 0


@intrinsic
def _popcount(typingctx, x):  # pragma: no cover - compiled
    """Set bits of a uint64 (LLVM's ctpop: one instruction where the CPU has it)."""
    sig = types.uint64(types.uint64)

    def codegen(context, builder, signature, args):
        return builder.ctpop(args[0])

    return sig, codegen


@njit(cache=True)
def hamming_knn2(query, train):  # pragma: no cover - compiled
    """The two nearest train descriptors of each query descriptor, exactly (Hamming distance).

    Parameters
    ----------
    query, train : ndarray, shape (Q, W), (T, W), uint64
        Binary descriptors as W 64-bit words each (ORB's 32 bytes: W = 4), T >= 2.

    Returns
    -------
    ndarray, shape (Q, 4), int64
        Per query: nearest index, its distance, second-nearest index, its distance (the lower index
        first among equal distances).
    """
    nq, nt, nw = query.shape[0], train.shape[0], query.shape[1]
    out = np.empty((nq, 4), np.int64)
    # one query's distances to all train descriptors first, in a loop without branches that LLVM
    # vectorises (ORB's four words unrolled, the train words word by word: twice as fast as the
    # two-best search in the same loop), then the two best
    words = np.empty((max(nw, 4), nt), np.uint64)
    for j in range(nt):
        for w in range(nw):
            words[w, j] = train[j, w]
    w0, w1, w2, w3 = words[0], words[1], words[2], words[3]
    d = np.zeros(nt, np.int32)
    for i in range(nq):
        if nw == 4:
            q0, q1, q2, q3 = query[i, 0], query[i, 1], query[i, 2], query[i, 3]
            for j in range(nt):
                a = _popcount(q0 ^ w0[j]) + _popcount(q1 ^ w1[j])
                d[j] = np.int32(a + _popcount(q2 ^ w2[j]) + _popcount(q3 ^ w3[j]))
        else:
            d[:] = 0
            for w in range(nw):
                qw = query[i, w]
                tw = words[w]
                for j in range(nt):
                    d[j] += np.int32(_popcount(qw ^ tw[j]))
        b1 = 1 << 30
        b2 = 1 << 30
        i1 = -1
        i2 = -1
        for j in range(nt):
            dj = d[j]
            if dj < b2:
                if dj < b1:
                    b2, i2 = b1, i1
                    b1, i1 = dj, j
                else:
                    b2, i2 = dj, j
        out[i, 0] = i1
        out[i, 1] = b1
        out[i, 2] = i2
        out[i, 3] = b2
    return out


@njit(cache=True)
def lsh_knn2(query, train, bits, starts, members, xor_masks):  # pragma: no cover - compiled
    """FLANN's LSH two-nearest-neighbour search (``cv2.flann_Index.knnSearch(q, 2)`` of an LSH index
    of binary descriptors), result for result: the tables of ``features._lsh_tables``, the buckets
    visited table by table, probe by probe, each candidate offered to FLANN's ``KNNUniqueResultSet``
    (a candidate no nearer than the current second is dropped; the set is ordered by distance, then
    index).

    Parameters
    ----------
    query, train : ndarray, shape (Q, 4), (T, 4), uint64
        Descriptors of 32 bytes as four little-endian words.
    bits, starts, members, xor_masks
        ``features._lsh_tables``.

    Returns
    -------
    idx, dist : ndarray, shape (Q, 2), int32
        Per query the two neighbours found and their Hamming distances (-1 and 2**31 - 1 where fewer
        were found).
    """
    big = 2147483647
    nq, nt = query.shape[0], bits.shape[0]
    ks = bits.shape[1]
    idx = np.full((nq, 2), -1, np.int32)
    dist = np.full((nq, 2), big, np.int32)
    one = np.uint64(1)
    for i in range(nq):
        q0, q1, q2, q3 = query[i, 0], query[i, 1], query[i, 2], query[i, 3]
        n = 0
        d0, i0, d1, i1 = big, -1, big, -1
        worst = big
        for t in range(nt):
            key = 0
            for k in range(ks):
                b = bits[t, k]
                w = q0 if b < 64 else (q1 if b < 128 else (q2 if b < 192 else q3))
                key |= np.int64((w >> np.uint64(b & 63)) & one) << k
            for x in xor_masks:
                sk = key ^ x
                for m in range(starts[t, sk], starts[t, sk + 1]):
                    j = members[t, m]
                    d = np.int32(
                        _popcount(q0 ^ train[j, 0])
                        + _popcount(q1 ^ train[j, 1])
                        + _popcount(q2 ^ train[j, 2])
                        + _popcount(q3 ^ train[j, 3])
                    )
                    if d >= worst:
                        continue
                    if (n >= 1 and d == d0 and j == i0) or (n >= 2 and d == d1 and j == i1):
                        continue  # already in the set (found in another table)
                    if n == 0:
                        d0, i0, n = d, j, 1
                        continue
                    if d < d0 or (d == d0 and j < i0):
                        d1, i1 = d0, i0
                        d0, i0 = d, j
                    elif n == 1 or d < d1 or (d == d1 and j < i1):
                        d1, i1 = d, j
                    n = 2
                    worst = d1
        if n >= 1:
            idx[i, 0], dist[i, 0] = i0, d0
        if n >= 2:
            idx[i, 1], dist[i, 1] = i1, d1
    return idx, dist


@njit(cache=True)
def hsv_lut_masks(hsv, lut, k):  # pragma: no cover - compiled
    """Masks (k, H, W) uint8 (255 inside) of up to 8 HSV ranges in one pass over an HSV image (H, W, 3)
    (C-contiguous), and their bounding boxes (k, 4) int64 ``(x, y, w, h)`` as ``cv2.boundingRect``
    gives them (zeros for an empty mask): pixel ``(h, s, v)`` is in range ``j`` where bit ``j`` is set
    in ``lut[h, 0] & lut[s, 1] & lut[v, 2]`` (``lut`` (256, 3) uint8, ``segment.hsv_masks``). The image
    is read as one flat array and the hue looked up only where saturation and value pass; the ranges
    met in each row and column are kept as bits, for the boxes.
    """
    H, W = hsv.shape[0], hsv.shape[1]
    f = hsv.reshape(-1)
    lh = np.ascontiguousarray(lut[:, 0])
    ls = np.ascontiguousarray(lut[:, 1])
    lv = np.ascontiguousarray(lut[:, 2])
    out = np.zeros((k, H * W), np.uint8)
    cols = np.zeros(W, np.uint8)
    rows = np.zeros(H, np.uint8)
    for y in range(H):
        base = y * W
        seen = 0
        for x in range(W):
            i = base + x
            c = ls[f[3 * i + 1]] & lv[f[3 * i + 2]]
            if c:
                c &= lh[f[3 * i]]
                if c:
                    seen |= c
                    cols[x] |= c
                    for j in range(k):
                        if c & (1 << j):
                            out[j, i] = 255
        rows[y] = seen
    box = np.zeros((k, 4), np.int64)
    for j in range(k):
        bit = 1 << j
        x0, x1, y0, y1 = W, -1, H, -1
        for x in range(W):
            if cols[x] & bit:
                x0 = min(x0, x)
                x1 = x
        for y in range(H):
            if rows[y] & bit:
                y0 = min(y0, y)
                y1 = y
        if x1 >= 0:
            box[j, 0], box[j, 1], box[j, 2], box[j, 3] = x0, y0, x1 - x0 + 1, y1 - y0 + 1
    return out.reshape(k, H, W), box


def warm_up() -> None:
    """Compile the detection kernels into numba's on-disk cache (~15 s on a fresh machine; a no-op,
    apart from loading, once cached), with the argument types the detection passes them.

    ``python -m pickplace.vision._kernels`` runs it; the demo runs it in its warm-up process.
    """
    from pickplace.geometry import make_T, transform_points
    from pickplace.vision.detect_silhouette import (
        SilhouetteContext,
        SilhouetteOptions,
        _Fit,
        frame_from_normal,
        outline_points,
        table_frame,
    )
    from pickplace.workcell import load_workcell

    wc = load_workcell(check_home=False)
    from pickplace.calibration.triangulate import triangulate_ideal

    triangulate_ideal(wc.stereo, [[600.0, 300.0]], [[560.0, 300.0]])
    n, z = table_frame(wc)
    ctx = SilhouetteContext(wc.stereo, wc.T_base_cam, np.linalg.inv(wc.T_base_cam), n, z)
    for spec in wc.objects:
        h = spec.size[2] if spec.shape == "box" else spec.size[1]
        T = make_T(frame_from_normal(n, 0.0), [0.45, -0.1, (z or 0.0) + h / 2])
        uv = ctx.rig.project(transform_points(ctx.T_cam_base @ T, outline_points(spec, 8)))
        fit = _Fit(ctx, spec, [np.asarray(p, np.float64) for p in uv], SilhouetteOptions(), 0.0)
        if fit._kargs is not None:
            x = np.r_[T[:3, 3], [] if fit.sym else [0.0]]
            fit.resid(x)
            fit._jac(x)
            fit.solve([T[:3, 3]])
    img = np.zeros((8, 8), np.float32)
    m = np.full((8, 8), 255, np.uint8)
    X = np.array([[0.0, 0.0, 1.0], [0.001, 0.0, 1.0]])
    K = np.array([[100.0, 0, 4], [0, 100.0, 4], [0, 0, 1]])
    ab = np.array([1.0, 0.0])
    tvals = np.zeros(2)
    tvals.setflags(write=False)  # the template's samples are shared, read-only arrays
    for fit_gain, measure in ((True, False), (False, True)):
        photo_image_pass(
            img, img, img, m, 0.0, 0.0, K, np.eye(3), np.zeros(3), X, np.zeros(3), tvals, ab, 0,
            fit_gain, measure, 1.0, 0.4, np.zeros((10, 10)), np.zeros(10),
        )  # fmt: skip
    words = np.zeros((2, 4), np.uint64)
    hamming_knn2(words, words)
    from pickplace.vision.features import DescriptorIndex

    DescriptorIndex(np.arange(64, dtype=np.uint8).reshape(2, 32)).match(np.zeros((1, 32), np.uint8))
    hsv_lut_masks(np.zeros((2, 2, 3), np.uint8), np.zeros((256, 3), np.uint8), 1)


if __name__ == "__main__":
    warm_up()
