"""Stereo measurement of the tool's board and the target against the simulator's ground truth."""

import numpy as np
import pytest

from pickplace.geometry import invert, rotation_angle
from pickplace.servo import (
    ServoWorld,
    StereoMeasurer,
    choose_grasp,
    goal_pose,
    perturb_transform,
    pose_error,
    servo_marker,
    start_near,
    top_grasps,
)
from pickplace.workcell import load_workcell


@pytest.fixture(scope="module")
def setup():
    wc = load_workcell("ur5_table")
    m = servo_marker()
    world = ServoWorld(wc, m, seed=2)
    T_obj = world.T_base_obj("red_box")
    g = choose_grasp(top_grasps(wc, wc.object("red_box")), T_obj, wc.robot.fk_tool(wc.home))
    q = start_near(world, goal_pose(T_obj, g, 0.05), (0.0, 0.0, 0.0), 0.0)
    left, right = world.images(q, 0)
    return wc, m, world, T_obj, q, left, right


def test_tool_and_target_measured_against_ground_truth(setup):
    wc, m, world, T_obj, q, left, right = setup
    meas = StereoMeasurer(world.rig, wc.T_base_cam, wc, "red_box", m)
    tool = meas.measure_tool(left, right)
    assert tool is not None
    T_true = wc.robot.fk_tool(q)
    # measured: 0.15 mm, 0.03 deg (8x5 board, 1.1 m, 1280x720); bounds from seeds 1-3: <= 0.4 mm
    assert np.linalg.norm(tool.T_base_tool[:3, 3] - T_true[:3, 3]) < 0.6e-3
    assert np.degrees(rotation_angle(tool.T_base_tool[:3, :3].T @ T_true[:3, :3])) < 0.3
    assert tool.rms_m < 1e-3
    T_meas = meas.measure_target(left, right)
    assert T_meas is not None
    # the detector on a textured box: 0.1-1.2 mm over seeds 0-3
    assert np.linalg.norm(T_meas[:3, 3] - T_obj[:3, 3]) < 1.5e-3
    # the board is found again near where it was (the classic detector in a crop): same answer
    again = meas.measure_tool(left, right)
    assert np.linalg.norm(again.T_base_tool[:3, 3] - tool.T_base_tool[:3, 3]) < 0.2e-3


def test_calibration_error_cancels_in_the_tool_to_target_difference(setup):
    wc, m, world, T_obj, q, left, right = setup
    T_bad = perturb_transform(wc.T_base_cam, 0.005, np.radians(0.5), np.random.default_rng(3))
    assert np.linalg.norm(T_bad[:3, 3] - wc.T_base_cam[:3, 3]) == pytest.approx(0.005)
    assert np.degrees(rotation_angle(T_bad[:3, :3].T @ wc.T_base_cam[:3, :3])) == pytest.approx(0.5)
    good = StereoMeasurer(world.rig, wc.T_base_cam, wc, "red_box", m)
    bad = StereoMeasurer(world.rig, T_bad, wc, "red_box", m)
    tg, tb = good.measure_tool(left, right), bad.measure_tool(left, right)
    og, ob = good.measure_target(left, right), bad.measure_target(left, right)
    # each measurement moves by about the calibration error (the camera is 1.1 m away) ...
    assert np.linalg.norm(tb.T_base_tool[:3, 3] - tg.T_base_tool[:3, 3]) > 4e-3
    # ... the difference between them is only turned by 0.5 deg: its length stays
    dg = og[:3, 3] - tg.T_base_tool[:3, 3]
    db = ob[:3, 3] - tb.T_base_tool[:3, 3]
    assert np.linalg.norm(db) == pytest.approx(np.linalg.norm(dg), abs=0.1e-3)
    assert np.linalg.norm(db - dg) < np.radians(0.5) * np.linalg.norm(dg) + 0.2e-3


def test_pose_error_axis_only_ignores_the_turn_about_the_approach():
    from pickplace.geometry import make_T, rpy_to_R

    T1 = make_T(rpy_to_R([np.pi, 0, 0]), [0.1, 0.2, 0.3])
    T2 = T1 @ make_T(rpy_to_R([0, 0, 0.7]), [0, 0, 0])
    assert np.linalg.norm(pose_error(T1, T2)[3:]) == pytest.approx(0.7)
    assert np.linalg.norm(pose_error(T1, T2, axis_only=True)[3:]) < 1e-12
    T3 = T1 @ make_T(rpy_to_R([0.2, 0, 0]), [0, 0, 0])
    assert np.linalg.norm(pose_error(T1, T3, axis_only=True)[3:]) == pytest.approx(0.2)
    e = pose_error(T1, invert(invert(T3)))
    assert np.linalg.norm(e[:3]) < 1e-12
