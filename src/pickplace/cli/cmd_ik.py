"""``pickplace ik``: joint configurations for a tool pose, or why there are none."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit, parse_floats

ORDER = 40


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "ik",
        help="inverse kinematics of the workcell's robot for a tool (TCP) pose",
        description="Solve the inverse kinematics of the workcell robot's tool (TCP) frame. The pose is "
        "'x y z roll pitch yaw': metres, and degrees unless --rad (URDF roll-pitch-yaw, "
        "R = Rz(yaw) Ry(pitch) Rx(roll)), in the robot base frame unless --frame world. Exit status: "
        "0 solved, 1 no solution (the reason is printed), 2 bad input.",
    )
    add_workcell_arg(p)
    p.add_argument("--pose", required=True, help="'x y z roll pitch yaw' (m, deg)")
    units = p.add_mutually_exclusive_group()
    units.add_argument("--deg", dest="rad", action="store_false", help="pose angles in degrees (default)")
    units.add_argument("--rad", dest="rad", action="store_true", help="pose angles in radians")
    p.set_defaults(rad=False)
    p.add_argument(
        "--frame",
        choices=("base", "world"),
        default="base",
        help="frame the pose is given in (default: the robot base)",
    )
    p.add_argument(
        "--seed-q",
        default="home",
        help="seed configuration, radians in joint order, or 'home' (default) or 'none'",
    )
    p.add_argument("--all", action="store_true", help="list every distinct solution found")
    p.add_argument("--position-only", action="store_true", help="solve for the position alone")
    p.add_argument("--tol-mm", type=float, default=0.1, help="position tolerance, mm (default 0.1)")
    p.add_argument("--tol-deg", type=float, default=0.01, help="orientation tolerance, deg (default 0.01)")
    p.add_argument("--no-collision", action="store_true", help="do not reject configurations in collision")
    p.add_argument(
        "--time",
        type=float,
        default=None,
        help="time limit, CPU s (default 0.03 for one solution, 0.3 with --all)",
    )
    p.add_argument("--out", help="also write the result as JSON here (only when solved)")
    p.set_defaults(func=run_ik)


def run_ik(args: argparse.Namespace) -> int:
    from pickplace.stages import ik_stage

    t = args.seed_q.strip().lower()
    seed_q = t if t in ("home", "none") else parse_floats(args.seed_q, "--seed-q")
    res = ik_stage(
        parse_floats(args.pose, "--pose", 6),
        args.workcell,
        degrees=not args.rad,
        frame=args.frame,
        seed_q=seed_q,
        all_solutions=args.all,
        position_only=args.position_only,
        tol_mm=args.tol_mm,
        tol_deg=args.tol_deg,
        collision=not args.no_collision,
        time_s=args.time,
        out=args.out,
    )
    return emit(res)
