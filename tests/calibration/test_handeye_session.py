"""Hand-eye end to end on a rendered capture session (pickplace.sim), with the TRUE stereo parameters
from ground_truth.yaml (so the test isolates the hand-eye stage from the stereo calibration).

Lean default run: one module-scoped session rendered at image_scale 0.5 (640x360), 12 poses + 2
mispaired + 1 hidden board, default sensor noise. Measured on this setup (seed 3): known mount
0.036 mm / 0.0027 deg, estimated mount 0.044 mm / 0.0029 deg (mount 0.017 mm / 0.017 deg, predicted
1-sigma 0.013 deg), plain SVD 0.60 mm / 0.038 deg, best OpenCV method 1.17 mm / 0.084 deg. The
1280x720, 20-sample matrix of the issue is in the slow test below and scripts/bench_handeye.py.
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import yaml

from pickplace.calibration.handeye import (
    HandEyeOptions,
    calibrate_handeye,
    observations_from_session,
    read_handeye,
)
from pickplace.camera import Camera, StereoRig, write_stereo_yaml
from pickplace.cli import main
from pickplace.geometry import make_T, rotation_error_deg, translation_error
from pickplace.io import read_yaml


def rig_from_truth(gt) -> StereoRig:
    def cam(c):
        return Camera(np.array(c["K"], float), np.array(c["D"], float), tuple(c["image_size"]))

    return StereoRig(
        cam(gt["left"]), cam(gt["right"]), np.array(gt["R"], float), np.array(gt["T"], float).reshape(3)
    )


def err(T, Tt):
    return 1000 * translation_error(T, Tt), rotation_error_deg(T, Tt)


def render(tmp_path_factory, ur5_table, name, n, seed, **kw):
    from pickplace.sim.session import SessionSimOptions, simulate_calibration_session

    out = tmp_path_factory.mktemp(name) / "session"
    d = simulate_calibration_session(ur5_table, n, seed, out, SessionSimOptions(**kw))
    gt = read_yaml(d / "ground_truth.yaml")
    return d, gt, rig_from_truth(gt)


@pytest.fixture(scope="module")
def session(tmp_path_factory, ur5_table):
    return render(
        tmp_path_factory, ur5_table, "he_session", 12, 3, image_scale=0.5, n_mispaired=2, n_not_visible=1
    )


@pytest.fixture(scope="module")
def observations(session, ur5_table):
    d, gt, rig = session
    m = ur5_table.marker
    return observations_from_session(d, rig, (m.cols, m.rows), ur5_table.robot.joint_names)


def bad_of(gt, kind):
    return sorted(s["index"] for s in gt["samples"] if s["bad"] == kind)


def test_cli_known_mount_end_to_end(tmp_path, session, ur5_table, capsys):
    d, gt, rig = session
    stereo = write_stereo_yaml(tmp_path / "stereo.yaml", rig)
    out, rep = tmp_path / "handeye.yaml", tmp_path / "report.md"
    assert (
        main(
            [
                "calibrate",
                "handeye",
                "--session",
                str(d),
                "--stereo",
                str(stereo),
                "--out",
                str(out),
                "--report",
                str(rep),
                "--no-loo",
            ]
        )
        == 0
    )
    f = read_handeye(out)
    dt, dr = err(f.T_base_cam, np.array(gt["T_base_cam"]))
    assert dt < 0.2 and dr < 0.01, (dt, dr)
    rejected = {r["index"]: r["reason"] for r in f.data["samples_rejected"]}
    for i in bad_of(gt, "mispaired"):
        assert "mispaired" in rejected[i]
    for i in bad_of(gt, "not_visible"):
        assert rejected[i].startswith("board not found")
    # at 640x360 a strongly tilted board may be missed by the detector: only named reasons
    assert all(("mispaired" in r) or r.startswith("board not found") for r in rejected.values())
    assert len(f.data["samples_used"]) >= 8
    svd = f.data["alternatives"]["svd_corners"]
    assert svd["d_mm"] > 3 * dt  # the plain SVD figure is in the file (and the report) beside ours
    ins = f.data["inputs"]["inputs"]
    assert ins["stereo"]["sha256"] and ins["session_samples"]["sha256"] and ins["workcell"]["sha256"]
    assert len(f.data["inputs"]["session_images_sha256"]) == 64
    text = rep.read_text()
    assert "svd_corners" in text and "opencv_rwhe_shah" in text and "Rejected samples" in text
    assert (tmp_path / "report_residuals.png").stat().st_size > 1000
    assert "rejected sample" in capsys.readouterr().out


def test_estimated_mount_and_opencv(session, observations, ur5_table):
    d, gt, rig = session
    Tt, Mt = np.array(gt["T_base_cam"]), np.array(gt["T_tool_board"])
    guess = make_T(np.eye(3), Mt[:3, 3] + [0.05, 0, 0])  # identity rotation, 5 cm off
    r = calibrate_handeye(
        observations,
        rig,
        ur5_table,
        HandEyeOptions(estimate_mount=True, leave_one_out=False),
        T_tool_board=guess,
    )
    dt, dr = err(r.T_base_cam, Tt)
    assert dt < 0.3 and dr < 0.015, (dt, dr)
    mt, mr = err(r.T_tool_board, Mt)
    assert mt < 0.3 and mr < 3 * r.uncertainty["mount_rot_deg_norm"], (mt, mr)
    cv = [err(v["T_base_cam"], Tt) for k, v in r.alternatives.items() if k.startswith("opencv")]
    assert len(cv) >= 5
    assert dt <= min(c[0] for c in cv) and dr <= min(c[1] for c in cv)
    assert sorted(i for i, _ in r.rejected if "mispaired" in _) == bad_of(gt, "mispaired")


def test_bad_inputs_write_nothing(tmp_path, session, ur5_table, capsys):
    d, gt, rig = session
    out = tmp_path / "handeye.yaml"
    big = write_stereo_yaml(
        tmp_path / "big.yaml", StereoRig(rig.left.scaled(2), rig.right.scaled(2), rig.R, rig.T)
    )
    assert main(["calibrate", "handeye", "--session", str(d), "--stereo", str(big), "--out", str(out)]) == 2
    err_line = capsys.readouterr().err.strip().splitlines()
    assert len(err_line) == 1 and "stereo file is for 1280x720" in err_line[0]
    # joint names that do not match the robot
    bad = tmp_path / "renamed"
    shutil.copytree(d, bad)
    meta = yaml.safe_load((bad / "session.yaml").read_text())
    old = meta["joint_names"][0]
    meta["joint_names"][0] = "j_unknown"
    (bad / "session.yaml").write_text(yaml.safe_dump(meta))
    csv = (bad / "samples.csv").read_text().replace(old, "j_unknown", 1)
    (bad / "samples.csv").write_text(csv)
    stereo = write_stereo_yaml(tmp_path / "stereo.yaml", rig)
    assert (
        main(["calibrate", "handeye", "--session", str(bad), "--stereo", str(stereo), "--out", str(out)]) == 2
    )
    assert "do not match the robot" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.slow
def test_full_resolution_matrix(tmp_path_factory, ur5_table):
    """The issue's Done-when at 1280x720, 20 samples, sensor noise raised to ~0.2 px corner noise."""
    from pickplace.sim.render import RenderOptions

    d, gt, rig = render(
        tmp_path_factory,
        ur5_table,
        "he_full",
        20,
        7,
        n_mispaired=3,
        render=RenderOptions(noise_sigma=14.0, blur_sigma=0.6),
    )
    m = ur5_table.marker
    obs = observations_from_session(d, rig, (m.cols, m.rows), ur5_table.robot.joint_names)
    Tt, Mt = np.array(gt["T_base_cam"]), np.array(gt["T_tool_board"])
    r = calibrate_handeye(obs, rig, ur5_table, HandEyeOptions(leave_one_out=False))
    assert err(r.T_base_cam, Tt)[0] < 0.2 and err(r.T_base_cam, Tt)[1] < 0.01
    assert sorted(i for i, _ in r.rejected) == bad_of(gt, "mispaired")
    r2 = calibrate_handeye(
        obs,
        rig,
        ur5_table,
        HandEyeOptions(estimate_mount=True, leave_one_out=False),
        T_tool_board=make_T(np.eye(3), Mt[:3, 3] + [0.05, 0, 0]),
    )
    assert err(r2.T_base_cam, Tt)[0] < 0.3 and err(r2.T_base_cam, Tt)[1] < 0.015
    assert err(r2.T_tool_board, Mt)[0] < 0.3


@pytest.mark.slow
def test_calibrated_stereo_end_to_end(tmp_path, session, ur5_table):
    """simulate stereo-calibration -> calibrate stereo -> calibrate handeye, all through the CLI."""
    d, gt, rig = session
    views = tmp_path / "views"
    assert (
        main(
            [
                "simulate",
                "stereo-calibration",
                "--views",
                "16",
                "--seed",
                "4",
                "--image-scale",
                "0.5",
                "--out",
                str(views),
            ]
        )
        == 0
    )
    stereo = tmp_path / "stereo.yaml"
    m = ur5_table.marker
    assert (
        main(
            [
                "calibrate",
                "stereo",
                "--images",
                str(views),
                "--board",
                f"{m.cols}x{m.rows}",
                "--square",
                str(m.square_m),
                "--out",
                str(stereo),
            ]
        )
        == 0
    )
    out = tmp_path / "handeye.yaml"
    assert (
        main(
            [
                "calibrate",
                "handeye",
                "--session",
                str(d),
                "--stereo",
                str(stereo),
                "--out",
                str(out),
                "--no-loo",
                "--estimate-mount",
            ]
        )
        == 0
    )
    T_est, T_true = read_handeye(out).T_base_cam, np.array(gt["T_base_cam"])
    dt, dr = err(T_est, T_true)
    # the camera frame itself moves with the calibrated intrinsics (a principal point error turns it),
    # so judge what the stage is for: points seen by the calibrated rig, put into the base frame
    from pickplace.calibration.triangulate import triangulate
    from pickplace.camera import read_stereo_yaml
    from pickplace.geometry import transform_points

    cal = read_stereo_yaml(stereo)
    obj = m.object_points()
    e = []
    for smp in gt["samples"]:
        P = transform_points(np.array(smp["T_cam_board"]), obj)
        ul, ur = rig.project(P)
        e.append(
            np.linalg.norm(
                transform_points(T_est, triangulate(cal, ul, ur)) - transform_points(T_true, P), axis=1
            )
        )
    e = np.concatenate(e)
    print(
        f"calibrated stereo: T_base_cam {dt:.3f} mm / {dr:.4f} deg; board corners in the base frame "
        f"{np.sqrt(np.mean(e**2)):.3f} mm RMS, {e.max():.3f} mm max"
    )
    assert dt < 2.0 and dr < 0.5, (dt, dr)
    assert np.sqrt(np.mean(e**2)) < 1.0 and e.max() < 3.0


def test_cli_gate_and_force(tmp_path, session, capsys):
    """A stereo file whose baseline is 20 % off: exit 1, nothing written (an earlier handeye.yaml stays
    byte-identical); with --force the file is written, records the failed check, and the exit is still 1."""
    from dataclasses import replace

    d, gt, rig = session
    bad = write_stereo_yaml(tmp_path / "stereo.yaml", replace(rig, T=rig.T * 1.2))
    out = tmp_path / "handeye.yaml"
    out.write_text("earlier: result\n")
    argv = ["calibrate", "handeye", "--session", str(d), "--stereo", str(bad), "--out", str(out), "--no-loo"]
    capsys.readouterr()
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert "check failed" in err and "px" in err
    assert out.read_text() == "earlier: result\n"
    assert main([*argv, "--force"]) == 1
    assert "written despite a failed check" in capsys.readouterr().err
    f = read_handeye(out)
    assert f.data.get("checks_failed") or f.data["residuals"].get("checks_failed")
