"""``pickplace demo``: the whole pipeline on a simulated workcell, with a report."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg

ORDER = 1


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "demo",
        help="run the whole pipeline on a simulated workcell and write a report",
        description="simulate -> calibrate stereo -> plan poses -> simulate session -> "
        "calibrate hand-eye -> simulate scene -> detect -> roadmap -> plan -> report",
    )
    add_workcell_arg(p)
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument(
        "--out",
        default="pickplace-demo",
        help="output folder (default ./pickplace-demo; replaced only when the demo succeeds)",
    )
    p.add_argument("--views", type=int, default=20, help="stereo calibration pairs (default 20)")
    p.add_argument("--poses", type=int, default=20, help="hand-eye samples (default 20)")
    p.add_argument("--image-scale", type=float, default=1.0, help="render smaller images, e.g. 0.5")
    p.add_argument("--milestones", type=int, default=300, help="PRM roadmap milestones (default 300)")
    p.add_argument("--object", help="object to pick (default: the first textured object)")
    p.add_argument("--place", help="place target (default: the workcell's first)")
    p.add_argument(
        "--setup",
        choices=("eye-to-hand", "eye-in-hand"),
        default="eye-to-hand",
        help="eye-to-hand (default: the fixed stereo rig) or eye-in-hand (the stereo head on the tool: "
        "calibrate it, look at the table from the wrist)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from pickplace.demo import DemoOptions, run_demo

    run_demo(
        args.out,
        DemoOptions(
            workcell=args.workcell,
            seed=args.seed,
            stereo_views=args.views,
            handeye_poses=args.poses,
            image_scale=args.image_scale,
            roadmap_milestones=args.milestones,
            object=args.object,
            place=args.place,
            setup=args.setup,
        ),
        log=lambda s: print(s, flush=True),
    )
    return 0
