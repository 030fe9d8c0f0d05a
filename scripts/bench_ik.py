"""Benchmark the numerical IK (and cross-check it against lab6r's closed form).

For each robot: N random reachable poses = FK of uniformly random configurations within the joint
limits that are free of self-collision (so a collision-free solution exists); the solver runs with its
defaults (collision filter on, random start: no seed, 30 ms CPU-time cap), single-threaded. Wall-clock
times and the calling thread's CPU times are both reported (on a shared machine they differ). A pose
counts as solved when the returned q is within the limits and its FK (recomputed independently here) is
within 0.1 mm and 0.01 deg of the target. Reported: success rate, median / p95 / max time per call.

lab6r agreement: for N poses, every closed-form branch's FK matches the target (max error reported),
the generating configuration is among the in-limit branches, and each numerical solution (collision
filter off) is, to 1e-7 rad, one of the closed-form branches of the pose it reaches (which is within
tolerance of the target); also reported: how many lie within ``--agree-rad`` of a branch of the target
itself (near the elbow-straight and wrist singularities a 0.1 mm pose error allows larger joint
differences, so this is not 100 %).

Usage::

    python scripts/bench_ik.py [--n 1000] [--robots ur5 panda lab6r wc:ur5_table] [--seed 0]
                               [--json out.json]

``wc:NAME`` benchmarks a workcell's robot (its limits, TCP offset, gripper and obstacles: the targets
are then FK of configurations free of collision with the whole cell).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import numpy as np

from pickplace.dh import LAB6R_DH, dh_fk
from pickplace.ik import IKOptions, ik_lab6r, pose_errors, solve_ik
from pickplace.robot import Robot, resolve_robot
from pickplace.workcell import load_workcell


def reachable_targets(r: Robot, n: int, rng: np.random.Generator) -> list[np.ndarray]:
    out = []
    while len(out) < n:
        q = r.random_q(rng)
        if not r.in_collision(q):
            out.append(q)
    return out


def bench_robot(name: str, n: int, seed: int, opts: IKOptions) -> dict:
    # "wc:NAME": the robot of a workcell, with its limits, TCP, gripper and obstacles
    r = load_workcell(name[3:]).robot if name.startswith("wc:") else Robot(resolve_robot(name))
    rng = np.random.default_rng(seed)
    qs = reachable_targets(r, n, rng)
    targets = [r.fk_tool(q) for q in qs]
    times, ok, iters, restarts, reasons = [], 0, [], [], {}
    perr, rerr = [], []
    cpu = []
    for T in targets:
        t, tc = time.perf_counter(), time.thread_time()
        res = solve_ik(r, T, options=opts, rng=rng)
        times.append(time.perf_counter() - t)
        cpu.append(time.thread_time() - tc)
        iters.append(res.iterations)
        restarts.append(res.restarts_used)
        if not res.success:
            reasons[res.reason] = reasons.get(res.reason, 0) + 1
            continue
        pe, re = pose_errors(r, res.q, T)
        perr.append(pe)
        rerr.append(re)
        if pe <= 1e-4 and re <= 0.01 and r.within_limits(res.q) and not r.in_collision(res.q):
            ok += 1
        else:
            reasons["out_of_tolerance"] = reasons.get("out_of_tolerance", 0) + 1
    t_ms = np.array(times) * 1e3
    return {
        "robot": name,
        "n": n,
        "solved": ok / n,
        "median_ms": float(np.median(t_ms)),
        "p95_ms": float(np.percentile(t_ms, 95)),
        "max_ms": float(t_ms.max()),
        "median_cpu_ms": float(np.median(cpu) * 1e3),
        "p95_cpu_ms": float(np.percentile(cpu, 95) * 1e3),
        "median_iters": float(np.median(iters)),
        "mean_restarts": float(np.mean(restarts)),
        "max_pos_err_mm": float(np.max(perr) * 1e3) if perr else None,
        "max_rot_err_deg": float(np.max(rerr)) if rerr else None,
        "failures": reasons,
    }


def bench_lab6r_agreement(n: int, seed: int, opts: IKOptions, agree_rad: float) -> dict:
    r = Robot(resolve_robot("lab6r"))
    rng = np.random.default_rng(seed + 1)
    lo = np.array([row.lower for row in LAB6R_DH])
    hi = np.array([row.upper for row in LAB6R_DH])
    # correctness, not speed: a generous time cap so that machine load does not decide the outcome
    o = IKOptions(**{**opts.to_dict(), "check_collision": False, "time_limit_s": 0.5})
    worst_fk, gen_found, agree, solved, nbranches, worst_dist, is_branch = 0.0, 0, 0, 0, [], 0.0, 0
    t_an = []
    for _ in range(n):
        q = rng.uniform(lo, hi)
        T = r.fk_tool(q)
        t = time.perf_counter()
        an = ik_lab6r(T)
        t_an.append(time.perf_counter() - t)
        nbranches.append(len(an))
        for b in an:
            Tb = dh_fk(LAB6R_DH, b)
            worst_fk = max(worst_fk, float(np.abs(Tb - T).max()))
        if any(np.abs(b - q).max() < 1e-6 for b in an):
            gen_found += 1
        res = solve_ik(r, T, options=o, rng=rng)
        if not res.success:
            continue
        pe, re = pose_errors(r, res.q, T)
        if pe <= 1e-4 and re <= 0.01:
            solved += 1
        d = min(float(np.abs(res.q - b).max()) for b in an) if an else np.inf
        worst_dist = max(worst_dist, d)
        if d <= agree_rad:
            agree += 1
        # exact form of the agreement: the numerical q is a closed-form branch of the pose it reaches
        own = ik_lab6r(r.fk_tool(res.q))
        if any(float(np.abs(res.q - b).max()) < 1e-7 for b in own):
            is_branch += 1
    return {
        "n": n,
        "closed_form_max_fk_err": worst_fk,
        "generator_among_branches": gen_found / n,
        "numerical_solved": solved / n,
        "numerical_within_agree_rad_of_a_target_branch": agree / n,
        "numerical_is_a_branch_of_its_own_pose": is_branch / n,
        "worst_joint_dist_rad": worst_dist,
        "agree_rad": agree_rad,
        "branches_per_pose": {
            int(k): int(v) for k, v in zip(*np.unique(nbranches, return_counts=True), strict=True)
        },
        "closed_form_median_ms": float(np.median(t_an) * 1e3),
    }


def bench_grasps(workcell: str, n: int, seed: int) -> list[dict]:
    """select_grasps / select_places timings on random object poses in the workcell's table region."""
    from pickplace.geometry import make_T, rpy_to_R
    from pickplace.grasp import select_grasps, select_places

    wc = load_workcell(workcell)
    rng = np.random.default_rng(seed + 2)
    t = wc.table
    rows = []
    for obj in wc.objects:
        tg, tp, cg, cp, n_ok, n_place_ok, n_plans = [], [], [], [], 0, 0, []
        for _ in range(n):
            xy = [rng.uniform(*t.x_range), rng.uniform(*t.y_range)]
            T = make_T(rpy_to_R([0, 0, rng.uniform(-np.pi, np.pi)]), [*xy, t.z_top + obj.height / 2])
            t0, c0 = time.perf_counter(), time.thread_time()
            plans = select_grasps(wc, obj, T, wc.home)
            tg.append(time.perf_counter() - t0)
            cg.append(time.thread_time() - c0)
            n_plans.append(len(plans))
            if not plans:
                continue
            n_ok += 1
            place = wc.places[int(rng.integers(len(wc.places)))]
            t0, c0 = time.perf_counter(), time.thread_time()
            pp = select_places(wc, obj, plans[0].grasp, place, plans[0].q_lift)
            tp.append(time.perf_counter() - t0)
            cp.append(time.thread_time() - c0)
            n_place_ok += bool(pp)
        rows.append(
            {
                "object": obj.name,
                "poses": n,
                "with_grasp": n_ok,
                "median_plans": float(np.median(n_plans)),
                "select_grasps_median_ms": float(np.median(tg) * 1e3),
                "select_grasps_median_cpu_ms": float(np.median(cg) * 1e3),
                "select_places_median_ms": float(np.median(tp) * 1e3) if tp else None,
                "select_places_median_cpu_ms": float(np.median(cp) * 1e3) if cp else None,
                "place_found": n_place_ok,
            }
        )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--robots", nargs="+", default=["ur5", "panda", "lab6r"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--agree-rad", type=float, default=1e-3)
    ap.add_argument(
        "--grasps",
        type=int,
        default=0,
        help="also time grasp/place selection on this many random object poses per object",
    )
    ap.add_argument("--grasp-workcell", default="ur5_table")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    opts = IKOptions()
    load = os.getloadavg()
    print(
        f"# IK benchmark  ({platform.node()}, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, "
        f"{os.cpu_count()} cores, single thread)"
    )
    print(f"options: {opts.to_dict()}\n")
    rows = []
    print(
        "| robot | poses | solved (0.1 mm / 0.01 deg) | median ms | p95 ms | max ms | median / p95 CPU ms "
        "| median iters | mean restarts | failures |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in args.robots:
        res = bench_robot(name, args.n, args.seed, opts)
        rows.append(res)
        print(
            f"| {name} | {res['n']} | {100 * res['solved']:.1f} % | {res['median_ms']:.3f} | "
            f"{res['p95_ms']:.3f} | {res['max_ms']:.2f} | {res['median_cpu_ms']:.3f} / "
            f"{res['p95_cpu_ms']:.3f} | {res['median_iters']:.0f} | "
            f"{res['mean_restarts']:.2f} | {res['failures'] or '-'} |",
            flush=True,
        )
    agreement = None
    if "lab6r" in args.robots:
        agreement = bench_lab6r_agreement(args.n, args.seed, opts, args.agree_rad)
        print(f"\nlab6r closed form vs numerical ({agreement['n']} poses): {agreement}")
    grasps = None
    if args.grasps:
        grasps = bench_grasps(args.grasp_workcell, args.grasps, args.seed)
        print(f"\ngrasp selection, workcell {args.grasp_workcell} (home seed, random table poses and yaw):")
        for g in grasps:
            print(f"  {g}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(
                {
                    "load_average": load,
                    "options": opts.to_dict(),
                    "robots": rows,
                    "lab6r_agreement": agreement,
                    "grasps": grasps,
                },
                f,
                indent=2,
            )


if __name__ == "__main__":
    main()
