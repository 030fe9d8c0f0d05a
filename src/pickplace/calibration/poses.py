"""Planning the robot poses of a hand-eye capture session (``pickplace calibrate plan-poses``).

Candidates are board poses drawn in the nominal left camera's view: a random pixel of the central
image region and a depth give the board centre, the board faces the camera within ``max_tilt_deg``
and is turned in its plane at random. Each candidate goes through IK (:func:`pickplace.ik.solve_ik`,
collision-checked with the board attached to the tool) and is kept when, at the solved joints, the
whole board (with its white margin and ``margin_px``) lies inside both nominal images and faces the
cameras. From the kept candidates N are chosen greedily to spread the tool orientation (max-min
rotation distance, a small position term breaking ties), then ordered for a short tour: nearest
neighbour from the home configuration, improved by 2-opt, in joint space.

Not modelled: the arm's own links hiding the board from a camera.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.geometry import invert, make_T, rotation_error_deg, rotvec_to_R

if TYPE_CHECKING:
    from pickplace.camera import StereoRig
    from pickplace.workcell import Marker, Workcell

__all__ = [
    "PosePlanOptions",
    "PosePlan",
    "plan_calibration_poses",
    "write_poses_csv",
    "read_poses_csv",
    "board_view_check",
]


@dataclass(frozen=True)
class PosePlanOptions:
    """Settings of :func:`plan_calibration_poses`.

    Attributes
    ----------
    depth_range_m : tuple of float
        Distance of the board centre from the left camera.
    image_fraction : float
        Board centres are drawn in this central fraction of the left image (width and height).
    max_tilt_deg : float
        Largest angle between the board normal and the line of sight (drawn and checked).
    margin_px : float
        Every board corner (outer edge with margin) at least this far inside both images.
    candidates_per_pose : int
        IK-feasible candidates gathered per requested pose before the selection.
    max_attempts_per_pose : int
        Candidate board poses tried per requested pose at most.
    position_weight_rad_per_m : float
        Weight of the position distance in the spread selection (rad per metre).
    ik_time_s : float
        Time cap of one IK call.
    """

    depth_range_m: tuple[float, float] = (0.55, 1.05)
    image_fraction: float = 0.6
    max_tilt_deg: float = 45.0
    margin_px: float = 20.0
    candidates_per_pose: int = 6
    max_attempts_per_pose: int = 60
    position_weight_rad_per_m: float = 0.5
    ik_time_s: float = 0.03


@dataclass(frozen=True)
class PosePlan:
    """Planned poses: ``q`` (N, nq) in tour order, the joint names, and planning figures."""

    q: NDArray[np.float64]
    joint_names: tuple[str, ...]
    info: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        """The plan as plain data: joint names, ``q`` (N, nq) as nested lists (rad), info."""
        return {"joint_names": list(self.joint_names), "q": self.q.tolist(), "info": self.info}


def _board_outline(marker: Marker) -> NDArray[np.float64]:
    """The board's outer corners (4, 3) in the board frame, white margin included."""
    m, s = marker.margin_m, marker.square_m
    x0, y0 = -s - m, -s - m
    x1, y1 = marker.cols * s + m, marker.rows * s + m
    return np.array([[x0, y0, 0], [x1, y0, 0], [x1, y1, 0], [x0, y1, 0]], dtype=float) + marker.corner_origin


def board_view_check(
    workcell: Workcell,
    q: NDArray,
    margin_px: float,
    max_tilt_deg: float,
    T_base_cam: NDArray | None = None,
    rig: StereoRig | None = None,
) -> str | None:
    """Why the board is not well seen by both nominal cameras at ``q`` (None when it is)."""
    rig = rig or workcell.stereo
    T_base_cam = workcell.T_base_cam if T_base_cam is None else T_base_cam
    m = workcell.marker
    T = invert(T_base_cam) @ workcell.robot.fk_tool(q) @ m.T_tool_board
    pts = np.vstack([m.object_points(), _board_outline(m)])
    P = pts @ T[:3, :3].T + T[:3, 3]
    if np.any(P[:, 2] < 0.1):
        return "board behind the camera"
    c = P.mean(0)
    # the printed face looks along the board's -z: it must point back at the camera
    tilt = np.degrees(np.arccos(np.clip(T[:3, 2] @ (c / np.linalg.norm(c)), -1, 1)))
    if tilt > max_tilt_deg:
        return f"board tilted {tilt:.0f} deg from the line of sight"
    w, h = rig.image_size
    for name, uv in zip(("left", "right"), rig.project(P), strict=True):
        if np.any(
            (uv[:, 0] < margin_px)
            | (uv[:, 0] > w - margin_px)
            | (uv[:, 1] < margin_px)
            | (uv[:, 1] > h - margin_px)
        ):
            return f"board not fully inside the {name} image"
    return None


def _rot_dist(Ra: NDArray, Rb: NDArray) -> float:
    return float(np.radians(rotation_error_deg(Ra, Rb)))


def _tour(qs: NDArray, start: NDArray) -> list[int]:
    """Visiting order: nearest neighbour from ``start`` then 2-opt (open path, joint-space L2)."""
    n = len(qs)
    if n == 0:
        return []
    D = np.linalg.norm(qs[:, None] - qs[None], axis=-1)
    d0 = np.linalg.norm(qs - start, axis=1)
    order = [int(np.argmin(d0))]
    left = set(range(n)) - set(order)
    while left:
        last = order[-1]
        nxt = min(left, key=lambda j: D[last, j])
        order.append(nxt)
        left.remove(nxt)

    def length(o: list[int]) -> float:
        return float(d0[o[0]] + sum(D[o[k], o[k + 1]] for k in range(len(o) - 1)))

    improved = True
    while improved:
        improved = False
        for i in range(0, n - 1):
            for j in range(i + 1, n):
                cand = order[:i] + order[i : j + 1][::-1] + order[j + 1 :]
                if length(cand) < length(order) - 1e-12:
                    order, improved = cand, True
    return order


def _eye_in_hand_view_check(
    workcell: Workcell, q: NDArray, T_tool_cam: NDArray, T_base_board: NDArray, margin_px: float
) -> str | None:
    """Why the rig on the tool at ``q`` does not see the whole fixed board (None when it does)."""
    rig = workcell.stereo
    T_cam_board = invert(workcell.robot.fk_tool(q) @ T_tool_cam) @ T_base_board
    P = _board_outline(workcell.marker) @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
    if np.any(P[:, 2] < 0.1):
        return "board behind the camera"
    w, h = rig.image_size
    for u in rig.project(P):
        if np.any(
            (u[:, 0] < margin_px)
            | (u[:, 0] > w - margin_px)
            | (u[:, 1] < margin_px)
            | (u[:, 1] > h - margin_px)
        ):
            return "board outside an image"
    return None


def plan_calibration_poses(
    workcell: Workcell,
    n: int = 20,
    seed: int = 0,
    options: PosePlanOptions | None = None,
    *,
    setup: str = "eye-to-hand",
    T_tool_cam: NDArray | None = None,
    T_base_board: NDArray | None = None,
) -> PosePlan:
    """N reachable, collision-free joint configurations that show the board to both cameras.

    Eye-to-hand: the board on the tool shown to the fixed rig. Eye-in-hand: the rig on the tool at
    ``T_tool_cam`` looking at the board fixed at ``T_base_board`` (nominal values: a CAD mount and where
    the board lies; the calibration then measures both).

    Parameters
    ----------
    workcell : Workcell
        Needs the nominal ``stereo`` rig (and, eye-to-hand, ``T_base_cam``), and the ``marker``.
    n : int
        Number of poses.
    seed : int
        Seed of the candidate sampling (the plan is deterministic for a seed).
    options : PosePlanOptions, optional
    setup : str
        ``eye-to-hand`` or ``eye-in-hand``.
    T_tool_cam, T_base_board : ndarray, shape (4, 4)
        Eye-in-hand: the nominal camera mount and board pose.

    Returns
    -------
    PosePlan
        ``q`` (n, nq) in tour order.

    Raises
    ------
    InputError
        Workcell without stereo rig or marker, ``n < 3``, or fewer than ``n`` feasible poses found.
    """
    import coal

    from pickplace.ik import IKOptions, solve_ik

    o = options or PosePlanOptions()
    in_hand = setup == "eye-in-hand"
    if setup not in ("eye-to-hand", "eye-in-hand"):
        raise InputError(f"`setup` {setup}: use eye-to-hand or eye-in-hand")
    if in_hand and (T_tool_cam is None or T_base_board is None):
        raise InputError("plan-poses eye-in-hand: give the nominal `T_tool_cam` and `T_base_board`")
    if workcell.stereo is None or (workcell.T_base_cam is None and not in_hand) or workcell.marker is None:
        raise InputError(
            f"workcell {workcell.name}: plan-poses needs its 'stereo' (nominal rig and pose) "
            "and 'marker' sections"
        )
    if n < 3:
        raise InputError(f"`n` {n}: a hand-eye calibration needs at least 3 poses (about 15-25 is usual)")
    rng = np.random.default_rng(seed)
    robot, m, rig = workcell.robot, workcell.marker, workcell.stereo
    T_base_cam = workcell.T_base_cam
    K = rig.left.K
    w, h = rig.image_size
    outline = _board_outline(m)
    centre = outline.mean(0)
    size = outline.max(0) - outline.min(0)
    board_name = "_calibration_board"
    T_tool_boxc = m.T_tool_board @ make_T(None, [centre[0], centre[1], 0.004])
    if not in_hand:  # the board rides on the tool: part of the arm's geometry
        robot.add_geometry(
            board_name,
            coal.Box(float(size[0]), float(size[1]), 0.008),
            T_tool_boxc,
            parent="tool",
            touch_links=(robot.tool_link,),
        )
    ik_opts = IKOptions(check_collision=True, time_limit_s=o.ik_time_s, diagnose_limits=False)
    cands: list[NDArray] = []
    tried = 0
    fails: dict[str, int] = {}
    try:
        want = n * o.candidates_per_pose
        while len(cands) < want and tried < n * o.max_attempts_per_pose:
            tried += 1
            u = rng.uniform(0.5 - o.image_fraction / 2, 0.5 + o.image_fraction / 2, 2) * [w, h]
            ray = np.linalg.solve(K, [u[0], u[1], 1.0])
            ray /= np.linalg.norm(ray)
            c = ray * rng.uniform(*o.depth_range_m)
            # board z along the line of sight, tilted about a random axis, turned in its plane
            z = ray
            x = np.cross([0.0, 1.0, 0.0], z)
            x /= np.linalg.norm(x)
            R0 = np.column_stack([x, np.cross(z, x), z])
            axis = rng.normal(size=2)
            axis = R0[:, :2] @ (axis / np.linalg.norm(axis))
            tilt = np.radians(o.max_tilt_deg) * np.sqrt(rng.uniform(0.0, 0.85))
            R = rotvec_to_R(axis * tilt) @ R0 @ rotvec_to_R([0, 0, rng.uniform(-np.pi, np.pi)])
            T_cam_board = make_T(R, c - R @ centre)
            if in_hand:
                T_base_tool = T_base_board @ invert(T_cam_board) @ invert(T_tool_cam)
            else:
                T_base_tool = T_base_cam @ T_cam_board @ invert(m.T_tool_board)
            res = solve_ik(robot, T_base_tool, q_seed=workcell.home, options=ik_opts, rng=rng)
            if not res.success:
                fails[res.reason] = fails.get(res.reason, 0) + 1
                continue
            if in_hand:
                why = _eye_in_hand_view_check(workcell, res.q, T_tool_cam, T_base_board, o.margin_px)
            else:
                why = board_view_check(workcell, res.q, o.margin_px, o.max_tilt_deg)
            if why is not None:
                fails["view"] = fails.get("view", 0) + 1
                continue
            cands.append(res.q)
    finally:
        if not in_hand:
            robot.remove_geometry(board_name)
    if len(cands) < n:
        raise InputError(
            f"plan-poses: only {len(cands)} feasible poses found in {tried} tries (IK/"
            f"collision/view failures {fails}) — ask for fewer poses (`n`) or move the "
            "cameras closer to the robot's workspace"
        )
    Q = np.stack(cands)
    T = np.stack([robot.fk_tool(q) for q in Q])
    # greedy max-min spread of the tool orientation (position as a tie-breaker)
    chosen = [int(np.argmin(np.linalg.norm(Q - workcell.home, axis=1)))]
    dmin = np.full(len(Q), np.inf)
    while len(chosen) < n:
        last = T[chosen[-1]]
        for k in range(len(Q)):
            dk = _rot_dist(T[k, :3, :3], last[:3, :3]) + o.position_weight_rad_per_m * float(
                np.linalg.norm(T[k, :3, 3] - last[:3, 3])
            )
            dmin[k] = min(dmin[k], dk)
        dmin[chosen] = -1
        chosen.append(int(np.argmax(dmin)))
    Qs = Q[chosen]
    order = _tour(Qs, workcell.home)
    Qs = Qs[order]
    Ts = T[chosen][order]
    spread = max(rotation_error_deg(a, b) for a in Ts for b in Ts)
    path_len = float(
        np.linalg.norm(Qs[0] - workcell.home) + np.sum(np.linalg.norm(np.diff(Qs, axis=0), axis=1))
    )
    info = {
        "seed": seed,
        "candidates": len(cands),
        "tried": tried,
        "failures": fails,
        "rotation_spread_deg": round(float(spread), 2),
        "setup": setup,
        "tour_length_rad": round(path_len, 3),
        "options": asdict(o),
    }
    return PosePlan(Qs, tuple(robot.joint_names), info)


def write_poses_csv(path: str | Path, plan: PosePlan) -> Path:
    """``poses.csv``: a header of joint names, one configuration (radians) per row; atomic."""
    from pickplace.io import atomic_write_text

    lines = [",".join(plan.joint_names)] + [",".join(f"{v:.9f}" for v in q) for q in plan.q]
    return atomic_write_text(path, "\n".join(lines) + "\n")


def read_poses_csv(path: str | Path, joint_names: list[str] | None = None) -> NDArray[np.float64]:
    """Read ``poses.csv`` (header of joint names); reorders to ``joint_names`` when given."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: poses file not found")
    rows = [r.strip() for r in path.read_text().splitlines() if r.strip() and not r.startswith("#")]
    if len(rows) < 2:
        raise InputError(f"{path}: needs a header of joint names and at least one row")
    names = [c.strip() for c in rows[0].split(",")]
    try:
        q = np.array([[float(v) for v in r.split(",")] for r in rows[1:]], dtype=float)
    except ValueError:
        raise InputError(f"{path}: rows must be numbers (radians)") from None
    if q.shape[1] != len(names):
        raise InputError(f"{path}: {q.shape[1]} values per row for {len(names)} joints")
    if joint_names is not None:
        missing = [n for n in joint_names if n not in names]
        if missing:
            raise InputError(f"{path}: joints {missing} missing (file has {names})")
        q = q[:, [names.index(n) for n in joint_names]]
    return q
