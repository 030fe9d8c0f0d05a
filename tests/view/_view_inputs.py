"""Viewer inputs with known content: a plan, detections, a hand-eye file and a session (no images).

Each test module makes its own fixtures of these: a conftest.py in tests/view would shadow the top one,
which other tests import as ``conftest``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from pickplace.calibration.session import CaptureSession, Sample, write_session
from pickplace.geometry import make_T, rpy_to_R

Q_GOAL = np.array([0.9, -1.2, 1.4, -1.6, -1.5, 0.3])


def write_inputs(folder: Path, wc) -> dict[str, Path]:
    """plan.json (home -> Q_GOAL -> home, smooth, 3 s), detections.json (red_box and an unknown name),
    handeye.yaml (the nominal camera moved 2 cm, with a mount), session/ (5 samples, joints in reverse order).
    """
    folder.mkdir(parents=True, exist_ok=True)
    r = wc.robot
    t = np.linspace(0.0, 3.0, 301)
    s = (1 - np.cos(2 * np.pi * t / 3.0)) / 2  # 0 -> 1 -> 0, at rest at both ends
    q = wc.home + np.outer(s, Q_GOAL - wc.home)
    names = list(r.joint_names)
    plan = {"joint_names": names, "trajectory": {"t": t.tolist(), "q": q.tolist()}, "segments": []}
    plan["workcell"] = {"name": wc.name, "hash": wc.hash()}
    (folder / "plan.json").write_text(json.dumps(plan))
    T_obj = make_T(rpy_to_R([0, 0, 0.4]), [0.45, -0.15, 0.03])
    dets = [
        {"name": "red_box", "T_base_obj": T_obj.tolist(), "score": 0.9},
        {"name": "mystery", "T_base_obj": make_T(None, [0.5, 0.2, 0.05]).tolist()},
    ]
    (folder / "detections.json").write_text(json.dumps(dets))
    T_cam = wc.T_base_cam.copy()
    T_cam[:3, 3] += [0.02, 0.0, 0.0]
    T_tb = wc.marker.T_tool_board
    he = {"T_base_cam": T_cam.tolist(), "T_tool_board": T_tb.tolist(), "method": "test"}
    (folder / "handeye.yaml").write_text(yaml.safe_dump(he))
    rng = np.random.default_rng(3)
    order = names[::-1]
    samples = []
    for i in range(5):
        qi = wc.home + rng.uniform(-0.3, 0.3, len(names))
        samples.append(Sample(i, 0.0, 0.0, 0.0, qi[::-1], folder / "l.png", folder / "r.png"))
    m = wc.marker
    sess = CaptureSession(m.cols, m.rows, m.square_m, r.name, "tool", tuple(order), samples=tuple(samples))
    write_session(folder / "session", sess)
    return {
        "plan": folder / "plan.json",
        "detections": folder / "detections.json",
        "handeye": folder / "handeye.yaml",
        "session": folder / "session",
    }
