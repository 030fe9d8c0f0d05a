"""Synthetic observations for the four hand-eye setups (eye-to-hand / eye-in-hand x stereo / mono).

Eye-to-hand: the workcell's cameras watch its marker on the tool (``_handeye_synth.presenting_configs``).
Eye-in-hand: the workcell's left camera (its intrinsics; for stereo the whole rig) rides on the tool at
``T_TOOL_CAM`` and looks at a board fixed on the table at ``T_BASE_BOARD``; the tool poses come from
camera poses drawn around the board (the robot's reach is not modelled: the samples carry the tool pose,
as a pose session does). Corners get Gaussian pixel noise.
"""

from __future__ import annotations

import numpy as np

from _handeye_synth import presenting_configs
from pickplace.calibration.handeye import SampleObservation
from pickplace.geometry import invert, look_at, make_T, rotvec_to_R

T_TOOL_CAM = make_T(rotvec_to_R([0.05, -0.08, 1.2]), [0.04, -0.06, 0.09])
T_BASE_BOARD = make_T(rotvec_to_R([np.pi, 0.0, 0.3]), [0.55, 0.1, 0.02])


def _visible(uvs, size, margin):
    w, h = size
    return all(
        np.all((u[:, 0] > margin) & (u[:, 0] < w - margin) & (u[:, 1] > margin) & (u[:, 1] < h - margin))
        for u in uvs
    )


def eye_in_hand_tool_poses(wc, n, rng, margin_px=25.0):
    """Tool poses from which the camera(s) on the tool see the whole fixed board."""
    rig, obj = wc.stereo, wc.marker.object_points()
    centre = T_BASE_BOARD[:3, :3] @ obj.mean(0) + T_BASE_BOARD[:3, 3]
    out = []
    while len(out) < n:
        d = rng.uniform(0.45, 0.8)
        az, el = rng.uniform(-np.pi, np.pi), np.radians(rng.uniform(45, 85))
        eye = centre + d * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        target = centre + rng.normal(0, 0.04, 3)
        T_base_cam = look_at(eye, target, up=rng.normal(size=3))
        T_cam_board = invert(T_base_cam) @ T_BASE_BOARD
        P = obj @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
        if np.any(P[:, 2] < 0.2) or not _visible(rig.project(P), rig.image_size, margin_px):
            continue
        out.append(T_base_cam @ invert(T_TOOL_CAM))
    return out


def with_board(wc, spec):
    """The workcell with its marker replaced by the board ``spec`` (same mount)."""
    from dataclasses import replace

    from pickplace.workcell import Marker

    return replace(wc, marker=Marker.from_spec(spec, wc.marker.T_tool_board, wc.marker.margin_m))


def setup_observations(wc, setup, camera, n, rng, noise_px=0.2, mispaired=0, hide=0.0, few=0):
    """Observations, the truth ``(X, Y)`` and the camera model for one setup.

    ``mispaired``: that many samples get the robot pose of another sample (their indices returned).
    A ChArUco marker (``with_board``) may be partly hidden: ``hide`` is the share of samples that lose
    the corners of a third of the board's width (one side; a stereo pair's right image one corner more),
    ``few`` samples keep only 4 corners (to be rejected; their indices returned after the mispaired).
    """
    rig, obj = wc.stereo, wc.marker.object_points()
    if setup == "eye-to-hand":
        qs = presenting_configs(wc, n, rng)
        T_bt = [wc.robot.fk_tool(q) for q in qs]
        X, Y = wc.T_base_cam, wc.marker.T_tool_board
        T_cb = [invert(X) @ T @ Y for T in T_bt]
    else:
        T_bt = eye_in_hand_tool_poses(wc, n, rng)
        X, Y = T_TOOL_CAM, T_BASE_BOARD
        T_cb = [invert(X) @ invert(T) @ Y for T in T_bt]
    bad = rng.choice(n, mispaired, replace=False) if mispaired else np.array([], int)
    recorded = list(T_bt)
    for k in bad:  # the robot pose of a sample far away in the list
        recorded[k] = T_bt[(k + n // 2) % n]
    obs = []
    for i, (T, Tc) in enumerate(zip(recorded, T_cb, strict=True)):
        P = obj @ Tc[:3, :3].T + Tc[:3, 3]
        ul, ur = rig.project(P)
        ul = ul + rng.normal(0, noise_px, ul.shape)
        ur = None if camera == "mono" else ur + rng.normal(0, noise_px, ur.shape)
        obs.append(SampleObservation(i, np.zeros(0), ul, ur, None, T))
    cam = rig if camera == "stereo" else rig.left
    if not (hide or few):
        return obs, (X, Y), cam, sorted(int(k) for k in bad)
    from dataclasses import replace

    ids = np.arange(len(obj))
    x = obj[:, 0]
    third = (x.max() - x.min()) / 3
    good = [i for i in range(n) if i not in set(bad.tolist())]
    few_idx = sorted(int(k) for k in rng.choice(good, few, replace=False)) if few else []
    hidden = rng.choice(n, int(round(hide * n)), replace=False) if hide else []
    for i in range(n):
        o = obs[i]
        keep = np.ones(len(obj), bool)
        if i in set(int(k) for k in hidden):
            keep = x > x.min() + third + 1e-9 if rng.random() < 0.5 else x < x.max() - third - 1e-9
        if i in few_idx:
            keep = np.zeros(len(obj), bool)
            keep[rng.choice(len(obj), 4, replace=False)] = True
        kl = ids[keep]
        kr = kl if o.uv_right is None or len(kl) <= 4 else np.delete(kl, rng.integers(len(kl)))
        obs[i] = replace(
            o,
            uv_left=o.uv_left[kl],
            ids_left=kl,
            uv_right=None if o.uv_right is None else o.uv_right[kr],
            ids_right=None if o.uv_right is None else kr,
        )
    return obs, (X, Y), cam, sorted(int(k) for k in bad) + few_idx
