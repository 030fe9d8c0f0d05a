"""``pickplace session import``: a folder of images plus robot poses as a capture session."""

from __future__ import annotations

import argparse

from pickplace.cli._common import add_workcell_arg, emit, group, parse_board

ORDER = 33


def register(sub: argparse._SubParsersAction) -> None:
    g = group(sub, "session", "capture sessions made from files recorded elsewhere")
    p = g.add_parser(
        "import",
        help="a folder of stereo images + tool poses -> a pose session",
        description="Make a pose session from DIR/left/* and DIR/right/* (paired in sorted order) and "
        "their tool poses: one file for all (text/CSV/YAML/JSON, one pose per line or 4x4 blocks) or "
        "a folder of one file per image (paired by stem, else in sorted order). See docs/formats.md.",
    )
    p.add_argument("--images", required=True, help="folder with left/ and right/ images")
    p.add_argument("--poses", required=True, help="poses file, or folder of one poses file per image")
    p.add_argument(
        "--convention",
        required=True,
        help="pose convention: m_quat_xyzw, mm_quat_wxyz (abb), m_rotvec (ur), mm_abc_deg (kuka), "
        "m_rpy, m_rpy_deg, m_matrix, mm_... (docs/formats.md)",
    )
    p.add_argument("--out", required=True, help="session folder to write")
    add_workcell_arg(p)
    p.add_argument("--board", help="chessboard COLSxROWS inner corners (default: the workcell's marker)")
    p.add_argument("--square", type=float, help="square size of --board, metres")
    p.add_argument("--tool-frame", help="the frame the poses are of (default: the workcell's tool link)")
    p.set_defaults(func=run_import)


def run_import(args: argparse.Namespace) -> int:
    from pickplace.stages import session_import_stage

    board = parse_board(args.board) if args.board else None
    res = session_import_stage(
        args.images,
        args.poses,
        args.convention,
        args.out,
        args.workcell,
        board=board,
        square=args.square,
        tool_frame=args.tool_frame,
    )
    return emit(res)
