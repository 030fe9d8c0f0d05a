"""File I/O helpers: atomic writes, YAML, hashing and provenance records.

Every output of pickplace is written atomically (temp file in the same folder + ``os.replace``), so a
failed run never leaves a partial file and never destroys an earlier result.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import platform
import shutil
import sys
import tempfile
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pickplace.errors import InputError

__all__ = [
    "atomic_write_bytes",
    "atomic_write_text",
    "atomic_write_yaml",
    "atomic_write_json",
    "atomic_output_dir",
    "read_yaml",
    "file_sha256",
    "provenance",
    "to_builtin",
]


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temp file + rename in the same folder)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write UTF-8 text atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def to_builtin(obj: Any) -> Any:
    """Convert numpy arrays/scalars (recursively) to plain Python lists and numbers."""
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, dict):
        return {str(k): to_builtin(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_builtin(v) for v in obj]
    if isinstance(obj, Path):
        return str(obj)
    return obj


def atomic_write_yaml(path: str | os.PathLike, data: Any) -> Path:
    """Write plain YAML (numpy converted to lists) atomically."""
    text = yaml.safe_dump(to_builtin(data), sort_keys=False, default_flow_style=None, width=120)
    return atomic_write_text(path, text)


def atomic_write_json(path: str | os.PathLike, data: Any, indent: int = 2) -> Path:
    """Write JSON (numpy converted to lists) atomically."""
    return atomic_write_text(path, json.dumps(to_builtin(data), indent=indent) + "\n")


@contextlib.contextmanager
def atomic_output_dir(path: str | os.PathLike) -> Iterator[Path]:
    """Build an output folder in a temporary sibling and move it into place only on success.

    An existing folder at ``path`` is replaced only once the new one is complete; on any error the
    temporary folder is removed and the old folder is untouched.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent))
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if path.exists():
        old = path.parent / f".{path.name}.old-{os.getpid()}"
        os.replace(path, old)
    os.replace(tmp, path)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def read_yaml(path: str | os.PathLike) -> Any:
    """Read a YAML file, raising :class:`InputError` with the file name on any problem."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: file not found")
    try:
        with open(path, encoding="utf-8") as f:
            return yaml.safe_load(f)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise InputError(f"{path}{where}: not valid YAML: {getattr(e, 'problem', e)}") from None


def file_sha256(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes, as hex."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def provenance(inputs: dict[str, str | os.PathLike] | None = None) -> dict[str, Any]:
    """A record of what made an output: versions, time, command line and input file hashes."""
    import cv2

    from pickplace import __version__

    versions = {
        "pickplace": __version__,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "opencv": cv2.__version__,
    }
    for mod in ("pinocchio", "ompl", "scipy"):
        with contextlib.suppress(Exception):
            m = __import__(mod)
            versions[mod] = str(getattr(m, "__version__", "?"))
    rec: dict[str, Any] = {
        "created": datetime.now(UTC).isoformat(timespec="seconds"),
        "command": " ".join(sys.argv),
        "versions": versions,
    }
    if inputs:
        rec["inputs"] = {
            k: {"path": str(v), "sha256": file_sha256(v)} if Path(v).is_file() else {"path": str(v)}
            for k, v in inputs.items()
        }
    return rec
