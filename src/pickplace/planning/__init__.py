"""Motion planning: OMPL setup, collision and motion validation, PRM roadmaps, pick-and-place tasks.

``collision`` (exact checks accelerated by conservative spheres, whole-edge validation),
``covers`` (sphere covers, hulls and convex pieces built from the meshes), ``table_store`` (the
2-D distance tables kept on disk by content),
``collision_kernel`` (its compiled sphere pass and edge search; ``warm_up`` compiles it),
``space`` (the OMPL joint space and validators), ``planners`` (``plan_joint_path`` with PRM, RRT,
RRT-Connect, RRT* and the other bound OMPL planners; ``check_path``, the independent dense check),
``postprocess`` (``simplify_path``, shortcuts, ``path_length``), ``roadmap`` (PRM roadmaps kept in
our own file, re-queried and revalidated), ``timing`` (trapezoidal time parameterisation,
``time_parameterize``), ``task`` (``plan_pick_place``).

Every public name of these modules is re-exported here.
"""

from pickplace.planning.collision import (
    CheckStats,
    CollisionChecker,
    bisection_order,
    interpolate_edge,
)
from pickplace.planning.collision_kernel import (
    KernelModel,
    build_kernel_model,
    edge_search,
    kernel_margins,
    state_search,
    warm_up,
)
from pickplace.planning.covers import convex_hull, convex_pieces, cover_spheres, hull_graph, hull_vertices
from pickplace.planning.planners import (
    DEFAULT_RANGE_RAD,
    FINAL_STEP_RAD,
    OPTIMIZING,
    PLANNERS,
    SIMPLIFIERS,
    InterleavedPlanner,
    PlannerOptions,
    PlanResult,
    check_path,
    make_planner,
    plan_joint_path,
    seed_ompl,
)
from pickplace.planning.postprocess import (
    path_length,
    shortcut_path,
    simplify_path,
)
from pickplace.planning.roadmap import (
    Roadmap,
    RoadmapOptions,
    build_roadmap,
)
from pickplace.planning.space import (
    EdgeMotionValidator,
    JointValidityChecker,
    from_state,
    make_space_information,
    to_state,
)
from pickplace.planning.table_store import load_table, store_table, table_cache_dir, table_name
from pickplace.planning.task import (
    ObjectPose,
    PickPlacePlan,
    Segment,
    TaskOptions,
    load_detections,
    plan_pick_place,
    select_target,
)
from pickplace.planning.timing import (
    segment_duration,
    time_parameterize,
)

__all__ = [
    # collision
    "table_cache_dir",
    "table_name",
    "load_table",
    "store_table",
    "CollisionChecker",
    "KernelModel",
    "build_kernel_model",
    "edge_search",
    "kernel_margins",
    "state_search",
    "warm_up",
    "CheckStats",
    "interpolate_edge",
    "bisection_order",
    "cover_spheres",
    "convex_hull",
    "convex_pieces",
    "hull_vertices",
    "hull_graph",
    # space
    "make_space_information",
    "JointValidityChecker",
    "EdgeMotionValidator",
    "to_state",
    "from_state",
    # planners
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
    # postprocess
    "shortcut_path",
    "simplify_path",
    "path_length",
    # roadmap
    "RoadmapOptions",
    "Roadmap",
    "build_roadmap",
    # timing
    "segment_duration",
    "time_parameterize",
    # task
    "ObjectPose",
    "Segment",
    "PickPlacePlan",
    "TaskOptions",
    "load_detections",
    "select_target",
    "plan_pick_place",
]
