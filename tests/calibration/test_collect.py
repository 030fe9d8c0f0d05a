"""pickplace collect: samples appended with capture times, skew and visibility checks, stdin joints."""

from __future__ import annotations

import io
import os

import cv2
import numpy as np
import pytest

from pickplace.calibration.collect import parse_joint_line
from pickplace.calibration.session import read_session
from pickplace.cli import main
from pickplace.errors import InputError

Q = "0.1,-1.2,1.3,-1.4,1.5,0.6"


def board_image(tmp_path, name, t, visible=True):
    """A 9x6-square (8x5 inner corners) chessboard drawn on a white page, file mtime ``t``."""
    img = np.full((360, 640), 200, np.uint8)
    if visible:
        for j in range(6):
            for i in range(9):
                if (i + j) % 2 == 0:
                    img[60 + 30 * j : 90 + 30 * j, 150 + 30 * i : 180 + 30 * i] = 20
    p = tmp_path / name
    cv2.imwrite(str(p), img)
    os.utime(p, (t, t))
    return p


def test_parse_joint_line():
    assert parse_joint_line("  # comment", 6) is None
    t, q = parse_joint_line("1700000000.5, " + Q, 6)
    assert t == 1700000000.5 and q.shape == (6,)
    t, q = parse_joint_line(Q.replace(",", " "), 6)
    assert t is None and q[0] == 0.1
    with pytest.raises(InputError, match="5 numbers for 6 joints"):
        parse_joint_line("1 2 3 4 5", 6)


def test_collect_files_creates_session(tmp_path, capsys):
    t = 1.7e9
    left, right = board_image(tmp_path, "l.png", t), board_image(tmp_path, "r.png", t + 0.01)
    s = tmp_path / "session"
    assert (
        main(
            [
                "collect",
                "--session",
                str(s),
                "--left-image",
                str(left),
                "--right-image",
                str(right),
                "--joints",
                Q,
            ]
        )
        == 0
    )
    sess = read_session(s)
    assert len(sess.samples) == 1 and sess.pattern == (8, 5) and len(sess.joint_names) == 6
    smp = sess.samples[0]
    assert smp.t_left == pytest.approx(t) and smp.t_right == pytest.approx(t + 0.01)
    assert smp.t_robot == pytest.approx(t + 0.005)  # untimestamped line takes the images' time
    np.testing.assert_allclose(smp.q, [float(v) for v in Q.split(",")])
    assert "appended 1 sample" in capsys.readouterr().out


def test_collect_stdin_skew_and_visibility(tmp_path, monkeypatch, capsys):
    t = 1.7e9
    L, R = tmp_path / "L", tmp_path / "R"
    L.mkdir()
    R.mkdir()
    for k, vis in enumerate([True, True, False]):
        board_image(L, f"{k}.png", t + 10 * k, vis)
        board_image(R, f"{k}.png", t + 10 * k + 0.002, vis)
    lines = f"{t + 0.01},{Q}\n# driver comment\n{t + 10.3},{Q}\n{t + 20},{Q}\n"
    monkeypatch.setattr("sys.stdin", io.StringIO(lines))
    s = tmp_path / "session"
    rc = main(
        [
            "collect",
            "--session",
            str(s),
            "--left-image",
            str(L),
            "--right-image",
            str(R),
            "--joints-from",
            "-",
            "--max-skew",
            "0.05",
        ]
    )
    out = capsys.readouterr()
    assert rc == 1 and "2 sample(s) refused" in out.err
    assert "joint line 3): images and joints 0.30" in out.out  # 0.3 s skew
    assert "joint line 4): board 8x5 not found in the left image" in out.out
    sess = read_session(s)
    assert [x.index for x in sess.samples] == [0] and sess.samples[0].t_robot == pytest.approx(t + 0.01)


def test_collect_bad_input(tmp_path, capsys):
    left = board_image(tmp_path, "l.png", 1.7e9)
    s = tmp_path / "session"
    assert (
        main(
            [
                "collect",
                "--session",
                str(s),
                "--left-image",
                str(left),
                "--right-image",
                str(left),
                "--joints",
                "1,2,3",
            ]
        )
        == 2
    )
    assert "3 numbers for 6 joints" in capsys.readouterr().err
    assert (
        main(["collect", "--session", str(s), "--left", "0", "--left-image", str(left), "--joints", Q]) == 2
    )
    assert (
        main(
            [
                "collect",
                "--session",
                str(s),
                "--left-image",
                str(left),
                "--right-image",
                str(tmp_path / "missing.png"),
                "--joints",
                Q,
            ]
        )
        == 2
    )
    assert not s.exists()


@pytest.mark.parametrize(
    ("line", "joint"),
    [
        ("6, -69, 75, -80, 86, 34", "shoulder_pan_joint = 6"),  # degrees (6 is beyond +-pi)
        ("0.1, 1.2, 1.3, -1.4, 1.5, 0.6", "shoulder_lift_joint = 1.2"),  # outside [-pi, 0]
        ("0.1, -1.2, 1.3, -1.4, 1.5, 90", "wrist_3_joint = 90"),
    ],
)
def test_collect_refuses_degrees_and_out_of_limit_joints(tmp_path, ur5_table, line, joint):
    from pickplace.calibration.collect import collect_samples, file_pairs

    t = 1.7e9
    left, right = board_image(tmp_path, "l.png", t), board_image(tmp_path, "r.png", t)
    s = tmp_path / "session"
    with pytest.raises(InputError) as e:
        collect_samples(s, ur5_table, ["# header", line], file_pairs(left, right))
    msg = str(e.value)
    assert "joint line 2" in msg and "degrees? the file must hold radians" in msg
    assert joint.split(" = ")[0] in msg
    assert not (s / "samples.csv").exists()


def test_collect_one_camera_writes_a_mono_session(tmp_path, capsys):
    t = 1.7e9
    imgs = tmp_path / "imgs"
    imgs.mkdir()
    for k, vis in enumerate([True, False, True]):
        board_image(imgs, f"{k}.png", t + 10 * k, vis)
    s = tmp_path / "session"
    lines = "\n".join(f"{t + 10 * k:.3f},{Q}" for k in range(3))
    argv = [
        "collect",
        "--session",
        str(s),
        "--image",
        str(imgs),
        "--setup",
        "eye-in-hand",
        "--joints-from",
        "-",
    ]
    import sys

    old = sys.stdin
    sys.stdin = io.StringIO(lines + "\n")
    try:
        rc = main(argv)
    finally:
        sys.stdin = old
    out = capsys.readouterr()
    assert rc == 1 and "board 8x5 not found in the camera image" in out.out  # the hidden one, named
    sess = read_session(s)
    assert (sess.setup, sess.camera) == ("eye-in-hand", "mono")
    assert [smp.index for smp in sess.samples] == [0, 1]
    assert sess.samples[0].left_path == s / "images" / "0000.png" and sess.samples[0].right_path is None
    assert sess.samples[1].t_left == pytest.approx(t + 20) and sess.samples[1].t_robot == pytest.approx(
        t + 20
    )
    assert (s / "samples.csv").read_text().startswith("index,t_image,t_robot,")
    # a stereo pair into this mono session, or one camera into a stereo session: one line, exit 2
    left, right = board_image(tmp_path, "l.png", t), board_image(tmp_path, "r.png", t)
    rc = main(
        [
            "collect",
            "--session",
            str(s),
            "--left-image",
            str(left),
            "--right-image",
            str(right),
            "--setup",
            "eye-in-hand",
            "--joints",
            Q,
        ]
    )
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "mono camera" in err
    rc = main(["collect", "--session", str(s), "--image", str(left), "--joints", Q])
    err = capsys.readouterr().err
    assert rc == 2 and "recorded eye-in-hand" in err
    rc = main(
        ["collect", "--session", str(s), "--image", str(left), "--left-image", str(left), "--joints", Q]
    )
    assert rc == 2 and "one camera" in capsys.readouterr().err


def test_a_charuco_session_accepts_a_partly_hidden_board(tmp_path):
    from pickplace.calibration.board_spec import parse_board_spec
    from pickplace.calibration.collect import session_board_found
    from pickplace.calibration.session import CaptureSession
    from pickplace.sim.board_images import charuco_texture

    spec = "charuco:7x5:0.035:0.026:DICT_4X4_50"
    img = cv2.cvtColor(charuco_texture(parse_board_spec(spec))[0], cv2.COLOR_BGR2GRAY)
    sess = CaptureSession(6, 4, 0.035, "ur5", "tool0", ("j",), board=spec)
    hidden = img.copy()
    hidden[:, : img.shape[1] // 3] = 128  # a third of the board behind a plate
    assert session_board_found(img, sess) and session_board_found(hidden, sess)
    # a chessboard session looks for the whole grid: the hidden board is not its board; nor is it
    # another dictionary's
    assert not session_board_found(hidden, CaptureSession(6, 4, 0.035, "ur5", "tool0", ("j",)))
    other = CaptureSession(6, 4, 0.035, "ur5", "tool0", ("j",), board=spec.replace("4X4_50", "5X5_100"))
    assert not session_board_found(img, other)
