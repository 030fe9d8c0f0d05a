"""Collision-check speed of a workcell: checks per second at random configurations.

Usage: python scripts/bench_collision.py [WORKCELL] [--n 5000] [--seed 0]
"""

import argparse
import statistics
import time

import numpy as np

from pickplace.workcell import load_workcell


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("workcell", nargs="?", default="ur5_table")
    ap.add_argument("--n", type=int, default=5000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    wc = load_workcell(a.workcell)
    r = wc.robot
    rng = np.random.default_rng(a.seed)
    qs = [r.random_q(rng) for _ in range(a.n)]
    rates, free = [], 0
    for _ in range(a.repeats):
        t = time.perf_counter()
        free = sum(not r.in_collision(q) for q in qs)
        rates.append(a.n / (time.perf_counter() - t))
    print(
        f"{wc.name}: {len(r.collision_model.collisionPairs)} pairs, {free / a.n:.1%} of random "
        f"configurations free; median {statistics.median(rates):,.0f} checks/s "
        f"({1e6 / statistics.median(rates):.1f} us/check) over {a.repeats} x {a.n}"
    )


if __name__ == "__main__":
    main()
