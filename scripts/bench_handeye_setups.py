"""Hand-eye accuracy in the four setups against OpenCV's methods, on synthetic corners with ground truth.

For each setup (eye-to-hand / eye-in-hand x stereo / mono) and seed: 20 samples, corners with 0.2 px
noise; pickplace's result and every OpenCV method (``calibrateHandEye``: Tsai, Park, Horaud, Andreff,
Daniilidis; ``calibrateRobotWorldHandEye``: Shah, Li) on the same samples, compared with the truth
(camera position error mm, rotation error deg). Prints the medians over the seeds, the ratio of
pickplace's median error to that of the OpenCV method with the lowest median, and in brackets the median
over seeds of the per-seed ratio to that seed's best method (a stricter figure). Then the same
with 3 mispaired samples: are they all rejected and named?

``--board SPEC`` replaces the workcell's marker (mount kept), e.g. a ChArUco board
``charuco:9x6:0.020:0.015:DICT_4X4_50``; ``--hide F`` then hides a third of the board's width on a share F
of the samples (each sample counts with the corners it shows; a stereo pair's right image one corner
fewer).

    python scripts/bench_handeye_setups.py [--seeds 6] [--samples 20] [--board SPEC [--hide 0.5]]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from _handeye_setups import setup_observations, with_board  # noqa: E402
from pickplace.calibration.board_spec import parse_board_spec  # noqa: E402
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye  # noqa: E402
from pickplace.geometry import rotation_error_deg  # noqa: E402
from pickplace.workcell import load_workcell  # noqa: E402


def errors(T, X):
    return 1000 * float(np.linalg.norm(T[:3, 3] - X[:3, 3])), rotation_error_deg(T, X)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--board", help="board spec replacing the workcell's marker (e.g. charuco:...)")
    ap.add_argument(
        "--hide", type=float, default=0.0, help="share of samples with a third of the board hidden"
    )
    a = ap.parse_args()
    wc = load_workcell("ur5_table")
    if a.board:
        wc = with_board(wc, parse_board_spec(a.board))
    if a.hide and not (a.board and wc.marker.is_charuco):
        ap.error("--hide needs a ChArUco --board")
    if a.board:
        print(f"board {wc.marker.spec.text()}; a third hidden on {a.hide:.0%} of the samples\n")
    opts = HandEyeOptions(estimate_mount=True, leave_one_out=False)
    print(
        "| setup | camera | pickplace mm | best OpenCV mm | ratio mm | pickplace deg | best OpenCV deg "
        "| ratio deg | mispaired named |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for setup in ("eye-to-hand", "eye-in-hand"):
        for camera in ("stereo", "mono"):
            rows = []
            per_method: dict[str, list[tuple[float, float]]] = {}
            named = 0
            for seed in range(a.seeds):
                rng = np.random.default_rng(seed)
                obs, (X, _Y), cam, _ = setup_observations(wc, setup, camera, a.samples, rng, hide=a.hide)
                r = calibrate_handeye(obs, cam, wc, opts, setup=setup)
                mm, deg = errors(r.T_base_cam, X)
                cv = []
                for k, v in r.alternatives.items():
                    if k.startswith("opencv") and v.get("T_base_cam") is not None:
                        cv.append(errors(v["T_base_cam"], X))
                        per_method.setdefault(k, []).append(cv[-1])
                bmm, bdeg = min(c[0] for c in cv), min(c[1] for c in cv)
                rows.append((mm, bmm, mm / bmm, deg, bdeg, deg / bdeg))
                obs, _, cam, bad = setup_observations(
                    wc, setup, camera, a.samples, np.random.default_rng(100 + seed), mispaired=3, hide=a.hide
                )
                r = calibrate_handeye(obs, cam, wc, opts, setup=setup)
                named += sorted(i for i, _ in r.rejected) == bad
            m = np.median(np.array(rows), axis=0)
            # the best OpenCV method by its median over the seeds, against pickplace's median
            best_mm = min(float(np.median([e[0] for e in v])) for v in per_method.values())
            best_deg = min(float(np.median([e[1] for e in v])) for v in per_method.values())
            print(
                f"| {setup} | {camera} | {m[0]:.3f} | {best_mm:.3f} | {m[0] / best_mm:.2f} "
                f"(per seed {m[2]:.2f}) | {m[3]:.4f} | {best_deg:.4f} | {m[3] / best_deg:.2f} "
                f"(per seed {m[5]:.2f}) | {named}/{a.seeds} |"
            )


if __name__ == "__main__":
    main()
