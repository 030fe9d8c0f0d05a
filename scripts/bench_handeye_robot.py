"""Hand-eye on rendered sessions with the robot drawn against the same sessions without it (not a test).

For each setup (eye-to-hand stereo, eye-to-hand mono, eye-in-hand mono) and seed: ``simulate
calibration`` with and without ``--no-robot`` (same seed: the same poses and noise), ``calibrate
handeye`` with the true camera parameters from ground_truth.yaml, and the error of the result against
the truth (camera position mm, rotation deg), the samples rejected (and whether each is one whose board
the arm covers, ``hidden_corners`` > 0), and how many images the robot changed.

    python scripts/bench_handeye_robot.py [--seeds 6] [--poses 20] [--scale 1.0]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye
from pickplace.camera import Camera, StereoRig
from pickplace.geometry import rotation_error_deg
from pickplace.io import read_yaml
from pickplace.stages import simulate_session_stage
from pickplace.workcell import load_workcell

SETUPS = (("eye-to-hand", "stereo"), ("eye-to-hand", "mono"), ("eye-in-hand", "mono"))


def _cam(c) -> Camera:
    return Camera(np.array(c["K"], float), np.array(c["D"], float), tuple(c["image_size"]))


def _run(wc, setup, camera, seed, poses, scale, robot, root):
    out = root / f"{setup}_{camera}_{seed}_{int(robot)}"
    t0 = time.perf_counter()
    simulate_session_stage(
        out, "ur5_table", poses, seed, setup=setup, camera=camera, robot=robot, image_scale=scale
    )
    t_sim = time.perf_counter() - t0
    gt = read_yaml(out / "ground_truth.yaml")
    rig = (
        StereoRig(_cam(gt["left"]), _cam(gt["right"]), np.array(gt["R"]), np.array(gt["T"]).reshape(3))
        if camera == "stereo"
        else _cam(gt["left"])
    )
    r = calibrate_handeye(out, rig, wc, HandEyeOptions(leave_one_out=False), setup=setup)
    X = np.array(gt["T_tool_cam"]) if setup == "eye-in-hand" else wc.T_base_cam
    mm = 1000 * float(np.linalg.norm(r.T_base_cam[:3, 3] - X[:3, 3]))
    deg = rotation_error_deg(r.T_base_cam, X)
    hidden = {s["index"] for s in gt["samples"] if any(s.get("hidden_corners") or [0])}
    return out, mm, deg, [i for i, _ in r.rejected], hidden, t_sim


def _images_differ(a: Path, b: Path) -> int:
    n = 0
    for p in sorted(a.rglob("*.png")):
        q = b / p.relative_to(a)
        n += int(not np.array_equal(cv2.imread(str(p)), cv2.imread(str(q))))
    return n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--poses", type=int, default=20)
    ap.add_argument("--scale", type=float, default=1.0)
    a = ap.parse_args()
    wc = load_workcell("ur5_table")
    print(
        "| setup | camera | robot | position mm median (max) | rotation deg median (max) | rejected "
        "| of which arm-covered | samples arm-covered | images changed | simulate s/session |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        for setup, camera in SETUPS:
            res = {False: [], True: []}
            changed = 0
            for seed in range(a.seeds):
                for robot in (False, True):
                    res[robot].append(_run(wc, setup, camera, seed, a.poses, a.scale, robot, root))
                changed += _images_differ(res[False][-1][0], res[True][-1][0])
            for robot in (False, True):
                rows = res[robot]
                mm = [r[1] for r in rows]
                deg = [r[2] for r in rows]
                rej = sum(len(r[3]) for r in rows)
                rej_hidden = sum(len(set(r[3]) & r[4]) for r in rows)
                hidden = sum(len(r[4]) for r in rows)
                print(
                    f"| {setup} | {camera} | {'drawn' if robot else 'not drawn'} | "
                    f"{statistics.median(mm):.3f} ({max(mm):.3f}) | {statistics.median(deg):.4f} "
                    f"({max(deg):.4f}) | {rej} | {rej_hidden if robot else '-'} | {hidden if robot else '-'} "
                    f"| {changed if robot else '-'} | {statistics.median(r[5] for r in rows):.1f} |"
                )


if __name__ == "__main__":
    main()
