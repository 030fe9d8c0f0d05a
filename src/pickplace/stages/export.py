"""The ``export`` stages: results in ROS / MoveIt formats (:mod:`pickplace.ros`)."""

from __future__ import annotations

from pathlib import Path

from pickplace.io import atomic_output_dir, check_output_path
from pickplace.stages._common import PathLike, WorkcellArg, load
from pickplace.stages._result import StageResult

__all__ = ["export_handeye_stage", "export_scene_stage", "export_trajectory_stage"]


def export_handeye_stage(
    handeye: PathLike, out: PathLike, parent: str = "base_link", child: str = "camera_optical_frame"
) -> StageResult:
    """``export handeye``: ``T_base_cam`` (eye-in-hand: ``T_tool_cam``) as a ROS static transform and
    easy_handeye YAML.

    Parameters
    ----------
    handeye : path
        ``handeye.yaml`` (``pickplace calibrate handeye``).
    out : path
        Folder for ``handeye.launch.xml`` and ``easy_handeye.yaml`` (never the input, never a folder of
        yours with other files in it).
    parent, child : str
        Frame ids: the robot base (an eye-in-hand file: the tool; ``base_link``, the default, then
        becomes ``tool0``) and the left camera's optical frame.

    Returns
    -------
    StageResult
        ``outputs["launch"]``, ``outputs["easy_handeye"]``; ``result``: the
        :class:`~pickplace.ros.StaticTransform`.
    """
    from pickplace.calibration.handeye import read_handeye
    from pickplace.ros import static_transform, write_easy_handeye, write_static_transform

    check_output_path(out, [handeye], folder=True)  # before reading, so a bad `out` costs nothing
    he = read_handeye(handeye)
    in_hand = he.setup == "eye-in-hand"
    if in_hand and parent == "base_link":
        parent = "tool0"  # an eye-in-hand camera hangs from the tool, not the base
    tf = static_transform(he.T_tool_cam if in_hand else he.T_base_cam, parent, child)
    with atomic_output_dir(out, [handeye], kind="export handeye") as tmp:
        write_static_transform(tmp / "handeye.launch.xml", tf)
        write_easy_handeye(tmp / "easy_handeye.yaml", tf, eye_on_hand=in_hand)
    folder = Path(out)
    launch, easy = folder / "handeye.launch.xml", folder / "easy_handeye.yaml"
    lines = (
        f"wrote {launch} and {easy} ({he.setup}: {parent} -> {child})",
        f"ROS 2: ros2 run tf2_ros static_transform_publisher {tf.ros2_args()}",
        f"ROS 1: rosrun tf2_ros static_transform_publisher {tf.ros1_args()}",
    )
    return StageResult({"launch": launch, "easy_handeye": easy}, lines, result=tf)


def export_scene_stage(out: PathLike, workcell: WorkcellArg = None) -> StageResult:
    """``export scene``: the workcell's obstacles as a MoveIt planning-scene YAML (world frame).

    Returns
    -------
    StageResult
        ``outputs["scene"]``.
    """
    from pickplace.ros import write_moveit_scene

    wc = load(workcell)
    path = write_moveit_scene(out, wc)
    return StageResult(
        {"scene": path}, (f"wrote {path}: {len(wc.obstacles)} collision objects in the world frame",)
    )


def export_trajectory_stage(plan: PathLike, out: PathLike) -> StageResult:
    """``export trajectory``: ``plan.json``'s timed trajectory as a ``trajectory_msgs/JointTrajectory``.

    Returns
    -------
    StageResult
        ``outputs["trajectory"]`` (JSON for a ``.json`` path, YAML otherwise).
    """
    from pickplace.ros import write_joint_trajectory

    path = write_joint_trajectory(out, Path(plan))
    return StageResult({"trajectory": path}, (f"wrote {path}",))
