"""A tf tree read from a recording: chained, time-interpolated transform lookups (no ROS needed).

ROS publishes its frame tree as edges ``parent -> child`` (``T_parent_child``) on ``/tf`` (time-stamped)
and ``/tf_static`` (valid at all times). :class:`TfBuffer` holds those edges and answers
``lookup(target, source, t)`` = ``T_target_source`` at time ``t`` through any intermediate frames, the
way ``tf2``'s ``lookupTransform`` does: each time-stamped edge is interpolated between its two nearest
samples (linear in position, spherical in rotation), and a time more than ``max_skew`` before the
first or after the last sample of an edge is refused instead of extrapolated.

:mod:`pickplace.calibration.bag` fills a buffer from ``/tf`` and ``/tf_static`` of a bag.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial.transform import Rotation, Slerp

from pickplace.errors import InputError
from pickplace.geometry import as_transform, invert, make_T

__all__ = ["TfBuffer", "TfEdge", "normalize_frame", "frame_pair"]


def normalize_frame(name: str) -> str:
    """A frame id without the leading ``/`` of ROS 1 (``/base_link`` and ``base_link`` are one frame)."""
    return str(name).strip().lstrip("/")


def frame_pair(spec: tuple[str, str] | str, param: str = "tf") -> tuple[str, str]:
    """``(parent, child)`` frames from ``"parent:child"`` (or a pair), normalized.

    Raises
    ------
    InputError
        For anything but two non-empty names (the message names ``param``).
    """
    if isinstance(spec, str):
        parts = spec.split(":")
        if len(parts) != 2 or not all(p.strip() for p in parts):
            raise InputError(f"`{param}` '{spec}': expected PARENT:CHILD frames, e.g. base_link:tool0")
        spec = (parts[0], parts[1])
    return normalize_frame(spec[0]), normalize_frame(spec[1])


@dataclass(frozen=True)
class TfEdge:
    """The samples of one edge ``T_parent_child``: ``times`` (N,) in s (sorted), ``T`` (N, 4, 4);
    ``static`` edges have one sample valid at all times.
    """

    parent: str
    child: str
    times: NDArray[np.float64]
    T: NDArray[np.float64]
    static: bool = False

    def at(self, t: float, max_skew: float) -> NDArray[np.float64] | str:
        """``T_parent_child`` at ``t``, or a reason why it cannot be given (outside the samples)."""
        if self.static:
            return self.T[0]
        ts = self.times
        if t < ts[0] - max_skew or t > ts[-1] + max_skew:
            where = "before the first" if t < ts[0] else "after the last"
            return (
                f"tf {self.parent} -> {self.child}: t = {t:.3f} is {where} sample "
                f"({ts[0]:.3f} .. {ts[-1]:.3f}) by more than `max_skew` {max_skew:g} s (no extrapolation)"
            )
        if t <= ts[0]:
            return self.T[0]
        if t >= ts[-1]:
            return self.T[-1]
        k = int(np.searchsorted(ts, t, side="right"))
        t0, t1 = ts[k - 1], ts[k]
        a = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
        A, B = self.T[k - 1], self.T[k]
        rots = Rotation.from_matrix(np.stack([A[:3, :3], B[:3, :3]]))
        R = Slerp([0.0, 1.0], rots)([a]).as_matrix()[0]
        return make_T(R, (1 - a) * A[:3, 3] + a * B[:3, 3])


@dataclass
class TfBuffer:
    """Edges of a tf tree, added with :meth:`add`; looked up with :meth:`lookup`.

    A child has one parent (tf is a tree); a child published under two parents is refused.
    """

    edges: dict[str, TfEdge] = field(default_factory=dict)  # by child frame
    _pending: dict[str, tuple[str, bool, list[float], list[NDArray]]] = field(default_factory=dict)

    def add(self, parent: str, child: str, t: float, T_parent_child: ArrayLike, static: bool = False) -> None:
        """Record one sample of ``T_parent_child`` at time ``t`` (s); ``static`` for ``/tf_static``."""
        parent, child = normalize_frame(parent), normalize_frame(child)
        if not parent or not child or parent == child:
            raise InputError(f"tf: bad edge '{parent}' -> '{child}' (empty or a frame to itself)")
        T = as_transform(T_parent_child, f"tf {parent} -> {child}")
        p = self._pending.get(child)
        if p is None and child in self.edges:  # more samples for an edge already looked up
            e = self.edges.pop(child)
            p = self._pending[child] = (e.parent, e.static, list(e.times), list(e.T))
        if p is None:
            self._pending[child] = (parent, static, [float(t)], [T])
            return
        if p[0] != parent:
            raise InputError(
                f"tf: frame {child} has two parents ({p[0]} and {parent}) — tf is a tree; "
                "the recording mixes two trees"
            )
        if static:  # a re-latched static transform: the latest one wins
            self._pending[child] = (parent, True, [float(t)], [T])
        else:
            p[2].append(float(t))
            p[3].append(T)

    def _edge(self, child: str) -> TfEdge | None:
        if child in self._pending:
            parent, static, ts, Ts = self._pending.pop(child)
            order = np.argsort(ts, kind="stable")
            self.edges[child] = TfEdge(
                parent, child, np.asarray(ts, float)[order], np.stack(Ts)[order], static
            )
        return self.edges.get(child)

    def frames(self) -> list[str]:
        """Every frame named in the tree (parents and children), sorted."""
        for c in list(self._pending):
            self._edge(c)
        return sorted({e.child for e in self.edges.values()} | {e.parent for e in self.edges.values()})

    def _to_root(self, frame: str) -> list[TfEdge]:
        chain, seen = [], {frame}
        e = self._edge(frame)
        while e is not None:
            chain.append(e)
            if e.parent in seen:
                raise InputError(f"tf: frames form a loop at {e.parent}")
            seen.add(e.parent)
            e = self._edge(e.parent)
        return chain

    def chain(self, target: str, source: str) -> tuple[list[TfEdge], list[TfEdge]]:
        """The edges from ``target`` and from ``source`` up to their common ancestor.

        Raises
        ------
        InputError
            When a frame is not in the tree or the two frames are not connected.
        """
        target, source = normalize_frame(target), normalize_frame(source)
        known = self.frames()
        for f in (target, source):
            if f not in known:
                raise InputError(
                    f"tf: frame '{f}' is not in the recording's tf tree "
                    f"(frames: {', '.join(known) or 'none'})"
                )
        up_t, up_s = self._to_root(target), self._to_root(source)
        anc_t = [target, *(e.parent for e in up_t)]
        anc_s = [source, *(e.parent for e in up_s)]
        common = next((f for f in anc_t if f in anc_s), None)
        if common is None:
            raise InputError(
                f"tf: frames {target} and {source} are not connected (roots {anc_t[-1]} and {anc_s[-1]})"
            )
        return up_t[: anc_t.index(common)], up_s[: anc_s.index(common)]

    def stamps(self, target: str, source: str) -> NDArray[np.float64]:
        """Sorted unique times (s) of the time-stamped edges between the two frames ((0,) if all static)."""
        a, b = self.chain(target, source)
        ts = [e.times for e in (*a, *b) if not e.static]
        return np.unique(np.concatenate(ts)) if ts else np.zeros(0)

    def lookup(self, target: str, source: str, t: float, max_skew: float = 0.05) -> NDArray[np.float64]:
        """``T_target_source`` at time ``t`` (s), chained through intermediate frames.

        Raises
        ------
        InputError
            For an unknown or unconnected frame, or a time outside an edge's samples by more than
            ``max_skew`` (see :meth:`try_lookup` for the form that returns the reason instead).
        """
        T = self.try_lookup(target, source, t, max_skew)
        if isinstance(T, str):
            raise InputError(T)
        return T

    def try_lookup(
        self, target: str, source: str, t: float, max_skew: float = 0.05
    ) -> NDArray[np.float64] | str:
        """Like :meth:`lookup`, but a time the edges cannot give returns the reason (a str)."""
        up_t, up_s = self.chain(target, source)

        def up(chain: Iterable[TfEdge]) -> NDArray[np.float64] | str:
            # T_common_frame = T_common_p ... T_p_frame: the chain lists frame -> parent upwards
            T = np.eye(4)
            for e in chain:
                Te = e.at(t, max_skew)
                if isinstance(Te, str):
                    return Te
                T = Te @ T
            return T

        A, B = up(up_t), up(up_s)
        if isinstance(A, str):
            return A
        if isinstance(B, str):
            return B
        return invert(A) @ B
