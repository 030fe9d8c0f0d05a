"""ROS / MoveIt exports: every file read back gives the same numbers."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pickplace.cli import main
from pickplace.errors import InputError
from pickplace.geometry import make_T, rpy_to_R
from pickplace.ros import (
    read_easy_handeye,
    read_joint_trajectory,
    read_static_transform_launch,
    static_transform,
)
from pickplace.workcell import load_moveit_scene, load_workcell


def _handeye_file(tmp_path, T):
    p = tmp_path / "handeye.yaml"
    p.write_text("T_base_cam:\n" + "".join(f"- {list(map(float, row))}\n" for row in T))
    return p


def test_handeye_export_round_trip(tmp_path, capsys):
    T = make_T(rpy_to_R([2.3, -0.4, 1.9]), [1.2, -0.35, 0.75])
    he = _handeye_file(tmp_path, T)
    out = tmp_path / "ros"
    assert main(["export", "handeye", "--handeye", str(he), "--out", str(out), "--child", "cam_left"]) == 0
    printed = capsys.readouterr().out
    for tf in (
        read_static_transform_launch(out / "handeye.launch.xml"),
        read_easy_handeye(out / "easy_handeye.yaml"),
    ):
        assert (tf.parent, tf.child) == ("base_link", "cam_left")
        assert np.abs(tf.T - T).max() < 1e-8
    ros2 = next(line for line in printed.splitlines() if line.startswith("ROS 2:"))
    args = ros2.split("static_transform_publisher ")[1].split()
    kv = dict(zip(args[::2], args[1::2], strict=True))
    assert abs(float(kv["--x"]) - 1.2) < 1e-9 and kv["--child-frame-id"] == "cam_left"
    assert main(["export", "handeye", "--handeye", str(he), "--out", str(out)]) == 0  # its own folder again
    ros1 = next(line for line in printed.splitlines() if line.startswith("ROS 1:")).split()[-9:]
    q = np.array([float(v) for v in ros1[3:7]])
    assert np.isclose(np.linalg.norm(q), 1) and ros1[7:] == ["base_link", "cam_left"]


def test_static_transform_refuses_bad_input():
    with pytest.raises(InputError, match="rotation"):
        static_transform(np.diag([1.02, 1, 1, 1]), "base_link", "cam")
    with pytest.raises(InputError, match="frame id"):
        static_transform(np.eye(4), "base link", "cam")


def test_moveit_scene_round_trip_same_collision_answers(tmp_path):
    """Exported and re-imported, the scene gives the same collision answers on 1000 configurations."""
    wc = load_workcell("ur5_table")
    out = tmp_path / "scene.yaml"
    assert main(["export", "scene", "--out", str(out)]) == 0
    back = load_moveit_scene(out, np.linalg.inv(wc.T_world_base))
    assert sorted(o.name for o in back) == sorted(o.name for o in wc.obstacles)
    by_name = {o.name: o for o in back}
    for o in wc.obstacles:
        b = by_name[o.name]
        assert (
            b.type == o.type
            and np.allclose(b.size, o.size)
            and np.abs(b.T_base_obs - o.T_base_obs).max() < 1e-9
        )
    twin = load_workcell("ur5_table")  # the same robot and tool, the obstacles from the exported scene
    twin.replace_obstacles(back)
    rng = np.random.default_rng(0)
    Q = np.array([wc.robot.random_q(rng) for _ in range(1000)])
    a = np.array([wc.robot.in_collision(q) for q in Q])
    b = np.array([twin.robot.in_collision(q) for q in Q])
    assert 50 < a.sum() < 950, "the configurations should hit and miss the obstacles"
    assert (a == b).all()


def test_trajectory_export_round_trip(tmp_path):
    t = np.linspace(0, 2.5, 251)
    s = (1 - np.cos(np.pi * t / 2.5)) / 2  # at rest at both ends
    q = np.outer(s, [0.5, -1.0, 0.25]) + [0.1, 0.2, 0.3]
    plan = tmp_path / "plan.json"
    plan.write_text(
        json.dumps({"joint_names": ["a", "b", "c"], "trajectory": {"t": t.tolist(), "q": q.tolist()}})
    )
    for name in ("traj.yaml", "traj.json"):
        assert main(["export", "trajectory", "--plan", str(plan), "--out", str(tmp_path / name)]) == 0
        names, t2, q2 = read_joint_trajectory(tmp_path / name)
        assert names == ["a", "b", "c"] and np.abs(t2 - t).max() < 1e-9 and np.abs(q2 - q).max() < 1e-12
    msg = json.loads((tmp_path / "traj.json").read_text())
    v = np.array([p["velocities"] for p in msg["points"]])
    v_true = np.outer(np.pi / 5 * np.sin(np.pi * t / 2.5), [0.5, -1.0, 0.25])
    assert np.abs(v - v_true).max() < 1e-3
    assert msg["points"][-1]["time_from_start"] == {"sec": 2, "nanosec": 500000000}


def test_trajectory_export_bad_input(tmp_path, capsys):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"joint_names": ["a"], "trajectory": {"t": [0, 0], "q": [[0], [1]]}}))
    assert main(["export", "trajectory", "--plan", str(plan), "--out", str(tmp_path / "t.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(plan) in err[0] and "increasing" in err[0]
    assert not (tmp_path / "t.yaml").exists()
    assert main(["export", "trajectory", "--plan", str(plan), "--out", str(plan)]) == 2
    assert "input" in capsys.readouterr().err
