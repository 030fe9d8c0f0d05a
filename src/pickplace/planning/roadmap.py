"""PRM roadmaps: built once per workcell, stored in our own file, re-queried by graph search.

OMPL 2.0.1's Python cannot rebuild a PRM from stored PlannerData, so the graph is ours: milestones
(collision-free configurations) and edges between near milestones, each edge with a validity flag
(1 checked free, 0 checked blocked, -1 uncertain: not checked yet, or checked against another
obstacle set). Edges are validated with the same collision checker and edge resolution as the
planners. A query connects start and goal to their nearest milestones, runs A* over the graph,
re-checks the uncertain edges on the path found (re-searching when one fails), shortcuts the path and
re-validates it densely.

File format (``.npz``, written atomically): ``vertices`` (V, nq) float64, ``edges`` (E, 2) int32,
``edge_valid`` (E,) int8, ``vertex_valid`` (V,) int8 and ``header`` (a JSON string: format version,
joint names, workcell name, ``workcell_hash``, ``robot_hash``, build settings and timings).
"""

from __future__ import annotations

import heapq
import io as _io
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial import cKDTree

from pickplace.errors import InputError
from pickplace.io import atomic_write_bytes, provenance
from pickplace.planning.collision import CollisionChecker
from pickplace.planning.planners import FINAL_STEP_RAD, PlanResult
from pickplace.planning.postprocess import path_length, shortcut_path

if TYPE_CHECKING:
    from pickplace.workcell import Workcell

__all__ = ["RoadmapOptions", "Roadmap", "build_roadmap"]

_FORMAT = "pickplace-roadmap-1"


@dataclass(frozen=True)
class RoadmapOptions:
    """Roadmap build and query settings.

    k_neighbors : edges tried from each milestone to its nearest milestones.
    resolution_rad : edge-check resolution (largest joint step), as for the planners.
    lazy : store edges unchecked (-1) at build time and check them on first use.
    connect_k : milestones tried when connecting a query's start or goal.
    seed : numpy seed of the milestone sampler.
    try_direct : try the straight start-goal edge before the graph search.
    shortcut : shortcut the graph path (costs edge checks of long edges).
    """

    k_neighbors: int = 10
    resolution_rad: float = FINAL_STEP_RAD
    lazy: bool = False
    connect_k: int = 8
    seed: int = 0
    final_step_rad: float = FINAL_STEP_RAD
    shortcut_iters: int = 30
    try_direct: bool = True
    shortcut: bool = True


@dataclass
class Roadmap:
    """A stored PRM graph (vertices (V, nq) rad, edges (E, 2), validity flags, header)."""

    vertices: NDArray[np.float64]
    edges: NDArray[np.int32]
    edge_valid: NDArray[np.int8]
    vertex_valid: NDArray[np.int8]
    header: dict
    workcell: object = field(default=None, repr=False)
    checker: CollisionChecker | None = field(default=None, repr=False)
    options: RoadmapOptions = field(default_factory=RoadmapOptions)

    # ------------------------------------------------------------------ file I/O
    def save(self, path: str | Path) -> Path:
        """Write the roadmap atomically (``.npz``)."""
        buf = _io.BytesIO()
        np.savez_compressed(
            buf,
            vertices=self.vertices,
            edges=self.edges.astype(np.int32),
            edge_valid=self.edge_valid.astype(np.int8),
            vertex_valid=self.vertex_valid.astype(np.int8),
            header=np.array(json.dumps(self.header)),
        )
        return atomic_write_bytes(path, buf.getvalue())

    @classmethod
    def load(cls, path: str | Path, workcell: Workcell, options: RoadmapOptions | None = None) -> Roadmap:
        """Load a roadmap for ``workcell``.

        Raises
        ------
        InputError
            When the file is not a roadmap, or was built for another robot (robot hash, joints).
            A roadmap of the same robot in a changed world (workcell hash differs) is loaded with
            every vertex and edge marked uncertain, re-checked on use.
        """
        path = Path(path)
        if not path.is_file():
            raise InputError(f"{path}: roadmap file not found")
        try:
            with np.load(path, allow_pickle=False) as z:
                header = json.loads(str(z["header"]))
                V, E = z["vertices"].astype(float), z["edges"].astype(np.int32)
                ev, vv = z["edge_valid"].astype(np.int8), z["vertex_valid"].astype(np.int8)
        except Exception as e:  # truncated, bit-flipped, not an npz: zipfile, zlib, numpy, json errors
            raise InputError(
                f"{path}: not a readable pickplace roadmap ({type(e).__name__}); rebuild it with "
                f"'pickplace roadmap build'"
            ) from None
        if header.get("format") != _FORMAT:
            raise InputError(f"{path}: not a pickplace roadmap (format {header.get('format')!r})")
        robot = workcell.robot
        if (
            header.get("robot_hash") != workcell.robot_hash()
            or header.get("joint_names") != robot.joint_names
        ):
            raise InputError(
                f"{path}: roadmap was built for another robot "
                f"({header.get('robot')}, joints {header.get('joint_names')}) — rebuild it "
                f"with 'pickplace roadmap build --workcell {workcell.name}'"
            )
        if V.ndim != 2 or V.shape[1] != robot.nq or E.ndim != 2 or E.shape[1] != 2 or len(ev) != len(E):
            raise InputError(f"{path}: roadmap arrays have inconsistent shapes")
        opt = options or RoadmapOptions(
            **{k: v for k, v in header.get("options", {}).items() if k in RoadmapOptions.__dataclass_fields__}
        )
        rm = cls(V, E, ev, vv, header, workcell, None, opt)
        rm._built_world = robot.geom_data
        if header.get("workcell_hash") != workcell.hash():
            # same robot, other obstacles: nothing stored can be trusted until re-checked
            rm.edge_valid[:] = -1
            rm.vertex_valid[:] = -1
            rm.header = {**header, "revalidate": True, "loaded_for_hash": workcell.hash()}
        return rm

    # ------------------------------------------------------------------ graph helpers
    def _chk(self) -> CollisionChecker:
        if self.checker is None:
            self.checker = CollisionChecker(self.workcell.robot)
        return self.checker

    def _sync_world(self) -> None:
        """Flags that hold for the robot's current world. The stored flags belong to the world the
        roadmap was built or loaded in; any other world (obstacles or objects added, an object
        attached) sees every stored "free" as uncertain, re-checked on use.
        """
        gd = self.workcell.robot.geom_data
        if getattr(self, "_world", None) is gd:
            return
        if getattr(self, "_built_world", None) is gd:
            self._ev, self._vv = self.edge_valid, self.vertex_valid
        else:
            self._ev = np.where(self.edge_valid == 1, -1, self.edge_valid).astype(np.int8)
            self._vv = np.where(self.vertex_valid == 1, -1, self.vertex_valid).astype(np.int8)
        self._world = gd

    def _graph(self):
        """KD-tree of the milestones and adjacency lists ``[(neighbour, edge, length)]`` of every
        stored edge, built once per vertex/edge arrays (A* skips the edges known blocked).
        """
        key = (id(self.vertices), id(self.edges), len(self.vertices), len(self.edges))
        cached = getattr(self, "_graph_cache", None)
        if cached is not None and cached[0] == key:
            return cached[1], cached[2]
        V, E = self.vertices, self.edges
        adj: list[list[tuple[int, int, float]]] = [[] for _ in range(len(V))]
        if len(E):
            lens = np.linalg.norm(V[E[:, 1]] - V[E[:, 0]], axis=1).tolist()
            for e, (a, b) in enumerate(E.tolist()):
                adj[a].append((b, e, lens[e]))
                adj[b].append((a, e, lens[e]))
        tree = cKDTree(V)
        self._graph_cache = (key, tree, adj)
        return tree, adj

    def _vertex_ok(self, v: int) -> bool:
        if self._vv[v] == -1:
            q = self.vertices[v]
            ok = self.workcell.robot.within_limits(q) and not self._chk().in_collision_exact(q)
            self._vv[v] = 1 if ok else 0
        return self._vv[v] == 1

    def _edge_ok(self, e: int) -> bool:
        if self._ev[e] == -1:
            a, b = self.edges[e]
            ok = (
                self._vertex_ok(int(a))
                and self._vertex_ok(int(b))
                and self._chk().edge_free(self.vertices[a], self.vertices[b], self.options.resolution_rad)
            )
            self._ev[e] = 1 if ok else 0
        return self._ev[e] == 1

    def stats(self) -> dict:
        """Vertex and edge counts; edges split into valid, blocked and not yet checked (uncertain)."""
        return {
            "vertices": int(len(self.vertices)),
            "edges": int(len(self.edges)),
            "edges_valid": int(np.sum(self.edge_valid == 1)),
            "edges_blocked": int(np.sum(self.edge_valid == 0)),
            "edges_uncertain": int(np.sum(self.edge_valid == -1)),
        }

    # ------------------------------------------------------------------ query
    def query(self, q_start: ArrayLike, q_goal: ArrayLike, max_researches: int = 50) -> PlanResult:
        """A collision-free path from ``q_start`` to ``q_goal`` through the roadmap.

        Start and goal connect to up to ``connect_k`` nearest milestones each (edges checked);
        A* (Euclidean joint-space heuristic) searches the graph; uncertain edges on the found path are
        checked and the search repeats without the ones that fail. The path is then shortcut and
        re-validated densely (``final_step_rad``).
        """
        t0 = time.perf_counter()
        robot = self.workcell.robot
        qs, qg = robot.check_q(q_start), robot.check_q(q_goal)
        chk = self._chk()
        self._sync_world()
        checks0 = chk.stats.states
        empty = np.zeros((0, robot.nq))
        for q, what in ((qs, "start"), (qg, "goal")):
            if not robot.within_limits(q) or chk.in_collision_exact(q):
                return PlanResult(
                    False,
                    False,
                    empty,
                    "prm-roadmap",
                    0.0,
                    0.0,
                    0.0,
                    0,
                    0,
                    f"{what} in collision or outside the joint limits",
                )
        res = self.options.resolution_rad
        if self.options.try_direct and chk.edge_free(qs, qg, res):
            W = np.vstack([qs, qg])
            return self._finish(W, t0, 0.0, 2, checks0, "direct edge")
        V = self.vertices
        tree, adj = self._graph()
        nV = len(V)
        S, G = nV, nV + 1  # virtual vertex ids of start and goal
        # start and goal links to their nearest milestones are checked lazily, like uncertain edges
        links: dict[int, list[tuple[int, float]]] = {S: [], G: []}
        for q, vid in ((qs, S), (qg, G)):
            d, idx = tree.query(q, k=min(self.options.connect_k, nV))
            links[vid] = [
                (int(v), float(dd)) for dd, v in zip(np.atleast_1d(d), np.atleast_1d(idx), strict=True)
            ]
        link_ok: dict[tuple[int, int], bool] = {}

        def link_free(vid: int, v: int) -> bool:
            if (vid, v) not in link_ok:
                q = qs if vid == S else qg
                link_ok[(vid, v)] = self._vertex_ok(v) and chk.edge_free(q, V[v], res)
            return link_ok[(vid, v)]

        for _ in range(max_researches):
            if not links[S] or not links[G]:
                return PlanResult(
                    False,
                    False,
                    empty,
                    "prm-roadmap",
                    time.perf_counter() - t0,
                    0.0,
                    0.0,
                    0,
                    chk.stats.states - checks0,
                    f"could not connect the {'start' if not links[S] else 'goal'} to the roadmap",
                )
            path = self._astar(adj, links[S], {v: d for v, d in links[G]}, qg)
            if path is None:
                return PlanResult(
                    False,
                    False,
                    empty,
                    "prm-roadmap",
                    time.perf_counter() - t0,
                    0.0,
                    0.0,
                    0,
                    chk.stats.states - checks0,
                    "no path through the roadmap",
                )
            verts, edges = path
            ok = True
            if not link_free(S, verts[0]):
                links[S] = [(v, d) for v, d in links[S] if v != verts[0]]
                ok = False
            if not link_free(G, verts[-1]):
                links[G] = [(v, d) for v, d in links[G] if v != verts[-1]]
                ok = False
            if ok and all(self._edge_ok(e) for e in edges):
                break
        else:
            return PlanResult(
                False,
                False,
                empty,
                "prm-roadmap",
                time.perf_counter() - t0,
                0.0,
                0.0,
                0,
                chk.stats.states - checks0,
                "too many blocked edges on the roadmap",
            )
        # edges known free in this world were checked at this resolution by this same check:
        # tell the checker, so that the final dense pass does not redo them
        for e in edges:
            if self._ev[e] == 1:
                a, b = self.edges[e]
                for x, y in ((V[a], V[b]), (V[b], V[a])):
                    chk.remember_edge(x, y, True, res)
        W = np.vstack([qs, V[verts], qg])
        plan_s = time.perf_counter() - t0
        t1 = time.perf_counter()
        n_before = len(W)
        if self.options.shortcut:
            W = shortcut_path(
                chk, W, res, self.options.shortcut_iters, np.random.default_rng(self.options.seed)
            )
        return self._finish(W, t0, time.perf_counter() - t1, n_before, checks0, "", plan_s)

    def _astar(self, adj, start_links, goal_nbrs: dict[int, float], qg: NDArray):
        h = np.linalg.norm(self.vertices - qg, axis=1).tolist()
        ev = self._ev
        g: dict[int, float] = {}
        prev: dict[int, tuple[int, int]] = {}
        heap = []
        inf = float("inf")
        for v, d in start_links:
            if d < g.get(v, inf):
                g[v] = d
                prev[v] = (-1, -1)
                heapq.heappush(heap, (d + h[v], d, v))
        best_goal, best_cost = None, inf
        done = set()
        while heap:
            f, gv, v = heapq.heappop(heap)
            if f >= best_cost:
                break
            if v in done:
                continue
            done.add(v)
            if v in goal_nbrs and gv + goal_nbrs[v] < best_cost:
                best_cost, best_goal = gv + goal_nbrs[v], v
            for u, e, length in adj[v]:
                if ev[e] == 0:
                    continue
                ng = gv + length
                if ng < g.get(u, inf):
                    g[u] = ng
                    prev[u] = (v, e)
                    heapq.heappush(heap, (ng + h[u], ng, u))
        if best_goal is None:
            return None
        verts, edges = [], []
        v = best_goal
        while v != -1:
            verts.append(v)
            pv, e = prev[v]
            if e >= 0:
                edges.append(e)
            v = pv
        return verts[::-1], edges[::-1]

    def _finish(self, W, t0, simplify_s, n_before, checks0, note, plan_s=None) -> PlanResult:
        chk = self._chk()
        plan_s = time.perf_counter() - t0 if plan_s is None else plan_s
        t = time.perf_counter()
        robot = self.workcell.robot
        outside = [i for i, q in enumerate(W) if not robot.within_limits(q)]
        ok, bad = (False, None) if outside else chk.path_free(W, self.options.final_step_rad)
        check_s = time.perf_counter() - t
        if outside:
            msg = f"waypoint {outside[0]} is outside the joint limits (a roadmap built with other limits?)"
        else:
            msg = note if ok else f"the path failed the dense final check at segment {bad}"
        return PlanResult(
            True,
            ok,
            W,
            "prm-roadmap",
            plan_s,
            simplify_s,
            path_length(W),
            n_before,
            chk.stats.states - checks0,
            msg,
            check_s,
        )


def build_roadmap(
    workcell: Workcell,
    time_s: float | None = None,
    milestones: int | None = None,
    options: RoadmapOptions | None = None,
) -> Roadmap:
    """Build a PRM roadmap of ``workcell``: until ``milestones`` collision-free milestones, or for
    ``time_s`` seconds (sampling and connecting in rounds), whichever is given (both: the first).

    Each new milestone is connected to its ``k_neighbors`` nearest earlier milestones; edges are
    checked at build time unless ``options.lazy``.
    """
    opt = options or RoadmapOptions()
    if time_s is None and milestones is None:
        raise InputError("roadmap build: give --time SEC or --milestones N")
    if time_s is not None and not time_s > 0:
        raise InputError(f"--time: must be positive, got {time_s}")
    if milestones is not None and milestones < 2:
        raise InputError(f"--milestones: need at least 2, got {milestones}")
    robot = workcell.robot
    chk = CollisionChecker(robot)
    rng = np.random.default_rng(opt.seed)
    t0 = time.perf_counter()
    V: list[NDArray] = []
    edges: list[tuple[int, int]] = []
    valid: list[int] = []
    eset: set[tuple[int, int]] = set()
    samples = 0
    # the home configuration is a natural hub of pick-and-place queries
    home = np.asarray(workcell.home, float)
    if robot.within_limits(home) and not chk.in_collision_exact(home):
        V.append(home)

    def done() -> bool:
        if milestones is not None and len(V) >= milestones:
            return True
        return time_s is not None and time.perf_counter() - t0 >= time_s

    batch = 32
    while not done():
        new_ids = []
        for _ in range(batch):
            q = robot.random_q(rng)
            samples += 1
            if not chk.in_collision_exact(q):
                V.append(q)
                new_ids.append(len(V) - 1)
                if milestones is not None and len(V) >= milestones:
                    break
        if len(V) < 2:
            continue
        A = np.array(V)
        tree = cKDTree(A)
        for v in new_ids:
            k = min(opt.k_neighbors + 1, len(A))
            _, idx = tree.query(A[v], k=k)
            for u in np.atleast_1d(idx):
                u = int(u)
                if u == v:
                    continue
                key = (min(u, v), max(u, v))
                if key in eset:
                    continue
                eset.add(key)
                edges.append(key)
                if opt.lazy:
                    valid.append(-1)
                else:
                    valid.append(1 if chk.edge_free(A[key[0]], A[key[1]], opt.resolution_rad) else 0)
            if time_s is not None and milestones is None and time.perf_counter() - t0 >= time_s:
                break
    build_s = time.perf_counter() - t0
    Varr = np.array(V).reshape(-1, robot.nq)
    E = np.array(edges, dtype=np.int32).reshape(-1, 2)
    header = {
        "format": _FORMAT,
        "workcell": workcell.name,
        "workcell_hash": workcell.hash(),
        "robot_hash": workcell.robot_hash(),
        "robot": robot.name,
        "joint_names": robot.joint_names,
        "options": {k: getattr(opt, k) for k in RoadmapOptions.__dataclass_fields__},
        "requested": {"time_s": time_s, "milestones": milestones},
        "build_s": build_s,
        "samples": samples,
        "milestones": len(Varr),
        "edges": len(E),
        "collision_states": chk.stats.states,
        "provenance": provenance(),
    }
    rm = Roadmap(
        Varr, E, np.array(valid, dtype=np.int8), np.ones(len(Varr), np.int8), header, workcell, chk, opt
    )
    rm._built_world = robot.geom_data
    return rm
