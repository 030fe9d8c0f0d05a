"""``pickplace ik``: exit status 0 solved, 1 no solution (with the reason), 2 bad input."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

from pickplace.cli import main
from pickplace.geometry import pose_to_T
from pickplace.workcell import load_workcell


def test_ik_solves_and_prints_joint_names(capsys):
    assert main(["ik", "--pose", "0.45 -0.1 0.2 180 0 0"]) == 0
    out = capsys.readouterr().out
    assert "shoulder_pan_joint" in out and "wrist_3_joint" in out and "rpy [180.0, 0.0, 0.0] deg" in out


def test_ik_json_output_matches_fk(tmp_path, capsys):
    out = tmp_path / "ik.json"
    assert main(["ik", "--pose", "0.40 0.05 0.25 180 0 30", "--out", str(out)]) == 0
    rec = json.loads(out.read_text())
    q = np.array(rec["result"]["q"])
    wc = load_workcell("ur5_table")
    T = wc.robot.fk_tool(q)
    T_ref = pose_to_T([0.40, 0.05, 0.25], np.radians([180, 0, 30]))
    assert np.linalg.norm(T[:3, 3] - T_ref[:3, 3]) < 1e-4
    assert rec["joint_names"] == wc.robot.joint_names and "provenance" in rec


def test_ik_radians_flag_is_the_same_pose(capsys):
    assert main(["ik", "--pose", f"0.45 -0.1 0.2 {np.pi} 0 0", "--rad"]) == 0
    assert "rpy [180.0, 0.0, 0.0] deg" in capsys.readouterr().out


def test_ik_all_lists_several(capsys):
    assert main(["ik", "-w", "lab6r_bench", "--pose", "0.3 0.0 0.1 180 0 0", "--all", "--no-collision"]) == 0
    out = capsys.readouterr().out
    assert "distinct solution(s)" in out and "[1]" in out


def test_ik_out_of_reach_exit_1(capsys):
    assert main(["ik", "--pose", "3 0 0.2 180 0 0"]) == 1
    assert "out_of_reach" in capsys.readouterr().out


def test_ik_in_collision_exit_1(capsys):
    assert main(["ik", "--pose", "0.4 0.1 -0.1 180 0 0"]) == 1
    out = capsys.readouterr().out
    assert "in_collision" in out and "table" in out


def test_ik_bad_input_exit_2():
    for extra in (
        ["--pose", "0.4 0.1 0.2 180 0"],
        ["--pose", "0.4 0.1 0.2 180 0 0", "--seed-q", "1 2"],
        ["--pose", "0.4 0.1 0.2 180 0 0", "--tol-mm", "0"],
    ):
        r = subprocess.run(
            [sys.executable, "-m", "pickplace.cli", "ik", *extra], capture_output=True, text=True
        )
        assert r.returncode == 2, extra
        assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


def test_ik_no_solution_does_not_write_out(tmp_path):
    out = tmp_path / "ik.json"
    out.write_text("earlier\n")
    assert main(["ik", "--pose", "3 0 0.2 180 0 0", "--out", str(out)]) == 1
    assert out.read_text() == "earlier\n"
