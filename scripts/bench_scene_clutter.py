"""Visible fractions of the objects in simulated scenes of a difficulty preset (not a test).

For seeds 0..N-1: ``simulate scene --difficulty D`` (no distractors unless the preset adds them), then
the distribution of every object's visible fraction (left and right images pooled): quantiles, a
histogram, the share at least 60 % visible (what the detection target counts), the objects per scene,
the scenes with the gripper over an object, and the seconds per scene.

    python scripts/bench_scene_clutter.py [--difficulty cluttered] [--seeds 50] [--scale 0.5]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from pickplace.io import read_yaml
from pickplace.stages import simulate_scene_stage


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--difficulty", default="cluttered", choices=("easy", "cluttered", "hard"))
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--scale", type=float, default=0.5)
    a = ap.parse_args()
    fr, n_obj, over, secs, multi = [], [], 0, [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(a.seeds):
            t0 = time.perf_counter()
            out = Path(tmp) / f"s{seed}"
            simulate_scene_stage(out, "ur5_table", seed, difficulty=a.difficulty, image_scale=a.scale)
            secs.append(time.perf_counter() - t0)
            gt = read_yaml(out / "ground_truth.yaml")
            objs = gt["objects"]
            n_obj.append(len(objs))
            multi += any(o["instance"] > 0 for o in objs)
            over += gt["robot"]["over"] is not None
            fr += [f for o in objs for f in o["visible_fraction"]]
    f = np.array(fr)
    q = np.quantile(f, [0.05, 0.25, 0.5, 0.75, 0.95])
    edges = [0.0, 0.2, 0.4, 0.6, 0.8, 0.95, 1.0001]
    hist, _ = np.histogram(f, edges)
    print(f"difficulty {a.difficulty}, {a.seeds} seeds, image scale {a.scale}")
    print(
        f"objects per scene: median {statistics.median(n_obj)} (min {min(n_obj)}, max {max(n_obj)}); "
        f"scenes with several instances of an object {multi}/{a.seeds}; gripper over an object "
        f"{over}/{a.seeds}"
    )
    print(
        f"visible fraction (left and right pooled, n={f.size}): p5 {q[0]:.3f}, p25 {q[1]:.3f}, "
        f"median {q[2]:.3f}, p75 {q[3]:.3f}, p95 {q[4]:.3f}; >= 0.6: {np.mean(f >= 0.6):.1%}; "
        f"< 0.2: {np.mean(f < 0.2):.1%}"
    )
    print(
        "| fraction | "
        + " | ".join(
            f"[{lo:.2f}, {min(hi, 1):.2f}{']' if hi > 1 else ')'}"
            for lo, hi in zip(edges, edges[1:], strict=False)
        )
        + " |"
    )
    print("|---" * (len(hist) + 1) + "|")
    print("| share | " + " | ".join(f"{h / f.size:.1%}" for h in hist) + " |")
    print(f"seconds per scene: median {statistics.median(secs):.2f}")


if __name__ == "__main__":
    main()
