"""Validate a hand-eye calibration on a session it was not made from: where the camera sees the board
against where the robot's kinematics and the calibration put it.

For each sample of the validation session the board pose is measured by the camera (the pose whose
corners reproject best into every image of the sample, started from the triangulated corners registered
to the board, or from PnP with one camera; a registration alone is noisy in rotation: triangulated depth
errors tilt it) and predicted from the tool pose (FK of
the joints or the recorded pose) through the calibration: ``T_cam_board = X^-1 A Y`` with ``X, Y =
T_base_cam, T_tool_board`` and ``A = T_base_tool`` eye-to-hand, ``X, Y = T_tool_cam, T_base_board`` and
``A = T_base_tool^-1`` eye-in-hand. The errors are reported apart: the board centre's position (mm, in the
base frame) and the board's rotation (deg), plus the reprojection error of the predicted corners (px).
:func:`write_verify_report` writes them with a plot of the position error over the workspace.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import invert, rigid_register, rotation_error_deg

if TYPE_CHECKING:
    from pickplace.workcell import Workcell

__all__ = ["VerifyOptions", "VerifyResult", "verify_handeye", "write_verify_report"]


@dataclass(frozen=True)
class VerifyOptions:
    """Pass limits of :func:`verify_handeye` (on the 95th percentile over the samples).

    Attributes
    ----------
    max_mm : float
        Board-centre position error, mm.
    max_deg : float
        Board rotation error, deg.
    """

    max_mm: float = 5.0
    max_deg: float = 0.5


@dataclass(frozen=True)
class VerifyResult:
    """Per-sample errors of a calibration on a validation session.

    Attributes
    ----------
    setup, camera : str
    samples : tuple of dict
        ``index, mm, deg, px, p_base`` (board centre in the base frame, m) for every usable sample;
        ``index, problem`` for the others.
    stats : dict
        ``n``, ``median_mm, p95_mm, max_mm``, ``median_deg, p95_deg, max_deg``, ``median_px``.
    failed : tuple of str
        The limits the result exceeds (empty: the calibration holds on this session).
    """

    setup: str
    camera: str
    samples: tuple[dict[str, Any], ...]
    stats: dict[str, Any]
    failed: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        """True when no limit is exceeded."""
        return not self.failed

    def to_dict(self) -> dict[str, Any]:
        """Plain data (what ``verify.json`` holds)."""
        from pickplace.io import to_builtin

        return to_builtin(
            {
                "setup": self.setup,
                "camera": self.camera,
                "stats": self.stats,
                "failed": list(self.failed),
                "samples": [dict(s) for s in self.samples],
            }
        )


def _seen_pose(cams: Any, obj: NDArray, uvs: tuple[NDArray, ...], T0: NDArray) -> NDArray[np.float64]:
    """The board pose minimising the reprojection error in every image of one sample."""
    from scipy.optimize import least_squares

    from pickplace.geometry import make_T, rotvec_to_R

    obs = np.concatenate([u.reshape(-1, 2) for u in uvs]).ravel()

    def pose(x: NDArray) -> NDArray:
        return make_T(rotvec_to_R(x[:3]) @ T0[:3, :3], T0[:3, 3] + x[3:])

    def fun(x: NDArray) -> NDArray:
        T = pose(x)
        P = obj @ T[:3, :3].T + T[:3, 3]
        return np.concatenate([u.reshape(-1, 2) for u in cams.project(P)]).ravel() - obs

    return pose(least_squares(fun, np.zeros(6), method="lm", xtol=1e-12, ftol=1e-12).x)


def verify_handeye(
    session: str | Path,
    cameras: str | Path,
    handeye: str | Path,
    workcell: Workcell,
    options: VerifyOptions | None = None,
) -> VerifyResult:
    """Errors of ``handeye`` on the validation ``session``.

    Parameters
    ----------
    session : path
        A capture session not used for the calibration (joints with the workcell's robot, or tool poses).
    cameras : path
        ``stereo.yaml`` (stereo session) or ``camera.yaml`` (mono session).
    handeye : path
        ``handeye.yaml`` from ``pickplace calibrate handeye``.
    workcell : Workcell
        Its robot gives FK of a joint session.
    options : VerifyOptions, optional

    Returns
    -------
    VerifyResult

    Raises
    ------
    InputError
        A session of another setup or camera than the calibration, a session with no usable sample.
    """
    from pickplace.calibration.board import board_points
    from pickplace.calibration.handeye import observations_from_session, read_handeye
    from pickplace.calibration.handeye_model import _load_cameras, _stack
    from pickplace.calibration.session import read_session

    opt = options or VerifyOptions()
    he = read_handeye(handeye)
    sess = read_session(session)
    sfile = Path(session) / "session.yaml"
    if sess.setup != he.setup:
        raise InputError(f"{sfile}: a {sess.setup} session, but {handeye} is an {he.setup} calibration")
    cams, name = _load_cameras(cameras)
    if cams.kind != sess.camera:
        raise InputError(f"{sfile}: a {sess.camera} session, but {name} is a {cams.kind} calibration")
    if he.setup == "eye-in-hand":
        X, Y = he.T_tool_cam, he.T_base_board
    else:
        X, Y = he.T_base_cam, he.T_tool_board
    if Y is None:
        raise InputError(f"{handeye}: no {'T_base_board' if he.setup == 'eye-in-hand' else 'T_tool_board'}")
    spec = sess.board_spec
    charuco = spec.kind == "charuco"
    obs = observations_from_session(
        sess,
        cams.rig if cams.rig is not None else cams.cam,
        spec if charuco else sess.pattern,
        workcell.robot.joint_names,
    )
    obj = spec.object_points() if charuco else board_points(sess.pattern, sess.square_m)
    rejected: list[tuple[int, str]] = []
    d = _stack(obs, cams, workcell.robot, obj, rejected, "recorded", he.setup)
    centre = obj.mean(0)
    out: list[dict[str, Any]] = [{"index": i, "problem": why} for i, why in rejected]
    mm, deg, px = [], [], []
    for k, idx in enumerate(d.index):
        m = d.seen[k]  # type: ignore[index]  # the corners this sample saw (all of a chessboard)
        uv_k = tuple(u[k][m] for u in d.uv)
        T_seen = _seen_pose(cams, obj[m], uv_k, rigid_register(obj[m], d.P_cam[k][m]))
        T_pred = invert(X) @ d.T_base_tool[k] @ Y
        # the board centre in the base frame, seen and predicted (eye-in-hand: through the tool pose)
        T_base_cam = X if he.setup == "eye-to-hand" else invert(d.T_base_tool[k]) @ X
        c_seen = T_base_cam[:3, :3] @ (T_seen[:3, :3] @ centre + T_seen[:3, 3]) + T_base_cam[:3, 3]
        c_pred = T_base_cam[:3, :3] @ (T_pred[:3, :3] @ centre + T_pred[:3, 3]) + T_base_cam[:3, 3]
        P = obj[m] @ T_pred[:3, :3].T + T_pred[:3, 3]
        e_px = np.concatenate([np.sum((u - o) ** 2, -1) for u, o in zip(cams.project(P), uv_k, strict=True)])
        mm.append(1000 * float(np.linalg.norm(c_seen - c_pred)))
        deg.append(rotation_error_deg(T_seen, T_pred))
        px.append(float(np.sqrt(np.mean(e_px))))
        out.append(
            {
                "index": int(idx),
                "mm": round(mm[-1], 4),
                "deg": round(deg[-1], 5),
                "px": round(px[-1], 4),
                "p_base": [round(float(v), 5) for v in c_seen],
            }
        )
    out.sort(key=lambda s: s["index"])
    a_mm, a_deg = np.array(mm), np.array(deg)
    stats = {
        "n": len(mm),
        "median_mm": round(float(np.median(a_mm)), 4),
        "p95_mm": round(float(np.percentile(a_mm, 95)), 4),
        "max_mm": round(float(a_mm.max()), 4),
        "median_deg": round(float(np.median(a_deg)), 5),
        "p95_deg": round(float(np.percentile(a_deg, 95)), 5),
        "max_deg": round(float(a_deg.max()), 5),
        "median_px": round(float(np.median(px)), 4),
        "limits": {"p95_mm": opt.max_mm, "p95_deg": opt.max_deg},
    }
    failed = []
    if stats["p95_mm"] > opt.max_mm:
        failed.append(f"95 % of the board positions within {stats['p95_mm']:.2f} mm, limit {opt.max_mm:g} mm")
    if stats["p95_deg"] > opt.max_deg:
        failed.append(
            f"95 % of the board rotations within {stats['p95_deg']:.3f} deg, limit {opt.max_deg:g} deg"
        )
    return VerifyResult(he.setup, cams.kind, tuple(out), stats, tuple(failed))


def write_verify_report(path: str | Path, res: VerifyResult) -> Path:
    """Markdown report with a plot of the position error over the workspace (``<stem>_errors.png``)."""
    from pickplace.io import atomic_write_text
    from pickplace.report import markdown_table, save_figure

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    good = [s for s in res.samples if "mm" in s]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    P = np.array([s["p_base"] for s in good]).reshape(-1, 3)
    e = np.array([s["mm"] for s in good])
    sc = axes[0].scatter(P[:, 0], P[:, 1], c=e, cmap="viridis", s=40)
    fig.colorbar(sc, ax=axes[0], label="position error (mm)")
    axes[0].set_xlabel("base x (m)")
    axes[0].set_ylabel("base y (m)")
    axes[0].set_aspect("equal", adjustable="datalim")
    axes[0].set_title("board centre: seen vs predicted, over the workspace", fontsize=9)
    axes[1].scatter(e, [s["deg"] for s in good], s=25)
    axes[1].set_xlabel("position error (mm)")
    axes[1].set_ylabel("rotation error (deg)")
    axes[1].set_title("per sample (position and rotation apart)", fontsize=9)
    fig_path = save_figure(path.parent / f"{path.stem}_errors.png", fig)
    st = res.stats
    lines = [
        "# Hand-eye validation",
        "",
        f"{res.setup}, {res.camera}; {st['n']} samples. Position: the board centre in the base frame, "
        "seen by the camera vs predicted by the kinematics and the calibration (mm); rotation: the "
        "board's orientation (deg); reprojection of the predicted corners (px) mixes both.",
        "",
        markdown_table(
            ["", "median", "95 %", "max", "limit (95 %)"],
            [
                ["position (mm)", st["median_mm"], st["p95_mm"], st["max_mm"], st["limits"]["p95_mm"]],
                ["rotation (deg)", st["median_deg"], st["p95_deg"], st["max_deg"], st["limits"]["p95_deg"]],
            ],
        ),
        "",
        "**Result: " + ("holds**" if res.ok else "fails** — " + "; ".join(res.failed)),
        "",
        f"![errors]({fig_path.name})",
        "",
        markdown_table(
            ["sample", "mm", "deg", "px", "problem"],
            [
                [s["index"], s.get("mm", "–"), s.get("deg", "–"), s.get("px", "–"), s.get("problem", "")]
                for s in res.samples
            ],
        ),
        "",
    ]
    return atomic_write_text(path, "\n".join(lines))
