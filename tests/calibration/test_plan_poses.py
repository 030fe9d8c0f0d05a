"""plan-poses: feasibility of every planned pose, orientation spread, tour order, calibration accuracy.

Accuracy on the planned poses is checked with corner-level synthetic data (true rig, 0.2 px noise):
measured over seeds 0-3 of the noise at 20 planned poses: 0.015-0.047 mm / 0.0012-0.0043 deg.
"""

from __future__ import annotations

import numpy as np
import pytest

from _handeye_synth import synth_observations
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
from pickplace.calibration.poses import (
    _tour,
    board_view_check,
    plan_calibration_poses,
    read_poses_csv,
    write_poses_csv,
)
from pickplace.cli import main
from pickplace.errors import InputError
from pickplace.geometry import rotation_error_deg, translation_error


@pytest.fixture(scope="module")
def plan(ur5_table):
    return plan_calibration_poses(ur5_table, 12, seed=1)


def test_every_pose_feasible_and_visible(ur5_table, plan):
    r = ur5_table.robot
    assert plan.q.shape == (12, r.nq) and list(plan.joint_names) == r.joint_names
    for q in plan.q:
        assert r.within_limits(q) and not r.in_collision(q)
        assert board_view_check(ur5_table, q, margin_px=19.0, max_tilt_deg=45.5) is None
    # the planner removed its temporary board geometry again
    assert "_calibration_board" not in r.attached_geometry_names()


def test_orientation_spread_and_short_tour(ur5_table, plan):
    T = [ur5_table.robot.fk_tool(q) for q in plan.q]
    angles = [rotation_error_deg(a, b) for i, a in enumerate(T) for b in T[i + 1 :]]
    assert max(angles) > 90 and np.median(angles) > 30
    # no two poses nearly the same
    assert min(angles) + 1000 * min(translation_error(a, b) for i, a in enumerate(T) for b in T[i + 1 :]) > 5

    def length(Q):
        return np.linalg.norm(Q[0] - ur5_table.home) + np.sum(np.linalg.norm(np.diff(Q, axis=0), axis=1))

    rng = np.random.default_rng(0)
    rand = [length(plan.q[rng.permutation(len(plan.q))]) for _ in range(20)]
    assert length(plan.q) < min(rand)
    assert _tour(plan.q, ur5_table.home) == list(range(len(plan.q)))  # already 2-opt optimal


def test_planned_poses_calibrate_accurately(ur5_table, plan):
    rng = np.random.default_rng(5)
    obs = synth_observations(ur5_table, plan.q, rng, noise_px=0.2)
    r = calibrate_handeye(obs, ur5_table.stereo, ur5_table, HandEyeOptions(leave_one_out=False))
    assert 1000 * translation_error(r.T_base_cam, ur5_table.T_base_cam) < 0.2
    assert rotation_error_deg(r.T_base_cam, ur5_table.T_base_cam) < 0.01


def test_csv_roundtrip_and_cli(tmp_path, ur5_table, plan, capsys):
    p = write_poses_csv(tmp_path / "poses.csv", plan)
    assert p.read_text().splitlines()[0] == ",".join(ur5_table.robot.joint_names)
    np.testing.assert_allclose(read_poses_csv(p, ur5_table.robot.joint_names), plan.q, atol=1e-8)
    out = tmp_path / "cli.csv"
    assert main(["calibrate", "plan-poses", "--n", "4", "--seed", "2", "--out", str(out)]) == 0
    assert len(read_poses_csv(out)) == 4 and "4 poses" in capsys.readouterr().out
    with pytest.raises(InputError, match="at least 3"):
        plan_calibration_poses(ur5_table, 2)
