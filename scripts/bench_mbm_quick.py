"""Quick MotionBenchMaker run: solved %, valid %, median/p95 planning time and collision checks/s.

Usage (``--simplifier ompl`` for OMPL's PathSimplifier, for comparisons):
    python scripts/bench_mbm_quick.py --robot-dir ../shared/data/mbm/robots/panda \
        --problems ../shared/data/mbm/problems/panda/table_pick_panda --planner rrtconnect --time 2 \
        [--n 100] [--exact] [--seed 0]

Every returned path is re-checked independently (``check_path``, 0.5 deg steps) unless ``--no-check``.
``--exact`` turns the sphere pre-check off (every state checked with the plain exact check), for the
before/after comparison. "states validated/s" is the comparable rate: the 0.5 deg samples of the edges
decided (what a plain state-by-state validator checks) per second of checking; in exact mode, the
states checked per second.
"""

import argparse
import statistics
import time
import warnings
from pathlib import Path

import numpy as np
from ompl import util as ou

from pickplace.planning.collision import CollisionChecker
from pickplace.planning.planners import PlannerOptions, check_path, plan_joint_path
from pickplace.robot import Robot, resolve_robot
from pickplace.workcell import load_moveit_request, load_moveit_scene, make_workcell


def main() -> None:
    warnings.filterwarnings("ignore")
    ou.setLogLevel(ou.LOG_WARN)
    ap = argparse.ArgumentParser()
    ap.add_argument("--robot-dir", required=True)
    ap.add_argument("--problems", required=True, nargs="+")
    ap.add_argument("--planner", default="rrtconnect")
    ap.add_argument("--time", type=float, default=2.0)
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--exact", action="store_true")
    ap.add_argument("--resolution-deg", type=float, default=0.5)
    ap.add_argument("--no-check", action="store_true")
    ap.add_argument("--simplifier", default="shortcut", choices=("shortcut", "ompl"))
    a = ap.parse_args()
    rd = Path(a.robot_dir)
    urdf = next(p for p in sorted(rd.glob("*.urdf")) if "spherized" not in p.name)
    robot = Robot(resolve_robot(str(urdf)))
    opt = PlannerOptions(
        a.planner,
        a.time,
        resolution_rad=np.radians(a.resolution_deg),
        seed=a.seed,
        use_spheres=not a.exact,
        simplifier=a.simplifier,
    )
    for setdir in a.problems:
        sd = Path(setdir)
        scenes = sorted(sd.glob("scene*.yaml"))[: a.n]
        times, solves, solved, valid, checks, covered, cs_time = [], [], 0, 0, 0, 0, 0.0
        simps, lens = [], []
        for sc in scenes:
            req = sc.with_name(sc.name.replace("scene", "request"))
            wc = make_workcell(robot, load_moveit_scene(sc))
            ch = CollisionChecker(robot, use_spheres=not a.exact)
            q0, q1 = load_moveit_request(req, robot.joint_names)
            res = plan_joint_path(wc, q0, q1, opt, checker=ch)
            t = res.plan_s + res.simplify_s
            times.append(t)
            if res.solved:
                solves.append(res.plan_s)
                simps.append(res.simplify_s)
                lens.append(res.length_rad)
            checks += res.collision_checks
            covered += ch.stats.states if a.exact else ch.stats.covered
            cs_time += t + res.check_s
            solved += res.solved
            ok = res.valid
            if res.solved and not a.no_check:
                ok = ok and check_path(robot, res.waypoints)[0]
            valid += ok
            for o in list(wc.obstacles):
                robot.remove_geometry(o.name)
        n = len(scenes)
        ts = sorted(times)
        ss = sorted(solves) or [float("nan")]
        print(
            f"{sd.name}: {n} problems, {a.planner} {a.time:g}s, spheres={'off' if a.exact else 'on'}: "
            f"solved {100 * solved / n:.0f}%, valid {100 * valid / n:.0f}%, "
            f"solve median {1000 * statistics.median(ss):.1f} ms "
            f"p95 {1000 * ss[int(0.95 * (len(ss) - 1))]:.1f} ms; "
            f"simplify median {1000 * statistics.median(simps or [float('nan')]):.1f} ms, "
            f"length median {statistics.median(lens or [float('nan')]):.2f} rad; "
            f"solve+simplify median {1000 * statistics.median(ts):.1f} ms, "
            f"p95 {1000 * ts[int(0.95 * (n - 1))]:.1f} ms, "
            f"{checks / max(cs_time, 1e-9):,.0f} states decided/s, "
            f"{covered / max(cs_time, 1e-9):,.0f} states validated/s (0.5 deg samples of the "
            "edges decided; exact mode: states checked)",
            flush=True,
        )


if __name__ == "__main__":
    t = time.perf_counter()
    main()
    print(f"total {time.perf_counter() - t:.1f} s")
