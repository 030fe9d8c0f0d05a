"""bench narrow: generated narrow-passage sets load as MotionBenchMaker problems and are valid and hard.

Checked independently of the generator: the files are read back with ``load_moveit_scene`` /
``load_moveit_request``, the robot is rebuilt from the URDF, start and goal are checked with
``Robot.in_collision``, the straight edge is walked at 0.5 deg steps, and the goal's tool is placed
against the panels read from the scene (rays from the tool hit the walls that enclose it).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import shared_data
from pickplace.cli import main
from pickplace.geometry import quat_xyzw_to_R
from pickplace.io import read_yaml

COUNT = 2
STEP = math.radians(0.5)


@pytest.fixture(scope="module")
def ur5_sets(tmp_path_factory):
    robot_dir = shared_data("mbm", "robots", "ur5")
    out = tmp_path_factory.mktemp("narrow") / "sets"
    rc = main(["bench", "narrow", "--robot-dir", str(robot_dir), "--kind", "all", "--count", str(COUNT),
               "--seed", "3", "--out", str(out)])  # fmt: skip
    assert rc == 0
    return robot_dir, out


@pytest.fixture(scope="module")
def ur5(ur5_sets):
    from pickplace.robot import Robot, resolve_robot
    from pickplace.workcell import make_workcell

    robot = Robot(resolve_robot(str(ur5_sets[0] / "ur5.urdf")))
    return robot, make_workcell(robot, [])


def _ray_hits(p, d, obstacles, length=3.0) -> bool:
    """True when the segment p -> p + length * d (base frame) meets one of the box obstacles."""
    for o in obstacles:
        R, c = o.T_base_obs[:3, :3], o.T_base_obs[:3, 3]
        a, u, h = R.T @ (p - c), R.T @ d, np.asarray(o.size) / 2
        t0, t1 = 0.0, length
        for k in range(3):
            if abs(u[k]) < 1e-12:
                if abs(a[k]) > h[k]:
                    break
                continue
            lo, hi = sorted(((-h[k] - a[k]) / u[k], (h[k] - a[k]) / u[k]))
            t0, t1 = max(t0, lo), min(t1, hi)
        else:
            if t0 <= t1:
                return True
    return False


def _edge_collides(robot, q0, q1, step=STEP) -> bool:
    n = max(1, math.ceil(np.abs(q1 - q0).max() / step))
    return any(robot.in_collision(q0 + (q1 - q0) * (i / n)) for i in range(n + 1))


@pytest.mark.parametrize("kind", ["box", "slot", "shelf"])
def test_sets_load_valid_and_hard(ur5_sets, ur5, kind):
    from pickplace.workcell import load_moveit_request, load_moveit_scene

    robot, wc = ur5
    folder = ur5_sets[1] / f"{kind}_ur5"
    rec = read_yaml(folder / "set.yaml")
    assert rec["kind"] == kind and rec["options"]["count"] == COUNT and rec["options"]["seed"] == 3
    assert len(rec["problems"]) == COUNT
    for i, row in enumerate(rec["problems"], start=1):
        obstacles = load_moveit_scene(folder / f"scene{i:04d}.yaml")
        assert obstacles and all(o.type == "box" for o in obstacles)
        wc.replace_obstacles(obstacles)
        start, goal = load_moveit_request(folder / f"request{i:04d}.yaml", robot.joint_names)
        assert robot.within_limits(start) and robot.within_limits(goal)
        assert not robot.in_collision(start), f"{kind} {i}: start in collision"
        assert not robot.in_collision(goal), f"{kind} {i}: goal in collision"
        assert _edge_collides(robot, start, goal), f"{kind} {i}: the straight edge is free"
        # the goal's tool against the obstacle's own geometry, in its frame O (x away from the robot)
        R_O = quat_xyzw_to_R(row["frame"]["orientation"])
        x, y, z = R_O[:, 0], R_O[:, 1], R_O[:, 2]
        p = robot.fk_tool(goal)[:3, 3]
        p_O = R_O.T @ (p - np.asarray(row["frame"]["position"]))
        d = row["dims"]
        if kind == "box":  # enclosed on every side but the opening towards the robot
            for v in (x, y, -y, z, -z):
                assert _ray_hits(p, v, obstacles), f"box {i}: the tool is not enclosed along {v}"
            assert not _ray_hits(p, -x, obstacles), f"box {i}: the opening is closed"
            assert 0 < p_O[0] < d["inner_depth"]
        elif kind == "slot":  # beyond the wall, within its outline
            assert p_O[0] > d["thickness"], f"slot {i}: the tool is not beyond the wall"
            assert abs(p_O[1]) < d["wall_half_width"] and abs(p_O[2]) < d["wall_half_height"]
            start_O = R_O.T @ (robot.fk_tool(start)[:3, 3] - np.asarray(row["frame"]["position"]))
            assert start_O[0] < 0, f"slot {i}: the start is not on the robot's side"
        else:  # under the board, above the table, in front of the back
            for v in (z, -z, x):
                assert _ray_hits(p, v, obstacles), f"shelf {i}: the tool is not under the shelf along {v}"
            assert abs(p_O[2]) < d["half_height"]


def test_problem_does_not_depend_on_count(ur5_sets, tmp_path):
    out = tmp_path / "box1"
    assert main(["bench", "narrow", "--robot-dir", str(ur5_sets[0]), "--kind", "box", "--count", "1",
                 "--seed", "3", "--out", str(out)]) == 0  # fmt: skip
    assert (out / "request0001.yaml").read_text() == (
        ur5_sets[1] / "box_ur5" / "request0001.yaml"
    ).read_text()
    assert not (out / "scene0002.yaml").exists()


def test_bench_mbm_reads_the_set(ur5_sets):
    from pickplace.bench.mbm import find_problems

    probs = find_problems([ur5_sets[1] / "slot_ur5"], ur5_sets[0])
    assert len(probs) == COUNT and probs[0].urdf.name == "ur5.urdf"


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--kind", "tunnel"], "--kind"),
        (["--count", "0"], "--count"),
    ],
)
def test_bad_options_one_line(args, needle, tmp_path, capsys):
    robot_dir = shared_data("mbm", "robots", "ur5")
    capsys.readouterr()
    rc = main(["bench", "narrow", "--robot-dir", str(robot_dir), "--out", str(tmp_path / "o"), *args])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and needle in err[0], err
    assert not (tmp_path / "o").exists()


def test_robot_dir_without_urdf_one_line(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    capsys.readouterr()
    rc = main(["bench", "narrow", "--robot-dir", str(tmp_path / "empty"), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and str(tmp_path / "empty") in err[0] and "URDF" in err[0], err
