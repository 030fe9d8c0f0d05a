"""The OMPL side: joint space, state validity and whole-edge motion validation.

OMPL 2.0.1's nanobind bindings have no ``ScopedState``: states come from ``si.allocState()`` and are
read and written by index or slice (``s[0:n]``). Validity is a :class:`StateValidityChecker`
subclass, motion validation a :class:`MotionValidator` subclass that checks a whole edge in one
Python call (see :mod:`pickplace.planning.collision`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ompl import base as ob

from pickplace.planning.collision import CollisionChecker
from pickplace.robot import Robot

__all__ = ["make_space_information", "JointValidityChecker", "EdgeMotionValidator", "to_state", "from_state"]


def to_state(si: ob.SpaceInformation, q: ArrayLike):
    """An OMPL state (allocated from ``si``) holding joint vector ``q``."""
    s = si.allocState()
    q = np.asarray(q, float)
    s[0 : len(q)] = q.tolist()
    return s


def from_state(s, n: int) -> NDArray[np.float64]:
    """The joint vector (n,) of an OMPL real-vector state."""
    return np.asarray(s[0:n], dtype=float)


class JointValidityChecker(ob.StateValidityChecker):
    """A state is valid when it is inside the joint limits and collision-free (exact check)."""

    def __init__(self, si: ob.SpaceInformation, checker: CollisionChecker) -> None:
        super().__init__(si)
        self.checker = checker
        self.n = checker.robot.nq
        # as lists: a loop over six floats is 0.7 us, the array comparisons 2.9 (per state)
        lo, hi = (checker.robot.lower - 1e-9).tolist(), (checker.robot.upper + 1e-9).tolist()
        self.bounds = list(zip(lo, hi, strict=True))

    def isValid(self, s) -> bool:  # noqa: N802 (OMPL's name)
        """OMPL's callback: the state's joints lie within the bounds and the exact model is collision-free."""
        v = s[0 : self.n]
        for x, (lo, hi) in zip(v, self.bounds, strict=True):
            if not lo <= x <= hi:  # (NaN too)
                return False
        return not self.checker.in_collision(np.array(v))


class EdgeMotionValidator(ob.MotionValidator):
    """Validates a straight joint-space edge in one call at ``resolution`` rad (largest joint step)."""

    def __init__(self, si: ob.SpaceInformation, checker: CollisionChecker, resolution: float) -> None:
        super().__init__(si)
        self.checker = checker
        self.n = checker.robot.nq
        self.resolution = float(resolution)

    def checkMotion(self, s1, s2) -> bool:  # noqa: N802 (OMPL's name)
        """OMPL's callback: the whole edge ``s1 -> s2`` is collision-free (states at ``resolution``)."""
        q1 = np.asarray(s1[0 : self.n], dtype=float)
        q2 = np.asarray(s2[0 : self.n], dtype=float)
        return self.checker.edge_free(q1, q2, self.resolution)


def make_space_information(
    robot: Robot, checker: CollisionChecker, resolution: float
) -> tuple[ob.RealVectorStateSpace, ob.SpaceInformation]:
    """A RealVectorStateSpace over the planning joints (their limits as bounds) and its
    SpaceInformation with our validity checker and edge validator set up.
    """
    n = robot.nq
    space = ob.RealVectorStateSpace(n)
    b = ob.RealVectorBounds(n)
    for i in range(n):
        b.setLow(i, float(robot.lower[i]))
        b.setHigh(i, float(robot.upper[i]))
    space.setBounds(b)
    si = ob.SpaceInformation(space)
    svc = JointValidityChecker(si, checker)
    mv = EdgeMotionValidator(si, checker, resolution)
    si.setStateValidityChecker(svc)
    si.setMotionValidator(mv)
    # OMPL's own resolution (fraction of the space extent) only matters where OMPL interpolates
    # itself (path simplification helpers); make it at least as fine as ours
    si.setStateValidityCheckingResolution(min(0.01, resolution / max(space.getMaximumExtent(), 1e-9)))
    si.setup()
    # keep Python owners alive with the SpaceInformation's users
    si._pp_refs = (svc, mv)  # type: ignore[attr-defined]
    return space, si
