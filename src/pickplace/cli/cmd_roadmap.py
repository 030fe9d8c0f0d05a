"""``pickplace roadmap build``: build a PRM roadmap of a workcell once and store it."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit, group

ORDER = 60


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "roadmap", "PRM roadmaps: build once per workcell, reuse for every query")
    p = g.add_parser("build", help="build a PRM roadmap of a workcell and store it (.npz)")
    add_workcell_arg(p)
    p.add_argument("--time", type=float, default=None, help="build for SEC seconds")
    p.add_argument("--milestones", type=int, default=None, help="build until N milestones")
    p.add_argument("--k", type=int, default=10, help="edges tried per milestone (nearest neighbours)")
    p.add_argument("--lazy", action="store_true", help="store edges unchecked; check them on first use")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="roadmap file to write (.npz)")
    p.set_defaults(func=run_build)


def run_build(args: argparse.Namespace) -> int:
    from pickplace.stages import roadmap_build_stage

    res = roadmap_build_stage(
        args.out, args.workcell, args.time, args.milestones, k=args.k, lazy=args.lazy, seed=args.seed
    )
    return emit(res)
