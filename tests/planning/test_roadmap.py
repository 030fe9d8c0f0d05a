"""PRM roadmaps: build, save/load round trip, refusal for another robot, revalidation after an
obstacle is added (a blocked stored edge is avoided), every query path densely valid."""

import warnings

import numpy as np
import pytest
from ompl import util as ou

from pickplace.errors import InputError
from pickplace.planning.planners import check_path
from pickplace.planning.roadmap import Roadmap, RoadmapOptions, build_roadmap
from pickplace.workcell import Obstacle, load_workcell

warnings.filterwarnings("ignore")
ou.setLogLevel(ou.LOG_WARN)
STEP = np.radians(0.5)


@pytest.fixture(scope="module")
def built():
    wc = load_workcell()
    rm = build_roadmap(wc, milestones=60, options=RoadmapOptions(k_neighbors=8, lazy=True, seed=2))
    return wc, rm


def test_round_trip(built, tmp_path):
    wc, rm = built
    p = rm.save(tmp_path / "r.npz")
    back = Roadmap.load(p, wc)
    assert np.array_equal(back.vertices, rm.vertices) and np.array_equal(back.edges, rm.edges)
    assert np.array_equal(back.edge_valid, rm.edge_valid)
    assert back.header["workcell_hash"] == wc.hash() and not back.header.get("revalidate")
    assert len(rm.vertices) == 60 and len(rm.edges) > 60


def test_refuses_another_robot(built, tmp_path):
    _, rm = built
    p = rm.save(tmp_path / "r.npz")
    other = load_workcell("lab6r_bench")
    with pytest.raises(InputError, match="another robot"):
        Roadmap.load(p, other)


def test_not_a_roadmap(tmp_path):
    p = tmp_path / "x.npz"
    p.write_bytes(b"junk")
    with pytest.raises(InputError):
        Roadmap.load(p, load_workcell())


def test_query_path_is_valid(built):
    wc, rm = built
    r = wc.robot
    rng = np.random.default_rng(4)
    n = 0
    while n < 3:
        a, b = r.random_q(rng), r.random_q(rng)
        if r.in_collision(a) or r.in_collision(b):
            continue
        res = rm.query(a, b)
        if res.solved:
            n += 1
            assert res.valid and check_path(r, res.waypoints, STEP)[0]


def test_added_obstacle_blocks_stored_edge_and_query_avoids_it(tmp_path):
    wc = load_workcell()
    r = wc.robot
    rm = build_roadmap(wc, milestones=80, options=RoadmapOptions(k_neighbors=8, lazy=False, seed=7))
    p = rm.save(tmp_path / "r.npz")
    # the query: two milestones joined by a stored free edge, not directly joinable by a planner-free
    # edge once a sphere sits on that edge's midpoint
    free_e = np.flatnonzero(rm.edge_valid == 1)
    assert len(free_e) > 10
    e = int(free_e[0])
    a, b = rm.edges[e]
    qa, qb = rm.vertices[a], rm.vertices[b]
    q_mid = (qa + qb) / 2
    T = r.fk(q_mid, r.tool_link)
    blocker = Obstacle("blocker", "sphere", (0.05,), T.copy())
    wc.add_obstacle(blocker)
    assert r.in_collision(q_mid)
    back = Roadmap.load(p, wc)
    assert (
        back.header.get("revalidate")
        and back.stats()["edges_uncertain"] == len(back.edges) - back.stats()["edges_blocked"]
    )
    res = back.query(qa, qb)
    assert res.solved and res.valid
    assert check_path(r, res.waypoints, STEP)[0]  # so it does not run through the blocked edge
    assert back.edge_valid[e] in (0, -1)  # never re-used as free
    r.remove_geometry("blocker")
