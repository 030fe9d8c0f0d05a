"""The pick-and-place task: from detected object poses to a checked, timed joint trajectory.

Segments (each a joint path whose every state, at <= 0.5 deg joint steps, is checked in the world it
runs in):

1. ``to_pregrasp``  home -> pre-grasp, free-space planning; the target and the other detected
   objects are obstacles.
2. ``approach``     pre-grasp -> grasp, a straight tool line (IK along it, seeded step to step); the
   target is not an obstacle (the gripper closes around it).
3. ``lift``         grasp -> lift, straight line, the object **attached** to the tool.
4. ``transfer``     lift -> pre-place, free-space planning with the object attached.
5. ``descent``      pre-place -> place, straight line, attached (except the last contact millimetres,
   where the object meets its support).
6. ``retreat``      place -> retreat, straight line, object released.
7. ``to_home``      retreat -> home, free-space planning; the placed object is an obstacle.

Grasp and place poses and the straight lines come from :mod:`pickplace.grasp`.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError
from pickplace.grasp import GraspPlan, PlacePlan, attached_object, select_grasps_report, select_places_report
from pickplace.planning.collision import CollisionChecker
from pickplace.planning.planners import (
    FINAL_STEP_RAD,
    PlannerOptions,
    PlanResult,
    plan_joint_path,
)
from pickplace.planning.postprocess import path_length
from pickplace.planning.timing import time_parameterize
from pickplace.workcell import ObjectSpec, Obstacle, Workcell, temporary_obstacles

if TYPE_CHECKING:
    from pickplace.planning.roadmap import Roadmap

__all__ = [
    "ObjectPose",
    "Segment",
    "PickPlacePlan",
    "TaskOptions",
    "load_detections",
    "select_target",
    "plan_pick_place",
]


@dataclass(frozen=True)
class ObjectPose:
    """A planning input: an object's name and pose ``T_base_obj`` (4, 4), e.g. from ``detections.json``.

    Not :class:`pickplace.vision.detect.Detection` (the detector's full result, found or not, with its
    diagnostics): this is only what planning needs, and can be written by hand.
    """

    name: str
    T_base_obj: NDArray[np.float64]
    score: float = 1.0
    instance: int = 0


@dataclass(frozen=True)
class Segment:
    """One segment of the plan: ``kind`` is ``free`` (planned) or ``line`` (straight tool line)."""

    name: str
    kind: str
    waypoints: NDArray[np.float64]
    planner: str
    plan_s: float
    length_rad: float
    attached: bool = False

    def to_dict(self) -> dict:
        """The segment as plain data (``waypoints`` (M, nq) as nested lists, rad)."""
        return {
            "name": self.name,
            "kind": self.kind,
            "planner": self.planner,
            "plan_s": self.plan_s,
            "length_rad": self.length_rad,
            "attached_object": self.attached,
            "waypoints": self.waypoints.tolist(),
        }


@dataclass(frozen=True)
class TaskOptions:
    """Settings of :func:`plan_pick_place`.

    planner : free-space planner (``prm`` uses the roadmap when one is given), see PLANNERS.
    time_s : time limit per free-space segment. approach_m, lift_m : grasp back-off and lift.
    accel_rad_s2 : joint acceleration limit of the timing (the velocity limits are the robot's).
    dt : sample period of the timed trajectory. max_grasps : grasp candidates tried.
    """

    planner: str = "prm"
    time_s: float = 2.0
    approach_m: float = 0.10
    lift_m: float = 0.10
    accel_rad_s2: float = 3.0
    velocity_scale: float = 1.0
    dt: float = 0.01
    max_grasps: int = 4
    seed: int | None = 0


@dataclass(frozen=True)
class PickPlacePlan:
    """The whole plan: segments, chosen grasp and place, timings and the timed trajectory."""

    joint_names: list[str]
    object_name: str
    place_name: str
    segments: list[Segment]
    grasp: dict
    place: dict
    plan_s: float
    t: NDArray[np.float64] = field(repr=False)
    q: NDArray[np.float64] = field(repr=False)
    duration_s: float = 0.0
    dt: float = 0.01
    limits: dict = field(default_factory=dict)
    object_instance: int = 0

    @property
    def length_rad(self) -> float:
        """Joint-space length of all segments together (rad)."""
        return float(sum(s.length_rad for s in self.segments))

    def waypoints(self) -> NDArray[np.float64]:
        """All segments' waypoints chained (duplicates at the joins removed)."""
        parts = [self.segments[0].waypoints] + [s.waypoints[1:] for s in self.segments[1:]]
        return np.vstack(parts)

    def to_dict(self) -> dict:
        """The plan as plain data, the body of ``plan.json`` (segments, totals, timed trajectory)."""
        return {
            "joint_names": self.joint_names,
            "object": self.object_name,
            "instance": self.object_instance,
            "place": self.place_name,
            "grasp": self.grasp,
            "place_pose": self.place,
            "segments": [s.to_dict() for s in self.segments],
            "totals": {
                "plan_s": self.plan_s,
                "length_rad": self.length_rad,
                "waypoints": int(sum(len(s.waypoints) for s in self.segments)),
                "duration_s": self.duration_s,
            },
            "trajectory": {
                "method": "trapezoidal per segment, joints synchronised, stop at waypoints",
                "dt": self.dt,
                "limits": self.limits,
                "t": self.t.tolist(),
                "q": self.q.tolist(),
            },
        }


def load_detections(path: str | Path) -> list[ObjectPose]:
    """Read ``detections.json`` (:func:`pickplace.vision.detect.read_detections`) as planning inputs.

    Raises
    ------
    InputError
        Missing file, bad JSON, an entry without a name or a proper 4x4 rigid pose.
    """
    from pickplace.vision.detect import read_detections

    return [
        ObjectPose(str(d["name"]), d["T_base_obj"], float(d.get("score", 1.0)), int(d.get("instance", 0)))
        for d in read_detections(path)
    ]


def select_target(detections: Sequence[ObjectPose], target: str) -> ObjectPose:
    """The detection a pick targets: ``name`` (its best-scored instance) or ``name#k`` (instance k).

    Raises
    ------
    InputError
        No such object or instance among the detections, or a malformed ``#k``.
    """
    name, sep, k = target.partition("#")
    cands = [d for d in detections if d.name == name]
    if not cands:
        raise InputError(
            f"detections: object '{name}' was not detected "
            f"(detected: {', '.join(sorted({d.name for d in detections})) or 'nothing'})"
        )
    if not sep:
        return max(cands, key=lambda d: d.score)
    if not k.isdigit():
        raise InputError(f"`object` {target}: write name#k with k an instance number (0, 1, ...)")
    hit = [d for d in cands if d.instance == int(k)]
    if not hit:
        have = ", ".join(f"{name}#{d.instance}" for d in sorted(cands, key=lambda d: d.instance))
        raise InputError(f"detections: no instance {k} of '{name}' (detected: {have})")
    return hit[0]


def _object_obstacle(workcell: Workcell, det: ObjectPose, name: str | None = None) -> Obstacle:
    spec = workcell.object(det.name)
    typ = "box" if spec.shape == "box" else "cylinder"
    return Obstacle(name or f"object_{det.name}", typ, tuple(spec.size), det.T_base_obj)


def plan_pick_place(
    workcell: Workcell,
    detections: Sequence[ObjectPose] | str | Path,
    object_name: str,
    place_name: str,
    planner: str | None = None,
    roadmap: Roadmap | None = None,
    options: TaskOptions | None = None,
    q_start: NDArray | None = None,
) -> PickPlacePlan:
    """Plan the full pick-and-place of ``object_name`` to ``place_name``.

    Parameters
    ----------
    workcell : Workcell
    detections : list of ObjectPose, or a path to ``detections.json``
    object_name : str
        The object to pick: ``name`` (its best-scored detection) or ``name#k`` (detected instance k).
    place_name : str
    planner : str, optional
        Overrides ``options.planner``. ``prm`` with a ``roadmap`` queries the roadmap.
    roadmap : Roadmap, optional
        Loaded for this workcell (:meth:`Roadmap.load`); its edges are re-checked lazily in each
        segment's world.
    q_start : array-like, shape (nq,), optional
        Start (and end) configuration; default the workcell's home.

    Raises
    ------
    InputError
        The object is not in the detections (or not in the workcell), the place does not exist,
        the start is in collision, no grasp has an IK solution, or no plan passes the checks.
    """
    t0 = time.perf_counter()
    opt = options or TaskOptions()
    planner = (planner or opt.planner).lower()
    dets = load_detections(detections) if isinstance(detections, str | Path) else list(detections)
    obj = workcell.object(object_name.partition("#")[0])
    place = workcell.place(place_name)
    det = select_target(dets, object_name)
    known = {o.name for o in workcell.objects}
    unknown = sorted({d.name for d in dets} - known)
    if unknown:
        raise InputError(
            f"detections: '{unknown[0]}' is not an object of workcell {workcell.name}: its shape is unknown, "
            "so the plan could not avoid it; describe it under the workcell's objects or remove it"
        )
    # every other detection is an obstacle, a second instance of the target included
    others = [
        _object_obstacle(workcell, d, f"object_{d.name}_{k}") for k, d in enumerate(dets) if d is not det
    ]
    robot = workcell.robot
    home = robot.check_q(workcell.home if q_start is None else q_start)
    target_obs = _object_obstacle(workcell, det, f"object_{det.name}_target")
    with temporary_obstacles(robot, [*others, target_obs]):
        if not robot.within_limits(home):
            raise InputError(f"start: outside the joint limits: {'; '.join(robot.limit_violations(home))}")
        if robot.in_collision(home):
            pairs = robot.colliding_pairs(home)
            raise InputError(
                "start: the start configuration is in collision: "
                + ", ".join(f"{a}-{b}" for a, b in pairs[:4])
            )
    grasps, rejected = select_grasps_report(
        workcell, obj, det.T_base_obj, home, others, opt.approach_m, opt.lift_m
    )
    if not grasps:
        why = "; ".join(f"{g}: {r}" for g, r in rejected[:3])
        raise InputError(f"grasp: no grasp of '{object_name}' has a collision-free IK solution ({why})")
    checker = CollisionChecker(robot)
    if roadmap is not None and roadmap.checker is None:
        roadmap.checker = checker  # one checker: its caches serve both
    popt = PlannerOptions(
        planner if planner != "prm" or roadmap is None else "auto", opt.time_s, seed=opt.seed
    )
    problems = []
    for gp in grasps[: opt.max_grasps]:
        places, prej = select_places_report(workcell, obj, gp.grasp, place, gp.q_lift, others, opt.approach_m)
        if not places:
            problems.append(f"grasp {gp.grasp.name}: no place pose ({prej[0][1] if prej else '?'})")
            continue
        pp = places[0]
        try:
            segs = _segments(workcell, checker, obj, gp, pp, home, others, target_obs, planner, roadmap, popt)
        except _SegmentFailed as e:
            problems.append(f"grasp {gp.grasp.name}: {e}")
            continue
        plan_s = time.perf_counter() - t0
        vmax = robot.velocity_limit * opt.velocity_scale
        amax = np.full(robot.nq, opt.accel_rad_s2)
        W = np.vstack([segs[0].waypoints] + [s.waypoints[1:] for s in segs[1:]])
        t, q, dur = time_parameterize(W, vmax, amax, opt.dt)
        return PickPlacePlan(
            robot.joint_names,
            det.name,
            place_name,
            segs,
            {
                "name": gp.grasp.name,
                "kind": gp.grasp.kind,
                "T_obj_tool": gp.grasp.T_obj_tool.tolist(),
                "T_base_grasp": gp.T_base_grasp.tolist(),
                "q_grasp": gp.q_grasp.tolist(),
                "cost": gp.cost,
            },
            {"name": place_name, "T_base_obj": pp.T_base_obj.tolist(), "q_place": pp.q_place.tolist()},
            plan_s,
            t,
            q,
            dur,
            opt.dt,
            {"velocity_rad_s": vmax.tolist(), "acceleration_rad_s2": amax.tolist()},
            det.instance,
        )
    raise InputError(
        f"plan: no pick-and-place plan of '{object_name}' to '{place_name}' passed the "
        f"checks: {'; '.join(problems[:3])}"
    )


class _SegmentFailed(Exception):
    pass


def _segments(
    workcell: Workcell,
    checker: CollisionChecker,
    obj: ObjectSpec,
    gp: GraspPlan,
    pp: PlacePlan,
    home: NDArray,
    others: list[Obstacle],
    target_obs: Obstacle,
    planner: str,
    roadmap: Roadmap | None,
    popt: PlannerOptions,
) -> list[Segment]:
    robot = workcell.robot
    placed = Obstacle(f"object_{obj.name}_placed", target_obs.type, target_obs.size, pp.T_base_obj)
    segs: list[Segment] = []

    def free(name: str, qa, qb, attached: bool) -> None:
        t = time.perf_counter()
        if planner == "prm" and roadmap is not None:
            res: PlanResult = roadmap.query(qa, qb)
            if not res.valid:  # the roadmap cannot connect in this world: fall back to a tree planner
                res = plan_joint_path(robot, qa, qb, popt, checker=checker)
        else:
            res = plan_joint_path(robot, qa, qb, popt, checker=checker)
        if not res.valid:
            raise _SegmentFailed(f"{name}: {res.message or 'no valid path'}")
        segs.append(
            Segment(
                name,
                "free",
                res.waypoints,
                res.planner,
                time.perf_counter() - t,
                path_length(res.waypoints),
                attached,
            )
        )

    def line(name: str, W, attached: bool, contact_tail: int = 0, contact_head: int = 0) -> None:
        t = time.perf_counter()
        W = np.asarray(W, float)
        part = W[contact_head : len(W) - contact_tail]
        ok, bad = checker.path_free(part, FINAL_STEP_RAD) if len(part) else (True, -1)
        if not ok:
            raise _SegmentFailed(f"{name}: collision between line waypoints {bad} and {bad + 1}")
        segs.append(Segment(name, "line", W, "cartesian", time.perf_counter() - t, path_length(W), attached))

    with temporary_obstacles(robot, [*others, target_obs]):
        free("to_pregrasp", home, gp.q_pregrasp, False)
    with temporary_obstacles(robot, others):
        line("approach", gp.approach_path, False)
        # the lift's first part: the object leaves its support (touching it), checked without it
        lift = np.asarray(gp.lift_path, float)
        head = max(1, int(np.ceil(len(lift) * 0.1)))
        ok, bad = checker.path_free(lift, FINAL_STEP_RAD)
        if not ok:
            raise _SegmentFailed(f"lift: the robot collides while lifting (segment {bad})")
        with attached_object(robot, obj, gp.grasp.T_obj_tool):
            line("lift", lift, True, contact_head=head)
            free("transfer", gp.q_lift, pp.q_preplace, True)
            n = len(pp.descent_path)
            tail = max(1, int(np.ceil(n * 0.1)))
            line("descent", pp.descent_path, True, contact_tail=tail)
        # the descent's last part with the object released (it touches its support there)
        ok, bad = checker.path_free(pp.descent_path, FINAL_STEP_RAD)
        if not ok:
            raise _SegmentFailed(f"descent: the robot collides near the place pose (segment {bad})")
        line("retreat", pp.retreat_path, False)
    with temporary_obstacles(robot, [*others, placed]):
        free("to_home", pp.q_retreat, home, False)
    return segs
