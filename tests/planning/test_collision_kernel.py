"""The compiled sphere pass (``planning.collision_kernel``) against the numpy one and the exact check.

- its bounds equal the numpy pass's bounds (the reference, ``_pair_margins_np``) on random states of
  the default cell and of a MotionBenchMaker UR5 and Panda scene (static boxes, cylinders, self
  pairs, distance tables);
- every bound is a lower bound on the exact (coal) distance of that pair's meshes;
- an edge it proves free has no collision at any 0.5 deg sample (dense ``Robot.in_collision``), and
  in the default cell it proves most of the free edges (else it would only be safe, not useful).
"""

import numpy as np
import pinocchio as pin
import pytest

from conftest import shared_data
from pickplace.planning.collision import CollisionChecker, interpolate_edge
from pickplace.planning.collision_kernel import edge_search
from pickplace.robot import Robot, resolve_robot
from pickplace.workcell import load_moveit_scene, load_workcell, make_workcell

STEP = np.radians(0.5)


@pytest.fixture(scope="module")
def cell():
    return load_workcell()


def _mbm(name: str):
    rd = shared_data("mbm") / "robots" / name
    urdf = next(p for p in sorted(rd.glob("*.urdf")) if "spherized" not in p.name)
    robot = Robot(resolve_robot(str(urdf)))
    sd = shared_data("mbm") / "problems" / name / f"table_pick_{name}"
    return make_workcell(robot, load_moveit_scene(sd / "scene0003.yaml"))


@pytest.fixture(scope="module", params=["cell", "ur5", "panda"])
def world(request, cell):
    if request.param == "cell":
        yield cell
        return
    wc = _mbm(request.param)
    yield wc
    for o in list(wc.obstacles):
        wc.robot.remove_geometry(o.name)


def _states(robot, seed, n=150):
    rng = np.random.default_rng(seed)
    return np.array([robot.random_q(rng) for _ in range(n)])


def test_compiled_bounds_equal_the_numpy_pass(world):
    ch = CollisionChecker(world.robot)
    assert ch._kargs is not None and len(ch._st) > 0
    Q = _states(world.robot, 0)
    for need in (0.0, 0.02, np.linspace(-0.01, 0.05, ch.n_pairs)):
        nd = np.full(ch.n_pairs, need) if np.ndim(need) == 0 else need
        got = ch._pair_margins(Q, need=nd)
        # state by state: the numpy pass refines a pair for every state of a batch where one needs it
        ref = np.vstack([ch._pair_margins_np(q[None], None, nd) for q in Q])
        fin = np.isfinite(ref)
        assert np.array_equal(fin, np.isfinite(got))
        assert np.allclose(got[fin], ref[fin], atol=1e-9, rtol=0)
        assert fin.any() and (ref[fin] < 0).any()  # near pairs exercised


def test_compiled_bounds_never_exceed_the_mesh_distance(world):
    r = world.robot
    ch = CollisionChecker(r)
    cm, gd, data = r.collision_model, r.collision_model.createData(), r.model.createData()
    Q = _states(r, 1, 60)
    lb = ch._pair_margins(Q, need=np.full(ch.n_pairs, np.inf))  # refined everywhere: tightest
    for q, row in zip(Q, lb, strict=True):
        pin.updateGeometryPlacements(r.model, data, cm, gd, q)
        for k in np.flatnonzero(np.isfinite(row) & (row > 0)):
            d = pin.computeDistance(cm, gd, int(k)).min_distance
            assert row[k] <= d + 1e-9, (k, row[k], d)


def test_proved_edges_have_no_dense_collision_and_most_free_edges_are_proved(world):
    r = world.robot
    ch = CollisionChecker(r)
    rng = np.random.default_rng(2)
    proved = dense_free = blocked = 0
    for _ in range(400):
        a = r.random_q(rng)
        if r.in_collision(a):
            continue
        b = np.clip(a + rng.uniform(-1.0, 1.0, r.nq), r.lower, r.upper)
        dense = not any(r.in_collision(q) for q in interpolate_edge(a, b, STEP))
        doubt = np.empty(len(interpolate_edge(a, b, STEP)), np.int64)
        n_doubt, n, n_fine = edge_search(a, b, STEP, 0.03, doubt, len(doubt), *ch._kpack)
        ok = n_doubt == 0
        assert n >= 1 and n_fine == len(doubt) - 1  # the steps of check_path's samples
        assert ch.edge_free(a, b, STEP) == dense, "the checker differs from the dense exact check"
        assert dense or not ok, "the sphere pass proved an edge that collides at 0.5 deg"
        assert n_doubt >= 0 or not dense, "a vertex hit on an edge that is free at 0.5 deg"
        proved += ok
        dense_free += dense
        blocked += not dense
        if dense_free >= 25 and blocked >= 5:
            break
    assert blocked >= 5 and dense_free >= 25
    if world.name == "ur5_table":
        # the default cell's covers prove most free edges alone; the MBM arms have self pairs that are
        # always closer than the spheres' slack (UR5 base/upper arm, forearm/wrist 2), left to the
        # exact path, so there only safety is asserted
        assert proved >= 0.5 * dense_free, (proved, dense_free)


def test_shape_cache_is_bounded_and_keeps_recent_entries():
    from pickplace.planning.collision import _BoundedCache

    c = _BoundedCache(maxsize=3)
    for i in range(5):
        c[i] = i
        _ = c[0] if 0 in c else None  # 0 stays in use, so it is never the oldest
    assert len(c) == 3 and 0 in c and 4 in c and 1 not in c


def test_compiled_bounds_for_every_joint_kind(tmp_path):
    """Unaligned and negative revolute axes, prismatic joints: the compiled kinematics equals the
    numpy pass's (itself compared with Pinocchio in test_collision_fk)."""
    from test_collision_fk import ODD_URDF

    path = tmp_path / "odd.urdf"
    path.write_text(ODD_URDF)
    robot = Robot(resolve_robot(str(path)))
    ch = CollisionChecker(robot)
    rng = np.random.default_rng(3)
    Q = np.array([rng.uniform(robot.lower, robot.upper) for _ in range(100)])
    nd = np.full(ch.n_pairs, 0.05)
    ref = np.vstack([ch._pair_margins_np(q[None], None, nd) for q in Q])
    got = ch._pair_margins(Q, need=nd)
    fin = np.isfinite(ref)
    assert fin.any() and np.array_equal(fin, np.isfinite(got))
    assert np.allclose(got[fin], ref[fin], atol=1e-9, rtol=0)


def _surface_points(geom, rng, per_triangle: int = 3) -> np.ndarray:
    """Points (N, 3) in the geometry frame on a mesh's triangles (vertices and random points of every
    triangle) or in a primitive's volume (its corners/ends and random points)."""
    import coal

    if isinstance(geom, coal.Box):
        h = np.asarray(geom.halfSide, float)
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
        return np.vstack([corners, rng.uniform(-h, h, (500, 3))])
    if isinstance(geom, (coal.Cylinder, coal.Capsule)):
        r, hl = float(geom.radius), float(geom.halfLength)
        a = rng.uniform(0, 2 * np.pi, 800)
        z = rng.uniform(-hl, hl, 800)
        pts = np.column_stack([r * np.cos(a), r * np.sin(a), z])
        if isinstance(geom, coal.Capsule):  # the end caps' poles
            pts = np.vstack([pts, [[0, 0, hl + r], [0, 0, -hl - r]]])
        return pts
    if isinstance(geom, coal.Sphere):
        d = rng.normal(size=(300, 3))
        return float(geom.radius) * d / np.linalg.norm(d, axis=1, keepdims=True)
    from pickplace.planning.covers import _triangles

    tris = _triangles(geom)  # (T, 3, 3)
    w = rng.dirichlet(np.ones(3), size=(len(tris), per_triangle))  # (T, k, 3)
    inner = np.einsum("tkv,tvi->tki", w, tris).reshape(-1, 3)
    return np.vstack([tris.reshape(-1, 3), inner])


def _robots_for_containment():
    for name in ("ur5", "panda"):
        rd = shared_data("mbm") / "robots" / name
        urdf = next(p for p in sorted(rd.glob("*.urdf")) if "spherized" not in p.name)
        yield f"mbm-{name}", Robot(resolve_robot(str(urdf)))
    for name in ("ur5", "panda"):
        yield f"erd-{name}", Robot(resolve_robot(name))
    yield "default-cell", load_workcell().robot  # the arm with the workcell's gripper (tool_*)


def test_covers_contain_every_triangle_of_every_moving_geometry():
    """Containment, by sampling: every vertex and three random points of every triangle of each moving
    mesh (MBM UR5/Panda, example-robot-data UR5/Panda, the default cell's gripper), and points of each
    primitive, lie in the union of that geometry's spheres (the construction holds each cluster's
    vertices in its sphere, so the triangles; this checks the construction and the frames)."""
    rng = np.random.default_rng(0)
    seen_tool = False
    for label, robot in _robots_for_containment():
        ch = CollisionChecker(robot)
        objs = list(robot.collision_model.geometryObjects)
        for gi, rows in ch.g_spheres.items():
            g = objs[gi]
            seen_tool |= g.name.startswith("tool_")
            P = g.placement.homogeneous
            pts = _surface_points(g.geometry, rng) @ P[:3, :3].T + P[:3, 3]  # in the joint frame
            C, r = ch.s_center[rows], ch.s_radius[rows]
            d = np.linalg.norm(pts[:, None, :] - C[None], axis=2) - r[None]  # (N, S)
            worst = float(d.min(axis=1).max())
            assert worst <= 1e-9, f"{label} {g.name}: a point {worst * 1e3:.3f} mm outside the spheres"
    assert seen_tool  # the gripper was among the geometries checked


def _odd_robot(tmp_path):
    from test_collision_fk import ODD_URDF

    path = tmp_path / "odd.urdf"
    path.write_text(ODD_URDF)
    return "odd", Robot(resolve_robot(str(path)))


def test_motion_bounds_hold_along_edges(tmp_path):
    """``L`` (S, nq) bounds each sphere's motion per unit of each joint in any configuration (its
    distance from the joint's axis line): along straight joint-space edges, no sphere centre moves
    farther from where it started than ``L @ |dq|`` times the fraction of the edge travelled. The MBM
    and example-robot-data arms, the default cell's arm with its gripper, and a robot with oblique
    and prismatic joints in the middle of its chain (whose travel counts for the joints before it)."""
    rng = np.random.default_rng(4)
    robots = [*_robots_for_containment(), _odd_robot(tmp_path)]
    for label, robot in robots:
        ch = CollisionChecker(robot)
        worst = 0.0
        for _ in range(40):
            a = robot.random_q(rng)
            b = np.clip(a + rng.uniform(-1.5, 1.5, robot.nq), robot.lower, robot.upper)
            t = np.linspace(0.0, 1.0, 41)
            X = ch.sphere_centers(a + t[:, None] * (b - a))  # (41, S, 3)
            moved = np.linalg.norm(X - X[0], axis=2)  # (41, S)
            bound = t[:, None] * (ch.L @ np.abs(b - a))[None]
            assert np.all(moved <= bound + 1e-9), f"{label}: a sphere moved past its bound"
            worst = max(worst, float(np.max(moved[1:] / bound[1:])))
        assert worst > 0.3, f"{label}: the bounds are never approached ({worst:.2f}), check the test"


def test_pair_motion_bounds_hold_for_the_exact_distance():
    """``Wp`` (P, nq) bounds how fast each pair's exact (mesh) distance changes, self pairs through
    the joints that move one geometry relative to the other only: ``|d(b) - d(a)| <= Wp @ |b - a|``
    for random nearby states of the MBM UR5 (where the arm's own links are always close)."""
    wc = _mbm("ur5")
    r = wc.robot
    try:
        ch = CollisionChecker(r)
        cm, gd, data = r.collision_model, r.collision_model.createData(), r.model.createData()
        rng = np.random.default_rng(5)
        checked = 0
        for _ in range(12):
            a = r.random_q(rng)
            b = np.clip(a + rng.uniform(-0.05, 0.05, r.nq), r.lower, r.upper)
            d = []
            for q in (a, b):
                pin.updateGeometryPlacements(r.model, data, cm, gd, q)
                d.append(np.array([pin.computeDistance(cm, gd, k).min_distance for k in range(ch.n_pairs)]))
            mov = ch.Wp @ np.abs(b - a)
            both = (d[0] > 0) & (d[1] > 0) & (mov > 0)  # penetration depths are not distances
            assert np.all(np.abs(d[1] - d[0])[both] <= mov[both] + 1e-6)
            checked += int(both.sum())
        assert checked > 300
    finally:
        for o in list(wc.obstacles):
            r.remove_geometry(o.name)


def test_distance_tables_bound_the_exact_distance_at_their_cells_corners():
    """The 2-D tables of the MBM UR5's always-close pairs (fixed base / upper arm, forearm / wrist 2:
    closer than the spheres' slack everywhere) give lower bounds on the exact distance at the worst
    places of their cells (half a step off a grid point in both joints), with each grid point's own
    slope bound, and clear those pairs where they are a few mm apart (else the spheres' doubt
    would go on to the exact check at every state of every edge)."""
    wc = _mbm("ur5")
    r = wc.robot
    try:
        ch = CollisionChecker(r)
        objs = list(r.collision_model.geometryObjects)
        two = [t for t in ch._tables if len(t[1]) == 2]
        names = {frozenset((objs[ch.pairs[t[0]][0]].name, objs[ch.pairs[t[0]][1]].name)) for t in two}
        assert {"base_link_0", "upper_arm_link_0"} in names and {"forearm_link_0", "wrist_2_link_0"} in names
        cm, gd, data = r.collision_model, r.collision_model.createData(), r.model.createData()
        rng = np.random.default_rng(6)
        for k, js, lo, h, tab, _slope in two:
            Q = np.array([r.random_q(rng) for _ in range(60)])
            cells = np.stack([rng.integers(0, n, len(Q)) for n in tab.shape], axis=1)
            corner = rng.choice([-0.499, 0.499], size=(len(Q), 2))
            Q[:, js] = np.clip(lo + (cells + corner) * h, r.lower[js], r.upper[js])
            lb = ch._pair_margins(Q, need=np.full(ch.n_pairs, np.inf))[:, k]
            d = []
            for q in Q:
                pin.updateGeometryPlacements(r.model, data, cm, gd, q)
                d.append(pin.computeDistance(cm, gd, k).min_distance)
            d = np.asarray(d)
            assert np.all(lb <= d + 1e-9), (objs[ch.pairs[k][0]].name, float(np.max(lb - d)))
            apart = d > 0.008
            if apart.sum() >= 10:
                assert np.mean(lb[apart] > 0) >= 0.5, (objs[ch.pairs[k][0]].name, np.mean(lb[apart] > 0))
    finally:
        for o in list(wc.obstacles):
            r.remove_geometry(o.name)


def test_hull_vertices_bound_distances_and_prove_only_real_collisions(world):
    """The hulls' vertices in the compiled pass: the separating-direction gap of a geometry to a
    static shape never exceeds the pair's exact distance, a vertex inside a static solid is a real
    collision, and the state test (then the exact check of what it leaves) answers as the plain
    exact check; both the gaps and the hits are exercised.
    """
    from pickplace.planning.collision_kernel import (
        _fk_points,
        _gjk_gap,
        _hull_gap,
        _shape_center,
        state_search,
    )

    r = world.robot
    ch = CollisionChecker(r)
    A = ch._kargs
    hv_first, hv_count, hv_local = ch._kmotion[4:7]
    graph = ch._kmotion[10:13]  # the hulls' edges and seeds
    S, sp_pair, sp_g, sp_o = len(A[7]), A[15], A[16], A[17]
    nj = len(A[0])
    R, p, X = np.empty((nj, 3, 3)), np.empty((nj, 3)), np.empty((len(A[5]), 3))
    Y = np.empty((4, 3))  # GJK's simplex
    hd, data = ch.hmodel.createData(), r.model.createData()
    cm, gd = r.collision_model, r.collision_model.createData()
    hits = gaps = 0
    for q in _states(r, 5, 100):
        exact = r.in_collision(q)
        assert ch.in_collision(q) == exact
        so, ss = np.empty(len(sp_pair), np.int64), np.empty(len(A[18]), np.int64)
        hit, _, _ = state_search(q, so, ss, *ch._kpack)
        assert exact or not hit, "a vertex hit where the exact check finds no collision"
        hits += hit
        _fk_points(q, *A[:7], R, p, X)
        pin.updateGeometryPlacements(r.model, data, ch.hmodel, hd, q)
        pin.updateGeometryPlacements(r.model, data, cm, gd, q)
        for row in range(len(sp_pair)):
            g, o = sp_g[row], sp_o[row]
            if hv_count[g] == 0:
                continue
            c, j = X[S + g], A[5][S + g]
            gap, _ = _hull_gap(o, j, hv_first[g], hv_count[g], R, p, hv_local, *A[11:15], *c)
            start = c - np.array(_shape_center(o, A[12], A[13]))
            fw = _gjk_gap(False, j, g, j, g, o, R, p, hv_local, *graph, *A[11:15], np.inf, *start, -1, -1, Y)
            fw = fw[0]
            for lb in (gap, fw):
                if lb <= 0:
                    continue  # the hulls' distance is at most the meshes' (the meshes' only where needed)
                k = int(sp_pair[row])
                d = pin.computeDistance(ch.hmodel, hd, k).min_distance
                if lb > d:
                    d = pin.computeDistance(cm, gd, k).min_distance
                assert lb <= d + 1e-9, (row, lb, d)
                gaps += 1
        for row in range(len(A[18])):  # self pairs: the hulls' bound by GJK
            a, b = A[19][row], A[20][row]
            if hv_count[a] == 0 or hv_count[b] == 0:
                continue
            ja, jb = A[5][S + a], A[5][S + b]
            d = X[S + a] - X[S + b]
            fw = _gjk_gap(True, ja, a, jb, b, 0, R, p, hv_local, *graph, *A[11:15], np.inf, *d, -1, -1, Y)[0]
            if fw > 0:
                k = int(A[18][row])
                d = pin.computeDistance(ch.hmodel, hd, k).min_distance
                if fw > d:
                    d = pin.computeDistance(cm, gd, k).min_distance
                assert fw <= d + 1e-9, ("self", row, fw, d)
                gaps += 1
    assert gaps > 0 and hits > 0


def _point_hull_distance(P: np.ndarray, V: np.ndarray) -> float:
    """Distance of point P to conv(V): 0 inside, else the nearest of its facets (plain numpy)."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(V)
    if np.max(hull.equations[:, :3] @ P + hull.equations[:, 3]) <= 0:
        return 0.0
    T = V[hull.simplices]  # (F, 3, 3) triangles
    a, b, c = T[:, 0], T[:, 1], T[:, 2]
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    h = np.einsum("ij,ij->i", P - a, n)
    x = P - h[:, None] * n  # P projected on each facet's plane
    inside = np.ones(len(T), bool)
    for u, w in ((a, b), (b, c), (c, a)):  # on the inner side of all three edges
        inside &= np.einsum("ij,ij->i", np.cross(w - u, x - u), n) >= 0
    best = np.min(np.where(inside, np.abs(h), np.inf))
    for u, w in ((a, b), (b, c), (c, a)):  # else the nearest point of an edge
        e = w - u
        t = np.clip(np.einsum("ij,ij->i", P - u, e) / np.einsum("ij,ij->i", e, e), 0, 1)
        best = min(best, np.min(np.linalg.norm(u + t[:, None] * e - P, axis=1)))
    return float(best)


def test_gjk_bound_converges_to_the_point_hull_distance(world):
    """GJK's bound (:func:`_gjk_gap`, supports by climbs along the hull's edges) between every
    vertex set of the world (hulls and convex pieces) and a point outside it: never above the
    exact distance (a climb that stopped short of the farthest vertex would make it so), and
    asked to prove the distance less a micrometre, it does (the simplex converges); a flat point
    set (qhull refuses it) falls back to a complete graph, and a point inside the hull gets no
    edges.
    """
    from pickplace.planning.collision_kernel import _gjk_gap
    from pickplace.planning.covers import hull_graph

    ch = CollisionChecker(world.robot)
    hv_first, hv_count, hv_local = ch._kmotion[4:7]
    graph = ch._kmotion[10:13]
    R, p = np.tile(np.eye(3), (2, 1, 1)), np.zeros((2, 3))
    Y = np.empty((4, 3))
    # the point: a static sphere of radius 0 (x_shape = x + t)
    kind, sR, par = np.array([2]), np.eye(3)[None], np.zeros((1, 3))
    rng = np.random.default_rng(3)
    tried = converged = 0
    for g in range(len(hv_first)):
        f, n = hv_first[g], hv_count[g]
        if n < 4:
            continue
        V = hv_local[f : f + n]
        c, size = V.mean(axis=0), np.ptp(V, axis=0).max()
        for _ in range(12):
            P = c + rng.normal(size=3) * size * rng.uniform(0.3, 2.0)
            exact = _point_hull_distance(P, V)
            if exact < 1e-4 * size:
                continue  # inside or on it
            d = c - P  # from the point towards the hull
            # a warm start (the search's: another state's direction and vertex) is any direction and
            # any vertex: the bound holds and converges from there too
            warm = (*rng.normal(size=3), int(rng.integers(hv_first[g], hv_first[g] + hv_count[g])), -1)
            for start in ((*d, -1, -1), warm):
                for thr in (exact - 1e-6, exact + 1e-3):  # asked to prove a little less, and more
                    lb = _gjk_gap(False, 1, g, 1, g, 0, R, p, hv_local, *graph, kind, sR, -P[None], par, thr,
                                  *start, Y)[0]  # fmt: skip
                    assert lb <= exact + 1e-9, (g, lb, exact)
                tried += 1
                converged += _gjk_gap(False, 1, g, 1, g, 0, R, p, hv_local, *graph, kind, sR, -P[None], par,
                                      exact - 1e-6, *start, Y)[0] > exact - 1e-6  # fmt: skip
    assert tried > 20
    assert converged == tried, (converged, tried)
    flat = np.column_stack([rng.normal(size=(30, 2)), np.zeros(30)])
    first, nbr, seeds = hull_graph(flat)
    assert np.all(np.diff(first) == 29) and len(nbr) == 30 * 29
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    first, nbr, seeds = hull_graph(np.vstack([cube, [[0.5, 0.5, 0.5]]]))  # a point inside: no edges
    assert first[-1] - first[-2] == 0 and np.all(np.diff(first)[:8] >= 3) and 8 not in nbr


def test_kernel_clears_only_pairs_that_are_apart(world, request):
    """Every pair the kernel's state test clears (spheres, tables, hulls, convex pieces, a static
    mesh's own hull) is apart in the exact check; and the convex pieces clear pairs whose hulls
    overlap, for self pairs and for static meshes (a fixed base link, a mesh obstacle) alike.
    """
    from pickplace.planning.collision_kernel import _fk_points, _pieces_clear, state_search

    r = world.robot
    ch = CollisionChecker(r)
    A, Mo = ch._kargs, ch._kmotion
    S, sp_pair, sp_g, sp_o, ss_pair = len(A[7]), A[15], A[16], A[17], A[18]
    sh_vs, pc_count = Mo[17], Mo[16]
    nj = len(A[0])
    R, p, X = np.empty((nj, 3, 3)), np.empty((nj, 3)), np.empty((len(A[5]), 3))
    cm, gd, data = r.collision_model, r.collision_model.createData(), r.model.createData()
    Y = np.empty((4, 3))
    hd = ch.hmodel.createData()
    by_pieces = checked = 0
    for q in _states(r, 7, 120):
        so, ss = np.empty(len(sp_pair), np.int64), np.empty(len(ss_pair), np.int64)
        hit, n_sp, n_ss = state_search(q, so, ss, *ch._kpack)
        if hit:
            continue
        left = set(sp_pair[so[:n_sp]].tolist()) | set(ss_pair[ss[:n_ss]].tolist())
        pin.updateGeometryPlacements(r.model, data, cm, gd, q)
        pin.updateGeometryPlacements(r.model, data, ch.hmodel, hd, q)
        for k in set(sp_pair.tolist()) | set(ss_pair.tolist()):
            if k not in left:
                d = pin.computeDistance(cm, gd, int(k)).min_distance
                assert d > 0, ("cleared but not apart", ch.pairs[k], d)
                checked += 1
        _fk_points(q, *A[:7], R, p, X)
        rows = [(A[5][S + g], g, 0, sh_vs[o], o) for g, o in zip(sp_g, sp_o, strict=True)]
        rows += [(A[5][S + a], a, A[5][S + b], b, 0) for a, b in zip(A[19], A[20], strict=True)]
        for k, (ja, va, jb, vb, o) in zip(list(sp_pair) + list(ss_pair), rows, strict=True):
            if pc_count[va] == 0 and (vb < 0 or pc_count[vb] == 0):
                continue
            if pin.computeDistance(ch.hmodel, hd, int(k)).min_distance > 0:
                continue  # the hulls are apart: the pieces are not needed
            res = _pieces_clear(
                ja, va, jb, vb, o, False, False, 0.0, R, p, *Mo[4:7], *Mo[10:17], *A[11:15], Y
            )
            if res > 0:
                assert pin.computeDistance(cm, gd, int(k)).min_distance > 0
                by_pieces += 1
    assert checked > 0 and pc_count.any() == any(len(x) for x in ch._pieces)
    # the Panda's links are nearly convex (one has pieces, rarely needed); the cell's and the UR5's
    # concave links meet each other and the fixed base on random states
    if request.node.callspec.params["world"] != "panda":
        assert by_pieces > 0, (checked, by_pieces)


def test_table_stretches_are_apart_and_hold_every_state_the_table_clears(world):
    """The stretches of an edge where a distance table proves its pair clear (walked cell by cell
    through the grid: :func:`_table_runs`) hold only states that are apart in the exact check and
    whose table bound (the nearest grid point's distance less its slopes times the offsets) is
    positive, and every state where that bound is positive lies in one (the walk misses no cell);
    random long and short edges, each table of the cell and the MBM robots.
    """
    from pickplace.planning.collision_kernel import _table_runs

    r = world.robot
    ch = CollisionChecker(r)
    tb = ch._kargs[21:29]  # tb_pair, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals
    tb_pair, tb_nd, tb_js, tb_lo, tb_h, tb_n, tb_off, tb_vals = tb
    if len(tb_pair) == 0:
        pytest.skip("no distance tables for this robot")
    cm, gd, data = r.collision_model, r.collision_model.createData(), r.model.createData()
    rng = np.random.default_rng(11)
    t = np.linspace(0.0, 1.0, 401)
    inside = 0
    for _ in range(40):
        q1 = r.random_q(rng)
        near = np.clip(q1 + rng.normal(0, 0.2, r.nq), r.lower, r.upper)
        q2 = r.random_q(rng) if rng.random() < 0.6 else near
        dq = q2 - q1
        for i in range(len(tb_pair)):
            lo, hi = np.empty(400), np.empty(400)
            m = _table_runs(i, q1, dq, *tb[1:], lo, hi, 0)
            lo, hi = lo[:m], hi[:m]
            assert np.all(lo < hi) and np.all(hi[:-1] <= lo[1:]), (lo, hi)
            nd = tb_nd[i]
            js, h, n = tb_js[i, :nd], tb_h[i, :nd], tb_n[i, :nd]
            u = (q1[js] + t[:, None] * dq[js] - tb_lo[i, :nd]) / h  # (401, nd) grid coordinates
            c = np.floor(u + 0.5).astype(int)
            flat = c[:, 0] * (n[1] if nd == 2 else 1) + (c[:, 1] if nd == 2 else 0)
            v = tb_vals[tb_off[i] + flat]
            bound = v[:, 0] - (v[:, 1 : 1 + nd] * h * np.abs(u - c)).sum(axis=1)
            off_edge = np.min(np.abs(u - c - 0.5 * np.sign(u - c)), axis=1) > 1e-6  # not on a boundary
            in_run = ((lo[None] <= t[:, None]) & (t[:, None] <= hi[None])).any(axis=1)
            assert not np.any((bound > 1e-7) & off_edge & ~in_run), "a state the table clears outside"
            assert not np.any(in_run & off_edge & (bound <= 0.0)), "a state the table does not clear inside"
            for s in rng.choice(np.flatnonzero(in_run), size=min(3, int(in_run.sum())), replace=False):
                pin.updateGeometryPlacements(r.model, data, cm, gd, q1 + t[s] * dq)
                assert pin.computeDistance(cm, gd, int(tb_pair[i])).min_distance > 0
            inside += int(in_run.sum())
    assert inside > 0
