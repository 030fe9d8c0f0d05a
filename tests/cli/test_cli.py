import subprocess
import sys

from pickplace.cli import main


def test_version_and_help(capsys):
    try:
        main(["--version"])
    except SystemExit as e:
        assert e.code == 0
    assert "pickplace" in capsys.readouterr().out


def test_workcell_check_default_ok(capsys):
    assert main(["workcell", "check"]) == 0
    out = capsys.readouterr().out
    assert "ok   home" in out and "ur5" in out


def test_workcell_check_bad_input_exit_2(tmp_path):
    p = tmp_path / "w.yaml"
    p.write_text("robot: {name: ur5}\nobstacle: []\n")
    r = subprocess.run(
        [sys.executable, "-m", "pickplace.cli", "workcell", "check", str(p)], capture_output=True, text=True
    )
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(p) in lines[0] and "obstacle" in lines[0]
    assert "Traceback" not in r.stderr


def test_workcell_check_failing_request_exit_1(tmp_path, data_dir):
    scene = data_dir / "mbm/problems/ur5/table_pick_ur5/scene0001.yaml"
    req = tmp_path / "req.yaml"
    # a goal that folds the forearm into the upper arm
    req.write_text(
        "start_state:\n  joint_state:\n    name: [shoulder_pan_joint, shoulder_lift_joint, "
        "elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]\n    position: "
        "[1.57, -1.5707, 0, -1.5707, -1.57, 3.14]\ngoal_constraints:\n  - joint_constraints:\n"
        + "".join(
            f"      - {{joint_name: {n}, position: {v}}}\n"
            for n, v in zip(
                [
                    "shoulder_pan_joint",
                    "shoulder_lift_joint",
                    "elbow_joint",
                    "wrist_1_joint",
                    "wrist_2_joint",
                    "wrist_3_joint",
                ],
                [0, -1.57, 3.1, 0, 0, 0],
                strict=True,
            )
        )
    )
    rc = main(
        [
            "workcell",
            "check",
            "--robot",
            str(data_dir / "mbm/robots/ur5/ur5.urdf"),
            "--scene",
            str(scene),
            "--request",
            str(req),
        ]
    )
    assert rc == 1


def test_verb_groups_belong_to_their_parser():
    """Parsers built one after another (as tests do) each get their own verb groups.

    A cache keyed by ``id()`` once handed a freed parser's group to a new one ("conflicting
    subparser: check" in CI); ids of freed parsers are reused within a few hundred rounds.
    """
    import argparse

    from pickplace.cli._common import group

    for i in range(300):
        sub = argparse.ArgumentParser().add_subparsers()
        g = group(sub, "calibrate", "calibrate things")
        assert "calibrate" in sub.choices, f"round {i}: group not added to this parser"
        assert group(sub, "calibrate", "calibrate things") is g
        g.add_parser("stereo")
        del sub, g
