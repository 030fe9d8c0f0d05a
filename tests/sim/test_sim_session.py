"""simulate_calibration_session: a readable session, boards where the ground truth says, bad samples."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pickplace.calibration.session import read_session
from pickplace.geometry import invert, rotation_error_deg
from pickplace.io import read_yaml
from pickplace.sim.render import RenderOptions
from pickplace.sim.session import SessionSimOptions, board_geometry_attached, simulate_calibration_session

SB_FLAGS = cv2.CALIB_CB_EXHAUSTIVE | cv2.CALIB_CB_ACCURACY


@pytest.fixture(scope="module")
def session(ur5_table, tmp_path_factory):
    opt = SessionSimOptions(
        image_scale=0.5,
        render=RenderOptions(noise_sigma=0.0),
        joint_noise_rad=1e-4,
        n_not_visible=1,
        n_mispaired=1,
    )
    out = simulate_calibration_session(ur5_table, 7, 3, tmp_path_factory.mktemp("s") / "sess", opt)
    return out, read_session(out), read_yaml(out / "ground_truth.yaml")


def test_session_truth_consistent(ur5_table, session):
    out, s, gt = session
    wc = ur5_table
    assert len(s.samples) == len(gt["samples"]) == 8
    assert s.joint_names == tuple(wc.robot.joint_names) and s.pattern == (wc.marker.cols, wc.marker.rows)
    assert [g["bad"] for g in gt["samples"]].count("not_visible") == 1
    assert [g["bad"] for g in gt["samples"]].count("mispaired") == 1
    assert np.allclose(gt["T_tool_board"], wc.marker.T_tool_board)
    good = [g for g in gt["samples"] if g["bad"] is None]
    with board_geometry_attached(wc):
        for g, smp in zip(gt["samples"], s.samples, strict=True):
            q = np.array(g["q_true"])
            T = invert(wc.T_base_cam) @ wc.robot.fk_tool(q) @ wc.marker.T_tool_board
            assert np.allclose(T, g["T_cam_board"], atol=1e-9)
            assert wc.robot.is_collision_free(q)  # with the board plate on the tool
            dq = np.abs(smp.q - q).max()
            if g["bad"] == "mispaired":
                others = [np.array(o["q_true"]) for o in gt["samples"] if o["index"] != g["index"]]
                assert dq > 0.1 and min(np.abs(smp.q - o).max() for o in others) < 1e-3
            else:
                assert dq < 6e-4  # 6 sigma of the encoder noise
    # wide orientation spread (hand-eye accuracy comes from it)
    Rs = [np.array(g["T_cam_board"]) for g in good]
    spread = max(rotation_error_deg(a, b) for a in Rs for b in Rs)
    assert spread > 45, spread


def test_session_boards_where_truth_says(session):
    out, s, gt = session
    b = gt["board"]
    j, i = np.mgrid[0 : b["rows"], 0 : b["cols"]]
    objp = np.column_stack([i.ravel(), j.ravel(), np.zeros(i.size)]) * b["square_m"]
    R, T = np.array(gt["R"]), np.array(gt["T"])
    errs = []
    for g, smp in zip(gt["samples"], s.samples, strict=True):
        found = []
        for side, path in (("left", smp.left_path), ("right", smp.right_path)):
            img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
            ok, c = cv2.findChessboardCornersSB(img, (b["cols"], b["rows"]), flags=SB_FLAGS)
            found.append(ok)
            if not ok or g["bad"] == "not_visible":
                continue
            Tcb = np.array(g["T_cam_board"])
            if side == "right":
                Tcb = np.vstack([np.column_stack([R, T]), [0, 0, 0, 1]]) @ Tcb
            ref, _ = cv2.projectPoints(
                objp,
                cv2.Rodrigues(Tcb[:3, :3])[0],
                Tcb[:3, 3],
                np.array(gt[side]["K"]),
                np.array(gt[side]["D"]),
            )
            errs.append(np.median(np.linalg.norm(c.reshape(-1, 2) - ref.reshape(-1, 2), axis=1)))
        if g["bad"] == "not_visible":
            assert not all(found)
        else:
            assert all(found), f"sample {g['index']}: board not found"
    # half-size images: measured 0.02-0.08 px per view
    assert max(errs) < 0.2 and np.median(errs) < 0.08, errs


def test_session_from_given_joints(ur5_table, session, tmp_path):
    _, _, gt = session
    Q = np.array([g["q_true"] for g in gt["samples"][:3]])
    opt = SessionSimOptions(image_scale=0.25, joints=Q)
    out = simulate_calibration_session(ur5_table, 0, 1, tmp_path / "j", opt)
    gt2 = read_yaml(out / "ground_truth.yaml")
    for a, b in zip(gt["samples"][:3], gt2["samples"], strict=True):
        assert np.allclose(a["T_cam_board"], b["T_cam_board"])
        assert (b["bad"] == "not_visible") == (a["bad"] == "not_visible")
    assert np.allclose(np.array([smp.q for smp in read_session(out).samples]), Q)


def test_session_deterministic(ur5_table, tmp_path):
    opt = SessionSimOptions(image_scale=0.25, joint_noise_rad=1e-3, n_mispaired=1)
    a = simulate_calibration_session(ur5_table, 3, 9, tmp_path / "a", opt)
    b = simulate_calibration_session(ur5_table, 3, 9, tmp_path / "b", opt)
    assert (a / "samples.csv").read_bytes() == (b / "samples.csv").read_bytes()
    assert (a / "left" / "0002.png").read_bytes() == (b / "left" / "0002.png").read_bytes()
    assert read_yaml(a / "ground_truth.yaml")["samples"] == read_yaml(b / "ground_truth.yaml")["samples"]
