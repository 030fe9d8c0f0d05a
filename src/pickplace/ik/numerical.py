"""Numerical inverse kinematics on the Pinocchio model: damped least squares / Levenberg–Marquardt.

The error is the SE(3) logarithm of ``T_tool^-1 T_target`` in the tool's LOCAL frame, with the tool
frame's LOCAL Jacobian (position-only mode: the world-aligned position error and the three linear rows
of the LOCAL_WORLD_ALIGNED Jacobian). Each step solves ``(J J^T + lambda I) y = e``, ``dq = J^T y`` with
``lambda = damping + lm_weight * |e|^2`` (Sugihara's error-dependent damping: large far away, vanishing
at the solution, so the last steps are Gauss–Newton and converge fast).

Joint limits are kept by projection, not by a blind clamp that flips a joint to the far side: a joint
whose range spans a full turn is wrapped by multiples of 2*pi back into its range (the same pose), any
other joint is projected onto the nearest bound; an attempt that stalls (on a bound, at a singularity)
is abandoned for a random restart. A solution is accepted when it is within both tolerances, inside the
limits and (``check_collision``) collision-free in the robot's collision world.

Poses farther from the first joint than the chain can stretch are rejected at once (``out_of_reach``)
from a reach estimate, and every call is capped at ``time_limit_s`` (CPU time, with a wall-clock
backstop).
"""

from __future__ import annotations

import time
import weakref
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import lapack

from pickplace.errors import InputError

if TYPE_CHECKING:
    from pickplace.robot import Robot

__all__ = [
    "IKOptions",
    "IKResult",
    "IK_REASONS",
    "solve_ik",
    "solve_ik_all",
    "solve_ik_local",
    "reach_bound",
    "pose_errors",
]

IK_REASONS = ("ok", "out_of_reach", "in_collision", "joint_limits", "no_convergence")
_TWO_PI = 2.0 * np.pi
_REACH_MARGIN = 1.02
_STALL_ITERS = 4  # steps without a 10 % drop of |e|^2 before a restart (measured: 4-15 give the same
# success per attempt on UR5, Panda and lab6r; 4 wastes the fewest iterations)


@dataclass(frozen=True)
class IKOptions:
    """Settings of :func:`solve_ik` / :func:`solve_ik_all`.

    Attributes
    ----------
    pos_tol_m, rot_tol_deg : float
        Tolerances on the tool position (m) and orientation (deg) that a solution must meet.
    position_only : bool
        Solve for the tool position alone (orientation free; ``rot_err_deg`` is still reported).
    max_iters : int
        Iterations per attempt before a restart.
    restarts : int
        Random restarts after the first attempt (from the seed, or random without one).
    damping, lm_weight : float
        Damping ``lambda = damping + lm_weight * |e|^2`` of each least-squares step.
    max_step_rad : float
        Largest joint change of one step (the step is scaled down, not clipped per joint).
    check_collision : bool
        Accept only collision-free configurations (``robot.in_collision``).
    time_limit_s : float
        Cap of one call, in CPU seconds of the calling thread (so the machine's load does not change
        which poses are solved); ``wall_factor * time_limit_s`` of wall-clock time caps it too.
    wall_factor : float
        See ``time_limit_s``.
    collect : int
        Solutions to gather (time permitting) before returning the one nearest to the seed; 1 returns
        the first found (the attempt from the seed comes first, so it is usually the nearest anyway).
    diagnose_limits : bool
        When nothing converges within the limits, try without them to tell ``joint_limits`` apart
        from ``no_convergence`` (within the same time cap).
    max_colliding : int
        Give up (``in_collision``) after this many colliding solutions and no free one (0: go on
        until the time cap); grasp selection uses it to drop blocked candidates early.
    """

    pos_tol_m: float = 1e-4
    rot_tol_deg: float = 0.01
    position_only: bool = False
    max_iters: int = 60
    restarts: int = 200
    damping: float = 1e-8
    lm_weight: float = 0.05
    max_step_rad: float = 0.8
    check_collision: bool = True
    time_limit_s: float = 0.03
    wall_factor: float = 3.0
    collect: int = 1
    diagnose_limits: bool = True
    max_colliding: int = 0

    def __post_init__(self) -> None:
        if not (self.pos_tol_m > 0 and self.rot_tol_deg > 0):
            raise InputError(
                f"IK tolerances must be positive (got {self.pos_tol_m} m, {self.rot_tol_deg} deg)"
            )
        if (
            self.time_limit_s <= 0
            or self.wall_factor < 1
            or self.max_iters < 1
            or self.restarts < 0
            or self.collect < 1
        ):
            raise InputError(
                "IK options: time_limit_s > 0, wall_factor >= 1, max_iters >= 1, restarts >= 0, collect >= 1"
            )

    def to_dict(self) -> dict[str, Any]:
        """The options as a plain dict."""
        return asdict(self)


@dataclass(frozen=True)
class IKResult:
    """Outcome of :func:`solve_ik`.

    Attributes
    ----------
    success : bool
    q : ndarray, shape (nq,), or None
        The solution (model joint order, radians); None when ``success`` is False.
    pos_err_m, rot_err_deg : float
        Errors of ``q`` (of the best attempt on failure; ``inf`` when nothing was tried).
    iterations, restarts_used : int
        Total iterations over all attempts, and attempts after the first.
    reason : str
        One of :data:`IK_REASONS`.
    message : str
        Why, in words (which joints were out of limits, which pairs collided, the reach bound).
    time_s : float
        Wall-clock time of the call.
    """

    success: bool
    q: NDArray[np.float64] | None
    pos_err_m: float
    rot_err_deg: float
    iterations: int
    restarts_used: int
    reason: str
    message: str
    time_s: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """Plain types for JSON; an unknown (infinite) error becomes None."""

        def num(v: float) -> float | None:
            return float(v) if np.isfinite(v) else None

        return {
            "success": self.success,
            "q": None if self.q is None else self.q.tolist(),
            "pos_err_m": num(self.pos_err_m),
            "rot_err_deg": num(self.rot_err_deg),
            "iterations": self.iterations,
            "restarts_used": self.restarts_used,
            "reason": self.reason,
            "message": self.message,
            "time_s": self.time_s,
        }


# ------------------------------------------------------------------------------ per-robot cache
class _Chain:
    """What the solver needs of a robot, computed once: limits, wrap mask, reach bound."""

    def __init__(self, robot: Robot) -> None:
        m = robot.model
        self.model = m
        self.data = m.createData()  # own data: never disturb the robot's FK/collision buffers
        self.fid = robot.tool_frame_id
        self.lo = np.asarray(robot.lower, dtype=float).copy()
        self.hi = np.asarray(robot.upper, dtype=float).copy()
        self.nq = m.nq
        revolute = np.array([_is_revolute(m.joints[j]) for j in range(1, m.njoints)])
        self.revolute = revolute
        # a revolute joint whose range covers a full turn can always be wrapped back into it
        self.wrap = revolute & (self.hi - self.lo >= _TWO_PI - 1e-9)
        self.bounded = ~self.wrap
        self.center, self.bound = _reach(m, self.fid, self.lo, self.hi, revolute)
        self.reach = min(self.bound, _REACH_MARGIN * _max_reach(self) + 1e-3)


_CHAINS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _chain(robot: Robot) -> _Chain:
    c = _CHAINS.get(robot)
    if c is None or c.model is not robot.model:
        c = _Chain(robot)
        _CHAINS[robot] = c
    return c


def _is_revolute(joint) -> bool:
    s = joint.shortname()
    return s.startswith("JointModelR") or "Revolute" in s


def _reach(m: pin.Model, fid: int, lo: NDArray, hi: NDArray, revolute: NDArray) -> tuple[NDArray, float]:
    """Centre (first joint's origin in the base) and an upper bound of the tool's distance from it.

    Every joint after the first moves the tool about its own origin, so the distance from the first
    joint's origin is at most the sum of the fixed offsets between consecutive joint origins (and to the
    tool frame), plus the travel of prismatic joints. The bound is loose for bent chains but exact for
    a straight-out pose, and it costs nothing at query time.
    """
    center = np.asarray(m.jointPlacements[1].translation, dtype=float).copy()
    parent_of = m.parents
    total = 0.0
    for j in range(2, m.njoints):
        if parent_of[j] != 0:
            total += float(np.linalg.norm(m.jointPlacements[j].translation))
    total += float(np.linalg.norm(m.frames[fid].placement.translation))
    for k in range(len(lo)):
        if not revolute[k]:
            total += float(max(abs(lo[k]), abs(hi[k])))
    return center, total


def _max_reach(c: _Chain, starts: int = 24, iters: int = 60) -> float:
    """Largest tool distance from the centre, found by projected ascent from random starts.

    Each step asks the position-only least-squares step for a point 5 cm farther out along the current
    direction; the maximum is a stretched configuration that this finds from almost any start, so 24
    starts agree to well under a millimetre on UR5, Panda and lab6r.
    """
    rng = np.random.default_rng(12345)
    m, d, fid = c.model, c.model.createData(), c.fid
    eye = np.eye(3)
    best = 0.0
    for _ in range(starts):
        q = rng.uniform(c.lo, c.hi)
        for _ in range(iters):
            pin.computeJointJacobians(m, d, q)
            p = pin.updateFramePlacement(m, d, fid).translation - c.center
            r = float(np.linalg.norm(p))
            best = max(best, r)
            u = p / r if r > 1e-9 else np.array([1.0, 0.0, 0.0])
            J = pin.getFrameJacobian(m, d, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
            dq = _dls(J, 0.05 * u, 1e-4, eye)
            mx = np.abs(dq).max()
            if mx > 0.3:
                dq *= 0.3 / mx
            q = _into_limits(c, q + dq)
    return best


def reach_bound(robot: Robot, estimated: bool = False) -> tuple[NDArray[np.float64], float]:
    """``(centre (3,), radius)``: no tool position farther than ``radius`` from ``centre`` is reachable.

    The default radius is guaranteed (sum of the chain's offsets); ``estimated=True`` gives the
    tighter one :func:`solve_ik` rejects with at once: 2 % above the largest distance found by
    maximising over the joints (still an upper bound unless the maximisation missed the true maximum
    by more than 2 %).
    """
    c = _chain(robot)
    return c.center.copy(), (c.reach if estimated else c.bound)


def pose_errors(robot: Robot, q: ArrayLike, T_base_target: ArrayLike) -> tuple[float, float]:
    """Position (m) and orientation (deg) errors of the tool at ``q`` from a target pose."""
    T = robot.fk_tool(q)
    Tt = np.asarray(T_base_target, dtype=float)
    dp = float(np.linalg.norm(T[:3, 3] - Tt[:3, 3]))
    ang = float(np.linalg.norm(pin.log3(T[:3, :3].T @ Tt[:3, :3])))
    return dp, float(np.degrees(ang))


# --------------------------------------------------------------------------------- the solver
_EYE3 = np.eye(3)


def _check_target(T: ArrayLike) -> NDArray[np.float64]:
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4) or not np.isfinite(T).all():
        raise InputError(f"IK target must be a finite 4x4 pose, got shape {T.shape}")
    R = T[:3, :3]
    # orthonormal, and right-handed (det R = +1; the scalar triple product, numpy.cross is slow)
    a, b, c = R.tolist()
    det = (
        a[0] * (b[1] * c[2] - b[2] * c[1])
        - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
    )
    if det < 0 or np.abs(R.T @ R - _EYE3).max() > 1e-6:
        raise InputError("IK target: the rotation part is not a rotation matrix")
    return T


class _Budget:
    """A time cap on the calling thread's CPU time, with a wall-clock backstop.

    CPU time makes the outcome independent of how loaded the machine is (a shared machine at load 8
    gave a wall-clock cap a seventh of the work); the wall-clock cap (``wall_factor`` times longer)
    still bounds the wait.
    """

    __slots__ = ("c_end", "w_end")

    def __init__(self, seconds: float, wall_factor: float) -> None:
        self.c_end = time.thread_time() + seconds
        self.w_end = time.perf_counter() + seconds * wall_factor

    def over(self) -> bool:
        return time.thread_time() > self.c_end or time.perf_counter() > self.w_end


class _LazyRng:
    """The default random source, made on first use (``default_rng`` costs ~20 us, most calls from a
    good seed never restart).
    """

    def __init__(self, rng: np.random.Generator | None) -> None:
        self._rng = rng

    def get(self) -> np.random.Generator:
        if self._rng is None:
            self._rng = np.random.default_rng(0)
        return self._rng


def _into_limits(c: _Chain, q: NDArray) -> NDArray:
    """Wrap full-turn revolute joints by 2*pi into their range, project the others onto it."""
    if c.wrap.any():
        w = c.wrap
        over = w & (q > c.hi)
        if over.any():
            q[over] -= _TWO_PI * np.ceil((q[over] - c.hi[over]) / _TWO_PI)
        under = w & (q < c.lo)
        if under.any():
            q[under] += _TWO_PI * np.ceil((c.lo[under] - q[under]) / _TWO_PI)
    np.clip(q, c.lo, c.hi, out=q)
    return q


def _nearest_equivalent(c: _Chain, q: NDArray, ref: NDArray) -> NDArray:
    """Shift full-turn joints by multiples of 2*pi to the copy nearest ``ref`` that is within limits."""
    out = q.copy()
    if not c.wrap.any():
        return out
    w = c.wrap
    k = np.round((ref[w] - q[w]) / _TWO_PI)
    cand = q[w] + _TWO_PI * k
    cand = np.where(cand > c.hi[w] + 1e-12, cand - _TWO_PI, cand)
    cand = np.where(cand < c.lo[w] - 1e-12, cand + _TWO_PI, cand)
    ok = (cand >= c.lo[w] - 1e-12) & (cand <= c.hi[w] + 1e-12)
    out[w] = np.where(ok, cand, q[w])
    return out


class _Attempt:
    """One Levenberg–Marquardt descent; returns (q, pos_err, rot_err_rad, iterations, converged)."""

    def __init__(self, c: _Chain, M_target: pin.SE3, opts: IKOptions, limits: bool) -> None:
        self.c, self.M, self.o, self.limits = c, M_target, opts, limits
        self.p_t = M_target.translation.copy()
        self.rot_tol = np.radians(opts.rot_tol_deg)
        self.eye = np.eye(3 if opts.position_only else 6)

    def _polish(
        self,
        q: NDArray,
        J: NDArray,
        e: NDArray,
        pe: float,
        re: float,
    ) -> tuple[NDArray, float, float]:
        """One more Gauss–Newton step from a converged ``q`` (quadratic convergence: the error drops
        by orders of magnitude for one Jacobian); kept only if it stays inside the limits and helps.
        """
        c = self.c
        q2 = q + _dls(J, e, self.o.damping, self.eye)
        if np.any(q2 < c.lo) or np.any(q2 > c.hi):
            return q, pe, re
        pin.forwardKinematics(c.model, c.data, q2)
        oMf = pin.updateFramePlacement(c.model, c.data, c.fid)
        e2 = pin.log6(oMf.actInv(self.M)).vector
        dp = oMf.translation - self.p_t
        if float(dp @ dp) <= pe * pe and float(e2[3:] @ e2[3:]) <= re * re:
            return q2, float(np.sqrt(dp @ dp)), float(np.sqrt(e2[3:] @ e2[3:]))
        return q, pe, re

    def run(self, q: NDArray, budget: _Budget) -> tuple[NDArray, float, float, int, bool]:
        c, o, M = self.c, self.o, self.M
        m, d, fid = c.model, c.data, c.fid
        pos_only = o.position_only
        rf = pin.LOCAL_WORLD_ALIGNED if pos_only else pin.LOCAL
        pos_tol, rot_tol = o.pos_tol_m, self.rot_tol
        best = np.inf
        stall = 0
        pe = re = np.inf
        it = 0
        for it in range(1, o.max_iters + 1):
            pin.computeJointJacobians(m, d, q)  # forward kinematics + joint Jacobians, one call
            oMf = pin.updateFramePlacement(m, d, fid)
            J = pin.getFrameJacobian(m, d, fid, rf)
            if pos_only:
                e = self.p_t - oMf.translation
                pe = float(np.sqrt(e @ e))
                re = float(np.linalg.norm(pin.log3(oMf.rotation.T @ M.rotation)))
                if pe < pos_tol:
                    return q, pe, re, it, True
                J = J[:3]
                err2 = pe * pe
            else:
                e = pin.log6(oMf.actInv(M)).vector
                dp = oMf.translation - self.p_t
                pe = float(np.sqrt(dp @ dp))
                w = e[3:]
                re = float(np.sqrt(w @ w))
                if pe < pos_tol and re < rot_tol:
                    return (*self._polish(q, J, e, pe, re), it, True)
                err2 = float(e @ e)
            # stalled: no real progress for a while (on a limit, near a singularity, local minimum)
            if err2 < 0.9 * best:
                best = err2
                stall = 0
            else:
                stall += 1
                if stall >= _STALL_ITERS:
                    break
            lam = o.damping + o.lm_weight * err2
            dq = _dls(J, e, lam, self.eye)
            qn = q + dq
            if self.limits and ((qn > c.hi) | (qn < c.lo)).any():
                # joints resting on a bound and pushed further out leave the problem for this step,
                # so the others compensate (instead of the projection silently eating the step)
                blocked = c.bounded & (
                    ((qn > c.hi) & (q >= c.hi - 1e-9)) | ((qn < c.lo) & (q <= c.lo + 1e-9))
                )
                if blocked.any():
                    J = J.copy()
                    J[:, blocked] = 0.0
                    dq = _dls(J, e, lam, self.eye)
                mx = np.abs(dq).max()
                if mx > o.max_step_rad:
                    dq *= o.max_step_rad / mx
                q = _into_limits(c, q + dq)
            else:
                mx = np.abs(dq).max()
                if mx > o.max_step_rad:
                    dq *= o.max_step_rad / mx
                q = q + dq
            if (it & 7) == 0 and budget.over():
                break
        return q, pe, re, it, False


def _dls(J: NDArray, e: NDArray, lam: float, eye: NDArray) -> NDArray:
    """``J^T (J J^T + lam I)^-1 e`` by a Cholesky solve (LAPACK ``dposv``: 7x less overhead than
    ``numpy.linalg.solve`` on 6x6); least squares if the damped matrix is not positive definite.
    """
    A = J @ J.T
    A += lam * eye
    _, y, info = lapack.dposv(A, e)
    if info != 0:
        y = np.linalg.lstsq(A, e, rcond=None)[0]
    return J.T @ y


def _collision_message(robot: Robot, q: NDArray) -> str:
    pairs = robot.colliding_pairs(q)
    return ", ".join(f"{a}-{b}" for a, b in pairs[:4]) or "collision"


def solve_ik(
    robot: Robot,
    T_base_target: ArrayLike,
    q_seed: ArrayLike | None = None,
    options: IKOptions | None = None,
    rng: np.random.Generator | None = None,
) -> IKResult:
    """Joint configuration that puts the robot's tool frame at ``T_base_target``.

    Parameters
    ----------
    robot : pickplace.robot.Robot
        The robot; the tool frame is ``robot.fk_tool``'s, collisions are those of its world.
    T_base_target : array-like, shape (4, 4)
        Target pose of the tool frame in the base frame.
    q_seed : array-like, shape (nq,), optional
        Start of the first attempt; the returned solution is the one nearest to it among those found
        (full-turn joints are shifted by 2*pi to the copy nearest the seed).
    options : IKOptions, optional
    rng : numpy.random.Generator, optional
        Source of the random restarts (default: seeded, so a call is reproducible).

    Returns
    -------
    IKResult
        ``reason`` says why there is no solution: ``out_of_reach`` (beyond the reach bound),
        ``in_collision`` (solutions found, all colliding), ``joint_limits`` (solutions only outside the
        limits), ``no_convergence`` (nothing found within the time and restart caps).
    """
    o = options or IKOptions()
    T = _check_target(T_base_target)
    c = _chain(robot)  # built on a robot's first call (~25 ms: the reach estimate), not timed
    t0 = time.perf_counter()
    lazy = _LazyRng(rng)
    seed = None if q_seed is None else _into_limits(c, robot.check_q(q_seed).copy())
    dist = float(np.linalg.norm(T[:3, 3] - c.center))
    if dist > c.reach + o.pos_tol_m:
        return IKResult(
            False,
            None,
            dist - c.reach,
            np.inf,
            0,
            0,
            "out_of_reach",
            f"target is {dist:.3f} m from the first joint, beyond the arm's reach of {c.reach:.3f} m",
            time.perf_counter() - t0,
        )
    M = pin.SE3(T[:3, :3].copy(), T[:3, 3].copy())
    att = _Attempt(c, M, o, limits=True)
    deadline = _Budget(o.time_limit_s, o.wall_factor)
    main_deadline = _Budget((0.75 if o.diagnose_limits else 1.0) * o.time_limit_s, o.wall_factor)
    iters = 0
    attempts = 0
    found: list[tuple[NDArray, float, float]] = []
    n_colliding = 0
    collide_q = None
    best = (np.inf, np.inf, None)
    while attempts <= o.restarts and (attempts == 0 or not main_deadline.over()):
        q0 = seed.copy() if (attempts == 0 and seed is not None) else robot.random_q(lazy.get())
        attempts += 1
        q, pe, re, it, ok = att.run(q0, main_deadline)
        iters += it
        if not ok:
            if pe + re < best[0] + best[1]:
                best = (pe, re, q)
            continue
        if o.check_collision and robot.in_collision(q):
            n_colliding += 1
            collide_q = q
            if o.max_colliding and n_colliding >= o.max_colliding and not found:
                break
            continue
        found.append((q, pe, re))
        if len(found) >= o.collect:
            break
    restarts_used = max(attempts - 1, 0)
    if found:
        if seed is not None:
            ref = seed
            cands = [(_nearest_equivalent(c, q, ref), pe, re) for q, pe, re in found]
            q, pe, re = min(cands, key=lambda s: float(np.abs(s[0] - ref).sum()))
        else:
            q, pe, re = found[0]
        return IKResult(
            True,
            q,
            pe,
            float(np.degrees(re)),
            iters,
            restarts_used,
            "ok",
            f"solved in {iters} iterations, {restarts_used} restarts",
            time.perf_counter() - t0,
        )
    if n_colliding:
        return IKResult(
            False,
            None,
            np.inf,
            np.inf,
            iters,
            restarts_used,
            "in_collision",
            f"{n_colliding} solution(s) found, all in collision (e.g. "
            f"{_collision_message(robot, collide_q)})",
            time.perf_counter() - t0,
        )
    # nothing within the limits: is there a solution outside them?
    if o.diagnose_limits:
        free = _Attempt(c, M, o, limits=False)
        while not deadline.over():
            q, pe, re, it, ok = free.run(robot.random_q(lazy.get()), deadline)
            iters += it
            if not ok:
                continue
            qw = _into_limits(c, q.copy()) if c.wrap.any() else q.copy()
            qw = np.where(c.wrap, qw, q)
            bad = robot.limit_violations(qw)
            if not bad:
                # a solution inside the limits that the projected descent missed: take it
                if o.check_collision and robot.in_collision(qw):
                    return IKResult(
                        False,
                        None,
                        np.inf,
                        np.inf,
                        iters,
                        restarts_used,
                        "in_collision",
                        f"solution found in collision ({_collision_message(robot, qw)})",
                        time.perf_counter() - t0,
                    )
                if seed is not None:
                    qw = _nearest_equivalent(c, qw, seed)
                return IKResult(
                    True,
                    qw,
                    pe,
                    float(np.degrees(re)),
                    iters,
                    restarts_used,
                    "ok",
                    "solved (unconstrained descent)",
                    time.perf_counter() - t0,
                )
            return IKResult(
                False,
                None,
                best[0],
                float(np.degrees(best[1])),
                iters,
                restarts_used,
                "joint_limits",
                "the pose is reachable only outside the joint limits: " + "; ".join(bad[:3]),
                time.perf_counter() - t0,
            )
    return IKResult(
        False,
        None,
        best[0],
        float(np.degrees(best[1])),
        iters,
        restarts_used,
        "no_convergence",
        f"no solution within {o.pos_tol_m * 1000:g} mm / "
        f"{o.rot_tol_deg:g} deg after {attempts} attempts ({time.perf_counter() - t0:.3f} s); "
        f"best {best[0] * 1000:.2f} mm / {np.degrees(best[1]):.3f} deg",
        time.perf_counter() - t0,
    )


def solve_ik_local(
    robot: Robot,
    T_base_target: ArrayLike,
    q_seed: ArrayLike,
    options: IKOptions | None = None,
) -> tuple[NDArray[np.float64] | None, float, float]:
    """One descent from ``q_seed``, no restart, no collision check: for following a path.

    Used for Cartesian lines, where each waypoint is solved from the previous one so the path stays on
    one IK branch; about 5x cheaper per call than :func:`solve_ik` (no result object, no random
    source, no limit diagnosis).

    Returns
    -------
    (q or None, pos_err_m, rot_err_deg)
        ``q`` within the limits and the tolerances, or None (errors of the last iterate).
    """
    o = options or IKOptions()
    T = _check_target(T_base_target)
    c = _chain(robot)
    q0 = _into_limits(c, robot.check_q(q_seed).copy())
    M = pin.SE3(T[:3, :3].copy(), T[:3, 3].copy())
    q, pe, re, _, ok = _Attempt(c, M, o, limits=True).run(q0, _Budget(o.time_limit_s, o.wall_factor))
    if not ok:
        return None, pe, float(np.degrees(re))
    return _nearest_equivalent(c, q, q0), pe, float(np.degrees(re))


def solve_ik_all(
    robot: Robot,
    T_base_target: ArrayLike,
    options: IKOptions | None = None,
    n_max: int = 16,
    rng: np.random.Generator | None = None,
    *,
    time_s: float | None = None,
    q_ref: ArrayLike | None = None,
    min_dist_rad: float = 1e-2,
) -> list[NDArray[np.float64]]:
    """Distinct solutions for one pose, from random restarts (for ``--all`` and grasp ranking).

    Parameters
    ----------
    n_max : int
        Stop after this many distinct solutions.
    time_s : float, optional
        Time budget (CPU seconds, wall-clock backstop as for ``time_limit_s``); default
        ``max(4 * options.time_limit_s, 0.2)``.
    q_ref : array-like, shape (nq,), optional
        Full-turn joints of each solution are shifted by 2*pi to the copy nearest ``q_ref`` (default:
        the middle of the limits); copies that differ by full turns count as one solution.
    min_dist_rad : float
        Two solutions are the same when no joint differs by more than this.

    Returns
    -------
    list of ndarray, shape (nq,)
        Collision-free (per ``options.check_collision``) solutions within the limits, sorted by the
        distance to ``q_ref``.
    """
    o = options or IKOptions()
    T = _check_target(T_base_target)
    c = _chain(robot)
    rng = rng if rng is not None else np.random.default_rng(0)
    ref = (c.lo + c.hi) / 2 if q_ref is None else robot.check_q(q_ref)
    budget = max(4 * o.time_limit_s, 0.2) if time_s is None else float(time_s)
    if float(np.linalg.norm(T[:3, 3] - c.center)) > c.reach + o.pos_tol_m:
        return []
    M = pin.SE3(T[:3, :3].copy(), T[:3, 3].copy())
    att = _Attempt(c, M, o, limits=True)
    deadline = _Budget(budget, o.wall_factor)
    sols: list[NDArray] = []
    while len(sols) < n_max and not deadline.over():
        q, _, _, _, ok = att.run(robot.random_q(rng), deadline)
        if not ok:
            continue
        q = _nearest_equivalent(c, q, ref)
        if any(_same(c, q, s, min_dist_rad) for s in sols):
            continue
        if o.check_collision and robot.in_collision(q):
            continue
        sols.append(q)
    sols.sort(key=lambda s: float(np.abs(s - ref).sum()))
    return sols


def _same(c: _Chain, a: NDArray, b: NDArray, tol: float) -> bool:
    d = a - b
    d = np.where(c.wrap, (d + np.pi) % _TWO_PI - np.pi, d)
    return bool(np.abs(d).max() < tol)
