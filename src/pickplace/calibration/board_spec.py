"""Calibration boards by name: chessboards and ChArUco boards, parsed from one spec string.

Spec strings (what ``--board`` takes)::

    9x6                                   chessboard, 9x6 inner corners (square size from --square)
    chessboard:9x6:0.025                  the same with its square size, metres
    charuco:11x8:0.030:0.022:DICT_5X5_100 ChArUco board of 11x8 *squares* (10x7 inner corners),
                                          square 30 mm, marker 22 mm, OpenCV dictionary DICT_5X5_100
    charuco:11x8:0.030:0.022:DICT_5X5_100:legacy
                                          a board printed by OpenCV < 4.6 (its older layout for an even
                                          number of rows)

A chessboard must be seen whole; a ChArUco board's corners are identified by the markers around them, so
a partly hidden board still gives the corners that are visible (:func:`detect_board_points` returns them
with their ids). The two kinds meet in :class:`BoardPoints`: the ids, pixels and board-frame points of the
corners found in one image.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from pickplace.errors import InputError

__all__ = ["BoardSpec", "BoardPoints", "parse_board_spec", "detect_board_points", "ARUCO_DICTIONARIES"]

#: The ArUco dictionaries OpenCV predefines, by the names ``cv2.aruco`` gives them.
ARUCO_DICTIONARIES: tuple[str, ...] = tuple(
    sorted(n for n in dir(cv2.aruco) if n.startswith("DICT_") and n.upper() == n)
)

_SIZE = re.compile(r"^(\d+)[xX](\d+)$")


@dataclass(frozen=True)
class BoardSpec:
    """A calibration board.

    Attributes
    ----------
    kind : str
        ``"chessboard"`` or ``"charuco"``.
    cols, rows : int
        Chessboard: inner corners. ChArUco: squares (the inner corners are ``cols - 1`` by ``rows - 1``).
    square_m : float or None
        Square side, metres (None: not given yet; :meth:`with_square` sets it).
    marker_m : float or None
        ChArUco marker side, metres.
    dictionary : str or None
        ChArUco: the OpenCV dictionary name (``DICT_5X5_100``).
    legacy : bool
        ChArUco: OpenCV's pre-4.6 layout.
    """

    kind: str
    cols: int
    rows: int
    square_m: float | None = None
    marker_m: float | None = None
    dictionary: str | None = None
    legacy: bool = False

    @property
    def inner(self) -> tuple[int, int]:
        """Inner corners ``(cols, rows)``."""
        if self.kind == "charuco":
            return self.cols - 1, self.rows - 1
        return self.cols, self.rows

    @property
    def n_corners(self) -> int:
        """Number of inner corners on the board."""
        c, r = self.inner
        return c * r

    def with_square(self, square_m: float | None) -> BoardSpec:
        """The spec with its square size set (a size given in the spec must agree)."""
        if square_m is None:
            return self
        if self.square_m is not None and abs(self.square_m - square_m) > 1e-9 * max(1.0, square_m):
            raise InputError(
                f"board {self.text()}: its square size {self.square_m:g} m differs from `square` {square_m:g}"
            )
        if self.kind == "charuco":
            return self  # the spec carries both sizes; a second square size is only a cross-check
        return BoardSpec(self.kind, self.cols, self.rows, float(square_m))

    def text(self) -> str:
        """The spec string that parses back to this spec."""
        if self.kind == "chessboard":
            base = f"{self.cols}x{self.rows}"
            return base if self.square_m is None else f"chessboard:{base}:{self.square_m:g}"
        s = f"charuco:{self.cols}x{self.rows}:{self.square_m:g}:{self.marker_m:g}:{self.dictionary}"
        return s + (":legacy" if self.legacy else "")

    def object_points(self) -> NDArray[np.float64]:
        """All inner corners in the board frame, ``(n_corners, 3)``, row-major, ``z = 0``.

        Chessboard: origin at the first inner corner. ChArUco: OpenCV's frame (origin at the board's outer
        corner), so corner ``k`` is ``charuco_board.getChessboardCorners()[k]``.
        """
        if self.square_m is None:
            raise InputError(f"board {self.text()}: give the square size (`square`)")
        if self.kind == "charuco":
            return np.asarray(self.charuco_board.getChessboardCorners(), dtype=np.float64).reshape(-1, 3)
        cols, rows = self.inner
        j, i = np.mgrid[0:rows, 0:cols]
        z = np.zeros(i.size)
        return np.column_stack([i.ravel() * self.square_m, j.ravel() * self.square_m, z])

    @cached_property
    def charuco_board(self) -> Any:
        """The ``cv2.aruco.CharucoBoard`` (ChArUco specs only)."""
        if self.kind != "charuco":
            raise ValueError("not a ChArUco board")
        d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, str(self.dictionary)))
        b = cv2.aruco.CharucoBoard((self.cols, self.rows), self.square_m, self.marker_m, d)
        if self.legacy:
            b.setLegacyPattern(True)
        return b

    def to_dict(self) -> dict[str, Any]:
        """The spec as plain data (what ``camera.yaml`` records)."""
        d: dict[str, Any] = {"kind": self.kind, "cols": self.cols, "rows": self.rows, "spec": self.text()}
        if self.square_m is not None:
            d["square_m"] = self.square_m
        if self.kind == "charuco":
            d.update(marker_m=self.marker_m, dictionary=self.dictionary, legacy=self.legacy)
        return d


def _positive(text: str, what: str, spec: str) -> float:
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not np.isfinite(v) or v <= 0:
        raise InputError(f"board '{spec}': the {what} must be a positive number of metres, got '{text}'")
    return v


def _size(text: str, spec: str, what: str, least: int) -> tuple[int, int]:
    m = _SIZE.match(text.strip())
    if not m:
        raise InputError(f"board '{spec}': expected COLSxROWS {what} (e.g. 9x6), got '{text}'")
    c, r = int(m.group(1)), int(m.group(2))
    if c < least or r < least:
        raise InputError(f"board '{spec}': at least {least}x{least} {what}")
    return c, r


def parse_board_spec(text: str, square_m: float | None = None) -> BoardSpec:
    """Parse a board spec string (see the module docstring).

    Parameters
    ----------
    text : str
        ``9x6``, ``chessboard:9x6:0.025`` or ``charuco:COLSxROWS:SQUARE:MARKER:DICT[:legacy]``.
    square_m : float, optional
        The square size given apart (``--square``); must agree with one in the spec.

    Returns
    -------
    BoardSpec

    Raises
    ------
    InputError
        The spec does not parse; the message says what the form is.
    """
    spec = text.strip()
    parts = spec.split(":")
    kind = parts[0].lower()
    if _SIZE.match(spec):
        cols, rows = _size(spec, spec, "inner corners", 3)
        return BoardSpec("chessboard", cols, rows).with_square(square_m)
    if kind == "chessboard" and len(parts) in (2, 3):
        cols, rows = _size(parts[1], spec, "inner corners", 3)
        sq = _positive(parts[2], "square size", spec) if len(parts) == 3 else None
        return BoardSpec("chessboard", cols, rows, sq).with_square(square_m)
    if kind == "charuco" and len(parts) in (5, 6):
        cols, rows = _size(parts[1], spec, "squares", 3)
        sq = _positive(parts[2], "square size", spec)
        mk = _positive(parts[3], "marker size", spec)
        if mk >= sq:
            raise InputError(
                f"board '{spec}': the marker ({mk:g} m) must be smaller than the square ({sq:g} m)"
            )
        name = parts[4].upper()
        if name not in ARUCO_DICTIONARIES:
            near = [d for d in ARUCO_DICTIONARIES if d.startswith(name[:8])] or list(ARUCO_DICTIONARIES[:4])
            raise InputError(
                f"board '{spec}': unknown ArUco dictionary '{parts[4]}' (e.g. {', '.join(near)})"
            )
        legacy = len(parts) == 6
        if legacy and parts[5].lower() != "legacy":
            raise InputError(f"board '{spec}': the optional last field is 'legacy', got '{parts[5]}'")
        b = BoardSpec("charuco", cols, rows, sq, mk, name, legacy)
        n_markers = (cols * rows) // 2
        d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, name))
        if d.bytesList.shape[0] < n_markers:
            raise InputError(
                f"board '{spec}': {name} has {d.bytesList.shape[0]} markers, the board needs {n_markers}"
            )
        return b.with_square(square_m)
    raise InputError(
        f"board '{spec}': expected COLSxROWS (chessboard inner corners), chessboard:COLSxROWS:SQUARE_M "
        "or charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT_NAME (e.g. charuco:11x8:0.030:0.022:DICT_5X5_100)"
    )


@dataclass(frozen=True)
class BoardPoints:
    """The board corners found in one image.

    Attributes
    ----------
    ids : ndarray, shape (N,), int
        Corner indices into :meth:`BoardSpec.object_points` (all of them, in order, for a chessboard).
    uv : ndarray, shape (N, 2), float64
        Pixel positions.
    markers : int
        ChArUco markers decoded in the image (0 for a chessboard).
    """

    ids: NDArray[np.intp]
    uv: NDArray[np.float64]
    markers: int = 0

    def __len__(self) -> int:
        return int(self.ids.size)


def _detect_charuco(gray: NDArray[np.uint8], spec: BoardSpec) -> BoardPoints | None:
    det = cv2.aruco.CharucoDetector(spec.charuco_board)
    cc, ci, _mc, mi = det.detectBoard(gray)
    n_markers = 0 if mi is None else int(np.asarray(mi).size)
    if cc is None or ci is None or len(ci) == 0:
        return BoardPoints(np.zeros(0, np.intp), np.zeros((0, 2)), n_markers) if n_markers else None
    ids = np.asarray(ci, dtype=np.intp).reshape(-1)
    uv = np.asarray(cc, dtype=np.float64).reshape(-1, 2)
    order = np.argsort(ids)
    return BoardPoints(ids[order], uv[order], n_markers)


def detect_board_points(
    image: str | Path | NDArray, spec: BoardSpec, chessboard_options: Any = None
) -> BoardPoints | None:
    """The corners of ``spec``'s board visible in one image.

    Parameters
    ----------
    image : path or ndarray
        Gray or BGR image.
    spec : BoardSpec
    chessboard_options : BoardDetectOptions, optional
        Passed to :func:`pickplace.calibration.board.detect_board`.

    Returns
    -------
    BoardPoints or None
        None when the board is not found. A ChArUco board gives the corners it could identify (possibly
        few, and ``markers`` > 0 with no corners when markers were seen but no corner between two of them).
    """
    from pickplace.calibration.board import detect_board, load_gray

    gray = load_gray(image)
    if spec.kind == "charuco":
        return _detect_charuco(gray, spec)
    det = detect_board(gray, spec.inner, chessboard_options)
    if det is None:
        return None
    return BoardPoints(np.arange(spec.n_corners, dtype=np.intp), det.corners)
