"""ORB features, FLANN-LSH matching with Lowe's ratio test, and RANSAC homographies.

This module is the one place where OpenCV's feature objects and odd cases are handled:

- an image (or mask) with no keypoints gives ``None`` descriptors: returned as an empty ``(0, 32)`` uint8
  array, never ``None``;
- ``knnMatch`` may return lists shorter than ``k`` (a query with one or no neighbour): such queries are
  dropped, never indexed;
- ``knnMatch`` with ``k`` above the train descriptor count asserts: ``k`` is clipped, and a train set with
  fewer than 2 descriptors has no ratio test and gives no match;
- FLANN's LSH index (``algorithm=6``; there is no ``cv2.FLANN_INDEX_LSH`` constant) wants contiguous uint8
  descriptors;
- ``KeyPoint`` / ``DMatch`` objects become arrays here: points ``(N, 2)`` float64, matches ``(Q, 2)`` int
  index pairs ``[query, train]`` (as scikit-image's ``match_descriptors``).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "FLANN_INDEX_LSH",
    "Features",
    "HomographyResult",
    "orb_features",
    "make_matcher",
    "match",
    "DescriptorIndex",
    "find_homography",
    "perspective_transform",
    "is_convex_quad",
]

FLANN_INDEX_LSH = 6
"""FLANN's LSH index id (OpenCV's Python module has no constant for it)."""

_DESC_BYTES = 32  # ORB descriptor length in bytes


@dataclass(frozen=True)
class Features:
    """Keypoints and descriptors of one image.

    Attributes
    ----------
    points : ndarray, shape (N, 2), float64
        Keypoint positions (x, y) in pixels of the image given to :func:`orb_features`.
    descriptors : ndarray, shape (N, 32), uint8
        ORB descriptors (empty ``(0, 32)`` when no keypoint was found).
    sizes : ndarray, shape (N,), float64
        Keypoint diameters (pixels; NaN when :func:`orb_features` was asked for no ``geometry``).
    angles : ndarray, shape (N,), float64
        Keypoint orientations (degrees; NaN likewise).
    """

    points: NDArray[np.float64]
    descriptors: NDArray[np.uint8]
    sizes: NDArray[np.float64]
    angles: NDArray[np.float64]

    def __len__(self) -> int:
        return int(self.points.shape[0])

    @staticmethod
    def empty() -> Features:
        """No features: arrays of length 0 with the shapes and dtypes of real ones."""
        return Features(np.zeros((0, 2)), np.zeros((0, _DESC_BYTES), np.uint8), np.zeros(0), np.zeros(0))

    def transformed(self, scale: float = 1.0, offset: ArrayLike = (0.0, 0.0)) -> Features:
        """The same features with points mapped ``p -> p * scale + offset`` (e.g. ROI to full image)."""
        off = np.asarray(offset, dtype=float).reshape(1, 2)
        return Features(self.points * scale + off, self.descriptors, self.sizes * scale, self.angles)

    @staticmethod
    def concatenate(parts: list[Features]) -> Features:
        """The features of several parts (e.g. regions of interest) as one set; empty parts are skipped."""
        parts = [p for p in parts if len(p)]
        if not parts:
            return Features.empty()
        return Features(
            np.vstack([p.points for p in parts]),
            np.ascontiguousarray(np.vstack([p.descriptors for p in parts])),
            np.concatenate([p.sizes for p in parts]),
            np.concatenate([p.angles for p in parts]),
        )


@dataclass(frozen=True)
class HomographyResult:
    """A RANSAC homography between matched points.

    Attributes
    ----------
    H : ndarray, shape (3, 3) or None
        Maps source points to destination points (``dst ~ H @ src``); None when not found.
    inliers : ndarray, shape (Q,), bool
        Inlier flag per match given to :func:`find_homography`.
    n_inliers : int
    reason : str
        Empty when found, otherwise why not (too few matches, degenerate).
    """

    H: NDArray[np.float64] | None
    inliers: NDArray[np.bool_]
    n_inliers: int
    reason: str = ""

    @property
    def found(self) -> bool:
        """True when a homography was accepted."""
        return self.H is not None

    def to_dict(self) -> dict:
        """The result as plain data (``H`` (3, 3) as nested lists or None)."""
        return {
            "H": None if self.H is None else self.H.tolist(),
            "n_inliers": self.n_inliers,
            "reason": self.reason,
        }


def _gray(image: NDArray) -> NDArray[np.uint8]:
    img = np.asarray(image)
    if img.ndim == 3:
        img = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY if img.shape[2] == 3 else cv2.COLOR_BGRA2GRAY)
    if img.dtype != np.uint8:
        img = np.clip(img, 0, 255).astype(np.uint8)
    return img


def orb_features(
    image: NDArray,
    mask: NDArray | None = None,
    n: int = 1000,
    *,
    scale_factor: float = 1.2,
    n_levels: int = 8,
    edge_threshold: int = 31,
    fast_threshold: int = 20,
    patch_size: int = 31,
    geometry: bool = True,
) -> Features:
    """ORB keypoints and descriptors.

    Parameters
    ----------
    image : ndarray, shape (H, W) or (H, W, 3), uint8
        Gray or BGR image.
    mask : ndarray, shape (H, W), optional
        Non-zero where keypoints may lie.
    n : int
        Maximum number of features.
    scale_factor, n_levels, edge_threshold, fast_threshold, patch_size
        ``cv2.ORB_create`` parameters.
    geometry : bool
        Read the keypoints' sizes and angles (a Python loop over the keypoints, ~0.1 ms per 400);
        False leaves them NaN.

    Returns
    -------
    Features
        Possibly empty (never ``None`` descriptors).
    """
    gray = _gray(image)
    m = None
    if mask is not None:
        m = np.asarray(mask)
        if m.shape[:2] != gray.shape[:2]:
            raise ValueError(f"mask shape {m.shape[:2]} differs from image shape {gray.shape[:2]}")
        if m.dtype != np.uint8:  # (ORB takes any non-zero byte as inside)
            m = (m > 0).astype(np.uint8) * 255
        if not m.any():
            return Features.empty()
    orb = cv2.ORB_create(
        nfeatures=int(n),
        scaleFactor=scale_factor,
        nlevels=n_levels,
        edgeThreshold=edge_threshold,
        fastThreshold=fast_threshold,
        patchSize=patch_size,
    )
    kps, desc = orb.detectAndCompute(gray, m)
    if desc is None or not kps:
        return Features.empty()
    # KeyPoint_convert in C++: a Python loop over k.pt costs ~1 ms per thousand keypoints
    pts = np.asarray(cv2.KeyPoint_convert(kps), dtype=np.float64).reshape(-1, 2)
    if geometry:
        sizes = np.fromiter((k.size for k in kps), np.float64, len(kps))
        angles = np.fromiter((k.angle for k in kps), np.float64, len(kps))
    else:
        sizes = angles = np.full(len(kps), np.nan)
    return Features(pts, np.ascontiguousarray(desc, dtype=np.uint8), sizes, angles)


def make_matcher(
    table_number: int = 6, key_size: int = 12, multi_probe_level: int = 1, checks: int = 50
) -> cv2.FlannBasedMatcher:
    """A FLANN matcher with an LSH index for binary descriptors."""
    index = {
        "algorithm": FLANN_INDEX_LSH,
        "table_number": table_number,
        "key_size": key_size,
        "multi_probe_level": multi_probe_level,
    }
    return cv2.FlannBasedMatcher(index, {"checks": checks})


def _as_desc(d: ArrayLike | None) -> NDArray[np.uint8]:
    if d is None:
        return np.zeros((0, _DESC_BYTES), np.uint8)
    a = np.asarray(d)
    if a.size == 0:
        return np.zeros((0, a.shape[1] if a.ndim == 2 else _DESC_BYTES), np.uint8)
    if a.dtype != np.uint8:
        raise ValueError(f"binary (uint8) descriptors expected for LSH matching, got {a.dtype}")
    return np.ascontiguousarray(a.reshape(len(a), -1))


def match(
    desc_query: ArrayLike | None,
    desc_train: ArrayLike | None,
    ratio: float = 0.75,
    matcher: cv2.DescriptorMatcher | None = None,
    one_to_one: bool = False,
) -> NDArray[np.intp]:
    """Match binary descriptors with FLANN-LSH and Lowe's ratio test.

    Parameters
    ----------
    desc_query, desc_train : array-like, shape (Q, 32) and (T, 32), uint8, or None
    ratio : float
        Keep a match when its distance is below ``ratio`` times the second-best distance.
    matcher : cv2.DescriptorMatcher, optional
        Defaults to :func:`make_matcher` (LSH ``table_number=6, key_size=12, multi_probe_level=1``).
    one_to_one : bool
        Use each train descriptor at most once: of several queries matched to it, the one with the
        smallest distance is kept (repeated texture otherwise gives many-to-one matches).

    Returns
    -------
    ndarray, shape (M, 2), intp
        ``[query_index, train_index]`` per accepted match (empty ``(0, 2)`` when none).
    """
    q = _as_desc(desc_query)
    t = _as_desc(desc_train)
    empty = np.zeros((0, 2), np.intp)
    # the ratio test needs two neighbours; k above the train count asserts inside OpenCV
    if len(q) == 0 or len(t) < 2:
        return empty
    m = matcher if matcher is not None else make_matcher()
    try:
        knn = m.knnMatch(q, t, k=2)
    except cv2.error:
        return empty
    return _ratio_filter(knn, ratio, one_to_one)


def _ratio_filter(knn, ratio: float, one_to_one: bool) -> NDArray[np.intp]:
    # the DMatch fields read in one pass (LSH may find fewer neighbours than asked for: such queries
    # are dropped), the ratio test on arrays
    rows = [(p[0].queryIdx, p[0].trainIdx, p[0].distance, p[1].distance) for p in knn if len(p) >= 2]
    if not rows:
        return np.zeros((0, 2), np.intp)
    a = np.array(rows, dtype=np.float64)
    ok = a[:, 2] < ratio * a[:, 3]
    if not ok.any():
        return np.zeros((0, 2), np.intp)
    return _one_to_one(a[ok, :2].astype(np.intp), a[ok, 2], one_to_one)


def _one_to_one(out: NDArray[np.intp], dists: NDArray, one_to_one: bool) -> NDArray[np.intp]:
    if one_to_one and len(out):
        order = np.argsort(dists, kind="stable")
        _, first = np.unique(out[order, 1], return_index=True)
        out = out[np.sort(order[first])]
    return out


class DescriptorIndex:
    """A FLANN-LSH index over a fixed train descriptor set (e.g. an object template), built once and
    queried many times (``match`` rebuilds the index on every call); or, with ``exact``, the exact
    nearest neighbours by a compiled brute-force Hamming search.

    For 32-byte descriptors (ORB) and keys of at most 16 bits the LSH search is FLANN's, compiled
    (``_kernels.lsh_knn2`` on the tables of :func:`_lsh_tables`, drawn from OpenCV's RNG as FLANN draws
    them): the same neighbours as ``cv2.flann_Index`` from the same seed, in a third of the time of its
    ``knnSearch`` and a fifth of ``FlannBasedMatcher.knnMatch`` with its DMatch objects; other
    descriptors use ``cv2.flann_Index``.

    Parameters
    ----------
    descriptors : array-like, shape (T, 32), uint8
    table_number, key_size, multi_probe_level : int
        LSH parameters (see :func:`make_matcher`).
    seed : int or None
        Seeds OpenCV's RNG before the index is built (LSH draws its hash functions from it), so that
        the same descriptors give the same matches; None leaves the RNG alone.
    exact : bool
        Exact search instead of LSH: on a template's ~900 descriptors it takes a third of LSH's time
        with its ratio test (600 queries: ~1 vs ~3 ms; ``cv2.BFMatcher`` 9.7 ms), and the ratio test
        sees the true second neighbour (LSH may miss it, and then passes or drops a match wrongly).
    """

    def __init__(
        self,
        descriptors: ArrayLike | None,
        table_number: int = 6,
        key_size: int = 12,
        multi_probe_level: int = 1,
        seed: int | None = 0,
        exact: bool = False,
    ) -> None:
        self.descriptors = _as_desc(descriptors)
        self.exact = bool(exact) and self.descriptors.shape[1] % 8 == 0
        self._index = None
        self._tables: tuple | None = None
        if self.descriptors.shape[1] % 8 == 0:
            self._words = np.ascontiguousarray(self.descriptors).view(np.uint64)
        if self.exact or len(self.descriptors) < 2:
            return
        if seed is not None:
            cv2.setRNGSeed(int(seed))
        if self.descriptors.shape[1] == _DESC_BYTES and 1 <= key_size <= 16:
            self._tables = _lsh_tables(self.descriptors, table_number, key_size, multi_probe_level)
            return
        # the FLANN index itself (what FlannBasedMatcher builds inside): its knnSearch answers in
        # arrays, where knnMatch makes a DMatch object per neighbour
        self._index = cv2.flann_Index(
            self.descriptors,
            {
                "algorithm": FLANN_INDEX_LSH,
                "table_number": table_number,
                "key_size": key_size,
                "multi_probe_level": multi_probe_level,
            },
        )

    def __len__(self) -> int:
        return len(self.descriptors)

    def match(
        self, desc_query: ArrayLike | None, ratio: float = 0.75, one_to_one: bool = False
    ) -> NDArray[np.intp]:
        """Ratio-test matches ``[query_index, train_index]`` (M, 2) of query descriptors to the index."""
        q = _as_desc(desc_query)
        if len(q) == 0 or len(self.descriptors) < 2:
            return np.zeros((0, 2), np.intp)
        if self.exact:
            if q.shape[1] != self.descriptors.shape[1]:
                return np.zeros((0, 2), np.intp)
            from pickplace.vision._kernels import hamming_knn2

            nn = hamming_knn2(np.ascontiguousarray(q).view(np.uint64), self._words)
            ok = nn[:, 1] < ratio * nn[:, 3]
            out = np.column_stack([np.flatnonzero(ok), nn[ok, 0]]).astype(np.intp)
            return _one_to_one(out, nn[ok, 1], one_to_one)
        if self._tables is not None:
            if q.shape[1] != self.descriptors.shape[1]:
                return np.zeros((0, 2), np.intp)
            from pickplace.vision._kernels import lsh_knn2

            idx, dist = lsh_knn2(np.ascontiguousarray(q).view(np.uint64), self._words, *self._tables)
        else:
            try:
                idx, dist = self._index.knnSearch(q, 2, params={"checks": 50})
            except cv2.error:
                return np.zeros((0, 2), np.intp)
        # LSH may find fewer neighbours than asked for (index -1): such queries are dropped
        d = dist.astype(np.float64)
        ok = (idx[:, 1] >= 0) & (idx[:, 0] >= 0) & (d[:, 0] < ratio * d[:, 1])
        out = np.column_stack([np.flatnonzero(ok), idx[ok, 0]]).astype(np.intp)
        return _one_to_one(out, d[ok, 0], one_to_one)


def _lsh_tables(
    desc: NDArray[np.uint8], table_number: int, key_size: int, multi_probe_level: int
) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """FLANN's LSH index of binary descriptors (T, 32), as ``cv2.flann_Index`` builds it, for
    :func:`pickplace.vision._kernels.lsh_knn2`: per table ``key_size`` descriptor bits drawn by
    ``cv2.randShuffle`` from OpenCV's RNG (``LshTable<unsigned char>``: the first ``key_size`` of a
    shuffled 0..255, the key's bits in increasing bit order), the descriptors bucketed by key in index
    order, and the multi-probe XOR masks in FLANN's order (``fill_xor_mask``). The same RNG state gives
    the same tables, so the same neighbours as FLANN (tests/vision/test_features.py checks it) in a
    third of its time, without its per-query allocations.

    Returns
    -------
    bits : ndarray, shape (table_number, key_size), int64
        The key's descriptor bits per table (bit ``b``: byte ``b // 8``, bit ``b % 8``).
    starts : ndarray, shape (table_number, 2**key_size + 1), int64
        Where each key's bucket starts in ``members``.
    members : ndarray, shape (table_number, T), int64
        Descriptor indices by key, in index order within a bucket.
    xor_masks : ndarray, shape (P,), int64
    """
    nbits = desc.shape[1] * 8
    bits = np.empty((table_number, key_size), np.int64)
    for t in range(table_number):
        order = cv2.randShuffle(np.arange(nbits, dtype=np.int32))
        bits[t] = np.sort(order[:key_size])
    B = np.unpackbits(desc, axis=1, bitorder="little").astype(np.int64)
    nb = 1 << key_size
    starts = np.zeros((table_number, nb + 1), np.int64)
    members = np.empty((table_number, len(desc)), np.int64)
    for t in range(table_number):
        keys = (B[:, bits[t]] << np.arange(key_size)).sum(axis=1)
        members[t] = np.argsort(keys, kind="stable")
        starts[t, 1:] = np.cumsum(np.bincount(keys, minlength=nb))
    masks: list[int] = []

    def fill(key: int, lowest: int, level: int) -> None:
        masks.append(key)
        if level == 0:
            return
        for index in range(lowest - 1, -1, -1):
            fill(key | (1 << index), index, level - 1)

    fill(0, key_size, multi_probe_level)
    return bits, starts, members, np.array(masks, np.int64)


def find_homography(
    src: ArrayLike,
    dst: ArrayLike,
    threshold_px: float = 3.0,
    min_matches: int = 8,
    max_iters: int = 2000,
    confidence: float = 0.995,
    method: int = cv2.RANSAC,
) -> HomographyResult:
    """RANSAC homography ``dst ~ H @ src``.

    Parameters
    ----------
    src, dst : array-like, shape (Q, 2)
        Matched points.
    threshold_px : float
        RANSAC reprojection threshold in destination pixels.
    min_matches : int
        Fewer matches (or fewer inliers) than this gives no homography.
    max_iters, confidence, method
        ``cv2.findHomography`` parameters (``cv2.RANSAC``, ``cv2.USAC_MAGSAC`` ...).

    Returns
    -------
    HomographyResult
    """
    s = np.asarray(src, dtype=np.float64).reshape(-1, 2)
    d = np.asarray(dst, dtype=np.float64).reshape(-1, 2)
    n = len(s)
    none = np.zeros(n, bool)
    if n != len(d):
        raise ValueError(f"src and dst differ in length: {n} vs {len(d)}")
    if n < max(4, min_matches):
        return HomographyResult(None, none, 0, f"{n} matches, need {max(4, min_matches)}")
    try:
        H, mask = cv2.findHomography(
            s.reshape(-1, 1, 2),
            d.reshape(-1, 1, 2),
            method,
            threshold_px,
            maxIters=max_iters,
            confidence=confidence,
        )
    except cv2.error as e:
        return HomographyResult(None, none, 0, f"findHomography failed: {e.err}")
    if H is None or mask is None or not np.all(np.isfinite(H)):
        return HomographyResult(None, none, 0, "no homography (degenerate matches)")
    inl = mask.reshape(-1).astype(bool)
    k = int(inl.sum())
    if k < max(4, min_matches):
        return HomographyResult(None, inl, k, f"{k} RANSAC inliers, need {max(4, min_matches)}")
    return HomographyResult(np.asarray(H, dtype=np.float64), inl, k, "")


def perspective_transform(H: ArrayLike, pts: ArrayLike) -> NDArray[np.float64]:
    """Apply a homography (3, 3) to points (N, 2); returns (N, 2) (``cv2.perspectiveTransform`` wants
    (N, 1, 2), converted here).
    """
    p = np.asarray(pts, dtype=np.float64).reshape(-1, 1, 2)
    return cv2.perspectiveTransform(p, np.asarray(H, dtype=np.float64)).reshape(-1, 2)


def is_convex_quad(quad: ArrayLike, min_area: float = 1.0) -> bool:
    """True when 4 points (4, 2), in order, form a convex, non-degenerate, non-self-intersecting
    quadrilateral of at least ``min_area`` pixels (all turns of the same sign).
    """
    q = np.asarray(quad, dtype=np.float64).reshape(-1, 2)
    if q.shape != (4, 2) or not np.all(np.isfinite(q)):
        return False
    nxt = [1, 2, 3, 0]  # (np.roll by -1, without its overhead)
    e = q[nxt] - q
    cross = e[:, 0] * e[nxt, 1] - e[:, 1] * e[nxt, 0]
    if not (np.all(cross > 0) or np.all(cross < 0)):
        return False
    x, y = q[:, 0], q[:, 1]
    area = 0.5 * abs(np.dot(x, y[nxt]) - np.dot(y, x[nxt]))
    return bool(area >= min_area)
