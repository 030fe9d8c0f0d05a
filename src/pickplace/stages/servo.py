"""The ``servo`` stage: visual servoing of the tool over a grasp of a target, in simulation.

Writes one output folder, built aside and moved into place whole (:func:`pickplace.io.atomic_output_dir`):
``steps.csv`` (one row per step: time, measured and true errors, joints), ``error.png`` (the errors
over time) and ``summary.yaml`` (converged, steps, final and open-loop errors, loop rates, law, gains,
the injected calibration error, provenance). A run that does not converge still writes them and fails
its check (exit 1); when the output folder already holds an earlier run, such a failed run writes next
to it, into ``<out>.failed``, and leaves the earlier one as it was.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, load, non_negative, positive, workcell_input
from pickplace.stages._result import StageCheckFailed, StageResult

if TYPE_CHECKING:
    from pickplace.servo.laws import Gains
    from pickplace.servo.loop import ServoResult

__all__ = ["servo_stage", "servo_csv_text"]


def _start(start: str | Sequence[float], world, goal_fn, rng, robot, target: str):
    from pickplace.servo.world import sample_start, start_near

    if isinstance(start, str):
        s = start.strip().lower()
        if s == "random":
            return sample_start(world, rng, target=target)
        if s == "near":
            return start_near(world, goal_fn())
        try:
            vals = [float(v) for v in start.replace(",", " ").split()]
        except ValueError:
            raise InputError(
                f"`start` '{start}': use random, near or the joints Q1,...,QN (radians)"
            ) from None
        start = vals
    q = robot.check_q(start)
    if not robot.within_limits(q):
        raise InputError(f"`start`: outside the joint limits: {'; '.join(robot.limit_violations(q))}")
    if not robot.is_collision_free(q):
        raise InputError("`start`: the robot is in collision there")
    if not world.board_visible(q, 0.0):
        raise InputError("`start`: the tool's board is not seen by both cameras there")
    return q


def servo_csv_text(result: ServoResult, joint_names: Sequence[str]) -> str:
    """The steps as CSV: step, time_s, error_mm, error_deg, true_error_mm, true_error_deg, tool_found,
    target_found, saturated, then one column per joint (radians).
    """
    import numpy as np

    head = ["step", "time_s", "error_mm", "error_deg", "true_error_mm", "true_error_deg"]
    head += ["tool_found", "target_found", "saturated", *joint_names]
    rows = [",".join(head)]
    for s in result.steps:
        vals = [
            str(s.step),
            f"{s.time_s:.4f}",
            f"{s.error_m * 1000:.4f}",
            f"{np.degrees(s.error_rad):.4f}",
            f"{s.true_error_m * 1000:.4f}",
            f"{np.degrees(s.true_error_rad):.4f}",
            str(int(s.tool_found)),
            str(int(s.target_found)),
            str(int(s.saturated)),
        ]
        rows.append(",".join(vals + [f"{v:.6f}" for v in s.q]))
    return "\n".join(rows) + "\n"


def _plot(path: Path, result: ServoResult, tol_mm: float, title: str) -> None:
    import numpy as np

    from pickplace.report import _plt, save_figure

    plt = _plt()
    t = np.array([s.time_s for s in result.steps])
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    a1.semilogy(t, [s.error_m * 1000 for s in result.steps], "o-", ms=3, label="measured")
    a1.semilogy(t, [s.true_error_m * 1000 for s in result.steps], "s--", ms=3, label="true")
    a1.axhline(tol_mm, color="k", lw=0.8, ls=":", label=f"tolerance {tol_mm:g} mm")
    if np.isfinite(result.open_loop_error_m):
        a1.axhline(result.open_loop_error_m * 1000, color="r", lw=0.8, label="open loop (true)")
    a1.set_ylabel("position error (mm)")
    a1.legend(fontsize=8)
    a1.set_title(title, fontsize=9)
    a2.plot(t, [np.degrees(s.error_rad) for s in result.steps], "o-", ms=3, label="measured")
    a2.plot(t, [np.degrees(s.true_error_rad) for s in result.steps], "s--", ms=3, label="true")
    a2.set_ylabel("orientation error (deg)")
    a2.set_xlabel("time (s)")
    a2.legend(fontsize=8)
    save_figure(path, fig)


def servo_stage(
    out: PathLike,
    workcell: WorkcellArg = None,
    target: str | None = None,
    *,
    law: str = "p",
    gains: str | Gains | None = None,
    tol_mm: float = 1.0,
    tol_deg: float = 1.0,
    max_steps: int = 150,
    calib_error_mm: float = 0.0,
    calib_error_deg: float = 0.0,
    seed: int = 0,
    start: str | Sequence[float] = "random",
    image_scale: float = 1.0,
    standoff_mm: float = 50.0,
) -> StageResult:
    """``servo``: close the loop on stereo measurements until the tool is over a grasp of ``target``.

    Parameters
    ----------
    out : path
        Output folder: ``steps.csv``, ``error.png``, ``summary.yaml``.
    workcell : str or path, optional
        Workcell YAML or shipped name (its rig, objects and robot).
    target : str
        The object to servo to (a scene of the workcell's objects is laid out by ``seed``).
    law : {"p", "pi", "pid"}
    gains : str or Gains, optional
        ``"kp=8,ki=4,kd=0.05"`` (any subset); default the law's.
    tol_mm, tol_deg : float
        Convergence tolerance on the measured error.
    max_steps : int
        Moves allowed.
    calib_error_mm, calib_error_deg : float
        Error injected into the measurer's ``T_base_cam`` (seeded random directions); the images are
        rendered with the true one.
    seed : int
        Scene, start, calibration error direction and image noise.
    start : str or sequence of float
        ``random`` (above the table), ``near`` (close to the goal) or the joints (radians).
    image_scale : float
        Render the rig scaled by this factor.
    standoff_mm : float
        The goal: the grasp's tool pose backed off this far along the approach axis.

    Returns
    -------
    StageResult
        ``outputs``: ``folder``, ``steps``, ``plot``, ``summary``; ``result``: the :class:`ServoResult`.

    Raises
    ------
    StageCheckFailed
        The run did not converge (its files are written all the same).
    """
    import numpy as np

    from pickplace.io import (
        atomic_output_dir,
        atomic_write_text,
        atomic_write_yaml,
        check_output_path,
        provenance,
    )
    from pickplace.servo.laws import Gains, parse_gains
    from pickplace.servo.loop import ServoOptions, run_servo
    from pickplace.servo.measure import StereoMeasurer, perturb_transform, servo_marker
    from pickplace.servo.world import ServoWorld, choose_grasp, goal_pose, top_grasps

    wc = load(workcell)
    if not target:
        raise InputError("`target`: name the object to servo to")
    names = [o.name for o in wc.objects]
    if target not in names:
        raise InputError(
            f"`target` '{target}': workcell {wc.name} has no such object (objects: {', '.join(names)})"
        )
    g = gains if isinstance(gains, Gains) else parse_gains(gains or "", law)
    positive("tol_mm", tol_mm)
    positive("tol_deg", tol_deg)
    positive("image_scale", image_scale)
    non_negative("calib_error_mm", calib_error_mm)
    non_negative("calib_error_deg", calib_error_deg)
    non_negative("standoff_mm", standoff_mm)
    if not (isinstance(max_steps, int) and max_steps >= 1):
        raise InputError(f"`max_steps`: must be a whole number >= 1, got {max_steps}")
    inputs = workcell_input(wc)
    out = check_output_path(out, inputs, folder=True)
    opt = ServoOptions(
        law=law,
        gains=g,
        tol_m=tol_mm / 1000,
        tol_rad=float(np.radians(tol_deg)),
        max_steps=max_steps,
        standoff_m=standoff_mm / 1000,
    )
    marker = servo_marker()
    world = ServoWorld(wc, marker, seed=seed, image_scale=image_scale)
    rng = np.random.default_rng([seed, 18])
    T_true = world.T_base_obj(target)
    spec = wc.object(target)

    def goal():
        return goal_pose(
            T_true, choose_grasp(top_grasps(wc, spec), T_true, wc.robot.fk_tool(wc.home)), opt.standoff_m
        )

    q0 = _start(start, world, goal, rng, wc.robot, target)
    T_meas = wc.T_base_cam
    if calib_error_mm or calib_error_deg:
        T_meas = perturb_transform(wc.T_base_cam, calib_error_mm / 1000, np.radians(calib_error_deg), rng)
    measurer = StereoMeasurer(world.rig, T_meas, wc, target, marker)
    res = run_servo(wc, world.images, measurer, q0, opt, T_true)
    summary: dict[str, Any] = res.summary()
    summary.update(
        workcell=wc.name,
        target=target,
        seed=int(seed),
        image_size=list(world.rig.left.image_size),
        injected_calibration_error={"mm": float(calib_error_mm), "deg": float(calib_error_deg)},
        T_base_cam_measured=np.asarray(T_meas).tolist(),
        q_start=q0.tolist(),
        q_final=res.q_final.tolist(),
        joint_names=list(wc.robot.joint_names),
        provenance=provenance({"workcell": wc.path} if wc.path else None),
    )
    dest = out
    if not res.converged and out.exists() and any(out.iterdir()):
        dest = check_output_path(out.with_name(out.name + ".failed"), inputs, folder=True)
    title = (
        f"{wc.name}: {target}, law {law.upper()} {g.to_dict()}, "
        f"calibration error {calib_error_mm:g} mm / {calib_error_deg:g} deg"
    )
    with atomic_output_dir(dest, inputs, kind="servo") as tmp:
        atomic_write_text(tmp / "steps.csv", servo_csv_text(res, wc.robot.joint_names))
        _plot(tmp / "error.png", res, tol_mm, title)
        atomic_write_yaml(tmp / "summary.yaml", summary)
    outputs = {
        "folder": dest,
        "steps": dest / "steps.csv",
        "plot": dest / "error.png",
        "summary": dest / "summary.yaml",
    }

    def fmt(v: float | None, unit: str) -> str:
        return "n/a" if v is None else f"{v:.2f} {unit}"

    lines = (
        f"servo {target} ({res.grasp}, law {law.upper()}): {summary['reason']} after {res.n_steps} steps",
        f"  final error {fmt(summary['final_error_mm'], 'mm')} / "
        f"{fmt(summary['final_error_deg'], 'deg')} measured, "
        f"{fmt(summary['final_true_error_mm'], 'mm')} / {fmt(summary['final_true_error_deg'], 'deg')} true",
        f"  open loop (measure once, go by kinematics): {fmt(summary['open_loop_error_mm'], 'mm')} true",
        f"  loop rate {res.loop_rate_hz:.1f} Hz (with rendering {res.step_rate_hz:.2f} Hz; by CPU time "
        f"{res.loop_rate_cpu_hz:.1f} / {res.step_rate_cpu_hz:.2f} Hz), "
        f"calibration error injected {calib_error_mm:g} mm / {calib_error_deg:g} deg",
        f"wrote steps.csv, error.png, summary.yaml to {dest}",
    )
    sr = StageResult(outputs, lines, (), res, ok=res.converged)
    if not res.converged:
        raise StageCheckFailed(
            f"servo did not converge within `tol_mm` {tol_mm:g} ({res.reason}); diagnostics in {dest}", sr
        )
    return sr
