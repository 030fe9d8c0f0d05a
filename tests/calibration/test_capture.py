"""capture stereo on two MJPG video files rendered from known board poses."""

from __future__ import annotations

import csv

import cv2
import numpy as np
import pytest

from pickplace.calibration.board import detect_board
from pickplace.calibration.capture import CaptureOptions, capture_stereo
from pickplace.errors import InputError
from stereo_synth import BoardRenderer, board_poses, project_board, ur5_like_rig

FPS = 5.0


@pytest.fixture(scope="module")
def videos(tmp_path_factory):
    """10 frames: board in both (0, 1, 3, 5, 6, 8, 9), only left (4), only right (7), none (2)."""
    d = tmp_path_factory.mktemp("videos")
    rig = ur5_like_rig((640, 360))
    pattern, square = (9, 6), 0.05
    rl, rr = BoardRenderer(rig.left, pattern, square), BoardRenderer(rig.right, pattern, square)
    poses = [
        T
        for T in board_poses(60, 4, pattern, square, z_range=(0.8, 1.2), tilt_deg=25)
        if project_board(rig, T, pattern, square)[2]
    ][:10]
    assert len(poses) == 10
    blank = np.full((360, 640), 128, np.uint8)
    wl = cv2.VideoWriter(str(d / "left.avi"), cv2.VideoWriter_fourcc(*"MJPG"), FPS, (640, 360))
    wr = cv2.VideoWriter(str(d / "right.avi"), cv2.VideoWriter_fourcc(*"MJPG"), FPS, (640, 360))
    both = []
    for k, T in enumerate(poses):
        il = blank if k in (2, 7) else rl.render(T)
        ir = blank if k in (2, 4) else rr.render(rig.T_right_left @ T)
        wl.write(cv2.cvtColor(il, cv2.COLOR_GRAY2BGR))
        wr.write(cv2.cvtColor(ir, cv2.COLOR_GRAY2BGR))
        if k not in (2, 4, 7):
            both.append(k)
    wl.release()
    wr.release()
    return d, both


def test_saves_only_pairs_with_the_board_in_both(videos, tmp_path):
    d, both = videos
    out = tmp_path / "cap"
    res = capture_stereo(d / "left.avi", d / "right.avi", out, CaptureOptions(count=50, every_s=0.0))
    assert res.frames_read == 10 and res.frames_tried == 10
    assert [r.frame_left for r in res.records] == both
    assert res.rejected == {"left": 2, "right": 1}
    rows = list(csv.DictReader((out / "captures.csv").open()))
    assert len(rows) == len(both)
    for r, k in zip(rows, both, strict=True):
        assert float(r["t_s"]) == pytest.approx(k / FPS, abs=1e-3)  # the video's own time
        assert r["frame_left"] == r["frame_right"] == str(k)
        for side in ("left", "right"):
            im = cv2.imread(str(out / r[side]))
            assert im.shape == (360, 640, 3)
    assert detect_board(cv2.imread(str(out / rows[-1]["right"])), (9, 6)) is not None
    # an existing capture is never overwritten
    with pytest.raises(InputError, match="already holds a capture"):
        capture_stereo(d / "left.avi", d / "right.avi", out, CaptureOptions(count=1))


def test_every_and_count(videos, tmp_path):
    d, both = videos
    res = capture_stereo(
        d / "left.avi", d / "right.avi", tmp_path / "c1", CaptureOptions(count=3, every_s=0.5)
    )
    # a pair at least 0.5 s (2.5 frames) after the previous saved one: frames 0, 3, 6
    assert [r.frame_left for r in res.records] == [0, 3, 6]
    assert [r.index for r in res.records] == [0, 1, 2]


def test_on_enter_trigger(videos, tmp_path):
    d, _ = videos
    presses = iter([True, True, True, False])
    res = capture_stereo(
        d / "left.avi",
        d / "right.avi",
        tmp_path / "c2",
        CaptureOptions(count=10, on_enter=True),
        trigger=lambda: next(presses),
    )
    # three presses read frames 0, 1, 2 (2 has no board), then the trigger stops
    assert [r.frame_left for r in res.records] == [0, 1] and res.frames_read == 3


def test_bad_sources(tmp_path, videos):
    d, _ = videos
    with pytest.raises(InputError, match="`left`"):
        capture_stereo(tmp_path / "missing.avi", d / "right.avi", tmp_path / "x")
    (tmp_path / "junk.avi").write_bytes(b"not a video")
    with pytest.raises(InputError, match="`right`"):
        capture_stereo(d / "left.avi", tmp_path / "junk.avi", tmp_path / "y")
    assert not (tmp_path / "x").exists() and not (tmp_path / "y").exists()


def test_cli_capture(videos, tmp_path, capsys):
    from pickplace.cli import main

    d, both = videos
    rc = main(
        [
            "capture",
            "stereo",
            "--left",
            str(d / "left.avi"),
            "--right",
            str(d / "right.avi"),
            "--out",
            str(tmp_path / "cap"),
            "--board",
            "9x6",
            "--count",
            "2",
            "--every",
            "0",
        ]
    )
    assert rc == 0
    assert sorted(p.name for p in (tmp_path / "cap" / "left").iterdir()) == ["0000.png", "0001.png"]
    assert "saved 2 pairs" in capsys.readouterr().out
