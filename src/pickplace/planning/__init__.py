"""Motion planning: OMPL setup, collision and motion validation, PRM roadmaps, pick-and-place tasks.

``collision`` (exact checks accelerated by conservative spheres, whole-edge validation),
``space`` (the OMPL joint space and validators), ``planners`` (``plan_joint_path`` with PRM, RRT,
RRT-Connect, RRT* and the other bound OMPL planners; ``check_path``, the independent dense check),
``roadmap`` (PRM roadmaps kept in our own file, re-queried and revalidated), ``task``
(``plan_pick_place``), ``timing`` (trapezoidal time parameterisation), ``postprocess`` (shortcuts).
"""

from pickplace.planning.collision import CollisionChecker
from pickplace.planning.planners import PLANNERS, PlannerOptions, PlanResult, check_path, plan_joint_path
from pickplace.planning.roadmap import Roadmap, RoadmapOptions, build_roadmap
from pickplace.planning.task import PickPlacePlan, TaskOptions, load_detections, plan_pick_place

__all__ = [
    "CollisionChecker",
    "PLANNERS",
    "PlannerOptions",
    "PlanResult",
    "plan_joint_path",
    "check_path",
    "Roadmap",
    "RoadmapOptions",
    "build_roadmap",
    "PickPlacePlan",
    "TaskOptions",
    "load_detections",
    "plan_pick_place",
]
