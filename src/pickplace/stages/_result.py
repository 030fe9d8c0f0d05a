"""What a stage function returns: the files it wrote, what the CLI prints, and its result object."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pickplace.errors import CheckFailed

__all__ = ["StageResult", "StageCheckFailed"]


@dataclass(frozen=True)
class StageResult:
    """The outcome of one stage (one ``pickplace`` verb run as a library call).

    Attributes
    ----------
    outputs : dict of str to Path
        The files and folders the stage wrote, by role (``"stereo"``, ``"report"`` ...).
    lines : tuple of str
        What the CLI prints on stdout, one line each.
    warnings : tuple of str
        Warnings the CLI prints on stderr.
    result : object, optional
        The library's result object (a calibration, a plan, a roadmap ...) where the caller may want it.
    ok : bool
        False when the stage ran and its check failed but it still wrote what it was asked to write
        (``workcell check`` with home in collision, ``calibrate stereo --force``); the CLI exits 1.
    """

    outputs: dict[str, Path] = field(default_factory=dict)
    lines: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()
    result: Any = None
    ok: bool = True


class StageCheckFailed(CheckFailed):
    """A stage's check failed; ``partial`` holds what it had to say (and wrote) before it stopped.

    Parameters
    ----------
    message : str
        What failed and what to do.
    partial : StageResult
        The lines and warnings up to the failure (the CLI prints them before the error) and any
        outputs written (a report that shows why).
    """

    def __init__(self, message: str, partial: StageResult) -> None:
        super().__init__(message)
        self.partial = partial
