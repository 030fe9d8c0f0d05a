"""Triangulation speed: pickplace.calibration.triangulate vs the cv2.correctMatches path.

Usage: python scripts/bench_triangulate.py [--reps 7]
Prints the median time per call for N = 54 (one chessboard), 1000 and 10000 points, with the optimal
correction by Lindstrom's niter2 (default) and by cv2.correctMatches, and without correction.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from pickplace.calibration.triangulate import triangulate  # noqa: E402
from stereo_synth import ur5_like_rig  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=7)
    args = ap.parse_args()
    rig = ur5_like_rig()
    rng = np.random.default_rng(0)
    print(f"load average {os.getloadavg()[0]:.1f} (cores: {os.cpu_count()})")
    print(f"{'N':>6} {'niter2 ms':>10} {'opencv ms':>10} {'none ms':>9} {'ratio':>6}")
    for n in (54, 1000, 10000):
        X = np.column_stack([rng.uniform(-0.5, 0.5, n), rng.uniform(-0.3, 0.3, n), rng.uniform(0.6, 2, n)])
        ul, ur = rig.project(X)
        ul += rng.normal(0, 0.3, ul.shape)
        ur += rng.normal(0, 0.3, ur.shape)
        res = {}
        for label, kw in (("niter2", {}), ("opencv", {"method": "opencv"}), ("none", {"correct": False})):
            ts = []
            for _ in range(args.reps):
                t = time.perf_counter()
                triangulate(rig, ul, ur, **kw)
                ts.append(time.perf_counter() - t)
            res[label] = float(np.median(ts)) * 1e3
        print(
            f"{n:>6} {res['niter2']:>10.3f} {res['opencv']:>10.3f} {res['none']:>9.3f} "
            f"{res['opencv'] / res['niter2']:>6.1f}"
        )


if __name__ == "__main__":
    main()
