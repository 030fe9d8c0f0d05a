"""``pickplace export handeye|scene|trajectory``: results in ROS / MoveIt formats."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit, group

ORDER = 75


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "export", "write results in ROS / MoveIt formats (static transform, scene, trajectory)")
    p = g.add_parser(
        "handeye",
        help="handeye.yaml as a ROS static transform (launch file + command lines) and easy_handeye YAML",
    )
    p.add_argument("--handeye", required=True, help="handeye.yaml (from 'pickplace calibrate handeye')")
    p.add_argument("--out", required=True, help="folder for handeye.launch.xml and easy_handeye.yaml")
    p.add_argument("--parent", default="base_link", help="robot base frame id (default base_link)")
    p.add_argument(
        "--child",
        default="camera_optical_frame",
        help="camera frame id: the left camera's optical frame (default camera_optical_frame)",
    )
    p.set_defaults(func=run_handeye)
    p = g.add_parser("scene", help="the workcell's obstacles as a MoveIt planning scene YAML")
    add_workcell_arg(p)
    p.add_argument("--out", required=True, help="scene YAML to write")
    p.set_defaults(func=run_scene)
    p = g.add_parser("trajectory", help="plan.json as a trajectory_msgs/JointTrajectory (YAML or JSON)")
    p.add_argument("--plan", required=True, help="plan.json (from 'pickplace plan')")
    p.add_argument("--out", required=True, help="trajectory file: .json for JSON, otherwise YAML")
    p.set_defaults(func=run_trajectory)


def run_handeye(args: argparse.Namespace) -> int:
    from pickplace.stages import export_handeye_stage

    return emit(export_handeye_stage(args.handeye, args.out, args.parent, args.child))


def run_scene(args: argparse.Namespace) -> int:
    from pickplace.stages import export_scene_stage

    return emit(export_scene_stage(args.out, args.workcell))


def run_trajectory(args: argparse.Namespace) -> int:
    from pickplace.stages import export_trajectory_stage

    return emit(export_trajectory_stage(args.plan, args.out))
