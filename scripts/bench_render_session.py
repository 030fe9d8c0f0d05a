"""Benchmark: render one 1280x720 stereo pair of a capture-session sample, with and without the robot.

The marker board on the tool at the configurations of a simulated session (seed 0), the static scene
behind it; timed as ``simulate calibration`` renders it: without the robot (plain images, as before the
robot was drawn) and with the arm and the gripper drawn and the id buffer made (for the hidden-corner
count). Single core (``cv2.setNumThreads(1)``); CPU time medians over the samples.

Usage: python scripts/bench_render_session.py [--samples 8]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_v] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from pickplace.geometry import invert  # noqa: E402
from pickplace.io import read_yaml  # noqa: E402
from pickplace.sim.render import Renderer, RenderOptions  # noqa: E402
from pickplace.sim.robot_render import robot_drawing  # noqa: E402
from pickplace.sim.scene import obstacle_prims  # noqa: E402
from pickplace.sim.session import SessionSimOptions, simulate_calibration_session  # noqa: E402
from pickplace.sim.stereo import board_prim  # noqa: E402
from pickplace.workcell import load_workcell  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=8)
    a = ap.parse_args()
    cv2.setNumThreads(1)
    wc = load_workcell("ur5_table")
    with tempfile.TemporaryDirectory() as tmp:
        out = simulate_calibration_session(
            wc, a.samples, 0, Path(tmp) / "s", SessionSimOptions(image_scale=0.25)
        )
        Q = [np.array(s["q_true"]) for s in read_yaml(out / "ground_truth.yaml")["samples"]]
    rig = wc.stereo
    rends = (Renderer(rig.left, 2), Renderer(rig.right, 2))
    T_cam_base = invert(wc.T_base_cam)
    views = (T_cam_base, rig.T_right_left @ T_cam_base)
    static = obstacle_prims(wc)
    drawing = robot_drawing(wc.robot)
    opt = RenderOptions()
    res: dict[str, list[float]] = {"without robot": [], "with robot + ids": []}
    for i, q in enumerate(Q):
        board = board_prim(wc.marker, wc.robot.fk_tool(q) @ wc.marker.T_tool_board, ident=1)
        for name, prims, ids in (
            ("without robot", [*static, board], False),
            ("with robot + ids", [*static, board, *drawing.prims(q)], True),
        ):
            c0 = time.process_time()
            for k in range(2):
                rends[k].render(prims, views[k], opt, np.random.default_rng([0, i, k]), return_ids=ids)
            res[name].append(time.process_time() - c0)
    for name, t in res.items():
        print(f"{name}: CPU time per 1280x720 pair median {statistics.median(t):.3f} s (n={len(t)})")
    print(f"load: {os.getloadavg()[0]:.2f} (1-min average)")


if __name__ == "__main__":
    main()
