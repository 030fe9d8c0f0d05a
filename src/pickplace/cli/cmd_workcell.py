"""``pickplace workcell check|copy``: check a workcell (or a MoveIt scene); copy a shipped one to edit."""

from __future__ import annotations

import argparse

from pickplace.cli._common import emit, group, shipped_workcell_names

ORDER = 10


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "workcell", "inspect and check workcell files")
    p = g.add_parser("check", help="load a workcell, print it and check home (limits, collisions)")
    p.add_argument("workcell", nargs="?", default=None, help="workcell YAML or shipped name")
    p.add_argument("--scene", help="MoveIt planning-scene YAML: its objects replace the obstacles")
    p.add_argument("--request", help="MoveIt motion-plan request YAML: check its start and goal")
    p.add_argument(
        "--robot",
        help="robot name or URDF path replacing the workcell's robot (an SRDF beside the URDF is used)",
    )
    p.set_defaults(func=run_check)
    p = g.add_parser("copy", help="copy a shipped workcell (and its textures) to edit it as your own")
    p.add_argument("name", help=f"shipped name ({', '.join(shipped_workcell_names())}) or a workcell YAML")
    p.add_argument("dest", help="destination folder, or a .yaml path")
    p.add_argument("--force", action="store_true", help="replace files that exist at the destination")
    p.set_defaults(func=run_copy)


def run_copy(args: argparse.Namespace) -> int:
    from pickplace.stages import workcell_copy_stage

    return emit(workcell_copy_stage(args.name, args.dest, force=args.force))


def run_check(args: argparse.Namespace) -> int:
    from pickplace.stages import workcell_check_stage

    return emit(workcell_check_stage(args.workcell, scene=args.scene, request=args.request, robot=args.robot))
