"""A headless Chromium driven over the DevTools protocol (a few commands, with viser's websockets client).

Used by the viewer's browser test: open a page, wait until a condition on its screenshot holds, keep the
screenshot. Chromium comes from Debian's package (/usr/bin/chromium); :func:`find_chromium` installs it
with apt where that is possible and says why not otherwise.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

CHROMIUM = Path("/usr/bin/chromium")


def find_chromium() -> tuple[Path | None, str]:
    """``(path, "")`` of Debian's Chromium, installed with apt when missing; ``(None, reason)`` where it
    cannot be had.
    """
    if CHROMIUM.is_file():
        return CHROMIUM, ""
    if os.geteuid() != 0:
        return None, "chromium is not installed and the test is not root (apt-get install -y chromium)"
    if shutil.which("apt-get") is None:
        return None, "chromium is not installed and there is no apt-get (not Debian?)"
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    debs = tempfile.mkdtemp(prefix="pickplace-apt-")  # the downloaded packages go here, then away
    os.makedirs(os.path.join(debs, "partial"))
    install = ["apt-get", "-o", f"Dir::Cache::Archives={debs}", "install", "-y", "-q", "chromium"]
    try:
        for cmd in (["apt-get", "update", "-q"], install):
            r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
            if r.returncode != 0:
                tail = (r.stderr or r.stdout).strip().splitlines()[-1:] or ["?"]
                return None, f"'{' '.join(cmd)}' failed: {tail[0]}"
    finally:
        shutil.rmtree(debs, ignore_errors=True)
    return (
        (CHROMIUM, "") if CHROMIUM.is_file() else (None, "apt installed chromium but not /usr/bin/chromium")
    )


class Browser:
    """Headless Chromium with one page, driven through the DevTools protocol."""

    def __init__(self, chromium: Path, url: str, width: int = 1280, height: int = 800) -> None:
        self.profile = tempfile.mkdtemp(prefix="pickplace-chromium-")
        args = [
            str(chromium),
            "--headless=new",
            "--no-sandbox",  # root in CI
            "--use-angle=swiftshader",  # WebGL without a GPU
            "--enable-unsafe-swiftshader",
            "--no-first-run",
            "--disable-extensions",
            "--disable-background-networking",
            f"--user-data-dir={self.profile}",
            f"--window-size={width},{height}",
            "--remote-debugging-port=0",
            url,
        ]
        self.proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = Path(self.profile) / "DevToolsActivePort"
        deadline = time.monotonic() + 30
        while not (port_file.is_file() and len(port_file.read_text().split()) >= 2):
            if time.monotonic() > deadline or self.proc.poll() is not None:
                self.close()
                raise RuntimeError("chromium did not start its DevTools server")
            time.sleep(0.1)
        port = int(port_file.read_text().split()[0])
        from urllib.request import urlopen

        deadline = time.monotonic() + 10
        while True:
            try:
                targets = json.loads(urlopen(f"http://127.0.0.1:{port}/json/list", timeout=5).read())
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.2)
        page = next(t for t in targets if t.get("type") == "page")
        from websockets.sync.client import connect

        self.ws = connect(page["webSocketDebuggerUrl"], max_size=None, open_timeout=10)
        self._id = 0
        # the window of headless=new includes room for its (invisible) tool bars: fix the page's size
        self.call(
            "Emulation.setDeviceMetricsOverride",
            width=width,
            height=height,
            deviceScaleFactor=1,
            mobile=False,
        )

    def call(self, method: str, timeout: float = 60.0, **params) -> dict:
        """Send one DevTools command and return its result (events in between are skipped)."""
        self._id += 1
        self.ws.send(json.dumps({"id": self._id, "method": method, "params": params}))
        deadline = time.monotonic() + timeout
        while True:
            msg = json.loads(self.ws.recv(timeout=max(0.1, deadline - time.monotonic())))
            if msg.get("id") == self._id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})

    def screenshot(self) -> tuple[bytes, np.ndarray]:
        """The page as PNG bytes and as an RGB array (H, W, 3) uint8."""
        import imageio.v3 as iio

        for attempt in range(20):
            try:
                png = base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])
                break
            except RuntimeError:  # "not attached to an active page" while the page is still loading
                if attempt == 19:
                    raise
                time.sleep(0.5)
        return png, np.asarray(iio.imread(png))[..., :3]

    def wait_for(self, ok: Callable[[np.ndarray], bool], timeout: float) -> tuple[bytes, np.ndarray, bool]:
        """Screenshots until ``ok(rgb)`` holds or ``timeout`` s pass: the last one and whether it held."""
        deadline = time.monotonic() + timeout
        while True:
            png, rgb = self.screenshot()
            if ok(rgb) or time.monotonic() > deadline:
                return png, rgb, ok(rgb)
            time.sleep(0.5)

    def close(self) -> None:
        try:
            if getattr(self, "ws", None) is not None:
                self.ws.close()
        finally:
            if self.proc.poll() is None:
                self.proc.terminate()
                try:
                    self.proc.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    self.proc.kill()
                    self.proc.wait()
            shutil.rmtree(self.profile, ignore_errors=True)
