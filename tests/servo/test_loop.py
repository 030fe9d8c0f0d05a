"""The servo loop in the default workcell: convergence, limits, outputs, calibration error."""

import csv

import numpy as np
import pytest
import yaml

from pickplace.servo.loop import ServoResult
from pickplace.stages import servo_stage
from pickplace.workcell import load_workcell

# the bound on the TRUE final error (FK against the true goal): the loop settles to 0.2 mm measured; the
# measurements themselves leave 0.1-0.8 mm (the tool-to-goal difference at the goal, seeds 0-19)
TRUE_BOUND_M = 1.0e-3


def _check_run(res: ServoResult, robot) -> None:
    assert res.converged, res.reason
    assert res.final_error_m <= 1e-3 and res.final_error_rad <= np.radians(1.0)
    assert res.final_true_error_m < TRUE_BOUND_M
    Q = np.array([s.q for s in res.steps])
    assert np.all(Q >= robot.lower - 1e-9) and np.all(Q <= robot.upper + 1e-9)
    qdot = np.abs(np.diff(Q, axis=0)) / res.options.dt_s
    assert np.all(qdot <= res.options.velocity_scale * robot.velocity_limit + 1e-9)
    # the measured and true errors fall together
    e = np.array([s.true_error_m for s in res.steps])
    assert e[-1] < 0.1 * e[0]


def test_servo_from_near_the_goal_converges(tmp_path):
    out = tmp_path / "servo"
    r = servo_stage(out, "ur5_table", "red_box", start="near", seed=0)
    res = r.result
    _check_run(res, load_workcell("ur5_table").robot)
    assert res.n_steps <= 15
    assert res.grasp.startswith("top_")
    summary = yaml.safe_load((out / "summary.yaml").read_text())
    assert summary["converged"] is True and summary["steps"] == res.n_steps
    assert summary["law"] == "p" and summary["gains"]["kp"] == 8.0
    assert summary["injected_calibration_error"] == {"mm": 0.0, "deg": 0.0}
    assert summary["loop_rate_hz"] > 0
    assert summary["final_true_error_mm"] == pytest.approx(res.final_true_error_m * 1000, abs=1e-3)
    rows = list(csv.DictReader((out / "steps.csv").open()))
    assert len(rows) == res.n_steps + 1
    assert float(rows[-1]["error_mm"]) <= 1.0
    assert "shoulder_pan_joint" in rows[0]
    assert (out / "error.png").stat().st_size > 1000


def test_servo_with_calibration_error_converges_where_open_loop_misses(tmp_path):
    # T_base_cam off by 5 mm / 0.5 deg (direction from the seed) for the measurements only
    r = servo_stage(
        tmp_path / "s", "ur5_table", "red_box", start="near", seed=1, calib_error_mm=5.0, calib_error_deg=0.5
    )
    res = r.result
    _check_run(res, load_workcell("ur5_table").robot)
    assert res.open_loop_error_m >= 4e-3
    assert res.final_true_error_m < res.open_loop_error_m / 4


def test_servo_to_the_can_with_calibration_error_ends_within_1mm_of_the_truth(tmp_path):
    # the untextured can is fitted on the table, which the measurer takes through the tool's board and
    # the joints: through the wrong T_base_cam it was 2-6 mm off
    r = servo_stage(
        tmp_path / "s", "ur5_table", "blue_can", start="near", seed=5, calib_error_mm=5.0, calib_error_deg=0.5
    )
    res = r.result
    _check_run(res, load_workcell("ur5_table").robot)
    assert res.final_error_m <= 0.2e-3  # settled well inside the tolerance
    assert res.open_loop_error_m >= 4e-3
    assert res.final_true_error_m < 1e-3


@pytest.mark.slow
@pytest.mark.parametrize("seed", [3, 4])
def test_servo_from_a_random_start_with_calibration_error(tmp_path, seed):
    r = servo_stage(
        tmp_path / "s", "ur5_table", "green_box", seed=seed, calib_error_mm=5.0, calib_error_deg=0.5, law="pi"
    )
    _check_run(r.result, load_workcell("ur5_table").robot)
    assert r.result.open_loop_error_m >= 4e-3
