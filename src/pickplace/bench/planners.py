"""``bench planners``: PRM vs RRT on one workcell, the classic study with our planners.

Per run and planner: *construct*, then answer queries. Roadmap planners (PRM, PRMstar) build a roadmap
for a fixed time (``construct='time'``) or until it answers query 0 (``construct='first'``) and answer
queries 0..K on that roadmap; tree planners (RRT family) solve every query from scratch, so their
construction is the solve of query 0. The queries are random collision-free start/goal pairs of the
workcell whose straight joint-space line is blocked (a free line is answered without any planner),
drawn once from the seed and the same for every planner, plus home -> a pre-grasp pose above the table
when inverse kinematics finds one.

The PRM is OMPL's own ``PRM``/``PRMstar`` kept in memory between queries (``clearQuery`` + new start
and goal + ``solve``, with a cost threshold of infinity so a query returns at its first path), on the
space, validity checker and edge validator of :mod:`pickplace.planning`. ``roadmap`` is pickplace's
own stored PRM graph (:func:`pickplace.planning.roadmap.build_roadmap` for ``time_s``, then
``Roadmap.query``: connect to the nearest milestones, A*, shortcut), the one ``pickplace plan
--roadmap`` uses; it does not grow during queries. Tree planners go through
:func:`pickplace.planning.planners.plan_joint_path`.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from pickplace.bench.parallel import task_seed, worker_state
from pickplace.bench.records import SKIPPED, QueryRun
from pickplace.bench.summary import is_roadmap_planner
from pickplace.errors import InputError
from pickplace.planning.planners import DEFAULT_RANGE_RAD

if TYPE_CHECKING:
    from pickplace.planning.collision import CollisionChecker
    from pickplace.workcell import Workcell

__all__ = [
    "PlannersBenchOptions",
    "QueryPair",
    "PlannersBenchResult",
    "make_queries",
    "run_planners_bench",
]

_STEP = math.radians(0.5)


@dataclass(frozen=True)
class PlannersBenchOptions:
    """Settings of ``bench planners``.

    time_s : PRM construction time (``construct='time'``) and the time limit of every other solve.
    queries : K, the further queries per run after query 0.
    construct : ``'time'`` (roadmap built for ``time_s``) or ``'first'`` (until query 0 is answered).
    query_time_s : limit of one query on the roadmap (default ``time_s``).
    resolution_rad : joint step of edge validation.
    simplify, simplifier, simplify_time_s : path simplification after each solve, ``"shortcut"``
        (:func:`pickplace.planning.postprocess.simplify_path`) or ``"ompl"`` (OMPL's PathSimplifier
        for ``simplify_time_s``), the same for every planner.
    pairs : size of the pool of random query pairs (default: one per query, at most 50; run ``i``
        uses pairs ``i*(K+1) .. i*(K+1)+K`` of the pool, cyclically).
    range_rad : extension range of the tree planners, rad (None: OMPL's default, 0.2 x the space
        extent).
    executor, address : where the runs go (:func:`pickplace.bench.parallel.map_tasks`): ``local``
        processes, or ``dask`` (the scheduler at ``address``, or a local cluster of ``jobs`` workers).
    """

    planners: tuple[str, ...] = ("prm", "prmstar", "rrt", "rrtconnect")
    runs: int = 100
    time_s: float = 1.0
    queries: int = 3
    seed: int = 0
    jobs: int = 1
    construct: str = "time"
    query_time_s: float | None = None
    resolution_rad: float = _STEP
    simplify: bool = True
    simplify_time_s: float = 0.5
    simplifier: str = "shortcut"
    pairs: int | None = None
    home_query: bool = True
    range_rad: float | None = DEFAULT_RANGE_RAD
    executor: str = "local"
    address: str | None = None

    def __post_init__(self) -> None:
        from pickplace.planning.planners import PLANNERS, SIMPLIFIERS

        if self.simplifier not in SIMPLIFIERS:
            raise InputError(f"`simplifier`: one of {', '.join(SIMPLIFIERS)}, got '{self.simplifier}'")
        for p in self.planners:
            if p not in PLANNERS and p != "roadmap":
                raise InputError(f"`planners`: unknown planner '{p}' (one of roadmap, {', '.join(PLANNERS)})")
        if not self.planners:
            raise InputError("`planners`: give at least one planner")
        if self.runs < 1 or self.queries < 0 or self.jobs < 1:
            raise InputError("`runs` and `jobs` must be >= 1, `queries` >= 0")
        if not self.time_s > 0:
            raise InputError(f"`time_s`: must be positive, got {self.time_s}")
        if self.construct not in ("time", "first"):
            raise InputError(f"`construct`: 'time' or 'first', got '{self.construct}'")

    def to_dict(self) -> dict[str, Any]:
        """The options as a plain dict (for ``summary.json``)."""
        return asdict(self)


@dataclass(frozen=True)
class QueryPair:
    """A start/goal query; ``direct_free``: the straight line is collision-free."""

    label: str
    start: NDArray[np.float64]
    goal: NDArray[np.float64]
    direct_free: bool

    def to_dict(self) -> dict[str, Any]:
        """The query as plain data (``queries.json``): label, start and goal (nq,) as lists, direct_free."""
        return {
            "label": self.label,
            "start": self.start.tolist(),
            "goal": self.goal.tolist(),
            "direct_free": self.direct_free,
        }


@dataclass(frozen=True)
class PlannersBenchResult:
    """All records of a ``bench planners`` run, the queries and the settings."""

    runs: list[QueryRun]
    queries: list[QueryPair]
    options: PlannersBenchOptions
    workcell: str
    workcell_hash: str
    total_s: float
    extra: dict[str, Any] = field(default_factory=dict)


def _pick_pose_query(wc: Workcell, checker: CollisionChecker, rng: np.random.Generator) -> QueryPair | None:
    """Query home -> a top-down pre-grasp 10 cm above the middle of the table region, when IK finds one."""
    if wc.table is None:
        return None
    try:
        from pickplace.ik import solve_ik
    except ImportError:
        return None
    t = wc.table
    x, y = (t.x_range[0] + t.x_range[1]) / 2, (t.y_range[0] + t.y_range[1]) / 2
    T = np.eye(4)
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])  # tool z pointing down
    T[:3, 3] = [x, y, t.z_top + 0.10]
    try:
        res = solve_ik(wc.robot, T, q_seed=wc.home)
    except Exception:  # no IK here is not an error of the benchmark: the query is left out
        return None
    q = getattr(res, "q", None)
    if q is None or not getattr(res, "success", getattr(res, "ok", True)):
        return None
    q = np.asarray(q, float)
    if not wc.robot.within_limits(q) or checker.in_collision_exact(q) or checker.in_collision_exact(wc.home):
        return None
    return QueryPair("home->pregrasp", wc.home.copy(), q, bool(checker.edge_free(wc.home, q, _STEP)))


def make_queries(
    wc: Workcell,
    n: int,
    seed: int,
    checker: CollisionChecker | None = None,
    home_query: bool = True,
    max_tries: int = 200000,
    stats: dict | None = None,
) -> list[QueryPair]:
    """``n`` query pairs of a workcell, the same for a given seed.

    Random configurations inside the limits and collision-free (exact check), paired so that the
    straight joint-space line between them is in collision; the first pair is home -> a pre-grasp
    pose when ``home_query`` and IK finds one. ``stats`` (a dict) receives ``pairs_tried`` and
    ``pairs_blocked``: how often a random free pair needs a planner at all.
    """
    from pickplace.planning.collision import CollisionChecker

    checker = checker or CollisionChecker(wc.robot)
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 7919]))
    out: list[QueryPair] = []
    if home_query:
        hq = _pick_pose_query(wc, checker, rng)
        if hq is not None:
            out.append(hq)
    r = wc.robot
    tries = 0

    def free() -> NDArray[np.float64]:
        nonlocal tries
        while tries < max_tries:
            tries += 1
            q = r.random_q(rng)
            if not checker.in_collision_exact(q):
                return q
        raise InputError(
            f"workcell {wc.name}: found no collision-free configuration in {max_tries} "
            "random samples — check the limits and obstacles"
        )

    tried = blocked = 0
    while len(out) < n:
        a, b = free(), free()
        tried += 1
        if not checker.edge_free(a, b, _STEP):
            blocked += 1
            out.append(QueryPair(f"random{len(out)}", a, b, False))
    if stats is not None:
        stats.update(pairs_tried=tried, pairs_blocked=blocked)
    return out[:n]


# ------------------------------------------------------------------------------------ workers
def _init_worker(workcell_path: str | None, workcell_name: str | None) -> dict[str, Any]:
    from ompl import util as ou

    from pickplace.planning.collision import CollisionChecker
    from pickplace.workcell import load_workcell

    ou.setLogLevel(ou.LogLevel.LOG_NONE)  # OMPL prints per solve; re-seeding logs a spurious error
    wc = load_workcell(workcell_path or workcell_name)
    checker = CollisionChecker(wc.robot)
    checker.prepare()  # the kernels' one-time load: here, not inside the first run's timed construction
    return {"wc": wc, "checker": checker}


def _seed(seed: int) -> None:
    # OMPL re-seeds its seed generator on every call (it logs an error after the first random number,
    # but the planners allocated afterwards do get deterministic seeds: measured with OMPL 2.0.1)
    from ompl import util as ou

    ou.RNG.setSeed(int(seed))


def _skipped_row(task: dict[str, Any], query: int, why: str) -> QueryRun:
    nan = math.nan
    why = " ".join(str(why).split())  # one line: the row, summary.md and stderr say it
    return QueryRun(
        task["planner"],
        task["run"],
        query,
        task["seed"],
        nan,
        nan,
        nan,
        False,
        False,
        -1,
        -1,
        nan,
        -1,
        -1,
        -1,
        SKIPPED + why,
    )


def _task_failed(task: dict[str, Any], e: Exception) -> list[QueryRun]:
    """The rows of a task that raised (``map_tasks``' ``on_error``, run in the worker): every query of
    it skipped with the reason; the benchmark goes on.
    """
    why = f"{type(e).__name__}: {e}" if not isinstance(e, InputError) else str(e)
    return [_skipped_row(task, j, why) for j in range(len(task["pairs"]))]


def _bad_query(p: QueryPair) -> str | None:
    """Why a query cannot be asked (its start or goal outside the limits or in collision), or None."""
    st = worker_state()
    robot, checker = st["wc"].robot, st["checker"]
    for q, what in ((p.start, "start"), (p.goal, "goal")):
        bad = robot.limit_violations(q)
        if bad:
            return f"query {p.label}: the {what} is outside the joint limits: {bad[0]}"
        if checker.in_collision_exact(np.asarray(q, float)):
            return f"query {p.label}: the {what} is in collision"
    return None


def _roadmap_run(task: dict[str, Any]) -> list[QueryRun]:
    from ompl import base as ob
    from ompl import geometric as og

    from pickplace.planning.postprocess import path_length
    from pickplace.planning.space import from_state, make_space_information, to_state

    st = worker_state()
    wc, checker = st["wc"], st["checker"]
    robot = wc.robot
    opt: PlannersBenchOptions = task["options"]
    name, run, seed = task["planner"], task["run"], task["seed"]
    pairs: list[QueryPair] = task["pairs"]
    qtime = opt.query_time_s or opt.time_s
    _seed(seed)
    _, si = make_space_information(robot, checker, opt.resolution_rad)
    planner = {"prm": og.PRM, "prmstar": og.PRMstar}[name](si)

    def pdef_for(p: QueryPair):
        pdef = ob.ProblemDefinition(si)
        pdef.setStartAndGoalStates(to_state(si, p.start), to_state(si, p.goal))
        obj = ob.PathLengthOptimizationObjective(si)
        obj.setCostThreshold(obj.infiniteCost())  # any path satisfies: return at the first one
        pdef.setOptimizationObjective(obj)
        return pdef

    bad = [_bad_query(p) for p in pairs]
    if opt.construct == "first" and bad[0]:
        raise InputError(bad[0])  # the construction answers query 0: the whole run is skipped
    planner.setProblemDefinition(pdef_for(pairs[0]))
    planner.setup()
    construct_s, construct_checks = math.nan, -1
    if opt.construct == "time":
        c0 = checker.stats.states
        t0 = time.perf_counter()
        planner.constructRoadmap(ob.timedPlannerTerminationCondition(float(opt.time_s)))
        construct_s = time.perf_counter() - t0
        construct_checks = checker.stats.states - c0
    rows = []
    milestones = int(planner.milestoneCount()) if opt.construct == "time" else -1
    for j, p in enumerate(pairs):
        if bad[j]:
            rows.append(_skipped_row(task, j, bad[j]))
            continue
        if j > 0 or opt.construct == "time":
            planner.clearQuery()
            pdef = pdef_for(p)
            planner.setProblemDefinition(pdef)
        else:
            pdef = planner.getProblemDefinition()
        c0 = checker.stats.states
        t0 = time.perf_counter()
        planner.solve(
            ob.timedPlannerTerminationCondition(
                float(opt.time_s if j == 0 and opt.construct == "first" else qtime)
            )
        )
        query_s = time.perf_counter() - t0
        checks = checker.stats.states - c0
        if j == 0 and opt.construct == "first":
            construct_s, construct_checks = query_s, checks
            milestones = int(planner.milestoneCount())
        solved = bool(pdef.hasExactSolution())
        rows.append(
            _finish_path(
                name,
                run,
                j,
                seed,
                construct_s,
                query_s,
                solved,
                pdef,
                si,
                checker,
                opt,
                checks,
                construct_checks,
                milestones,
                from_state,
                path_length,
            )
        )
    if opt.construct == "time":
        rows = [r if r.message.startswith(SKIPPED) else _with_construct(r, construct_s) for r in rows]
    return rows


def _with_construct(r: QueryRun, construct_s: float) -> QueryRun:
    d = r.to_dict()
    d["construct_s"] = construct_s
    return QueryRun(**d)


def _finish_path(
    name,
    run,
    j,
    seed,
    construct_s,
    query_s,
    solved,
    pdef,
    si,
    checker: CollisionChecker,
    opt,
    checks,
    construct_checks,
    milestones,
    from_state,
    path_length,
) -> QueryRun:
    from ompl import geometric as og

    if not solved:
        return QueryRun(
            name,
            run,
            j,
            seed,
            construct_s,
            query_s,
            math.nan,
            False,
            False,
            -1,
            -1,
            math.nan,
            checks,
            construct_checks,
            milestones,
            "no solution",
        )
    path = pdef.getSolutionPath()
    n_before = int(path.getStateCount())
    simplify_s = 0.0
    n = checker.robot.nq
    if opt.simplify and n_before > 2 and opt.simplifier == "shortcut":
        from pickplace.planning.planners import _shortcut_rng
        from pickplace.planning.postprocess import simplify_path

        W = np.array([from_state(s, n) for s in path.getStates()])
        t1 = time.perf_counter()
        W = simplify_path(checker, W, opt.resolution_rad, _shortcut_rng(None))
        simplify_s = time.perf_counter() - t1
    else:
        if opt.simplify and n_before > 2:
            t1 = time.perf_counter()
            og.PathSimplifier(si).simplify(path, float(opt.simplify_time_s))
            simplify_s = time.perf_counter() - t1
        W = np.array([from_state(s, n) for s in path.getStates()])
    ok, _ = checker.path_free(W, _STEP)
    ok = bool(ok and all(checker.robot.within_limits(q) for q in W))
    return QueryRun(
        name,
        run,
        j,
        seed,
        construct_s,
        query_s,
        simplify_s,
        True,
        ok,
        n_before,
        len(W),
        path_length(W),
        checks,
        construct_checks,
        milestones,
        "" if ok else "failed the dense final check",
    )


def _tree_run(task: dict[str, Any]) -> list[QueryRun]:
    from pickplace.planning.planners import PlannerOptions, plan_joint_path

    st = worker_state()
    wc, checker = st["wc"], st["checker"]
    opt: PlannersBenchOptions = task["options"]
    name, run, seed = task["planner"], task["run"], task["seed"]
    popt = PlannerOptions(
        planner=name,
        time_s=opt.time_s,
        resolution_rad=opt.resolution_rad,
        simplify=opt.simplify,
        simplify_time_s=opt.simplify_time_s,
        simplifier=opt.simplifier,
        seed=None,
        range_rad=opt.range_rad,
    )
    rows = []
    construct_s, construct_checks = math.nan, -1
    for j, p in enumerate(task["pairs"]):
        why = _bad_query(p)
        if why:
            rows.append(_skipped_row(task, j, why))
            continue
        _seed(task_seed(seed, j))
        res = plan_joint_path(wc, p.start, p.goal, popt, checker=checker)
        if j == 0:
            construct_s, construct_checks = res.plan_s, res.collision_checks
        rows.append(
            QueryRun(
                name,
                run,
                j,
                seed,
                construct_s,
                res.plan_s,
                res.simplify_s if res.solved else math.nan,
                res.solved,
                res.valid,
                res.states_before_simplify if res.solved else -1,
                len(res.waypoints) if res.solved else -1,
                res.length_rad if res.solved else math.nan,
                res.collision_checks,
                construct_checks,
                -1,
                res.message,
            )
        )
    return rows


def _stored_roadmap_run(task: dict[str, Any]) -> list[QueryRun]:
    """``roadmap``: pickplace's own stored PRM graph (what ``pickplace plan --roadmap`` queries)."""
    from pickplace.planning.roadmap import RoadmapOptions, build_roadmap

    st = worker_state()
    wc = st["wc"]
    opt: PlannersBenchOptions = task["options"]
    name, run, seed = task["planner"], task["run"], task["seed"]
    t0 = time.perf_counter()
    rm = build_roadmap(
        wc, time_s=opt.time_s, options=RoadmapOptions(resolution_rad=opt.resolution_rad, seed=seed)
    )
    construct_s = time.perf_counter() - t0
    construct_checks = int(rm.header.get("collision_states", -1))
    milestones = int(len(rm.vertices))
    rows = []
    for j, p in enumerate(task["pairs"]):
        why = _bad_query(p)
        if why:
            rows.append(_skipped_row(task, j, why))
            continue
        res = rm.query(p.start, p.goal)
        rows.append(
            QueryRun(
                name,
                run,
                j,
                seed,
                construct_s,
                res.plan_s,
                res.simplify_s if res.solved else math.nan,
                res.solved,
                res.valid,
                res.states_before_simplify if res.solved else -1,
                len(res.waypoints) if res.solved else -1,
                res.length_rad if res.solved else math.nan,
                res.collision_checks,
                construct_checks,
                milestones,
                res.message,
            )
        )
    return rows


def _run_task(task: dict[str, Any]) -> list[QueryRun]:
    if task["planner"] == "roadmap":
        return _stored_roadmap_run(task)
    return (_roadmap_run if is_roadmap_planner(task["planner"]) else _tree_run)(task)


def _finished_runs(
    rows: list[QueryRun], tasks: list[dict[str, Any]], source: Path
) -> dict[tuple[str, int], list[QueryRun]]:
    """The tasks (planner, run) an interrupted run finished: every query's row there; refuses rows made
    with another planner list, run count or seed (they would not be this run's).
    """
    by_key = {(t["planner"], t["run"]): t for t in tasks}
    groups: dict[tuple[str, int], dict[int, QueryRun]] = {}
    for r in rows:
        t = by_key.get((r.planner, r.run))
        if t is None or r.seed != t["seed"] or not 0 <= r.query < len(t["pairs"]):
            raise InputError(
                f"{source}: row {r.planner} run {r.run} query {r.query} was made with other planners, runs "
                "or seed than this run; rerun with the same options, or without resuming"
            )
        groups.setdefault((r.planner, r.run), {})[r.query] = r
    return {
        k: [g[j] for j in range(len(by_key[k]["pairs"]))]
        for k, g in groups.items()
        if len(g) == len(by_key[k]["pairs"])
    }


def run_planners_bench(
    workcell: str | Path | None,
    options: PlannersBenchOptions,
    progress: bool | None = None,
    partial_csv: str | Path | None = None,
    resume: bool = False,
) -> PlannersBenchResult:
    """Run ``bench planners``: every planner, ``options.runs`` runs of ``1 + options.queries`` queries.

    Run ``i`` of every planner uses the same query pairs (pool index ``(i * (K+1) + j) mod pool``) and
    the seed ``task_seed(seed, i, planner index)``; results do not depend on ``options.jobs``. A task
    that raises, or a query whose start or goal is in collision or outside the limits, gives rows
    marked skipped (message ``skipped: <why>``), and the benchmark goes on.
    ``partial_csv``: rows are appended there as runs finish, with the settings beside it
    (:class:`pickplace.bench.staging.PartialRun`), so an interrupted benchmark keeps them.
    ``resume``: keep the runs an interrupted benchmark with the same settings finished there and run
    only the others (the result equals an uninterrupted run's wherever the planner is deterministic).
    """
    from pickplace.bench.staging import PartialRun, map_unfinished
    from pickplace.planning.collision import CollisionChecker
    from pickplace.workcell import load_workcell, resolve_workcell_path

    t0 = time.perf_counter()
    path = str(resolve_workcell_path(workcell))
    wc = load_workcell(path)
    checker = CollisionChecker(wc.robot)
    k1 = 1 + options.queries
    n_pairs = options.pairs or min(options.runs * k1, 50)
    qstats: dict[str, int] = {}
    pairs = make_queries(wc, n_pairs, options.seed, checker, options.home_query, stats=qstats)
    tasks = []
    # run-major order: an interrupted run has every planner with the runs it finished
    for i in range(options.runs):
        for pi, p in enumerate(options.planners):
            sel = [pairs[(i * k1 + j) % len(pairs)] for j in range(k1)]
            tasks.append(
                {
                    "planner": p,
                    "run": i,
                    "seed": task_seed(options.seed, i, pi),
                    "pairs": sel,
                    "options": options,
                }
            )
    on_result = None
    done: dict[tuple[str, int], list[QueryRun]] = {}
    if partial_csv is not None:
        settings = {"bench": "planners", "workcell": path, "workcell_hash": wc.hash()}
        partial = PartialRun(partial_csv, QueryRun, settings | {"options": options.to_dict()})
        done = _finished_runs(partial.start(resume), tasks, partial.csv)

        def on_result(i: int, rows: list[QueryRun]) -> None:
            partial.append(rows)

    elif resume:
        raise InputError("`resume` needs the partial results (`partial_csv`) of the interrupted run")
    out = map_unfinished(
        _run_task,
        tasks,
        [(t["planner"], t["run"]) for t in tasks],
        done,
        jobs=options.jobs,
        init=_init_worker,
        init_args=(path, None),
        desc="bench planners",
        progress=progress,
        on_result=on_result,
        executor=options.executor,
        address=options.address,
        on_error=_task_failed,
    )
    order = {p: k for k, p in enumerate(options.planners)}
    out = sorted(out, key=lambda rows: (order[rows[0].planner], rows[0].run))
    runs = [r for rows in out for r in rows]
    return PlannersBenchResult(
        runs,
        pairs,
        options,
        wc.name,
        wc.hash(),
        time.perf_counter() - t0,
        {"joint_names": list(wc.robot.joint_names), **qstats},
    )
