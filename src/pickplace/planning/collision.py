"""Fast, exact collision checking of states and whole joint-space edges.

:class:`CollisionChecker` answers the same question as :meth:`pickplace.robot.Robot.in_collision`
(any checked pair of the robot's collision model in contact) but for many states at once:

1. a batched forward kinematics (compiled, :mod:`~pickplace.planning.collision_kernel`) gives every
   joint frame of a state;
2. a *conservative* sphere model (every moving geometry covered by spheres that contain its
   surface, built here from the meshes/primitives themselves) is tested against the static
   geometries (exact box / cylinder / sphere distance; other shapes by their local AABB) and against
   the other moving geometries of each checked pair. A pair whose spheres are apart is proven free;
3. only the pairs the spheres cannot clear are checked exactly, one pair at a time, with
   ``pin.computeCollision`` (the exact mesh test), the deepest sphere overlap first, stopping at the
   first contact.

Where an edge needs a pair's *distance* (a lower bound that clears an interval), it is taken between
the convex hulls of the two geometries (GJK, a few microseconds) instead of between the meshes (a BVH
distance query, 0.2-0.5 ms on the MotionBenchMaker arms): a hull contains its mesh, so the hulls'
distance never exceeds the meshes'. A concave mesh also has convex pieces, the hulls of clusters of
its triangles: every triangle lies in one piece, so the smallest distance of the pieces is again a
lower bound, and a much tighter one near a concavity (the MBM UR5's upper arm beside its base: 16
piece distances, ~50 us, bound 7.8 mm where the meshes are 10.9 mm apart and the hulls touch). Only
where the pieces touch too is the mesh distance computed.

Because the spheres contain the geometry, the answer equals the exact check: spheres only ever
*prove free*, never declare a collision. (The spherized URDFs shipped with MotionBenchMaker are not
used: nothing shows they contain the meshes, so they could not be used to declare a state free.)

Edges are validated continuously where it is cheap, in one compiled call
(:func:`~pickplace.planning.collision_kernel.edge_search`): between two samples every point of a
sphere moves at most ``sum_j L_j |dq_j|`` (``L_j`` bounds the sphere's distance from joint ``j``; for a
self pair only the joints that move the two geometries apart count), so each sphere inflated by its own
bound over half an interval, tested at the interval's ends, covers the swept volume. Intervals the
inflated spheres cannot clear are halved down to the stated joint resolution; the samples whose
spheres still touch are *in doubt* and go to the exact path, pair by pair, deepest overlap first: a
lower bound on the pair's distance (hulls, pieces, then meshes) at one sample clears the samples
within its reach along the edge, and where it is 0 the exact ``pin.computeCollision`` decides.
"""

from __future__ import annotations

import functools
import math
from collections import OrderedDict
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from pickplace.planning import table_store
from pickplace.planning.collision_kernel import (
    CLEAR_TOL_M,
    build_kernel_model,
    edge_search,
    kernel_margins,
    state_search,
)
from pickplace.planning.covers import (
    _radius,
    _sphere_count,
    _triangles,
    convex_hull,
    convex_pieces,
    cover_spheres,
    hull_graph,
    hull_vertices,
)
from pickplace.robot import Robot, disable_cached_gjk_guess

__all__ = [
    "CollisionChecker",
    "CheckStats",
    "interpolate_edge",
    "bisection_order",
]


def _refine_table(tab: NDArray, slope: NDArray, h: NDArray) -> bool:
    """Whether a 2-D table is worth half the step: some of its positive grid points' cells it does
    not clear (the point's distance less its slope bounds times the half steps not positive), and
    either a good share of them (``_TABLE_REFINE_SHARE``) or the slack eats over half the median
    distance. A table that clears every cell gains nothing from a finer grid.
    """
    ok = tab > 0
    if not ok.any():
        return False
    pen = (slope * (h / 2)).sum(axis=-1)
    share = float(np.mean(tab[ok] - pen[ok] <= 0))
    return bool(share > 0 and (share > _TABLE_REFINE_SHARE or np.median(pen[ok]) > 0.5 * np.median(tab[ok])))


class _BoundedCache(OrderedDict):
    """A dict that forgets its least recently used entries beyond ``maxsize``."""

    def __init__(self, maxsize: int) -> None:
        super().__init__()
        self.maxsize = maxsize

    def __getitem__(self, key):
        value = super().__getitem__(key)
        self.move_to_end(key)
        return value

    def __setitem__(self, key, value) -> None:
        super().__setitem__(key, value)
        self.move_to_end(key)
        while len(self) > self.maxsize:
            self.popitem(last=False)


# sphere covers, hulls and pieces, distance tables of the geometries seen in this process, by shape
# (not by robot or world: a scene rebuilt with the same obstacles reuses them); bounded so that a
# long sweep over many worlds does not grow without end
_SPHERE_CACHE: _BoundedCache = _BoundedCache(maxsize=2048)
_WORLD_TABLES: _BoundedCache = _BoundedCache(maxsize=64)  # obstacle pairs' tables, last worlds
_TABLE_STEP = 0.06  # rad, grid step of the 1-D distance tables
_TABLE_STEP_2D = 0.1  # rad, of the 2-D ones (built only for pairs the spheres cannot clear)
_TABLE_MOST_POINTS = 70_000  # grid points of a refined table at most (a 2-D build ~2-4 s at that
# size, once per machine: kept on disk, planning.table_store)
_TABLE_REFINE_SHARE = 0.1  # a 2-D table is refined while it leaves this share of its positive grid
# points' cells unclear (see _refine_table; MBM UR5, replayed captured edges, 0.25 -> 0.1, forearm /
# wrist 2 127 -> 253 a side: bookshelf_small_ur5 10.3 -> 8.9 ms a problem, table_pick_ur5 2.05 ->
# 1.89, narrow box_ur5 208 -> 202; its first build 5.4 -> 7.2 s, then read from disk)
_TABLE_WEAK_SHARE = 0.5  # a 2-D table where the spheres leave at least this share of its grid weak
# One sphere per 3 cm of a geometry's extent (at most 40): fine enough that the compiled pass proves
# most free edges on its own (default cell, 40 random free 1-rad edges: 1 cm-coarser covers of one
# sphere per 10 cm proved 1, these 23, one per 2 cm 26 at three times the cost per edge)
_SPHERES_MOST = 40
# an edge with more samples in doubt than this goes to the distance-anchored search (default cell,
# demo roadmap of 2733 edges: all edges by doubts 10.5 s, with this fallback see benchmarks.md).
# Most edges in doubt are blocked (a self pair, a mesh: where the spheres cannot find a collision)
# and collide at their first samples in doubt: the search stops at 5, not 17 (replayed edges, same
# answers: narrow box_ur5 -13 %, bookshelf_small_ur5 -14 %, default-cell PRM -6 to -9 %; 2: the same, 1:
# slower on the Panda and the PRM edges)
_MOST_DOUBTS = 4
_FIRST_EXACT = 4  # of those, the samples with the deepest sphere overlaps checked exactly first
# m: an edge's first intervals are as long as keeps every pair's motion over half of one below this.
# The rows' windows (collision_kernel._search) carry a test's proof past its interval, so long
# intervals cost little where they fail: replayed default-cell PRM edges, kernel alone, 114-121 ->
# 87-95 us an edge at 0.03 -> 0.24 (0.12: 88, 0.5: 101); MBM RRT-Connect edges unchanged
_COARSE_M = 0.24
_kernels_loaded = False  # this process has called each compiled entry point once (see prepare)
# m, taken off hull, piece and mesh distances (and so off the tables made of them): GJK overestimates
# by up to its tolerance (~1e-6 m) and coal calls meshes that its distance puts ~1e-6 m apart in
# contact. The kernel's tolerance (CLEAR_TOL_M), which the spheres' radii also include
_GJK_TOL = CLEAR_TOL_M


@dataclass
class CheckStats:
    """Counters of a checker (mutable on purpose: they count)."""

    states: int = 0  # states decided (sphere-proven or exact)
    exact_pairs: int = 0  # exact pair tests run (collision or mesh distance)
    hull_pairs: int = 0  # convex-hull distance queries
    edges: int = 0  # edges validated
    edge_states: int = 0  # states sampled on edges
    covered: int = 0  # states at the asked resolution on the edges decided (what a plain
    #                          state-by-state validator would have checked; a colliding edge counts
    #                          up to its end)
    sphere_edges: int = 0  # edges the compiled sphere pass proved free on its own
    vertex_hits: int = 0  # states and edges the compiled pass proved in collision (a hull vertex)

    def to_dict(self) -> dict:
        """The counters as a plain dict."""
        return {
            "states": self.states,
            "exact_pairs": self.exact_pairs,
            "hull_pairs": self.hull_pairs,
            "edges": self.edges,
            "edge_states": self.edge_states,
            "covered": self.covered,
            "sphere_edges": self.sphere_edges,
            "vertex_hits": self.vertex_hits,
        }


def _bisection_iter(n: int):
    """Indices ``0..n-1`` in bisection order, lazily (see :func:`bisection_order`)."""
    queue = [(0, n - 1)]
    while queue:
        nxt = []
        for lo, hi in queue:
            if lo > hi:
                continue
            mid = (lo + hi) // 2
            yield mid
            nxt += [(lo, mid - 1), (mid + 1, hi)]
        queue = nxt


def bisection_order(n: int) -> NDArray[np.int64]:
    """Indices ``0..n-1`` in bisection (van der Corput-like) order: middle first, then quarters ..."""
    return np.fromiter(_bisection_iter(max(n, 0)), dtype=np.int64, count=max(n, 0))


@functools.lru_cache(maxsize=4096)
def _bisection_cached(n: int) -> tuple[int, ...]:
    return tuple(bisection_order(n).tolist())


@functools.lru_cache(maxsize=4096)
def _unit_grid(n: int) -> NDArray[np.float64]:
    """``np.linspace(0, 1, n + 1)`` (the parameters of :func:`interpolate_edge`), read-only."""
    t = np.linspace(0.0, 1.0, n + 1)
    t.flags.writeable = False
    return t


def interpolate_edge(q1: ArrayLike, q2: ArrayLike, max_step: float) -> NDArray[np.float64]:
    """States from ``q1`` to ``q2`` (both included), no joint moving more than ``max_step`` per step.

    Returns
    -------
    ndarray, shape (M, nq)
    """
    q1, q2 = np.asarray(q1, float), np.asarray(q2, float)
    n = max(1, int(np.ceil(np.max(np.abs(q2 - q1)) / max_step - 1e-12)))
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    return q1 + t * (q2 - q1)


# ------------------------------------------------------------------------------- sphere covers
def _starts(lens: NDArray) -> NDArray:
    """Start index of each run of lengths ``lens`` in their concatenation (for ``reduceat``)."""
    out = np.zeros(len(lens), dtype=np.int64)
    np.cumsum(lens[:-1], out=out[1:])
    return out


def _rotate(R: NDArray, v: NDArray) -> NDArray:
    """``R @ v`` for stacks (..., 3, 3) and (..., 3), broadcast; three multiply-adds beat einsum."""
    return R[..., 0] * v[..., 0, None] + R[..., 1] * v[..., 1, None] + R[..., 2] * v[..., 2, None]


# ------------------------------------------------------------------------------------ checker
class CollisionChecker:
    """Exact collision checks of many states, accelerated by a conservative sphere model.

    Built from a robot's *current* collision world: rebuild it (or call :meth:`refresh`) after
    obstacles or attached objects change.

    Parameters
    ----------
    robot : Robot
    spheres_per_geometry : int
        Most spheres covering one moving geometry (one per 3 cm of its extent, at least 2).
    use_spheres : bool
        False: every state runs the plain exact check (``pin.computeCollisions``), for comparison.
    tables_2d : bool
        Also tabulate exact distances of the robot's own pairs moved by two joints where the
        spheres are weak (a wrist link and the forearm, the fixed base and the upper arm: pairs
        always closer than the spheres' slack: weak on at least half of the two joints' grid). Made
        once per robot and process (MBM UR5 5.0 s, Panda 0.5 s; the default cell has none); False for
        comparisons. Pairs moved by one joint always get a
        cheap 1-D table where the spheres are weak.
    """

    def __init__(
        self,
        robot: Robot,
        spheres_per_geometry: int = _SPHERES_MOST,
        use_spheres: bool = True,
        tables_2d: bool = True,
    ) -> None:
        self.robot = robot
        self.tables_2d = tables_2d
        self.spheres_per_geometry = spheres_per_geometry
        self.use_spheres = use_spheres
        self.stats = CheckStats()
        self.refresh()

    # ------------------------------------------------------------------ model snapshot
    def refresh(self) -> None:
        """Re-read the robot's collision model (after obstacles or attachments changed)."""
        r = self.robot
        self._kargs = None  # the compiled sphere pass, once the sphere model below is complete
        m, cm = r.model, r.collision_model
        self.model, self.cmodel = m, cm
        self.gdata = cm.createData()
        disable_cached_gjk_guess(self.gdata)  # else a check depends on the one before (see robot.py)
        self.data = m.createData()
        # single states: a dynamic AABB tree finds the pairs whose boxes overlap, so only those are
        # tested exactly (same pairs, same narrow phase: the answer of computeCollisions over all
        # pairs, 4-5x faster on free MBM states: UR5 194 -> 46 us, Panda 93 -> 19 us)
        self._broadphase = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(m, cm, self.gdata)
        self._build_hulls()
        self._version = self._model_version()
        self._edge_cache: dict[bytes, tuple[bool, float]] = {}  # same world, same edge, resolution <= asked
        nj = m.njoints
        self.parents = np.array([m.parents[j] for j in range(nj)])
        self.M = np.stack([m.jointPlacements[j].homogeneous for j in range(nj)])
        self.idx_q = np.array([m.joints[j].idx_q if j > 0 else -1 for j in range(nj)])
        kinds, axes = [], []
        for j in range(1, nj):
            sn = m.joints[j].shortname()
            ax = np.zeros(3)
            if sn in ("JointModelRX", "JointModelRY", "JointModelRZ"):
                ax["XYZ".index(sn[-1])] = 1.0
                kind = "R"
            elif sn in ("JointModelPX", "JointModelPY", "JointModelPZ"):
                ax["XYZ".index(sn[-1])] = 1.0
                kind = "P"
            elif sn == "JointModelRevoluteUnaligned":
                ax = np.asarray(m.joints[j].extract().axis, float)
                kind = "R"
            elif sn == "JointModelPrismaticUnaligned":
                ax = np.asarray(m.joints[j].extract().axis, float)
                kind = "P"
            else:
                raise ValueError(f"joint type {sn} is not supported by the batched checker")
            kinds.append(kind)
            axes.append(ax / np.linalg.norm(ax))
        self.kinds, self.axes = [""] + kinds, np.vstack([np.zeros(3)] + axes)
        self._aligned = [-1] + [
            int(np.argmax(np.abs(a))) if np.isclose(np.max(np.abs(a)), 1.0) and np.max(a) > 0 else -1
            for a in axes
        ]
        # ancestors of each joint (for the motion bound)
        self.chain = [[] for _ in range(nj)]
        for j in range(1, nj):
            c, k = [], j
            while k > 0:
                c.append(k)
                k = self.parents[k]
            self.chain[j] = c[::-1]
        objs = list(cm.geometryObjects)
        # moving geometries -> spheres in their joint frame
        centers, radii, sgeom, sjoint = [], [], [], []
        self.g_spheres: dict[int, NDArray] = {}
        for gi, g in enumerate(objs):
            if g.parentJoint == 0:
                continue
            key = (self._geom_key(g), self.spheres_per_geometry)
            if key not in _SPHERE_CACHE or key[0] is None:
                c, rad = cover_spheres(g.geometry, _sphere_count(g.geometry, self.spheres_per_geometry))
                if key[0] is not None:
                    _SPHERE_CACHE[key] = (c, rad)
            else:
                c, rad = _SPHERE_CACHE[key]
            P = g.placement.homogeneous
            cj = c @ P[:3, :3].T + P[:3, 3]
            start = len(radii)
            centers.append(cj)
            radii.extend(rad.tolist())
            sgeom += [gi] * len(rad)
            sjoint += [g.parentJoint] * len(rad)
            self.g_spheres[gi] = np.arange(start, start + len(rad))
        self.s_center = np.vstack(centers) if centers else np.zeros((0, 3))
        # the spheres grown by the clearing tolerance: a sphere gap > 0 is a mesh gap > CLEAR_TOL_M
        self.s_radius = np.asarray(radii, float) + CLEAR_TOL_M
        self.s_joint = np.asarray(sjoint, dtype=np.int64)
        self.L = self._motion_bounds(self.s_center, self.s_radius, self.s_joint)
        # pair tests. Static-vs-moving: every moving sphere against every static shape of a kind at
        # once (one matmul), then the smallest clearance per (geometry, shape). Moving-vs-moving: the
        # geometries' bounding spheres first, sphere-level tests only for the pairs they cannot clear.
        self.pairs = [(cp.first, cp.second) for cp in cm.collisionPairs]
        self.n_pairs = len(self.pairs)
        moving = sorted(self.g_spheres)
        self.g_index = {g: i for i, g in enumerate(moving)}
        self.g_starts = np.array([self.g_spheres[g][0] for g in moving], dtype=np.int64)
        # geometry bounding spheres in the joint frame, from their spheres
        gb_c, gb_r = [], []
        for g in moving:
            ids = self.g_spheres[g]
            c = self.s_center[ids].mean(axis=0)
            gb_c.append(c)
            gb_r.append(np.max(np.linalg.norm(self.s_center[ids] - c, axis=1) + self.s_radius[ids]))
        self.gb_center = np.asarray(gb_c).reshape(-1, 3)
        self.gb_radius = np.asarray(gb_r)
        self.gb_joint = np.array([objs[g].parentJoint for g in moving], dtype=np.int64)
        # sphere centres then geometry centres, grouped by joint: (joint, rows, local points (3, n))
        pts_j = np.concatenate([self.s_joint, self.gb_joint])
        pts = np.vstack([self.s_center, self.gb_center])
        self._point_groups = [
            (int(j), np.flatnonzero(pts_j == j), pts[pts_j == j].T.copy()) for j in np.unique(pts_j)
        ]
        statics: dict[str, list] = {"box": [], "cyl": [], "sph": []}
        spairs: dict[str, list] = {"box": [], "cyl": [], "sph": []}  # (pair, geometry row, shape col)
        self_pairs = []
        static_col: dict[int, tuple[str, int]] = {}
        # per kind, whether each static shape is the geometry itself (a primitive), not a box around
        # a mesh: only inside a solid that is the geometry does a vertex prove a collision
        self._st_solid: dict[str, list[bool]] = {"box": [], "cyl": [], "sph": []}
        self._st_geom: dict[str, list[int]] = {"box": [], "cyl": [], "sph": []}  # their objects
        for k, (a, b) in enumerate(self.pairs):
            ga, gb = objs[a], objs[b]
            if ga.parentJoint == 0 and gb.parentJoint == 0:
                continue
            if ga.parentJoint == 0 or gb.parentJoint == 0:
                st, mv = (a, b) if ga.parentJoint == 0 else (b, a)
                if st not in static_col:
                    kind, T_inv, par = self._static_shape(objs[st])
                    static_col[st] = (kind, len(statics[kind]))
                    statics[kind].append((T_inv, par))
                    self._st_geom[kind].append(st)
                    self._st_solid[kind].append(
                        isinstance(objs[st].geometry, (coal.Box, coal.Cylinder, coal.Sphere))
                    )
                kind, col = static_col[st]
                spairs[kind].append((k, self.g_index[mv], col))
            else:
                self_pairs.append((k, self.g_index[a], self.g_index[b]))
        self._st = {}
        for kind in statics:
            if not statics[kind]:
                continue
            Rt = np.concatenate([T[:3, :3].T for T, _ in statics[kind]], axis=1)  # (3, 3*O)
            t = np.concatenate([T[:3, 3] for T, _ in statics[kind]])  # (3*O,)
            par = np.stack([p for _, p in statics[kind]])  # (O, 3)
            sp = np.asarray(spairs[kind], dtype=np.int64).reshape(-1, 3)
            Rk = np.stack([T[:3, :3] for T, _ in statics[kind]])
            tk = np.stack([T[:3, 3] for T, _ in statics[kind]])
            self._st[kind] = (Rt, t, par, sp, Rk, tk)
        self.g_rows = [self.g_spheres[g] for g in moving]
        self.g_nspheres = np.array([len(r) for r in self.g_rows], dtype=np.int64)
        sp = np.asarray(self_pairs, dtype=np.int64).reshape(-1, 3)
        self._self = sp
        # sphere-level rows of each self pair
        self._self_rows = {}
        for k, ia, ib in sp:
            sa, sb = self.g_spheres[moving[ia]], self.g_spheres[moving[ib]]
            aa, bb = np.meshgrid(sa, sb, indexing="ij")
            self._self_rows[int(k)] = (aa.ravel(), bb.ravel())
        # motion bound per pair: the distance of a pair changes by at most Wp[k] @ |dq| along an edge
        # (self pairs: only the joints that are not common to both geometries' chains move them
        # relative to each other)
        Lg = np.zeros((len(moving), m.nq))
        for i, g in enumerate(moving):
            Lg[i] = self.L[self.g_spheres[g]].max(axis=0)
        self.Lg = Lg
        self._vertex_sets(objs, moving)
        self.Wp = np.zeros((self.n_pairs, m.nq))
        self._rel_masks: dict[int, tuple[NDArray, NDArray]] = {}  # self pair -> joints moving a, b apart

        def qmask(j: int) -> NDArray:
            mk = np.zeros(m.nq, bool)
            for jj in self.chain[j]:
                mk[self.idx_q[jj]] = True
            return mk

        for k, (a, b) in enumerate(self.pairs):
            ja, jb = objs[a].parentJoint, objs[b].parentJoint
            if ja == 0 and jb == 0:
                continue
            if ja == 0 or jb == 0:
                self.Wp[k] = Lg[self.g_index[b if ja == 0 else a]]
            else:
                ma, mb = qmask(ja), qmask(jb)
                common = ma & mb
                self.Wp[k] = Lg[self.g_index[a]] * (ma & ~common) + Lg[self.g_index[b]] * (mb & ~common)
                self._rel_masks[k] = (ma & ~common, mb & ~common)
        self._tables = self._distance_tables(objs) if self.use_spheres else []
        self._always_exact = np.array(
            [
                k
                for k, (a, b) in enumerate(self.pairs)
                if objs[a].parentJoint == 0 and objs[b].parentJoint == 0
            ],
            dtype=np.int64,
        )
        self._static_hit: bool | None = None  # the fixed-vs-fixed pairs, checked once per world
        km = build_kernel_model(self)
        self._kargs = km.args()
        self._kmotion = km.motion()
        self._kpack = km.packed()  # what the compiled entry points take
        # the rows a state check leaves (state_search's outputs, read before the next check)
        self._rows_out = np.empty(len(self._kargs[15]), np.int64), np.empty(len(self._kargs[18]), np.int64)
        self._doubt = np.empty(_MOST_DOUBTS + 2, np.int64)  # and the samples an edge search leaves

    def _vertex_sets(self, objs: list, moving: list[int]) -> None:
        """Vertex sets for the kernel's hull bounds, each in the frame of the joint that moves it.

        Sets 0..G-1: per moving geometry, vertices whose hull contains it (see
        :func:`~pickplace.planning.covers.hull_vertices`); then the convex pieces of those that have
        them (``pc_first``/``pc_count`` per set: the sets of its pieces); then, per static mesh (a
        fixed robot link, a mesh obstacle: the kernel's shape for it is a box around it), its hull
        and its pieces in the world frame (``sh_vs`` per kernel shape: its hull's set, or -1). Per
        set: ``hv_first``/``hv_count`` into ``hv_local`` (H, 3), the hull's edges (``hv_adj_first``
        (H + 1,), ``hv_adj``) and start vertices ``hv_seed`` (6,) (see
        :func:`~pickplace.planning.covers.hull_graph`), a bounding sphere ``vs_c`` (3,), ``vs_r``.
        Per moving geometry: ``hv_surf`` 1 where its hull's vertices lie on its surface, ``Lh``
        (G, nq) the motion bound of any point of its hull per unit of each joint.
        """
        sets: list[tuple[NDArray, tuple]] = []  # (vertices in the joint frame, hull graph)
        pieces_of: dict[int, tuple[int, int]] = {}  # set -> (first set, count) of its pieces

        def cached(tag: str, go, make):
            key = self._geom_key(go)
            ckey = None if key is None else (tag, *key)
            if ckey is not None and ckey in _SPHERE_CACHE:
                return _SPHERE_CACHE[ckey]
            out = make()
            if ckey is not None:
                _SPHERE_CACHE[ckey] = out
            return out

        def placed(V: NDArray, go) -> NDArray:
            P = go.placement.homogeneous
            return V @ P[:3, :3].T + P[:3, 3]

        def hull_set(go) -> tuple[NDArray, bool, tuple]:
            def make():
                V, on_surface = hull_vertices(go.geometry)
                return V, on_surface, hull_graph(V)

            return cached("vertices", go, make)

        def piece_sets(gi: int) -> list:
            go = objs[gi]

            def make():
                out = []
                for x in self._pieces[gi]:
                    V = np.asarray(x.points(), float).reshape(-1, 3)
                    out.append((V, hull_graph(V)))
                return out

            return cached("piece vertices", go, make) if self._pieces[gi] else []

        surf = []
        Lh = np.zeros((len(moving), self.model.nq))
        for i, g in enumerate(moving):
            go = objs[g]
            V, on_surface, graph = hull_set(go)
            Vj = placed(V, go)
            sets.append((Vj, graph))
            surf.append(int(on_surface and len(Vj) > 0))
            if len(Vj):
                c = (Vj.min(axis=0) + Vj.max(axis=0)) / 2
                r = float(np.max(np.linalg.norm(Vj - c, axis=1)))
                b = self._motion_bounds(c[None], np.array([r]), np.array([go.parentJoint]))[0]
                # surface vertices lie inside the geometry's spheres, whose bound holds for them too;
                # the pieces lie inside the hull, within the same sphere
                Lh[i] = np.minimum(b, self.Lg[i]) if on_surface else b
        for i, g in enumerate(moving):
            ps = piece_sets(g)
            if ps and len(sets[i][0]):
                pieces_of[i] = (len(sets), len(ps))
                sets.extend((placed(V, objs[g]), graph) for V, graph in ps)
        self._st_vs: dict[str, list[int]] = {}
        for kind, cols in self._st_geom.items():
            self._st_vs[kind] = []
            for st in cols:
                go = objs[st]
                V, _, graph = hull_set(go)
                if isinstance(go.geometry, (coal.Box, coal.Cylinder, coal.Sphere)) or len(V) == 0:
                    self._st_vs[kind].append(-1)  # a primitive: the kernel has it exactly
                    continue
                h = len(sets)
                self._st_vs[kind].append(h)
                sets.append((placed(V, go), graph))
                ps = piece_sets(st)
                if ps:
                    pieces_of[h] = (len(sets), len(ps))
                    sets.extend((placed(V, go), graph) for V, graph in ps)
        count = [len(V) for V, _ in sets]
        first = np.cumsum([0, *count])[:-1].astype(np.int64)
        adj_first, adj, seeds, centres, radii = [np.zeros(1, np.int64)], [], [], [], []
        n_adj = 0
        for (V, (gf, gn, gs)), base in zip(sets, first, strict=True):
            adj_first.append(n_adj + gf[1:])
            adj.append(gn + base)
            n_adj += len(gn)
            seeds.append(gs + base)
            c = (V.min(axis=0) + V.max(axis=0)) / 2 if len(V) else np.zeros(3)
            centres.append(c)
            radii.append(float(np.max(np.linalg.norm(V - c, axis=1))) + CLEAR_TOL_M if len(V) else 0.0)
        self.hv_first = first
        self.hv_count = np.asarray(count, dtype=np.int64)
        self.hv_local = np.vstack([V for V, _ in sets]) if sum(count) else np.zeros((0, 3))
        self.hv_surf = np.asarray(surf, dtype=np.int64)
        self.hv_adj_first = np.concatenate(adj_first)
        self.hv_adj = np.concatenate(adj) if adj else np.zeros(0, np.int64)
        self.hv_seed = np.vstack(seeds) if seeds else np.zeros((0, 6), np.int64)
        self.vs_c = np.vstack(centres) if centres else np.zeros((0, 3))
        self.vs_r = np.asarray(radii, float)
        self.pc_first = np.zeros(len(sets), np.int64)
        self.pc_count = np.zeros(len(sets), np.int64)
        for v, (f, n) in pieces_of.items():
            self.pc_first[v], self.pc_count[v] = f, n
        self.Lh = Lh

    def _motion_bounds(self, centers: NDArray, radii: NDArray, joints: NDArray) -> NDArray:
        """L (S, nq): how far any point of sphere s (``centers`` (S, 3) in the frame of joint
        ``joints[s]``, ``radii`` (S,)) moves per unit of joint j, in any configuration.

        A revolute joint moves a point at its distance from the joint's *axis line*; a prismatic
        joint at unit speed. Along the chain from joint j to the sphere, the next joint's origin sits
        at a fixed offset ``t`` in j's frame (plus the travel of a prismatic joint), so the point's
        distance from j's axis is at most ``|u_j x t| + travel + D``, with D the bound on its distance
        from that next origin (``|t'| + travel' + ...`` down to the sphere's centre and radius).
        The distance from the axis, not from the joint's origin: for a wrist link whose next joint
        sits on the previous axis (UR5, Panda) this is several times tighter, and every sphere
        inflation, pair bound and table penalty along an edge shrinks with it.
        """
        m = self.model
        S = len(radii)
        L = np.zeros((S, m.nq))
        t = self.M[:, :3, 3]
        travel = np.zeros(len(self.parents))
        for j in range(1, len(self.parents)):
            if self.kinds[j] == "P":  # limits are finite (Robot clamps unbounded ones)
                i = self.idx_q[j]
                travel[j] = max(abs(float(self.robot.lower[i])), abs(float(self.robot.upper[i])))
        for jj in np.unique(joints):  # spheres of one joint share its chain
            rows = np.flatnonzero(joints == jj)
            ch = self.chain[jj]
            c, r = centers[rows], radii[rows]
            D = np.linalg.norm(c, axis=1) + r  # from the origin of the next joint's (moved) frame
            for a in range(len(ch) - 1, -1, -1):
                j = ch[a]
                if a == len(ch) - 1:
                    own = np.linalg.norm(np.cross(self.axes[j], c), axis=1) + r
                    L[rows, self.idx_q[j]] = 1.0 if self.kinds[j] == "P" else own
                    continue
                nxt = ch[a + 1]
                if self.kinds[j] == "P":
                    L[rows, self.idx_q[j]] = 1.0
                else:
                    off = float(np.linalg.norm(np.cross(self.axes[j], t[nxt]))) + travel[nxt]
                    L[rows, self.idx_q[j]] = off + D
                D = float(np.linalg.norm(t[nxt])) + travel[nxt] + D  # now from joint j's origin
        return L

    def _build_hulls(self) -> None:
        """A geometry model like the collision model (same objects, same pair order) with every mesh
        replaced by its convex hull: a cheap lower bound on each pair's distance.
        """
        hm = pin.GeometryModel()
        self._pieces: list[list] = []
        for g in self.cmodel.geometryObjects:
            key = self._geom_key(g)
            hkey = None if key is None else ("hull", *key)
            if hkey is not None and hkey in _SPHERE_CACHE:
                hull, pieces = _SPHERE_CACHE[hkey]
            else:
                hull = convex_hull(g.geometry)
                pieces = convex_pieces(g.geometry, hull=hull)
                if hkey is not None:
                    _SPHERE_CACHE[hkey] = (hull, pieces)
            self._pieces.append(pieces)
            hm.addGeometryObject(pin.GeometryObject(g.name, g.parentJoint, g.parentFrame, g.placement, hull))
        for cp in self.cmodel.collisionPairs:
            hm.addCollisionPair(pin.CollisionPair(cp.first, cp.second))
        self.hmodel, self.hdata = hm, hm.createData()
        disable_cached_gjk_guess(self.hdata)
        convex = [
            g.geometry is h.geometry or not hasattr(g.geometry, "buildConvexHull")
            for g, h in zip(self.cmodel.geometryObjects, hm.geometryObjects, strict=True)
        ]
        # pairs whose hull distance is their exact distance (both shapes primitives or unhullable)
        self._hull_exact = [convex[cp.first] and convex[cp.second] for cp in self.cmodel.collisionPairs]
        # pieces of the geometry with the larger hull go against the other's hull first
        self._piece_order: dict[int, tuple[int, int]] = {}
        for k, cp in enumerate(self.cmodel.collisionPairs):
            a, b = cp.first, cp.second
            ra, rb = (_radius(hm.geometryObjects[i].geometry) if self._pieces[i] else -1.0 for i in (a, b))
            if max(ra, rb) >= 0:
                self._piece_order[k] = (a, b) if ra >= rb else (b, a)

    def _place(self, q: NDArray) -> None:
        """Geometry placements of both models (meshes and hulls) at ``q``."""
        pin.updateGeometryPlacements(self.model, self.data, self.cmodel, self.gdata, q)
        pin.updateGeometryPlacements(self.model, self.data, self.hmodel, self.hdata)

    def _distance_lb(self, k: int) -> float:
        """A lower bound on pair ``k``'s distance at the placed state (see :meth:`_place`).

        The hulls' distance when they are apart; else the meshes' distance (<= 0: in contact, or
        unknown for a pair whose hulls are exact).
        """
        self.stats.hull_pairs += 1
        d = float(pin.computeDistance(self.hmodel, self.hdata, k).min_distance) - _GJK_TOL
        if d > 0.0:
            return d
        if self._hull_exact[k]:
            return 0.0
        if k in self._piece_order:
            lb = self._pieces_lb(*self._piece_order[k])
            if lb > 0.0:
                return lb
        self.stats.exact_pairs += 1
        return float(pin.computeDistance(self.cmodel, self.gdata, k).min_distance) - _GJK_TOL

    def _pieces_lb(self, a: int, b: int) -> float:
        """Smallest distance of ``a``'s pieces to ``b`` (its hull, then its pieces where a piece
        touches that hull) at the placed state; 0 when some pieces touch.
        """
        tf = [coal.Transform3s(self.gdata.oMg[i].rotation, self.gdata.oMg[i].translation) for i in (a, b)]
        hull_b, pieces_b = self.hmodel.geometryObjects[b].geometry, self._pieces[b]
        req = coal.DistanceRequest()
        lb = np.inf
        for x in self._pieces[a]:
            self.stats.hull_pairs += 1
            d = coal.distance(x, tf[0], hull_b, tf[1], req, coal.DistanceResult()) - _GJK_TOL
            if d <= 0.0:
                if not pieces_b:
                    return 0.0
                self.stats.hull_pairs += len(pieces_b)
                d = (
                    min(coal.distance(x, tf[0], y, tf[1], req, coal.DistanceResult()) for y in pieces_b)
                    - _GJK_TOL
                )
                if d <= 0.0:
                    return 0.0
            lb = min(lb, d)
        return float(lb)

    def _distance_tables(self, objs) -> list:
        """Exact-distance tables of the self pairs whose relative pose depends on at most two joints.

        Such pairs (e.g. a wrist link and the hand) are often closer than the spheres' slack, so
        the spheres never clear them; a table over those joints (coal distances on a grid) gives a
        lower bound anywhere: ``d(grid point) - sum_j w_j |q_j - g_j|``, ``w`` the grid point's slope
        bounds (:meth:`_table_slopes`) within half a step, the pair's ``Wp`` beyond.
        """
        out = []
        m = self.model
        q0 = np.clip(np.zeros(m.nq), self.robot.lower, self.robot.upper)
        self._tables = []
        # pairs moved by one joint: the spheres over that joint's range tell which need a table
        weak = np.zeros(self.n_pairs, bool)
        one = [k for k in range(self.n_pairs) if np.count_nonzero(self.Wp[k] > 0) == 1]
        for j in sorted({int(np.flatnonzero(self.Wp[k] > 0)[0]) for k in one}):
            Qg = np.repeat(q0[None], 64, axis=0)
            Qg[:, j] = np.linspace(self.robot.lower[j], self.robot.upper[j], 64)
            mg = self._pair_margins(Qg, need=0.05).min(axis=0)
            sel = np.zeros(self.n_pairs, bool)
            sel[[k for k in one if self.Wp[k, j] > 0]] = True
            weak |= sel & (mg < 0.05)
        # 2-D tables only for the pairs whose tables are kept for the process (the robot's own and
        # its tool's geometries, its fixed base links, and them against fixed primitives: a cell's
        # table): the verdict and the table are made once per process
        two = [
            k
            for k in range(self.n_pairs)
            if self.tables_2d and np.count_nonzero(self.Wp[k] > 0) == 2 and self._cached_table(k)
        ]
        pending = [k for k in two if ("weak", *self._table_key(k)) not in self._tcache(k)]
        for jj in sorted({tuple(np.flatnonzero(self.Wp[k] > 0).tolist()) for k in pending}):
            g = np.meshgrid(
                *[np.linspace(self.robot.lower[j], self.robot.upper[j], 16) for j in jj], indexing="ij"
            )
            Qg = np.repeat(q0[None], g[0].size, axis=0)
            for j, gj in zip(jj, g, strict=True):
                Qg[:, j] = gj.ravel()
            # a 2-D table where the spheres are weak over most of the two joints' grid (pairs that
            # are always close): one near only where the arm folds onto itself is left to the
            # exact path, which meets it on few edges
            share = np.mean(self._pair_margins(Qg, need=0.05) < 0.02, axis=0)
            for k in pending:
                if tuple(np.flatnonzero(self.Wp[k] > 0).tolist()) == jj:
                    self._tcache(k)[("weak", *self._table_key(k))] = bool(share[k] >= _TABLE_WEAK_SHARE)
        for k in two:
            weak[k] = self._tcache(k).get(("weak", *self._table_key(k)), False)
        for k, (a, b) in enumerate(self.pairs):
            world = objs[a].parentJoint == 0 or objs[b].parentJoint == 0
            js = np.flatnonzero(self.Wp[k] > 0)
            # other world pairs (a mesh obstacle: its key would be its name): only those moved by
            # one joint (a 1-D table is cheap to make per world)
            cached = self._cached_table(k)
            if not 1 <= len(js) <= (2 if cached else 1) or not weak[k]:
                continue
            key = ("table", *self._table_key(k)) if not world or cached else None
            if key is not None and key in self._tcache(k):
                lo, h, tab, slope = self._tcache(k)[key]
            elif len(js) == 1:
                lo, h, tab, slope = self._build_table(k, js, q0, _TABLE_STEP)
            else:
                parts = self._table_parts(k, js) if key is not None else None
                name = table_store.table_name(parts) if parts is not None else None
                got = table_store.load_table(name, 2) if name is not None else None
                if got is not None:
                    lo, h, tab, slope = got
                else:
                    step = _TABLE_STEP_2D
                    lo, h, tab, slope = self._build_table(k, js, q0, step)
                    while _refine_table(tab, slope, h) and (
                        np.prod(2 * np.array(tab.shape) - 1) <= _TABLE_MOST_POINTS
                    ):
                        # the cells' slack eats the distance: half the step
                        step /= 2
                        lo, h, tab, slope = self._build_table(k, js, q0, step, coarse=tab)
                    if name is not None:
                        table_store.store_table(name, lo, h, tab, slope)
            if key is not None:
                self._tcache(k)[key] = (lo, h, tab, slope)
            out.append((k, js, lo, h, tab, slope))
        self._q0 = q0
        return out

    def _table_parts(self, k: int, js: NDArray) -> list[bytes] | None:
        """Everything pair ``k``'s 2-D table over joints ``js`` depends on, as bytes (its name on
        disk, with the code's: :mod:`pickplace.planning.table_store`): the grid's joints, limits and
        first step, the kinematic chain, coal's and Pinocchio's versions (they compute the
        distances), and both geometries' shapes (a mesh's vertices and
        triangles, not its file name) and placements; None for a shape whose triangles cannot be
        read (its table is then not kept on disk).
        """
        parts = [
            np.asarray(js, np.int64).tobytes(),
            np.float64(_TABLE_STEP_2D).tobytes(),
            np.float64(_TABLE_MOST_POINTS).tobytes(),
            np.float64(_TABLE_REFINE_SHARE).tobytes(),
            np.asarray(self.robot.lower, float)[js].tobytes(),
            np.asarray(self.robot.upper, float)[js].tobytes(),
            np.asarray(self.parents, np.int64).tobytes(),
            np.asarray(self.M, float).tobytes(),
            np.asarray(self.axes, float).tobytes(),
            "/".join(self.kinds).encode(),
            f"coal {coal.__version__} pinocchio {pin.__version__}".encode(),  # (the distances' code)
        ]
        for i in self.pairs[k]:
            g = self.cmodel.geometryObjects[i]
            key = self._shape_key(g)
            mesh = key[0] == "mesh"
            try:
                parts.append(_triangles(g.geometry).tobytes() if mesh else repr(key).encode())
            except (AttributeError, TypeError):  # a shape with no triangles to read: not kept on disk
                return None
            parts.append(np.asarray(g.placement.homogeneous, float).tobytes())
            parts.append(int(g.parentJoint).to_bytes(8, "little"))
        return parts

    def _tcache(self, k: int) -> _BoundedCache:
        """Where pair ``k``'s table is kept: with the shapes (the robot's own pairs), or among the
        few last worlds' (a pair with an obstacle: a sweep over many worlds must not pile them up).
        """
        ga, gb = (self.cmodel.geometryObjects[i] for i in self.pairs[k])
        return _SPHERE_CACHE if self._lasting(ga) and self._lasting(gb) else _WORLD_TABLES

    def _cached_table(self, k: int) -> bool:
        """Whether pair ``k``'s table is kept for the process: both geometries the robot's (or its
        tool's), or one of them and a fixed primitive (its key holds its exact parameters).
        """
        ga, gb = (self.cmodel.geometryObjects[i] for i in self.pairs[k])
        if self._lasting(ga) and self._lasting(gb):
            return True
        prim = coal.Box | coal.Cylinder | coal.Sphere | coal.Capsule
        return any(
            g.parentJoint == 0 and isinstance(g.geometry, prim) and self._lasting(o)
            for g, o in ((ga, gb), (gb, ga))
        )

    def _table_key(self, k: int) -> tuple:
        """What pair ``k``'s distance table depends on: the robot, both shapes and placements."""
        ga, gb = (self.cmodel.geometryObjects[i] for i in self.pairs[k])
        return (
            str(self.robot.source.urdf),
            tuple(self.robot.joint_names),
            self._shape_key(ga),
            self._shape_key(gb),
            tuple(np.flatnonzero(self.Wp[k] > 0).tolist()),
            ga.placement.homogeneous.round(12).tobytes(),
            gb.placement.homogeneous.round(12).tobytes(),
        )

    def _build_table(
        self, k: int, js: NDArray, q0: NDArray, step: float, coarse: NDArray | None = None
    ) -> tuple:
        """Pair ``k``'s distance table over joints ``js`` (grid step at most ``step``): the grid's
        start ``lo`` and steps ``h``, the lower bounds at the grid points (-1: in contact) and
        their slope bounds (see :meth:`_table_slopes`). ``coarse``: a table of this pair at twice
        the step, whose points are every other point of this one (not computed again).
        """
        lo = self.robot.lower[js]
        hi = self.robot.upper[js]
        if coarse is not None:
            n = 2 * np.array(coarse.shape) - 1
        else:
            n = np.maximum(2, np.ceil((hi - lo) / step).astype(int) + 1)
            if np.prod(n) > _TABLE_MOST_POINTS:  # wide limits (+-2 pi): coarser, not slower to build
                n = np.maximum(2, (n * (_TABLE_MOST_POINTS / np.prod(n)) ** (1 / len(n))).astype(int))
        h = (hi - lo) / (n - 1)
        axes = [lo[i] + h[i] * np.arange(n[i]) for i in range(len(js))]
        grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, len(js))
        tab = np.full(tuple(n), np.nan)
        if coarse is not None:
            tab[tuple(slice(None, None, 2) for _ in js)] = coarse
        tab = tab.ravel()
        q = q0.copy()
        for i in np.flatnonzero(np.isnan(tab)):
            q[js] = grid[i]
            self._place(q)
            tab[i] = self._distance_lb(k)
        tab = np.where(tab > 0, tab, -1.0)  # contact: no bound
        slope = self._table_slopes(k, js, q0, grid, tab, h).reshape(tuple(n) + (len(js),))
        return lo, h, tab.reshape(tuple(n)), slope

    def _table_slopes(
        self, k: int, js: NDArray, q0: NDArray, grid: NDArray, tab: NDArray, h: NDArray
    ) -> NDArray:
        """Per grid point (N, len(js)), how fast pair ``k``'s distance can fall per unit of each
        table joint within half a grid step of the point: tighter than the pair's ``Wp``.

        Split both geometries into the parts their covering spheres hold. A pair of parts ``(a, b)``
        is at least ``delta_ab`` (the spheres' gap) apart and moves apart at most ``W_ab`` (the two
        spheres' motion bounds); within half a step ``h / 2`` of the grid point, parts with
        ``delta_ab - W_ab . h / 2 >= d`` (``d`` the pair's distance there) cannot come closer than
        ``d``, so only the others' ``W_ab`` bound the fall of the distance: the largest of those,
        joint by joint. For a link next to a joint, the near parts are the ones close to the axis.
        """
        objs = list(self.cmodel.geometryObjects)
        a, b = self.pairs[k]
        Wfull = self.Wp[k, js]
        sides = []
        for gi, mask in zip((a, b), self._rel_masks.get(k, (None, None)), strict=True):
            g = objs[gi]
            if g.parentJoint == 0:  # static: its own cover, placed in the world
                c, rad = self._static_cover(g)
                sides.append((None, c, rad, np.zeros((len(rad), len(js)))))
            else:
                rows = self.g_spheres[gi]
                Lr = self.L[rows]
                if mask is not None:
                    Lr = Lr * mask
                sides.append((rows, None, self.s_radius[rows], Lr[:, js]))
        W = sides[0][3][:, None, :] + sides[1][3][None, :, :]  # (na, nb, d)
        pen = W @ (h / 2)  # (na, nb)
        rsum = sides[0][2][:, None] + sides[1][2][None, :]
        out = np.tile(Wfull, (len(grid), 1))
        for c0 in range(0, len(grid), 512):
            Q = np.repeat(q0[None], min(512, len(grid) - c0), axis=0)
            Q[:, js] = grid[c0 : c0 + len(Q)]
            C = self.sphere_centers(Q) if any(sd[0] is not None for sd in sides) else None
            ca, cb = (
                C[:, sd[0]] if sd[0] is not None else np.broadcast_to(sd[1], (len(Q), *sd[1].shape))
                for sd in sides
            )
            gap = np.linalg.norm(ca[:, :, None, :] - cb[:, None, :, :], axis=-1) - rsum  # (n, na, nb)
            d = tab[c0 : c0 + len(Q)]
            active = gap - pen[None] < d[:, None, None]
            Wa = np.where(active[..., None], W[None], 0.0).max(axis=(1, 2))  # (n, d)
            ok = d > 0
            out[c0 : c0 + len(Q)][ok] = np.minimum(Wa[ok], Wfull)
        return out

    def _static_cover(self, g) -> tuple[NDArray, NDArray]:
        """World sphere cover (centres (n, 3), radii (n,)) of a fixed geometry."""
        key = (self._geom_key(g), self.spheres_per_geometry)
        if key[0] is not None and key in _SPHERE_CACHE:
            c, rad = _SPHERE_CACHE[key]
        else:
            c, rad = cover_spheres(g.geometry, _sphere_count(g.geometry, self.spheres_per_geometry))
            if key[0] is not None:
                _SPHERE_CACHE[key] = (c, rad)
        P = g.placement.homogeneous
        return c @ P[:3, :3].T + P[:3, 3], rad

    def _lasting(self, g) -> bool:
        """Robot link geometries and the workcell's tool geometries (``tool_<i>``) stay for good."""
        return g.name in self.robot._robot_geom_names or g.name.startswith("tool_")

    def _shape_key(self, g) -> tuple:
        geo = g.geometry
        if isinstance(geo, coal.Box):
            return ("box", *np.round(geo.halfSide, 12).tolist())
        if isinstance(geo, coal.Cylinder):
            return ("cyl", round(geo.radius, 12), round(geo.halfLength, 12))
        if isinstance(geo, coal.Sphere):
            return ("sph", round(geo.radius, 12))
        if isinstance(geo, coal.Capsule):
            return ("cap", round(geo.radius, 12), round(geo.halfLength, 12))
        return (
            "mesh",
            str(self.robot.source.urdf),
            g.name,
            int(getattr(geo, "num_vertices", 0)),
            int(getattr(geo, "num_tris", 0)),
        )

    def _model_version(self):
        # Robot.rebuild_collision_pairs makes a new GeometryData on every change of the world
        return self.robot.geom_data

    def _ensure_current(self) -> None:
        if self.robot.geom_data is not self._version or self.robot.collision_model is not self.cmodel:
            self.refresh()

    def prepare(self) -> None:
        """Bring the checker up to the robot's current world and load the compiled kernels.

        The first call of each compiled entry point in a process loads its machine code from numba's
        on-disk cache (~0.3 s, most of it numba's own start; on a machine without the cache, the
        compilation). A planner calls this before its clock starts, so that the load is paid once,
        up front, and not inside the first plan's time limit; later calls only check the world.
        """
        self._ensure_current()
        global _kernels_loaded
        if self.use_spheres and not _kernels_loaded:
            q = np.zeros(self.robot.nq)  # any state: the calls only bring the code in
            edge_search(q, q + 1e-3, 0.01, _COARSE_M, self._doubt, _MOST_DOUBTS, *self._kpack)
            state_search(q, *self._rows_out, *self._kpack)
            kernel_margins(q[None], np.zeros(self.n_pairs), *self._kpack)
            _kernels_loaded = True

    def _geom_key(self, g) -> tuple | None:
        geo = g.geometry
        if isinstance(geo, coal.Box | coal.Cylinder | coal.Sphere | coal.Capsule):
            return None  # cheap to recompute, and parameters may differ under the same name
        return (str(self.robot.source.urdf), g.name, int(geo.num_vertices), int(geo.num_tris))

    @staticmethod
    def _static_shape(g) -> tuple[str, NDArray, NDArray]:
        T = g.placement.homogeneous
        T_inv = np.linalg.inv(T)
        geo = g.geometry
        if isinstance(geo, coal.Box):
            return "box", T_inv, np.asarray(geo.halfSide, float)
        if isinstance(geo, coal.Cylinder):
            return "cyl", T_inv, np.array([geo.radius, geo.halfLength, 0.0])
        if isinstance(geo, coal.Sphere):
            return "sph", T_inv, np.array([geo.radius, 0.0, 0.0])
        geo.computeLocalAABB()
        bb = geo.aabb_local
        lo, hi = np.asarray(bb.min_, float), np.asarray(bb.max_, float)
        Tc = T @ np.block([[np.eye(3), ((lo + hi) / 2)[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]])
        return "box", np.linalg.inv(Tc), (hi - lo) / 2 + 1e-9

    # ------------------------------------------------------------------ kinematics
    def joint_frames(self, Q: NDArray) -> tuple[NDArray, NDArray]:
        """Rotations (N, nj, 3, 3) and origins (N, nj, 3) of every joint frame for states Q (N, nq)."""
        N = Q.shape[0]
        nj = len(self.parents)
        R = np.empty((N, nj, 3, 3))
        p = np.empty((N, nj, 3))
        R[:, 0] = np.eye(3)
        p[:, 0] = 0.0
        cos, sin = np.cos(Q).T[:, :, None], np.sin(Q).T[:, :, None]  # (nq, N, 1)
        for j in range(1, nj):
            pa = self.parents[j]
            Mj = self.M[j]
            Rp = R[:, pa] @ Mj[:3, :3]
            pp = p[:, pa] + R[:, pa] @ Mj[:3, 3]
            q = Q[:, self.idx_q[j]]
            ax = self.axes[j]
            if self.kinds[j] == "R":
                c, s = cos[self.idx_q[j]], sin[self.idx_q[j]]
                a_i = self._aligned[j]
                if a_i >= 0:  # rotation about a frame axis: mix two columns
                    u, v = (a_i + 1) % 3, (a_i + 2) % 3
                    Rj = R[:, j]
                    Rj[:, :, a_i] = Rp[:, :, a_i]
                    Rj[:, :, u] = c * Rp[:, :, u] + s * Rp[:, :, v]
                    Rj[:, :, v] = c * Rp[:, :, v] - s * Rp[:, :, u]
                else:
                    K = np.array([[0, -ax[2], ax[1]], [ax[2], 0, -ax[0]], [-ax[1], ax[0], 0]])
                    Rq = np.eye(3)[None] + s[:, :, None] * K[None] + (1 - c)[:, :, None] * (K @ K)[None]
                    R[:, j] = Rp @ Rq
                p[:, j] = pp
            else:
                R[:, j] = Rp
                p[:, j] = pp + (Rp @ ax) * q[:, None]
        return R, p

    def sphere_centers(self, Q: NDArray) -> NDArray:
        """World centres (N, S, 3) of the moving spheres."""
        return self._centers(*self.joint_frames(Q))[:, : len(self.s_radius)]

    def _centers(self, R: NDArray, p: NDArray) -> NDArray:
        """World positions (N, S + G, 3) of the sphere centres, then of the geometries' centres."""
        out = np.empty((R.shape[0], len(self.s_radius) + len(self.gb_radius), 3))
        for j, rows, local in self._point_groups:
            out[:, rows] = np.swapaxes(R[:, j] @ local, 1, 2) + p[:, j, None]
        return out

    # ------------------------------------------------------------------ sphere pass
    def _pair_margins(
        self, Q: NDArray, inflate: NDArray | None = None, need: float | NDArray = 0.0
    ) -> NDArray:
        """Lower bounds (N, P) on each pair's distance from the spheres (``+inf`` = not tested).

        < 0: not proven free. Bounds from the geometries' bounding spheres are refined with their
        spheres where they are below ``need`` (m; one value, or one per pair): a bound above ``need``
        is not refined further (tables) as the caller needs no more.
        """
        if np.ndim(need) == 0:
            need = np.full(self.n_pairs, float(need))
        if inflate is None and getattr(self, "_kargs", None) is not None:
            return kernel_margins(np.ascontiguousarray(Q, dtype=float), np.asarray(need, float), *self._kpack)
        return self._pair_margins_np(Q, inflate, need)

    def _pair_margins_np(self, Q: NDArray, inflate: NDArray | None, need: NDArray) -> NDArray:
        """The numpy sphere pass (the reference of the compiled one; ``need`` (P,))."""
        N = Q.shape[0]
        out = np.full((N, self.n_pairs), np.inf)
        S = len(self.s_radius)
        if S == 0:
            return out
        R, p = self.joint_frames(Q)
        Call = self._centers(R, p)
        C = Call[:, :S]
        rad = self.s_radius if inflate is None else self.s_radius + inflate
        gr = (
            self.gb_radius
            if inflate is None
            else self.gb_radius + np.maximum.reduceat(inflate, self.g_starts)
        )
        Cg = Call[:, S:]  # (N, G, 3)
        G = len(gr)
        for kind, (Rt, t, par, sp, Rk, tk) in self._st.items():
            if len(sp) == 0:
                continue
            n_obs = len(par)
            # level 1: geometry bounding spheres against every shape of this kind
            xg = (Cg.reshape(-1, 3) @ Rt + t).reshape(N, G, n_obs, 3)
            m1 = self._shape_dist(kind, xg, par[None, None]) - gr[None, :, None]
            m1 = m1[:, sp[:, 1], sp[:, 2]]  # (N, pairs of this kind)
            out[:, sp[:, 0]] = m1
            near = np.flatnonzero(np.any(m1 < need[sp[:, 0]], axis=0))
            if len(near) == 0:
                continue
            # level 2: the spheres of the geometries that level 1 could not clear
            ids = [self.g_rows[g] for g in sp[near, 1]]
            lens = self.g_nspheres[sp[near, 1]]
            srows = np.concatenate(ids)
            orows = np.repeat(sp[near, 2], lens)
            x = _rotate(Rk[orows][None], C[:, srows]) + tk[orows][None]
            m2 = self._shape_dist(kind, x, par[orows][None]) - rad[srows][None]
            starts = _starts(lens)
            out[:, sp[near, 0]] = np.minimum.reduceat(m2, starts, axis=1)
        if len(self._self):
            sp = self._self
            d = np.sqrt(np.sum((Cg[:, sp[:, 1]] - Cg[:, sp[:, 2]]) ** 2, axis=2))
            m = d - gr[sp[:, 1]] - gr[sp[:, 2]]
            out[:, sp[:, 0]] = m
            near = np.flatnonzero(np.any(m < need[sp[:, 0]], axis=0))
            if len(near):
                ra = np.concatenate([self._self_rows[int(sp[j, 0])][0] for j in near])
                rb = np.concatenate([self._self_rows[int(sp[j, 0])][1] for j in near])
                starts = _starts(np.array([len(self._self_rows[int(sp[j, 0])][0]) for j in near]))
                diff = C[:, ra] - C[:, rb]
                dd = np.sqrt(np.einsum("nki,nki->nk", diff, diff)) - (rad[ra] + rad[rb])[None]
                out[:, sp[near, 0]] = np.minimum.reduceat(dd, starts, axis=1)
        for k, js, lo, h, tab, slope in self._tables:
            rows = np.flatnonzero(out[:, k] <= need[k])
            if len(rows) == 0:
                continue
            x = (Q[rows][:, js] - lo) / h
            i = np.clip(np.rint(x), 0, np.array(tab.shape) - 1).astype(np.int64)
            cells = tuple(i.T)
            vals = tab[cells]
            off = np.abs(Q[rows][:, js] - (lo + i * h))
            near = np.minimum(off, h / 2)
            lb = vals - np.sum(slope[cells] * near, axis=1) - (off - near) @ self.Wp[k, js]
            out[rows, k] = np.maximum(out[rows, k], lb)
        return out

    @staticmethod
    def _shape_dist(kind: str, x: NDArray, par: NDArray) -> NDArray:
        """Distance of points ``x`` (..., 3), in the shapes' frames, to solid shapes ``par``."""
        if kind == "box":
            e = np.maximum(np.abs(x) - par, 0.0)
            return np.sqrt(np.einsum("...i,...i->...", e, e))
        if kind == "cyl":
            rho = np.sqrt(x[..., 0] ** 2 + x[..., 1] ** 2)
            dr = np.maximum(rho - par[..., 0], 0.0)
            dz = np.maximum(np.abs(x[..., 2]) - par[..., 1], 0.0)
            return np.sqrt(dr * dr + dz * dz)
        return np.sqrt(np.einsum("...i,...i->...", x, x)) - par[..., 0]

    # ------------------------------------------------------------------ exact pass
    def _exact_state(self, q: NDArray, margins: NDArray | None) -> bool:
        """Exact check of the pairs the spheres did not clear; True = collision."""
        self.stats.states += 1
        if not self.use_spheres or margins is None:
            self.stats.exact_pairs += self.n_pairs
            return bool(pin.computeCollisions(self.model, self.data, self.cmodel, self.gdata, q, True))
        cand = np.flatnonzero(margins < 0.0)
        if len(self._always_exact):
            cand = np.union1d(cand, self._always_exact)
        if len(cand) == 0:
            return False
        cand = cand[np.argsort(margins[cand])]  # deepest overlap first
        pin.updateGeometryPlacements(self.model, self.data, self.cmodel, self.gdata, q)
        for k in cand:
            self.stats.exact_pairs += 1
            if pin.computeCollision(self.cmodel, self.gdata, int(k)):
                return True
        return False

    # ------------------------------------------------------------------ public API
    def in_collision(self, q: ArrayLike) -> bool:
        """True when any checked pair collides at ``q`` (same answer as ``Robot.in_collision``).

        The compiled pass first (spheres, tables, hull vertices: :func:`state_search`); the pairs it
        leaves, by their convex hulls' distance and, where the hulls touch, the exact check.
        """
        self._ensure_current()
        q = np.ascontiguousarray(q, dtype=float).reshape(-1)
        if not self.use_spheres or self._kargs is None:
            return self._exact_state(q, self._pair_margins(q[None])[0] if self.use_spheres else None)
        self.stats.states += 1
        if self._world_collides(q):
            return True
        sp_out, ss_out = self._rows_out
        hit, n_sp, n_ss = state_search(q, sp_out, ss_out, *self._kpack)
        if hit:
            self.stats.vertex_hits += 1
            return True
        if n_sp + n_ss == 0:
            return False
        cand = np.concatenate([self._kargs[15][sp_out[:n_sp]], self._kargs[18][ss_out[:n_ss]]])
        self._place(q)
        return self._pairs_collide(cand.tolist())

    def _pairs_collide(self, cand: list[int]) -> bool:
        """Whether one of the pairs ``cand`` collides at the placed state (:meth:`_place`): the convex
        hulls' distance (cheap) and, where they touch, the exact check.
        """
        for c in cand:
            self.stats.hull_pairs += 1
            if pin.computeDistance(self.hmodel, self.hdata, c).min_distance > _GJK_TOL:
                continue
            self.stats.exact_pairs += 1
            if pin.computeCollision(self.cmodel, self.gdata, c):
                return True
        return False

    def distance_lower_bounds(self, q: ArrayLike) -> NDArray[np.float64]:
        """Per checked pair (P,), the lower bound on its distance at ``q`` that edges are cleared
        with: the convex hulls' distance, or the meshes' where the hulls touch (<= 0: in contact).
        """
        self._ensure_current()
        self._place(np.asarray(q, float))
        return np.array([self._distance_lb(k) for k in range(self.n_pairs)])

    def in_collision_exact(self, q: NDArray) -> bool:
        """The exact check of one state (for a single state it beats the sphere pass): every checked
        pair, through a broad phase (``use_spheres=False``: the plain loop over all pairs).
        """
        if self.robot.geom_data is not self._version:
            self.refresh()
        self.stats.states += 1
        self.stats.exact_pairs += self.n_pairs
        if not self.use_spheres:
            return bool(pin.computeCollisions(self.model, self.data, self.cmodel, self.gdata, q, True))
        return bool(pin.computeCollisions(self.model, self.data, self._broadphase, q, True))

    def states_in_collision(
        self, Q: ArrayLike, stop_at_first: bool = False, order: NDArray | None = None
    ) -> NDArray[np.bool_]:
        """Collision flag (N,) per state of ``Q`` (N, nq); with ``stop_at_first`` the states after
        the first collision found (in ``order``) are left False.
        """
        self._ensure_current()
        Q = np.atleast_2d(np.asarray(Q, float))
        res = np.zeros(len(Q), bool)
        margins = self._pair_margins(Q) if self.use_spheres else None
        idx = np.arange(len(Q)) if order is None else order
        for i in idx:
            if margins is not None and not np.any(margins[i] < 0.0) and not len(self._always_exact):
                self.stats.states += 1
                continue
            if self._exact_state(Q[i], None if margins is None else margins[i]):
                res[i] = True
                if stop_at_first:
                    break
        return res

    def edge_free(
        self, q1: ArrayLike, q2: ArrayLike, resolution: float, coarse_inflation_m: float = _COARSE_M
    ) -> bool:
        """True when the straight joint-space edge ``q1 -> q2`` is collision-free.

        Adaptive and mostly continuous: the edge is cut into intervals; around each interval end a
        pair is cleared for half the interval when a lower bound on its distance (spheres, or the
        exact coal distance where the spheres are too coarse) exceeds the pair's motion bound over
        that half interval. Intervals not cleared are halved, down to ``resolution`` (rad, largest
        joint step), where the states are checked exactly. A collision found on the way ends the
        check early.
        """
        self._ensure_current()
        # (contiguous: the compiled search is specialised for it)
        q1, q2 = np.ascontiguousarray(q1, dtype=float), np.ascontiguousarray(q2, dtype=float)
        key = q1.tobytes() + q2.tobytes()
        hit = self._edge_cache.get(key)
        if hit is not None and hit[1] <= resolution:
            return hit[0]
        res = self._edge_free(q1, q2, resolution, coarse_inflation_m)
        if len(self._edge_cache) > 100_000:
            self._edge_cache.clear()
        self._edge_cache[key] = (res, resolution)
        return res

    def remember_edge(self, q1: NDArray, q2: NDArray, free: bool, resolution: float) -> None:
        """Record the outcome of an edge checked earlier by this same method in the current world
        (e.g. a stored roadmap edge).
        """
        self._ensure_current()
        key = np.asarray(q1, float).tobytes() + np.asarray(q2, float).tobytes()
        self._edge_cache[key] = (bool(free), float(resolution))

    def _edge_free(self, q1: NDArray, q2: NDArray, resolution: float, coarse_inflation_m: float) -> bool:
        self.stats.edges += 1
        if not self.use_spheres:
            if not len(q1) or not np.abs(q2 - q1).max():
                return not self.in_collision_exact(q1)
            Q = interpolate_edge(q1, q2, resolution)
            self.stats.edge_states += len(Q)
            return not self.states_in_collision(Q, True, bisection_order(len(Q))).any()
        if self._world_collides(q1):
            return False
        resolution, coarse_inflation_m = float(resolution), float(coarse_inflation_m)
        doubt = self._doubt
        if len(doubt) < _MOST_DOUBTS + 2:  # (the kernel writes up to max_doubt + 1 entries)
            doubt = self._doubt = np.empty(_MOST_DOUBTS + 2, np.int64)
        n_doubt, n_states, n_fine = edge_search(
            q1, q2, resolution, coarse_inflation_m, doubt, _MOST_DOUBTS, *self._kpack
        )
        if n_fine == 0:  # q1 == q2: a state
            return not self.in_collision_exact(q1)
        self.stats.covered += n_fine + 1
        self.stats.edge_states += n_states
        if n_doubt < 0:
            self.stats.vertex_hits += 1
            return False
        if n_doubt == 0:
            self.stats.sphere_edges += 1
            return True
        return self._doubts_free(q1, q2, n_fine, doubt, n_doubt, resolution, coarse_inflation_m)

    def _some_state_collides(self, Q: NDArray, M: NDArray, most: int) -> bool:
        """Whether one of the ``most`` states of ``Q`` (N, nq) with the deepest sphere overlaps
        (bounds ``M`` (N, P)) collides: per state its pairs in doubt, deepest first, the convex hulls'
        distance (cheap) and, where they touch, the exact check (counted in ``stats.states``).
        """
        for r in np.argsort(M.min(axis=1))[:most]:
            cand = np.flatnonzero(M[r] < 0.0)
            if len(cand) == 0:
                break  # sorted: the rest are clear too
            self.stats.states += 1
            self._place(Q[r])
            if self._pairs_collide(cand[np.argsort(M[r, cand])].tolist()):
                return True
        return False

    def _doubts_free(
        self,
        q1: NDArray,
        q2: NDArray,
        n_fine: int,
        doubt: NDArray,
        n_doubt: int,
        resolution: float,
        coarse_inflation_m: float,
    ) -> bool:
        """The exact check of the samples the compiled search left in doubt (``doubt[:n_doubt]``)."""
        dq = q2 - q1
        idx = np.sort(doubt[: min(n_doubt, _MOST_DOUBTS + 1)])
        tg = _unit_grid(n_fine)[idx]
        Q = q1 + tg[:, None] * dq
        M = kernel_margins(Q, np.zeros(self.n_pairs), *self._kpack)  # (D, P)
        self.stats.states += len(idx)
        if n_doubt > _MOST_DOUBTS:
            # many samples in doubt: often a blocked edge, whose deepest sphere overlaps are in the
            # collision. A few exact checks there end it early; else the distance-anchored search
            if self._some_state_collides(Q, M, _FIRST_EXACT):
                return False
            return self._edge_free_anchored(q1, q2, n_fine, resolution, coarse_inflation_m)
        psweep = self.Wp @ np.abs(dq)  # (P,) bound on each pair's distance change per unit of t
        cand = np.flatnonzero((M < 0.0).any(axis=0))
        placed = [-1]
        # pair by pair, deepest overlap first; along the edge, a lower bound d on the pair's distance
        # at t clears |t' - t| < d / psweep, so the samples within it need no query of their own
        for c in cand[np.argsort(M[:, cand].min(axis=0))].tolist():
            rows = np.flatnonzero(M[:, c] < 0.0).tolist()
            L = float(psweep[c])
            reach = -np.inf
            for r in rows:
                t = float(tg[r])
                if t < reach:
                    continue
                if placed[0] != r:
                    self._place(Q[r])
                    placed[0] = r
                d = self._distance_lb(c)  # hulls, then pieces, then meshes
                if d <= 1e-9:
                    self.stats.exact_pairs += 1
                    if pin.computeCollision(self.cmodel, self.gdata, c):
                        return False
                    continue
                reach = t + d / L if L > 0 else np.inf
        return True

    def _edge_free_anchored(
        self, q1: NDArray, q2: NDArray, n_fine: int, resolution: float, coarse_inflation_m: float
    ) -> bool:
        """The edge search with the pairs' distance bounds (hulls, pieces, meshes) at every level.

        For edges the spheres leave many samples in doubt (long edges near obstacles, pairs closer than
        the spheres' slack): there one distance at an interval end clears the whole interval for that
        pair, where the spheres need every sample. Same answer as the compiled search.
        """
        dq = q2 - q1
        adq = np.abs(dq)
        psweep = self.Wp @ adq  # (P,) bound on each pair's distance change along the edge
        psweep_l = psweep.tolist()
        n = min(max(1, math.ceil(max(psweep_l, default=0.0) / (2 * coarse_inflation_m))), n_fine)
        # the finest samples are exactly check_path's (interpolate_edge); coarser levels use every
        # width-th of them, width a power of two
        total = n_fine
        tgrid = _unit_grid(n_fine)
        width = 1 << max(0, int(np.ceil(np.log2(n_fine / n))))
        ka = np.arange(0, n_fine, width, dtype=np.int64)
        kb = np.minimum(ka + width, n_fine)
        marg: dict[int, NDArray] = {}  # point -> sphere lower bounds (P,)
        anchors: dict[int, list[tuple[float, float]]] = {}  # pair -> [(t, exact distance)]
        coll: dict[int, bool] = {}
        placed = [None]

        def place(k: int) -> None:
            if placed[0] != k:
                self._place(q1 + tgrid[k] * dq)
                placed[0] = k

        while True:
            final = width == 1
            infl = np.zeros(self.n_pairs) if final else psweep * (width / total) / 2
            infl_l = infl.tolist()
            pts = np.array(sorted(set(ka.tolist()) | set(kb.tolist())), dtype=np.int64)
            new = [int(k) for k in pts if int(k) not in marg]
            if new:
                Qn = q1 + tgrid[np.asarray(new)][:, None] * dq
                mn = self._pair_margins(Qn, None, need=infl)
                placed[0] = None  # table cells may have moved the geometry placements
                for i, k in enumerate(new):
                    marg[k] = mn[i]
                self.stats.edge_states += len(new)
            ok_pt = {}
            for i in _bisection_cached(len(pts)):
                k = int(pts[i])
                m = marg[k]
                cand = np.flatnonzero(m <= infl) if not final else np.flatnonzero(m < 0.0)
                good = True
                if final:
                    if k not in coll:
                        if len(cand):
                            place(k)
                            hit = False
                            for c in cand[np.argsort(m[cand])]:
                                self.stats.exact_pairs += 1
                                if pin.computeCollision(self.cmodel, self.gdata, int(c)):
                                    hit = True
                                    break
                            coll[k] = hit
                        else:
                            coll[k] = False
                        self.stats.states += 1
                    if coll[k]:
                        return False
                    ok_pt[k] = True
                    continue
                tk = float(tgrid[k])
                for c in cand[np.argsort(m[cand])].tolist():
                    # Lipschitz bound from exact distances already known on this edge: the pair is
                    # cleared when any anchor's bound exceeds the inflation (the same test as the
                    # max over the anchors, stopped at the first anchor that suffices)
                    L, thr = psweep_l[c], infl_l[c]
                    if any(da - L * abs(tk - ta) > thr for ta, da in anchors.get(c, ())):
                        continue
                    place(k)
                    d = self._distance_lb(c)
                    if d <= 1e-9:
                        self.stats.exact_pairs += 1
                        if pin.computeCollision(self.cmodel, self.gdata, c):
                            return False
                    anchors.setdefault(c, []).append((tk, d))
                    if d <= infl[c]:
                        good = False
                        break
                ok_pt[k] = good
            if final:
                return True
            bad_iv = np.array([not (ok_pt[int(a)] and ok_pt[int(b)]) for a, b in zip(ka, kb, strict=True)])
            if not bad_iv.any():
                return True
            ka, kb = ka[bad_iv], kb[bad_iv]
            half = width // 2
            mid = np.minimum(ka + half, kb)
            ka, kb = np.concatenate([ka, mid]), np.concatenate([mid, kb])
            keep = kb > ka
            ka, kb = ka[keep], kb[keep]
            width = half

    def _world_collides(self, q: NDArray) -> bool:
        """Whether the fixed-vs-fixed pairs collide (then every state does): checked once per world."""
        if self._static_hit is None:
            self._static_hit = bool(len(self._always_exact)) and self._exact_pairs_collide(
                q, self._always_exact
            )
        return self._static_hit

    def _exact_pairs_collide(self, q: NDArray, pairs: NDArray) -> bool:
        pin.updateGeometryPlacements(self.model, self.data, self.cmodel, self.gdata, q)
        return any(pin.computeCollision(self.cmodel, self.gdata, int(c)) for c in pairs)

    def path_free(self, waypoints: ArrayLike, resolution: float) -> tuple[bool, int]:
        """Check every segment of a path; ``(ok, index of the first bad segment or -1)``."""
        W = np.atleast_2d(np.asarray(waypoints, float))
        if len(W) == 1:
            return (not self.in_collision(W[0])), (-1 if not self.in_collision(W[0]) else 0)
        for i in range(len(W) - 1):
            if not self.edge_free(W[i], W[i + 1], resolution):
                return False, i
        return True, -1
