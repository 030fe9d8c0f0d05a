"""``pickplace export handeye|scene|trajectory``: results in ROS / MoveIt formats."""

from __future__ import annotations

import argparse
from pathlib import Path

from pickplace.cli._common import add_workcell_arg, group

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
    from pickplace.calibration.handeye import read_handeye
    from pickplace.io import check_output_path
    from pickplace.ros import static_transform, write_easy_handeye, write_static_transform

    out = check_output_path(args.out, [args.handeye], folder=True)
    tf = static_transform(read_handeye(args.handeye).T_base_cam, args.parent, args.child)
    launch = write_static_transform(out / "handeye.launch.xml", tf)
    easy = write_easy_handeye(out / "easy_handeye.yaml", tf)
    print(f"wrote {launch} and {easy}")
    print(f"ROS 2: ros2 run tf2_ros static_transform_publisher {tf.ros2_args()}")
    print(f"ROS 1: rosrun tf2_ros static_transform_publisher {tf.ros1_args()}")
    return 0


def run_scene(args: argparse.Namespace) -> int:
    from pickplace.ros import write_moveit_scene
    from pickplace.workcell import load_workcell

    wc = load_workcell(args.workcell)
    out = write_moveit_scene(args.out, wc)
    print(f"wrote {out}: {len(wc.obstacles)} collision objects in the world frame")
    return 0


def run_trajectory(args: argparse.Namespace) -> int:
    from pickplace.ros import write_joint_trajectory

    out = write_joint_trajectory(args.out, Path(args.plan))
    print(f"wrote {out}")
    return 0
