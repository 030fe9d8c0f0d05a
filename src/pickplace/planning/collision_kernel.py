"""Compiled (numba) sphere pass of :class:`~pickplace.planning.collision.CollisionChecker`.

The same lower bounds on every checked pair's distance as the checker's numpy sphere pass, from
the same sphere model, computed state by state in one compiled call: batched forward kinematics,
the geometries' bounding spheres and then their covering spheres against the static boxes,
cylinders and spheres, sphere-vs-sphere for the self pairs, and the 1-D/2-D distance tables.

:func:`edge_search` runs the checker's coarse-to-fine edge search on the spheres (and, for a
robot geometry near a static shape, its hull's vertices), each inflated by its own motion bound over
the interval it must cover: it clears intervals of the edge and, at the finest level, single samples
at the stated resolution, and returns the samples it could not clear (*in doubt*). It declares a
collision only where a vertex on a geometry's surface lies strictly inside a static solid at a
sample (the exact check reports that too); the checker decides the samples in doubt with the exact
(coal) check, so its answer never differs from the exact check at those samples.
:func:`state_search` is the same test at one state.

Compiled once per machine (numba's on-disk cache next to this file, or in ``NUMBA_CACHE_DIR``);
:class:`KernelModel` holds the flat arrays the kernels read.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.lib.stride_tricks import as_strided
from numpy.typing import NDArray

__all__ = ["KernelModel", "build_kernel_model", "kernel_margins", "edge_search", "state_search", "warm_up"]

_BOX, _CYL, _SPH = 0, 1, 2
# m: the hull vertices are tried where their motion over the interval is at most this. 0: at the
# grid samples only; on intervals they cleared few pairs that halving would not (MBM UR5 edges:
# 2-4 % more samples in doubt at 0, the kernel 20-25 % faster, plans 6-15 % faster; 0.02 before)
_HULL_REACH = 0.0
# m: a pair is cleared only where a lower bound on its distance exceeds this (the checker adds it to
# the spheres' radii and takes it off the tables; the hulls' and pieces' gaps are tested against it
# here). The exact check (coal) calls meshes in contact that its own distance puts ~1e-6 m apart
# (seen: an MBM UR5 forearm face sliding along the wrist_2 link's, 5.5e-7 m by coal.distance, a
# collision by coal.collide), so a bound of 1e-7 m must not clear them
CLEAR_TOL_M = 1e-4
_GJK_STEPS = 16  # most iterations of the hulls' distance bound (see _gjk_gap)
_FACES = ((0, 1, 2, 3), (0, 2, 3, 1), (0, 3, 1, 2), (1, 3, 2, 0))  # a tetrahedron's faces, opposite corner
_KIND_CODE = {"box": _BOX, "cyl": _CYL, "sph": _SPH}


@dataclass(frozen=True)
class KernelModel:
    """Flat arrays of a checker's sphere model, as the compiled kernels read them.

    Shapes: nj joints (0 = universe), nq configuration entries, S moving spheres, G moving
    geometries, O static shapes, P checked pairs, Ps static pairs, Pm self pairs, T tables.
    """

    parents: NDArray[np.int64]  # (nj,)
    M: NDArray[np.float64]  # (nj, 4, 4) joint placements in the parent frame
    idx_q: NDArray[np.int64]  # (nj,)
    jkind: NDArray[np.int64]  # (nj,) 0 none (universe), 1 revolute, 2 prismatic
    axes: NDArray[np.float64]  # (nj, 3) unit axes
    pt_joint: NDArray[np.int64]  # (S + G,) joint of each sphere centre, then of each geometry centre
    pt_local: NDArray[np.float64]  # (S + G, 3) in that joint's frame
    s_radius: NDArray[np.float64]  # (S,)
    gb_radius: NDArray[np.float64]  # (G,)
    g_first: NDArray[np.int64]  # (G,) first sphere of each geometry (its spheres are contiguous)
    g_count: NDArray[np.int64]  # (G,)
    sh_kind: NDArray[np.int64]  # (O,) 0 box, 1 cylinder, 2 sphere
    sh_R: NDArray[np.float64]  # (O, 3, 3) world -> shape frame: x_shape = R @ x + t
    sh_t: NDArray[np.float64]  # (O, 3)
    sh_par: NDArray[np.float64]  # (O, 3) half extents / (radius, half length) / (radius,)
    sp_pair: NDArray[np.int64]  # (Ps,) pair index of each static pair
    sp_g: NDArray[np.int64]  # (Ps,) its moving geometry
    sp_o: NDArray[np.int64]  # (Ps,) its static shape
    ss_pair: NDArray[np.int64]  # (Pm,)
    ss_a: NDArray[np.int64]  # (Pm,)
    ss_b: NDArray[np.int64]  # (Pm,)
    tb_pair: NDArray[np.int64]  # (T,)
    tb_nd: NDArray[np.int64]  # (T,) 1 or 2 joints
    tb_js: NDArray[np.int64]  # (T, 2) the joints (configuration indices)
    tb_lo: NDArray[np.float64]  # (T, 2)
    tb_h: NDArray[np.float64]  # (T, 2) grid steps
    tb_n: NDArray[np.int64]  # (T, 2) grid sizes
    tb_off: NDArray[np.int64]  # (T,) offset of each table in ``tb_vals`` (row-major)
    tb_vals: NDArray[np.float64]  # (sum of table sizes, 3) each grid point's distance, slope bounds
    Wp: NDArray[np.float64]  # (P, nq) motion bound of each pair's distance per joint
    L: NDArray[np.float64]  # (S, nq) motion bound of each sphere per joint (lever arm)
    Lg: NDArray[np.float64]  # (G, nq) the same for each geometry (max over its spheres)
    ss_ma: NDArray[np.float64]  # (Pm, nq) 1 for the joints that move a self pair's a relative to b
    ss_mb: NDArray[np.float64]  # (Pm, nq) and b relative to a
    hv_first: NDArray[np.int64]  # (V,) first vertex of each vertex set: G moving geometries' hulls,
    hv_count: NDArray[np.int64]  # (V,) then pieces and static meshes (collision._vertex_sets)
    hv_local: NDArray[np.float64]  # (H, 3) the vertices in their set's joint frame
    hv_surf: NDArray[np.int64]  # (G,) 1: the vertices lie on the geometry's surface
    sh_solid: NDArray[np.int64]  # (O,) 1: the static shape is the geometry itself (not a box around it)
    Lh: NDArray[np.float64]  # (G, nq) motion bound of the hull vertices per joint
    hv_adj_first: NDArray[np.int64]  # (H + 1,) the hull's edges: neighbours of vertex v are
    hv_adj: NDArray[np.int64]  # hv_adj[hv_adj_first[v]:hv_adj_first[v + 1]] (covers.hull_graph)
    hv_seed: NDArray[np.int64]  # (V, 6) start vertices of the climbs (farthest along -x, +x, ...)
    vs_c: NDArray[np.float64]  # (V, 3) each vertex set's bounding sphere, its joint's frame
    vs_r: NDArray[np.float64]  # (V,)
    pc_first: NDArray[np.int64]  # (V,) the vertex sets of a set's convex pieces: first, count
    pc_count: NDArray[np.int64]  # (V,)
    sh_vs: NDArray[np.int64]  # (O,) vertex set of a static mesh's hull (world frame), -1 primitives
    n_pairs: int

    def args(self) -> tuple:
        """The arrays in the order the kernels take them."""
        return (
            self.parents, self.M, self.idx_q, self.jkind, self.axes, self.pt_joint, self.pt_local,
            self.s_radius, self.gb_radius, self.g_first, self.g_count, self.sh_kind, self.sh_R,
            self.sh_t, self.sh_par, self.sp_pair, self.sp_g, self.sp_o, self.ss_pair, self.ss_a,
            self.ss_b, self.tb_pair, self.tb_nd, self.tb_js, self.tb_lo, self.tb_h, self.tb_n,
            self.tb_off, self.tb_vals, self.Wp,
        )  # fmt: skip

    def motion(self) -> tuple:
        """The motion bounds and hull vertices the edge search reads (after :meth:`args`)."""
        return (self.L, self.Lg, self.ss_ma, self.ss_mb, self.hv_first, self.hv_count, self.hv_local,
                self.hv_surf, self.sh_solid, self.Lh, self.hv_adj_first, self.hv_adj,
                self.hv_seed, self.vs_c, self.vs_r, self.pc_first, self.pc_count,
                self.sh_vs)  # fmt: skip

    def packed(self) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64]]:
        """:meth:`args` and :meth:`motion` in three arrays, as the kernels' entry points take them:
        every float array's values in ``F``, every integer array's in ``I`` (C order), and per
        array its offset and shape (padded with 1s) in ``H`` (48, 4).

        A compiled call unpacks each array argument into a fresh reference-counted view (~150 ns
        each, measured: 48 arrays were 7 of the 12 us an empty edge check took); three are cheap,
        and the kernel makes the 48 views from them itself (:func:`_unpack`).
        """
        arrays = (*self.args(), *self.motion())
        parts: dict[str, list[NDArray]] = {"f": [], "i": []}
        size = {"f": 0, "i": 0}
        H = np.zeros((len(arrays), 4), np.int64)
        for k, a in enumerate(arrays):
            kind = a.dtype.kind
            if kind not in parts or a.ndim > 3 or a.dtype.itemsize != 8:
                raise TypeError(f"kernel array {k}: {a.dtype} with {a.ndim} dimensions")
            H[k] = [size[kind], *a.shape, *(1,) * (3 - a.ndim)]
            parts[kind].append(np.ascontiguousarray(a).ravel())
            size[kind] += a.size
        F = np.concatenate(parts["f"]) if parts["f"] else np.zeros(0)
        I = np.concatenate(parts["i"]) if parts["i"] else np.zeros(0, np.int64)  # noqa: E741
        return F, I, H


def build_kernel_model(ch) -> KernelModel:
    """Flatten a :class:`~pickplace.planning.collision.CollisionChecker`'s sphere model."""
    nj = len(ch.parents)
    jkind = np.array([0] + [1 if k == "R" else 2 for k in ch.kinds[1:]], dtype=np.int64)
    S, G = len(ch.s_radius), len(ch.gb_radius)
    pt_joint = np.concatenate([ch.s_joint, ch.gb_joint]).astype(np.int64)
    pt_local = np.vstack([ch.s_center, ch.gb_center]).reshape(S + G, 3)
    g_first = np.array([r[0] for r in ch.g_rows], dtype=np.int64).reshape(G)
    g_count = np.asarray(ch.g_nspheres, dtype=np.int64).reshape(G)
    kinds, Rs, ts, pars, pp, pg, po, solid, vs = [], [], [], [], [], [], [], [], []
    for kind, (_Rt, _t, par, sp, Rk, tk) in ch._st.items():
        base = len(kinds)
        for o in range(len(par)):
            kinds.append(_KIND_CODE[kind])
            solid.append(int(ch._st_solid[kind][o]))
            vs.append(int(ch._st_vs[kind][o]))
            Rs.append(Rk[o])
            ts.append(tk[o])
            p3 = np.zeros(3)
            p3[: np.size(par[o])] = np.ravel(par[o])
            pars.append(p3)
        for k, g, o in sp:
            pp.append(k)
            pg.append(g)
            po.append(base + o)
    ss = np.asarray(ch._self, dtype=np.int64).reshape(-1, 3)
    tp, tnd, tjs, tlo, th, tn, toff, tv = [], [], [], [], [], [], [], []
    off = 0
    for k, js, lo, h, tab, slope in ch._tables:
        d = len(js)
        tp.append(k)
        tnd.append(d)
        tjs.append(list(js) + [0] * (2 - d))
        tlo.append(list(np.ravel(lo)) + [0.0] * (2 - d))
        th.append(list(np.ravel(h)) + [1.0] * (2 - d))
        tn.append(list(tab.shape) + [1] * (2 - d))
        toff.append(off)
        v = np.zeros((tab.size, 3))
        v[:, 0] = np.ravel(tab)
        v[:, 1 : 1 + d] = slope.reshape(tab.size, d)
        tv.append(v)
        off += tab.size

    def i64(x, *shape):
        return np.asarray(x, dtype=np.int64).reshape(*shape)

    def f64(x, *shape):
        return np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(*shape))

    return KernelModel(
        parents=i64(ch.parents, nj),
        M=f64(ch.M, nj, 4, 4),
        idx_q=i64(ch.idx_q, nj),
        jkind=jkind,
        axes=f64(ch.axes, nj, 3),
        pt_joint=pt_joint,
        pt_local=f64(pt_local, S + G, 3),
        s_radius=f64(ch.s_radius, S),
        gb_radius=f64(ch.gb_radius, G),
        g_first=g_first,
        g_count=g_count,
        sh_kind=i64(kinds, -1),
        sh_R=f64(Rs, -1, 3, 3),
        sh_t=f64(ts, -1, 3),
        sh_par=f64(pars, -1, 3),
        sp_pair=i64(pp, -1),
        sp_g=i64(pg, -1),
        sp_o=i64(po, -1),
        ss_pair=ss[:, 0].copy(),
        ss_a=ss[:, 1].copy(),
        ss_b=ss[:, 2].copy(),
        tb_pair=i64(tp, -1),
        tb_nd=i64(tnd, -1),
        tb_js=i64(tjs, -1, 2),
        tb_lo=f64(tlo, -1, 2),
        tb_h=f64(th, -1, 2),
        tb_n=i64(tn, -1, 2),
        tb_off=i64(toff, -1),
        tb_vals=f64(np.concatenate(tv) if tv else np.zeros((0, 3)), -1, 3),
        Wp=f64(ch.Wp, ch.n_pairs, -1),
        L=f64(ch.L, S, -1),
        Lg=f64(ch.Lg, G, -1),
        ss_ma=f64([ch._rel_masks[int(k)][0] for k in ss[:, 0]], len(ss), -1),
        ss_mb=f64([ch._rel_masks[int(k)][1] for k in ss[:, 0]], len(ss), -1),
        hv_first=i64(ch.hv_first, -1),
        hv_count=i64(ch.hv_count, -1),
        hv_local=f64(ch.hv_local, -1, 3),
        hv_surf=i64(ch.hv_surf, G),
        sh_solid=i64(solid, -1),
        Lh=f64(ch.Lh, G, -1),
        hv_adj_first=i64(ch.hv_adj_first, -1),
        hv_adj=i64(ch.hv_adj, -1),
        hv_seed=i64(ch.hv_seed, -1, 6),
        vs_c=f64(ch.vs_c, -1, 3),
        vs_r=f64(ch.vs_r, -1),
        pc_first=i64(ch.pc_first, -1),
        pc_count=i64(ch.pc_count, -1),
        sh_vs=i64(vs, -1),
        n_pairs=int(ch.n_pairs),
    )


# ---------------------------------------------------------------------- compiled parts
@njit(cache=True, inline="always")
def _v1(A, H, k):
    """Array ``k`` of :meth:`KernelModel.packed`, one-dimensional: a view of ``A``."""
    return A[H[k, 0] : H[k, 0] + H[k, 1]]


@njit(cache=True, inline="always")
def _v2(A, H, k):
    """Array ``k``, two-dimensional (see :func:`_v1`): strides set, not a reshape (a call into
    numba's runtime, ~27 ns a view, half of the 48 views' cost).
    """
    z = A.itemsize
    return as_strided(A[H[k, 0] :], shape=(H[k, 1], H[k, 2]), strides=(H[k, 2] * z, z))


@njit(cache=True, inline="always")
def _v3(A, H, k):
    """Array ``k``, three-dimensional (see :func:`_v2`)."""
    z = A.itemsize
    return as_strided(
        A[H[k, 0] :], shape=(H[k, 1], H[k, 2], H[k, 3]), strides=(H[k, 2] * H[k, 3] * z, H[k, 3] * z, z)
    )


@njit(cache=True, inline="always")
def _unpack(F, I, H):  # noqa: E741
    """The 48 arrays of :meth:`KernelModel.args` and :meth:`KernelModel.motion` from their packed
    form (views, no copies), in that order.
    """
    return (
        _v1(I, H, 0), _v3(F, H, 1), _v1(I, H, 2), _v1(I, H, 3), _v2(F, H, 4), _v1(I, H, 5), _v2(F, H, 6),
        _v1(F, H, 7), _v1(F, H, 8), _v1(I, H, 9), _v1(I, H, 10), _v1(I, H, 11), _v3(F, H, 12),
        _v2(F, H, 13), _v2(F, H, 14), _v1(I, H, 15), _v1(I, H, 16), _v1(I, H, 17), _v1(I, H, 18),
        _v1(I, H, 19), _v1(I, H, 20), _v1(I, H, 21), _v1(I, H, 22), _v2(I, H, 23), _v2(F, H, 24),
        _v2(F, H, 25), _v2(I, H, 26), _v1(I, H, 27), _v2(F, H, 28), _v2(F, H, 29),
        _v2(F, H, 30), _v2(F, H, 31), _v2(F, H, 32), _v2(F, H, 33), _v1(I, H, 34), _v1(I, H, 35),
        _v2(F, H, 36), _v1(I, H, 37), _v1(I, H, 38), _v2(F, H, 39), _v1(I, H, 40), _v1(I, H, 41),
        _v2(I, H, 42), _v2(F, H, 43), _v1(F, H, 44), _v1(I, H, 45), _v1(I, H, 46), _v1(I, H, 47),
    )  # fmt: skip


# inlined (numba IR): per call one reference count change per array argument, not two (see _search)
@njit(cache=True, inline="always")
def _mul33(A, i, B, k):
    """The nine entries, row by row, of ``A[i][:3, :3] @ B[k][:3, :3]`` (stacks of 3x3 or 4x4)."""
    return (
        A[i, 0, 0] * B[k, 0, 0] + A[i, 0, 1] * B[k, 1, 0] + A[i, 0, 2] * B[k, 2, 0],
        A[i, 0, 0] * B[k, 0, 1] + A[i, 0, 1] * B[k, 1, 1] + A[i, 0, 2] * B[k, 2, 1],
        A[i, 0, 0] * B[k, 0, 2] + A[i, 0, 1] * B[k, 1, 2] + A[i, 0, 2] * B[k, 2, 2],
        A[i, 1, 0] * B[k, 0, 0] + A[i, 1, 1] * B[k, 1, 0] + A[i, 1, 2] * B[k, 2, 0],
        A[i, 1, 0] * B[k, 0, 1] + A[i, 1, 1] * B[k, 1, 1] + A[i, 1, 2] * B[k, 2, 1],
        A[i, 1, 0] * B[k, 0, 2] + A[i, 1, 1] * B[k, 1, 2] + A[i, 1, 2] * B[k, 2, 2],
        A[i, 2, 0] * B[k, 0, 0] + A[i, 2, 1] * B[k, 1, 0] + A[i, 2, 2] * B[k, 2, 0],
        A[i, 2, 0] * B[k, 0, 1] + A[i, 2, 1] * B[k, 1, 1] + A[i, 2, 2] * B[k, 2, 1],
        A[i, 2, 0] * B[k, 0, 2] + A[i, 2, 1] * B[k, 1, 2] + A[i, 2, 2] * B[k, 2, 2],
    )


@njit(cache=True, inline="always")
def _fk_frames(q, parents, M, idx_q, jkind, axes, R, p):
    """Joint frames ``R`` (nj, 3, 3), ``p`` (nj, 3) at ``q``: each the parent's, times the joint's
    fixed placement ``M`` (nj, 4, 4), times its motion (a rotation about ``axes[j]`` for
    ``jkind`` 1, else a translation along it). Products written out in scalars: with 3x3 scratch
    arrays (two allocations a state) and index loops it took twice as long.
    """
    for a in range(3):
        for b in range(3):
            R[0, a, b] = 1.0 if a == b else 0.0
        p[0, a] = 0.0
    for j in range(1, parents.shape[0]):
        pa = parents[j]
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = _mul33(R, pa, M, j)
        for a in range(3):
            p[j, a] = p[pa, a] + (R[pa, a, 0] * M[j, 0, 3] + R[pa, a, 1] * M[j, 1, 3]
                                  + R[pa, a, 2] * M[j, 2, 3])  # fmt: skip
        x = q[idx_q[j]]
        ux, uy, uz = axes[j, 0], axes[j, 1], axes[j, 2]
        if jkind[j] == 1:  # R = Rp Rq, Rq the rotation by x about u (Rodrigues)
            c_, s_ = math.cos(x), math.sin(x)
            t_ = 1.0 - c_
            q00, q01, q02 = c_ + t_ * ux * ux, t_ * ux * uy - s_ * uz, t_ * ux * uz + s_ * uy
            q10, q11, q12 = t_ * ux * uy + s_ * uz, c_ + t_ * uy * uy, t_ * uy * uz - s_ * ux
            q20, q21, q22 = t_ * ux * uz - s_ * uy, t_ * uy * uz + s_ * ux, c_ + t_ * uz * uz
            R[j, 0, 0] = r00 * q00 + r01 * q10 + r02 * q20
            R[j, 0, 1] = r00 * q01 + r01 * q11 + r02 * q21
            R[j, 0, 2] = r00 * q02 + r01 * q12 + r02 * q22
            R[j, 1, 0] = r10 * q00 + r11 * q10 + r12 * q20
            R[j, 1, 1] = r10 * q01 + r11 * q11 + r12 * q21
            R[j, 1, 2] = r10 * q02 + r11 * q12 + r12 * q22
            R[j, 2, 0] = r20 * q00 + r21 * q10 + r22 * q20
            R[j, 2, 1] = r20 * q01 + r21 * q11 + r22 * q21
            R[j, 2, 2] = r20 * q02 + r21 * q12 + r22 * q22
        else:
            R[j, 0, 0], R[j, 0, 1], R[j, 0, 2] = r00, r01, r02
            R[j, 1, 0], R[j, 1, 1], R[j, 1, 2] = r10, r11, r12
            R[j, 2, 0], R[j, 2, 1], R[j, 2, 2] = r20, r21, r22
            p[j, 0] += (r00 * ux + r01 * uy + r02 * uz) * x
            p[j, 1] += (r10 * ux + r11 * uy + r12 * uz) * x
            p[j, 2] += (r20 * ux + r21 * uy + r22 * uz) * x


@njit(cache=True, inline="always")
def _place(first, stop, pt_joint, pt_local, R, p, X):
    """World points ``X[first:stop]`` of the model's points ``pt_local`` (joint ``pt_joint``'s frame)."""
    for i in range(first, stop):
        j = pt_joint[i]
        l0, l1, l2 = pt_local[i, 0], pt_local[i, 1], pt_local[i, 2]
        X[i, 0] = p[j, 0] + R[j, 0, 0] * l0 + R[j, 0, 1] * l1 + R[j, 0, 2] * l2
        X[i, 1] = p[j, 1] + R[j, 1, 0] * l0 + R[j, 1, 1] * l1 + R[j, 1, 2] * l2
        X[i, 2] = p[j, 2] + R[j, 2, 0] * l0 + R[j, 2, 1] * l1 + R[j, 2, 2] * l2


@njit(cache=True, inline="always")
def _fk_points(q, parents, M, idx_q, jkind, axes, pt_joint, pt_local, R, p, X):
    """Joint frames ``R`` (nj, 3, 3), ``p`` (nj, 3) and world points ``X`` (S + G, 3) at ``q``."""
    _fk_frames(q, parents, M, idx_q, jkind, axes, R, p)
    _place(0, pt_joint.shape[0], pt_joint, pt_local, R, p, X)


@njit(cache=True, inline="always")
def _shape_dist(kind, R, t, par, o, x0, x1, x2):
    """Distance of world point x to static solid shape ``o``."""
    y0 = R[o, 0, 0] * x0 + R[o, 0, 1] * x1 + R[o, 0, 2] * x2 + t[o, 0]
    y1 = R[o, 1, 0] * x0 + R[o, 1, 1] * x1 + R[o, 1, 2] * x2 + t[o, 1]
    y2 = R[o, 2, 0] * x0 + R[o, 2, 1] * x1 + R[o, 2, 2] * x2 + t[o, 2]
    k = kind[o]
    if k == 0:
        e0 = max(abs(y0) - par[o, 0], 0.0)
        e1 = max(abs(y1) - par[o, 1], 0.0)
        e2 = max(abs(y2) - par[o, 2], 0.0)
        return math.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
    if k == 1:
        dr = max(math.sqrt(y0 * y0 + y1 * y1) - par[o, 0], 0.0)
        dz = max(abs(y2) - par[o, 1], 0.0)
        return math.sqrt(dr * dr + dz * dz)
    return math.sqrt(y0 * y0 + y1 * y1 + y2 * y2) - par[o, 0]


@njit(cache=True, nogil=True)
def _margins_at(
    q, need, out, R, p, X,
    parents, M, idx_q, jkind, axes, pt_joint, pt_local, s_radius, gb_radius, g_first, g_count,
    sh_kind, sh_R, sh_t, sh_par, sp_pair, sp_g, sp_o, ss_pair, ss_a, ss_b,
    tb_pair, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals, Wp,
):  # fmt: skip
    """Lower bounds ``out`` (P,) on each pair's distance at ``q`` (``inf``: not tested)."""
    _fk_points(q, parents, M, idx_q, jkind, axes, pt_joint, pt_local, R, p, X)
    S = s_radius.shape[0]
    out[:] = np.inf
    for i in range(sp_pair.shape[0]):
        k, g, o = sp_pair[i], sp_g[i], sp_o[i]
        m = _shape_dist(sh_kind, sh_R, sh_t, sh_par, o, X[S + g, 0], X[S + g, 1], X[S + g, 2]) - gb_radius[g]
        if m < need[k]:
            m = np.inf
            for s in range(g_first[g], g_first[g] + g_count[g]):
                d = _shape_dist(sh_kind, sh_R, sh_t, sh_par, o, X[s, 0], X[s, 1], X[s, 2]) - s_radius[s]
                if d < m:
                    m = d
        out[k] = m
    for i in range(ss_pair.shape[0]):
        k, a, b = ss_pair[i], ss_a[i], ss_b[i]
        d0 = X[S + a, 0] - X[S + b, 0]
        d1 = X[S + a, 1] - X[S + b, 1]
        d2 = X[S + a, 2] - X[S + b, 2]
        m = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2) - gb_radius[a] - gb_radius[b]
        if m < need[k]:
            m = np.inf
            for sa in range(g_first[a], g_first[a] + g_count[a]):
                for sb in range(g_first[b], g_first[b] + g_count[b]):
                    d0 = X[sa, 0] - X[sb, 0]
                    d1 = X[sa, 1] - X[sb, 1]
                    d2 = X[sa, 2] - X[sb, 2]
                    d = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2) - s_radius[sa] - s_radius[sb]
                    if d < m:
                        m = d
        out[k] = m
    for i in range(tb_pair.shape[0]):
        k = tb_pair[i]
        if out[k] > need[k]:
            continue
        lb = _table_lb(i, k, q, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals, Wp)
        if lb > out[k]:
            out[k] = lb


@njit(cache=True, nogil=True)
def kernel_margins(Q, need, F, I, H):  # noqa: E741
    """Lower bounds (N, P) on every pair's distance at states ``Q`` (N, nq); ``need`` (P,); the
    model packed (:meth:`KernelModel.packed`).
    """
    model = _unpack(F, I, H)[:30]
    parents, pt_joint, Wp = model[0], model[5], model[29]
    nj = parents.shape[0]
    R = np.empty((nj, 3, 3))
    p = np.empty((nj, 3))
    X = np.empty((pt_joint.shape[0], 3))
    out = np.empty((Q.shape[0], Wp.shape[0]))
    for n in range(Q.shape[0]):
        _margins_at(Q[n], need, out[n], R, p, X, *model)
    return out


@njit(cache=True, inline="always")
def _rowdot(A, x):
    """``A @ x`` for a small (n, m) matrix (a loop: no BLAS call to compile)."""
    out = np.zeros(A.shape[0])
    for i in range(A.shape[0]):
        for j in range(A.shape[1]):
            out[i] += A[i, j] * x[j]
    return out


@njit(cache=True, inline="always")
def _table_lb(i, k, q, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals, Wp):
    """Table ``i``'s lower bound on pair ``k``'s distance at ``q``: the nearest grid point's distance
    less its own slope bounds times the offset (within half a step; ``Wp`` beyond, off the grid).
    """
    flat = 0
    for a in range(tb_nd[i]):
        j = tb_js[i, a]
        n = tb_n[i, a]
        c = math.floor((q[j] - tb_lo[i, a]) / tb_h[i, a] + 0.5)  # rint (ties up; numpy: to even)
        c = min(max(c, 0.0), n - 1.0)
        flat = flat * n + int(c)
    cell = tb_off[i] + flat
    pen = 0.0
    rest = flat
    for a in range(tb_nd[i] - 1, -1, -1):  # the grid index of each axis, last axis first
        n = tb_n[i, a]
        ci = rest % n
        rest //= n
        j = tb_js[i, a]
        off = abs(q[j] - (tb_lo[i, a] + ci * tb_h[i, a]))
        near = min(off, 0.5 * tb_h[i, a])
        pen += near * tb_vals[cell, 1 + a] + (off - near) * Wp[k, j]
    return tb_vals[cell, 0] - pen


@njit(cache=True, inline="always")
def _cell_bound(t, d, k0, u0, du0, c0, k1, u1, du1, c1):
    """A table cell's bound at edge parameter ``t``: the grid point's distance ``d`` less the slope
    bounds per grid unit ``k`` times the offsets from the grid point (grid units).
    """
    return d - k0 * abs(u0 + du0 * t - c0) - k1 * abs(u1 + du1 * t - c1)


@njit(cache=True, nogil=True)
def _table_runs(i, q1, dq, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals, run_lo, run_hi, first):
    """The stretches of the edge ``q1 + t dq`` (``t`` in [0, 1]) where table ``i`` proves its pair
    clear, written to ``run_lo``/``run_hi`` from ``first``; returns how many.

    In a grid point's cell (the states within half a step of it, joint by joint) the table bounds
    the pair's distance by the point's distance less its slope bounds times the offsets from it
    (the bound :func:`_table_lb` takes). Along a straight edge that bound is concave and piecewise
    linear in ``t`` (kinks where the edge passes the grid point's coordinates), so where it is
    positive in a cell is one interval, found exactly from its values at the cell's entry, exit
    and kinks. The edge's projection on the table's joints is walked cell by cell (a line through
    the grid); intervals that meet make one stretch. A stretch reaching an end of the edge extends
    past it (-1, 2): the tests at the ends cover parameters beyond them.
    """
    nd = tb_nd[i]
    j0, j1 = tb_js[i, 0], tb_js[i, 1]
    n0, n1 = tb_n[i, 0], tb_n[i, 1]
    h0, h1 = tb_h[i, 0], tb_h[i, 1]
    u0, du0 = (q1[j0] - tb_lo[i, 0]) / h0, dq[j0] / h0
    u1, du1 = 0.0, 0.0
    if nd == 2:
        u1, du1 = (q1[j1] - tb_lo[i, 1]) / h1, dq[j1] / h1
    c0, c1 = math.floor(u0 + 0.5), math.floor(u1 + 0.5)
    s0, s1 = (1 if du0 > 0.0 else -1), (1 if du1 > 0.0 else -1)
    tp = np.empty(4)  # a cell's entry, kinks and exit
    fv = np.empty(4)  # the bound there
    m = 0
    start = -1.0  # the open stretch's first parameter, -1: none open
    last = 0.0  # and its last so far
    s = 0.0
    for _ in range(n0 + n1 + 4):  # the cells a line crosses in the grid (and one off it either side)
        # the parameter where the line leaves the cell, per axis (its boundaries: the half steps)
        e0 = (c0 + 0.5 * s0 - u0) / du0 if du0 != 0.0 else np.inf
        e1 = (c1 + 0.5 * s1 - u1) / du1 if du1 != 0.0 else np.inf
        end = min(e0, e1, 1.0)
        pos, lo, hi = False, 0.0, 0.0
        if 0 <= c0 < n0 and 0 <= c1 < n1:
            cell = tb_off[i] + int(c0) * n1 + int(c1)
            d = tb_vals[cell, 0] - 1e-9  # (a margin for the rounding of the parameters below)
            k0 = tb_vals[cell, 1] * h0
            k1 = tb_vals[cell, 2] * h1 if nd == 2 else 0.0
            npt = 1
            tp[0] = s
            for c, u, du in ((c0, u0, du0), (c1, u1, du1)):
                if du != 0.0:
                    tk = (c - u) / du
                    if s < tk < end:
                        tp[npt] = tk
                        npt += 1
            if npt == 3 and tp[2] < tp[1]:
                tp[1], tp[2] = tp[2], tp[1]
            tp[npt] = end
            npt += 1
            first_pos, last_pos = -1, -1
            for k in range(npt):
                fv[k] = _cell_bound(tp[k], d, k0, u0, du0, c0, k1, u1, du1, c1)
                if fv[k] > 0.0:
                    last_pos = k
                    if first_pos < 0:
                        first_pos = k
            if first_pos >= 0:  # concave: positive between the roots next to these
                pos = True
                a = first_pos
                lo = tp[a] if a == 0 else tp[a - 1] + (tp[a] - tp[a - 1]) * fv[a - 1] / (fv[a - 1] - fv[a])
                b = last_pos
                hi = tp[b] if b == npt - 1 else tp[b] + (tp[b + 1] - tp[b]) * fv[b] / (fv[b] - fv[b + 1])
        if start >= 0.0 and not (pos and lo == s):  # the open stretch ends where this cell begins
            run_lo[first + m], run_hi[first + m] = (-1.0 if start == 0.0 else start), last
            m += 1
            start = -1.0
        if pos:
            if start < 0.0:
                start = lo
            last = hi
            if hi < end:
                run_lo[first + m], run_hi[first + m] = (-1.0 if start == 0.0 else start), hi
                m += 1
                start = -1.0
        if end >= 1.0:
            if start >= 0.0:
                run_lo[first + m], run_hi[first + m] = (-1.0 if start == 0.0 else start), 2.0
                m += 1
            return m
        s = max(s, end)
        if e0 <= e1:
            c0 += s0
        if e1 <= e0:
            c1 += s1
    if start >= 0.0 and last > start:  # (not reached: the loop walks every cell) what was proven
        run_lo[first + m], run_hi[first + m] = (-1.0 if start == 0.0 else start), last
        m += 1
    return m


@njit(cache=True, inline="always")
def _reach(margin, rate):
    """How far along the edge (its parameter) a pair ``margin`` apart stays apart when it nears at
    most ``rate`` per unit of the parameter, slightly less (rounding): ``inf`` if it does not move.
    """
    if rate <= 0.0:
        return np.inf
    return margin / rate * (1.0 - 1e-9)


@njit(cache=True, inline="always")
def _to_world(j, v, R, p, pts):
    """World position of point ``pts[v]`` (joint ``j``'s frame): a vertex, a vertex set's centre."""
    x, y, z = pts[v, 0], pts[v, 1], pts[v, 2]
    return (
        R[j, 0, 0] * x + R[j, 0, 1] * y + R[j, 0, 2] * z + p[j, 0],
        R[j, 1, 0] * x + R[j, 1, 1] * y + R[j, 1, 2] * z + p[j, 1],
        R[j, 2, 0] * x + R[j, 2, 1] * y + R[j, 2, 2] * z + p[j, 2],
    )


@njit(cache=True, inline="always")
def _strictly_inside(k, y0, y1, y2, h0, h1, h2):
    """Whether point ``y`` (a static primitive's frame) lies inside it by more than 1e-5 m: a box
    (``k`` 0, half extents ``h``), a cylinder (1, radius ``h0``, half length ``h1``), a sphere (2).
    """
    eps = 1e-5
    if k == 0:
        return abs(y0) < h0 - eps and abs(y1) < h1 - eps and abs(y2) < h2 - eps
    if k == 1:
        return y0 * y0 + y1 * y1 < (h0 - eps) * (h0 - eps) and abs(y2) < h1 - eps
    return y0 * y0 + y1 * y1 + y2 * y2 < (h0 - eps) * (h0 - eps)


@njit(cache=True, nogil=True)
def _hull_gap(o, j, first, count, R, p, hv_local, sh_kind, sh_R, sh_t, sh_par, cx, cy, cz):
    """A lower bound on the distance between the hull of a geometry's vertices and static shape
    ``o``, and whether one of the vertices lies strictly inside the shape.

    The vertices ``hv_local[first:first + count]`` are in joint ``j``'s frame (``R[j]``, ``p[j]``);
    ``(cx, cy, cz)`` is a point of the geometry (its centre, world frame). Along a unit direction
    ``n`` the two are at least ``min_v n.v - max_x n.x`` apart (the shape's support), for any
    ``n``: the shape's axes and the direction from it to the geometry's centre (a box), the axis
    and the radial direction to the centre (a cylinder), the direction to the centre (a sphere).
    """
    # vertex y = A v + b in the shape's frame: A = sh_R[o] R[j], b = sh_R[o] p[j] + sh_t[o]
    a00, a01, a02, a10, a11, a12, a20, a21, a22 = _mul33(sh_R, o, R, j)
    b0 = sh_R[o, 0, 0] * p[j, 0] + sh_R[o, 0, 1] * p[j, 1] + sh_R[o, 0, 2] * p[j, 2] + sh_t[o, 0]
    b1 = sh_R[o, 1, 0] * p[j, 0] + sh_R[o, 1, 1] * p[j, 1] + sh_R[o, 1, 2] * p[j, 2] + sh_t[o, 1]
    b2 = sh_R[o, 2, 0] * p[j, 0] + sh_R[o, 2, 1] * p[j, 1] + sh_R[o, 2, 2] * p[j, 2] + sh_t[o, 2]
    # the geometry's centre in the shape's frame: the last direction
    c0 = sh_R[o, 0, 0] * cx + sh_R[o, 0, 1] * cy + sh_R[o, 0, 2] * cz + sh_t[o, 0]
    c1 = sh_R[o, 1, 0] * cx + sh_R[o, 1, 1] * cy + sh_R[o, 1, 2] * cz + sh_t[o, 1]
    c2 = sh_R[o, 2, 0] * cx + sh_R[o, 2, 1] * cy + sh_R[o, 2, 2] * cz + sh_t[o, 2]
    k = sh_kind[o]
    h0, h1, h2 = sh_par[o, 0], sh_par[o, 1], sh_par[o, 2]
    if k == 1:
        c2 = 0.0  # a cylinder: the radial direction
    nc = math.sqrt(c0 * c0 + c1 * c1 + c2 * c2)
    if nc > 1e-12:
        n0, n1, n2 = c0 / nc, c1 / nc, c2 / nc
    else:
        n0, n1, n2 = 0.0, 0.0, 1.0
    if k == 0:
        sup = abs(n0) * h0 + abs(n1) * h1 + abs(n2) * h2
    else:
        sup = h0  # the radius (sphere; cylinder across its axis)
    lo0 = lo1 = lo2 = lon = np.inf
    hi0 = hi1 = hi2 = -np.inf
    inside = False
    for v in range(first, first + count):
        x, y, z = hv_local[v, 0], hv_local[v, 1], hv_local[v, 2]
        y0 = a00 * x + a01 * y + a02 * z + b0
        y1 = a10 * x + a11 * y + a12 * z + b1
        y2 = a20 * x + a21 * y + a22 * z + b2
        lo0, hi0 = min(lo0, y0), max(hi0, y0)
        lo1, hi1 = min(lo1, y1), max(hi1, y1)
        lo2, hi2 = min(lo2, y2), max(hi2, y2)
        lon = min(lon, n0 * y0 + n1 * y1 + n2 * y2)
        if not inside:
            inside = _strictly_inside(k, y0, y1, y2, h0, h1, h2)
    gap = lon - sup
    if k == 0:
        gap = max(gap, lo0 - h0, -h0 - hi0, lo1 - h1, -h1 - hi1, lo2 - h2, -h2 - hi2)
    elif k == 1:
        gap = max(gap, lo2 - h1, -h1 - hi2)
    return gap, inside


@njit(cache=True, inline="always")
def _shape_center(o, sh_R, sh_t):
    """World position of static shape ``o``'s centre (x = sh_R^T (0 - t))."""
    return (
        -(sh_R[o, 0, 0] * sh_t[o, 0] + sh_R[o, 1, 0] * sh_t[o, 1] + sh_R[o, 2, 0] * sh_t[o, 2]),
        -(sh_R[o, 0, 1] * sh_t[o, 0] + sh_R[o, 1, 1] * sh_t[o, 1] + sh_R[o, 2, 1] * sh_t[o, 2]),
        -(sh_R[o, 0, 2] * sh_t[o, 0] + sh_R[o, 1, 2] * sh_t[o, 1] + sh_R[o, 2, 2] * sh_t[o, 2]),
    )


@njit(cache=True, inline="always")
def _closest_seg(a0, a1, a2, b0, b1, b2):
    """The point of segment [a, b] nearest the origin and which ends it needs (bit 0 a, bit 1 b)."""
    e0, e1, e2 = b0 - a0, b1 - a1, b2 - a2
    ee = e0 * e0 + e1 * e1 + e2 * e2
    t = -(a0 * e0 + a1 * e1 + a2 * e2)
    if t <= 0.0 or ee < 1e-30:
        return a0, a1, a2, 1
    if t >= ee:
        return b0, b1, b2, 2
    t /= ee
    return a0 + t * e0, a1 + t * e1, a2 + t * e2, 3


@njit(cache=True, inline="always")
def _closest_tri(a0, a1, a2, b0, b1, b2, c0, c1, c2):
    """The point of triangle abc nearest the origin and the corners it needs (bits 0-2: a, b, c),
    by its Voronoi regions (Ericson, Real-Time Collision Detection, 5.1.5).
    """
    ab0, ab1, ab2 = b0 - a0, b1 - a1, b2 - a2
    ac0, ac1, ac2 = c0 - a0, c1 - a1, c2 - a2
    d1 = -(ab0 * a0 + ab1 * a1 + ab2 * a2)
    d2 = -(ac0 * a0 + ac1 * a1 + ac2 * a2)
    if d1 <= 0.0 and d2 <= 0.0:
        return a0, a1, a2, 1
    d3 = -(ab0 * b0 + ab1 * b1 + ab2 * b2)
    d4 = -(ac0 * b0 + ac1 * b1 + ac2 * b2)
    if d3 >= 0.0 and d4 <= d3:
        return b0, b1, b2, 2
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        t = d1 / (d1 - d3) if d1 > d3 else 0.0
        return a0 + t * ab0, a1 + t * ab1, a2 + t * ab2, 3
    d5 = -(ab0 * c0 + ab1 * c1 + ab2 * c2)
    d6 = -(ac0 * c0 + ac1 * c1 + ac2 * c2)
    if d6 >= 0.0 and d5 <= d6:
        return c0, c1, c2, 4
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        t = d2 / (d2 - d6) if d2 > d6 else 0.0
        return a0 + t * ac0, a1 + t * ac1, a2 + t * ac2, 5
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and d4 - d3 >= 0.0 and d5 - d6 >= 0.0:
        den = (d4 - d3) + (d5 - d6)
        t = (d4 - d3) / den if den > 0.0 else 0.0
        return b0 + t * (c0 - b0), b1 + t * (c1 - b1), b2 + t * (c2 - b2), 6
    s = va + vb + vc
    if abs(s) < 1e-30:  # flat: a side's nearest point will do (any point of the triangle is valid)
        return _closest_seg(a0, a1, a2, b0, b1, b2)
    v, w = vb / s, vc / s
    return a0 + ab0 * v + ac0 * w, a1 + ab1 * v + ac1 * w, a2 + ab2 * v + ac2 * w, 7


@njit(cache=True, nogil=True)
def _gjk_gap(pair, ja, ga, jb, gb, o, R, p, hv_local, hv_adj_first, hv_adj, hv_seed, sh_kind, sh_R, sh_t,
             sh_par, thr, d0, d1, d2, sa, sb, Y):  # fmt: skip
    """A lower bound on the distance between the hull A of vertex set ``ga`` (joint ``ja``) and B:
    static shape ``o`` (``pair`` False) or the hull of vertex set ``gb`` (joint ``jb``), that stops
    once it exceeds ``thr`` or can no longer do so.

    GJK on the Minkowski difference D = A - B (Gilbert, Johnson and Keerthi 1988): for any
    direction v, the point w of D smallest along v gives the bound ``v.w / |v|`` (every point of
    D is at least that far along v). v is the point nearest the origin of a simplex of up to four
    points of D (so ``|v|`` bounds the distance from above), each new w added and the simplex cut
    to the corners the nearest point needs (:func:`_closest_seg`, :func:`_closest_tri`, the
    tetrahedron's faces): on polytopes exact in a few steps, where Gilbert's first method (v on
    the segment [v, w] only) crawled along faces. The bound is valid whatever v is: the simplex
    only decides how fast it grows. ``(d0, d1, d2)``: the first direction, from B towards A;
    ``sa``, ``sb``: the vertices the first climbs start from (-1: the set's seeds); ``Y`` (4, 3):
    scratch for the simplex (the caller's: an allocation a call was a fifth of its time).

    Returns ``(bound, v0, v1, v2, sa, sb)``: the bound, the last direction and support vertices
    (a warm start for the next call on a nearby state: see :func:`_search`).

    The support points: a climb along the hull's edges (:func:`~pickplace.planning.covers.hull_graph`)
    from the last one's vertex (or the best of the set's six seeds) to a vertex with no neighbour
    farther along the direction, which is a farthest one on a convex polytope; a few dozen vertices
    read, not all of them. Written out here, not called: see :func:`_search`.
    """
    ny = 0
    v0, v1, v2 = d0, d1, d2  # a direction first; after one step the simplex's nearest point
    best = -np.inf
    a0 = a1 = a2 = b0 = b1 = b2 = 0.0
    for step in range(_GJK_STEPS):
        vv = v0 * v0 + v1 * v1 + v2 * v2
        nv = math.sqrt(vv)
        if nv < 1e-12 or (step > 0 and nv <= thr):
            return best, v0, v1, v2, sa, sb  # touching, or within thr of each other
        # w = s_A(-v) - s_B(v): A's vertex smallest along v, B's point largest along v
        for side in range(2 if pair else 1):
            j, g, v = (ja, ga, sa) if side == 0 else (jb, gb, sb)
            f = -1.0 if side == 0 else 1.0
            c0 = f * (R[j, 0, 0] * v0 + R[j, 1, 0] * v1 + R[j, 2, 0] * v2)  # in the joint's frame
            c1 = f * (R[j, 0, 1] * v0 + R[j, 1, 1] * v1 + R[j, 2, 1] * v2)
            c2 = f * (R[j, 0, 2] * v0 + R[j, 1, 2] * v1 + R[j, 2, 2] * v2)
            if v < 0:
                m = -np.inf
                for k in range(6):
                    u = hv_seed[g, k]
                    x = c0 * hv_local[u, 0] + c1 * hv_local[u, 1] + c2 * hv_local[u, 2]
                    if x > m:
                        m = x
                        v = u
            else:
                m = c0 * hv_local[v, 0] + c1 * hv_local[v, 1] + c2 * hv_local[v, 2]
            moved = True
            while moved:
                moved = False
                for e in range(hv_adj_first[v], hv_adj_first[v + 1]):
                    u = hv_adj[e]
                    x = c0 * hv_local[u, 0] + c1 * hv_local[u, 1] + c2 * hv_local[u, 2]
                    if x > m:  # strictly farther: the climb ends
                        m = x
                        v = u
                        moved = True
            if side == 0:
                sa = v
                a0, a1, a2 = _to_world(j, v, R, p, hv_local)
            else:
                sb = v
                b0, b1, b2 = _to_world(j, v, R, p, hv_local)
        if not pair:  # the static shape's support, in its frame (y = sh_R x + t)
            e0 = sh_R[o, 0, 0] * v0 + sh_R[o, 0, 1] * v1 + sh_R[o, 0, 2] * v2
            e1 = sh_R[o, 1, 0] * v0 + sh_R[o, 1, 1] * v1 + sh_R[o, 1, 2] * v2
            e2 = sh_R[o, 2, 0] * v0 + sh_R[o, 2, 1] * v1 + sh_R[o, 2, 2] * v2
            k = sh_kind[o]
            if k == 0:
                y0 = sh_par[o, 0] if e0 >= 0 else -sh_par[o, 0]
                y1 = sh_par[o, 1] if e1 >= 0 else -sh_par[o, 1]
                y2 = sh_par[o, 2] if e2 >= 0 else -sh_par[o, 2]
            elif k == 1:
                rr = math.sqrt(e0 * e0 + e1 * e1)
                y0 = sh_par[o, 0] * e0 / rr if rr > 1e-12 else 0.0
                y1 = sh_par[o, 0] * e1 / rr if rr > 1e-12 else 0.0
                y2 = sh_par[o, 1] if e2 >= 0 else -sh_par[o, 1]
            else:
                y0, y1, y2 = sh_par[o, 0] * e0 / nv, sh_par[o, 0] * e1 / nv, sh_par[o, 0] * e2 / nv
            y0, y1, y2 = y0 - sh_t[o, 0], y1 - sh_t[o, 1], y2 - sh_t[o, 2]
            b0 = sh_R[o, 0, 0] * y0 + sh_R[o, 1, 0] * y1 + sh_R[o, 2, 0] * y2
            b1 = sh_R[o, 0, 1] * y0 + sh_R[o, 1, 1] * y1 + sh_R[o, 2, 1] * y2
            b2 = sh_R[o, 0, 2] * y0 + sh_R[o, 1, 2] * y1 + sh_R[o, 2, 2] * y2
        w0, w1, w2 = a0 - b0, a1 - b1, a2 - b2
        vw = v0 * w0 + v1 * w1 + v2 * w2
        best = max(best, vw / nv)
        if best > thr:
            return best, v0, v1, v2, sa, sb
        if step > 0 and vv - vw <= 1e-10 * vv:
            # w is no nearer than v along v: v is (numerically) the nearest point
            return best, v0, v1, v2, sa, sb
        Y[ny, 0], Y[ny, 1], Y[ny, 2] = w0, w1, w2
        ny += 1
        # the simplex's point nearest the origin, and the corners it needs (a bit each)
        if ny == 1:
            v0, v1, v2, mask = w0, w1, w2, 1
        elif ny == 2:
            v0, v1, v2, mask = _closest_seg(Y[0, 0], Y[0, 1], Y[0, 2], w0, w1, w2)
        elif ny == 3:
            v0, v1, v2, mask = _closest_tri(Y[0, 0], Y[0, 1], Y[0, 2], Y[1, 0], Y[1, 1], Y[1, 2], w0, w1, w2)
        else:  # a tetrahedron: the nearest of its faces that the origin lies beyond
            mask = 0
            dmin = np.inf
            for fi in range(4):
                i, j, k, c = _FACES[fi]  # the face (i, j, k), c the corner opposite
                e0, e1, e2 = Y[j, 0] - Y[i, 0], Y[j, 1] - Y[i, 1], Y[j, 2] - Y[i, 2]
                f0, f1, f2 = Y[k, 0] - Y[i, 0], Y[k, 1] - Y[i, 1], Y[k, 2] - Y[i, 2]
                n0, n1, n2 = e1 * f2 - e2 * f1, e2 * f0 - e0 * f2, e0 * f1 - e1 * f0
                so = -(Y[i, 0] * n0 + Y[i, 1] * n1 + Y[i, 2] * n2)  # the origin's side
                sl = (Y[c, 0] - Y[i, 0]) * n0 + (Y[c, 1] - Y[i, 1]) * n1 + (Y[c, 2] - Y[i, 2]) * n2
                if so * sl > 0.0:
                    continue  # the origin is on the inner side of this face
                x0, x1, x2, fm = _closest_tri(Y[i, 0], Y[i, 1], Y[i, 2], Y[j, 0], Y[j, 1], Y[j, 2], Y[k, 0],
                                             Y[k, 1], Y[k, 2])  # fmt: skip
                dd = x0 * x0 + x1 * x1 + x2 * x2
                if dd < dmin:
                    dmin = dd
                    v0, v1, v2 = x0, x1, x2
                    mask = ((fm & 1) << i) | (((fm >> 1) & 1) << j) | (((fm >> 2) & 1) << k)
            if mask == 0:
                return best, v0, v1, v2, sa, sb  # the origin is inside: the hulls overlap
        m = 0
        for i in range(ny):
            if mask & (1 << i):
                Y[m, 0], Y[m, 1], Y[m, 2] = Y[i, 0], Y[i, 1], Y[i, 2]
                m += 1
        ny = m
    return best, v0, v1, v2, sa, sb


@njit(cache=True, nogil=True)
def _pieces_clear(ja, va, jb, vb, o, hulls_done, find_hit, thr, R, p, hv_first, hv_count, hv_local,
                  hv_adj_first, hv_adj, hv_seed, vs_c, vs_r, pc_first, pc_count, sh_kind, sh_R, sh_t,
                  sh_par, Y):  # fmt: skip
    """Whether vertex set ``va`` (joint ``ja``) and ``vb`` (joint ``jb``; -1: static primitive
    ``o``) are apart by more than ``thr``: their hulls (unless ``hulls_done``), then ``va``'s convex
    pieces against ``vb``'s hull and, where one of them is too near, against ``vb``'s pieces (the
    side with pieces goes first). Every distance is a lower bound (:func:`_gjk_gap`); the pieces
    together contain the mesh's surface, so all of them apart means the meshes are.

    Returns 1 (apart), 0 (not shown) or -1: ``find_hit`` and a vertex of a piece near the static
    primitive (the pieces' vertices are the mesh's) lies strictly inside it, a collision.
    """
    zero, yes = va - va, va >= 0  # runtime values, not literals (see _search)
    no = not yes
    if vb >= 0:
        if not hulls_done:
            ca0, ca1, ca2 = _to_world(ja, va, R, p, vs_c)
            cb0, cb1, cb2 = _to_world(jb, vb, R, p, vs_c)
            e0, e1, e2 = ca0 - cb0, ca1 - cb1, ca2 - cb2
            if math.sqrt(e0 * e0 + e1 * e1 + e2 * e2) - vs_r[va] - vs_r[vb] > thr:
                return 1
            if _gjk_gap(yes, ja, va, jb, vb, zero, R, p, hv_local, hv_adj_first, hv_adj, hv_seed, sh_kind,
                        sh_R, sh_t, sh_par, thr, e0, e1, e2, -1, -1, Y)[0] > thr:  # fmt: skip
                return 1
        if pc_count[va] == 0:
            if pc_count[vb] == 0:
                return 0
            ja, va, jb, vb = jb, vb, ja, va
    elif pc_count[va] == 0:
        return 0
    for pa in range(pc_first[va], pc_first[va] + pc_count[va]):
        ca0, ca1, ca2 = _to_world(ja, pa, R, p, vs_c)
        if vb < 0:  # against the static primitive
            if _shape_dist(sh_kind, sh_R, sh_t, sh_par, o, ca0, ca1, ca2) - vs_r[pa] > thr:
                continue
            c0, c1, c2 = _shape_center(o, sh_R, sh_t)
            if _gjk_gap(no, ja, pa, ja, pa, o, R, p, hv_local, hv_adj_first, hv_adj, hv_seed, sh_kind,
                        sh_R, sh_t, sh_par, thr, ca0 - c0, ca1 - c1, ca2 - c2, -1, -1,
                        Y)[0] > thr:  # fmt: skip
                continue
            f, n = hv_first[pa], hv_count[pa]
            if find_hit and _inside_any(o, ja, f, n, R, p, hv_local, sh_kind, sh_R, sh_t, sh_par):
                return -1
            return 0
        for pb in range(-1, pc_count[vb]):  # the hull of b, then its pieces
            w = vb if pb < 0 else pc_first[vb] + pb
            cb0, cb1, cb2 = _to_world(jb, w, R, p, vs_c)
            e0, e1, e2 = ca0 - cb0, ca1 - cb1, ca2 - cb2
            if math.sqrt(e0 * e0 + e1 * e1 + e2 * e2) - vs_r[pa] - vs_r[w] > thr or _gjk_gap(
                yes, ja, pa, jb, w, zero, R, p, hv_local, hv_adj_first, hv_adj, hv_seed, sh_kind, sh_R, sh_t,
                sh_par, thr, e0, e1, e2, -1, -1, Y)[0] > thr:  # fmt: skip
                if pb < 0:
                    break  # apart from b's whole hull
                continue
            if pb >= 0 or pc_count[vb] == 0:
                return 0
    return 1


@njit(cache=True, nogil=True)
def _inside_any(o, j, first, count, R, p, hv_local, sh_kind, sh_R, sh_t, sh_par):
    """Whether a vertex of ``hv_local[first:first + count]`` (joint ``j``'s frame) lies strictly
    inside static primitive ``o`` (:func:`_strictly_inside`).
    """
    for v in range(first, first + count):
        x0, x1, x2 = _to_world(j, v, R, p, hv_local)
        y0 = sh_R[o, 0, 0] * x0 + sh_R[o, 0, 1] * x1 + sh_R[o, 0, 2] * x2 + sh_t[o, 0]
        y1 = sh_R[o, 1, 0] * x0 + sh_R[o, 1, 1] * x1 + sh_R[o, 1, 2] * x2 + sh_t[o, 1]
        y2 = sh_R[o, 2, 0] * x0 + sh_R[o, 2, 1] * x1 + sh_R[o, 2, 2] * x2 + sh_t[o, 2]
        if _strictly_inside(sh_kind[o], y0, y1, y2, sh_par[o, 0], sh_par[o, 1], sh_par[o, 2]):
            return True
    return False


@njit(cache=True, nogil=True)
def _search(q1, q2, resolution, coarse_inflation, single, doubt, max_doubt, sp_out, ss_out, F, I, H):  # noqa: E741
    """The edge search of :func:`edge_search` (``single`` False) and the test of
    :func:`state_search` at ``q1`` (``single`` True; ``q2`` is ``q1``): one loop that runs one pair
    test per pass.

    The pair test is written out once, here, rather than called: a numba function taking the
    model's arrays increments and decrements every array's reference count per call, in the caller
    and again in the callee (inlined ones too), about 320 atomic operations per state, measured as
    half the kernel's time; written out, the arrays are the function's own for the whole search.

    The test at ``q`` for ``delta`` of the edge (the loop's first half): a pair is cleared when it
    is apart at ``q`` by more than its motion over ``delta`` of the edge: each sphere is inflated by
    ``delta`` times its own motion bound per unit of edge parameter (``sinf`` (S,), geometry spheres
    ``ginf`` (G,); for a self pair only the joints that move the two geometries apart count:
    ``ssa_inf``/``ssb_inf`` (Pm,) for the geometry spheres, ``ssa_rate``/``ssb_rate`` (Pm, most)
    for their spheres), so a pass covers every state within ``delta`` of ``q``. ``delta`` 0: the
    plain test at ``q``. A pair the spheres cannot clear may be cleared by its distance table
    (``tb_of`` (P,): table index or -1), looked up before the spheres, which are many; a static
    pair the spheres leave, by GJK on its hull (each vertex inflated by ``delta * hinf`` (G,)) and
    the convex pieces; where GJK fails at a sample, :func:`_hull_gap` looks for a vertex inside.

    The rows tested come from list ``t_in`` of ``sp_l``/``ss_l`` (0 every row, 1 the rows the
    edge's middle left, 2 those a top interval's middle left, 3 a probe's one row). Not
    ``t_collect``: the test stops at
    the first row not cleared (``code``: ``r >= 0`` static row ``r``, ``-(r + 2)`` self row ``r``;
    -1 every row cleared), the one that stopped the last test (``hint``) tried first. ``t_collect``:
    every row is tested and those not cleared are written to list ``t_out``. ``hit``: a surface
    vertex of a geometry lies strictly inside a static solid that is the geometry itself
    (``sh_solid``; not the box around a static mesh) at ``q`` (a collision the exact check reports
    too); only looked for when ``t_sample`` (``q`` is one of the samples the answer is about).

    Each row keeps a *window*: the edge parameters a test proved it clear for, its margin at the
    tested state over its own motion (geometry sphere, table, spheres or hull), joined with the
    last one where they overlap. A later test inside a row's window skips the row, and a test
    none of whose rows needs testing computes no state (``states`` counts those computed). A state
    places the joint frames and the geometry spheres' centres; a geometry's sphere points only
    when its spheres are tested. Static rows try the shape's bounding sphere before its frame;
    GJK starts from the row's last direction and support vertices (any direction gives a valid
    bound; a near one converges in a step or two). An interval end stopped by a static row near a
    solid is probed at once (stage 3): that row alone, at the end itself (a sample), for a vertex
    inside the solid, so a collision is found where it is rather than after everything before it
    was cleared (replayed bookshelf_small_ur5 edges: 26 % fewer states); the probe reuses the state.

    Returns ``(n_doubt, states, n_sp, n_ss)``: see :func:`edge_search`; single: ``n_doubt`` -1 for a
    hit, and the rows not cleared in ``sp_out[:n_sp]``, ``ss_out[:n_ss]``.
    """
    (parents, M, idx_q, jkind, axes, pt_joint, pt_local, s_radius, gb_radius, g_first, g_count,
     sh_kind, sh_R, sh_t, sh_par, sp_pair, sp_g, sp_o, ss_pair, ss_a, ss_b, tb_pair, tb_nd, tb_js,
     tb_lo, tb_h, tb_n, tb_off, tb_vals, Wp, L, Lg, ss_ma, ss_mb, hv_first, hv_count, hv_local,
     hv_surf, sh_solid, Lh, hv_adj_first, hv_adj, hv_seed, vs_c, vs_r, pc_first, pc_count,
     sh_vs) = _unpack(F, I, H)  # fmt: skip
    P = Wp.shape[0]
    nq = q1.shape[0]
    S = s_radius.shape[0]
    G = gb_radius.shape[0]
    Ps = sp_pair.shape[0]
    Pm = ss_pair.shape[0]
    dq = np.empty(nq)
    absdq = np.empty(nq)
    maxdq = 0.0
    for j in range(nq):
        dq[j] = q2[j] - q1[j]
        absdq[j] = abs(dq[j])
        maxdq = max(maxdq, absdq[j])
    if single:  # no motion: every rate is 0 (one array for all four)
        psweep = np.zeros(max(P, S, G))
        sinf = ginf = hinf = psweep
    else:
        psweep = _rowdot(Wp, absdq)
        sinf = _rowdot(L, absdq)
        ginf = _rowdot(Lg, absdq)
        hinf = _rowdot(Lh, absdq)
    pmax = 0.0
    for k in range(P):
        pmax = max(pmax, psweep[k])
    most = 1
    for g in range(G):
        most = max(most, g_count[g])
    ssa_inf = np.zeros(Pm)
    ssb_inf = np.zeros(Pm)
    ssa_rate = np.empty((Pm, most))  # per self row, each sphere's motion relative to the other side
    ssb_rate = np.empty((Pm, most))  # (filled where a row's spheres are first tested: rate_at)
    rate_at = np.zeros(Pm, np.bool_)
    hsa_inf = np.zeros(Pm)  # and the hull vertices'
    hsb_inf = np.zeros(Pm)
    for i in range(0 if single else Pm):  # single: no motion
        a, b = ss_a[i], ss_b[i]
        for j in range(nq):
            ma, mb = ss_ma[i, j] * absdq[j], ss_mb[i, j] * absdq[j]
            ssa_inf[i] += ma * Lg[a, j]
            ssb_inf[i] += mb * Lg[b, j]
            hsa_inf[i] += ma * Lh[a, j]
            hsb_inf[i] += mb * Lh[b, j]
    tb_of = np.full(P, -1, np.int64)
    n_tb = tb_pair.shape[0]
    n_runs = 0
    for i in range(n_tb):
        tb_of[tb_pair[i]] = i
        n_runs += 0 if single else tb_n[i, 0] + tb_n[i, 1] + 4
    # each table's stretches of the edge where it proves its pair clear (a row tested inside one
    # is cleared for all of it, without a state)
    run_lo = np.empty(n_runs)
    run_hi = np.empty(n_runs)
    run_first = np.zeros(n_tb + 1, np.int64)
    for i in range(0 if single else n_tb):  # single: the tables' bounds at the state itself
        run_first[i + 1] = run_first[i] + _table_runs(i, q1, dq, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off,
                                                      tb_vals, run_lo, run_hi, run_first[i])  # fmt: skip
    n_sh = sh_kind.shape[0]  # each static shape's bounding sphere: a test without its frame first
    sh_c = np.empty((n_sh, 3))
    sh_r = np.empty(n_sh)
    for o in range(n_sh):
        sh_c[o, 0], sh_c[o, 1], sh_c[o, 2] = _shape_center(o, sh_R, sh_t)
        e0, e1, e2 = sh_par[o, 0], sh_par[o, 1], sh_par[o, 2]
        sh_r[o] = math.sqrt(e0 * e0 + e1 * e1 + e2 * e2) if sh_kind[o] == _BOX else math.sqrt(
            e0 * e0 + e1 * e1) if sh_kind[o] == _CYL else e0  # fmt: skip
    scratch = np.empty(most)
    cand = np.empty(most, np.int64)
    n_fine = max(1, int(math.ceil(maxdq / resolution - 1e-12)))
    n = min(max(1, int(math.ceil(pmax / (2.0 * coarse_inflation)))), n_fine)
    width = 1 << max(0, int(math.ceil(math.log2(n_fine / n))))
    n_top = (n_fine + width - 1) // width
    nj = parents.shape[0]
    R = np.empty((nj, 3, 3))
    p = np.empty((nj, 3))
    X = np.empty((pt_joint.shape[0], 3))
    q = np.empty(nq)
    # the row lists (see above) and their lengths
    sp_l = np.empty((4, Ps), np.int64)  # (3: the one row of a probe)
    ss_l = np.empty((4, Pm), np.int64)
    n_spl = np.zeros(4, np.int64)
    n_ssl = np.zeros(4, np.int64)
    for i in range(Ps):
        sp_l[0, i] = i
    for i in range(Pm):
        ss_l[0, i] = i
    n_spl[0], n_ssl[0] = Ps, Pm
    # state of each sample: the smallest half width (in steps) it was cleared for, or -1, and with
    # which row list (the top interval whose list was used; -1 the edge's)
    cleared = np.full(n_fine + 1, -1, np.int64)
    cleared_top = np.full(n_fine + 1, -1, np.int64)
    in_doubt = np.zeros(n_fine + 1, np.bool_)
    ka = np.empty(2 * (n_fine + 2), np.int64)  # the stack of intervals: first sample, width
    kw = np.empty(2 * (n_fine + 2), np.int64)
    # each row's window: the edge parameters where a test proved it clear (its own margin over its
    # own motion), so a later test inside the window skips the row, and a test every row of which
    # is inside its window needs no state at all
    win_lo = np.full(Ps + Pm, 2.0)
    win_hi = np.full(Ps + Pm, -1.0)
    g_at = np.full(G, -1, np.int64)  # the state whose sphere points each geometry's X rows hold
    # GJK's warm start per row: the last direction and support vertices (-1: none yet)
    wv = np.empty((Ps + Pm, 3))
    wsa = np.full(Ps + Pm, -1, np.int64)
    wsb = np.full(Ps + Pm, -1, np.int64)
    Y = np.empty((4, 3))  # GJK's simplex
    hint = -1
    n_doubt = 0
    states = 0
    fk_t = -1.0  # the edge parameter of the state placed last
    # the first test: the edge's middle, every row, for the whole edge (the rows it clears drop out
    # of every later test: on a free edge most pairs are far from each other); single: at q1
    stage = 0  # of the test: 0 the first, 1 an interval's end, 2 a top interval's middle, 3 a probe
    t_par, delta, t_in, t_out, t_collect = 0.5, 0.5, 0, 1, True
    t_sample = n_fine % 2 == 0
    if single:
        t_par, delta, t_sample = 0.0, 0.0, True
    ti = -1  # the top interval; the interval being tested: first sample a, last b, width w
    top = -1  # ti once its middle has been tested (its row list 2 then in use), else -1
    cur = 1  # the row list of the ends' tests
    a = b = w = e = 0
    ei = 2  # next for the interval: 0 / 1 test its first / last end, 2 take the next interval,
    # 3 not cleared (its top interval's middle, or halve it), 4 halve it
    m_iv = 0
    # runtime values for arguments that would be constants: numba compiles a callee once per literal
    # argument value (the callees were compiled two to four times each: ~15 s of a fresh compile)
    zero, yes = nq - nq, nq >= 0
    no = not yes
    while True:
        # ---- the pair test at q1 + t_par * dq ----
        t_lo, t_hi = t_par - delta, t_par + delta
        n_s = n_spl[t_in]
        n_sp = 0
        n_ss = 0
        result = -1
        hit = False
        use_hint = hint != -1 and not t_collect
        for c in range(-1 if use_hint else 0, n_s + n_ssl[t_in]):
            if c < 0:
                code = hint
            else:
                code = sp_l[t_in, c] if c < n_s else -(ss_l[t_in, c - n_s] + 2)
                if use_hint and code == hint:
                    continue
            ri = code if code >= 0 else Ps - code - 2
            if win_lo[ri] <= t_lo and t_hi <= win_hi[ri]:
                continue  # proven clear there already
            t = tb_of[sp_pair[code] if code >= 0 else ss_pair[-code - 2]]
            if t >= 0:  # a stretch of its table's
                for r in range(run_first[t], run_first[t + 1]):
                    if run_lo[r] <= t_lo and t_hi <= run_hi[r]:
                        win_lo[ri], win_hi[ri] = run_lo[r], run_hi[r]
                        break
                if win_lo[ri] <= t_lo and t_hi <= win_hi[ri]:
                    continue
            if t_par != fk_t:  # place the state (a probe's is still placed)
                for j in range(nq):
                    q[j] = q1[j] + t_par * dq[j]
                states += 1
                _fk_frames(q, parents, M, idx_q, jkind, axes, R, p)
                _place(S, S + G, pt_joint, pt_local, R, p, X)  # the geometry spheres' centres
                fk_t = t_par
            ok = True
            hw = delta  # the half width of the window the test proves, at least delta
            if code >= 0:  # a static row: the geometry's sphere (the shape's bounding sphere first)
                k, g, o = sp_pair[code], sp_g[code], sp_o[code]
                e0, e1, e2 = X[S + g, 0] - sh_c[o, 0], X[S + g, 1] - sh_c[o, 1], X[S + g, 2] - sh_c[o, 2]
                ee = e0 * e0 + e1 * e1 + e2 * e2
                m = sh_r[o] + gb_radius[g]
                near = ee < (m + delta * ginf[g]) * (m + delta * ginf[g])  # the shape's bounding sphere
                if not near:
                    if stage != 0:
                        hw = _reach(math.sqrt(ee) - m, ginf[g])
                else:
                    m = _shape_dist(sh_kind, sh_R, sh_t, sh_par, o, X[S + g, 0], X[S + g, 1], X[S + g, 2])
                    m -= gb_radius[g]
                    near = m - delta * ginf[g] < 0.0
                    if not near:
                        hw = _reach(m, ginf[g])
            else:  # a self row: the two geometry spheres
                i = -code - 2
                k, ga, gb = ss_pair[i], ss_a[i], ss_b[i]
                xa0, xa1, xa2 = X[S + ga, 0], X[S + ga, 1], X[S + ga, 2]
                xb0, xb1, xb2 = X[S + gb, 0], X[S + gb, 1], X[S + gb, 2]
                Ra = gb_radius[ga] + delta * ssa_inf[i]
                Rb = gb_radius[gb] + delta * ssb_inf[i]
                d0, d1, d2 = xa0 - xb0, xa1 - xb1, xa2 - xb2
                dd = d0 * d0 + d1 * d1 + d2 * d2
                near = dd < (Ra + Rb) * (Ra + Rb)
                if not near and stage != 0:  # (the first test's rows cleared are not tested again)
                    hw = _reach(math.sqrt(dd) - gb_radius[ga] - gb_radius[gb], ssa_inf[i] + ssb_inf[i])
            if near:  # the pair's distance table
                t = tb_of[k]
                if t >= 0:
                    lb = _table_lb(t, k, q, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals, Wp)
                    if lb - delta * psweep[k] >= 0.0:
                        near = False
                        hw = _reach(lb, psweep[k])
            if near and code >= 0:  # a static row's spheres, hull, pieces
                hw = np.inf
                if g_at[g] != states:  # the geometry's spheres, once a state
                    g_at[g] = states
                    _place(g_first[g], g_first[g] + g_count[g], pt_joint, pt_local, R, p, X)
                for s in range(g_first[g], g_first[g] + g_count[g]):
                    d = _shape_dist(sh_kind, sh_R, sh_t, sh_par, o, X[s, 0], X[s, 1], X[s, 2])
                    d -= s_radius[s]
                    if d - delta * sinf[s] < 0.0:
                        ok = False
                        break
                    hw = min(hw, _reach(d, sinf[s]))
                if not ok and hv_count[g] > 0 and delta * hinf[g] <= _HULL_REACH:
                    # the hull's distance (GJK, from the row's last direction and vertex)
                    thr = delta * hinf[g] + CLEAR_TOL_M
                    j = pt_joint[S + g]
                    if wsa[ri] >= 0:
                        c0, c1, c2 = wv[ri, 0], wv[ri, 1], wv[ri, 2]
                    else:
                        c0, c1, c2 = _shape_center(o, sh_R, sh_t)
                        c0, c1, c2 = X[S + g, 0] - c0, X[S + g, 1] - c1, X[S + g, 2] - c2
                    gap, c0, c1, c2, sa_, _ = _gjk_gap(no, j, g, j, g, o, R, p, hv_local,
                                                       hv_adj_first, hv_adj, hv_seed, sh_kind, sh_R,
                                                       sh_t, sh_par, thr, c0, c1, c2, wsa[ri],
                                                       -1, Y)  # fmt: skip
                    if c0 * c0 + c1 * c1 + c2 * c2 > 1e-24:
                        wv[ri, 0], wv[ri, 1], wv[ri, 2], wsa[ri] = c0, c1, c2, sa_
                    ok = gap > thr
                    if ok:
                        hw = _reach(gap - CLEAR_TOL_M, hinf[g])
                    elif t_sample and hv_surf[g] == 1 and sh_solid[o] == 1:
                        # a vertex inside the solid: a collision
                        gap, inside = _hull_gap(o, j, hv_first[g], hv_count[g], R, p, hv_local,
                                                sh_kind, sh_R, sh_t, sh_par, X[S + g, 0],
                                                X[S + g, 1], X[S + g, 2])  # fmt: skip
                        if inside:
                            hit = True
                            break
                    if not ok and (sh_vs[o] >= 0 or pc_count[g] > 0):  # a static mesh; pieces
                        res = _pieces_clear(pt_joint[S + g], g, zero, sh_vs[o], o, no,
                                            t_sample and sh_solid[o] == 1, thr, R, p, hv_first,
                                            hv_count, hv_local, hv_adj_first, hv_adj, hv_seed, vs_c,
                                            vs_r, pc_first, pc_count, sh_kind, sh_R, sh_t,
                                            sh_par, Y)  # fmt: skip
                        if res < 0:
                            hit = True
                            break
                        ok = res > 0
                        hw = delta
            elif near:  # a self row's: each geometry's spheres against the other's, hulls, pieces
                for gg in (ga, gb):
                    if g_at[gg] != states:
                        g_at[gg] = states
                        _place(g_first[gg], g_first[gg] + g_count[gg], pt_joint, pt_local, R, p, X)
                if not rate_at[i]:
                    rate_at[i] = True
                    for s in range(g_count[ga]):
                        x = 0.0
                        for j in range(nq):
                            x += ss_ma[i, j] * L[g_first[ga] + s, j] * absdq[j]
                        ssa_rate[i, s] = x
                    for s in range(g_count[gb]):
                        x = 0.0
                        for j in range(nq):
                            x += ss_mb[i, j] * L[g_first[gb] + s, j] * absdq[j]
                        ssb_rate[i, s] = x
                # b's spheres near a's geometry sphere, then a's spheres near b's against those;
                # the window: the least reach of the sphere tests that cleared (each its margin at
                # q over its two sides' motion; a square root only where it may be the least)
                fb = g_first[gb]
                n_c = 0
                ga0, gb0 = gb_radius[ga], gb_radius[gb]
                hw = np.inf
                for sb in range(g_count[gb]):
                    rb0 = s_radius[fb + sb]
                    rb = rb0 + delta * ssb_rate[i, sb]
                    d0, d1, d2 = X[fb + sb, 0] - xa0, X[fb + sb, 1] - xa1, X[fb + sb, 2] - xa2
                    dd = d0 * d0 + d1 * d1 + d2 * d2
                    if dd < (Ra + rb) * (Ra + rb):
                        scratch[n_c] = rb
                        cand[n_c] = fb + sb
                        n_c += 1
                    else:
                        rate = ssa_inf[i] + ssb_rate[i, sb]
                        lim = ga0 + rb0 + hw * rate
                        if dd < lim * lim:
                            hw = _reach(math.sqrt(dd) - ga0 - rb0, rate)
                fa = g_first[ga]
                for sa in range(g_count[ga] if n_c > 0 else 0):
                    ra0 = s_radius[fa + sa]
                    ra = ra0 + delta * ssa_rate[i, sa]
                    d0, d1, d2 = X[fa + sa, 0] - xb0, X[fa + sa, 1] - xb1, X[fa + sa, 2] - xb2
                    dd = d0 * d0 + d1 * d1 + d2 * d2
                    if dd >= (ra + Rb) * (ra + Rb):
                        rate = ssa_rate[i, sa] + ssb_inf[i]
                        lim = ra0 + gb0 + hw * rate
                        if dd < lim * lim:
                            hw = _reach(math.sqrt(dd) - ra0 - gb0, rate)
                        continue
                    for cc in range(n_c):
                        sb = cand[cc]
                        d0 = X[fa + sa, 0] - X[sb, 0]
                        d1 = X[fa + sa, 1] - X[sb, 1]
                        d2 = X[fa + sa, 2] - X[sb, 2]
                        dd = d0 * d0 + d1 * d1 + d2 * d2
                        rr = ra + scratch[cc]
                        if dd < rr * rr:
                            ok = False
                            break
                        rb0 = s_radius[sb]
                        rate = ssa_rate[i, sa] + ssb_rate[i, sb - fb]
                        lim = ra0 + rb0 + hw * rate
                        if dd < lim * lim:
                            hw = _reach(math.sqrt(dd) - ra0 - rb0, rate)
                    if not ok:
                        break
                hw = max(hw, delta) if ok else delta  # (spheres failed: a hull or the pieces decide)
                if (
                    not ok
                    and hv_count[ga] > 0
                    and hv_count[gb] > 0
                    and delta * (hsa_inf[i] + hsb_inf[i]) <= _HULL_REACH
                ):
                    # the hulls' distance
                    thr = delta * (hsa_inf[i] + hsb_inf[i]) + CLEAR_TOL_M
                    if wsa[ri] >= 0:
                        c0, c1, c2 = wv[ri, 0], wv[ri, 1], wv[ri, 2]
                    else:
                        c0, c1, c2 = xa0 - xb0, xa1 - xb1, xa2 - xb2
                    gap, c0, c1, c2, sa_, sb_ = _gjk_gap(yes, pt_joint[S + ga], ga,
                                                         pt_joint[S + gb], gb, zero, R, p, hv_local,
                                                         hv_adj_first, hv_adj, hv_seed, sh_kind,
                                                         sh_R, sh_t, sh_par, thr, c0, c1, c2,
                                                         wsa[ri], wsb[ri], Y)  # fmt: skip
                    if c0 * c0 + c1 * c1 + c2 * c2 > 1e-24:
                        wv[ri, 0], wv[ri, 1], wv[ri, 2], wsa[ri], wsb[ri] = c0, c1, c2, sa_, sb_
                    ok = gap > thr
                    if ok:
                        hw = _reach(gap - CLEAR_TOL_M, hsa_inf[i] + hsb_inf[i])
                    elif pc_count[ga] > 0 or pc_count[gb] > 0:
                        ok = _pieces_clear(pt_joint[S + ga], ga, pt_joint[S + gb], gb, zero, yes, no,
                                           thr, R, p, hv_first, hv_count, hv_local, hv_adj_first,
                                           hv_adj, hv_seed, vs_c, vs_r, pc_first, pc_count, sh_kind,
                                           sh_R, sh_t, sh_par, Y) > 0  # fmt: skip
            if ok:
                if stage != 0:  # the window: joined with the row's last one where they overlap
                    lo, hi = t_par - hw, t_par + hw  # (the first test's rows cleared are not tested again)
                    if lo <= win_hi[ri] and win_lo[ri] <= hi:
                        win_lo[ri], win_hi[ri] = min(lo, win_lo[ri]), max(hi, win_hi[ri])
                    else:
                        win_lo[ri], win_hi[ri] = lo, hi
            else:
                if not t_collect:
                    result = code
                    break
                if code >= 0:
                    sp_l[t_out, n_sp] = code
                    n_sp += 1
                else:
                    ss_l[t_out, n_ss] = -code - 2
                    n_ss += 1
        # ---- what it means ----
        if hit:
            return -1, states, 0, 0
        if stage == 0:
            if single:
                for i in range(n_sp):
                    sp_out[i] = sp_l[1, i]
                for i in range(n_ss):
                    ss_out[i] = ss_l[1, i]
                return 0, states, n_sp, n_ss
            n_spl[1], n_ssl[1] = n_sp, n_ss
            if n_sp + n_ss == 0:
                return 0, states, 0, 0
        elif stage == 1:
            if w == 1:  # a sample: cleared or in doubt
                if result == -1:
                    cleared[e] = 0
                else:
                    hint = result
                    in_doubt[e] = True
                    doubt[n_doubt] = e
                    n_doubt += 1
                    if n_doubt > max_doubt:  # the caller takes another route: stop here
                        return n_doubt, states, 0, 0
                ei += 1
            elif result == -1:
                cleared[e] = w
                cleared_top[e] = top
                ei += 1
            else:
                hint = result
                ei = 3  # the interval is not cleared
                g, o = sp_g[max(result, 0)], sp_o[max(result, 0)]
                if result >= 0 and hv_count[g] > 0 and hv_surf[g] == 1 and sh_solid[o] == 1:
                    # a probe: the row that stopped it, at the end itself (a sample), for a vertex
                    # inside the solid (a collision found here, not after everything before it)
                    stage, delta, t_in = 3, 0.0, 3
                    sp_l[3, 0], n_spl[3], n_ssl[3] = result, 1, 0
                    continue
        elif stage == 2:  # a top interval's middle: the rows it clears for all of it leave its halves
            n_spl[2], n_ssl[2] = n_sp, n_ss
            cur = 2
            ei = 2 if n_sp + n_ss == 0 else 4
        # (stage 3, a probe that found no collision: the interval stays not cleared, ei 3)
        # ---- the next test: the intervals of the top intervals, first to last, coarse to fine ----
        while True:
            if ei == 3:  # not cleared: a top interval's middle first, then halved
                if top == -1 and w >= 4:
                    top = ti
                    break
                ei = 4
            if ei == 4:
                h = w // 2
                ka[m_iv], kw[m_iv] = a + h, h
                ka[m_iv + 1], kw[m_iv + 1] = a, h
                m_iv += 2
                ei = 2
            if ei == 2:  # the next interval
                if m_iv == 0:
                    ti += 1
                    if ti >= n_top:
                        return n_doubt, states, 0, 0
                    top, cur = -1, 1
                    ka[0], kw[0] = ti * width, width
                    m_iv = 1
                m_iv -= 1
                a, w = ka[m_iv], kw[m_iv]
                if a >= n_fine:
                    continue
                b = min(a + w, n_fine)
                ei = 0
            e = a if ei == 0 else b
            if w == 1:
                if cleared[e] >= 0 or in_doubt[e]:  # at a sample: valid for every row list
                    ei += 1
                    continue
            elif cleared[e] >= w and (cleared_top[e] == -1 or cleared_top[e] == top):
                ei += 1  # cleared for a half width >= this one already, for these rows
                continue
            break
        if ei == 3:  # a top interval's middle, its rows, for the whole of it
            stage = 2
            t_par, delta = (a + b) / (2.0 * n_fine), (b - a) / (2.0 * n_fine)
            t_in, t_out, t_collect, t_sample = 1, 2, True, (a + b) % 2 == 0
        else:
            stage = 1
            t_par, delta = e / n_fine, (w / n_fine) / 2.0 if w > 1 else 0.0
            t_in, t_collect, t_sample = cur, False, True


@njit(cache=True, nogil=True)
def state_search(q, sp_out, ss_out, F, I, H):  # noqa: E741
    """The edge search's test at one state ``q`` (nq,), every pair (see :func:`_search`).

    Returns ``(hit, n_sp, n_ss)``: ``hit`` a collision proven (a surface vertex strictly inside a
    static solid), else the static rows ``sp_out[:n_sp]`` and self rows ``ss_out[:n_ss]`` that the
    spheres, tables and hulls could not clear (only the exact check can decide those).
    """
    # single (True) and max_doubt (unused) as runtime values: as constants, numba would compile the
    # whole search a second time for them
    single, most = q.shape[0] >= 0, q.shape[0]
    n_doubt, _, n_sp, n_ss = _search(q, q, 1.0, 1.0, single, sp_out, most, sp_out, ss_out, F, I, H)
    return n_doubt < 0, n_sp, n_ss


@njit(cache=True, nogil=True)
def edge_search(q1, q2, resolution, coarse_inflation, doubt, max_doubt, F, I, H):  # noqa: E741
    """Clear the edge ``q1 -> q2`` with the spheres, coarse to fine.

    The edge is cut into intervals whose ends are samples of the finest grid
    (``ceil(max|dq| / resolution)`` steps, the samples of ``interpolate_edge``); an interval is
    cleared when the spheres, inflated by their motion over half the interval, clear every pair at
    both ends. Intervals not cleared are halved down to single steps; a sample the spheres cannot
    clear at its own state is *in doubt*: only the exact check can decide it. A top interval whose
    ends do not clear it is tested at its middle first: the pairs cleared there for the whole of it
    drop out of its halves' tests (an edge far from everything in one stretch and near something in
    another tests only the near pairs there).

    Parameters
    ----------
    doubt : (max_doubt + 1,) int64 array, out
        The samples in doubt, in the order found (bisection-like: coarse ends first).
    max_doubt : int
        Stop once more samples than this are in doubt (the count returned then exceeds it).

    Returns
    -------
    (n_doubt, states, n_fine) : (int, int, int)
        ``n_doubt`` 0: the edge is free (every sample and, where cleared continuously, every state
        in between); -1: a sample is in collision (a surface vertex inside a static solid there,
        which the exact check reports too). ``states``: samples whose spheres were tested.
        ``n_fine``: the edge's steps (0: ``q1 == q2``, nothing searched: a state, not an edge).
    """
    maxdq = 0.0
    for j in range(q1.shape[0]):
        maxdq = max(maxdq, abs(q2[j] - q1[j]))
    if maxdq == 0.0:
        return 0, 0, 0
    n_fine = max(1, int(math.ceil(maxdq / resolution - 1e-12)))  # as in _search
    single = q1.shape[0] < 0  # False, as a runtime value (see state_search)
    n_doubt, states, _, _ = _search(q1, q2, resolution, coarse_inflation, single, doubt, max_doubt, doubt,
                                    doubt, F, I, H)  # fmt: skip
    return n_doubt, states, n_fine


def warm_up() -> None:
    """Compile the kernels into numba's on-disk cache (a no-op, apart from loading, once cached).

    ``python -m pickplace.planning.collision_kernel`` runs it; the demo starts it on the spare core
    while it calibrates, so that a fresh machine does not wait for the compilation when it plans.
    """
    # (the checker calls the package's module, also under ``python -m``, which runs a second copy
    # as __main__)
    from pickplace.planning.collision import CollisionChecker
    from pickplace.workcell import load_workcell

    wc = load_workcell()
    ch = CollisionChecker(wc.robot)
    q = np.asarray(wc.home, float)
    ch.edge_free(q, np.clip(q + 0.2, wc.robot.lower, wc.robot.upper), math.radians(0.5))
    ch._pair_margins(q[None], need=0.0)
    # every entry point with the types the checker passes (a path above may end before one of them:
    # the planner's first state check compiled state_search for ~15 s inside its time limit)
    ch.prepare()
    ch.in_collision(q)


if __name__ == "__main__":
    warm_up()
