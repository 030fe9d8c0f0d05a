"""The stage layer: one function per ``pickplace`` verb, taking file paths in and writing files out.

Each stage function reads and validates every input (an :class:`~pickplace.errors.InputError` names
the file or the parameter), refuses an output path that would replace an input or something pickplace
did not write *before* it computes, sanity-gates the result (:class:`~pickplace.errors.CheckFailed`),
writes atomically and records provenance (the command recorded is that of the stage: see
:func:`pickplace.io.recording_command`). It returns a :class:`StageResult`: the files written, the
lines the CLI prints and the result object.

The CLI (``pickplace.cli``) only parses arguments, calls these and prints; :func:`pickplace.demo.run_demo`
calls the same functions; a Python user gets the same files. Error messages name parameters in
backticks (`` `square` ``); the CLI shows the matching flag (``--square``) instead.
"""

from __future__ import annotations

from pickplace.stages._result import StageCheckFailed, StageResult
from pickplace.stages.bench import (
    bench_mbm_stage,
    bench_merge_stage,
    bench_narrow_stage,
    bench_planners_stage,
    bench_sweep_stage,
)
from pickplace.stages.calibrate import (
    calibrate_handeye_stage,
    calibrate_stereo_stage,
    calibrate_verify_stage,
    plan_poses_stage,
    read_marker_in_tool,
    session_images_digest,
)
from pickplace.stages.camera import calibrate_camera_stage
from pickplace.stages.collect import (
    capture_stereo_stage,
    collect_bag_stage,
    collect_pose_pairs_stage,
    collect_stage,
)
from pickplace.stages.detect import (
    StreamFrame,
    detect_stage,
    detect_stream,
    make_detector,
    write_detect_outputs,
)
from pickplace.stages.export import export_handeye_stage, export_scene_stage, export_trajectory_stage
from pickplace.stages.ik import ik_stage, merge_ik_solutions
from pickplace.stages.object import object_template_stage
from pickplace.stages.plan import plan_csv_text, plan_stage
from pickplace.stages.roadmap import roadmap_build_stage
from pickplace.stages.servo import servo_csv_text, servo_stage
from pickplace.stages.session import session_import_stage
from pickplace.stages.simulate import (
    render_options,
    simulate_scene_stage,
    simulate_session_stage,
    simulate_stereo_stage,
)
from pickplace.stages.view import read_plan_trajectory, view_stage
from pickplace.stages.workcell import (
    check_configuration,
    describe_workcell,
    workcell_check_stage,
    workcell_copy_stage,
)

__all__ = [
    "StageResult",
    "StageCheckFailed",
    "export_handeye_stage",
    "export_scene_stage",
    "export_trajectory_stage",
    "simulate_stereo_stage",
    "simulate_session_stage",
    "simulate_scene_stage",
    "render_options",
    "calibrate_camera_stage",
    "calibrate_stereo_stage",
    "calibrate_verify_stage",
    "plan_poses_stage",
    "calibrate_handeye_stage",
    "read_marker_in_tool",
    "session_images_digest",
    "detect_stage",
    "detect_stream",
    "make_detector",
    "write_detect_outputs",
    "StreamFrame",
    "roadmap_build_stage",
    "plan_stage",
    "plan_csv_text",
    "workcell_check_stage",
    "workcell_copy_stage",
    "check_configuration",
    "describe_workcell",
    "ik_stage",
    "merge_ik_solutions",
    "collect_stage",
    "session_import_stage",
    "collect_bag_stage",
    "collect_pose_pairs_stage",
    "capture_stereo_stage",
    "object_template_stage",
    "bench_planners_stage",
    "bench_mbm_stage",
    "bench_merge_stage",
    "bench_sweep_stage",
    "bench_narrow_stage",
    "view_stage",
    "read_plan_trajectory",
    "servo_stage",
    "servo_csv_text",
]
