"""``pickplace calibrate handeye`` and ``pickplace calibrate plan-poses``."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit, group
from pickplace.errors import InputError

ORDER = 31


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "calibrate", "calibrate the stereo rig and the camera-to-robot transform")
    p = g.add_parser(
        "handeye",
        help="camera-to-base transform T_base_cam from a capture session",
        description="Eye-to-hand calibration: triangulate the board on the tool, register it "
        "to its forward-kinematics positions (SVD), reject bad samples, refine by the "
        "reprojection error in both images; OpenCV's methods are compared in the report.",
    )
    p.add_argument(
        "--session",
        help="capture session folder (session.yaml, samples.csv, left/, right/): joints or tool poses",
    )
    p.add_argument("--stereo", help="stereo.yaml from 'pickplace calibrate stereo'")
    p.add_argument(
        "--pose-pairs",
        help="instead of a session: pose pairs of another hand-eye tool "
        "(camodocal T1_i/T2_i FileStorage, YAML pairs or CSV; see docs/formats.md)",
    )
    add_workcell_arg(p)
    p.add_argument("--out", required=True, help="output handeye.yaml")
    p.add_argument("--report", help="also write a Markdown report (PNG plots beside it)")
    p.add_argument("--robot", help="robot name or URDF replacing the workcell's")
    p.add_argument("--tool-frame", help="link the tool frame hangs from (overrides the workcell)")
    p.add_argument("--marker-in-tool", help="YAML with a 4x4 T_tool_board (overrides the workcell's mount)")
    p.add_argument(
        "--estimate-mount",
        action="store_true",
        help="estimate the board mount T_tool_board jointly (the workcell's is only a start)",
    )
    p.add_argument(
        "--loss",
        default="linear",
        choices=["linear", "soft_l1", "huber", "cauchy"],
        help="loss of the reprojection refinement (default linear: bad samples are already rejected)",
    )
    p.add_argument(
        "--setup",
        choices=("eye-to-hand", "eye-in-hand"),
        help="eye-to-hand: a fixed camera, the board on the tool (T_base_cam); eye-in-hand: the camera on "
        "the tool, a fixed board (T_tool_cam and T_base_board). Default: the session's, else eye-to-hand",
    )
    p.add_argument(
        "--camera",
        choices=("stereo", "mono"),
        help="stereo (--stereo stereo.yaml) or mono (--intrinsics camera.yaml); default: the session's",
    )
    p.add_argument(
        "--intrinsics", metavar="camera.yaml", help="a mono session: 'pickplace calibrate camera' output"
    )
    p.add_argument(
        "--board",
        metavar="SPEC",
        help="the board the session's images show, overriding its session.yaml (e.g. "
        "charuco:11x8:0.030:0.022:DICT_5X5_100 or chessboard:8x5:0.02)",
    )
    p.add_argument("--no-loo", action="store_true", help="skip the leave-one-out validation (faster)")
    p.add_argument("--seed", type=int, default=0, help="RANSAC seed")
    p.add_argument(
        "--tool-poses",
        default="recorded",
        choices=["recorded", "fk"],
        help="T_base_tool of a pose session: its recorded poses (default) or FK of its joints "
        "(the other one is then the kinematics check)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="write handeye.yaml even when its own residuals say it is wrong (exit 1; the failed checks "
        "are recorded in the file)",
    )
    p.set_defaults(func=run_handeye)

    v = g.add_parser(
        "verify",
        help="check a hand-eye calibration on a validation session (board seen vs predicted, mm and deg)",
        description="Per sample of a session not used for the calibration: where the camera sees the "
        "board against where the robot's kinematics and the calibration put it, position (mm) and "
        "rotation (deg) apart. Exit 1 when the 95th percentiles exceed --max-mm / --max-deg.",
    )
    v.add_argument("--session", required=True, help="validation capture session")
    v.add_argument("--handeye", required=True, help="handeye.yaml to check")
    v.add_argument("--stereo", help="stereo.yaml (a stereo session)")
    v.add_argument("--intrinsics", metavar="camera.yaml", help="camera.yaml (a mono session)")
    add_workcell_arg(v)
    v.add_argument("--out", metavar="verify.json", help="per-sample errors and statistics (JSON)")
    v.add_argument("--report", metavar="R.md", help="Markdown report with the error plot over the workspace")
    v.add_argument("--max-mm", type=float, default=5.0, help="limit on the 95th percentile, mm (default 5)")
    v.add_argument(
        "--max-deg", type=float, default=0.5, help="limit on the 95th percentile, deg (default 0.5)"
    )
    v.set_defaults(func=run_verify)

    q = g.add_parser(
        "plan-poses",
        help="robot poses for a hand-eye capture session",
        description="N reachable, collision-free joint configurations showing the whole board "
        "to both nominal cameras, with a wide spread of orientations, ordered for a short tour.",
    )
    add_workcell_arg(q)
    q.add_argument("--n", type=int, default=20, help="number of poses (default 20)")
    q.add_argument("--seed", type=int, default=0)
    q.add_argument("--out", required=True, help="output poses.csv (header of joint names, radians)")
    q.add_argument(
        "--max-tilt-deg", type=float, default=45.0, help="largest board tilt from the line of sight"
    )
    q.add_argument("--margin-px", type=float, default=20.0, help="board margin inside both images (px)")
    q.add_argument(
        "--setup",
        choices=("eye-to-hand", "eye-in-hand"),
        default="eye-to-hand",
        help="eye-in-hand: poses from which the rig on the tool sees the fixed board (needs --nominal)",
    )
    q.add_argument(
        "--nominal", metavar="FILE", help="eye-in-hand: YAML with the nominal T_tool_cam and T_base_board"
    )
    q.set_defaults(func=run_plan_poses)


def run_handeye(args: argparse.Namespace) -> int:
    from pickplace.stages import calibrate_handeye_stage

    if not args.pose_pairs and not (args.session and (args.stereo or args.intrinsics)):
        raise InputError(
            "calibrate handeye: give --session DIR and --stereo stereo.yaml (a mono session: --intrinsics "
            "camera.yaml), or --pose-pairs FILE"
        )
    res = calibrate_handeye_stage(
        args.out,
        args.session,
        args.stereo,
        args.workcell,
        pose_pairs=args.pose_pairs,
        report=args.report,
        robot=args.robot,
        tool_frame=args.tool_frame,
        marker_in_tool=args.marker_in_tool,
        estimate_mount=args.estimate_mount,
        loss=args.loss,
        leave_one_out=not args.no_loo,
        force=args.force,
        seed=args.seed,
        tool_poses=args.tool_poses,
        setup=args.setup,
        camera=args.camera,
        intrinsics=args.intrinsics,
        board=args.board,
    )
    return emit(res)


def run_verify(args: argparse.Namespace) -> int:
    from pickplace.stages import calibrate_verify_stage

    res = calibrate_verify_stage(
        args.session,
        args.handeye,
        args.workcell,
        stereo=args.stereo,
        intrinsics=args.intrinsics,
        out=args.out,
        report=args.report,
        max_mm=args.max_mm,
        max_deg=args.max_deg,
    )
    return emit(res)


def run_plan_poses(args: argparse.Namespace) -> int:
    from pickplace.stages import plan_poses_stage

    res = plan_poses_stage(
        args.out,
        args.workcell,
        args.n,
        args.seed,
        max_tilt_deg=args.max_tilt_deg,
        margin_px=args.margin_px,
        setup=args.setup,
        nominal=args.nominal,
    )
    return emit(res)
