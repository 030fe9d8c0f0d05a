"""The visual-servoing loop: measure, compare, move, until the tool is over the grasp.

Each step (:func:`run_servo`):

1. takes a stereo pair at the arm's present joints (``grab``: the simulator, or cameras);
2. measures the tool (its board; the joints' forward kinematics go with it, for the table in the
   camera frame) and the target (:class:`~pickplace.servo.measure.StereoMeasurer`), both in the camera
   frame and reported through the same, possibly wrong, ``T_base_cam``; the target estimate is the
   mean of every measurement so far (the target does not move), the tool's is this step's;
3. the error ``e = [p_goal - p_tool, rotvec(R_goal R_tool^T)]`` (base frame; only the approach axis
   for a grasp that leaves the turn about it free) is checked against the tolerance: the loop stops
   once it is within ``settle_fraction`` of it (the true error is the measured one plus the
   measurements' own errors, so the tolerance is not all the loop's), or, within the tolerance, when
   ``settle_steps`` steps have not improved on it by 5 % (a noise floor; a slow law's tail still
   improves and goes on);
4. the law (:class:`~pickplace.servo.laws.ControlLaw`) turns it into a tool velocity (saturated:
   ``max_speed_m_s``, ``max_rot_rad_s``), which the damped least-squares inverse of the tool Jacobian
   (Pinocchio, ``LOCAL_WORLD_ALIGNED``) turns into joint velocities; these are scaled down together
   to ``velocity_scale`` times the joint-velocity limits, integrated over ``dt_s`` and clipped to the
   joint limits; the step's joint motion is checked for collision (:func:`pickplace.planning.check_path`,
   the robot's exact checker, with the board plate on the tool and the target object at its measured
   pose in the world) before it is made.

A step whose pair misses the tool's board holds the arm still; ``max_lost`` such steps in a row end the
run. The open-loop comparison (:func:`open_loop_error`) measures the target once and goes to the goal by
inverse kinematics through the same calibration.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import as_transform, make_T
from pickplace.grasp import Grasp, object_geometry
from pickplace.robot import Robot
from pickplace.servo.laws import ControlLaw, Gains, default_gains
from pickplace.servo.measure import StereoMeasurer, mean_pose, pose_error
from pickplace.servo.world import choose_grasp, goal_pose, top_grasps
from pickplace.workcell import Workcell

__all__ = ["ServoOptions", "ServoStep", "ServoResult", "run_servo", "open_loop_error"]

_PLATE = "servo_marker_plate"
_TARGET = "servo_target"


@dataclass(frozen=True)
class ServoOptions:
    """Settings of :func:`run_servo`.

    Attributes
    ----------
    law : {"p", "pi", "pid"}
    gains : Gains, optional
        Default :func:`~pickplace.servo.laws.default_gains` of the law.
    dt_s : float
        Control period (the simulated time of one step), s.
    tol_m, tol_rad : float
        Converged when the measured position and orientation errors are both within these.
    settle_fraction : float
        The loop goes on moving until the measured errors are within this fraction of the tolerances
        (1: stop as soon as they are within the tolerances), in (0, 1].
    settle_steps : int
        ... or, within the tolerances, until this many steps have not brought the larger of the two
        (as a fraction of its tolerance) 5 % below its last improvement.
    max_steps : int
        Moves allowed before the run gives up.
    max_speed_m_s, max_rot_rad_s : float
        Saturation of the commanded tool velocity.
    velocity_scale : float
        Fraction of the joint-velocity limits (the URDF's) the loop may use, in (0, 1].
    damping : float
        Damping ``lambda`` of the least-squares inverse ``J^T (J J^T + lambda I)^-1``.
    standoff_m : float
        The goal is the grasp's tool pose backed off this far along the approach axis.
    max_lost : int
        Consecutive steps without the tool's board (or any target measurement) that end the run.
    anti_windup : bool
        See :class:`~pickplace.servo.laws.ControlLaw`.
    """

    law: str = "p"
    gains: Gains | None = None
    dt_s: float = 0.05
    tol_m: float = 0.001
    tol_rad: float = float(np.radians(1.0))
    settle_fraction: float = 0.2
    settle_steps: int = 5
    max_steps: int = 150
    max_speed_m_s: float = 0.5
    max_rot_rad_s: float = 1.0
    velocity_scale: float = 0.5
    damping: float = 1e-4
    standoff_m: float = 0.05
    max_lost: int = 5
    anti_windup: bool = True

    def resolved_gains(self) -> Gains:
        """The gains used: given ones, else the law's defaults."""
        return self.gains if self.gains is not None else default_gains(self.law)


@dataclass(frozen=True)
class ServoStep:
    """One step of the loop (errors before the step's motion).

    Attributes
    ----------
    step : int
    time_s : float
        Simulated time, ``step * dt_s``.
    error_m, error_rad : float
        Measured position / orientation error (nan when the tool or target was not measured).
    true_error_m, true_error_rad : float
        The same against the ground truth (nan when no truth was given).
    q : ndarray, shape (nq,)
        Joints at the step.
    tool_found, target_found : bool
    saturated : bool
        The command was limited (tool speed or joint velocities).
    """

    step: int
    time_s: float
    error_m: float
    error_rad: float
    true_error_m: float
    true_error_rad: float
    q: NDArray[np.float64]
    tool_found: bool
    target_found: bool
    saturated: bool = False


@dataclass(frozen=True)
class ServoResult:
    """The outcome of a servo run.

    Attributes
    ----------
    converged : bool
        The measured error came within the tolerance.
    reason : str
        ``converged``, ``max_steps``, ``lost`` (the board or the target not seen), ``collision``.
    steps : tuple of ServoStep
    grasp : str
        Name of the grasp served to.
    final_error_m, final_error_rad, final_true_error_m, final_true_error_rad : float
        Errors at the last step (measured; against the truth).
    open_loop_error_m, open_loop_error_rad : float
        Error of the open-loop approach against the truth (nan without truth or without IK solution).
    loop_rate_hz : float
        Steps per second of the controller's own work (measurement + law + IK + collision check),
        median over the steps, wall clock.
    step_rate_hz : float
        The same with the simulator's rendering included.
    q_final : ndarray, shape (nq,)
    options : ServoOptions
    loop_rate_cpu_hz, step_rate_cpu_hz : float
        The two rates by the process's CPU time (what the work costs, whatever else the machine runs).
    """

    converged: bool
    reason: str
    steps: tuple[ServoStep, ...]
    grasp: str
    final_error_m: float
    final_error_rad: float
    final_true_error_m: float
    final_true_error_rad: float
    open_loop_error_m: float
    open_loop_error_rad: float
    loop_rate_hz: float
    step_rate_hz: float
    q_final: NDArray[np.float64]
    options: ServoOptions = field(default_factory=ServoOptions)
    loop_rate_cpu_hz: float = float("nan")
    step_rate_cpu_hz: float = float("nan")

    @property
    def n_steps(self) -> int:
        """Moves made (the steps recorded less the last, measuring one)."""
        return max(0, len(self.steps) - 1)

    def summary(self) -> dict[str, Any]:
        """The result as plain data in mm and degrees (the summary file's body)."""

        def mm(v: float) -> float | None:
            return None if not np.isfinite(v) else round(float(v) * 1000, 4)

        def deg(v: float) -> float | None:
            return None if not np.isfinite(v) else round(float(np.degrees(v)), 4)

        o = self.options
        return {
            "converged": bool(self.converged),
            "reason": self.reason,
            "steps": self.n_steps,
            "grasp": self.grasp,
            "final_error_mm": mm(self.final_error_m),
            "final_error_deg": deg(self.final_error_rad),
            "final_true_error_mm": mm(self.final_true_error_m),
            "final_true_error_deg": deg(self.final_true_error_rad),
            "open_loop_error_mm": mm(self.open_loop_error_m),
            "open_loop_error_deg": deg(self.open_loop_error_rad),
            "loop_rate_hz": round(float(self.loop_rate_hz), 3),
            "step_rate_with_render_hz": round(float(self.step_rate_hz), 3),
            "loop_rate_cpu_hz": round(float(self.loop_rate_cpu_hz), 3),
            "step_rate_with_render_cpu_hz": round(float(self.step_rate_cpu_hz), 3),
            "law": o.law,
            "gains": o.resolved_gains().to_dict(),
            "dt_s": o.dt_s,
            "tol_mm": o.tol_m * 1000,
            "tol_deg": float(np.degrees(o.tol_rad)),
            "settle_fraction": o.settle_fraction,
            "standoff_mm": o.standoff_m * 1000,
            "lost_steps": int(sum(not s.tool_found for s in self.steps)),
        }


def _dls(J: NDArray, u: NDArray, lam: float) -> NDArray:
    return J.T @ np.linalg.solve(J @ J.T + lam * np.eye(J.shape[0]), u)


def open_loop_error(
    robot: Robot, T_goal_measured: NDArray, T_goal_true: NDArray, q_seed: NDArray, axis_only: bool
) -> tuple[float, float]:
    """Where the open-loop approach ends: IK to the measured goal, FK there, compared with the true
    goal; ``(position error m, orientation error rad)``, nan when IK finds no solution.
    """
    from pickplace.ik.numerical import solve_ik

    r = solve_ik(robot, T_goal_measured, q_seed=q_seed)
    if not r.success:
        return float("nan"), float("nan")
    e = pose_error(robot.fk_tool(r.q), T_goal_true, axis_only)
    return float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))


class _WorldGeometry:
    """The board plate attached to the tool and the target at its measured pose, for the run only."""

    def __init__(self, wc: Workcell, measurer: StereoMeasurer) -> None:
        self.robot, self.m, self.spec = wc.robot, measurer.marker, measurer.spec
        self.target = False

    def __enter__(self) -> _WorldGeometry:
        import coal

        m = self.m
        la = (m.cols + 1) * m.square_m + 2 * m.margin_m
        lb = (m.rows + 1) * m.square_m + 2 * m.margin_m
        c = np.array([(m.cols - 1) * m.square_m / 2, (m.rows - 1) * m.square_m / 2, 0.0025])
        r = self.robot
        for n in (_PLATE, _TARGET):
            if n in r.attached_geometry_names() or n in r.world_geometry_names():
                r.remove_geometry(n)
        parent = r.model.frames[r.model.frames[r.tool_frame_id].parentFrame].name
        r.add_geometry(
            _PLATE, coal.Box(la, lb, 0.005), m.T_tool_board @ make_T(None, c), "tool", (r.tool_link, parent)
        )
        return self

    def place_target(self, T_base_obj: NDArray) -> None:
        if self.target:
            self.robot.remove_geometry(_TARGET)
        self.robot.add_geometry(_TARGET, object_geometry(self.spec), T_base_obj)
        self.target = True

    def __exit__(self, *exc) -> None:
        self.robot.remove_geometry(_PLATE)
        if self.target:
            self.robot.remove_geometry(_TARGET)


def run_servo(
    workcell: Workcell,
    grab: Callable[[NDArray, int], tuple[NDArray, NDArray]],
    measurer: StereoMeasurer,
    q0: NDArray,
    options: ServoOptions | None = None,
    T_base_obj_true: NDArray | None = None,
) -> ServoResult:
    """Servo the tool over a top grasp of the measurer's target.

    Parameters
    ----------
    workcell : Workcell
        The robot (kinematics, limits, collision world).
    grab : callable
        ``grab(q, step) -> (left, right)``: the stereo pair with the arm at ``q`` (BGR uint8).
    measurer : StereoMeasurer
    q0 : ndarray, shape (nq,)
        Start joints (collision-free).
    options : ServoOptions, optional
    T_base_obj_true : ndarray, shape (4, 4), optional
        The target's true pose (simulation): the true errors and the open-loop error are reported.

    Returns
    -------
    ServoResult
    """
    from pickplace.planning.planners import check_path

    o = options or ServoOptions()
    if T_base_obj_true is not None:
        T_base_obj_true = as_transform(T_base_obj_true, "T_base_obj_true")
    robot = workcell.robot
    q = robot.check_q(q0).copy()
    if not 0 < o.velocity_scale <= 1:
        raise InputError(f"`velocity_scale`: must be in (0, 1], got {o.velocity_scale}")
    if not 0 < o.settle_fraction <= 1:
        raise InputError(f"`settle_fraction`: must be in (0, 1], got {o.settle_fraction}")
    law = ControlLaw(
        o.law, o.resolved_gains(), o.dt_s, (3, 3), (o.max_speed_m_s, o.max_rot_rad_s), o.anti_windup
    )
    grasps = top_grasps(workcell, measurer.spec)
    axis_only = measurer.spec.shape == "cylinder"
    vmax = robot.velocity_limit * o.velocity_scale
    data = robot.model.createData()
    steps: list[ServoStep] = []
    targets: list[NDArray] = []
    grasp: Grasp | None = None
    T_goal = None
    ol = (float("nan"), float("nan"))
    reason, lost, best, since_best = "max_steps", 0, float("inf"), 0
    t_loop, t_step, c_loop, c_step = [], [], [], []
    nan = float("nan")

    def clock() -> None:
        t, c = time.perf_counter(), time.process_time()
        t_step.append(t - t0)
        t_loop.append(t - t1)
        c_step.append(c - c0)
        c_loop.append(c - c1)

    with _WorldGeometry(workcell, measurer) as world:
        for k in range(o.max_steps + 1):
            t0, c0 = time.perf_counter(), time.process_time()
            left, right = grab(q, k)
            t1, c1 = time.perf_counter(), time.process_time()
            tool = measurer.measure_tool(left, right, robot.fk_tool(q))
            T_obj = measurer.measure_target(left, right)
            if T_obj is not None:
                targets.append(T_obj)
                T_goal = None  # the estimate moved
            have = tool is not None and bool(targets)
            if have and grasp is None:
                grasp = choose_grasp(grasps, targets[0], tool.T_base_tool)
                world.place_target(targets[0])
                if T_base_obj_true is not None:
                    ol = open_loop_error(
                        robot,
                        goal_pose(targets[0], grasp, o.standoff_m),
                        goal_pose(T_base_obj_true, grasp, o.standoff_m),
                        q,
                        axis_only,
                    )
            if not have:
                lost += 1
                steps.append(
                    ServoStep(
                        k, k * o.dt_s, nan, nan, nan, nan, q.copy(), tool is not None, T_obj is not None
                    )
                )
                clock()
                if lost > o.max_lost:
                    reason = "lost"
                    break
                continue
            lost = 0
            if T_goal is None:
                T_goal = goal_pose(mean_pose(targets), grasp, o.standoff_m)
            e = pose_error(tool.T_base_tool, T_goal, axis_only)
            te = (nan, nan)
            if T_base_obj_true is not None:
                et = pose_error(robot.fk_tool(q), goal_pose(T_base_obj_true, grasp, o.standoff_m), axis_only)
                te = (float(np.linalg.norm(et[:3])), float(np.linalg.norm(et[3:])))
            ep, er = float(np.linalg.norm(e[:3])), float(np.linalg.norm(e[3:]))
            r = max(ep / o.tol_m, er / o.tol_rad)  # within the tolerances: r <= 1
            if r > 1:  # the noise floor is looked for within the tolerances only
                best, since_best = float("inf"), 0
            elif r < 0.95 * best:  # a real improvement: 5 % below the last one
                best, since_best = r, 0
            else:
                since_best += 1
            if r <= 1 and (r <= o.settle_fraction or since_best >= o.settle_steps or k == o.max_steps):
                steps.append(ServoStep(k, k * o.dt_s, ep, er, *te, q.copy(), True, T_obj is not None))
                clock()
                reason = "converged"
                break
            if k == o.max_steps:
                steps.append(ServoStep(k, k * o.dt_s, ep, er, *te, q.copy(), True, T_obj is not None))
                break
            u = law.update(e)
            J = pin.computeFrameJacobian(robot.model, data, q, robot.tool_frame_id, pin.LOCAL_WORLD_ALIGNED)
            qd = _dls(J, u, o.damping)
            s = float(min(1.0, np.min(vmax / np.maximum(np.abs(qd), 1e-12))))
            law.back_off(s)
            qn = np.clip(q + s * qd * o.dt_s, robot.lower, robot.upper)
            steps.append(
                ServoStep(
                    k, k * o.dt_s, ep, er, *te, q.copy(), True, T_obj is not None, law.saturated or s < 1
                )
            )
            ok, _ = check_path(robot, np.vstack([q, qn]))
            clock()
            if not ok:
                reason = "collision"
                break
            q = qn
    last = next((s for s in reversed(steps) if np.isfinite(s.error_m)), None)
    return ServoResult(
        converged=reason == "converged",
        reason=reason,
        steps=tuple(steps),
        grasp=grasp.name if grasp is not None else "",
        final_error_m=last.error_m if last else nan,
        final_error_rad=last.error_rad if last else nan,
        final_true_error_m=last.true_error_m if last else nan,
        final_true_error_rad=last.true_error_rad if last else nan,
        open_loop_error_m=ol[0],
        open_loop_error_rad=ol[1],
        loop_rate_hz=1.0 / float(np.median(t_loop)) if t_loop else nan,
        step_rate_hz=1.0 / float(np.median(t_step)) if t_step else nan,
        q_final=q.copy(),
        options=o,
        loop_rate_cpu_hz=1.0 / max(float(np.median(c_loop)), 1e-9) if c_loop else nan,
        step_rate_cpu_hz=1.0 / max(float(np.median(c_step)), 1e-9) if c_step else nan,
    )
