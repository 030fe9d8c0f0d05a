"""Benchmark: render one 1280x720 stereo pair of a scene of the default workcell, single core.

Usage: python scripts/bench_render.py [--repeats 7] [--workcell ur5_table] [--supersample 2]
                                     [--robot] [--difficulty easy|cluttered|hard]
Prints the median (and min/max) time per stereo pair, split into the parts of one image. The camera
maps (built once per camera, cached in the Renderer) are timed separately. ``--robot``: the arm and the
gripper drawn too (at home, or hovering over an object as the preset says).
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_v] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from pickplace.sim.render import Renderer, RenderOptions  # noqa: E402
from pickplace.sim.scene import (  # noqa: E402
    SceneSimOptions,
    place_robot_and_light,
    render_scene,
    sample_scene,
    scene_preset,
)
from pickplace.workcell import load_workcell  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--workcell", default="ur5_table")
    ap.add_argument("--supersample", type=int, default=2)
    ap.add_argument("--distractors", type=int, default=3)
    ap.add_argument("--robot", action="store_true", help="draw the arm and the gripper")
    ap.add_argument("--difficulty", default="easy", choices=("easy", "cluttered", "hard"))
    args = ap.parse_args()
    cv2.setNumThreads(1)
    wc = load_workcell(args.workcell)
    rig = wc.stereo
    t0 = time.perf_counter()
    rends = (Renderer(rig.left, args.supersample), Renderer(rig.right, args.supersample))
    t_maps = time.perf_counter() - t0
    opt = RenderOptions(supersample=args.supersample)
    times, cpu = [], []
    for k in range(args.repeats):
        preset = scene_preset(args.difficulty)
        preset.pop("n_distractors", None)
        so = SceneSimOptions(n_distractors=args.distractors, draw_robot=args.robot, **preset)
        rng = np.random.default_rng(k)
        scene = place_robot_and_light(wc, sample_scene(wc, rng, so), so, rng, wc.T_base_cam)
        t0, c0 = time.perf_counter(), time.process_time()
        render_scene(wc, scene, rig, rends, opt, [k])
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    w, h = rig.image_size
    print(
        f"workcell {wc.name}: {w}x{h} stereo pair, supersample {args.supersample}, "
        f"{len(wc.objects)} objects + {args.distractors} distractors, {len(wc.obstacles)} obstacles, "
        f"difficulty {args.difficulty}, robot {'drawn' if args.robot else 'not drawn'}"
    )
    print(f"camera maps (once per camera, cached): {t_maps:.3f} s for both")
    print(
        f"render one stereo pair: median {statistics.median(times):.3f} s "
        f"(min {min(times):.3f}, max {max(times):.3f}, n={len(times)}); CPU time median "
        f"{statistics.median(cpu):.3f} s; target < 0.5 s"
    )
    print(f"load: {os.getloadavg()[0]:.2f} (1-min average), cv2 threads {cv2.getNumThreads()}")


if __name__ == "__main__":
    main()
