"""Distance tables kept on disk between processes, by content.

A 2-D distance table of a robot's always-close pair (:meth:`CollisionChecker._distance_tables`)
takes seconds to build (coal distances on tens of thousands of grid points); every process that
plans for the same robot would build the same one. :func:`load_table` and :func:`store_table` keep them in a
cache directory (``$PICKPLACE_CACHE_DIR/tables``, else ``$XDG_CACHE_HOME/pickplace/tables``, else
``~/.cache/pickplace/tables``), named by a digest of everything the table depends on: the code that
builds it (this package's collision sources), both geometries (mesh vertices and triangles, or a
primitive's parameters) and their placements, the kinematic chain (joint placements, axes, kinds),
the joint limits and the grid step (:func:`table_name`). A table is a proof (a lower bound on the
pair's distance): a stale one must never be read, so nothing less than the content names it.

Files are written atomically (a temporary file, then a rename); one that cannot be read, or whose
arrays are not the shapes a table has, is ignored and built again. An unwritable directory only
means no caching.
"""

from __future__ import annotations

import functools
import hashlib
import os
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

__all__ = ["table_cache_dir", "table_name", "load_table", "store_table"]

_FORMAT = b"pickplace distance table 1"


def table_cache_dir() -> Path:
    """Where the tables are kept (see the module's docstring)."""
    d = os.environ.get("PICKPLACE_CACHE_DIR")
    if d:
        return Path(d) / "tables"
    base = os.environ.get("XDG_CACHE_HOME")
    return (Path(base) if base else Path.home() / ".cache") / "pickplace" / "tables"


@functools.cache
def _code() -> bytes:
    """The sources whose change may change a table (its distances, slopes, grid)."""
    here = Path(__file__).parent
    h = hashlib.sha256(_FORMAT)
    for name in ("collision.py", "covers.py", "table_store.py"):
        h.update((here / name).read_bytes())
    return h.digest()


def table_name(parts: list[bytes]) -> str:
    """The name of a table: a digest of the code and of ``parts`` (what the table depends on)."""
    h = hashlib.sha256(_code())
    for p in parts:
        h.update(len(p).to_bytes(8, "little"))
        h.update(p)
    return h.hexdigest()


def load_table(name: str, nd: int) -> tuple[NDArray, NDArray, NDArray, NDArray] | None:
    """Table ``name`` with ``nd`` joints as ``(lo, h, tab, slope)``, or None (none kept, or one
    that cannot be read or is not a table's shapes).
    """
    try:
        path = table_cache_dir() / f"{name}.npz"
        with np.load(path, allow_pickle=False) as z:
            lo, h, tab, slope = (np.array(z[k], dtype=float) for k in ("lo", "h", "tab", "slope"))
    except (OSError, KeyError, ValueError, EOFError, RuntimeError):  # (RuntimeError: no home directory)
        return None
    if (
        lo.shape != (nd,)
        or h.shape != (nd,)
        or tab.ndim != nd
        or slope.shape != (*tab.shape, nd)
        or not (np.isfinite(lo).all() and np.isfinite(h).all() and (h > 0).all())
        or not (np.isfinite(tab).all() and np.isfinite(slope).all() and (slope >= 0).all())
    ):
        return None
    return lo, h, tab, slope


def store_table(name: str, lo: NDArray, h: NDArray, tab: NDArray, slope: NDArray) -> None:
    """Keep table ``name`` (atomically: a reader sees the whole file or none); a directory that
    cannot be written only means it is not kept.
    """
    try:
        d = table_cache_dir()
    except RuntimeError:  # no home directory to keep it under
        return
    tmp = d / f".{name}.{os.getpid()}.tmp.npz"
    try:
        d.mkdir(parents=True, exist_ok=True)
        np.savez(tmp, lo=lo, h=h, tab=tab, slope=slope)
        os.replace(tmp, d / f"{name}.npz")
    except OSError:
        try:
            tmp.unlink(missing_ok=True)
        except OSError:
            pass
