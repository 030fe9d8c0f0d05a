"""Hand-eye accuracy matrix and timing (not a test).

Scenarios, each over several seeds, 20 samples, true rig, 0.2 px corner noise unless said:
  known        mount known exactly (fixed), refined T_base_cam
  prior        mount known exactly, refined with the mount under a 1 mm / 0.2 deg prior
  unknown      mount estimated, start: identity rotation, 5 cm off
  mispaired    3 of 20 samples carry another sample's joints, mount estimated
  cad_error    the given mount is off by 1 mm / 0.2 deg: fixed vs prior vs estimated
Pose sources: ``random`` (perturbed presenting configurations) or ``planned`` (plan-poses).
Data: ``corners`` (projected corners + noise, no images) or ``rendered`` (simulated sessions through
detection; needs pickplace.sim.simulate_calibration_session).

Usage:
  python scripts/bench_handeye.py [--data corners|rendered] [--poses random|planned] [--seeds 6]
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from _handeye_synth import presenting_configs, synth_observations  # noqa: E402
from pickplace.calibration.handeye import HandEyeOptions, calibrate_handeye  # noqa: E402
from pickplace.geometry import make_T, rotation_error_deg, rotvec_to_R, translation_error  # noqa: E402
from pickplace.workcell import load_workcell  # noqa: E402


def err(T, Tt):
    return 1000 * translation_error(T, Tt), rotation_error_deg(T, Tt)


def rendered_observations(wc, qs, seed, noise_sigma, scale=1.0):
    """Render a session at ``qs`` (true rig); returns observations, the true rig and measured corner noise."""
    from pickplace.calibration.handeye import observations_from_session
    from pickplace.camera import Camera, StereoRig
    from pickplace.io import read_yaml
    from pickplace.sim.render import RenderOptions
    from pickplace.sim.session import SessionSimOptions, simulate_calibration_session

    out = Path(tempfile.mkdtemp(prefix="bench_he_")) / "s"
    opt = SessionSimOptions(
        joints=np.asarray(qs),
        image_scale=scale,
        render=RenderOptions(noise_sigma=noise_sigma, blur_sigma=0.6),
    )
    d = simulate_calibration_session(wc, len(qs), seed, out, options=opt)
    gt = read_yaml(d / "ground_truth.yaml")

    def cam(c):
        return Camera(np.array(c["K"], float), np.array(c["D"], float), tuple(c["image_size"]))

    rig = StereoRig(cam(gt["left"]), cam(gt["right"]), np.array(gt["R"]), np.array(gt["T"]).reshape(3))
    obs = observations_from_session(d, rig, (wc.marker.cols, wc.marker.rows), wc.robot.joint_names)
    # corner noise: detected minus true projections, per coordinate
    res = []
    obj = wc.marker.object_points()
    for o, s in zip(obs, gt["samples"], strict=True):
        if o.uv_left is None:
            continue
        T = np.array(s["T_cam_board"])
        ul, ur = rig.project(obj @ T[:3, :3].T + T[:3, 3])
        res += [o.uv_left - ul, o.uv_right - ur]
    noise = float(np.sqrt(np.mean(np.concatenate(res) ** 2))) if res else float("nan")
    return obs, rig, noise


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default="corners", choices=["corners", "rendered"])
    ap.add_argument("--poses", default="random", choices=["random", "planned"])
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--noise", type=float, default=0.2, help="corner noise (px), corners data")
    ap.add_argument("--render-noise", type=float, default=14.0, help="sensor noise (grey levels), rendered")
    ap.add_argument("--scale", type=float, default=1.0, help="image scale of rendered sessions")
    a = ap.parse_args()
    wc = load_workcell("ur5_table")
    T_true, M_true = wc.T_base_cam, wc.marker.T_tool_board
    rows: dict[str, list] = {}
    times = []
    if a.poses == "planned":
        from pickplace.calibration.poses import plan_calibration_poses

        t0 = time.perf_counter()
        plan = plan_calibration_poses(wc, 20, seed=0)
        print(
            f"plan-poses 20: {time.perf_counter() - t0:.1f} s, spread {plan.info['rotation_spread_deg']} deg"
        )
    for seed in range(a.seeds):
        rng = np.random.default_rng(seed)
        qs = plan.q if a.poses == "planned" else presenting_configs(wc, 20, rng)
        rig = wc.stereo
        if a.data == "corners":
            obs = synth_observations(wc, qs, rng, a.noise)
        else:
            t0 = time.perf_counter()
            obs, rig, noise = rendered_observations(wc, qs, seed, a.render_noise, a.scale)
            print(
                f"seed {seed}: rendered + detected in {time.perf_counter() - t0:.0f} s, corner noise "
                f"{noise:.3f} px, {sum(o.uv_left is None or o.uv_right is None for o in obs)} not found",
                flush=True,
            )
        bad = {2: 9, 5: 13, 11: 17}
        obs_bad = [dataclasses.replace(o, q=obs[bad[o.index]].q) if o.index in bad else o for o in obs]
        cad = M_true @ make_T(rotvec_to_R(np.radians(0.2) * np.array([0.6, 0.8, 0.0])), [0.0006, -0.0008, 0])
        guess = make_T(np.eye(3), M_true[:3, 3] + [0.05, 0, 0])
        runs = {
            "known": (obs, HandEyeOptions(), None),
            "prior": (obs, HandEyeOptions(mount_prior_sigma_m=0.001, mount_prior_sigma_deg=0.2), None),
            "unknown": (obs, HandEyeOptions(estimate_mount=True), guess),
            "mispaired": (obs_bad, HandEyeOptions(estimate_mount=True), guess),
            "cad_fixed": (obs, HandEyeOptions(), cad),
            "cad_prior": (obs, HandEyeOptions(mount_prior_sigma_m=0.001, mount_prior_sigma_deg=0.2), cad),
            "cad_free": (obs, HandEyeOptions(estimate_mount=True), cad),
        }
        for name, (o, opt, T0) in runs.items():
            t0 = time.perf_counter()
            r = calibrate_handeye(
                o, rig, wc, dataclasses.replace(opt, leave_one_out=(name == "known")), T_tool_board=T0
            )
            dt = time.perf_counter() - t0
            if name == "known":
                times.append(dt)
            e = err(r.T_base_cam, T_true)
            m = err(r.T_tool_board, M_true)
            svd = err(r.alternatives["svd_corners"]["T_base_cam"], T_true)
            cen = err(r.alternatives["svd_centroids"]["T_base_cam"], T_true)
            cv = min(
                (err(v["T_base_cam"], T_true) for k, v in r.alternatives.items() if k.startswith("opencv")),
                key=lambda x: x[0],
            )
            rej = sorted(i for i, why in r.rejected if "not found" not in why)
            rows.setdefault(name, []).append(
                (
                    *e,
                    *m,
                    *svd,
                    *cen,
                    *cv,
                    r.uncertainty.get("t_mm_norm", np.nan),
                    r.uncertainty.get("rot_deg_norm", np.nan),
                    rej == sorted(bad) if name == "mispaired" else not rej,
                )
            )
    print(f"data={a.data} poses={a.poses} seeds={a.seeds} noise={a.noise}px; errors mm / deg, median (max)")
    hdr = (
        "scenario",
        "T_base_cam",
        "mount",
        "plain SVD",
        "centroid SVD",
        "best OpenCV",
        "pred 1-sigma",
        "rejections ok",
    )
    print(" | ".join(hdr))
    for name, v in rows.items():
        v = np.array(v, dtype=float)

        def c(i, j, v=v):
            return (
                f"{np.median(v[:, i]):.3f} ({v[:, i].max():.3f}) / "
                f"{np.median(v[:, j]):.4f} ({v[:, j].max():.4f})"
            )

        print(
            " | ".join(
                [
                    name,
                    c(0, 1),
                    c(2, 3),
                    c(4, 5),
                    c(6, 7),
                    c(8, 9),
                    f"{np.median(v[:, 10]):.3f} / {np.median(v[:, 11]):.4f}",
                    f"{int(v[:, 12].sum())}/{len(v)}",
                ]
            )
        )
    print(f"calibrate_handeye (known mount, with LOO and OpenCV comparison): median {np.median(times):.2f} s")


if __name__ == "__main__":
    main()
