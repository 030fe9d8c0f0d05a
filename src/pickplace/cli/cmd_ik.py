"""``pickplace ik``: joint configurations for a tool pose, or why there are none."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from pickplace.cli._common import add_workcell_arg, parse_floats
from pickplace.errors import InputError

if TYPE_CHECKING:
    import numpy as np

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


def _seed(text: str, wc) -> np.ndarray | None:
    t = text.strip().lower()
    if t == "home":
        return wc.home.copy()
    if t == "none":
        return None
    q = parse_floats(text, "--seed-q", wc.robot.nq)
    bad = wc.robot.limit_violations(q)
    if bad:
        raise InputError(f"--seed-q: outside the joint limits: {'; '.join(bad)}")
    return q


def _fmt_q(names: list[str], q: np.ndarray) -> str:
    import numpy as np

    return "  ".join(f"{n}={v:+.5f} rad ({np.degrees(v):+.2f} deg)" for n, v in zip(names, q, strict=True))


def run_ik(args: argparse.Namespace) -> int:
    import numpy as np

    from pickplace.geometry import R_to_rpy, invert, pose_to_T
    from pickplace.ik import IKOptions, pose_errors, solve_ik, solve_ik_all
    from pickplace.io import atomic_write_json, provenance
    from pickplace.workcell import load_workcell

    if not (args.tol_mm > 0 and args.tol_deg > 0):
        raise InputError("--tol-mm and --tol-deg must be positive")
    if args.time is not None and args.time <= 0:
        raise InputError("--time must be positive")
    wc = load_workcell(args.workcell)
    r = wc.robot
    v = parse_floats(args.pose, "--pose", 6)
    rpy = v[3:] if args.rad else np.radians(v[3:])
    T = pose_to_T(v[:3], rpy)
    if args.frame == "world":
        T = invert(wc.T_world_base) @ T
    seed = _seed(args.seed_q, wc)
    opts = IKOptions(
        pos_tol_m=args.tol_mm / 1000.0,
        rot_tol_deg=args.tol_deg,
        position_only=args.position_only,
        check_collision=not args.no_collision,
        time_limit_s=args.time if (args.time and not args.all) else 0.03,
    )
    print(f"robot {r.name}: {r.nq} joints {r.joint_names}, tool frame on '{r.tool_link}'")
    print(
        f"target (base frame): xyz {np.round(T[:3, 3], 4).tolist()} m, rpy "
        f"{np.round(np.degrees(R_to_rpy(T[:3, :3])), 3).tolist()} deg"
        f"{' (position only)' if args.position_only else ''}"
    )
    record: dict = {
        "workcell": str(wc.path),
        "robot": r.name,
        "joint_names": r.joint_names,
        "T_base_tool": T,
        "options": opts.to_dict(),
    }
    res = solve_ik(r, T, q_seed=seed, options=opts)
    record["result"] = res.to_dict()
    if args.all:
        sols = solve_ik_all(r, T, options=opts, q_ref=seed, time_s=args.time or 0.3)
        if res.success and not any(np.abs(res.q - s).max() < 1e-2 for s in sols):
            sols.insert(0, res.q)
        if seed is not None:
            sols.sort(key=lambda s: float(np.abs(s - seed).sum()))
        record["solutions"] = [s.tolist() for s in sols]
        if sols:
            print(
                f"{len(sols)} distinct solution(s) found"
                + (", nearest the seed first" if seed is not None else "")
            )
            for i, s in enumerate(sols):
                pe, re = pose_errors(r, s, T)
                print(f"  [{i}] {_fmt_q(r.joint_names, s)}")
                print(
                    f"      error {pe * 1000:.4f} mm, {re:.4f} deg"
                    + (f", {np.abs(s - seed).sum():.3f} rad from the seed" if seed is not None else "")
                )
    if not res.success and not (args.all and record.get("solutions")):
        print(f"no solution: {res.reason}: {res.message}")
        if args.out:
            print(f"{args.out} not written (no solution)")
        return 1
    if args.out:  # only a solved run writes: a failure never replaces an earlier result
        record["provenance"] = provenance({"workcell": wc.path} if wc.path else None)
        atomic_write_json(args.out, record)
    if not args.all:
        pe, re = pose_errors(r, res.q, T)
        print(
            f"solution ({res.iterations} iterations, {res.restarts_used} restarts, "
            f"{res.time_s * 1000:.2f} ms): error {pe * 1000:.4f} mm, {re:.4f} deg"
        )
        for n, val in zip(r.joint_names, res.q, strict=True):
            print(f"  {n:24s} {val:+.6f} rad  {np.degrees(val):+9.3f} deg")
    return 0
