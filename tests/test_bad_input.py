"""Bad input and unsafe outputs through the CLI: one line naming the file, exit 2, nothing lost.

Every case runs ``pickplace`` in-process and asserts: the exit status, exactly one line on stderr that
names the file at fault, no traceback, and that an earlier output (or the user's own files) is
byte-identical afterwards.
"""

from __future__ import annotations

import errno
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

import pickplace.io as pio
from pickplace.cli import main
from pickplace.workcell import shipped_workcells

WORKCELL = shipped_workcells()["ur5_table"]


def run_cli(argv: list[str], capsys) -> tuple[int, str, str]:
    capsys.readouterr()
    rc = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def assert_one_line(err: str, *names: str | Path) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, f"expected one line on stderr, got: {err!r}"
    assert "Traceback" not in err
    for n in names:
        assert str(n) in lines[0], f"{n} not named in: {lines[0]}"
    return lines[0]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


# ------------------------------------------------------------------ bad workcell files
def _workcell_with(tmp_path: Path, old: str, new: str) -> Path:
    text = WORKCELL.read_text()
    assert old in text, old
    p = tmp_path / "cell.yaml"
    p.write_text(text.replace(old, new, 1))
    shutil.copytree(WORKCELL.parent / "textures", tmp_path / "textures")
    return p


ALIAS_BOMB = "".join(
    [
        "\nbomb0: &b0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n",
        *[f"bomb{i}: &b{i} [{', '.join([f'*b{i - 1}'] * 10)}]\n" for i in range(1, 9)],
    ]
)

WORKCELL_CASES = {
    "cols not a number": ("cols: 8", 'cols: "eight"', "marker.cols"),
    "cols not whole": ("cols: 8", "cols: 8.5", "marker.cols"),
    "image size zero": ("image_size: [1280, 720]", "image_size: [0, 0]", "image_size"),
    "non-rigid matrix": (
        "base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}",
        "base_pose: {matrix: [1.02, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]}",
        "base_pose",
    ),
    "rpy in radians": (
        "base_pose: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}",
        "base_pose: {xyz: [0, 0, 0], rpy: [0, 0, 1.5]}",
        "rpy",
    ),
    "non-finite": ("square_m: 0.02", "square_m: .nan", "marker.square_m"),
    "huge value": ("cols: 8", "cols: [" + ", ".join(["1"] * 100_000) + "]", "marker.cols"),
}


@pytest.mark.parametrize("case", list(WORKCELL_CASES))
def test_workcell_check_bad_values(tmp_path, capsys, case):
    old, new, field = WORKCELL_CASES[case]
    p = _workcell_with(tmp_path, old, new)
    t = time.perf_counter()
    rc, _, err = run_cli(["workcell", "check", p], capsys)
    assert rc == 2
    line = assert_one_line(err, p)
    assert field.split(".")[-1] in line
    assert len(line) < 400, "an error line must quote at most an excerpt of a bad value"
    assert time.perf_counter() - t < 10


def test_workcell_alias_bomb_is_refused_fast(tmp_path, capsys):
    p = _workcell_with(tmp_path, "square_m: 0.02", "square_m: *b8")
    p.write_text(ALIAS_BOMB + p.read_text())
    t = time.perf_counter()
    rc, _, err = run_cli(["workcell", "check", p], capsys)
    assert rc == 2 and "alias" in assert_one_line(err, p)
    assert time.perf_counter() - t < 5


def test_workcell_not_utf8_and_truncated(tmp_path, capsys):
    p = tmp_path / "latin1.yaml"
    p.write_bytes(WORKCELL.read_text().replace("ur5_table", "caf\u00e9").encode("latin-1"))
    rc, _, err = run_cli(["workcell", "check", p], capsys)
    assert rc == 2 and "UTF-8" in assert_one_line(err, p)
    q = tmp_path / "cut.yaml"
    q.write_bytes(WORKCELL.read_bytes()[:1500])
    rc, _, err = run_cli(["workcell", "check", q], capsys)
    assert rc == 2
    assert_one_line(err, q)


MOVEIT_SCENE = """world:
  collision_objects:
    - id: box
      pose: {position: [0.5, 0, 0.2], orientation: [0, 0, 0, 1]}
      primitives: [{type: box, dimensions: DIMS}]
      primitive_poses: [{position: POS, orientation: [0, 0, 0, 1]}]
"""


@pytest.mark.parametrize(
    "dims, pos, what",
    [
        ('["a", "b", "c"]', "[0, 0, 0]", "dimensions"),
        ("[0.1, .nan, 0.1]", "[0, 0, 0]", "dimensions"),
        ("[0.1, -0.1, 0.1]", "[0, 0, 0]", "dimensions"),
        ("[0.1, 0.1, 0.1]", "[0, .nan, 0]", "position"),
        ("[0.1, 0.1, 0.1]", "[0, 0]", "position"),
    ],
)
def test_moveit_scene_bad_numbers(tmp_path, capsys, dims, pos, what):
    p = tmp_path / "scene.yaml"
    p.write_text(MOVEIT_SCENE.replace("DIMS", dims).replace("POS", pos))
    rc, _, err = run_cli(["workcell", "check", "--scene", p], capsys)
    assert rc == 2 and what in assert_one_line(err, p)


def test_moveit_scene_alias_bomb(tmp_path, capsys):
    p = tmp_path / "scene.yaml"
    p.write_text(ALIAS_BOMB + MOVEIT_SCENE.replace("DIMS", "*b8").replace("POS", "[0, 0, 0]"))
    t = time.perf_counter()
    rc, _, err = run_cli(["workcell", "check", "--scene", p], capsys)
    assert rc == 2 and "alias" in assert_one_line(err, p)
    assert time.perf_counter() - t < 5


# ------------------------------------------------------------------ folder outputs never destroy
@pytest.fixture
def users_folder(tmp_path) -> Path:
    d = tmp_path / "thesis"
    (d / "chapter1").mkdir(parents=True)
    (d / "chapter1" / "draft.tex").write_text("three years of work")
    (d / "notes.txt").write_text("do not lose")
    return d


def _handeye_yaml(folder: Path) -> Path:
    p = folder / "he_input.yaml"
    p.write_text("T_base_cam: [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 1], [0, 0, 0, 1]]\n")
    return p


FOLDER_VERBS = {
    "simulate scene": lambda out: ["simulate", "scene", "--out", out, "--image-scale", "0.25"],
    "simulate stereo-calibration": lambda out: [
        "simulate",
        "stereo-calibration",
        "--out",
        out,
        "--views",
        "2",
    ],
    "simulate calibration": lambda out: ["simulate", "calibration", "--out", out, "--poses", "2"],
    "demo": lambda out: ["demo", "--out", out, "--views", "4", "--poses", "4"],
    "bench planners": lambda out: ["bench", "planners", "--out", out, "--runs", "1", "--no-progress"],
    "export handeye": lambda out: [
        "export",
        "handeye",
        "--handeye",
        _handeye_yaml(Path(out).parent),
        "--out",
        out,
    ],
}


@pytest.mark.parametrize("verb", list(FOLDER_VERBS))
def test_folder_output_never_replaces_a_users_folder(users_folder, capsys, verb):
    before = snapshot(users_folder)
    t = time.perf_counter()
    rc, _, err = run_cli(FOLDER_VERBS[verb](users_folder), capsys)
    assert rc == 2
    assert "not written by pickplace" in assert_one_line(err, users_folder)
    assert snapshot(users_folder) == before
    assert time.perf_counter() - t < 15, "the output must be refused before the work, not after"


@pytest.mark.parametrize("verb", list(FOLDER_VERBS))
def test_folder_output_never_replaces_a_file(tmp_path, capsys, verb):
    f = tmp_path / "results.csv"
    f.write_text("a,b\n1,2\n")
    rc, _, err = run_cli(FOLDER_VERBS[verb](f), capsys)
    assert rc == 2
    assert_one_line(err, f)
    assert f.read_text() == "a,b\n1,2\n"


def test_folder_output_under_a_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    rc, _, err = run_cli(["simulate", "scene", "--out", f / "scene"], capsys)
    assert rc == 2
    assert_one_line(err, f)


def test_folder_output_replaces_its_own_earlier_output(tmp_path, capsys):
    out = tmp_path / "scene"
    args = ["simulate", "scene", "--out", out, "--image-scale", "0.25"]
    assert run_cli(args, capsys)[0] == 0
    assert (out / pio.OUTPUT_MARKER).is_file()
    (out / "left.png").write_bytes(b"stale")
    assert run_cli(args, capsys)[0] == 0
    assert (out / "left.png").read_bytes() != b"stale"


def test_bench_mbm_out_equal_to_or_containing_its_problems(tmp_path, capsys):
    from conftest import shared_data

    src = shared_data("mbm", "problems", "panda", "table_pick_panda")
    robots = shared_data("mbm", "robots")
    sets = tmp_path / "sets"
    probs = sets / "table_pick_panda"
    probs.mkdir(parents=True)
    for name in ("scene0001.yaml", "request0001.yaml"):
        shutil.copy(src / name, probs / name)
    before = snapshot(sets)
    for out in (probs, sets, robots):
        argv = ["bench", "mbm", "--robot-dir", robots, "--problems", probs, "--out", out, "--no-progress"]
        rc, _, err = run_cli(argv, capsys)
        assert rc == 2
        assert "input" in assert_one_line(err, out)
        assert snapshot(sets) == before


# ------------------------------------------------------------------ a full disk keeps the old file
def _full_disk(monkeypatch):
    def no_space(fd, data):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(pio, "_write_all", no_space)


def test_full_disk_keeps_the_earlier_file(tmp_path, capsys, monkeypatch):
    dest = tmp_path / "cell"
    assert run_cli(["workcell", "copy", "ur5_table", dest], capsys)[0] == 0
    before = snapshot(dest)
    _full_disk(monkeypatch)
    rc, out, err = run_cli(["workcell", "copy", "ur5_table", dest, "--force"], capsys)
    assert rc == 2
    line = assert_one_line(err, dest)
    assert "No space left" in line and "wrote" not in out
    assert snapshot(dest) == before
    assert not [p for p in dest.rglob("*.tmp")], "a temp file was left behind"


def test_full_disk_folder_output_keeps_the_earlier_folder(tmp_path, capsys, monkeypatch):
    out = tmp_path / "scene"
    args = ["simulate", "scene", "--out", out, "--image-scale", "0.25"]
    assert run_cli(args, capsys)[0] == 0
    before = snapshot(out)
    _full_disk(monkeypatch)
    rc, _, err = run_cli([*args, "--seed", "5"], capsys)
    assert rc == 2
    assert_one_line(err)
    assert snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene"], "temporary folders left behind"


def test_stereo_yaml_write_on_a_full_disk(tmp_path, monkeypatch):
    from pickplace.camera import read_stereo_yaml, write_stereo_yaml
    from pickplace.errors import OutputError
    from pickplace.workcell import load_workcell

    rig = load_workcell("ur5_table").stereo
    p = write_stereo_yaml(tmp_path / "stereo.yaml", rig)
    good = p.read_bytes()
    _full_disk(monkeypatch)
    with pytest.raises(OutputError, match="No space left"):
        write_stereo_yaml(p, rig.__class__(rig.left.scaled(0.5), rig.right.scaled(0.5), rig.R, rig.T))
    assert p.read_bytes() == good
    assert np.allclose(read_stereo_yaml(p).left.K, rig.left.K)


def test_file_output_is_a_folder(tmp_path, capsys):
    d = tmp_path / "plan.json"
    d.mkdir()
    (d / "keep").write_text("x")
    rc, _, err = run_cli(["workcell", "copy", "ur5_table", d / ".." / "x.yaml"], capsys)
    assert rc == 0
    from pickplace.errors import OutputError
    from pickplace.io import atomic_write_text

    with pytest.raises(OutputError, match="is a folder"):
        atomic_write_text(d, "{}")
    assert (d / "keep").read_text() == "x"


# ------------------------------------------------------------------ damaged stereo.yaml
def _stereo_file(tmp_path: Path) -> Path:
    from pickplace.camera import write_stereo_yaml
    from pickplace.workcell import load_workcell

    return write_stereo_yaml(tmp_path / "stereo.yaml", load_workcell("ur5_table").stereo)


def _edit_node(p: Path, node: str, fn) -> None:
    import cv2

    fs = cv2.FileStorage(str(p), cv2.FILE_STORAGE_READ)
    nodes = {k: fs.getNode(k).mat() for k in fs.root().keys() if fs.getNode(k).isMap()}
    fs.release()
    nodes[node] = fn(nodes[node])
    out = cv2.FileStorage(str(p), cv2.FILE_STORAGE_WRITE)
    for k, v in nodes.items():
        out.write(k, v)
    out.release()


@pytest.mark.parametrize(
    "node, fn, what",
    [
        ("R", lambda R: R * 1.02, "not a rotation"),
        ("R", lambda R: -R, "reflection"),
        ("K1", lambda K: K * np.nan, "not finite"),
        ("K1", lambda K: K * np.array([[0, 1, 1], [1, 0, 1], [1, 1, 1]]), "focal"),
        ("T", lambda T: T * 0, "baseline"),
        ("D2", lambda D: D * np.inf, "not finite"),
        ("image_size", lambda s: s * 0, "image_size"),
    ],
)
def test_damaged_stereo_yaml_is_refused(tmp_path, capsys, node, fn, what):
    p = _stereo_file(tmp_path)
    _edit_node(p, node, fn)
    img = tmp_path / "l.png"
    import cv2

    cv2.imwrite(str(img), np.zeros((720, 1280, 3), np.uint8))
    rc, _, err = run_cli(
        ["detect", "--left", img, "--right", img, "--stereo", p, "--out", tmp_path / "d.json"], capsys
    )
    assert rc == 2
    assert what in assert_one_line(err, p)
    assert not (tmp_path / "d.json").exists()


def test_truncated_stereo_yaml(tmp_path):
    from pickplace.camera import read_stereo_yaml
    from pickplace.errors import InputError

    p = _stereo_file(tmp_path)
    p.write_bytes(p.read_bytes()[:300])
    with pytest.raises(InputError, match=str(p)):
        read_stereo_yaml(p)


# ------------------------------------------------------------------ damaged and stale roadmaps
@pytest.fixture(scope="module")
def roadmap_file(tmp_path_factory) -> Path:
    from pickplace.planning.roadmap import build_roadmap
    from pickplace.workcell import load_workcell

    p = tmp_path_factory.mktemp("rm") / "cell.roadmap.npz"
    build_roadmap(load_workcell("ur5_table"), milestones=30).save(p)
    return p


@pytest.mark.parametrize("damage", ["truncated", "bit-flipped", "empty", "text"])
def test_damaged_roadmap_is_one_line(tmp_path, roadmap_file, damage):
    from pickplace.errors import InputError
    from pickplace.planning.roadmap import Roadmap
    from pickplace.workcell import load_workcell

    data = bytearray(roadmap_file.read_bytes())
    if damage == "truncated":
        data = data[: len(data) // 2]
    elif damage == "bit-flipped":
        for k in range(200, len(data) - 200, 97):
            data[k] ^= 0x55
    elif damage == "empty":
        data = bytearray()
    else:
        data = bytearray(b"vertices: [1, 2, 3]\n")
    p = tmp_path / "bad.npz"
    p.write_bytes(bytes(data))
    with pytest.raises(InputError) as e:
        Roadmap.load(p, load_workcell("ur5_table"))
    msg = str(e.value)
    assert str(p) in msg and "allow_pickle" not in msg and "\n" not in msg


def test_roadmap_is_rechecked_when_limits_narrow(tmp_path, roadmap_file):
    from pickplace.planning.roadmap import Roadmap
    from pickplace.workcell import load_workcell

    wc = load_workcell("ur5_table")
    joint = wc.robot.joint_names[0]
    p = _workcell_with(tmp_path, f"    {joint}: [-180, 180]\n", f"    {joint}: [-30, 30]\n")
    wc30 = load_workcell(p, check_home=False)
    assert wc30.hash() != wc.hash()
    rm = Roadmap.load(roadmap_file, wc30)
    assert rm.header.get("revalidate")
    rng = np.random.default_rng(3)
    answered = 0
    for _ in range(15):
        qs, qg = wc30.robot.random_q(rng), wc30.robot.random_q(rng)
        if not (wc30.robot.is_collision_free(qs) and wc30.robot.is_collision_free(qg)):
            continue
        r = rm.query(qs, qg)
        if r.valid:
            answered += 1
            assert all(wc30.robot.within_limits(q) for q in r.waypoints)
    assert answered > 0


def test_hash_changes_with_everything_that_decides_validity(tmp_path):
    from pickplace.workcell import load_workcell

    base = load_workcell("ur5_table").hash()
    text = WORKCELL.read_text()
    variants = {
        "limits": ("    wrist_2_joint: [-180, 180]\n", "    wrist_2_joint: [-180, 170]\n"),
        "tool collision": ("radius: 0.045", "radius: 0.05"),
        "touch links": ("finger_depth_m: 0.03}", "finger_depth_m: 0.03, touch_links: [wrist_3_link]}"),
        "obstacle": (
            "\nobstacles:",
            "\nobstacles:\n  - {name: post, type: sphere, radius: 0.01, pose: {xyz: [2, 2, 2]}}\n#",
        ),
    }
    for name, (old, new) in variants.items():
        if old not in text:
            pytest.fail(f"the workcell no longer has '{old}' for the {name} variant")
        (tmp_path / name).mkdir()
        p = _workcell_with(tmp_path / name, old, new)
        assert load_workcell(p, check_home=False).hash() != base, name


def test_bench_mbm_skips_and_reports_a_bad_problem(tmp_path, capsys):
    from conftest import shared_data

    src = shared_data("mbm", "problems", "panda", "table_pick_panda")
    probs = tmp_path / "table_pick_panda"
    probs.mkdir()
    for k in ("0001", "0002"):
        for kind in ("scene", "request"):
            shutil.copy(src / f"{kind}{k}.yaml", probs / f"{kind}{k}.yaml")
    (probs / "scene0002.yaml").write_text(
        MOVEIT_SCENE.replace("DIMS", '["a", 1, 1]').replace("POS", "[0, 0, 0]")
    )
    out = tmp_path / "bench"
    argv = ["bench", "mbm", "--robot-dir", shared_data("mbm", "robots"), "--problems", probs]
    rc, _, err = run_cli([*argv, "--time", "2", "--out", out, "--no-progress"], capsys)
    assert rc == 0, err
    rows = (out / "runs.csv").read_text().splitlines()
    assert len(rows) == 3 and "skipped: " in rows[2] and "dimensions" in rows[2]
    md = (out / "summary.md").read_text()
    assert "Problems skipped (1" in md and "scene0002.yaml" in md
    import json

    (summary,) = json.loads((out / "summary.json").read_text())["summaries"]
    assert summary["problems"] == 1 and summary["solved_pct"] == 100


# ------------------------------------------------------------------ single-file outputs, every verb
def _detections(tmp_path: Path) -> Path:
    import json

    from pickplace.geometry import make_T, rpy_to_R
    from pickplace.workcell import load_workcell

    z = load_workcell("ur5_table").table.z_top
    p = tmp_path / "detections.json"
    T = make_T(rpy_to_R([0, 0, 0.3]), [0.45, -0.2, z + 0.02])  # red_box resting on the table
    p.write_text(json.dumps([{"name": "red_box", "T_base_obj": T.tolist()}]))
    return p


def _pairs(tmp_path: Path) -> Path:
    import cv2

    d = tmp_path / "pairs"
    d.mkdir()
    for k in ("01", "02"):
        for side in ("left", "right"):
            cv2.imwrite(str(d / f"{side}{k}.png"), np.zeros((48, 64), np.uint8))
    return d


FILE_VERBS = {
    "calibrate plan-poses": lambda t, out: ["calibrate", "plan-poses", "--n", "3", "--out", out],
    "calibrate stereo": lambda t, out: [
        "calibrate",
        "stereo",
        "--images",
        _pairs(t),
        "--square",
        "0.02",
        "--out",
        out,
    ],
    "ik": lambda t, out: ["ik", "--pose", "0.45 -0.1 0.2 180 0 0", "--out", out],
    "roadmap build": lambda t, out: ["roadmap", "build", "--milestones", "5", "--out", out],
    "plan": lambda t, out: [
        *("plan", "--detections", _detections(t), "--object", "red_box", "--place", "bin_a"),
        *("--out", out),
    ],
    "export scene": lambda t, out: ["export", "scene", "--out", out],
    "workcell copy": lambda t, out: ["workcell", "copy", "ur5_table", out],
}


@pytest.mark.parametrize("verb", list(FILE_VERBS))
def test_file_output_that_is_a_users_folder(tmp_path, capsys, verb):
    folder = tmp_path / "out.yaml"
    folder.mkdir()
    (folder / "keep.txt").write_text("mine")
    before = snapshot(tmp_path)
    rc, _, err = run_cli(FILE_VERBS[verb](tmp_path, folder), capsys)
    assert rc == 2
    assert_one_line(err, folder)
    assert {k: v for k, v in snapshot(tmp_path).items() if k in before} == before


@pytest.mark.parametrize("verb", [v for v in FILE_VERBS if v != "calibrate stereo"])  # (its write: above)
def test_file_output_without_write_permission(tmp_path, capsys, monkeypatch, verb):
    """Root ignores permission bits, so 'read-only' is the error a writer gets: EACCES / EROFS."""
    out = tmp_path / "result.out"
    if verb == "workcell copy":
        out = tmp_path / "copy" / "cell.yaml"
    for code, text in ((errno.EACCES, "Permission denied"), (errno.EROFS, "Read-only file system")):

        def refuse(fd, data, code=code, text=text):
            raise OSError(code, text)

        monkeypatch.setattr(pio, "_write_all", refuse)
        (tmp_path / str(code)).mkdir()
        rc, _, err = run_cli(FILE_VERBS[verb](tmp_path / str(code), out), capsys)
        assert rc == 2, err
        assert text in assert_one_line(err, out)
        assert not out.exists()
        assert not [p for p in tmp_path.rglob("*.tmp")]


# ------------------------------------------------------------------ every YAML reader × bad values
def _session(tmp_path: Path, yaml_text: str | None = None, csv_row: str | None = None) -> Path:
    d = tmp_path / "session"
    (d / "left").mkdir(parents=True)
    (d / "right").mkdir()
    names = (
        "shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint"
    )
    (d / "session.yaml").write_text(
        yaml_text or f"board: {{cols: 8, rows: 5, square_m: 0.02}}\nrobot: ur5\njoint_names: [{names}]\n"
    )
    row = csv_row or "0,1.0,1.0,1.0,0.1,-1.2,1.3,-1.5,-1.5,0.2"
    (d / "samples.csv").write_text(
        "index,t_left,t_right,t_robot," + names.replace(" ", "") + "\n" + row + "\n"
    )
    return d


def _read_session(p):
    from pickplace.calibration.session import read_session

    return read_session(p, check_images=False)


def _read_handeye(p):
    from pickplace.calibration.handeye import read_handeye

    return read_handeye(p)


def _read_request(p):
    from pickplace.workcell import load_moveit_request

    return load_moveit_request(p, ["a", "b"])


def _read_marker(p):
    from pickplace.stages.calibrate import read_marker_in_tool

    return read_marker_in_tool(p)


ROT = "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]"
REQUEST = "start_state: {joint_state: {name: [a, b], position: START}}\ngoal_constraints:\n" + (
    "  - joint_constraints: [{joint_name: a, position: 0.1}, {joint_name: b, position: 0.2}]\n"
)
READERS = {
    # reader, file name, good text, {bad class: text}
    "handeye.yaml": (
        _read_handeye,
        "handeye.yaml",
        f"T_base_cam: {ROT}\n",
        {
            "wrong type": "T_base_cam: eight\n",
            "non-finite": f"T_base_cam: {ROT.replace('[0, 0, 0, 1]', '[0, 0, .nan, 1]')}\n",
            "not rigid": f"T_base_cam: {ROT.replace('[1, 0, 0, 0]', '[1.02, 0, 0, 0]', 1)}\n",
            "wrong size": "T_base_cam: [[1, 0], [0, 1]]\n",
            "aliases": ALIAS_BOMB + "T_base_cam: *b8\n",
        },
    ),
    "marker_in_tool.yaml": (
        _read_marker,
        "mount.yaml",
        f"T_tool_board: {ROT}\n",
        {
            "wrong type": "T_tool_board: {a: 1}\n",
            "non-finite": f"T_tool_board: {ROT.replace('[0, 0, 1, 0]', '[0, 0, 1, .inf]')}\n",
            "not rigid": f"T_tool_board: {ROT.replace('[0, 1, 0, 0]', '[0, 0.5, 0, 0]')}\n",
            "aliases": ALIAS_BOMB + "T_tool_board: *b8\n",
        },
    ),
    "MoveIt request": (
        _read_request,
        "request.yaml",
        REQUEST.replace("START", "[0.0, 0.0]"),
        {
            "wrong type": REQUEST.replace("START", '["x", "y"]'),
            "non-finite": REQUEST.replace("START", "[.nan, 0.0]"),
            "wrong size": REQUEST.replace("START", "[0.0]"),
            "aliases": ALIAS_BOMB + REQUEST.replace("START", "*b8"),
        },
    ),
}


@pytest.mark.parametrize(
    "reader, case", [(r, c) for r, (_, _, _, bad) in READERS.items() for c in ["good", *bad]]
)
def test_every_yaml_reader_refuses_bad_values(tmp_path, reader, case):
    from pickplace.errors import InputError

    fn, name, good, bad = READERS[reader]
    p = tmp_path / name
    p.write_text(good if case == "good" else bad[case])
    if case == "good":
        fn(p)  # the reader itself works, so each bad case fails for its own reason
        return
    t = time.perf_counter()
    with pytest.raises(InputError) as e:
        fn(p)
    msg = str(e.value)
    assert str(p) in msg and "\n" not in msg and len(msg) < 400
    assert time.perf_counter() - t < 5


SESSION_CASES = {
    "joints in degrees": (None, "0,1.0,1.0,1.0,10,-70,75,-90,-90,12", "degrees"),
    "non-finite joint": (None, "0,1.0,1.0,1.0,nan,-1.2,1.3,-1.5,-1.5,0.2", "samples.csv"),
    "text joint": (None, "0,1.0,1.0,1.0,abc,-1.2,1.3,-1.5,-1.5,0.2", "samples.csv"),
    "missing column": (None, "0,1.0,1.0,1.0,0.1,-1.2", "samples.csv"),
    "board cols text": ("board: {cols: eight, rows: 5, square_m: 0.02}\nrobot: ur5\n", None, "session.yaml"),
    "aliases": (ALIAS_BOMB + "board: *b8\nrobot: ur5\n", None, "session.yaml"),
}


@pytest.mark.parametrize("case", list(SESSION_CASES))
def test_session_reader_refuses_bad_values(tmp_path, case):
    from pickplace.errors import InputError

    yaml_text, row, named = SESSION_CASES[case]
    _read_session(_session(tmp_path / "good"))
    d = _session(tmp_path / "bad", yaml_text, row)
    with pytest.raises(InputError) as e:
        _read_session(d)
    msg = str(e.value)
    assert named in msg and "\n" not in msg and len(msg) < 400
