"""The robot in the images: meshes and spheres in the z-buffer, the arm hiding the board, and hand-eye
naming the sample whose board the arm hides.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pickplace.camera import Camera
from pickplace.geometry import invert, make_T
from pickplace.io import read_yaml
from pickplace.sim.render import BoxPrim, MeshPrim, Renderer, RenderOptions, SpherePrim
from pickplace.sim.robot_render import LINK_BGR, ROBOT_IDENT, robot_drawing
from pickplace.sim.scene import obstacle_prims
from pickplace.sim.session import SessionSimOptions, simulate_calibration_session
from pickplace.sim.stereo import board_prim

QUIET = RenderOptions(noise_sigma=0.0)
SB_FLAGS = cv2.CALIB_CB_EXHAUSTIVE | cv2.CALIB_CB_ACCURACY
# A UR5 configuration (found by a random search) where the forearm crosses the left and right cameras'
# view of the marker board: 6 and 12 of its 40 inner corners hidden; without the arm drawn the board is
# found in both images.
Q_ARM_OVER_BOARD = [-3.0667, -0.4149, 1.2521, -4.2946, 1.2439, -0.3214]


def _camera(w=240, h=180, f=300.0):
    return Camera(np.array([[f, 0, (w - 1) / 2], [0, f, (h - 1) / 2], [0, 0, 1.0]]), np.zeros(5), (w, h))


def _cube_mesh(s: float):
    V = np.array([[x, y, z] for x in (-s, s) for y in (-s, s) for z in (-s, s)]) / 2
    F = []
    for ax in range(3):
        for sgn in (0, 1):
            idx = [i for i in range(8) if ((i >> (2 - ax)) & 1) == sgn]
            a, b, c, d = idx  # a square face: split along its diagonal a-d
            F += [[a, b, d], [a, d, c]]
    return V, np.array(F)


def test_mesh_cube_matches_box_and_takes_part_in_depth():
    r = Renderer(_camera(), 2)
    T = make_T(np.eye(3), [0.0, 0.0, 1.0]) @ make_T(cv2.Rodrigues(np.array([0.4, 0.5, 0.1]))[0], [0, 0, 0])
    V, F = _cube_mesh(0.2)
    _, ids_box = r.render(
        [BoxPrim(T, (0.2, 0.2, 0.2), (200, 50, 50), ident=1)], np.eye(4), QUIET, return_ids=True
    )
    _, ids_mesh = r.render([MeshPrim(T, V, F, (200, 50, 50), ident=1)], np.eye(4), QUIET, return_ids=True)
    a, b = ids_box == 1, ids_mesh == 1
    assert a.sum() > 1000 and (a & b).sum() / (a | b).sum() > 0.97
    # a mesh in front of a box hides it, whichever is drawn first; behind it, it is hidden
    near = make_T(np.eye(3), [0.0, 0.0, 0.7])
    far = make_T(np.eye(3), [0.0, 0.0, 1.5])
    for order in (1, -1):
        prims = [
            BoxPrim(T, (0.2, 0.2, 0.2), (200, 50, 50), ident=1),
            MeshPrim(near, *_cube_mesh(0.05), (0, 0, 200), ident=2),
        ]
        _, ids = r.render(prims[::order], np.eye(4), QUIET, return_ids=True)
        assert ids[90, 120] == 2 and (ids == 2).sum() > 100
        prims = [
            BoxPrim(T, (0.2, 0.2, 0.2), (200, 50, 50), ident=1),
            MeshPrim(far, *_cube_mesh(0.05), (0, 0, 200), ident=2),
        ]
        _, ids = r.render(prims[::order], np.eye(4), QUIET, return_ids=True)
        assert (ids == 2).sum() == 0


def test_sphere_projects_to_its_disc():
    cam = _camera()
    r = Renderer(cam, 2)
    _, ids = r.render(
        [SpherePrim(make_T(np.eye(3), [0.0, 0.0, 1.0]), 0.1, (90, 90, 90), ident=3)],
        np.eye(4),
        QUIET,
        return_ids=True,
    )
    # the silhouette of a sphere of radius r at distance d is a disc of radius f r / sqrt(d^2 - r^2)
    rad = 300.0 * 0.1 / np.sqrt(1.0 - 0.01)
    assert (ids == 3).sum() == pytest.approx(np.pi * rad**2, rel=0.02)


def test_arm_hides_the_board_behind_it(ur5_table):
    wc = ur5_table
    cam = wc.stereo.left.scaled(0.5)
    r = Renderer(cam, 2)
    T_cam_base = invert(wc.T_base_cam)
    q = np.array(Q_ARM_OVER_BOARD)
    T_base_board = wc.robot.fk_tool(q) @ wc.marker.T_tool_board
    prims = [*obstacle_prims(wc), board_prim(wc.marker, T_base_board, ident=1)]
    arm = robot_drawing(wc.robot).prims(q)
    img0, ids0 = r.render(prims, T_cam_base, QUIET, return_ids=True)
    img1, ids1 = r.render(prims + arm, T_cam_base, QUIET, return_ids=True)
    P = wc.marker.object_points() @ (T_cam_base @ T_base_board)[:3, :3].T + (T_cam_base @ T_base_board)[:3, 3]
    uv = np.rint(cam.project(P)).astype(int)
    on_board0 = ids0[uv[:, 1], uv[:, 0]] == 1
    under_arm = ids1[uv[:, 1], uv[:, 0]] == ROBOT_IDENT
    assert on_board0.all() and 3 <= under_arm.sum() < 40
    # a hidden corner's pixel is link-coloured: grey-blue LINK_BGR times a shade, not board black/white
    for u, v in uv[under_arm]:
        px = img1[v, u].astype(float)
        k = px / np.array(LINK_BGR, float)
        assert np.ptp(k) < 0.05 and 0.4 < k.mean() < 1.05, px
    g0, g1 = cv2.cvtColor(img0, cv2.COLOR_BGR2GRAY), cv2.cvtColor(img1, cv2.COLOR_BGR2GRAY)
    assert cv2.findChessboardCornersSB(g0, (wc.marker.cols, wc.marker.rows), flags=SB_FLAGS)[0]
    assert not cv2.findChessboardCornersSB(g1, (wc.marker.cols, wc.marker.rows), flags=SB_FLAGS)[0]


def test_handeye_names_the_sample_the_arm_hides(ur5_table, tmp_path):
    from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
    from pickplace.camera import StereoRig

    wc = ur5_table
    good = simulate_calibration_session(wc, 6, 3, tmp_path / "g", SessionSimOptions(image_scale=0.5))
    Q = [s["q_true"] for s in read_yaml(good / "ground_truth.yaml")["samples"]]
    Q.insert(2, Q_ARM_OVER_BOARD)
    out = simulate_calibration_session(
        wc,
        0,
        3,
        tmp_path / "s",
        SessionSimOptions(image_scale=0.5, joints=np.array(Q), check_occlusion=False),
    )
    gt = read_yaml(out / "ground_truth.yaml")
    hidden = [s["hidden_corners"] for s in gt["samples"]]
    assert hidden[2][0] > 0 and hidden[2][1] > 0 and all(h == [0, 0] for k, h in enumerate(hidden) if k != 2)

    def cam(c):
        return Camera(np.array(c["K"]), np.array(c["D"]), tuple(c["image_size"]))

    rig = StereoRig(cam(gt["left"]), cam(gt["right"]), np.array(gt["R"]), np.array(gt["T"]).reshape(3))
    res = calibrate_handeye(
        out, rig, wc, HandEyeOptions(leave_one_out=False, compare_opencv=False, ransac_iterations=60)
    )
    assert [i for i, _ in res.rejected] == [2]
    assert "board not found" in dict(res.rejected)[2]
    T_true = wc.T_base_cam
    assert np.linalg.norm(res.T_base_cam[:3, 3] - T_true[:3, 3]) < 0.5e-3
