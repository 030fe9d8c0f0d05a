"""Benchmark of ``pickplace.vision.detect`` on simulated scenes (accuracy, absent objects, speed).

Each seed renders one 1280x720 stereo pair of the default workcell (``pickplace.sim.scene``: objects at
random poses on the table, 0.8-1.2 m from the camera, sensor noise sigma 2 grey levels, distractor boxes
of other colours). With ``--drop P`` every object is left out of a scene with probability P (at least
one object stays), so absent objects are exercised: none may be reported found.

Usage::

    python scripts/bench_detect.py --seeds 50 [--drop 0.25] [--distractors 2] [--out bench_detect.json]

Prints per object: found rate (present), false detections (absent), position / rotation error
(median, p95, max), and the detection time per stereo pair (median, one core: cv2.setNumThreads(1)).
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
from pickplace.sim.render import Renderer, RenderOptions
from pickplace.sim.scene import SceneSimOptions, render_scene, sample_scene
from pickplace.vision.detect import DetectOptions, Detector
from pickplace.workcell import load_workcell


def axis_error_deg(T1: np.ndarray, T2: np.ndarray) -> float:
    """Angle between the z axes (a cylinder's rotation about its axis is arbitrary)."""
    c = float(np.clip(T1[:3, 2] @ T2[:3, 2], -1.0, 1.0))
    return float(np.degrees(np.arccos(c)))


def run(
    seeds: int,
    drop: float,
    distractors: int,
    noise: float,
    workcell: str,
    first_seed: int = 0,
    options: DetectOptions | None = None,
    verbose: bool = False,
    blur: float = 0.0,
    vignetting: float = 0.0,
    eye_scale: float = 1.0,
) -> dict:
    cv2.setNumThreads(1)
    wc = load_workcell(workcell)
    rig = wc.stereo
    if eye_scale != 1.0:
        # move the camera along its viewing ray towards (or away from) the table region's centre
        c = np.array([np.mean(wc.table.x_range), np.mean(wc.table.y_range), wc.table.z_top])
        T = wc.T_base_cam.copy()
        T[:3, 3] = c + eye_scale * (T[:3, 3] - c)
        wc.T_base_cam = T
    render = RenderOptions(noise_sigma=noise, blur_sigma=blur, vignetting=vignetting)
    rends = (Renderer(rig.left, render.supersample), Renderer(rig.right, render.supersample))
    det = Detector(rig, wc.T_base_cam, wc, options=options)
    names = [o.name for o in wc.objects]
    rec: dict = {
        n: {"present": 0, "found": 0, "false": 0, "pos_mm": [], "rot_deg": [], "dist_m": []} for n in names
    }
    times, cpu = [], []
    misses = []
    for k in range(seeds):
        seed = first_seed + k
        rng = np.random.default_rng([seed, 7])
        keep = tuple(n for n in names if rng.uniform() >= drop) or (names[int(rng.integers(len(names)))],)
        opt = SceneSimOptions(render=render, objects=keep, n_distractors=distractors)
        scene = sample_scene(wc, np.random.default_rng(seed), opt)
        left, right = render_scene(wc, scene, rig, rends, render, [seed])
        t0, c0 = time.perf_counter(), time.process_time()
        dets = det.detect(left, right)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        truth = {p.name: p.T_base_obj for p in scene.objects}
        for d in dets:
            r = rec[d.name]
            if d.name in truth:
                r["present"] += 1
                if d.found:
                    r["found"] += 1
                    T = truth[d.name]
                    r["pos_mm"].append(1000 * translation_error(d.T_base_obj, T))
                    r["rot_deg"].append(
                        axis_error_deg(d.T_base_obj, T)
                        if d.symmetric_axis == "z" and d.symmetry_deg == 0.0
                        else rotation_error_deg(d.T_base_obj, T)
                    )
                    r["dist_m"].append(float(np.linalg.norm(d.T_cam_obj[:3, 3])))
                else:
                    misses.append((seed, d.name, d.reason))
            elif d.found:
                r["false"] += 1
                misses.append((seed, d.name, "FALSE DETECTION: " + d.reason))
        if verbose:
            print(
                f"seed {seed}: {1000 * times[-1]:.0f} ms, "
                + ", ".join(f"{d.name}:{'found' if d.found else '-'}" for d in dets),
                flush=True,
            )

    def stats(v: list[float]) -> dict:
        a = np.asarray(v, float)
        if a.size == 0:
            return {}
        return {"median": float(np.median(a)), "p95": float(np.percentile(a, 95)), "max": float(a.max())}

    out = {
        "seeds": seeds,
        "first_seed": first_seed,
        "drop": drop,
        "distractors": distractors,
        "noise_sigma": noise,
        "blur_sigma": blur,
        "vignetting": vignetting,
        "eye_scale": eye_scale,
        "load_avg": os.getloadavg(),
        "time_ms": {
            "wall_median": 1000 * float(np.median(times)),
            "cpu_median": 1000 * float(np.median(cpu)),
            "wall_p95": 1000 * float(np.percentile(times, 95)),
        },
        "objects": {},
        "misses": misses,
    }
    for n, r in rec.items():
        out["objects"][n] = {
            "present": r["present"],
            "found": r["found"],
            "false_detections": r["false"],
            "found_rate": r["found"] / r["present"] if r["present"] else None,
            "pos_mm": stats(r["pos_mm"]),
            "rot_deg": stats(r["rot_deg"]),
            "distance_m": stats(r["dist_m"]),
        }
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--drop", type=float, default=0.25, help="probability of leaving an object out")
    ap.add_argument("--distractors", type=int, default=2)
    ap.add_argument("--noise", type=float, default=2.0, help="sensor noise sigma (grey levels)")
    ap.add_argument("--blur", type=float, default=0.0, help="Gaussian blur sigma (px)")
    ap.add_argument("--vignetting", type=float, default=0.0, help="relative darkening at the corners")
    ap.add_argument(
        "--eye-scale",
        type=float,
        default=1.0,
        help="scale the camera's distance to the table centre (0.75: objects ~0.8 m away)",
    )
    ap.add_argument("--workcell", default="ur5_table")
    ap.add_argument("--out", help="write the numbers as JSON")
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args(argv)
    res = run(
        a.seeds,
        a.drop,
        a.distractors,
        a.noise,
        a.workcell,
        a.first_seed,
        verbose=a.verbose,
        blur=a.blur,
        vignetting=a.vignetting,
        eye_scale=a.eye_scale,
    )
    print(
        f"{a.seeds} scenes, drop {a.drop}, {a.distractors} distractors, noise {a.noise}, blur {a.blur}, "
        f"vignetting {a.vignetting}, eye scale {a.eye_scale}; "
        f"load average {res['load_avg'][0]:.1f}"
    )
    print(
        f"time per stereo pair: median {res['time_ms']['wall_median']:.1f} ms wall "
        f"({res['time_ms']['cpu_median']:.1f} ms CPU), p95 {res['time_ms']['wall_p95']:.1f} ms"
    )
    for n, o in res["objects"].items():
        p, r, dd = o["pos_mm"], o["rot_deg"], o["distance_m"]
        line = f"{n:10s} found {o['found']}/{o['present']}, false {o['false_detections']}"
        if p:
            line += (
                f" | pos mm med {p['median']:.2f} p95 {p['p95']:.2f} max {p['max']:.2f}"
                f" | rot deg med {r['median']:.2f} p95 {r['p95']:.2f} max {r['max']:.2f}"
                f" | dist {dd['median']:.2f} m ({dd['max']:.2f} max)"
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
