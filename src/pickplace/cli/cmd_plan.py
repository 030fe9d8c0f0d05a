"""``pickplace plan``: plan a checked pick-and-place trajectory from detections."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg

ORDER = 61


def register(sub: argparse._SubParsersAction) -> None:
    from pickplace.cli._common import PLANNER_NAMES

    p = sub.add_parser("plan", help="plan a pick-and-place (home, grasp, lift, place, home) from detections")
    add_workcell_arg(p)
    p.add_argument("--detections", required=True, help="detections.json (name, T_base_obj per object)")
    p.add_argument("--object", required=True, help="name of the object to pick")
    p.add_argument("--place", required=True, help="name of the place target (workcell places)")
    p.add_argument(
        "--planner",
        default=None,
        choices=sorted(PLANNER_NAMES),
        help="free-space planner (default: prm with --roadmap, else rrtconnect)",
    )
    p.add_argument("--roadmap", help="stored roadmap (pickplace roadmap build) for the prm planner")
    p.add_argument("--time", type=float, default=2.0, help="time limit per free-space segment (s)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="plan.json to write")
    p.add_argument("--csv", help="also write the timed trajectory as CSV (t, one column per joint)")
    p.set_defaults(func=run_plan)


def run_plan(args: argparse.Namespace) -> int:
    import numpy as np

    from pickplace.io import atomic_write_json, atomic_write_text, provenance
    from pickplace.planning.roadmap import Roadmap
    from pickplace.planning.task import TaskOptions, load_detections, plan_pick_place
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell)
    dets = load_detections(args.detections)
    roadmap = Roadmap.load(args.roadmap, wc) if args.roadmap else None
    planner = args.planner or ("prm" if roadmap is not None else "rrtconnect")
    plan = plan_pick_place(
        wc,
        dets,
        args.object,
        args.place,
        planner,
        roadmap,
        TaskOptions(planner=planner, time_s=args.time, seed=args.seed),
    )
    d = plan.to_dict()
    d["provenance"] = provenance(
        {"detections": args.detections, **({"roadmap": args.roadmap} if args.roadmap else {})}
    )
    d["workcell"] = {"name": wc.name, "hash": wc.hash()}
    # outputs only after every segment passed its dense check (plan_pick_place raises otherwise)
    if args.csv:
        rows = ["t," + ",".join(plan.joint_names)]
        rows += [f"{t:.4f}," + ",".join(f"{v:.6f}" for v in q) for t, q in zip(plan.t, plan.q, strict=True)]
        text = "\n".join(rows) + "\n"
    atomic_write_json(args.out, d)
    if args.csv:
        atomic_write_text(args.csv, text)
    segs = ", ".join(f"{s.name} {len(s.waypoints)}" for s in plan.segments)
    print(
        f"plan {args.object} -> {args.place}: grasp {plan.grasp['name']}, {len(plan.segments)} segments "
        f"({segs}), {plan.length_rad:.2f} rad, planned in {plan.plan_s:.2f} s, trajectory "
        f"{plan.duration_s:.1f} s at dt {plan.dt} s -> {args.out}"
    )
    del np
    return 0
