"""Visual servoing in simulation: close the loop on stereo measurements of the tool and the target.

``laws`` (P, PI, PID with saturation and anti-windup), ``measure`` (the tool's board and the target
object measured by stereo in the camera frame, the table there through the tool's board and the arm's
kinematics, reported through ``T_base_cam``; calibration-error injection), ``world`` (the
simulated cell rendered at the arm's joints; goals and starts) and ``loop`` (:func:`run_servo` and its
result). The ``servo`` stage (:func:`pickplace.stages.servo_stage`) writes the files.

Every public name of these modules is re-exported here.
"""

from pickplace.servo.laws import LAWS, ControlLaw, Gains, default_gains, parse_gains
from pickplace.servo.loop import (
    ServoOptions,
    ServoResult,
    ServoStep,
    open_loop_error,
    run_servo,
)
from pickplace.servo.measure import (
    TABLE_SOURCES,
    StereoMeasurer,
    TablePlane,
    ToolMeasurement,
    mean_pose,
    perturb_transform,
    pose_error,
    servo_marker,
    snap_to_table,
)
from pickplace.servo.world import (
    ServoWorld,
    choose_grasp,
    goal_pose,
    sample_start,
    start_near,
    top_grasps,
)

__all__ = [
    # laws
    "LAWS",
    "Gains",
    "default_gains",
    "parse_gains",
    "ControlLaw",
    # measure
    "TABLE_SOURCES",
    "servo_marker",
    "perturb_transform",
    "mean_pose",
    "TablePlane",
    "snap_to_table",
    "pose_error",
    "ToolMeasurement",
    "StereoMeasurer",
    # world
    "ServoWorld",
    "top_grasps",
    "goal_pose",
    "choose_grasp",
    "sample_start",
    "start_near",
    # loop
    "ServoOptions",
    "ServoStep",
    "ServoResult",
    "run_servo",
    "open_loop_error",
]
