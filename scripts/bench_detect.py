"""Benchmark of ``pickplace.vision.detect`` on simulated scenes: recall, false positives, pose errors, time.

Presets (``pickplace.sim.scene.scene_preset``, as ``simulate scene --difficulty``):

- ``easy``: one instance per object at random poses on the table, apart, 0.8-1.2 m from the camera,
  sensor noise sigma 2 grey levels, distractor boxes of other colours, the arm at home; with
  ``--drop P`` every object is left out with probability P (at least one stays), so absent objects
  are exercised (today's default scenes; ``--no-robot`` gives them byte for byte).
- ``cluttered``: one object three times, the others once or twice, 40 % placed touching another, the
  gripper over an object in half the scenes, a light gradient and a spot.
- ``hard``: more of all of that.

Each object's *visible fraction* (the ground truth's, per camera) is its pixels in the image over its
pixels when rendered alone; recall counts the instances at least ``--min-visible`` visible (default
0.6) in both images (one outside an image counts as not visible). Detections are matched to
ground-truth instances of the same name (nearest first,
within 25 mm); a detection matching none is a false positive.

Usage::

    python scripts/bench_detect.py --preset cluttered --seeds 50 [--first-seed 1000] [--out b.json]
    python scripts/bench_detect.py --preset easy --seeds 50 --drop 0.25 [--no-robot]

Prints per object: recall, false positives, position / rotation error (median, p95, max; a cylinder's
rotation as its axis' angle), and the detection time per stereo pair (median wall and CPU on one core:
``cv2.setNumThreads(1)``; set ``OMP_NUM_THREADS=1`` too); with ``--repeat N`` each pair is detected N
times and its fastest run counts (the detector's own time with warm caches, without the renderer's
between pairs). ``--scale`` renders a scaled rig (0.5: 640x360).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import cv2
import numpy as np

from pickplace.geometry import rotation_error_deg, translation_error
from pickplace.sim.common import scaled_rig
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import (
    SceneSimOptions,
    place_robot_and_light,
    render_scene,
    sample_scene,
    scene_preset,
    visible_fractions,
)
from pickplace.vision.detect import DetectOptions, Detector
from pickplace.workcell import load_workcell

MATCH_M = 0.025


def axis_error_deg(T1: np.ndarray, T2: np.ndarray) -> float:
    """Angle between the z axes (a cylinder's rotation about its axis is arbitrary)."""
    c = float(np.clip(T1[:3, 2] @ T2[:3, 2], -1.0, 1.0))
    return float(np.degrees(np.arccos(c)))


def run(
    seeds: int,
    preset: str = "easy",
    first_seed: int = 0,
    drop: float = 0.25,
    distractors: int = 2,
    noise: float = 2.0,
    workcell: str = "ur5_table",
    scale: float = 1.0,
    min_visible: float = 0.6,
    options: DetectOptions | None = None,
    verbose: bool = False,
    robot: bool = True,
    blur: float = 0.0,
    vignetting: float = 0.0,
    eye_scale: float = 1.0,
    repeat: int = 1,
) -> dict:
    """Detect in ``seeds`` rendered scenes and compare with the ground truth (see the module doc)."""
    cv2.setNumThreads(1)
    wc = load_workcell(workcell, check_home=False)
    if eye_scale != 1.0:
        # move the camera along its viewing ray towards (or away from) the table region's centre
        c = np.array([np.mean(wc.table.x_range), np.mean(wc.table.y_range), wc.table.z_top])
        T = wc.T_base_cam.copy()
        T[:3, 3] = c + eye_scale * (T[:3, 3] - c)
        wc.T_base_cam = T
    rig = scaled_rig(wc.stereo, scale)
    render = RenderOptions(noise_sigma=noise, blur_sigma=blur, vignetting=vignetting)
    rends = (Renderer(rig.left, render.supersample), Renderer(rig.right, render.supersample))
    det = Detector(rig, wc.T_base_cam, wc, options=options)
    names = [o.name for o in wc.objects]
    rec = {
        n: {
            "present": 0,
            "visible": 0,
            "found": 0,
            "found_hidden": 0,
            "false": 0,
            "pos_mm": [],
            "rot_deg": [],
        }
        for n in names
    }
    times, cpu, misses = [], [], []
    for k in range(seeds):
        seed = first_seed + k
        rng = np.random.default_rng([seed, 7])
        keep = None
        if preset == "easy" and drop > 0:
            keep = tuple(n for n in names if rng.uniform() >= drop) or (names[int(rng.integers(len(names)))],)
        fields = scene_preset(preset)
        fields.pop("n_distractors", None)  # --distractors decides
        opt = SceneSimOptions(
            render=render, objects=keep, n_distractors=distractors, draw_robot=robot, **fields
        )
        srng = np.random.default_rng(seed)
        scene = sample_scene(wc, srng, opt)
        scene = place_robot_and_light(wc, scene, opt, srng, wc.T_base_cam)
        (left, ids_l), (right, ids_r) = render_scene(wc, scene, rig, rends, render, [seed], return_ids=True)
        fr = visible_fractions(wc, scene, rig, rends, (ids_l, ids_r), render)
        # an object outside an image has fraction 1.0 there (nothing to hide): it is not seen in stereo
        seen = [min(int((ids_l == k + 1).sum()), int((ids_r == k + 1).sum())) for k in range(len(fr))]
        vis = [min(f) if n > 0 else 0.0 for f, n in zip(fr, seen, strict=True)]
        t0, c0 = time.perf_counter(), time.process_time()
        dets = det.detect(left, right)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        for _ in range(repeat - 1):  # the pair's fastest of `repeat` runs (warm caches)
            t0, c0 = time.perf_counter(), time.process_time()
            det.detect(left, right)
            times[-1] = min(times[-1], time.perf_counter() - t0)
            cpu[-1] = min(cpu[-1], time.process_time() - c0)
        found = [d for d in dets if d.found]
        used: set[int] = set()
        pairs = sorted(
            (translation_error(d.T_base_obj, p.T_base_obj), i, j)
            for i, d in enumerate(found)
            for j, p in enumerate(scene.objects)
            if p.name == d.name
        )
        match: dict[int, int] = {}
        for dist, i, j in pairs:
            if dist < MATCH_M and i not in match and j not in used:
                match[i] = j
                used.add(j)
        for j, p in enumerate(scene.objects):
            r = rec[p.name]
            r["present"] += 1
            if vis[j] >= min_visible:
                r["visible"] += 1
                if j in used:
                    r["found"] += 1
                else:
                    misses.append((seed, p.name, f"visible {vis[j]:.2f}", det_reason(dets, det, p.name)))
            elif j in used:
                r["found_hidden"] += 1
        for i, d in enumerate(found):
            r = rec[d.name]
            if i not in match:
                r["false"] += 1
                misses.append((seed, d.name, "FALSE POSITIVE", f"score {d.score:.2f}: {d.reason}"))
                continue
            T = scene.objects[match[i]].T_base_obj
            r["pos_mm"].append(1000 * translation_error(d.T_base_obj, T))
            sym = d.symmetric_axis == "z" and d.symmetry_deg == 0.0
            r["rot_deg"].append(
                axis_error_deg(d.T_base_obj, T) if sym else rotation_error_deg(d.T_base_obj, T)
            )
        if verbose:
            print(
                f"seed {seed}: {1000 * times[-1]:.0f} ms, {len(found)} found / {len(scene.objects)} placed "
                f"(visible {', '.join(f'{v:.2f}' for v in vis)})",
                flush=True,
            )

    def stats(v: list[float]) -> dict:
        a = np.asarray(v, float)
        if a.size == 0:
            return {}
        return {"median": float(np.median(a)), "p95": float(np.percentile(a, 95)), "max": float(a.max())}

    allpos = [x for r in rec.values() for x in r["pos_mm"]]
    allrot = [x for r in rec.values() for x in r["rot_deg"]]
    vis_total = sum(r["visible"] for r in rec.values())
    out = {
        "preset": preset,
        "seeds": seeds,
        "first_seed": first_seed,
        "drop": drop if preset == "easy" else None,
        "robot": robot,
        "distractors": distractors,
        "noise_sigma": noise,
        "scale": scale,
        "blur_sigma": blur,
        "vignetting": vignetting,
        "eye_scale": eye_scale,
        "min_visible": min_visible,
        "repeat": repeat,
        "load_avg": os.getloadavg(),
        "time_ms": {
            "wall_median": 1000 * float(np.median(times)),
            "cpu_median": 1000 * float(np.median(cpu)),
            "wall_p95": 1000 * float(np.percentile(times, 95)),
        },
        "recall": sum(r["found"] for r in rec.values()) / vis_total if vis_total else None,
        "false_positives": sum(r["false"] for r in rec.values()),
        "pos_mm": stats(allpos),
        "rot_deg": stats(allrot),
        "objects": {},
        "misses": misses,
    }
    for n, r in rec.items():
        out["objects"][n] = {
            "present": r["present"],
            "visible": r["visible"],
            "found": r["found"],
            "found_less_visible": r["found_hidden"],
            "false_positives": r["false"],
            "recall": r["found"] / r["visible"] if r["visible"] else None,
            "pos_mm": stats(r["pos_mm"]),
            "rot_deg": stats(r["rot_deg"]),
        }
    return out


def det_reason(dets: list, det: Detector, name: str) -> str:
    """Why an object instance was missed: the object's not-found reason, or its first rejected candidate."""
    for d in dets:
        if d.name == name and not d.found:
            return d.reason
    rej = [d.reason for d in getattr(det, "rejected", []) if d.name == name]  # main's detector has none
    return rej[0] if rej else "no candidate"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", choices=("easy", "cluttered", "hard"), default="easy")
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument(
        "--drop", type=float, default=0.25, help="easy preset: probability of leaving an object out"
    )
    ap.add_argument("--distractors", type=int, default=2)
    ap.add_argument("--no-robot", action="store_true", help="leave the arm out of the images")
    ap.add_argument("--noise", type=float, default=2.0, help="sensor noise sigma (grey levels)")
    ap.add_argument("--scale", type=float, default=1.0, help="render a scaled rig (0.5: 640x360)")
    ap.add_argument("--blur", type=float, default=0.0, help="Gaussian blur sigma (px)")
    ap.add_argument("--vignetting", type=float, default=0.0, help="relative darkening at the corners")
    ap.add_argument(
        "--eye-scale",
        type=float,
        default=1.0,
        help="scale the camera's distance to the table centre (0.75: objects ~0.8 m away)",
    )
    ap.add_argument("--min-visible", type=float, default=0.6, help="recall counts instances this visible")
    ap.add_argument(
        "--repeat",
        type=int,
        default=1,
        help="detect each pair this many times and take its fastest (the detector's own time, warm)",
    )
    ap.add_argument("--workcell", default="ur5_table")
    ap.add_argument("--out", help="write the numbers as JSON")
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args(argv)
    res = run(
        a.seeds,
        a.preset,
        a.first_seed,
        a.drop,
        a.distractors,
        a.noise,
        a.workcell,
        a.scale,
        a.min_visible,
        verbose=a.verbose,
        robot=not a.no_robot,
        blur=a.blur,
        vignetting=a.vignetting,
        eye_scale=a.eye_scale,
        repeat=max(1, a.repeat),
    )
    print(
        f"{a.preset}: {a.seeds} scenes from seed {a.first_seed}, {a.distractors} distractors, "
        f"noise {a.noise}, "
        f"scale {a.scale}; load average {res['load_avg'][0]:.1f}"
    )
    print(
        f"time per stereo pair{f' (fastest of {a.repeat})' if a.repeat > 1 else ''}: median "
        f"{res['time_ms']['wall_median']:.1f} ms wall "
        f"({res['time_ms']['cpu_median']:.1f} ms CPU), p95 {res['time_ms']['wall_p95']:.1f} ms"
    )
    p, r = res["pos_mm"], res["rot_deg"]
    print(
        f"all: recall {res['recall']:.3f} (>= {a.min_visible:.0%} visible), false positives "
        f"{res['false_positives']}"
        + (
            f", pos mm median {p['median']:.2f} p95 {p['p95']:.2f}, rot deg median {r['median']:.2f}"
            if p
            else ""
        )
    )
    for n, o in res["objects"].items():
        p, r = o["pos_mm"], o["rot_deg"]
        line = (
            f"{n:10s} found {o['found']}/{o['visible']} visible ({o['present']} placed, "
            f"{o['found_less_visible']} less visible found), false {o['false_positives']}"
        )
        if p:
            line += (
                f" | pos mm med {p['median']:.2f} p95 {p['p95']:.2f} max {p['max']:.2f}"
                f" | rot deg med {r['median']:.2f} p95 {r['p95']:.2f} max {r['max']:.2f}"
            )
        print(line)
    for m in res["misses"]:
        print("  miss:", *m)
    if a.out:
        with open(a.out, "w") as f:
            json.dump(res, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
