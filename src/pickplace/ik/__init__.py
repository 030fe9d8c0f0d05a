"""Inverse kinematics: a numerical solver for any serial arm and the analytical one of lab6r.

``numerical``: damped least squares / Levenberg-Marquardt on the Pinocchio model (:func:`solve_ik`,
:func:`solve_ik_all`). ``lab6r``: closed-form solution branches of the 6R arm of ``robots/lab6r``
(:func:`ik_lab6r`), the cross-check of the numerical solver.

Every public name of these modules is re-exported here.
"""

from pickplace.ik.lab6r import (
    check_lab6r_structure,
    ik_lab6r,
    lab6r_branches,
    solve_ik_lab6r,
)
from pickplace.ik.numerical import (
    IK_REASONS,
    IKOptions,
    IKResult,
    pose_errors,
    reach_bound,
    solve_ik,
    solve_ik_all,
    solve_ik_local,
)

__all__ = [
    # numerical
    "IKOptions",
    "IKResult",
    "IK_REASONS",
    "solve_ik",
    "solve_ik_all",
    "solve_ik_local",
    "reach_bound",
    "pose_errors",
    # lab6r
    "ik_lab6r",
    "lab6r_branches",
    "solve_ik_lab6r",
    "check_lab6r_structure",
]
