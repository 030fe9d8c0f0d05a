"""simulate_stereo_calibration: every board found, corners at the ground-truth projections."""

from __future__ import annotations

import cv2
import numpy as np
import yaml

from pickplace.io import read_yaml
from pickplace.sim.render import RenderOptions
from pickplace.sim.stereo import StereoSimOptions, simulate_stereo_calibration

SB_FLAGS = cv2.CALIB_CB_EXHAUSTIVE | cv2.CALIB_CB_ACCURACY  # NORMALIZE_IMAGE costs SB accuracy


def test_stereo_calibration_images_match_truth(ur5_table, tmp_path):
    # full size: at half size the far boards' squares are ~6 px and SB's own error grows to ~0.06 px
    opt = StereoSimOptions(render=RenderOptions(gray=True, noise_sigma=0.0))
    out = simulate_stereo_calibration(ur5_table, 9, 4, tmp_path / "sc", opt)
    gt = read_yaml(out / "ground_truth.yaml")
    assert gt["left"]["image_size"] == [1280, 720] and len(gt["views"]) == 9
    b = gt["board"]
    j, i = np.mgrid[0 : b["rows"], 0 : b["cols"]]
    objp = np.column_stack([i.ravel(), j.ravel(), np.zeros(i.size)]) * b["square_m"]
    R, T = np.array(gt["R"]), np.array(gt["T"])
    errs, reach = [], []
    for side in ("left", "right"):
        K, D = np.array(gt[side]["K"]), np.array(gt[side]["D"])
        for v in gt["views"]:
            Tcb = np.array(v["T_cam_board"])
            if side == "right":
                Tcb = np.vstack([np.column_stack([R, T]), [0, 0, 0, 1]]) @ Tcb
            img = cv2.imread(str(out / side / f"{v['index']:04d}.png"), cv2.IMREAD_UNCHANGED)
            assert img.ndim == 2
            ok, c = cv2.findChessboardCornersSB(img, (b["cols"], b["rows"]), flags=SB_FLAGS)
            assert ok, f"{side} view {v['index']}: board not found"
            ref, _ = cv2.projectPoints(objp, cv2.Rodrigues(Tcb[:3, :3])[0], Tcb[:3, 3], K, D)
            e = np.linalg.norm(c.reshape(-1, 2) - ref.reshape(-1, 2), axis=1)
            assert np.median(e) < 0.3, f"{side} view {v['index']}: wrong order or misplaced corners"
            errs.append(e)
            reach.append(ref.reshape(-1, 2))
    # measured: median 0.03-0.04 px over all corners (SB's own bias on tilted boards dominates)
    assert np.median(np.concatenate(errs)) < 0.05
    # corners reach towards all four image corners (distortion fit)
    p = np.concatenate(reach)
    w, h = gt["left"]["image_size"]
    for cx, cy in ((0, 0), (w, 0), (0, h), (w, h)):
        assert np.min(np.hypot(p[:, 0] - cx, p[:, 1] - cy)) < 0.2 * w


def test_stereo_calibration_deterministic(ur5_table, tmp_path):
    opt = StereoSimOptions(image_scale=0.25)
    a = simulate_stereo_calibration(ur5_table, 2, 11, tmp_path / "a", opt)
    b = simulate_stereo_calibration(ur5_table, 2, 11, tmp_path / "b", opt)
    for f in ("left/0000.png", "right/0001.png"):
        assert (a / f).read_bytes() == (b / f).read_bytes()
    ga, gb = (yaml.safe_load((d / "ground_truth.yaml").read_text()) for d in (a, b))
    assert ga["views"] == gb["views"]
