"""The ``session`` stages: capture sessions made from files recorded elsewhere."""

from __future__ import annotations

from pathlib import Path

from pickplace.errors import InputError
from pickplace.stages._common import PathLike, WorkcellArg, load, need_dir
from pickplace.stages._result import StageResult

__all__ = ["session_import_stage"]


def session_import_stage(
    images: PathLike,
    poses: PathLike,
    convention: str,
    out: PathLike,
    workcell: WorkcellArg = None,
    *,
    board: tuple[int, int] | None = None,
    square: float | None = None,
    tool_frame: str | None = None,
) -> StageResult:
    """``session import``: a folder of stereo images + their tool poses -> a pose session.

    Parameters
    ----------
    images : path
        Folder with ``left/`` and ``right/`` images, paired in sorted order.
    poses : path
        One poses file for all (text/CSV, YAML, JSON) or a folder of one file per image
        (:mod:`pickplace.calibration.session_import`).
    convention : str
        The poses' convention (``m_quat_xyzw``, ``mm_abc_deg``, ``kuka``, ...).
    out : path
        The session folder to write (atomically).
    workcell : str or path, optional
        Gives the board (its marker) and the tool frame's name unless ``board``/``tool_frame``.
    board : (int, int), optional
        Inner corners (cols, rows), with ``square``.
    square : float, optional
        Square size of ``board``, metres.
    tool_frame : str, optional
        The frame the poses are of (recorded in ``session.yaml``).

    Returns
    -------
    StageResult
        ``outputs["session"]``; ``result``: the session as read back.
    """
    from pickplace.calibration.session import read_session
    from pickplace.calibration.session_import import import_pose_session

    images = need_dir("images", images)
    if (board is None) != (square is None):
        raise InputError("session import: give `board` and `square` together (or neither: the workcell's)")
    if board is not None:
        if not square > 0:
            raise InputError(f"`square` {square}: must be positive (metres)")
        cols, rows, sq = board[0], board[1], float(square)
        wc, spec = None, None
    else:
        wc = load(workcell, check_home=False)
        m = wc.marker
        if m is None:
            raise InputError(f"workcell {wc.name}: no 'marker' section — give `board` and `square`")
        cols, rows, sq = m.cols, m.rows, m.square_m
        spec = m.board.text() if m.is_charuco else None  # type: ignore[union-attr]
    if not Path(poses).exists():
        raise InputError(f"`poses` {poses}: file or folder not found")
    frame = tool_frame if tool_frame is not None else (wc.robot.tool_link if wc is not None else "")
    path = import_pose_session(
        images,
        poses,
        convention,
        out,
        (cols, rows, sq),
        tool_frame=frame,
        robot=wc.robot.name if wc is not None else "",
        inputs=[wc.path] if wc is not None and wc.path else None,
        board_spec=spec,
    )
    sess = read_session(path)
    lines = (
        f"imported {len(sess.samples)} samples (board {cols}x{rows}, square {sq:g} m, pose convention "
        f"{sess.pose_convention}) into {path}",
    )
    return StageResult({"session": Path(path)}, lines, (), sess)
