"""Stereo measurement of the tool's board and the target against the simulator's ground truth."""

import numpy as np
import pytest

from pickplace.geometry import invert, make_T, rotation_angle, rpy_to_R
from pickplace.servo import (
    ServoWorld,
    StereoMeasurer,
    TablePlane,
    choose_grasp,
    goal_pose,
    perturb_transform,
    pose_error,
    servo_marker,
    snap_to_table,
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
    # off by 5 mm / 0.5 deg: the measurer's calibration only, the images are rendered with the true one
    T_bad = perturb_transform(wc.T_base_cam, 0.005, np.radians(0.5), np.random.default_rng(3))
    return wc, m, world, T_obj, q, left, right, T_bad


def test_tool_and_target_measured_against_ground_truth(setup):
    wc, m, world, T_obj, q, left, right, _ = setup
    meas = StereoMeasurer(world.rig, wc.T_base_cam, wc, "red_box", m)
    tool = meas.measure_tool(left, right, wc.robot.fk_tool(q))
    assert tool is not None
    T_true = wc.robot.fk_tool(q)
    # the board fitted to both images' corners: TCP 0.01-0.15 mm, tilt 0.003-0.05 deg over 60 poses of
    # seeds 0-19 (the rigid fit of the triangulated corners alone: up to 0.56 mm and 0.32 deg)
    assert np.linalg.norm(tool.T_base_tool[:3, 3] - T_true[:3, 3]) < 0.25e-3
    assert np.degrees(rotation_angle(tool.T_base_tool[:3, :3].T @ T_true[:3, :3])) < 0.1
    assert tool.rms_m < 1e-3 and tool.reproj_px < 0.2
    T_meas = meas.measure_target(left, right)
    assert T_meas is not None
    # a textured box put on the table: its goal 0.07-0.7 mm from the truth over seeds 0-19
    g = choose_grasp(top_grasps(wc, wc.object("red_box")), T_obj, T_true)
    e = goal_pose(T_meas, g, 0.05)[:3, 3] - goal_pose(T_obj, g, 0.05)[:3, 3]
    assert np.linalg.norm(e) < 0.8e-3
    # the board is found again near where it was (the classic detector in a crop): same answer
    again = meas.measure_tool(left, right)
    assert np.linalg.norm(again.T_base_tool[:3, 3] - tool.T_base_tool[:3, 3]) < 0.1e-3
    assert again.T_cam_base is None  # no joints given: no estimate of the base frame


def test_the_table_through_the_tool_is_free_of_the_calibration_error(setup):
    wc, m, world, _, q, left, right, T_bad = setup
    meas = StereoMeasurer(world.rig, T_bad, wc, "blue_can", m)
    assert meas.table is None and meas.measure_target(left, right) is None  # no tool seen yet
    tool = meas.measure_tool(left, right, wc.robot.fk_tool(q))
    T_cam_base_true = invert(wc.T_base_cam)
    # the base frame in the camera frame through the board and the joints: 5 mm / 0.5 deg off through
    # the calibration, here within 0.2 mm / 0.05 deg
    d = invert(T_cam_base_true) @ tool.T_cam_base
    assert np.linalg.norm(d[:3, 3]) < 0.2e-3 and np.degrees(rotation_angle(d[:3, :3])) < 0.05
    T_can = world.T_base_obj("blue_can")
    p_table = T_cam_base_true @ np.r_[T_can[:2, 3], wc.table.z_top, 1.0]
    assert abs(meas.table.height(p_table[:3])[0]) < 0.1e-3
    through_calibration = TablePlane.from_base(invert(T_bad), wc)
    assert abs(through_calibration.height(p_table[:3])[0]) > 1e-3
    # the can fitted on that table: within 0.5 mm in the camera frame; through the wrong calibration's
    # table (the detector's own way) 5 mm off
    T_cam_can = T_cam_base_true @ T_can
    T_meas = invert(T_bad) @ meas.measure_target(left, right)
    assert np.linalg.norm(T_meas[:3, 3] - T_cam_can[:3, 3]) < 0.5e-3
    assert np.degrees(np.arccos(T_meas[:3, 2] @ T_cam_can[:3, 2])) < 0.1
    old = StereoMeasurer(world.rig, T_bad, wc, "blue_can", m, table_from="calibration")
    T_old = invert(T_bad) @ old.measure_target(left, right)
    assert np.linalg.norm(T_old[:3, 3] - T_cam_can[:3, 3]) > 2e-3


def test_calibration_error_cancels_in_the_tool_to_target_difference(setup):
    wc, m, world, T_obj, q, left, right, T_bad = setup
    assert np.linalg.norm(T_bad[:3, 3] - wc.T_base_cam[:3, 3]) == pytest.approx(0.005)
    assert np.degrees(rotation_angle(T_bad[:3, :3].T @ wc.T_base_cam[:3, :3])) == pytest.approx(0.5)
    T_fk = wc.robot.fk_tool(q)
    for target in ("red_box", "blue_can"):
        good = StereoMeasurer(world.rig, wc.T_base_cam, wc, target, m)
        bad = StereoMeasurer(world.rig, T_bad, wc, target, m)
        tg, tb = good.measure_tool(left, right, T_fk), bad.measure_tool(left, right, T_fk)
        og, ob = good.measure_target(left, right), bad.measure_target(left, right)
        # each measurement moves by about the calibration error (the camera is 1.1 m away) ...
        assert np.linalg.norm(tb.T_base_tool[:3, 3] - tg.T_base_tool[:3, 3]) > 4e-3
        assert np.linalg.norm(ob[:3, 3] - og[:3, 3]) > 4e-3
        # ... the difference between them is only turned by 0.5 deg: its length stays
        dg = og[:3, 3] - tg.T_base_tool[:3, 3]
        db = ob[:3, 3] - tb.T_base_tool[:3, 3]
        assert np.linalg.norm(db) == pytest.approx(np.linalg.norm(dg), abs=0.05e-3), target
        assert np.linalg.norm(db - dg) < np.radians(0.5) * np.linalg.norm(dg) + 0.05e-3, target


def test_snap_to_table_moves_a_box_along_its_line_of_sight_onto_the_table():
    wc = load_workcell("ur5_table")
    spec = wc.object("red_box")
    h = spec.size[2]
    plane = TablePlane(np.array([0.0, -0.6, -0.8]), np.array([0.1, 0.2, 1.0]))
    n = plane.normal_cam
    R = make_T(rpy_to_R([0.0, 0.0, 0.3]))[:3, :3]
    # a pose resting on the table, its z axis along the normal
    z = n
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.column_stack([x, y, z]) @ R
    T_rest = make_T(R, plane.point_cam + 0.05 * x + 0.02 * y + n * h / 2)
    top = T_rest[:3, 3] + n * h / 2
    # measured 2 mm too far along the ray through the top face's centre and tilted by 1 deg
    tilt = make_T(rpy_to_R([np.radians(1.0), 0.0, 0.0]))
    T_meas = make_T(T_rest[:3, :3] @ tilt[:3, :3], T_rest[:3, 3])
    T_meas[:3, 3] = top * (1 + 0.002 / np.linalg.norm(top)) - T_meas[:3, 2] * h / 2
    T = snap_to_table(T_meas, spec, plane, 0.01)
    assert np.allclose(T[:3, 2], n, atol=1e-12)
    assert plane.height(T[:3, 3] + T[:3, 2] * h / 2)[0] == pytest.approx(h, abs=1e-12)
    # the top face's centre stays on its ray, where the images put it
    c = T[:3, 3] + T[:3, 2] * h / 2
    assert np.linalg.norm(np.cross(c / np.linalg.norm(c), top / np.linalg.norm(top))) < 1e-5
    assert np.linalg.norm(T[:3, 3] - T_rest[:3, 3]) < 0.05e-3
    # a box 3 cm above the table (on something) is left as measured
    far = T_rest.copy()
    far[:3, 3] += n * 0.03
    assert snap_to_table(far, spec, plane, 0.01) is None


def test_pose_error_axis_only_ignores_the_turn_about_the_approach():
    T1 = make_T(rpy_to_R([np.pi, 0, 0]), [0.1, 0.2, 0.3])
    T2 = T1 @ make_T(rpy_to_R([0, 0, 0.7]), [0, 0, 0])
    assert np.linalg.norm(pose_error(T1, T2)[3:]) == pytest.approx(0.7)
    assert np.linalg.norm(pose_error(T1, T2, axis_only=True)[3:]) < 1e-12
    T3 = T1 @ make_T(rpy_to_R([0.2, 0, 0]), [0, 0, 0])
    assert np.linalg.norm(pose_error(T1, T3, axis_only=True)[3:]) == pytest.approx(0.2)
    e = pose_error(T1, invert(invert(T3)))
    assert np.linalg.norm(e[:3]) < 1e-12
