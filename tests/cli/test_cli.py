import argparse
import re
import subprocess
import sys

import numpy as np
import pytest

import pickplace
from pickplace.cli import build_parser, main


def _lists(help_text: str, verb: str) -> bool:
    """The help text has a line for ``verb`` among its commands."""
    return re.search(rf"^    {re.escape(verb)}(\s|$)", help_text, re.M) is not None


def _verbs(parser: argparse.ArgumentParser, prefix: tuple[str, ...] = ()) -> list[tuple[str, ...]]:
    """Every verb and group of the parser, as the words that name it (``("calibrate", "stereo")``)."""
    out = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                out += [(*prefix, name), *_verbs(sub, (*prefix, name))]
    return out


VERBS = _verbs(build_parser())


def test_version_and_help(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out.strip() == f"pickplace {pickplace.__version__}"
    with pytest.raises(SystemExit) as e:
        main(["--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: pickplace ")
    for name in VERBS:
        if len(name) == 1:
            assert _lists(out, name[0]), f"{name[0]} missing from the top-level help"


def test_verb_walk_sees_groups_and_their_verbs():
    assert ("calibrate",) in VERBS and ("calibrate", "stereo") in VERBS and ("demo",) in VERBS
    assert len(VERBS) >= 20


@pytest.mark.parametrize("words", VERBS, ids=" ".join)
def test_every_verb_and_group_has_help(words, capsys):
    with pytest.raises(SystemExit) as e:
        main([*words, "--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: pickplace {' '.join(words)}"), out[:200]
    # a group's help lists its verbs
    for sub in VERBS:
        if len(sub) == len(words) + 1 and sub[: len(words)] == words:
            assert _lists(out, sub[-1]), sub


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


def test_roadmap_build_writes_the_milestones_asked_for(tmp_path, capsys, ur5_table):
    from pickplace.planning.roadmap import Roadmap

    out = tmp_path / "rm.npz"
    argv = ["roadmap", "build", "--milestones", "15", "--k", "4", "--seed", "7", "--out", str(out)]
    assert main(argv) == 0
    assert "15 milestones" in capsys.readouterr().out
    rm = Roadmap.load(out, ur5_table)  # the default workcell; refused if built for another robot
    r = ur5_table.robot
    assert rm.vertices.shape == (15, r.nq) and rm.header["milestones"] == 15
    assert not rm.header.get("revalidate")  # built for exactly this workcell
    assert rm.header["options"]["k_neighbors"] == 4 and rm.header["options"]["seed"] == 7
    assert all(not r.limit_violations(v) and not r.in_collision(v) for v in rm.vertices)
    st = rm.stats()
    assert 15 <= st["edges"] <= 15 * 4 and st["edges_uncertain"] == 0 and st["edges_valid"] > 0
    # same seed, --lazy: the same milestones, the edges stored unchecked
    lazy = tmp_path / "lazy.npz"
    assert main([*argv[:-1], str(lazy), "--lazy"]) == 0
    rl = Roadmap.load(lazy, ur5_table)
    np.testing.assert_array_equal(rl.vertices, rm.vertices)
    assert rl.stats()["edges_uncertain"] == len(rl.edges) > 0


def test_roadmap_build_needs_a_size(tmp_path, capsys):
    assert main(["roadmap", "build", "--out", str(tmp_path / "rm.npz")]) == 2
    assert "--time SEC or --milestones N" in capsys.readouterr().err
    assert not (tmp_path / "rm.npz").exists()


def test_negative_number_lists_are_values_not_options(capsys):
    """``--seed-q -0.1,-1.5,...`` was rejected by argparse ('expected one argument')."""
    pose = "0.45 -0.1 0.2 180 0 0"
    rc = main(["ik", "--pose", pose, "--seed-q", "-0.1,-1.5,1.5,-1.5,-1.5,0"])
    assert rc == 0
    assert "wrist_3_joint" in capsys.readouterr().out
