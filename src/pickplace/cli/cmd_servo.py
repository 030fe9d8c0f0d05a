"""``pickplace servo``: visual servoing of the tool over a grasp of a target, in simulation."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit

ORDER = 56
_LAWS = ("p", "pi", "pid")  # pickplace.servo.laws.LAWS, without importing the library


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "servo",
        help="visual servoing in simulation: stereo-measured tool over a grasp of a target",
        description="Servo the tool over a top grasp of a target object in the simulated cell: each step "
        "renders the stereo pair, measures the tool's board and the target by stereo in the camera frame "
        "(reported through T_base_cam), and moves the arm by a P, PI or PID law (damped least-squares IK "
        "Jacobian, joint-velocity limits, collision-checked). Writes steps.csv, error.png and summary.yaml "
        "into --out.",
    )
    add_workcell_arg(p)
    p.add_argument("--target", required=True, metavar="OBJ", help="the object to servo to")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument("--law", default="p", help=f"control law: {', '.join(_LAWS)} (default p)")
    p.add_argument(
        "--gains",
        default=None,
        metavar="kp=..,ki=..,kd=..",
        help="gains (default p: kp=8; pi: ki=4; pid: kd=0.05)",
    )
    p.add_argument("--tol-mm", type=float, default=1.0, help="position tolerance, mm (default 1)")
    p.add_argument("--tol-deg", type=float, default=1.0, help="orientation tolerance, degrees (default 1)")
    p.add_argument("--max-steps", type=int, default=150, help="moves allowed (default 150)")
    p.add_argument(
        "--calib-error-mm", type=float, default=0.0, help="translation error injected into T_base_cam, mm"
    )
    p.add_argument(
        "--calib-error-deg", type=float, default=0.0, help="rotation error injected into T_base_cam, degrees"
    )
    p.add_argument("--seed", type=int, default=0, help="scene, start, error direction, noise (default 0)")
    p.add_argument(
        "--start",
        default="random",
        metavar="random|near|Q1,...,QN",
        help="start: random above the table (default), near the goal, or joints in radians",
    )
    p.add_argument("--image-scale", type=float, default=1.0, help="render the rig scaled by this factor")
    p.add_argument(
        "--standoff-mm", type=float, default=50.0, help="goal: the grasp backed off this far (default 50)"
    )
    p.set_defaults(func=run_servo)


def run_servo(args: argparse.Namespace) -> int:
    from pickplace.errors import InputError
    from pickplace.stages import servo_stage

    if args.law not in _LAWS:
        raise InputError(f"--law '{args.law}': unknown control law; use one of {', '.join(_LAWS)}")
    res = servo_stage(
        args.out,
        args.workcell,
        args.target,
        law=args.law,
        gains=args.gains,
        tol_mm=args.tol_mm,
        tol_deg=args.tol_deg,
        max_steps=args.max_steps,
        calib_error_mm=args.calib_error_mm,
        calib_error_deg=args.calib_error_deg,
        seed=args.seed,
        start=args.start,
        image_scale=args.image_scale,
        standoff_mm=args.standoff_mm,
    )
    return emit(res)
