"""Hand-eye from imported pose pairs (camodocal FileStorage, YAML pairs, CSV).

Synthetic pairs: planned-like presenting configurations of the default workcell, marker poses with
0.3 mm / 0.05 deg noise. Measured at seed 0: 0.38 mm / 0.022 deg (predicted 1-sigma norms 0.55 mm /
0.049 deg; best OpenCV method 0.39 mm / 0.029 deg); tolerances are 2-3x that.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import yaml

from _handeye_synth import presenting_configs
from pickplace.calibration.pose_import import calibrate_from_pose_pairs, read_pose_pairs
from pickplace.cli import main
from pickplace.errors import InputError
from pickplace.geometry import (
    R_to_quat_xyzw,
    invert,
    make_T,
    rotation_error_deg,
    rotvec_to_R,
    translation_error,
)


@pytest.fixture(scope="module")
def pairs(ur5_table):
    rng = np.random.default_rng(0)
    qs = presenting_configs(ur5_table, 20, rng)
    T_tm = ur5_table.marker.T_tool_board
    A = np.stack([ur5_table.robot.fk_tool(q) for q in qs])
    B = []
    for T in A:
        Tc = invert(ur5_table.T_base_cam) @ T @ T_tm
        noise = make_T(rotvec_to_R(rng.normal(0, np.radians(0.05), 3)), rng.normal(0, 0.0003, 3))
        B.append(Tc @ noise)
    return A, np.stack(B)


def write_camodocal(path, A, B):
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    fs.write("frameCount", len(A))
    for i, (a, b) in enumerate(zip(A, B, strict=True)):
        fs.write(f"T1_{i}", a)
        fs.write(f"T2_{i}", b)
    fs.release()


def test_formats_read_the_same(tmp_path, pairs):
    A, B = pairs
    write_camodocal(tmp_path / "pairs.yml", A, B)
    (tmp_path / "pairs.yaml").write_text(
        yaml.safe_dump(
            {
                "pairs": [
                    {"T_base_tool": a.tolist(), "T_cam_marker": b.tolist()} for a, b in zip(A, B, strict=True)
                ]
            }
        )
    )
    hdr = (
        "index,tool_x,tool_y,tool_z,tool_qx,tool_qy,tool_qz,tool_qw,marker_x,marker_y,marker_z,"
        "marker_qx,marker_qy,marker_qz,marker_qw"
    )
    rows = [hdr] + [
        ",".join(
            str(v) for v in [i, *a[:3, 3], *R_to_quat_xyzw(a[:3, :3]), *b[:3, 3], *R_to_quat_xyzw(b[:3, :3])]
        )
        for i, (a, b) in enumerate(zip(A, B, strict=True))
    ]
    (tmp_path / "pairs.csv").write_text("\n".join(rows) + "\n")
    for name in ("pairs.yml", "pairs.yaml", "pairs.csv"):
        a, b = read_pose_pairs(tmp_path / name)
        np.testing.assert_allclose(a, A, atol=1e-9)
        np.testing.assert_allclose(b, B, atol=1e-9)
    (tmp_path / "bad.yml").write_text("%YAML:1.0\nfoo: 1\n")
    with pytest.raises(InputError, match="frameCount"):
        read_pose_pairs(tmp_path / "bad.yml")


def test_pose_pairs_accuracy_and_mispairing(ur5_table, pairs):
    A, B = pairs
    r = calibrate_from_pose_pairs(A, B)
    dt = 1000 * translation_error(r.T_base_cam, ur5_table.T_base_cam)
    assert dt < 1.2 and dt < 3 * r.uncertainty["t_mm_norm"]
    assert rotation_error_deg(r.T_base_cam, ur5_table.T_base_cam) < 0.1
    assert 1000 * translation_error(r.T_tool_board, ur5_table.marker.T_tool_board) < 1.2
    assert not r.rejected and r.uncertainty["t_mm_norm"] > 0
    shah = r.alternatives["opencv_rwhe_shah"]
    assert r.stats["rms_mm"] <= shah["rms_mm"] + 1e-9
    B2 = B.copy()
    B2[[3, 8]] = B[[8, 3]]
    r2 = calibrate_from_pose_pairs(A, B2)
    assert sorted(i for i, _ in r2.rejected) == [3, 8]
    assert 1000 * translation_error(r2.T_base_cam, ur5_table.T_base_cam) < 1.2
    with pytest.raises(InputError, match="degenerate"):
        calibrate_from_pose_pairs(A[[0] * 5], B[[0] * 5])


def test_cli_pose_pairs(tmp_path, pairs, ur5_table, capsys):
    A, B = pairs
    write_camodocal(tmp_path / "pairs.yml", A, B)
    out, rep = tmp_path / "handeye.yaml", tmp_path / "r" / "report.md"
    assert (
        main(
            [
                "calibrate",
                "handeye",
                "--pose-pairs",
                str(tmp_path / "pairs.yml"),
                "--out",
                str(out),
                "--report",
                str(rep),
            ]
        )
        == 0
    )
    d = yaml.safe_load(out.read_text())
    assert 1000 * translation_error(np.array(d["T_base_cam"]), ur5_table.T_base_cam) < 1.2
    assert d["inputs"]["inputs"]["pose_pairs"]["sha256"]
    assert rep.is_file() and (tmp_path / "r" / "report_residuals.png").is_file()
    assert main(["calibrate", "handeye", "--out", str(tmp_path / "x.yaml")]) == 2
    assert not (tmp_path / "x.yaml").exists()


def test_cli_overrides_and_marker_file(tmp_path, pairs, capsys):
    from pickplace.stages import read_marker_in_tool

    A, B = pairs
    write_camodocal(tmp_path / "pairs.yml", A, B)
    out = tmp_path / "h.yaml"
    assert (
        main(
            [
                "calibrate",
                "handeye",
                "--pose-pairs",
                str(tmp_path / "pairs.yml"),
                "--out",
                str(out),
                "--tool-frame",
                "no_such_link",
            ]
        )
        == 2
    )
    assert "no_such_link" in capsys.readouterr().err and not out.exists()
    T = make_T(rotvec_to_R([0.1, 0.2, 0.3]), [0.01, 0.02, 0.03])
    (tmp_path / "m.yaml").write_text(yaml.safe_dump({"T_tool_board": T.tolist()}))
    np.testing.assert_allclose(read_marker_in_tool(tmp_path / "m.yaml"), T)
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump({"T_tool_board": (2 * T).tolist()}))
    with pytest.raises(InputError, match="not a rigid transform"):
        read_marker_in_tool(tmp_path / "bad.yaml")
