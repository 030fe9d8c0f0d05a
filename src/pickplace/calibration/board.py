"""Chessboard detection: ``findChessboardCornersSB`` first, the classic detector + ``cornerSubPix`` second.

Corners come back as ``(N, 2)`` float64 pixel arrays in OpenCV's row-major order (``N = cols * rows``,
corner ``k = r * cols + c``), matching :func:`board_points` (board frame: origin at the first inner
corner, x along the columns, y along the rows, z into the board).

Two traps handled here:

- ``findChessboardCornersSB`` given a pattern *smaller* than the printed board "succeeds" on a sub-grid.
  With ``BoardDetectOptions(check_larger=True)`` the detection also runs the detector with
  ``CALIB_CB_LARGER`` and records the bigger grid it sees in ``BoardDetection.larger_pattern``.
- A board whose inner-corner counts have the same parity (e.g. 8x6 or 9x7) looks the same after a
  180-degree turn, so the left and right detection of one pair can start at opposite corners.
  :func:`consistent_pair_order` re-orders the right detection to agree with the left one.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

from pickplace.errors import InputError

__all__ = [
    "BoardDetection",
    "BoardDetectOptions",
    "detect_board",
    "board_points",
    "board_symmetric",
    "grid_orders",
    "consistent_pair_order",
    "find_board_pattern",
    "load_gray",
    "draw_detection",
]

_SB_FLAGS = cv2.CALIB_CB_NORMALIZE_IMAGE | cv2.CALIB_CB_EXHAUSTIVE | cv2.CALIB_CB_ACCURACY
_CLASSIC_FLAGS = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE


@dataclass(frozen=True)
class BoardDetectOptions:
    """Options of :func:`detect_board`.

    Attributes
    ----------
    use_sb, use_classic : bool
        Which detectors to try (SB first).
    sb_flags, classic_flags : int
        OpenCV flags of each detector.
    subpix_criteria : tuple
        Termination criterion of ``cornerSubPix`` after the classic detector.
    subpix_window : int or None
        Half-size of the ``cornerSubPix`` window; None picks 0.4 x the smallest corner spacing,
        clipped to [2, 11]. OpenCV's C++ sample uses 11, which on the 640x480 sample images (squares
        of 20-30 px) reaches the neighbouring corners: mono RMS 0.41 / 0.46 px against 0.18 / 0.25 px
        with the adaptive window (measured, both with calibrateCamera on the 13 pairs).
    check_larger : bool
        Also look for a grid larger than ``pattern`` (costs one more SB run) and record it in
        ``BoardDetection.larger_pattern``: the sign of a wrong, too small ``--board``.
    refine_sb : bool
        Refine SB's corners with ``cornerSubPix`` too: on rendered boards with known corners SB alone
        is off by 0.10-0.24 px (mean), refined by 0.05 px, the same as the classic detector.
    sb_max_width : int or None
        Wider images are searched by SB at this width (``INTER_AREA``), the corners then refined with
        ``cornerSubPix`` at full resolution (full-resolution SB when that fails). On the simulator's
        1280x720 boards: the same corners (within 0.025 px; 0.044-0.085 px mean error against ground
        truth either way), 1.2-1.8x faster (medians on a 2-core machine at load 15, noisy).
    canonical : bool
        For boards without the 180-degree symmetry, turn the corner order so that the first inner
        square (between corners 0, 1, cols, cols+1) is the *white* one, i.e. the outer square at the
        board frame's (-x, -y) side is white: SB's own order, and the layout ``pickplace.sim`` prints
        (``BoardPrim(origin_black=False)``). SB and the classic detector start at opposite corners
        (measured on all 26 OpenCV sample images: SB on the white, classic on the black first
        square); without this a pair where only one image falls back to the classic detector would
        be 180 degrees inconsistent, and the board frame would flip between views.
    """

    use_sb: bool = True
    use_classic: bool = True
    sb_flags: int = _SB_FLAGS
    classic_flags: int = _CLASSIC_FLAGS
    subpix_criteria: tuple[int, int, float] = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 40, 1e-3)
    subpix_window: int | None = None
    refine_sb: bool = True
    sb_max_width: int | None = 1000
    check_larger: bool = False
    canonical: bool = True


@dataclass(frozen=True)
class BoardDetection:
    """Chessboard corners found in one image.

    Attributes
    ----------
    corners : ndarray, shape (N, 2), float64
        Pixel positions, OpenCV row-major order (``N = cols * rows``).
    pattern : tuple of int
        ``(cols, rows)`` inner corners.
    method : str
        ``"sb"`` or ``"classic"``.
    larger_pattern : tuple of int or None
        A grid larger than ``pattern`` seen in the same image (only with ``check_larger``).
    """

    corners: NDArray[np.float64]
    pattern: tuple[int, int]
    method: str
    larger_pattern: tuple[int, int] | None = None

    def grid(self) -> NDArray[np.float64]:
        """Corners as ``(rows, cols, 2)``."""
        cols, rows = self.pattern
        return self.corners.reshape(rows, cols, 2)

    def to_dict(self) -> dict[str, Any]:
        """The detection as plain data: ``corners`` (N, 2) as lists, pattern, method, larger_pattern."""
        return {
            "corners": self.corners.tolist(),
            "pattern": list(self.pattern),
            "method": self.method,
            "larger_pattern": None if self.larger_pattern is None else list(self.larger_pattern),
        }


def load_gray(image: str | Path | NDArray) -> NDArray[np.uint8]:
    """An image path or array as a single-channel uint8 array."""
    if isinstance(image, str | Path):
        im = cv2.imread(str(image), cv2.IMREAD_GRAYSCALE)
        if im is None:
            raise InputError(f"{image}: cannot read as an image")
        return im
    im = np.asarray(image)
    if im.ndim == 3:
        im = cv2.cvtColor(im, cv2.COLOR_BGRA2GRAY if im.shape[2] == 4 else cv2.COLOR_BGR2GRAY)
    if im.dtype != np.uint8:
        im = cv2.normalize(im, None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    return im


def board_points(pattern: tuple[int, int], square: float) -> NDArray[np.float64]:
    """Inner-corner positions in the board frame.

    Parameters
    ----------
    pattern : tuple of int
        ``(cols, rows)`` inner corners.
    square : float
        Square size (m, or any unit).

    Returns
    -------
    ndarray, shape (cols * rows, 3)
        Row-major (``k = r * cols + c``), ``z = 0``.
    """
    cols, rows = pattern
    j, i = np.mgrid[0:rows, 0:cols]
    return np.column_stack([i.ravel() * square, j.ravel() * square, np.zeros(i.size)]).astype(np.float64)


def board_symmetric(pattern: tuple[int, int]) -> bool:
    """True when the board looks the same after a 180-degree turn (inner-corner counts of one parity)."""
    cols, rows = pattern
    return (cols + rows) % 2 == 0


def _subpix_window(corners: NDArray[np.float64], pattern: tuple[int, int]) -> int:
    cols, rows = pattern
    g = corners.reshape(rows, cols, 2)
    d = [
        np.linalg.norm(np.diff(g, axis=1), axis=2).ravel(),
        np.linalg.norm(np.diff(g, axis=0), axis=2).ravel(),
    ]
    spacing = float(np.min(np.concatenate(d))) if cols * rows > 1 else 20.0
    return int(np.clip(spacing * 0.4, 2, 11))


def detect_board(
    image: str | Path | NDArray, pattern: tuple[int, int] | None, options: BoardDetectOptions | None = None
) -> BoardDetection | None:
    """Find a chessboard's inner corners.

    Parameters
    ----------
    image : path or ndarray
        Gray or BGR image.
    pattern : tuple of int or None
        ``(cols, rows)`` inner corners; ``None`` finds the biggest grid in the image (SB detector with
        ``CALIB_CB_LARGER``; the grid comes back as ``(max, min)`` when it can be transposed).
    options : BoardDetectOptions, optional

    Returns
    -------
    BoardDetection or None
        None when no detector finds the board.
    """
    opt = options or BoardDetectOptions()
    gray = load_gray(image)
    if pattern is None:
        return _detect_auto(gray, opt)
    pattern = (int(pattern[0]), int(pattern[1]))
    det: BoardDetection | None = None
    if opt.use_sb:
        c = None
        w = gray.shape[1]
        if opt.sb_max_width and w > opt.sb_max_width:
            f = opt.sb_max_width / w
            small = cv2.resize(gray, None, fx=f, fy=f, interpolation=cv2.INTER_AREA)
            c = _sb(small, pattern, opt.sb_flags)
            if c is not None:  # back to full-resolution pixels (pixel centres at integers)
                c = _subpix(gray, (c + 0.5) / f - 0.5, pattern, opt)
        if c is None:
            c = _sb(gray, pattern, opt.sb_flags)
            if c is not None and opt.refine_sb:
                c = _subpix(gray, c, pattern, opt)
        if c is not None:
            det = BoardDetection(c, pattern, "sb")
    if det is None and opt.use_classic:
        ok, c = cv2.findChessboardCorners(gray, pattern, flags=opt.classic_flags)
        if ok and c is not None and c.size == 2 * pattern[0] * pattern[1]:
            c = _subpix(gray, np.asarray(c, dtype=np.float64).reshape(-1, 2), pattern, opt)
            det = BoardDetection(c, pattern, "classic")
    if det is not None and opt.canonical and not board_symmetric(pattern):
        det = _canonical_order(gray, det)
    if det is not None and opt.check_larger:
        big = _largest_grid(gray, (3, 3), opt.sb_flags)
        if big is not None and big[0] * big[1] > pattern[0] * pattern[1]:
            det = replace(det, larger_pattern=big)
    return det


def _sb(gray: NDArray[np.uint8], pattern: tuple[int, int], flags: int) -> NDArray[np.float64] | None:
    if min(pattern) < 3:  # OpenCV raises for these
        return None
    ok, c = cv2.findChessboardCornersSB(gray, pattern, flags=flags)
    if ok and c is not None and c.size == 2 * pattern[0] * pattern[1]:
        return np.asarray(c, dtype=np.float64).reshape(-1, 2)
    return None


def _subpix(
    gray: NDArray[np.uint8], c: NDArray[np.float64], pattern: tuple[int, int], opt: BoardDetectOptions
) -> NDArray[np.float64]:
    w = opt.subpix_window or _subpix_window(c, pattern)
    out = cv2.cornerSubPix(
        gray, c.astype(np.float32).reshape(-1, 1, 2), (w, w), (-1, -1), opt.subpix_criteria
    )
    return np.asarray(out, dtype=np.float64).reshape(-1, 2)


def _square_brightness(gray: NDArray[np.uint8], g: NDArray[np.float64], r: int, c: int) -> float:
    """Mean gray level near the centre of the square between corners (r, c) and (r+1, c+1)."""
    quad = g[r : r + 2, c : c + 2].reshape(-1, 2)
    centre = quad.mean(axis=0)
    half = max(1.0, 0.25 * float(np.min(np.linalg.norm(quad - centre, axis=1))))
    size = (int(2 * half) | 1, int(2 * half) | 1)
    patch = cv2.getRectSubPix(gray, size, (float(centre[0]), float(centre[1])))
    return float(np.mean(patch))


def _canonical_order(gray: NDArray[np.uint8], det: BoardDetection) -> BoardDetection:
    cols, rows = det.pattern
    if cols < 3 or rows < 2:
        return det
    g = det.grid()
    first = _square_brightness(gray, g, 0, 0)
    nxt = _square_brightness(gray, g, 0, 1)
    if first >= nxt:
        return det
    return replace(det, corners=det.corners[::-1].copy())


def _largest_grid(gray: NDArray[np.uint8], start: tuple[int, int], flags: int) -> tuple[int, int] | None:
    """``(cols, rows)`` of the whole grid around the one SB finds with ``CALIB_CB_LARGER``.

    SB with ``CALIB_CB_LARGER`` alone stops early on large boards with small squares: on a rendered
    28x17 board with 12 px squares it returned 8x3, 14x3 or a broken 29x3 grid (and differs from run to
    run), as on a real 28x17 board (3x3, 17x4). Its grid is only the seed: a regular 2x2 block of it
    whose corners are all chessboard saddles (else of a plain SB sub-grid) is grown row by row and
    column by column (extrapolate, ``cornerSubPix``, saddle test) until the next row in every direction
    is no longer a row of inner corners (the outer squares' edge and the white margin are not saddles).
    """
    try:
        ok, c, meta = cv2.findChessboardCornersSBWithMeta(gray, start, flags=flags | cv2.CALIB_CB_LARGER)
    except cv2.error:
        return None
    if not ok or c is None or meta is None:
        return None
    rows, cols = meta.shape[:2]
    g = np.asarray(c, dtype=np.float64).reshape(rows, cols, 2)
    if min(rows, cols) >= 3 and _mostly_saddles(gray, g):  # SB's grid is sound: grow it (usually by nothing)
        grown = _grow_grid(gray, g)
        if min(grown.shape[:2]) >= 3:
            return int(grown.shape[1]), int(grown.shape[0])
    # SB's grid varies from run to run on such boards, and can come back two rows high: seed from a
    # regular block instead
    block = _seed_block(gray, g) if min(rows, cols) >= 2 else None
    for pat in ((4, 4), (3, 3)):  # no usable block: a plain SB sub-grid (the trap, used as a seed)
        if block is not None:
            break
        sub = _sb(gray, pat, flags)
        if sub is not None:
            block = _seed_block(gray, sub.reshape(pat[1], pat[0], 2))
    if block is None:
        return None
    g = _grow_grid(gray, block)
    if min(g.shape[:2]) < 3:
        return None
    return int(g.shape[1]), int(g.shape[0])


def _quadrant_means(gray: NDArray[np.uint8], p: NDArray, u: NDArray, v: NDArray, half: int) -> list[float]:
    """Mean gray levels at the centres of the four squares around ``p`` (steps ``u``, ``v``):
    (+u+v, -u-v, +u-v, -u+v).
    """
    size = (2 * half + 1, 2 * half + 1)
    out = []
    for su, sv in ((1, 1), (-1, -1), (1, -1), (-1, 1)):
        q = p + 0.5 * su * u + 0.5 * sv * v
        out.append(float(np.mean(cv2.getRectSubPix(gray, size, (float(q[0]), float(q[1]))))))
    return out


def _is_saddle(gray: NDArray[np.uint8], p: NDArray, u: NDArray, v: NDArray) -> bool:
    """Whether ``p`` is an inner chessboard corner: the diagonal squares alike, the others opposite."""
    h, w = gray.shape[:2]
    step = float(min(np.linalg.norm(u), np.linalg.norm(v)))
    if step < 3 or not (step <= p[0] < w - step and step <= p[1] < h - step):
        return False
    a, b, c, d = _quadrant_means(gray, p, u, v, max(1, int(0.15 * step)))
    lo, hi = min(a, b, c, d), max(a, b, c, d)
    if hi - lo < 30.0:
        return False
    m = 0.3 * (hi - lo)
    return min(a, b) > max(c, d) + m or min(c, d) > max(a, b) + m


def _adjacent(gray: NDArray[np.uint8], p: NDArray, q: NDArray, w: NDArray) -> bool:
    """Whether corners ``p`` and ``q`` are neighbours: the edge between them separates a black and a white
    square (across the step ``w``); corners two squares apart have a corner between them instead.
    """
    m = 0.5 * (p + q)
    step = float(np.linalg.norm(q - p))
    half = max(1, int(0.15 * step))
    a, b = (
        float(np.mean(cv2.getRectSubPix(gray, (2 * half + 1, 2 * half + 1), (float(x[0]), float(x[1])))))
        for x in (m + 0.5 * w, m - 0.5 * w)
    )
    return abs(a - b) > 30.0


def _saddle_mask(gray: NDArray[np.uint8], g: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Which corners of grid ``g`` (rows, cols, 2) are chessboard saddles (rows, cols)."""
    rows, cols = g.shape[:2]
    gu, gv = np.gradient(g, axis=1), np.gradient(g, axis=0)
    return np.array(
        [[_is_saddle(gray, g[r, k], gu[r, k], gv[r, k]) for k in range(cols)] for r in range(rows)]
    )


def _mostly_saddles(gray: NDArray[np.uint8], g: NDArray[np.float64]) -> bool:
    """Whether grid ``g`` is a sound grid of inner corners: 90 % saddles, every column and row step
    between neighbours (no skipped rows).
    """
    rows, cols = g.shape[:2]
    if rows < 2 or cols < 2 or _saddle_mask(gray, g).mean() < 0.9:
        return False
    r, k = rows // 2, cols // 2
    r0, k0 = min(r, rows - 2), min(k, cols - 2)
    u, v = g[r0, k0 + 1] - g[r0, k0], g[r0 + 1, k0] - g[r0, k0]
    return _adjacent(gray, g[r0, k0], g[r0, k0 + 1], v) and _adjacent(gray, g[r0, k0], g[r0 + 1, k0], u)


def _seed_block(gray: NDArray[np.uint8], g: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """A 2x2 block of grid ``g`` (rows, cols, 2), nearest its centre, of saddle corners forming a
    parallelogram (SB's larger grids can skip every other row: such a lattice fails the saddle test).
    """
    rows, cols = g.shape[:2]
    if rows < 2 or cols < 2:
        return None
    ok = _saddle_mask(gray, g)
    best, best_d = None, np.inf
    for r in range(rows - 1):
        for k in range(cols - 1):
            b = g[r : r + 2, k : k + 2]
            if not ok[r : r + 2, k : k + 2].all():
                continue
            u, v = b[0, 1] - b[0, 0], b[1, 0] - b[0, 0]
            step = min(np.linalg.norm(u), np.linalg.norm(v))
            if step < 3 or np.linalg.norm(b[0, 0] + b[1, 1] - b[0, 1] - b[1, 0]) > 0.25 * step:
                continue
            if not all(
                _adjacent(gray, p, q, w)
                for p, q, w in (
                    (b[0, 0], b[0, 1], v),
                    (b[1, 0], b[1, 1], v),
                    (b[0, 0], b[1, 0], u),
                    (b[0, 1], b[1, 1], u),
                )
            ):
                continue
            dist = abs(r + 0.5 - (rows - 1) / 2) + abs(k + 0.5 - (cols - 1) / 2)
            if dist < best_d:
                best, best_d = b.copy(), dist
    return best


def _grow_right(gray: NDArray[np.uint8], g: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """``g`` (rows, cols, 2) with one more column on its right, or None when that is not a column of
    inner corners (fewer than 90 % saddles).
    """
    u = g[:, -1] - g[:, -2]
    new = g[:, -1] + u
    step = float(np.median(np.linalg.norm(u, axis=1)))
    h, w = gray.shape[:2]
    if step < 3 or not np.all((new > -step) & (new < np.array([w, h]) + step)):
        return None
    win = int(np.clip(0.3 * step, 2, 10))
    crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 30, 1e-2)
    inside = np.all((new >= win + 1) & (new < np.array([w, h]) - win - 1), axis=1)
    ref = new.copy()
    if inside.any():
        pts = new[inside].astype(np.float32).reshape(-1, 1, 2)
        ref[inside] = cv2.cornerSubPix(gray, pts, (win, win), (-1, -1), crit).reshape(-1, 2)
    v = np.gradient(ref, axis=0) if len(ref) > 1 else g[1:2, -1] - g[0:1, -1]
    good = np.array(
        [
            inside[i]
            and np.linalg.norm(ref[i] - new[i]) < 0.35 * step
            and _is_saddle(gray, ref[i], u[i], v[i])
            and _adjacent(gray, g[i, -1], ref[i], v[i])
            for i in range(len(new))
        ]
    )
    if good.mean() < 0.9:
        return None
    col = np.where(good[:, None], ref, new)
    return np.concatenate([g, col[:, None]], axis=1)


def _grow_grid(gray: NDArray[np.uint8], g: NDArray[np.float64], max_side: int = 100) -> NDArray[np.float64]:
    """Grow grid ``g`` (rows, cols, 2) in all four directions while the next row or column is one of
    inner corners.
    """
    views = [  # to the grid's own orientation and back, for growing right, left, down, up
        (lambda a: a, lambda a: a),
        (lambda a: a[:, ::-1], lambda a: a[:, ::-1]),
        (lambda a: a.transpose(1, 0, 2), lambda a: a.transpose(1, 0, 2)),
        (lambda a: a.transpose(1, 0, 2)[:, ::-1], lambda a: a[:, ::-1].transpose(1, 0, 2)),
    ]
    grown = True
    while grown and max(g.shape[:2]) < max_side:
        grown = False
        for fwd, back in views:
            nxt = _grow_right(gray, np.ascontiguousarray(fwd(g)))
            if nxt is not None:
                g, grown = np.ascontiguousarray(back(nxt)), True
    return g


def _detect_auto(gray: NDArray[np.uint8], opt: BoardDetectOptions) -> BoardDetection | None:
    # SB with CALIB_CB_LARGER differs from run to run on large boards with small squares: on a rendered
    # 28x17 board it found no usable grid in 3 of 15 runs (1 s each); a few more tries make a miss rare
    big = None
    for _ in range(4):
        big = _largest_grid(gray, (3, 3), opt.sb_flags)
        if big is not None:
            break
    if big is None:
        return None
    pat = (max(big), min(big))
    det = detect_board(gray, pat, replace(opt, check_larger=False))
    return det


def find_board_pattern(
    images: Iterable[str | Path | NDArray],
    min_fraction: float = 0.3,
    options: BoardDetectOptions | None = None,
) -> tuple[int, int]:
    """The inner-corner grid ``(cols, rows)`` (``cols >= rows``) of the board shown in a set of images.

    Each image's biggest grid is found with ``CALIB_CB_LARGER`` and grown to the whole board (see
    :func:`_largest_grid`); partial views give smaller grids, so the answer is the biggest grid seen in
    at least ``min_fraction`` of the images where a grid was seen, and in two of them.

    Raises
    ------
    InputError
        When no chessboard is found in any image, or when no grid is seen in two images (and
        ``min_fraction`` of them): the size cannot be told, give it.
    """
    opt = options or BoardDetectOptions()
    seen: Counter[tuple[int, int]] = Counter()
    n = 0
    for im in images:
        n += 1
        big = _largest_grid(load_gray(im), (3, 3), opt.sb_flags)
        if big is not None:
            seen[(max(big), min(big))] += 1
    if not seen:
        raise InputError(
            f"`board` auto: no chessboard found in any of {n} images — "
            "check the images or give `board` COLSxROWS"
        )
    total = sum(seen.values())
    if total == 1:
        return next(iter(seen))
    frequent = [p for p, k in seen.items() if k >= max(2, min_fraction * total)]
    if not frequent:
        saw = ", ".join(f"{c}x{r} in {k}" for (c, r), k in seen.most_common())
        raise InputError(
            f"board auto: cannot tell the board's size — the biggest grids of {total} images disagree "
            f"({saw}); give the size (board=(cols, rows), `board` COLSxROWS inner corners)"
        )
    return max(frequent, key=lambda p: (p[0] * p[1], seen[p]))


def grid_orders(pattern: tuple[int, int]) -> list[NDArray[np.intp]]:
    """Index permutations of a grid's corners that map the board onto itself (identity first).

    A non-square grid has 4 (identity, 180-degree turn, two mirrors); a square one 8 (the mirrors and
    transposes a detector may produce for it). Each entry ``p`` reorders corners as ``corners[p]``.
    """
    cols, rows = pattern
    idx = np.arange(cols * rows).reshape(rows, cols)
    cands = [idx, idx[::-1, ::-1], idx[:, ::-1], idx[::-1, :]]
    if cols == rows:
        t = idx.T
        cands += [t, t[::-1, ::-1], t[:, ::-1], t[::-1, :]]
    return [c.ravel().copy() for c in cands]


def _grid_axes(corners: NDArray[np.float64], pattern: tuple[int, int]) -> tuple[NDArray, NDArray]:
    cols, rows = pattern
    g = corners.reshape(rows, cols, 2)
    ax_c = np.mean(np.diff(g, axis=1).reshape(-1, 2), axis=0)
    ax_r = np.mean(np.diff(g, axis=0).reshape(-1, 2), axis=0)
    return ax_c / (np.linalg.norm(ax_c) + 1e-12), ax_r / (np.linalg.norm(ax_r) + 1e-12)


def consistent_pair_order(
    det_left: BoardDetection, det_right: BoardDetection, F: ArrayLike | None = None
) -> BoardDetection:
    """Re-order the right detection so its corner ``k`` is the same board corner as the left one's.

    Parameters
    ----------
    det_left, det_right : BoardDetection
        Detections of one board in the left and right image of a pair (same pattern).
    F : array-like, shape (3, 3), optional
        Fundamental matrix (``x_r^T F x_l = 0``, raw pixels are fine for this test). When given, the
        order with the smallest mean point-to-epipolar-line distance wins; without it, the order whose
        grid axes (column and row directions in the image) agree best with the left image's wins,
        which holds for any rig whose cameras are turned less than 90 degrees against each other
        about their optical axes (with ``F``, orders whose axes point backwards are excluded too).

    Returns
    -------
    BoardDetection
        ``det_right`` itself, or a re-ordered copy.
    """
    if det_left.pattern != det_right.pattern:
        raise ValueError(f"patterns differ: {det_left.pattern} vs {det_right.pattern}")
    orders = grid_orders(det_left.pattern)
    ul = det_left.corners
    al = _grid_axes(ul, det_left.pattern)
    agree = []
    for p in orders:
        ar = _grid_axes(det_right.corners[p], det_right.pattern)
        agree.append(float(al[0] @ ar[0] + al[1] @ ar[1]))
    best = int(np.argmax(agree))
    if F is not None:
        # a mirror of the grid along the epipolar direction keeps every corner on its epipolar line,
        # so the epipolar test only chooses among orders whose axes do not point backwards
        F = np.asarray(F, dtype=float).reshape(3, 3)
        lines = np.column_stack([ul, np.ones(len(ul))]) @ F.T  # epipolar lines in the right image
        norm = np.linalg.norm(lines[:, :2], axis=1) + 1e-12
        allowed = [i for i, a in enumerate(agree) if a > 0.0] or list(range(len(orders)))
        dist = {}
        for i in allowed:
            ur = det_right.corners[orders[i]]
            dist[i] = float(np.mean(np.abs(np.sum(lines[:, :2] * ur, axis=1) + lines[:, 2]) / norm))
        best = min(dist, key=dist.get)
    if best == 0:
        return det_right
    return replace(det_right, corners=det_right.corners[orders[best]].copy())


def draw_detection(image: NDArray, det: BoardDetection | None, found: bool = True) -> NDArray[np.uint8]:
    """A BGR copy of ``image`` with the detected corners drawn (OpenCV's coloured grid)."""
    im = np.asarray(image)
    out = cv2.cvtColor(im, cv2.COLOR_GRAY2BGR) if im.ndim == 2 else im.copy()
    if det is not None:
        cv2.drawChessboardCorners(out, det.pattern, det.corners.astype(np.float32).reshape(-1, 1, 2), found)
    return out
