"""``bench mbm``: MotionBenchMaker problem sets, every returned path re-checked independently.

A set folder holds ``sceneNNNN.yaml`` (MoveIt planning scene) + ``requestNNNN.yaml`` (start state and
joint goal) pairs, e.g. ``../shared/data/mbm/problems/ur5/table_pick_ur5``. The robot of a set is
found by name under the robot folder (``--robot-dir ../shared/data/mbm/robots``: ``<name>/<name>.urdf``
with its SRDF beside it), the name being the set folder's parent (``problems/<name>/...``) or the
suffix of the set's name (``table_pick_<name>``); a robot folder holding a URDF itself is used for
every set. Each worker loads each robot once and swaps the scene's obstacles per problem.
"""

from __future__ import annotations

import json
import re
import time
import zlib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pickplace.bench.parallel import task_seed, worker_state
from pickplace.bench.records import SKIPPED, MbmRun
from pickplace.bench.validate import DEFAULT_STEP_RAD, dense_check
from pickplace.errors import InputError
from pickplace.planning.planners import DEFAULT_RANGE_RAD

__all__ = [
    "MbmBenchOptions",
    "MbmProblem",
    "MbmBenchResult",
    "find_problems",
    "robot_urdf_for",
    "run_mbm_bench",
]


@dataclass(frozen=True)
class MbmBenchOptions:
    """Settings of ``bench mbm``; ``max_problems`` keeps the first N problems of each set; ``executor``
    and ``address`` say where the problems are solved (:func:`pickplace.bench.parallel.map_tasks`).
    """

    planners: tuple[str, ...] = ("rrtconnect",)
    time_s: float = 2.0
    seed: int = 0
    jobs: int = 1
    simplify: bool = True
    simplify_time_s: float = 0.5
    simplifier: str = "shortcut"
    resolution_rad: float = DEFAULT_STEP_RAD
    range_rad: float | None = DEFAULT_RANGE_RAD
    check_step_rad: float = DEFAULT_STEP_RAD
    save_paths: bool = False
    max_problems: int | None = None
    executor: str = "local"
    address: str | None = None

    def __post_init__(self) -> None:
        from pickplace.planning.planners import PLANNERS, SIMPLIFIERS

        if self.simplifier not in SIMPLIFIERS:
            raise InputError(f"`simplifier`: one of {', '.join(SIMPLIFIERS)}, got '{self.simplifier}'")
        bad = [p for p in self.planners if p not in PLANNERS]
        if bad or not self.planners:
            raise InputError(
                f"--planners: unknown planner '{bad[0] if bad else ''}' (one of {', '.join(PLANNERS)})"
            )
        if not self.time_s > 0:
            raise InputError(f"`time_s`: must be positive, got {self.time_s}")
        if self.jobs < 1:
            raise InputError("`jobs`: must be >= 1")
        if not 0 < self.check_step_rad <= DEFAULT_STEP_RAD + 1e-12:
            raise InputError("check step must be in (0, 0.5 deg]")

    def to_dict(self) -> dict[str, Any]:
        """The options as a plain dict (for ``summary.json``)."""
        return asdict(self)


@dataclass(frozen=True)
class MbmProblem:
    """One problem: its set, number, scene and request files and the robot URDF."""

    set: str
    problem: str
    scene: Path
    request: Path
    urdf: Path


@dataclass(frozen=True)
class MbmBenchResult:
    """Outcome of :func:`run_mbm_bench`.

    Attributes
    ----------
    runs : list of MbmRun
        One row per (problem, planner).
    options : MbmBenchOptions
        The options the benchmark ran with.
    problems : int
        Number of problems run (those :func:`find_problems` found).
    total_s : float
        Wall time of the whole benchmark (s).
    paths : dict
        ``(set, problem, planner) -> (joint names, waypoints)`` of the returned paths, waypoints a list
        of M joint vectors (rad).
    """

    runs: list[MbmRun]
    options: MbmBenchOptions
    problems: int
    total_s: float
    paths: dict[tuple[str, str, str], tuple[list[str], list[list[float]]]] = field(default_factory=dict)


def robot_urdf_for(set_dir: Path, robot_dir: Path) -> Path:
    """The URDF of a set's robot (see the module docstring)."""
    own = sorted(p for p in robot_dir.glob("*.urdf") if "spherized" not in p.name)
    if own:
        return own[0]
    names = [set_dir.parent.name, set_dir.name.rsplit("_", 1)[-1]]
    for n in names:
        cand = robot_dir / n / f"{n}.urdf"
        if cand.is_file():
            return cand
    raise InputError(
        f"`robot_dir` {robot_dir}: no robot for set {set_dir.name} (looked for "
        f"{', '.join(str(robot_dir / n / (n + '.urdf')) for n in dict.fromkeys(names))})"
    )


def find_problems(
    set_dirs: list[str | Path], robot_dir: str | Path, max_problems: int | None = None
) -> list[MbmProblem]:
    """Every (scene, request) pair of the sets, in set order and problem number order."""
    robot_dir = Path(robot_dir)
    if not robot_dir.is_dir():
        raise InputError(f"`robot_dir` {robot_dir}: not a folder")
    out = []
    for sd in map(Path, set_dirs):
        if not sd.is_dir():
            raise InputError(f"`problems` {sd}: not a folder")
        urdf = robot_urdf_for(sd, robot_dir)
        probs = []
        for scene in sorted(sd.glob("scene*.yaml")):
            m = re.fullmatch(r"scene(\d+)\.yaml", scene.name)
            if not m:
                continue
            req = sd / f"request{m.group(1)}.yaml"
            if req.is_file():
                probs.append(MbmProblem(sd.name, m.group(1), scene, req, urdf))
        if not probs:
            raise InputError(f"`problems` {sd}: no sceneNNNN.yaml + requestNNNN.yaml pairs")
        out += probs[:max_problems] if max_problems else probs
    return out


def _init_worker() -> dict[str, Any]:
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    return {"workcells": {}}


def _workcell(urdf: Path):
    from pickplace.robot import Robot, resolve_robot
    from pickplace.workcell import make_workcell

    cache = worker_state()["workcells"]
    key = str(urdf)
    if key not in cache:
        cache[key] = make_workcell(Robot(resolve_robot(key)), [], name=urdf.stem)
    return cache[key]


def _skipped_run(p: MbmProblem, planner: str, why: str) -> MbmRun:
    nan = float("nan")
    why = " ".join(str(why).split())  # one line: the row, summary.md and stderr say it
    return MbmRun(p.set, p.problem, planner, False, False, nan, nan, nan, -1, -1, -1, -1, SKIPPED + why)


def _problem_failed(task: dict[str, Any], e: Exception) -> list[tuple[MbmRun, None]]:
    """The rows of a problem whose solve raised (``map_tasks``' ``on_error``, run in the worker): every
    planner's row skipped with the reason; the benchmark goes on.
    """
    why = str(e) if isinstance(e, InputError) else f"{type(e).__name__}: {e}"
    return [(_skipped_run(task["problem"], name, why), None) for name in task["options"].planners]


def _run_seed(o: MbmBenchOptions, p: MbmProblem, planner_index: int) -> int:
    """The seed of one (problem, planner) run: from the benchmark seed, the set name and the problem."""
    return task_seed(o.seed, zlib.crc32(p.set.encode()) & 0x7FFFFFFF, int(p.problem), planner_index)


def _finished_problems(
    rows: list[MbmRun], partial: Path, paths_log: Path, problems: list[MbmProblem], o: MbmBenchOptions
) -> dict[tuple[str, str], list[tuple[MbmRun, list[list[float]] | None]]]:
    """The problems an interrupted run finished (every planner's row in ``rows``, read from
    ``partial``), with their saved paths; refuses rows made with another seed or planner list (they
    would not be this run's).
    """
    saved: dict[tuple[str, str, str], list[list[float]]] = {}
    if paths_log.is_file():
        for line in paths_log.read_text(encoding="utf-8").splitlines():
            if line.strip():  # a line cut by the interruption is not valid JSON: that path is redone
                try:
                    d = json.loads(line)
                except json.JSONDecodeError:
                    continue
                saved[(d["set"], d["problem"], d["planner"])] = d["waypoints"]
    by_key = {(p.set, p.problem): p for p in problems}
    done: dict[tuple[str, str], list[tuple[MbmRun, list[list[float]] | None]]] = {}
    for r in rows:
        p = by_key.get((r.set, r.problem))
        if (
            p is None
            or r.planner not in o.planners
            or r.seed not in (-1, _run_seed(o, p, o.planners.index(r.planner)))
        ):
            raise InputError(
                f"{partial}: row {r.set}/{r.problem} {r.planner} was made with other problems, planners or "
                "seed than this run; rerun with the same options, or without resuming"
            )
        W = saved.get((r.set, r.problem, r.planner))
        if o.save_paths and r.solved and W is None:
            continue  # its path was not saved before the interruption: solve that problem again
        done.setdefault((r.set, r.problem), []).append((r, W if o.save_paths else None))
    order = {name: k for k, name in enumerate(o.planners)}
    return {
        k: sorted(v, key=lambda rw: order[rw[0].planner])
        for k, v in done.items()
        if {r.planner for r, _ in v} == set(o.planners)
    }


def _solve_problem(task: dict[str, Any]) -> list[tuple[MbmRun, list[list[float]] | None]]:
    from ompl import util as ou

    from pickplace.planning.collision import CollisionChecker
    from pickplace.planning.planners import PlannerOptions, plan_joint_path
    from pickplace.workcell import load_moveit_request, load_moveit_scene

    p: MbmProblem = task["problem"]
    o: MbmBenchOptions = task["options"]
    wc = _workcell(p.urdf)
    robot = wc.robot
    try:  # one bad problem among thousands is skipped and reported, never the end of the run
        wc.replace_obstacles(load_moveit_scene(p.scene))
        start, goal = load_moveit_request(p.request, robot.joint_names)
        for q, what in ((start, "start"), (goal, "goal")):
            bad = robot.limit_violations(q)
            if bad:
                raise InputError(f"{p.request}: the {what} is outside the joint limits: {bad[0]}")
    except InputError as e:
        return [(_skipped_run(p, name, str(e)), None) for name in o.planners]
    checker = CollisionChecker(robot)
    out = []
    for pi, name in enumerate(o.planners):
        seed = _run_seed(o, p, pi)
        ou.RNG.setSeed(seed)
        res = plan_joint_path(
            wc,
            start,
            goal,
            PlannerOptions(
                planner=name,
                time_s=o.time_s,
                resolution_rad=o.resolution_rad,
                simplify=o.simplify,
                simplify_time_s=o.simplify_time_s,
                simplifier=o.simplifier,
                seed=None,
                range_rad=o.range_rad,
            ),
            checker=checker,
        )
        valid, msg = False, res.message
        W = np.asarray(res.waypoints, float)
        if res.solved:
            chk = dense_check(robot, W, o.check_step_rad)
            valid = chk.valid
            if not valid:
                msg = f"re-check: {chk.reason} on segment {chk.segment}"
        run = MbmRun(
            p.set,
            p.problem,
            name,
            bool(res.solved),
            bool(valid),
            float(res.plan_s),
            float(res.simplify_s) if res.solved else float("nan"),
            float(res.length_rad) if res.solved else float("nan"),
            int(res.states_before_simplify) if res.solved else -1,
            int(len(W)) if res.solved else -1,
            int(res.collision_checks),
            seed,
            msg,
        )
        out.append((run, W.tolist() if (res.solved and o.save_paths) else None))
    return out


def run_mbm_bench(
    set_dirs: list[str | Path],
    robot_dir: str | Path,
    options: MbmBenchOptions,
    progress: bool | None = None,
    partial_csv: str | Path | None = None,
    resume: bool = False,
) -> MbmBenchResult:
    """Solve every problem of the sets with every planner and re-check every returned path.

    A problem that cannot be read, or whose solve raises, gives rows marked skipped (message
    ``skipped: <why>``), and the benchmark goes on.
    ``partial_csv``: rows are appended there as problems finish (in completion order), with the
    settings beside it and the saved paths (``save_paths``, ``.paths.jsonl``)
    (:class:`pickplace.bench.staging.PartialRun`), so an interrupted run leaves what it finished.
    ``resume``: keep what an interrupted run with the same settings left in ``partial_csv`` and solve
    only the problems it did not finish (other settings are refused, and so are rows of another seed
    or planner list).
    """
    from pickplace.bench.staging import PartialRun, append_text, map_unfinished

    t0 = time.perf_counter()
    problems = find_problems(set_dirs, robot_dir, options.max_problems)
    tasks = [{"problem": p, "options": options} for p in problems]
    on_result = None
    done: dict[tuple[str, str], list[tuple[MbmRun, list[list[float]] | None]]] = {}
    if partial_csv is not None:
        settings = {"bench": "mbm", "problems": [str(d) for d in set_dirs], "robot_dir": str(robot_dir)}
        partial = PartialRun(partial_csv, MbmRun, settings | {"options": options.to_dict()})
        rows = partial.start(resume)
        if resume:
            done = _finished_problems(rows, partial.csv, partial.side, problems, options)

        def on_result(i: int, rows: list) -> None:
            partial.append([r for r, _ in rows])
            kept = [(r, W) for r, W in rows if W is not None]
            if kept:
                append_text(
                    partial.side,
                    "".join(
                        json.dumps({"set": r.set, "problem": r.problem, "planner": r.planner, "waypoints": W})
                        + "\n"
                        for r, W in kept
                    ),
                )

    elif resume:
        raise InputError("`resume` needs the partial results (`partial_csv`) of the interrupted run")
    out = map_unfinished(
        _solve_problem,
        tasks,
        [(p.set, p.problem) for p in problems],
        done,
        jobs=options.jobs,
        init=_init_worker,
        desc="bench mbm",
        progress=progress,
        on_result=on_result,
        executor=options.executor,
        address=options.address,
        on_error=_problem_failed,
    )
    runs: list[MbmRun] = []
    paths: dict[tuple[str, str, str], tuple[list[str], list[list[float]]]] = {}
    names_by_urdf: dict[str, list[str]] = {}
    for prob, rows in zip(problems, out, strict=True):
        for run, W in rows:
            runs.append(run)
            if W is not None:
                key = str(prob.urdf)
                if key not in names_by_urdf:
                    names_by_urdf[key] = _joint_names(prob.urdf)
                paths[(run.set, run.problem, run.planner)] = (names_by_urdf[key], W)
    return MbmBenchResult(runs, options, len(problems), time.perf_counter() - t0, paths)


def _joint_names(urdf: Path) -> list[str]:
    from pickplace.robot import Robot, resolve_robot

    return list(Robot(resolve_robot(str(urdf))).joint_names)
