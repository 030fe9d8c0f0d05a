"""Shared helpers of the stage functions: inputs, workcells and parameter checks."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from pickplace.errors import InputError

if TYPE_CHECKING:
    from pickplace.workcell import Workcell

__all__: list[str] = []  # private helpers of the stage modules; nothing public here

PathLike = str | os.PathLike
WorkcellArg = str | os.PathLike | None


def load(workcell: WorkcellArg, **kw) -> Workcell:
    """The workcell named by a path or shipped name (``None``: the default), validated."""
    from pickplace.workcell import load_workcell

    return load_workcell(None if workcell is None else str(workcell), **kw)


def workcell_input(wc: Workcell) -> list[Path]:
    """The workcell file as an input path for :func:`pickplace.io.check_output_path` (if it has one)."""
    return [Path(wc.path)] if wc.path is not None else []


def positive(name: str, value: float) -> float:
    """``value`` if it is a finite number > 0, else an :class:`InputError` naming the parameter."""
    if not (isinstance(value, int | float) and value > 0 and value != float("inf")):
        raise InputError(f"`{name}`: must be positive, got {value}")
    return value


def non_negative(name: str, value: float) -> float:
    """``value`` if it is a finite number >= 0, else an :class:`InputError` naming the parameter."""
    if not (isinstance(value, int | float) and value >= 0 and value != float("inf")):
        raise InputError(f"`{name}`: must be >= 0, got {value}")
    return value


def need_dir(name: str, path: PathLike) -> Path:
    """``path`` as a Path if it is a folder, else an :class:`InputError` naming the parameter."""
    p = Path(path)
    if not p.is_dir():
        raise InputError(f"`{name}` {p}: folder not found")
    return p


def guard_output(out: PathLike, inputs: list[PathLike]) -> Path:
    """Refuse a file output that would replace an input, lie inside an input folder, or be in the way
    (:func:`pickplace.io.check_output_path`); called before the computation, so a bad ``out`` costs
    nothing and destroys nothing.
    """
    from pickplace.io import check_output_path

    return check_output_path(out, inputs)
