"""Joint-space path planning with OMPL: planners, simplification and the final dense check.

``plan_joint_path`` plans one start-goal query for any robot and collision world (a workcell, or a
robot with its obstacles added), simplifies the path and re-validates it densely (largest joint step
``final_step_rad``, 0.5 deg by default) before calling it valid. ``check_path`` is an independent
dense check that uses only ``Robot.in_collision`` (no sphere model, no OMPL).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from pickplace.errors import InputError
from pickplace.planning.collision import CollisionChecker, interpolate_edge
from pickplace.planning.postprocess import path_length
from pickplace.planning.space import from_state, make_space_information, to_state
from pickplace.robot import Robot

if TYPE_CHECKING:
    from pickplace.workcell import Workcell

__all__ = [
    "DEFAULT_RANGE_RAD",
    "PlannerOptions",
    "PlanResult",
    "PLANNERS",
    "SIMPLIFIERS",
    "OPTIMIZING",
    "plan_joint_path",
    "check_path",
    "make_planner",
    "InterleavedPlanner",
    "seed_ompl",
    "FINAL_STEP_RAD",
]

FINAL_STEP_RAD = float(np.radians(0.5))
# Extension range of the tree planners. OMPL's own default, 0.2 x the space's extent (3.1 rad for a
# 6-joint arm with +-pi limits), grows long edges that clutter refuses: on 20 MotionBenchMaker
# problems per set (RRT-Connect, 2 s) 0.5 rad solved bookshelf_small UR5 18/20 vs 14/20 and Panda
# 20/20 vs 15/20, table_pick UR5 in 57 vs 172 ms median; 1.0 rad was faster on box but solved less.
DEFAULT_RANGE_RAD = 0.5

PLANNERS = {
    "prm": og.PRM,
    "prmstar": og.PRMstar,
    "rrt": og.RRT,
    "rrtconnect": og.RRTConnect,
    "rrtstar": og.RRTstar,
    "bitstar": og.BITstar,
    "kpiece1": og.KPIECE1,
    "bkpiece1": og.BKPIECE1,
    "lbkpiece1": og.LBKPIECE1,
    "fmt": og.FMT,
    "bfmt": og.BFMT,
    "aorrtc": og.AORRTC,
    "informedrrtstar": og.InformedRRTstar,
    "sorrtstar": og.SORRTstar,
}
# asymptotically optimal planners: given a path-length objective, they use their whole time budget
OPTIMIZING = {"prmstar", "rrtstar", "bitstar", "fmt", "bfmt", "aorrtc", "informedrrtstar", "sorrtstar"}

SIMPLIFIERS = ("shortcut", "ompl")

_SEEDED: list[int] = []


def seed_ompl(seed: int | None) -> None:
    """Seed OMPL's RNG. OMPL honours this only before its first random number in the process, so a
    run is reproducible per seed in a fresh process; later calls are ignored (with no warning).
    """
    if seed is None or _SEEDED:
        return
    ou.RNG.setSeed(int(seed) & 0x7FFFFFFF or 1)
    _SEEDED.append(int(seed))


@dataclass(frozen=True)
class PlannerOptions:
    """Settings of one planning query.

    planner : one of :data:`PLANNERS` (lower case); the default ``auto`` is RRT-Connect and LBKPIECE1
        taking turns (:class:`InterleavedPlanner`).
    time_s : planning time limit (optimizing planners use all of it).
    resolution_rad : largest joint step between the states an edge check samples where the
        conservative sphere sweep test cannot clear it.
    simplify : shorten the path after a solution.
    simplify_time_s : the time limit of OMPL's PathSimplifier (``simplifier="ompl"``).
    simplifier : ``"shortcut"`` (:func:`~pickplace.planning.postprocess.simplify_path`: vertex
        reduction and random shortcuts with our own edge checks, a bounded number of them) or
        ``"ompl"`` (OMPL's PathSimplifier: shortcutting, B-spline smoothing, until its time limit).
    final_step_rad : largest joint step of the final dense re-validation (<= 0.5 deg).
    seed : OMPL RNG seed (see :func:`seed_ompl`).
    use_spheres : False checks every state exactly (the slow, plain path; for comparisons).
    range_rad : planner's extension range (RRT family), rad; None = OMPL's default (0.2 x the
        space extent). See :data:`DEFAULT_RANGE_RAD`.
    """

    planner: str = "auto"
    time_s: float = 2.0
    resolution_rad: float = FINAL_STEP_RAD
    simplify: bool = True
    simplify_time_s: float = 0.1
    simplifier: str = "shortcut"
    final_step_rad: float = FINAL_STEP_RAD
    seed: int | None = None
    use_spheres: bool = True
    range_rad: float | None = DEFAULT_RANGE_RAD

    def __post_init__(self) -> None:
        if self.range_rad is not None and not self.range_rad > 0:
            raise InputError(f"`range_rad`: must be positive (or omitted), got {self.range_rad}")
        if self.planner.lower() not in PLANNERS:
            raise InputError(f"`planner`: unknown planner '{self.planner}' (one of {', '.join(PLANNERS)})")
        if not self.time_s > 0:
            raise InputError(f"`time_s`: must be positive, got {self.time_s}")
        if self.simplifier not in SIMPLIFIERS:
            raise InputError(f"`simplifier`: one of {', '.join(SIMPLIFIERS)}, got '{self.simplifier}'")
        if not 0 < self.final_step_rad <= FINAL_STEP_RAD + 1e-12:
            raise InputError("final_step_rad must be in (0, 0.5 deg]")


@dataclass(frozen=True)
class PlanResult:
    """One planning query's outcome. ``waypoints`` (M, nq) rad; ``valid`` only after the dense check."""

    solved: bool
    valid: bool
    waypoints: NDArray[np.float64]
    planner: str
    plan_s: float
    simplify_s: float
    length_rad: float
    states_before_simplify: int
    collision_checks: int
    message: str = ""
    check_s: float = 0.0
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """The result as plain data; ``waypoints`` (M, nq) as nested lists, ``extra`` merged in."""
        return {
            "solved": self.solved,
            "valid": self.valid,
            "planner": self.planner,
            "plan_s": self.plan_s,
            "simplify_s": self.simplify_s,
            "check_s": self.check_s,
            "length_rad": self.length_rad,
            "states_before_simplify": self.states_before_simplify,
            "states": int(len(self.waypoints)),
            "collision_checks": self.collision_checks,
            "message": self.message,
            "waypoints": self.waypoints.tolist(),
            **self.extra,
        }


def check_path(robot: Robot, waypoints: ArrayLike, max_step_rad: float = FINAL_STEP_RAD) -> tuple[bool, int]:
    """Independent dense check of a path with the robot's own exact collision check.

    Every segment is interpolated so that no joint moves more than ``max_step_rad`` between two
    checked states; states outside the joint limits count as bad.

    Returns
    -------
    ok : bool
    first_bad_index : int
        Index of the first waypoint segment (``i`` for segment ``i -> i+1``) holding a bad state,
        or -1 when the path is valid.
    """
    W = np.atleast_2d(np.asarray(waypoints, float))
    if len(W) == 0:
        return False, 0
    if len(W) == 1:
        return (robot.is_collision_free(W[0]), -1 if robot.is_collision_free(W[0]) else 0)
    for i in range(len(W) - 1):
        for q in interpolate_edge(W[i], W[i + 1], max_step_rad):
            if not robot.is_collision_free(q):
                return False, i
    return True, -1


def make_planner(
    name: str,
    si: ob.SpaceInformation,
    range_rad: float | None = None,
    checker: CollisionChecker | None = None,
):
    """An OMPL planner by our lower-case name (``auto``: an :class:`InterleavedPlanner`, its turns
    counted in the states ``checker`` examines when one is given, else in time).
    """
    name = name.lower()
    if name not in PLANNERS:
        raise InputError(f"`planner`: unknown planner '{name}' (one of {', '.join(PLANNERS)})")
    cls = PLANNERS[name]
    p = cls(si, checker) if cls is InterleavedPlanner else cls(si)
    if range_rad is not None and hasattr(p, "setRange"):
        p.setRange(float(range_rad))
    return p


_CHATTY = (ou.LogLevel.LOG_DEV2, ou.LogLevel.LOG_DEV1, ou.LogLevel.LOG_DEBUG, ou.LogLevel.LOG_INFO)


class InterleavedPlanner:
    """The ``auto`` planner: RRT-Connect and LBKPIECE1 taking turns on one core, first answer wins.

    RRT-Connect is the fastest of OMPL's planners on open problems and LBKPIECE1 (lazy bidirectional
    KPIECE) on narrow passages: on our narrow sets (``bench narrow``: a hand inside a box open on one
    side, through a slot, under a shelf) RRT-Connect can need seconds where LBKPIECE1 needs tens of
    milliseconds, and on open MotionBenchMaker problems RRT-Connect is 1.5-3x faster. Each member keeps
    its own trees between turns (an OMPL planner continues where its last ``solve`` stopped), so the
    pair costs at most about twice the better member's work plus the doubling below, and nothing when
    RRT-Connect answers in its first turn. A turn is counted in the states the checker examined (single
    states and the samples of edges, what the time of a check goes to) when the planner was given the
    checker, so a seeded run takes the same turns on any machine; without one, a turn is time. The
    first turn is :attr:`FIRST_TURN_STATES` states (a few milliseconds) and turns double every round.
    ``solved_by`` names the member that answered.

    It offers the part of OMPL's planner interface that :func:`plan_joint_path` and the benchmarks use:
    ``setRange``, ``setProblemDefinition``, ``getProblemDefinition``, ``setup``, ``solve(seconds)``,
    ``clear`` and ``getName``.
    """

    MEMBERS: tuple[str, ...] = ("rrtconnect", "lbkpiece1")
    FIRST_TURN_STATES = 1000
    _SECONDS_PER_STATE = 5e-6  # a turn's length in time when there is no checker to count in

    def __init__(self, si: ob.SpaceInformation, checker: CollisionChecker | None = None) -> None:
        self.checker = checker
        self.members = [PLANNERS[m](si) for m in self.MEMBERS]
        self.pdef: ob.ProblemDefinition | None = None
        self._pdefs: list[ob.ProblemDefinition] = []
        self.solved_by = ""

    def getName(self) -> str:  # noqa: N802 (OMPL's name)
        """``auto``."""
        return "auto"

    def setRange(self, range_rad: float) -> None:  # noqa: N802
        """Every member's extension range, rad."""
        for m in self.members:
            m.setRange(float(range_rad))

    def setProblemDefinition(self, pdef: ob.ProblemDefinition) -> None:  # noqa: N802
        """The query; each member plans on its own copy, and an exact answer is copied into ``pdef``."""
        self.pdef = pdef
        self._pdefs = [pdef.clone() for _ in self.members]  # a member's approximate answers stay its own
        for m, d in zip(self.members, self._pdefs, strict=True):
            m.setProblemDefinition(d)

    def getProblemDefinition(self) -> ob.ProblemDefinition | None:  # noqa: N802
        """The query given to :meth:`setProblemDefinition`."""
        return self.pdef

    def setup(self) -> None:
        """Every member's OMPL set-up."""
        for m in self.members:
            m.setup()

    def clear(self) -> None:
        """Every member's trees dropped: the next :meth:`solve` starts afresh."""
        for m in self.members:
            m.clear()
        self.solved_by = ""

    def _work(self) -> float:
        if self.checker is not None:
            return float(self.checker.stats.states + self.checker.stats.edge_states)
        return time.perf_counter() / self._SECONDS_PER_STATE

    def solve(self, time_s: float):
        """Turns until a member finds an exact solution (copied into our problem definition), the
        time is up, or a round in which no member did any work (each gave up). Returns the last
        member's OMPL status.
        """
        if self.pdef is None:
            raise RuntimeError("InterleavedPlanner.solve before setProblemDefinition")
        level = ou.getLogLevel()
        if level in _CHATTY:  # OMPL's info lines ("Starting planning with ...") would repeat every turn
            ou.setLogLevel(ou.LogLevel.LOG_WARN)
        try:
            return self._turns(float(time_s))
        finally:
            ou.setLogLevel(level)

    def _turns(self, time_s: float):
        deadline = time.perf_counter() + time_s
        turn, status = float(self.FIRST_TURN_STATES), None
        while True:
            worked = False
            for name, m, d in zip(self.MEMBERS, self.members, self._pdefs, strict=True):
                if time.perf_counter() >= deadline:
                    return status
                w0 = self._work()

                def done(cap: float = w0 + turn) -> bool:
                    return self._work() >= cap or time.perf_counter() >= deadline

                status = m.solve(ob.PlannerTerminationCondition(done))
                if d.hasExactSolution():
                    self.pdef.addSolutionPath(d.getSolutionPath(), False, 0.0, name)
                    self.solved_by = name
                    return status
                worked = worked or self._work() > w0
            if not worked:
                return status
            turn *= 2


PLANNERS["auto"] = InterleavedPlanner


def _robot_of(obj: Robot | Workcell) -> Robot:
    return obj if isinstance(obj, Robot) else obj.robot


def _endpoint_problem(robot: Robot, checker: CollisionChecker, q: NDArray, what: str) -> str:
    bad = robot.limit_violations(q)
    if bad:
        return f"{what} outside the joint limits: {'; '.join(bad)}"
    if checker.in_collision_exact(q):
        pairs = robot.colliding_pairs(q)
        return f"{what} in collision: " + ", ".join(f"{a}-{b}" for a, b in pairs[:4])
    return ""


def plan_joint_path(
    workcell_or_robot,
    q_start: ArrayLike,
    q_goal: ArrayLike,
    options: PlannerOptions | None = None,
    checker: CollisionChecker | None = None,
) -> PlanResult:
    """Plan a collision-free joint path from ``q_start`` to ``q_goal``.

    Parameters
    ----------
    workcell_or_robot : Workcell or Robot
        The collision world is the robot's current collision model (obstacles, attached objects).
    q_start, q_goal : array-like, shape (nq,)
    options : PlannerOptions
    checker : CollisionChecker, optional
        Reuse a checker built for this robot and world (building one costs a little).

    Returns
    -------
    PlanResult
        ``solved`` when OMPL found an exact solution; ``valid`` when the returned path also passed
        the dense final check. Endpoints in collision or outside the limits give ``solved=False``
        and a message saying which.
    """
    opt = options or PlannerOptions()
    robot = _robot_of(workcell_or_robot)
    q_start, q_goal = robot.check_q(q_start), robot.check_q(q_goal)
    checker = checker or CollisionChecker(robot, use_spheres=opt.use_spheres)
    checker.use_spheres = opt.use_spheres
    name = opt.planner.lower()
    empty = np.zeros((0, robot.nq))
    for q, what in ((q_start, "start"), (q_goal, "goal")):
        msg = _endpoint_problem(robot, checker, q, what)
        if msg:
            return PlanResult(False, False, empty, name, 0.0, 0.0, 0.0, 0, 0, msg)
    seed_ompl(opt.seed)
    checker.prepare()  # the compiled kernels' one-time load is not the plan's time
    checks0 = checker.stats.states
    # a direct edge needs no planner (its check counts in the plan's time either way)
    t0 = time.perf_counter()
    if checker.edge_free(q_start, q_goal, opt.resolution_rad):
        W = np.vstack([q_start, q_goal])
        plan_s = time.perf_counter() - t0
        return _finish(checker, W, name, plan_s, 0.0, 2, checks0, opt, "direct edge")
    direct_s = time.perf_counter() - t0
    space, si = make_space_information(robot, checker, opt.resolution_rad)
    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(to_state(si, q_start), to_state(si, q_goal))
    if name in OPTIMIZING:
        pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    planner = make_planner(name, si, opt.range_rad, checker)
    planner.setProblemDefinition(pdef)
    planner.setup()
    t0 = time.perf_counter()
    status = planner.solve(float(opt.time_s))
    plan_s = time.perf_counter() - t0 + direct_s
    exact = (
        pdef.hasExactSolution() if hasattr(pdef, "hasExactSolution") else (str(status) == "Exact solution")
    )
    if not exact:
        return PlanResult(
            False,
            False,
            empty,
            name,
            plan_s,
            0.0,
            0.0,
            0,
            checker.stats.states - checks0,
            f"no solution in {opt.time_s:g} s ({status})",
        )
    path = pdef.getSolutionPath()
    solved_by = f"solved by {planner.solved_by}" if isinstance(planner, InterleavedPlanner) else ""
    n_before = path.getStateCount()
    W_raw = np.array([from_state(s, robot.nq) for s in path.getStates()])
    W_raw[0], W_raw[-1] = q_start, q_goal
    simplify_s = 0.0
    if opt.simplify and n_before > 2 and opt.simplifier == "shortcut":
        from pickplace.planning.postprocess import simplify_path

        t1 = time.perf_counter()
        W = simplify_path(checker, W_raw, opt.resolution_rad, _shortcut_rng(opt.seed))
        simplify_s = time.perf_counter() - t1
        return _finish(checker, W, name, plan_s, simplify_s, n_before, checks0, opt, solved_by)
    if opt.simplify and n_before > 2:
        t1 = time.perf_counter()
        og.PathSimplifier(si).simplify(path, float(opt.simplify_time_s), False)
        simplify_s = time.perf_counter() - t1
    W = np.array([from_state(s, robot.nq) for s in path.getStates()])
    W[0], W[-1] = q_start, q_goal
    res = _finish(checker, W, name, plan_s, simplify_s, n_before, checks0, opt, solved_by)
    if res.valid or len(W) == len(W_raw) and np.array_equal(W, W_raw):
        return res
    # OMPL's simplifier produced an edge our validator never saw (seen on MBM: an OMPL-internal
    # check that bypasses the Python validator). The planner's own path consists of validated
    # edges: shortcut it with our own checks instead
    from pickplace.planning.postprocess import shortcut_path

    t1 = time.perf_counter()
    W2 = shortcut_path(checker, W_raw, opt.resolution_rad, 30, np.random.default_rng(opt.seed or 0))
    raw = _finish(
        checker,
        W2,
        name,
        plan_s,
        simplify_s + time.perf_counter() - t1,
        n_before,
        checks0,
        opt,
        f"OMPL-simplified path failed the dense check ({res.message}); "
        "re-simplified with our own edge checks",
    )
    return raw if raw.valid else res


def _shortcut_rng(seed: int | None) -> np.random.Generator:
    """The shortcuts' random source: from ``seed``, else from OMPL's RNG (so a run seeded through
    :func:`seed_ompl` or ``ou.RNG.setSeed`` stays reproducible).
    """
    if seed is not None:
        return np.random.default_rng(seed)
    return np.random.default_rng(ou.RNG().uniformInt(0, 2**31 - 2))


def _finish(
    checker: CollisionChecker,
    W: NDArray,
    name: str,
    plan_s: float,
    simplify_s: float,
    n_before: int,
    checks0: int,
    opt: PlannerOptions,
    note: str,
) -> PlanResult:
    t = time.perf_counter()
    robot = checker.robot
    ok, bad = checker.path_free(W, opt.final_step_rad)
    ok = ok and all(robot.within_limits(q) for q in W)
    check_s = time.perf_counter() - t
    msg = note if ok else f"the path failed the dense final check at segment {bad}"
    return PlanResult(
        True,
        ok,
        W,
        name,
        plan_s,
        simplify_s,
        path_length(W),
        n_before,
        checker.stats.states - checks0,
        msg,
        check_s,
    )
