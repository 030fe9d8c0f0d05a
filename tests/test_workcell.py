from pathlib import Path

import numpy as np
import pytest

from pickplace.errors import InputError
from pickplace.robot import Robot, resolve_robot
from pickplace.workcell import (
    load_moveit_request,
    load_moveit_scene,
    load_workcell,
    make_workcell,
    shipped_workcells,
)


def test_shipped_workcells_load_with_free_home():
    names = shipped_workcells()
    assert {"ur5_table", "lab6r_bench"} <= set(names)
    for n in names:
        wc = load_workcell(n)
        assert wc.robot.is_collision_free(wc.home)
        assert wc.stereo is not None and wc.marker is not None and wc.objects and wc.places


def test_arm_through_table_is_in_collision(ur5_table):
    r = ur5_table.robot
    # shoulder lifted forward and elbow down: forearm and wrist pass through the table top
    q = np.array([0.0, -0.3, 1.0, 0.0, 0.0, 0.0])
    assert r.fk(q, "wrist_1_link")[2, 3] < 0
    assert not r.is_collision_free(q)
    assert any("table" in pair for pair in r.colliding_pairs(q))


def test_everything_in_base_frame(tmp_path):
    src = shipped_workcells()["ur5_table"].read_text()
    moved = src.replace(
        "base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}",
        "base_pose: {xyz: [1.0, 2.0, 0.5], rpy_deg: [0, 0, 90]}",
    )
    assert moved != src
    p = tmp_path / "moved.yaml"
    p.write_text(moved)
    (tmp_path / "textures").symlink_to(shipped_workcells()["ur5_table"].parent / "textures")
    a = load_workcell("ur5_table", check_home=False)
    b = load_workcell(p, check_home=False)
    table_a = next(o for o in a.obstacles if o.name == "table").T_base_obs
    table_b = next(o for o in b.obstacles if o.name == "table").T_base_obs
    # the same world poses seen from a moved base differ exactly by the base pose
    np.testing.assert_allclose(b.T_world_base @ table_b, a.T_world_base @ table_a, atol=1e-12)


@pytest.mark.parametrize(
    "snippet,match",
    [
        ("obstacle:", "unknown key 'obstacle'"),
        ("robot:\n  name: ur55\n", "unknown robot"),
    ],
)
def test_bad_workcells_name_file_and_field(tmp_path, snippet, match):
    src = shipped_workcells()["ur5_table"].read_text()
    if snippet == "obstacle:":
        text = src.replace("obstacles:", "obstacle:", 1)
    else:
        text = src.replace("robot:\n  name: ur5 ", "robot:\n  name: ur55 ", 1)
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(InputError, match=match) as e:
        load_workcell(p)
    assert str(p) in str(e.value)


def test_home_in_collision_is_rejected(tmp_path):
    src = shipped_workcells()["ur5_table"].read_text()
    text = src.replace(
        "home: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]", "home: [0.0, -0.3, 1.0, 0.0, 0.0, 0.0]"
    )
    assert text != src
    p = tmp_path / "bad_home.yaml"
    tex = str(shipped_workcells()["ur5_table"].parent / "textures")
    p.write_text(text.replace("textures/", tex + "/"))
    with pytest.raises(InputError, match="robot.home: in collision"):
        load_workcell(p)


def test_missing_mesh_is_reported(tmp_path):
    p = tmp_path / "mesh.yaml"
    p.write_text("robot: {name: ur5}\nobstacles:\n  - {name: m, type: mesh, file: nope.stl}\n")
    with pytest.raises(InputError, match=r"obstacles\[0\].file: file not found"):
        load_workcell(p)


def _mbm_check(data_dir: Path, robot: str) -> None:
    rdir = data_dir / "mbm" / "robots" / robot
    sdir = data_dir / "mbm" / "problems" / robot / f"table_pick_{robot}"
    wc = make_workcell(Robot(resolve_robot(str(rdir / f"{robot}.urdf"))))
    scenes = sorted(sdir.glob("scene*.yaml"))
    assert len(scenes) == 100
    for scene in scenes:
        wc.replace_obstacles(load_moveit_scene(scene))
        assert wc.obstacles
        start, goal = load_moveit_request(
            scene.with_name(scene.name.replace("scene", "request")), wc.robot.joint_names
        )
        assert wc.robot.is_collision_free(start), f"{scene.name}: start in collision"
        assert wc.robot.is_collision_free(goal), f"{scene.name}: goal in collision"


def test_mbm_table_pick_ur5_all_free(data_dir):
    _mbm_check(data_dir, "ur5")


def test_mbm_table_pick_panda_all_free(data_dir):
    _mbm_check(data_dir, "panda")


def test_moveit_cylinder_dimensions_are_height_radius(tmp_path):
    p = tmp_path / "scene.yaml"
    p.write_text(
        "world:\n  collision_objects:\n    - id: c\n      pose: {position: [1, 0, 0], "
        "orientation: [0, 0, 0, 1]}\n      primitives:\n        - {type: cylinder, "
        "dimensions: [0.5, 0.1]}\n      primitive_poses:\n        - {position: [0, 0, 0.25], "
        "orientation: [0, 0, 0, 1]}\n"
    )
    (o,) = load_moveit_scene(p)
    assert o.size == (0.1, 0.5)  # radius, height
    np.testing.assert_allclose(o.T_base_obs[:3, 3], [1, 0, 0.25])


def test_copy_workcell_gives_an_editable_copy_that_loads(tmp_path):
    from pickplace.workcell import copy_workcell, load_workcell

    out = copy_workcell("ur5_table", tmp_path / "cell")
    assert out == tmp_path / "cell" / "ur5_table.yaml"
    original = load_workcell("ur5_table")
    assert out.read_text() == original.path.read_text()  # comments kept
    copy = load_workcell(out)
    assert copy.hash() == original.hash()
    for o in copy.objects:
        if o.texture is not None:
            assert o.texture.image.is_relative_to(tmp_path / "cell")
    with pytest.raises(InputError, match="exists already"):
        copy_workcell("ur5_table", tmp_path / "cell")


def test_cli_workcell_copy(tmp_path, capsys):
    from pickplace.cli import main

    assert main(["workcell", "copy", "lab6r_bench", str(tmp_path / "mine.yaml")]) == 0
    assert (tmp_path / "mine.yaml").is_file()
    assert (tmp_path / "textures" / "red_box.png").is_file()
    assert main(["workcell", "copy", "lab6r_bench", str(tmp_path / "mine.yaml")]) == 2
    assert "exists already" in capsys.readouterr().err
    assert main(["workcell", "copy", "no_such_cell", str(tmp_path / "x")]) == 2
