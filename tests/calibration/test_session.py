"""Capture session format: round trip, append, and one-line errors for bad input."""

from __future__ import annotations

import numpy as np
import pytest

from pickplace.calibration.session import (
    CaptureSession,
    append_sample,
    read_session,
    write_session,
)
from pickplace.errors import InputError

NAMES = ("j1", "j2", "j3")


def _session(tmp_path, n=3):
    s = CaptureSession(8, 5, 0.02, "ur5", "tool0", NAMES, notes="test")
    write_session(tmp_path, s)
    rng = np.random.default_rng(0)
    qs = []
    for i in range(n):
        img = rng.integers(0, 256, (12, 16), dtype=np.uint8)
        q = rng.uniform(-3, 3, 3)
        qs.append(q)
        out = append_sample(tmp_path, (img, img[:, ::-1].copy()), q, (10.0 + i, 10.001 + i, 10.002 + i))
        assert out.index == i
    return qs


def test_round_trip(tmp_path):
    qs = _session(tmp_path)
    s = read_session(tmp_path)
    meta = (s.cols, s.rows, s.square_m, s.robot, s.tool_frame, s.notes)
    assert meta == (8, 5, 0.02, "ur5", "tool0", "test")
    assert s.joint_names == NAMES and s.pattern == (8, 5)
    assert [x.index for x in s.samples] == [0, 1, 2]
    for x, q in zip(s.samples, qs, strict=True):
        assert np.array_equal(x.q, q)  # radians written with repr(): exact
        assert x.left_path.is_file() and x.right_path.name == f"{x.index:04d}.png"
    assert s.samples[1].t_right == pytest.approx(11.001)
    header = (tmp_path / "samples.csv").read_text().splitlines()[0]
    assert header == "index,t_left,t_right,t_robot,j1,j2,j3"
    # write_session of what was read gives the same files
    before = (tmp_path / "samples.csv").read_text()
    write_session(tmp_path, s)
    assert (tmp_path / "samples.csv").read_text() == before


def test_reordered_joint_columns(tmp_path):
    qs = _session(tmp_path, 1)
    p = tmp_path / "samples.csv"
    head, row = p.read_text().splitlines()
    h, r = head.split(","), row.split(",")
    p.write_text(",".join(h[:4] + h[4:][::-1]) + "\n" + ",".join(r[:4] + r[4:][::-1]) + "\n")
    assert np.array_equal(read_session(tmp_path).samples[0].q, qs[0])


@pytest.mark.parametrize(
    "damage, message",
    [
        (lambda d: (d / "session.yaml").unlink(), "session.yaml: session file not found"),
        (lambda d: (d / "samples.csv").unlink(), "samples.csv: samples file not found"),
        (lambda d: (d / "left" / "0001.png").unlink(), "0001.png: image of sample 1 not found"),
        (lambda d: _edit(d, 0, "idx,t_left,t_right,t_robot,j1,j2,j3"), "header must start with"),
        (lambda d: _edit(d, 0, "index,t_left,t_right,t_robot,j1,j2,j4"), "do not match session.yaml"),
        (lambda d: _edit(d, 2, "1,11.0,11.0,11.0,0.1,0.2"), "(line 3): 6 values for 7 columns"),
        (lambda d: _edit(d, 2, "0,11.0,11.0,11.0,0.1,0.2,0.3"), "duplicate index 0"),
        (lambda d: _edit(d, 1, "0,x,11.0,11.0,0.1,0.2,0.3"), "values must be numbers"),
        (lambda d: (d / "session.yaml").write_text("board: {cols: 8}\njoint_names: [j1]\n"), "board: needs"),
    ],
)
def test_bad_sessions(tmp_path, damage, message):
    _session(tmp_path)
    damage(tmp_path)
    with pytest.raises(InputError, match=None) as e:
        read_session(tmp_path)
    assert message in str(e.value) and "\n" not in str(e.value)


def _edit(d, line, text):
    p = d / "samples.csv"
    lines = p.read_text().splitlines()
    lines[line] = text
    p.write_text("\n".join(lines) + "\n")


def test_append_checks(tmp_path):
    _session(tmp_path, 1)
    img = np.zeros((4, 4), np.uint8)
    with pytest.raises(InputError, match="2 values for the session's 3 joints"):
        append_sample(tmp_path, (img, img), [0.0, 1.0], (0, 0, 0))
    with pytest.raises(InputError, match="sample 0 already exists"):
        append_sample(tmp_path, (img, img), [0.0, 1.0, 2.0], (0, 0, 0), index=0)
    with pytest.raises(InputError, match="uint8"):
        append_sample(tmp_path, (img.astype(float), img), [0.0, 1.0, 2.0], (0, 0, 0))
    assert len(read_session(tmp_path).samples) == 1  # failed appends left nothing behind
    with pytest.raises(InputError, match="folder not found"):
        read_session(tmp_path / "nope")


def test_a_charuco_session_records_its_board_spec(tmp_path):
    spec = "charuco:9x6:0.02:0.015:DICT_4X4_50"
    write_session(tmp_path / "c", CaptureSession(8, 5, 0.02, "ur5", "tool0", NAMES, board=spec))
    text = (tmp_path / "c" / "session.yaml").read_text()
    assert text.startswith(f"board: {spec}\n")
    s = read_session(tmp_path / "c")
    assert s.board == spec and (s.cols, s.rows, s.square_m) == (8, 5, 0.02)
    assert s.board_spec.kind == "charuco" and s.board_spec.dictionary == "DICT_4X4_50"
    # a chessboard session keeps its mapping; a chessboard spec string reads as that chessboard
    _session(tmp_path / "p", n=0)
    assert "board: {cols: 8, rows: 5, square_m: 0.02}" in (tmp_path / "p" / "session.yaml").read_text()
    (tmp_path / "p" / "session.yaml").write_text(text.replace(spec, "chessboard:7x4:0.03"))
    s = read_session(tmp_path / "p")
    assert s.board is None and (s.cols, s.rows, s.square_m) == (7, 4, 0.03)
    for bad, why in (
        ("charuco:9x6:0.02:0.015:DICT_9X9_1", "unknown ArUco dictionary"),
        ("7x4", "square size"),
    ):
        (tmp_path / "p" / "session.yaml").write_text(text.replace(spec, bad))
        with pytest.raises(InputError, match=f"session.yaml: board.*{why}"):
            read_session(tmp_path / "p")
