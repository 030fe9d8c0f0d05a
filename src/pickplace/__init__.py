"""pickplace: from raw stereo chessboard images to collision-free pick-and-place joint paths.

A fixed stereo camera watches a robot arm (eye-to-hand). The stages, each a library function and a
``pickplace <verb>`` CLI command that reads and writes files:

calibrate stereo -> calibrate handeye -> detect -> plan (with PRM roadmaps) -> bench; ``simulate``
renders synthetic rigs with ground truth, and ``demo`` chains all of it on a simulated workcell.

The main entry points are offered here (``pickplace.load_workcell``, ``pickplace.calibrate_stereo``,
``pickplace.detect_objects``, ``pickplace.plan_pick_place`` ...), and the stage function of each verb
(``pickplace.calibrate_stereo_stage`` ...: files in, files out, as the CLI writes them; see
:mod:`pickplace.stages`); each is imported on first use, so
``import pickplace`` stays fast (no OpenCV, Pinocchio, OMPL, SciPy or matplotlib until a stage needs
them). Everything else lives in the subpackages (``pickplace.calibration``, ``pickplace.vision``,
``pickplace.ik``, ``pickplace.planning``, ``pickplace.bench``, ``pickplace.sim``, ``pickplace.servo``).

Conventions: ``T_a_b`` is the pose of frame b in frame a (4x4 float64), metres and radians inside.
"""

from __future__ import annotations

import importlib
from importlib.metadata import PackageNotFoundError, version
from typing import TYPE_CHECKING, Any

try:
    __version__ = version("pickplace")
except PackageNotFoundError:  # pragma: no cover - running from a source tree without install
    __version__ = "0.0.0+unknown"

# name -> module that defines it; keep in step with the TYPE_CHECKING block below
# (tests/test_public_api.py checks that the two agree)
_LAZY: dict[str, str] = {
    # errors
    "PickplaceError": "pickplace.errors",
    "InputError": "pickplace.errors",
    "CheckFailed": "pickplace.errors",
    # workcell, robot, cameras
    "Workcell": "pickplace.workcell",
    "load_workcell": "pickplace.workcell",
    "Robot": "pickplace.robot",
    "resolve_robot": "pickplace.robot",
    "Camera": "pickplace.camera",
    "StereoRig": "pickplace.camera",
    "read_stereo_yaml": "pickplace.camera",
    "write_stereo_yaml": "pickplace.camera",
    # calibration
    "StereoCalibOptions": "pickplace.calibration.stereo",
    "StereoCalibration": "pickplace.calibration.stereo",
    "calibrate_stereo": "pickplace.calibration.stereo",
    "write_stereo_calibration": "pickplace.calibration.stereo_io",
    "capture_stereo": "pickplace.calibration.capture",
    "collect_samples": "pickplace.calibration.collect",
    "read_session": "pickplace.calibration.session",
    "plan_calibration_poses": "pickplace.calibration.poses",
    "HandEyeOptions": "pickplace.calibration.handeye",
    "HandEyeResult": "pickplace.calibration.handeye",
    "calibrate_handeye": "pickplace.calibration.handeye",
    "read_handeye": "pickplace.calibration.handeye",
    "PosePairOptions": "pickplace.calibration.pose_import",
    "read_pose_pairs": "pickplace.calibration.pose_import",
    "calibrate_from_pose_pairs": "pickplace.calibration.pose_import",
    # detection
    "DetectOptions": "pickplace.vision.detect",
    "Detection": "pickplace.vision.detect",
    "Detector": "pickplace.vision.detect",
    "detect_objects": "pickplace.vision.detect",
    "read_detections": "pickplace.vision.detect",
    "write_detections": "pickplace.vision.detect",
    # inverse kinematics and planning
    "IKOptions": "pickplace.ik.numerical",
    "solve_ik": "pickplace.ik.numerical",
    "PlannerOptions": "pickplace.planning.planners",
    "plan_joint_path": "pickplace.planning.planners",
    "RoadmapOptions": "pickplace.planning.roadmap",
    "Roadmap": "pickplace.planning.roadmap",
    "build_roadmap": "pickplace.planning.roadmap",
    "ObjectPose": "pickplace.planning.task",
    "TaskOptions": "pickplace.planning.task",
    "PickPlacePlan": "pickplace.planning.task",
    "load_detections": "pickplace.planning.task",
    "plan_pick_place": "pickplace.planning.task",
    # benchmarks
    "PlannersBenchOptions": "pickplace.bench.planners",
    "run_planners_bench": "pickplace.bench.planners",
    "MbmBenchOptions": "pickplace.bench.mbm",
    "run_mbm_bench": "pickplace.bench.mbm",
    "write_planners_output": "pickplace.bench.output",
    "write_mbm_output": "pickplace.bench.output",
    # simulator
    "simulate_stereo_calibration": "pickplace.sim.stereo",
    "simulate_calibration_session": "pickplace.sim.session",
    "simulate_scene": "pickplace.sim.scene",
    # stages: one function per verb, files in, files out (what the CLI and the demo call)
    "StageResult": "pickplace.stages",
    "simulate_stereo_stage": "pickplace.stages",
    "simulate_session_stage": "pickplace.stages",
    "simulate_scene_stage": "pickplace.stages",
    "calibrate_camera_stage": "pickplace.stages",
    "calibrate_stereo_stage": "pickplace.stages",
    "calibrate_verify_stage": "pickplace.stages",
    "plan_poses_stage": "pickplace.stages",
    "calibrate_handeye_stage": "pickplace.stages",
    "detect_stage": "pickplace.stages",
    "detect_stream": "pickplace.stages",
    "roadmap_build_stage": "pickplace.stages",
    "plan_stage": "pickplace.stages",
    "workcell_check_stage": "pickplace.stages",
    "workcell_copy_stage": "pickplace.stages",
    "ik_stage": "pickplace.stages",
    "collect_stage": "pickplace.stages",
    "session_import_stage": "pickplace.stages",
    "collect_bag_stage": "pickplace.stages",
    "collect_pose_pairs_stage": "pickplace.stages",
    "capture_stereo_stage": "pickplace.stages",
    "object_template_stage": "pickplace.stages",
    "export_handeye_stage": "pickplace.stages",
    "export_scene_stage": "pickplace.stages",
    "export_trajectory_stage": "pickplace.stages",
    "bench_planners_stage": "pickplace.stages",
    "bench_mbm_stage": "pickplace.stages",
    "bench_merge_stage": "pickplace.stages",
    "bench_sweep_stage": "pickplace.stages",
    "bench_narrow_stage": "pickplace.stages",
    "view_stage": "pickplace.stages",
    "servo_stage": "pickplace.stages",
    # demo
    "DemoOptions": "pickplace.demo",
    "run_demo": "pickplace.demo",
}

if TYPE_CHECKING:
    from pickplace.bench.mbm import MbmBenchOptions, run_mbm_bench
    from pickplace.bench.output import write_mbm_output, write_planners_output
    from pickplace.bench.planners import PlannersBenchOptions, run_planners_bench
    from pickplace.calibration.capture import capture_stereo
    from pickplace.calibration.collect import collect_samples
    from pickplace.calibration.handeye import HandEyeOptions, HandEyeResult, calibrate_handeye, read_handeye
    from pickplace.calibration.pose_import import PosePairOptions, calibrate_from_pose_pairs, read_pose_pairs
    from pickplace.calibration.poses import plan_calibration_poses
    from pickplace.calibration.session import read_session
    from pickplace.calibration.stereo import StereoCalibOptions, StereoCalibration, calibrate_stereo
    from pickplace.calibration.stereo_io import write_stereo_calibration
    from pickplace.camera import Camera, StereoRig, read_stereo_yaml, write_stereo_yaml
    from pickplace.demo import DemoOptions, run_demo
    from pickplace.errors import CheckFailed, InputError, PickplaceError
    from pickplace.ik.numerical import IKOptions, solve_ik
    from pickplace.planning.planners import PlannerOptions, plan_joint_path
    from pickplace.planning.roadmap import Roadmap, RoadmapOptions, build_roadmap
    from pickplace.planning.task import (
        ObjectPose,
        PickPlacePlan,
        TaskOptions,
        load_detections,
        plan_pick_place,
    )
    from pickplace.robot import Robot, resolve_robot
    from pickplace.sim.scene import simulate_scene
    from pickplace.sim.session import simulate_calibration_session
    from pickplace.sim.stereo import simulate_stereo_calibration
    from pickplace.stages import (
        StageResult,
        bench_mbm_stage,
        bench_merge_stage,
        bench_narrow_stage,
        bench_planners_stage,
        bench_sweep_stage,
        calibrate_camera_stage,
        calibrate_handeye_stage,
        calibrate_stereo_stage,
        calibrate_verify_stage,
        capture_stereo_stage,
        collect_bag_stage,
        collect_pose_pairs_stage,
        collect_stage,
        detect_stage,
        detect_stream,
        export_handeye_stage,
        export_scene_stage,
        export_trajectory_stage,
        ik_stage,
        object_template_stage,
        plan_poses_stage,
        plan_stage,
        roadmap_build_stage,
        servo_stage,
        session_import_stage,
        simulate_scene_stage,
        simulate_session_stage,
        simulate_stereo_stage,
        view_stage,
        workcell_check_stage,
        workcell_copy_stage,
    )
    from pickplace.vision.detect import (
        Detection,
        DetectOptions,
        Detector,
        detect_objects,
        read_detections,
        write_detections,
    )
    from pickplace.workcell import Workcell, load_workcell

# the names after __version__ are made by __getattr__ on first use
__all__ = [
    "__version__",
    "PickplaceError",
    "InputError",
    "CheckFailed",
    "Workcell",
    "load_workcell",
    "Robot",
    "resolve_robot",
    "Camera",
    "StereoRig",
    "read_stereo_yaml",
    "write_stereo_yaml",
    "StereoCalibOptions",
    "StereoCalibration",
    "calibrate_stereo",
    "write_stereo_calibration",
    "capture_stereo",
    "collect_samples",
    "read_session",
    "plan_calibration_poses",
    "HandEyeOptions",
    "HandEyeResult",
    "calibrate_handeye",
    "read_handeye",
    "PosePairOptions",
    "read_pose_pairs",
    "calibrate_from_pose_pairs",
    "DetectOptions",
    "Detection",
    "Detector",
    "detect_objects",
    "read_detections",
    "write_detections",
    "IKOptions",
    "solve_ik",
    "PlannerOptions",
    "plan_joint_path",
    "RoadmapOptions",
    "Roadmap",
    "build_roadmap",
    "ObjectPose",
    "TaskOptions",
    "PickPlacePlan",
    "load_detections",
    "plan_pick_place",
    "PlannersBenchOptions",
    "run_planners_bench",
    "MbmBenchOptions",
    "run_mbm_bench",
    "write_planners_output",
    "write_mbm_output",
    "simulate_stereo_calibration",
    "simulate_calibration_session",
    "simulate_scene",
    "StageResult",
    "simulate_stereo_stage",
    "simulate_session_stage",
    "simulate_scene_stage",
    "calibrate_camera_stage",
    "calibrate_stereo_stage",
    "calibrate_verify_stage",
    "plan_poses_stage",
    "calibrate_handeye_stage",
    "detect_stage",
    "detect_stream",
    "roadmap_build_stage",
    "plan_stage",
    "workcell_check_stage",
    "workcell_copy_stage",
    "ik_stage",
    "collect_stage",
    "session_import_stage",
    "collect_bag_stage",
    "collect_pose_pairs_stage",
    "capture_stereo_stage",
    "object_template_stage",
    "export_handeye_stage",
    "export_scene_stage",
    "export_trajectory_stage",
    "bench_planners_stage",
    "bench_mbm_stage",
    "bench_merge_stage",
    "bench_sweep_stage",
    "bench_narrow_stage",
    "view_stage",
    "servo_stage",
    "DemoOptions",
    "run_demo",
]


def __getattr__(name: str) -> Any:
    """Import the module behind a top-level name on first use (PEP 562) and cache the name."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'pickplace' has no attribute '{name}'")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    """The module's names, the lazy ones included (for ``dir()`` and tab completion)."""
    return sorted(set(globals()) | set(_LAZY))
