"""``pickplace calibrate handeye`` and ``pickplace calibrate plan-poses``."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.cli._common import add_workcell_arg, group
from pickplace.errors import InputError

if TYPE_CHECKING:
    import numpy as np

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
    p.add_argument("--session", help="capture session folder (session.yaml, samples.csv, left/, right/)")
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
    p.add_argument("--no-loo", action="store_true", help="skip the leave-one-out validation (faster)")
    p.add_argument("--seed", type=int, default=0, help="RANSAC seed")
    p.set_defaults(func=run_handeye)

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
    q.set_defaults(func=run_plan_poses)


def read_marker_in_tool(path: str | Path) -> np.ndarray:
    """A 4x4 ``T_tool_board`` from a YAML file (``T_tool_board:`` nested lists or 16 numbers)."""
    import numpy as np

    from pickplace.io import read_yaml

    d = read_yaml(path)
    m = d.get("T_tool_board") if isinstance(d, dict) else d
    try:
        T = np.asarray(m, dtype=float).reshape(4, 4)
    except (TypeError, ValueError):
        raise InputError(
            f"{path}: expected 'T_tool_board:' with a 4x4 matrix (nested lists, metres)"
        ) from None
    R = T[:3, :3]
    if (
        not np.allclose(R @ R.T, np.eye(3), atol=1e-6)
        or np.linalg.det(R) < 0
        or not np.allclose(T[3], [0, 0, 0, 1])
    ):
        raise InputError(f"{path}: T_tool_board is not a rigid transform")
    return T


def _session_files(session: Path) -> dict[str, Path]:
    files = {}
    for name in ("session.yaml", "samples.csv"):
        if (session / name).is_file():
            files[f"session_{name.split('.')[0]}"] = session / name
    return files


def _images_digest(session: Path) -> str:
    import hashlib

    from pickplace.io import file_sha256

    h = hashlib.sha256()
    for p in sorted([*session.glob("left/*.png"), *session.glob("right/*.png")]):
        h.update(p.relative_to(session).as_posix().encode())
        h.update(file_sha256(p).encode())
    return h.hexdigest()


def run_handeye(args: argparse.Namespace) -> int:
    import numpy as np

    from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
    from pickplace.io import provenance
    from pickplace.workcell import load_workcell, resolve_workcell_path

    if not args.pose_pairs and not (args.session and args.stereo):
        raise InputError(
            "calibrate handeye: give --session DIR and --stereo stereo.yaml (or --pose-pairs FILE)"
        )
    wc = load_workcell(
        args.workcell, check_home=False, robot_override=args.robot, tool_link_override=args.tool_frame
    )
    T_tb = read_marker_in_tool(args.marker_in_tool) if args.marker_in_tool else None
    inputs: dict[str, Path] = {"workcell": resolve_workcell_path(args.workcell)}
    extra = {}
    if args.pose_pairs:
        from pickplace.calibration.pose_import import (
            PosePairOptions,
            calibrate_from_pose_pairs,
            read_pose_pairs,
        )

        A, B = read_pose_pairs(args.pose_pairs)
        res = calibrate_from_pose_pairs(A, B, PosePairOptions(seed=args.seed, leave_one_out=not args.no_loo))
        inputs["pose_pairs"] = Path(args.pose_pairs)
    else:
        from pickplace.camera import read_stereo_yaml

        session = Path(args.session)
        if not session.is_dir():
            raise InputError(f"--session {session}: folder not found")
        rig = read_stereo_yaml(args.stereo)
        opts = HandEyeOptions(
            estimate_mount=args.estimate_mount, seed=args.seed, leave_one_out=not args.no_loo, loss=args.loss
        )
        res = calibrate_handeye(session, rig, wc, opts, T_tool_board=T_tb)
        inputs["stereo"] = Path(args.stereo)
        inputs.update(_session_files(session))
        extra["session_images_sha256"] = _images_digest(session)
    if args.marker_in_tool:
        inputs["marker_in_tool"] = Path(args.marker_in_tool)
    prov = provenance({k: str(v) for k, v in inputs.items()})
    prov.update(extra)
    prov["workcell_hash"] = wc.hash()
    prov["robot"] = {
        "name": wc.robot.name,
        "tool_link": wc.robot.tool_link,
        "joint_names": list(wc.robot.joint_names),
    }
    res = res.with_inputs(prov)
    if args.report:
        from pickplace.calibration.handeye_report import write_handeye_report

        write_handeye_report(args.report, res)
    res.write(args.out)
    s, u = res.stats, res.uncertainty
    xyz = np.round(res.T_base_cam[:3, 3], 4).tolist()
    print(f"T_base_cam: camera at {xyz} m in the base frame ({res.method})")
    px = f"{s['rms_px']:.3f} px, " if "rms_px" in s else ""
    print(f"  samples used {s['n_used']}, rejected {s['n_rejected']}; residual RMS {px}{s['rms_mm']:.3f} mm")
    for i, why in res.rejected:
        print(f"  rejected sample {i}: {why}")
    mc = s.get("mount_check")
    if mc and mc["given_mount_inconsistent"]:
        print(
            f"  warning: the data put the board {mc['estimated_minus_given_mm']:.2f} mm / "
            f"{mc['estimated_minus_given_deg']:.3f} deg from the given mount (1-sigma "
            f"{mc['sigma_mm']:.3f} mm / {mc['sigma_deg']:.4f} deg) — rerun with --estimate-mount"
        )
    if u:
        print(f"  predicted 1-sigma: {u['t_mm_norm']:.3f} mm, {u['rot_deg_norm']:.4f} deg")
    print(f"wrote {args.out}" + (f" and {args.report}" if args.report else ""))
    return 0


def run_plan_poses(args: argparse.Namespace) -> int:
    from pickplace.calibration.poses import PosePlanOptions, plan_calibration_poses, write_poses_csv
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell, check_home=False)
    plan = plan_calibration_poses(
        wc, args.n, args.seed, PosePlanOptions(max_tilt_deg=args.max_tilt_deg, margin_px=args.margin_px)
    )
    write_poses_csv(args.out, plan)
    i = plan.info
    print(
        f"{len(plan.q)} poses from {i['candidates']} feasible candidates ({i['tried']} tried); tool "
        f"rotations span {i['rotation_spread_deg']:.0f} deg; tour {i['tour_length_rad']:.1f} rad"
    )
    print(f"wrote {args.out}")
    return 0
