"""Planning speed on a workcell: collision checks, edge validation, roadmap queries, the whole task.

Usage: python scripts/bench_planning.py [--workcell ur5_table] [--milestones 200] [--queries 30]
       [--edges 30] [--seed 0]

Prints (medians; quote them with `uptime`, the machine is shared):
  exact state checks/s (Robot.in_collision), per-edge cost of the plain dense check (every 0.5 deg
  state exact) versus CollisionChecker.edge_free (spheres + motion bounds + exact fallback), the same
  as "dense-equivalent states/s"; roadmap build, save and load times; query time on the stored
  roadmap; the whole pick-and-place plan time with the roadmap.
"""

import argparse
import statistics
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
from ompl import util as ou

from pickplace.geometry import make_T, rpy_to_R
from pickplace.planning.collision import CollisionChecker, interpolate_edge
from pickplace.planning.roadmap import Roadmap, RoadmapOptions, build_roadmap
from pickplace.planning.task import ObjectPose, plan_pick_place
from pickplace.workcell import load_workcell

STEP = np.radians(0.5)


def free_q(robot, rng):
    while True:
        q = robot.random_q(rng)
        if not robot.in_collision(q):
            return q


def main() -> None:
    warnings.filterwarnings("ignore")
    ou.setLogLevel(ou.LOG_WARN)
    ap = argparse.ArgumentParser()
    ap.add_argument("--workcell", default="ur5_table")
    ap.add_argument("--milestones", type=int, default=200)
    ap.add_argument("--queries", type=int, default=30)
    ap.add_argument("--edges", type=int, default=30)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    wc = load_workcell(a.workcell)
    r = wc.robot
    rng = np.random.default_rng(a.seed)
    Q = [r.random_q(rng) for _ in range(2000)]
    t = time.perf_counter()
    for q in Q:
        r.in_collision(q)
    print(f"exact state check: {len(Q) / (time.perf_counter() - t):,.0f} checks/s")
    ch = CollisionChecker(r)
    dense_t, fast_t, n_states = [], [], 0
    for _ in range(a.edges):
        q0 = free_q(r, rng)
        q1 = q0 + 0.4 * (free_q(r, rng) - q0)
        S = interpolate_edge(q0, q1, STEP)
        t = time.perf_counter()
        for q in S:
            if r.in_collision(q):
                break
        dense_t.append(time.perf_counter() - t)
        t = time.perf_counter()
        ch.edge_free(q0, q1, STEP)
        fast_t.append(time.perf_counter() - t)
        n_states += len(S)
    md, mf = statistics.median(dense_t), statistics.median(fast_t)
    print(
        f"edge validation at 0.5 deg ({a.edges} edges, {n_states / a.edges:.0f} states each on average): "
        f"plain dense exact {1000 * md:.2f} ms/edge, edge_free {1000 * mf:.2f} ms/edge "
        f"(x{md / mf:.1f}); dense-equivalent {n_states / sum(fast_t):,.0f} states/s vs "
        f"{n_states / sum(dense_t):,.0f}"
    )
    t = time.perf_counter()
    rm = build_roadmap(wc, milestones=a.milestones, options=RoadmapOptions(seed=a.seed))
    build_s = time.perf_counter() - t
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "rm.npz"
        t = time.perf_counter()
        rm.save(p)
        save_s = time.perf_counter() - t
        t = time.perf_counter()
        rm = Roadmap.load(p, wc)
        load_s = time.perf_counter() - t
    st = rm.stats()
    print(
        f"roadmap: {st['vertices']} milestones, {st['edges']} edges ({st['edges_valid']} free) built in "
        f"{build_s:.2f} s; save {1000 * save_s:.1f} ms, load {1000 * load_s:.1f} ms"
    )
    pairs = [(free_q(r, rng), free_q(r, rng)) for _ in range(a.queries)]
    for label, o in (
        ("direct edge first + shortcut", RoadmapOptions(seed=a.seed)),
        ("graph path only", RoadmapOptions(seed=a.seed, try_direct=False, shortcut=False)),
    ):
        rm.options = o
        qt, ok, lens = [], 0, []
        for q0, q1 in pairs:
            t = time.perf_counter()
            res = rm.query(q0, q1)
            qt.append(time.perf_counter() - t)
            ok += res.valid
            lens.append(res.length_rad)
        print(
            f"roadmap query ({label}; dense final check included): median "
            f"{1000 * statistics.median(qt):.1f} ms, "
            f"p95 {1000 * sorted(qt)[int(0.95 * (len(qt) - 1))]:.1f} ms, "
            f"{ok}/{a.queries} valid, median length {statistics.median(lens):.2f} rad"
        )
    rm.options = RoadmapOptions(seed=a.seed)
    if wc.table is not None and wc.objects:
        z = wc.table.z_top
        dets = [
            ObjectPose("red_box", make_T(rpy_to_R([0, 0, 0.3]), [0.45, -0.2, z + 0.02])),
            ObjectPose("green_box", make_T(rpy_to_R([0, 0, -0.5]), [0.52, 0.02, z + 0.025])),
            ObjectPose("blue_can", make_T(np.eye(3), [0.35, -0.32, z + 0.05])),
        ]
        tt = []
        for _ in range(3):
            t = time.perf_counter()
            plan_pick_place(wc, dets, "red_box", "bin_a", planner="prm", roadmap=rm)
            tt.append(time.perf_counter() - t)
        print(f"pick-and-place plan (red_box -> bin_a, stored roadmap): median {statistics.median(tt):.2f} s")


if __name__ == "__main__":
    main()
