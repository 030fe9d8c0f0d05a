"""``pickplace plan``: plan a checked pick-and-place trajectory from detections."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit

ORDER = 61


def register(sub: argparse._SubParsersAction) -> None:
    from pickplace.cli._common import PLANNER_NAMES

    p = sub.add_parser("plan", help="plan a pick-and-place (home, grasp, lift, place, home) from detections")
    add_workcell_arg(p)
    p.add_argument("--detections", required=True, help="detections.json (name, T_base_obj per object)")
    p.add_argument(
        "--object",
        required=True,
        help="object to pick: NAME (its best-scored detection) or NAME#K (detected instance K)",
    )
    p.add_argument("--place", required=True, help="name of the place target (workcell places)")
    p.add_argument(
        "--planner",
        default=None,
        choices=sorted(PLANNER_NAMES),
        help="free-space planner (default: prm with --roadmap, else auto: RRT-Connect and LBKPIECE1 "
        "taking turns)",
    )
    p.add_argument("--roadmap", help="stored roadmap (pickplace roadmap build) for the prm planner")
    p.add_argument("--time", type=float, default=2.0, help="time limit per free-space segment (s)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="plan.json to write")
    p.add_argument("--csv", help="also write the timed trajectory as CSV (t, one column per joint)")
    p.set_defaults(func=run_plan)


def run_plan(args: argparse.Namespace) -> int:
    from pickplace.stages import plan_stage

    res = plan_stage(
        args.detections,
        args.object,
        args.place,
        args.out,
        args.workcell,
        planner=args.planner,
        roadmap=args.roadmap,
        time_s=args.time,
        seed=args.seed,
        csv=args.csv,
    )
    return emit(res)
