"""``pickplace view`` on the command line: bad inputs (exit 2, one line), the server's address, what it
serves, Ctrl-C.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

import numpy as np
import pytest

from pickplace.cli import main
from pickplace.view import is_loopback
from view._view_inputs import write_inputs


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, ur5_table):
    return write_inputs(tmp_path_factory.mktemp("view"), ur5_table)


@pytest.fixture(scope="module")
def scene(inputs):
    from pickplace.stages import view_stage

    return view_stage("ur5_table", **inputs).result


def _run(capsys, argv):
    rc = main(["view", *argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.fixture
def no_server(monkeypatch):
    """Bad inputs are refused before a server starts: these tests run without viser too."""
    import pickplace.view.serve as serve

    monkeypatch.setattr(serve, "viser_available", lambda: True)
    monkeypatch.setattr(serve, "start_view_server", lambda *a, **k: pytest.fail("server started"))


def test_bad_inputs_one_line_exit_2(tmp_path, inputs, capsys, no_server):
    plan = json.loads(inputs["plan"].read_text())
    bad = {}
    bad["missing.json"] = None
    (tmp_path / "notjson.json").write_text("{")
    bad["notjson.json"] = "not valid JSON"
    wrong = dict(plan, joint_names=["a", "b", "c", "d", "e", "f"])
    (tmp_path / "joints.json").write_text(json.dumps(wrong))
    bad["joints.json"] = "are not the robot's"
    back = json.loads(json.dumps(plan))
    back["trajectory"]["t"][5] = back["trajectory"]["t"][4]
    (tmp_path / "times.json").write_text(json.dumps(back))
    bad["times.json"] = "strictly increasing"
    short = json.loads(json.dumps(plan))
    short["trajectory"]["q"] = [r[:5] for r in short["trajectory"]["q"]]
    (tmp_path / "short.json").write_text(json.dumps(short))
    bad["short.json"] = "trajectory.q must be"
    for name, what in bad.items():
        rc, out, err = _run(capsys, ["--plan", str(tmp_path / name)])
        assert rc == 2 and len(err.strip().splitlines()) == 1 and name in err, (name, err)
        assert what is None or what in err, (name, err)
    (tmp_path / "dets.json").write_text(json.dumps({"name": "red_box"}))
    (tmp_path / "he.yaml").write_text("T_base_cam: " + json.dumps((2 * np.eye(4)).tolist()))
    for flag, path, what in (
        ("--detections", tmp_path / "dets.json", "expected a JSON list"),
        ("--handeye", tmp_path / "he.yaml", "not a rigid transform"),
        ("--handeye", tmp_path / "none.yaml", "not found"),
        ("--session", tmp_path / "nosession", "not found"),
        ("--workcell", tmp_path / "no.yaml", "workcell not found"),
    ):
        rc, out, err = _run(capsys, [flag, str(path)])
        assert rc == 2 and len(err.strip().splitlines()) == 1 and str(path) in err and what in err, err


def test_without_viser_says_install(monkeypatch, capsys):
    import pickplace.view.serve as serve

    monkeypatch.setattr(serve, "viser_available", lambda: False)
    rc, out, err = _run(capsys, [])
    assert rc == 2 and err.strip().splitlines() == [
        "pickplace: error: the viewer needs viser: pip install 'pickplace[view]'"
    ]


def test_loopback_hosts():
    assert all(map(is_loopback, ["127.0.0.1", "127.3.4.5", "localhost", "::1"]))
    assert not any(map(is_loopback, ["0.0.0.0", "192.168.1.4", "::", "example.org"]))


def test_port_in_use_and_bad_host(capsys):
    pytest.importorskip("viser", reason="the viewer's extra is not installed: pip install 'pickplace[view]'")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        rc, out, err = _run(capsys, ["--port", str(port)])
        assert rc == 2 and err.strip().splitlines() == [
            f"pickplace: error: --port {port} on 127.0.0.1 is in use: choose another (0: any free port)"
        ]
    rc, out, err = _run(capsys, ["--port", "70000"])
    assert rc == 2 and "--port must be 0..65535" in err
    rc, out, err = _run(capsys, ["--host", "no-such-host.invalid", "--port", "0"])
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "--host no-such-host.invalid" in err


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.mark.parametrize("inherited", ["default", "ignored"])
def test_serves_the_page_only_and_stops_on_ctrl_c(inputs, inherited):
    """Also when started with SIGINT ignored (a shell's background job without job control): the
    viewer installs its own handler, so Ctrl-C still stops it."""
    pytest.importorskip("viser", reason="the viewer's extra is not installed: pip install 'pickplace[view]'")
    cmd = [sys.executable, "-m", "pickplace", "view", "--plan", str(inputs["plan"]), "--port", "0"]
    pre = _ignore_sigint if inherited == "ignored" else None
    p = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=dict(os.environ), preexec_fn=pre
    )
    try:
        url = None
        deadline = time.monotonic() + 120
        lines = []
        while url is None and time.monotonic() < deadline:
            line = p.stdout.readline()
            if not line:
                break
            lines.append(line)
            if line.startswith("open http://127.0.0.1:"):
                url = line.split()[1]
        assert url is not None, (lines, p.stderr.read() if p.poll() is not None else "")
        assert "trajectory 3.00 s in 301 frames" in "".join(lines)
        page = urllib.request.urlopen(url, timeout=30).read().decode()
        assert "<html" in page.lower()
        for path in (
            "/pyproject.toml",
            "/../pyproject.toml",
            "/%2e%2e/%2e%2e/etc/passwd",
            str(inputs["plan"]),
        ):
            with pytest.raises(urllib.error.HTTPError) as e:
                urllib.request.urlopen(url + path, timeout=30)
            assert e.value.code == 404, path
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
        assert p.returncode == 0, err
        assert out.strip().splitlines()[-1] == "stopped" and "Traceback" not in err
        with socket.socket() as s:  # the port is free again (no listener; TIME_WAIT allowed as asyncio does)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            s.bind(("127.0.0.1", int(url.rsplit(":", 1)[1])))
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()


def test_non_rigid_detection_names_the_file(tmp_path, capsys, no_server):
    T = np.eye(4)
    T[:3, :3] *= 1.001  # a scaled rotation: refused with one line naming the file
    (tmp_path / "d.json").write_text(json.dumps([{"name": "red_box", "T_base_obj": T.tolist()}]))
    rc, out, err = _run(capsys, ["--detections", str(tmp_path / "d.json")])
    assert rc == 2 and len(err.strip().splitlines()) == 1 and str(tmp_path / "d.json") in err, err


def test_the_slider_moves_the_robot_along_the_plan(scene):
    pytest.importorskip("viser", reason="the viewer's extra is not installed: pip install 'pickplace[view]'")
    from pickplace.view import start_view_server

    view = start_view_server(scene, "127.0.0.1", 0)
    try:
        a = scene.animation
        for t_s in (0.0, 1.234, 3.0):
            view.set_time(t_s)
            k = a.frame_at(t_s)
            for name in ("/robot/wrist_3_link_0", "/robot/tool_1", "/plan/tool"):
                assert np.abs(view.pose(name) - a.poses[name][k]).max() < 1e-6, (t_s, name)
        assert a.frame_at(1.234) == 123 and not np.allclose(
            a.poses["/plan/tool"][123], a.poses["/plan/tool"][0]
        )
    finally:
        view.stop()
