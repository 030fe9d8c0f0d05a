"""Serve a :class:`~pickplace.view.scene.Scene` to the browser with viser (the optional ``view`` extra).

viser was chosen over meshcat: it is maintained (releases through 2026, meshcat-python's last in 2021),
installs from pure-Python wheels with its web client prebuilt inside (nothing fetched at run time, no
Node.js, no compiler), and has GUI widgets (the time slider, the play button) on the same page.

The server binds to the host it is given (``127.0.0.1`` by default) and serves viser's client and the
scene's messages only: no files of the user's are served, and viser's "share" tunnel (a public URL
through viser's own relay) is switched off, in the page and on the server.
"""

from __future__ import annotations

import socket
import threading
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.view.scene import VIEW_FOV_RAD, Scene

__all__ = ["ViewServer", "start_view_server", "is_loopback", "viser_available"]


def viser_available() -> bool:
    """True when the optional viewer library (viser) can be imported."""
    import importlib.util

    return importlib.util.find_spec("viser") is not None


def is_loopback(host: str) -> bool:
    """True for an address only this machine can reach (127.0.0.0/8, ``localhost``, ``::1``)."""
    import ipaddress

    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _check_port(host: str, port: int) -> None:
    """Refuse a port that is taken or a host this machine cannot listen on (viser would silently move
    to the next port, or retry a bad host for ever).
    """
    if not (isinstance(port, int) and 0 <= port <= 65535):
        raise InputError(f"`port` must be 0..65535 (0: any free port), got {port}")
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError) as e:
        raise InputError(f"`host` {host}: not an address to listen on ({e})") from None
    family, _, _, _, addr = infos[0]
    with socket.socket(family, socket.SOCK_STREAM) as s:
        if hasattr(socket, "SO_REUSEPORT"):  # POSIX: as asyncio binds, a port in TIME_WAIT is free
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(addr)
        except OSError as e:
            if port and e.errno in (98, 48, 10048):  # EADDRINUSE (Linux, macOS, Windows)
                raise InputError(
                    f"`port` {port} on {host} is in use: choose another (0: any free port)"
                ) from None
            raise InputError(f"`host` {host}: cannot listen there ({e.strerror or e})") from None


def _wxyz(T: NDArray) -> NDArray[np.float64]:
    from viser import transforms as vtf

    return np.asarray(vtf.SO3.from_matrix(np.asarray(T, float)[:3, :3]).wxyz)


@dataclass
class ViewServer:
    """A running viewer: its address, the viser server, and the playback thread."""

    url: str
    host: str
    port: int
    server: Any = field(repr=False)
    handles: dict[str, Any] = field(default_factory=dict, repr=False)
    slider: Any = field(default=None, repr=False)
    _stop: threading.Event = field(default_factory=threading.Event, repr=False)
    _thread: threading.Thread | None = field(default=None, repr=False)

    def set_time(self, t_s: float) -> None:
        """Move the time slider (every page shows the robot at the trajectory's frame at ``t_s``)."""
        if self.slider is None:
            raise InputError("no plan was given: there is no trajectory to move along")
        self.slider.value = float(t_s)

    def pose(self, name: str) -> NDArray[np.float64]:
        """The pose (4, 4) the server holds for an animated item (``/robot/...``, ``/plan/tool``)."""
        from viser import transforms as vtf

        h = self.handles[name]
        T = np.eye(4)
        T[:3, :3] = vtf.SO3(np.asarray(h.wxyz, float)).as_matrix()
        T[:3, 3] = h.position
        return T

    def stop(self) -> None:
        """Stop playback and the server (the port is free when this returns)."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        self.server.stop()


def _refuse_share_url(verbose: bool = True) -> None:
    """Stands in for viser's ``request_share_url``: the cell is not published through a relay."""
    return None


def _add_scene(server: Any, scene: Scene) -> dict[str, Any]:
    """Every item of ``scene`` added to viser's scene; the handles of the robot meshes by name."""
    sc = server.scene
    handles = {}
    for m in scene.meshes:
        h = sc.add_mesh_simple(
            m.name,
            m.vertices.astype(np.float32),
            m.faces.astype(np.uint32),
            color=m.color_rgb,
            wxyz=_wxyz(m.T_base_item),
            position=m.T_base_item[:3, 3],
            cast_shadow=False,  # shadows cost most of a software-rendered frame and show little here
            receive_shadow=False,
        )
        if m.kind == "robot":
            handles[m.name] = h
    for ln in scene.lines:
        sc.add_line_segments(
            ln.name,
            ln.segments.astype(np.float32),
            ln.color_rgb,
            thickness=ln.width_px,
            thickness_units="screen",
        )
    for f in scene.frames:
        h = sc.add_frame(
            f.name,
            axes_length=f.axes_length_m,
            axes_radius=f.axes_length_m / 20,
            wxyz=_wxyz(f.T_base_frame),
            position=f.T_base_frame[:3, 3],
        )
        if scene.animation is not None and f.name in scene.animation.poses:
            handles[f.name] = h
        if f.label:
            sc.add_label(f.name + "/label", f.label)
    return handles


def _add_playback(
    server: Any, scene: Scene, handles: dict[str, Any], stop: threading.Event
) -> tuple[Any, threading.Thread]:
    """The time slider and play box, and the thread that plays the trajectory in real time."""
    anim = scene.animation
    assert anim is not None
    gui = server.gui
    dt = float(np.median(np.diff(anim.t))) if len(anim.t) > 1 else 0.01
    slider = gui.add_slider("time (s)", 0.0, round(anim.duration_s, 3), round(dt, 4), 0.0)
    play = gui.add_checkbox("play", False)

    def show(t_s: float) -> None:
        k = anim.frame_at(t_s)
        with server.atomic():
            for name, h in handles.items():
                if name in anim.poses:
                    T = anim.poses[name][k]
                    h.wxyz, h.position = _wxyz(T), T[:3, 3]

    slider.on_update(lambda _: show(float(slider.value)))

    def run() -> None:
        last = time.monotonic()
        while not stop.wait(1 / 30):
            now = time.monotonic()
            if play.value:
                t = float(slider.value) + (now - last)
                slider.value = min(round(t, 4), slider.max) if t <= anim.duration_s else 0.0
            last = now

    th = threading.Thread(target=run, name="pickplace-view-playback", daemon=True)
    th.start()
    return slider, th


def start_view_server(scene: Scene, host: str = "127.0.0.1", port: int = 8080) -> ViewServer:
    """Start serving ``scene`` on ``host:port`` (0: any free port); returns once it listens.

    Raises
    ------
    InputError
        When the port is taken or the host cannot be listened on.
    """
    import viser

    _check_port(host, port)
    server = viser.ViserServer(host=host, port=port, label=scene.title, verbose=False)
    server.request_share_url = _refuse_share_url  # looked up per request by viser's handler
    bound = server.get_port()
    if port and bound != port:  # taken between the check and the bind: viser moved on
        server.stop()
        raise InputError(f"`port` {port} on {host} is in use: choose another (0: any free port)")
    server.gui.configure_theme(show_share_button=False, show_logo=False)
    server.scene.set_up_direction("+z")
    # viser's default image-based lighting (an HDRI prefiltered in the page) took 30 s of a software-
    # rendered page's first view (headless Chromium, a remote desktop) against 5 s without: plain
    # lights instead, which also keep each kind's colour recognisable
    server.scene.configure_environment_map(hdri=None)
    server.scene.add_light_hemisphere(
        "/lights/sky", sky_color=(255, 255, 255), ground_color=(90, 90, 90), intensity=1.2
    )
    cam = server.initial_camera
    cam.fov = VIEW_FOV_RAD
    cam.position = tuple(float(v) for v in scene.eye)
    cam.look_at = tuple(float(v) for v in scene.target)
    cam.up = (0.0, 0.0, 1.0)
    gui = server.gui
    gui.add_markdown(f"**{scene.title}**\n\n" + "\n".join(f"- {n}" for n in (scene.summary(), *scene.notes)))
    handles = _add_scene(server, scene)
    stop = threading.Event()
    slider = th = None
    if scene.animation is not None:
        slider, th = _add_playback(server, scene, handles, stop)
    shown = f"[{host}]" if ":" in host else host
    return ViewServer(f"http://{shown}:{bound}", host, bound, server, handles, slider, stop, th)
