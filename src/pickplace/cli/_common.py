"""Shared pieces of the CLI: verb groups, common options, parsing helpers for flags."""

from __future__ import annotations

import argparse
import re
import sys
from importlib import resources
from typing import TYPE_CHECKING, Any

from pickplace.errors import InputError

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "group",
    "add_workcell_arg",
    "parse_floats",
    "parse_board",
    "PLANNER_NAMES",
    "DISTORTION_MODEL_NAMES",
    "DEFAULT_RANGE_RAD",
    "SCENE_DIFFICULTIES",
    "shipped_workcell_names",
    "PARAM_FLAGS",
    "flags",
    "emit",
]

# Library messages name parameters in backticks (`time_s`); the CLI shows the flag. A parameter not
# listed here is its own flag with dashes (`estimate_mount` -> --estimate-mount).
PARAM_FLAGS: dict[str, str] = {
    "time_s": "--time",
    "simplifier": "--simplifier",
    "object_name": "--object",
    "all_solutions": "--all",
    "n_distractors": "--distractors",
    "n_not_visible": "--not-visible",
    "n_mispaired": "--mispaired",
    "n_arm_covers": "--arm-covers",
    "joint_noise_rad": "--joint-noise-deg",
    "size_m": "--size-mm",
    "range_rad": "--range",
    "every_s": "--every",
    "max_motion_rad": "--max-motion-deg",
    "max_motion_m": "--max-motion-mm",
}
_PARAM = re.compile(r"`([a-z][a-z0-9_]*)`")


def flags(text: str) -> str:
    """A library message with its `parameter` names replaced by the CLI's flags."""
    return _PARAM.sub(lambda m: PARAM_FLAGS.get(m.group(1), "--" + m.group(1).replace("_", "-")), text)


def emit(result: Any) -> int:
    """Print a :class:`pickplace.stages.StageResult` as the CLI does; the exit status (0, or 1 if not ok)."""
    for line in result.lines:
        print(flags(line))
    for w in result.warnings:
        print(f"  warning: {flags(w)}", file=sys.stderr)
    return 0 if result.ok else 1


# What the parser shows (choices, defaults, help) without importing the library: building it must not
# load OMPL, Pinocchio or OpenCV (a second or more before --help answers). tests/cli/test_startup.py checks
# these against pickplace.planning.planners (PLANNERS, DEFAULT_RANGE_RAD) and
# pickplace.workcell.shipped_workcells.
DISTORTION_MODEL_NAMES: tuple[str, ...] = ("plumb_bob", "rational", "fisheye")
PLANNER_NAMES: tuple[str, ...] = (
    "aorrtc",
    "auto",
    "bfmt",
    "bitstar",
    "bkpiece1",
    "fmt",
    "informedrrtstar",
    "kpiece1",
    "lbkpiece1",
    "prm",
    "prmstar",
    "rrt",
    "rrtconnect",
    "rrtstar",
    "sorrtstar",
)
DEFAULT_RANGE_RAD = 0.5
SIMPLIFIER_NAMES: tuple[str, ...] = ("shortcut", "ompl")  # pickplace.planning.planners.SIMPLIFIERS
SCENE_DIFFICULTIES: tuple[str, ...] = ("easy", "cluttered", "hard")  # pickplace.sim.scene.DIFFICULTIES


def shipped_workcell_names() -> list[str]:
    """Names of the shipped workcells (``pickplace.workcells/*.yaml``), sorted."""
    return sorted(
        p.name[: -len(".yaml")]
        for p in resources.files("pickplace.workcells").iterdir()
        if p.name.endswith(".yaml")
    )


def group(sub: argparse._SubParsersAction, name: str, help: str) -> argparse._SubParsersAction:
    """The subparsers of a verb group (``calibrate``, ``simulate`` ...), created on first use.

    Several ``cmd_*`` modules add verbs to the same group through this. The groups are kept on
    ``sub`` itself: a module-level cache keyed by ``id(sub)`` handed a stale group to a new parser
    whenever a collected parser's id was reused (seen in CI as "conflicting subparser").
    """
    groups = sub.__dict__.setdefault("_pickplace_groups", {})
    if name not in groups:
        p = sub.add_parser(name, help=help, description=help)
        p.set_defaults(_group_parser=p)
        groups[name] = p.add_subparsers(dest=f"{name}_command", metavar="<verb>")
    return groups[name]


def add_workcell_arg(p: argparse.ArgumentParser, required: bool = False) -> None:
    p.add_argument(
        "--workcell",
        "-w",
        default=None,
        required=required,
        help="workcell YAML path or shipped name (default: ur5_table)",
    )


def parse_floats(text: str, what: str, n: int | None = None) -> np.ndarray:
    """Parse ``"1 2 3"`` or ``"1,2,3"`` into floats, with a one-line error naming the flag."""
    import numpy as np

    try:
        vals = np.array([float(t) for t in text.replace(",", " ").split()], dtype=float)
    except ValueError:
        raise InputError(f"{what}: expected numbers, got '{text}'") from None
    if n is not None and vals.size != n:
        raise InputError(f"{what}: expected {n} numbers, got {vals.size} in '{text}'")
    return vals


def parse_board(text: str) -> tuple[int, int] | None:
    """``9x6`` -> (9, 6) inner corners (cols, rows); ``auto`` -> None."""
    if text.strip().lower() == "auto":
        return None
    try:
        c, r = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise InputError(
            f"--board: expected COLSxROWS of inner corners (e.g. 9x6) or 'auto', got '{text}'"
        ) from None
    if c < 3 or r < 3:
        raise InputError(f"--board {text}: a chessboard needs at least 3x3 inner corners")
    return c, r
