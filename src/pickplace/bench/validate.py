"""The benchmark's own dense re-check of returned paths, independent of the planner's validator.

Every segment is interpolated linearly in joint space so that no joint moves more than
``max_step_rad`` (default 0.5 deg) between checked states, and every state (endpoints included) is
checked against the joint limits and with the exact collision model (``Robot.in_collision``: the
URDF's meshes, the workcell's obstacles, attached tools), not with any sphere approximation or
the planner's edge cache.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from pickplace.robot import Robot

__all__ = ["DenseCheck", "dense_check", "DEFAULT_STEP_RAD"]

DEFAULT_STEP_RAD = math.radians(0.5)


@dataclass(frozen=True)
class DenseCheck:
    """Result of :func:`dense_check`: ``first_bad`` is the first failing state (None when valid)."""

    valid: bool
    states_checked: int
    segment: int
    reason: str
    first_bad: NDArray[np.float64] | None = None

    def to_dict(self) -> dict[str, Any]:
        """The check as a plain dict (``first_bad``, shape (nq,), as a list or None)."""
        return {
            "valid": self.valid,
            "states_checked": self.states_checked,
            "segment": self.segment,
            "reason": self.reason,
            "first_bad": None if self.first_bad is None else self.first_bad.tolist(),
        }


def dense_check(robot: Robot, waypoints: ArrayLike, max_step_rad: float = DEFAULT_STEP_RAD) -> DenseCheck:
    """Check a joint path densely with the exact collision model.

    Parameters
    ----------
    robot : pickplace.robot.Robot
        The robot with its collision world (obstacles, attached geometry).
    waypoints : array-like, shape (N, nq)
        The path, radians; N >= 1.
    max_step_rad : float
        Largest per-joint change between two checked states.
    """
    w = np.asarray(waypoints, dtype=np.float64)
    if w.ndim != 2 or w.shape[0] < 1 or w.shape[1] != robot.nq:
        return DenseCheck(False, 0, -1, f"bad path shape {w.shape} for {robot.nq} joints")
    if not np.all(np.isfinite(w)):
        return DenseCheck(False, 0, -1, "non-finite waypoint")
    n = 0
    for k in range(max(1, w.shape[0] - 1)):
        a = w[k]
        b = w[k + 1] if w.shape[0] > 1 else w[k]
        steps = max(1, math.ceil(float(np.max(np.abs(b - a))) / max_step_rad))
        start = 0 if k == 0 else 1  # the previous segment checked this segment's first state
        for i in range(start, steps + 1):
            q = a + (b - a) * (i / steps)
            n += 1
            if not robot.within_limits(q, tol=1e-6):
                return DenseCheck(False, n, k, "outside the joint limits", q)
            if robot.in_collision(q):
                return DenseCheck(False, n, k, "in collision", q)
    return DenseCheck(True, n, -1, "")
