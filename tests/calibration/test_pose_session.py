"""Pose sessions end to end on rendered images: a session written in any convention calibrates as the
joint session it came from (to 1e-9, noise-free images), a wrongly stated convention is refused with
exit 2 naming the one that fits, ``session import`` of images + poses files, ``collect --pose``.

One module-scoped rendered session (6 poses, 640x360, no sensor noise, seed 3) with joints and tool
poses (``m_quat_xyzw``); every other session here reuses its images (symlinks) with rewritten text files.
"""

from __future__ import annotations

import dataclasses
import io
import json
import os
import shutil

import cv2
import numpy as np
import pytest
import yaml

from pickplace.calibration.handeye import (
    HandEyeOptions,
    calibrate_handeye,
    observations_from_session,
    read_handeye,
)
from pickplace.calibration.pose_conventions import CONVENTIONS, format_pose
from pickplace.calibration.session import Sample, read_session, write_session
from pickplace.camera import Camera, StereoRig, write_stereo_yaml
from pickplace.cli import main
from pickplace.io import read_yaml

OPTS = HandEyeOptions(leave_one_out=False, compare_opencv=False)
SIM = ["simulate", "calibration", "--poses", "6", "--seed", "3", "--image-scale", "0.5", "--noise", "0"]


def rig_from_truth(gt) -> StereoRig:
    def cam(c):
        return Camera(np.array(c["K"], float), np.array(c["D"], float), tuple(c["image_size"]))

    return StereoRig(
        cam(gt["left"]), cam(gt["right"]), np.array(gt["R"], float), np.array(gt["T"], float).reshape(3)
    )


@pytest.fixture(scope="module")
def sim(tmp_path_factory, ur5_table):
    tmp = tmp_path_factory.mktemp("pose_session")
    d = tmp / "both"
    assert main([*SIM, "--pose-convention", "m_quat_xyzw", "--out", str(d)]) == 0
    gt = read_yaml(d / "ground_truth.yaml")
    rig = rig_from_truth(gt)
    stereo = write_stereo_yaml(tmp / "stereo.yaml", rig)
    m = ur5_table.marker
    obs = observations_from_session(d, rig, (m.cols, m.rows), ur5_table.robot.joint_names)
    return d, gt, rig, stereo, obs


def fk_poses(sim, wc):
    d, gt, *_ = sim
    return [wc.robot.fk_tool(np.array(s["q_recorded"])) for s in gt["samples"]]


def rewrite(sim, out, T_list, stated, written=None, joints=False):
    """A copy of the session (images linked) whose poses are ``written``'s numbers under the header and
    ``pose_convention`` of ``stated``."""
    src = read_session(sim[0])
    out.mkdir()
    for side in ("left", "right"):
        os.symlink(sim[0] / side, out / side)
    samples = tuple(
        Sample(
            s.index,
            s.t_left,
            s.t_right,
            s.t_robot,
            s.q if joints else np.zeros(0),
            out / "left" / s.left_path.name,
            out / "right" / s.right_path.name,
            pose=format_pose(T, written or stated),
        )
        for s, T in zip(src.samples, T_list, strict=True)
    )
    sess = dataclasses.replace(
        src, joint_names=src.joint_names if joints else (), samples=samples, pose_convention=stated, path=None
    )
    write_session(out, sess)
    return out


def test_every_convention_calibrates_as_the_joint_session(tmp_path, sim, ur5_table):
    d, gt, rig, stereo, obs = sim
    ref = calibrate_handeye([dataclasses.replace(o, T_base_tool=None) for o in obs], rig, ur5_table, OPTS)
    assert ref.stats["tool_poses"] == "FK of the joints"
    T_true = np.array(gt["T_base_cam"])
    assert np.abs(ref.T_base_cam[:3, 3] - T_true[:3, 3]).max() < 5e-4  # a real calibration, 0.5 mm
    T_fk = fk_poses(sim, ur5_table)
    for name in CONVENTIONS:
        s = read_session(rewrite(sim, tmp_path / name, T_fk, name))
        assert s.pose_convention == name and s.joint_names == ()
        for smp, T in zip(s.samples, T_fk, strict=True):
            assert np.abs(smp.T_base_tool - T).max() < 1e-12
        obs_p = [
            dataclasses.replace(o, q=np.zeros(0), T_base_tool=smp.T_base_tool)
            for o, smp in zip(obs, s.samples, strict=True)
        ]
        r = calibrate_handeye(obs_p, rig, ur5_table, OPTS)
        assert r.stats["tool_poses"] == "recorded tool poses"
        assert np.abs(r.T_base_cam - ref.T_base_cam).max() < 1e-9, name


def test_cli_pose_only_session_matches_the_joint_route(tmp_path, sim, capsys):
    d, gt, rig, stereo, obs = sim
    b = tmp_path / "kuka"
    assert main([*SIM, "--pose-convention", "kuka", "--no-joints", "--out", str(b)]) == 0
    meta = yaml.safe_load((b / "session.yaml").read_text())
    assert meta["pose_convention"] == "mm_abc_deg" and meta["joint_names"] == []
    assert (b / "samples.csv").read_text().splitlines()[0] == "index,t_left,t_right,t_robot,x,y,z,a,b,c"
    outs = {}
    rep = tmp_path / "kuka.md"
    runs = (("fk", d, ["--tool-poses", "fk"]), ("both", d, []), ("kuka", b, ["--report", str(rep)]))
    for name, session, extra in runs:
        outs[name] = tmp_path / f"{name}.yaml"
        args = ["calibrate", "handeye", "--session", str(session), "--stereo", str(stereo)]
        assert main([*args, "--out", str(outs[name]), "--no-loo", *extra]) == 0
    printed = capsys.readouterr().out
    assert "kinematics: FK minus recorded tool pose RMS 0.000 mm" in printed
    assert "kinematic error cannot be told from the camera error" in printed
    f = {k: read_handeye(v) for k, v in outs.items()}
    for k in ("both", "kuka"):
        assert np.abs(f[k].T_base_cam - f["fk"].T_base_cam).max() < 1e-9, k
    kin = f["both"].data["residuals"]["kinematics_check"]
    assert kin["available"] and kin["n"] >= 5 and kin["max_mm"] < 1e-9 and kin["max_deg"] < 1e-9
    assert not f["kuka"].data["residuals"]["kinematics_check"]["available"]
    assert f["kuka"].data["residuals"]["pose_convention"] == "mm_abc_deg"
    text = rep.read_text()
    assert "## Tool poses and kinematics" in text and "pose convention `mm_abc_deg`" in text
    assert "next best convention" in text and "cannot be told from the camera error" in text


@pytest.mark.parametrize(
    "written, stated",
    [
        ("m_rpy", "m_rpy_deg"),  # radians under a degree convention: found from the board motions
        ("m_rpy_deg", "m_rpy"),  # degrees under a radian convention: angles beyond 2 pi
        ("m_quat_xyzw", "m_quat_wxyz"),
        ("mm_abc_deg", "mm_rpy_deg"),  # KUKA's A, B, C taken for roll, pitch, yaw
        ("mm_quat_xyzw", "m_quat_xyzw"),  # millimetres under metres
        ("m_quat_xyzw", "mm_quat_xyzw"),  # metres under millimetres
    ],
)
def test_wrong_convention_exit_2_names_the_one_that_fits(tmp_path, sim, ur5_table, capsys, written, stated):
    d, gt, rig, stereo, obs = sim
    s = rewrite(sim, tmp_path / "s", fk_poses(sim, ur5_table), stated, written)
    out = tmp_path / "handeye.yaml"
    rc = main(
        ["calibrate", "handeye", "--session", str(s), "--stereo", str(stereo), "--out", str(out), "--no-loo"]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1, err
    assert f"{written} fits" in err[0] and stated in err[0] and "samples.csv" in err[0]
    assert not out.exists()


def test_session_import_layouts(tmp_path, sim, ur5_table, capsys):
    d, gt, rig, stereo, obs = sim
    raw = tmp_path / "raw"
    for side in ("left", "right"):
        (raw / side).mkdir(parents=True)
        for p in sorted((d / side).glob("*.png")):
            shutil.copy(p, raw / side / f"img_{int(p.stem):02d}.png")
    T_fk = fk_poses(sim, ur5_table)
    # one CSV for all (header, a label column), m_quat_xyzw
    csv_file = tmp_path / "poses.csv"
    rows = ["name,x,y,z,qx,qy,qz,qw"] + [
        f"img_{i:02d}," + ",".join(repr(float(v)) for v in format_pose(T, "m_quat_xyzw"))
        for i, T in enumerate(T_fk)
    ]
    csv_file.write_text("\n".join(rows) + "\n")
    # one YAML 4x4 per image (reversed listing order: paired by stem), mm_matrix
    per = tmp_path / "per_image"
    per.mkdir()
    for i, T in enumerate(T_fk):
        M = format_pose(T, "mm_matrix").reshape(4, 4).tolist()
        (per / f"img_{i:02d}.yaml").write_text(yaml.safe_dump({"T_base_tool": M}))
    # JSON list of mappings with KUKA's columns
    js = tmp_path / "poses.json"
    kuka = [dict(zip("xyzabc", format_pose(T, "kuka").tolist(), strict=True)) for T in T_fk]
    js.write_text(json.dumps({"poses": kuka}))
    # text: 4x4 blocks of 4 lines, m_matrix
    txt = tmp_path / "poses.txt"
    txt.write_text("\n".join(" ".join(repr(float(v)) for v in row) for T in T_fk for row in T) + "\n")
    for k, (poses, conv) in enumerate(
        ((csv_file, "m_quat_xyzw"), (per, "mm_matrix"), (js, "kuka"), (txt, "m_matrix"))
    ):
        out = tmp_path / f"session{k}"
        args = ["session", "import", "--images", str(raw), "--poses", str(poses), "--convention", conv]
        assert main([*args, "--out", str(out)]) == 0, conv
        s = read_session(out)
        assert len(s.samples) == len(T_fk) and s.pattern == (8, 5) and s.tool_frame == "tool0"
        for smp, T in zip(s.samples, T_fk, strict=True):
            assert np.abs(smp.T_base_tool - T).max() < 1e-12, conv
        a = cv2.imread(str(s.samples[2].left_path), cv2.IMREAD_UNCHANGED)
        assert np.array_equal(a, cv2.imread(str(d / "left" / "0002.png"), cv2.IMREAD_UNCHANGED))
    assert "imported 6 samples" in capsys.readouterr().out
    # bad input: fewer poses than images; a 4x4 under a 7-number convention; no overwrite of a user folder
    short = tmp_path / "short.csv"
    short.write_text("\n".join(rows[:4]) + "\n")
    args = ["session", "import", "--images", str(raw), "--out", str(tmp_path / "bad")]
    assert main([*args, "--poses", str(short), "--convention", "m_quat_xyzw"]) == 2
    assert "3 poses for 6 image pairs" in capsys.readouterr().err
    assert main([*args, "--poses", str(txt), "--convention", "m_quat_xyzw"]) == 2
    assert "use a *_matrix convention" in capsys.readouterr().err
    assert not (tmp_path / "bad").exists()


def test_collect_pose_lines(tmp_path, sim, ur5_table, monkeypatch, capsys):
    d, gt, rig, stereo, obs = sim
    t = 1.7e9
    L, R = tmp_path / "L", tmp_path / "R"
    L.mkdir()
    R.mkdir()
    for k in range(3):
        for src, dst in ((d / "left", L), (d / "right", R)):
            p = dst / f"{k}.png"
            shutil.copy(src / f"{k:04d}.png", p)
            os.utime(p, (t + 10 * k, t + 10 * k))
    T_fk = fk_poses(sim, ur5_table)
    v = [",".join(repr(float(x)) for x in format_pose(T, "ur")) for T in T_fk]
    s = tmp_path / "session"
    base = ["collect", "--session", str(s), "--left-image", str(L), "--right-image", str(R)]
    lines = f"{t + 0.01},{v[0]}\n# driver comment\n{t + 10.3},{v[1]}\n{t + 20},{v[2]}\n"
    monkeypatch.setattr("sys.stdin", io.StringIO(lines))
    rc = main([*base, "--poses-from", "-", "--pose-convention", "ur"])
    out = capsys.readouterr()
    assert rc == 1 and "1 sample(s) refused" in out.err
    assert "pose line 3): images and joints 0.30" in out.out  # the joint route's time-sync check
    sess = read_session(s)
    assert sess.pose_convention == "m_rotvec" and sess.joint_names == ()
    assert [x.index for x in sess.samples] == [0, 1]
    assert np.abs(sess.samples[1].T_base_tool - T_fk[2]).max() < 1e-12
    assert sess.samples[0].t_robot == pytest.approx(t + 0.01)
    # the session's convention is the default; a bad pose and a joint line are refused (exit 2)
    one = [
        "collect",
        "--session",
        str(s),
        "--left-image",
        str(L / "0.png"),
        "--right-image",
        str(R / "0.png"),
    ]
    assert main([*one, "--pose", v[0]]) == 0
    assert len(read_session(s).samples) == 3
    assert main([*one, "--pose", "0.1,0.2,0.3,0,0,0,2", "--pose-convention", "m_quat_xyzw"]) == 2
    assert "the session records pose convention m_rotvec" in capsys.readouterr().err
    assert main([*one, "--pose", "0.1,0.2,0.3,0,0"]) == 2
    assert "5 numbers, pose convention m_rotvec has 6" in capsys.readouterr().err
    assert main([*one, "--joints", "0.1,-1.2,1.3,-1.4,1.5,0.6"]) == 2
    assert (
        "the session records pose convention m_rotvec, the samples given are joints"
        in capsys.readouterr().err
    )
    new = ["collect", "--session", str(tmp_path / "q"), "--left-image", str(L / "0.png")]
    assert main([*new, "--right-image", str(R / "0.png"), "--pose", "0,0,0.5,0,0,0,2"]) == 2
    assert "quaternion norm 2 is not 1" in capsys.readouterr().err
    assert not (tmp_path / "q").exists()


def test_simulate_no_joints_needs_a_convention(tmp_path, capsys):
    assert main([*SIM, "--no-joints", "--out", str(tmp_path / "x")]) == 2
    assert "--pose-convention" in capsys.readouterr().err
    assert main([*SIM, "--pose-convention", "m_quat", "--out", str(tmp_path / "x")]) == 2
    assert "pose convention 'm_quat': unknown" in capsys.readouterr().err
