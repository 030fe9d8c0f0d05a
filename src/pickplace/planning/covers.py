"""Conservative geometry of collision objects, built from the meshes and primitives themselves.

- :func:`cover_spheres`: a few spheres whose union contains a geometry's surface (the checker's
  coarse model);
- :func:`convex_hull`, :func:`convex_pieces`: the hull of a mesh and hulls of clusters of its
  triangles, whose distances bound the mesh's distance from below;
- :func:`hull_vertices`, :func:`hull_graph`: vertices whose hull contains a geometry, and the hull's
  edges (the compiled kernel finds the farthest vertex along a direction by climbing them).

Every sphere encloses the vertices of the triangles it stands for, and a sphere is convex, so it
contains those triangles: a union of them contains the surface by construction (tested by sampling
in ``tests/planning/test_collision_kernel.py``).
"""

from __future__ import annotations

import coal
import numpy as np
from numpy.typing import NDArray
from scipy.cluster.vq import kmeans2
from scipy.spatial import ConvexHull

__all__ = ["cover_spheres", "convex_hull", "convex_pieces", "hull_vertices", "hull_graph"]

_HULL_MOST = 256  # hull vertices kept per geometry; above, the corners of a box around them
_PRISM_SIDES = 16  # sides of the prism around a cylinder or capsule
_SPHERE_SIZE = 0.03  # m: one cover sphere per this much of a geometry's largest extent
_PIECES = 16  # convex pieces of a concave mesh (hulls of clusters of its triangles)


def _triangles(geom) -> NDArray[np.float64]:
    """Triangles (T, 3, 3) of a BVH mesh, vertices in the geometry frame."""
    V = np.asarray(geom.vertices(), dtype=float)
    idx = np.array(
        [[t[0], t[1], t[2]] for t in (geom.tri_indices(i) for i in range(geom.num_tris))], dtype=np.int64
    ).reshape(-1, 3)
    if idx.size == 0:
        return V[:, None, :].repeat(3, axis=1)
    return V[idx]


def _subdivide(tris: NDArray, max_edge: float) -> NDArray:
    """Split triangles (4-way) until no edge is longer than ``max_edge``; covers the same surface."""
    for _ in range(8):
        e = np.max(np.linalg.norm(tris - np.roll(tris, 1, axis=1), axis=2), axis=1)
        big = e > max_edge
        if not big.any():
            break
        b = tris[big]
        a, c, d = b[:, 0], b[:, 1], b[:, 2]
        ac, cd, da = (a + c) / 2, (c + d) / 2, (d + a) / 2
        new = np.concatenate(
            [
                np.stack([a, ac, da], 1),
                np.stack([ac, c, cd], 1),
                np.stack([da, cd, d], 1),
                np.stack([ac, cd, da], 1),
            ]
        )
        tris = np.concatenate([tris[~big], new])
    return tris


def cover_spheres(geom, n_spheres: int = 10, seed: int = 0) -> tuple[NDArray, NDArray]:
    """Spheres (centres (S, 3), radii (S,)) in the geometry frame that contain the geometry.

    Meshes: triangles are subdivided, clustered by centroid (k-means), and each sphere encloses all
    vertices of its triangles (a sphere is convex, so it then contains the triangles). Boxes and
    cylinders are split into cells along their longest axis, each cell's circumscribed sphere.
    """
    if isinstance(geom, coal.Sphere):
        return np.zeros((1, 3)), np.array([float(geom.radius)])
    if isinstance(geom, coal.Box):
        h = np.asarray(geom.halfSide, float)
        return _box_cells(h, n_spheres)
    if isinstance(geom, coal.Cylinder):
        r, hl = float(geom.radius), float(geom.halfLength)
        k = int(np.clip(np.ceil(hl / max(r, 1e-6)), 1, n_spheres))
        z = np.linspace(-hl + hl / k, hl - hl / k, k)
        return np.column_stack([np.zeros(k), np.zeros(k), z]), np.full(k, np.hypot(r, hl / k))
    if isinstance(geom, coal.Capsule):
        r, hl = float(geom.radius), float(geom.halfLength)
        k = max(1, int(np.ceil(hl / max(r, 1e-6))))
        z = np.linspace(-hl + hl / k, hl - hl / k, k)
        return np.column_stack([np.zeros(k), np.zeros(k), z]), np.full(k, np.hypot(r, hl / k))
    if hasattr(geom, "tri_indices") and geom.num_tris > 0:
        tris = _triangles(geom)
        ext = float(np.max(np.ptp(tris.reshape(-1, 3), axis=0)))
        tris = _subdivide(tris, max(ext / (2 * n_spheres), 1e-3))
        cent = tris.mean(axis=1)
        k = min(n_spheres, len(cent))
        rng = np.random.default_rng(seed)
        _, lab = kmeans2(cent, k, minit="++", seed=rng)
        C, R = [], []
        for c in range(k):
            pts = tris[lab == c].reshape(-1, 3)
            if len(pts) == 0:
                continue
            ctr = (pts.min(0) + pts.max(0)) / 2
            C.append(ctr)
            R.append(np.max(np.linalg.norm(pts - ctr, axis=1)) + 1e-6)
        return np.asarray(C), np.asarray(R)
    # unknown shape: its local AABB's circumscribed sphere
    geom.computeLocalAABB()
    bb = geom.aabb_local
    lo, hi = np.asarray(bb.min_, float), np.asarray(bb.max_, float)
    return ((lo + hi) / 2)[None], np.array([np.linalg.norm(hi - lo) / 2 + 1e-6])


def _box_cells(h: NDArray, n: int) -> tuple[NDArray, NDArray]:
    ax = int(np.argmax(h))
    k = int(np.clip(np.ceil(h[ax] / max(np.sort(h)[1], 1e-6)), 1, n))
    cell = h.copy()
    cell[ax] = h[ax] / k
    c = np.zeros((k, 3))
    c[:, ax] = np.linspace(-h[ax] + cell[ax], h[ax] - cell[ax], k)
    return c, np.full(k, np.linalg.norm(cell) + 1e-9)


def convex_hull(geom):
    """The convex hull (``coal.Convex``) of a mesh geometry; primitives (already convex) unchanged.

    A mesh qhull cannot hull (flat, or fewer than four points) is returned as it is: its distance is
    then the exact one.
    """
    if not (hasattr(geom, "buildConvexHull") and getattr(geom, "num_tris", 0) > 0):
        return geom
    try:
        geom.buildConvexHull(True, "Qt")
        hull = geom.convex
    except Exception:  # qhull refuses degenerate input  # noqa: BLE001
        return geom
    return hull if hull is not None and hull.num_points >= 4 else geom


def _radius(geom) -> float:
    geom.computeLocalAABB()
    return float(geom.aabb_radius)


def convex_pieces(geom, n: int = _PIECES, seed: int = 0, hull=None) -> list:
    """Hulls of ``n`` clusters of a mesh's triangles (k-means on their centroids); [] when the mesh
    is convex (its hull keeps nearly all its vertices) or a cluster cannot be hulled (flat).

    Each triangle lies in its cluster's hull, so the pieces together contain the surface. ``hull``:
    the mesh's :func:`convex_hull` when already made.
    """
    if not (hasattr(geom, "tri_indices") and getattr(geom, "num_tris", 0) >= 4 * n):
        return []
    hull = convex_hull(geom) if hull is None else hull
    V = np.asarray(geom.vertices(), dtype=float)
    if hull is geom or hull.num_points >= 0.9 * len(np.unique(V.round(9), axis=0)):
        return []
    idx = np.array(
        [[t[0], t[1], t[2]] for t in (geom.tri_indices(i) for i in range(geom.num_tris))], dtype=np.int64
    )
    _, lab = kmeans2(V[idx].mean(axis=1), n, minit="++", seed=np.random.default_rng(seed))
    out = []
    for c in range(n):
        tri = idx[lab == c]
        if len(tri) == 0:
            continue
        used, local = np.unique(tri, return_inverse=True)
        bvh = coal.BVHModelOBBRSS()
        bvh.beginModel(len(tri), len(used))
        bvh.addVertices(V[used])
        bvh.addTriangles(local.reshape(-1, 3))
        bvh.endModel()
        piece = convex_hull(bvh)
        if piece is bvh:
            return []
        out.append(piece)
    return out


def _sphere_count(geom, most: int, size: float = _SPHERE_SIZE) -> int:
    """Spheres for a geometry: one per ``size`` (m) of its largest extent, 2 to ``most``."""
    if not hasattr(geom, "computeLocalAABB"):
        return most
    geom.computeLocalAABB()
    ext = float(np.max(np.asarray(geom.aabb_local.max_) - np.asarray(geom.aabb_local.min_)))
    return int(np.clip(np.ceil(ext / size), 2, most))


def hull_vertices(geom) -> tuple[NDArray[np.float64], bool]:
    """Vertices (n, 3) in the geometry frame whose convex hull contains the geometry, and whether
    they lie on its surface.

    A mesh: the vertices of its convex hull (mesh vertices that its triangles use, so on its
    surface), or, above ``_HULL_MOST`` of them, the 8 corners of a box around them along their
    principal axes (not on the surface). A box: its corners. A cylinder or capsule: a 16-sided prism
    around it (not on the surface). Other shapes: none (0, 3).

    The hull bounds the geometry's distance to any convex shape from below along any direction (a
    linear function's smallest value over the hull is at a vertex), and a surface vertex strictly
    inside a solid shape proves a collision with it.
    """
    if isinstance(geom, coal.Box):
        h = np.asarray(geom.halfSide, float)
        s = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
        return s * h, True
    if isinstance(geom, (coal.Cylinder, coal.Capsule)):
        # a prism around it: a regular polygon circumscribing the circle, the capsule's caps in
        # its height (not on the surface)
        r, hl = float(geom.radius), float(geom.halfLength)
        if isinstance(geom, coal.Capsule):
            hl += r
        a = np.linspace(0.0, 2 * np.pi, _PRISM_SIDES, endpoint=False)
        ring = np.column_stack([np.cos(a), np.sin(a)]) * (r / np.cos(np.pi / _PRISM_SIDES))
        return np.vstack([np.column_stack([ring, np.full(len(a), z)]) for z in (-hl, hl)]), False
    if not (hasattr(geom, "tri_indices") and geom.num_tris > 0):
        return np.zeros((0, 3)), False
    V = _triangles(geom).reshape(-1, 3)
    V = np.unique(V, axis=0)
    if len(V) < 4:
        return np.zeros((0, 3)), False
    try:
        V = V[ConvexHull(V).vertices]
    except Exception:  # qhull refuses flat input: keep every vertex  # noqa: BLE001
        pass
    if len(V) <= _HULL_MOST:
        return np.ascontiguousarray(V), True
    c = V.mean(axis=0)
    _, _, axes = np.linalg.svd(V - c, full_matrices=False)
    y = (V - c) @ axes.T
    lo, hi = y.min(axis=0), y.max(axis=0)
    b = (lo, hi)
    corners = np.array([[b[i][0], b[j][1], b[k][2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    return corners @ axes + c, False


def hull_graph(V: NDArray[np.float64]) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """The edges of the convex hull of points ``V`` (n, 3) as adjacency lists, and six start points.

    Returns ``first`` (n + 1,) and ``nbr``: the neighbours of point i are ``nbr[first[i]:first[i + 1]]``;
    and ``seeds`` (6,): the hull vertices farthest along -x, +x, -y, +y, -z, +z. A greedy climb
    along the edges (move to any neighbour farther along d, until none is) ends at a point farthest
    along d: a vertex of a convex polytope that is not farthest along d has an edge to one farther.
    Points that are not hull vertices get no neighbours and are never reached. Where qhull refuses
    the set (flat, or fewer than four points) every point is every other's neighbour, which makes
    the climb a plain search.
    """
    V = np.asarray(V, float).reshape(-1, 3)
    n = len(V)
    try:
        hull = ConvexHull(V)
        tri = hull.simplices
        e = np.vstack([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
        e = np.unique(np.sort(e, axis=1), axis=0)
        e = np.vstack([e, e[:, ::-1]])  # both directions
        on_hull = np.zeros(n, bool)
        on_hull[hull.vertices] = True
    except Exception:  # qhull refuses flat or tiny input: every point is a neighbour  # noqa: BLE001
        a, b = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
        e = np.column_stack([a.ravel(), b.ravel()])
        e = e[e[:, 0] != e[:, 1]]
        on_hull = np.ones(n, bool)
    e = e[np.lexsort((e[:, 1], e[:, 0]))]
    first = np.zeros(n + 1, np.int64)
    np.add.at(first, e[:, 0] + 1, 1)
    first = np.cumsum(first)
    seeds = np.zeros(6, np.int64)
    if n:
        cand = np.flatnonzero(on_hull)
        for a in range(3):
            seeds[2 * a] = cand[np.argmin(V[cand, a])]
            seeds[2 * a + 1] = cand[np.argmax(V[cand, a])]
    return first, e[:, 1].astype(np.int64), seeds
