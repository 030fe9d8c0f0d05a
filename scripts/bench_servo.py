"""Benchmark of the visual-servoing loop (``pickplace.servo``) in the default workcell.

For each seed: a scene of the workcell's objects (``pickplace.sim.scene.sample_scene``), a target
(the objects in turn), a random start above the table (``sample_start``: tool 15-35 cm above the
table top, pointing down within 15 deg, any turn, its board seen by both cameras and not hiding the
target), and two runs from it: the measurer with the true ``T_base_cam`` and with one off by
``--calib-error-mm`` / ``--calib-error-deg`` (seeded random directions). The images are rendered at
the rig's size times ``--image-scale`` (1280x720 at 1), supersample 2, noise sigma 2. ``--table-from
calibration`` measures the target on the table through ``T_base_cam`` (the detector's own way) instead
of through the tool's board and the joints (``tool``, the default).

Usage::

    python scripts/bench_servo.py --seeds 20 [--law p] [--image-scale 1.0] [--table-from tool]
        [--out bench_servo.json]

Prints, per condition: runs converged (measured error within the tolerance), runs whose true final
error is within it, runs that never saw their target, median steps, loop rate (controller only:
measurement + law + IK + collision check, and with the rendering; by wall clock and by CPU time, one
process, cv2.setNumThreads(1)), true final error (median, p95, max) and the open-loop error (measure the
target once, go there by IK: median, min).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import cv2
import numpy as np

from pickplace.servo import (
    ServoOptions,
    ServoWorld,
    StereoMeasurer,
    parse_gains,
    perturb_transform,
    run_servo,
    sample_start,
    servo_marker,
)
from pickplace.workcell import load_workcell


def run(args: argparse.Namespace) -> dict:
    wc = load_workcell(args.workcell)
    names = [o.name for o in wc.objects]
    marker = servo_marker()
    opt = ServoOptions(law=args.law, gains=parse_gains(args.gains or "", args.law), tol_m=args.tol_mm / 1000)
    runs = []
    for seed in range(args.seeds):
        world = ServoWorld(wc, marker, seed=seed, image_scale=args.image_scale)
        target = names[seed % len(names)]
        rng = np.random.default_rng([seed, 18])
        q0 = sample_start(world, rng, target=target)
        T_bad = perturb_transform(
            wc.T_base_cam, args.calib_error_mm / 1000, np.radians(args.calib_error_deg), rng
        )
        for cond, T in (("true", wc.T_base_cam), ("injected", T_bad)):
            meas = StereoMeasurer(world.rig, T, wc, target, marker, table_from=args.table_from)
            t0 = time.perf_counter()
            res = run_servo(wc, world.images, meas, q0, opt, world.T_base_obj(target))
            rec = {
                "seed": seed,
                "condition": cond,
                "target": target,
                "wall_s": round(time.perf_counter() - t0, 2),
                **res.summary(),
            }
            runs.append(rec)
            print(
                f"seed {seed:2d} {target:9s} {cond:8s} {rec['reason']:9s} steps {rec['steps']:3d} "
                f"measured {rec['final_error_mm']} mm true {rec['final_true_error_mm']} mm "
                f"open-loop {rec['open_loop_error_mm']} mm  {rec['loop_rate_hz']:.1f} Hz "
                f"({rec['step_rate_with_render_hz']:.2f} Hz with render; CPU {rec['loop_rate_cpu_hz']:.1f} / "
                f"{rec['step_rate_with_render_cpu_hz']:.2f} Hz)",
                flush=True,
            )
    return {"runs": runs, "summary": summarize(runs, args.tol_mm)}


def summarize(runs: list[dict], tol_mm: float) -> dict:
    out = {}
    for cond in ("true", "injected"):
        rs = [r for r in runs if r["condition"] == cond]

        def col(k, rs=rs):
            return np.array([np.nan if r[k] is None else r[k] for r in rs], float)

        conv = [r for r in rs if r["converged"]]
        true_err = col("final_true_error_mm")
        ol = col("open_loop_error_mm")
        out[cond] = {
            "runs": len(rs),
            "converged": len(conv),
            "true_error_within_tol": int(np.sum(true_err <= tol_mm)),
            "target_never_seen": sum(r["grasp"] == "" for r in rs),
            "median_steps": float(np.median([r["steps"] for r in conv])) if conv else None,
            "loop_rate_hz_median": float(np.nanmedian(col("loop_rate_hz"))),
            "step_rate_with_render_hz_median": float(np.nanmedian(col("step_rate_with_render_hz"))),
            "loop_rate_cpu_hz_median": float(np.nanmedian(col("loop_rate_cpu_hz"))),
            "step_rate_with_render_cpu_hz_median": float(np.nanmedian(col("step_rate_with_render_cpu_hz"))),
            "final_true_error_mm": {
                "median": float(np.nanmedian(true_err)),
                "p95": float(np.nanpercentile(true_err, 95)),
                "max": float(np.nanmax(true_err)),
            },
            "final_measured_error_mm_median": float(np.nanmedian(col("final_error_mm"))),
            "open_loop_error_mm": {
                "median": float(np.nanmedian(ol)),
                "min": float(np.nanmin(ol)),
                "at_least_4mm": int(np.sum(ol >= 4.0)),
            },
            "by_target_true_error_mm_median": {
                t: float(np.nanmedian([r["final_true_error_mm"] or np.nan for r in rs if r["target"] == t]))
                for t in sorted({r["target"] for r in rs})
            },
        }
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--workcell", default="ur5_table")
    p.add_argument("--seeds", type=int, default=20)
    p.add_argument("--law", default="p")
    p.add_argument("--gains", default=None)
    p.add_argument("--tol-mm", type=float, default=1.0)
    p.add_argument("--calib-error-mm", type=float, default=5.0)
    p.add_argument("--calib-error-deg", type=float, default=0.5)
    p.add_argument("--image-scale", type=float, default=1.0)
    p.add_argument("--table-from", default="tool", choices=("tool", "calibration"))
    p.add_argument("--out", default=None, help="JSON with every run and the summary")
    args = p.parse_args()
    cv2.setNumThreads(1)
    res = run(args)
    print(json.dumps(res["summary"], indent=2))
    if args.out:
        with open(args.out, "w") as f:
            json.dump(res, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
