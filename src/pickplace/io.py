"""File I/O helpers: atomic writes, YAML, hashing and provenance records.

Every output of pickplace is written atomically (temp file in the same folder + ``os.replace``), so a
failed run never leaves a partial file and never destroys an earlier result.
"""

from __future__ import annotations

import contextlib
import contextvars
import hashlib
import json
import os
import platform
import shutil
import sys
import tempfile
from collections.abc import Iterator, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pickplace.errors import InputError, OutputError

__all__ = [
    "atomic_write_bytes",
    "atomic_write_text",
    "atomic_write_yaml",
    "atomic_write_json",
    "atomic_output_dir",
    "OUTPUT_MARKER",
    "check_output_path",
    "excerpt",
    "read_yaml",
    "file_sha256",
    "provenance",
    "recording_command",
    "to_builtin",
]


OUTPUT_MARKER = ".pickplace-output"
"""The file inside every output folder pickplace writes; only a folder that has it is ever replaced."""


def excerpt(value: Any, limit: int = 60) -> str:
    """A short quote of a value for an error message (a long value is cut, with its length said)."""
    text = repr(value) if not isinstance(value, str) else value
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text)} characters)"


def _os_error(path: Path, e: OSError) -> OutputError:
    why = e.strerror or str(e)
    hint = {
        28: "free some space on that disk",  # ENOSPC
        13: "check the permissions of the folder",  # EACCES
        30: "the file system is read-only",  # EROFS
        21: "a folder is in the way",  # EISDIR
        20: "a part of the path is a file, not a folder",  # ENOTDIR
        122: "the disk quota is used up",  # EDQUOT
    }.get(e.errno or 0, "check the path")
    return OutputError(f"{path}: cannot write ({why}): {hint}; nothing was replaced")


def _write_all(fd: int, data: bytes) -> None:
    """Write every byte (a short write is retried; a failed write raises)."""
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        view = view[n:]


def check_output_path(
    path: str | os.PathLike, inputs: Sequence[str | os.PathLike] = (), folder: bool = False
) -> Path:
    """Refuse an output path that would destroy an input or something pickplace did not write.

    Parameters
    ----------
    path : path-like
        Where the output goes.
    inputs : sequence of path-like
        The files and folders the run reads; the output (file or folder) may be none of them, lie
        inside none of the input folders, and contain none of them.
    folder : bool
        The output is a folder (replaced whole): an existing one must be empty or carry
        :data:`OUTPUT_MARKER`; an existing file there is refused. For a file output, an existing folder
        there is refused.

    Raises
    ------
    OutputError
        With the path and what to do instead.
    """
    path = Path(path)
    out = path.resolve()
    for i in inputs:
        src = Path(i).resolve()
        if out == src:
            raise OutputError(f"{path}: the output would replace the input {i}; give another output path")
        if src.is_relative_to(out):
            raise OutputError(f"{path}: the output folder contains the input {i}; give another output path")
        if Path(i).is_dir() and out.is_relative_to(src):  # e.g. stereo.yaml among its own images
            raise OutputError(f"{path}: the output would go inside the input folder {i}; put it elsewhere")
    if path.is_symlink() or (path.exists() and not (path.is_dir() if folder else path.is_file())):
        kind = "a folder" if path.is_dir() else "not a regular file"
        if folder:
            kind = "a file" if path.is_file() else "not a folder"
        raise OutputError(f"{path}: is {kind}; give {'a folder' if folder else 'a file'} path instead")
    if folder and path.is_dir() and any(path.iterdir()) and not (path / OUTPUT_MARKER).is_file():
        raise OutputError(
            f"{path}: the folder exists and was not written by pickplace (no {OUTPUT_MARKER} in it); "
            "give a new output folder, or empty it yourself"
        )
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise OutputError(f"{path}: {parent} is a file, not a folder")
            break
    return path


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically: temp file in the same folder, every byte checked, fsync,
    rename. On any failure the temp file is removed and an earlier file at ``path`` is untouched.

    Raises
    ------
    OutputError
        When the file cannot be written (a folder in the way, no permission, full disk), naming ``path``.
    """
    path = Path(path)
    if path.is_dir():
        raise OutputError(f"{path}: is a folder; give a file path")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as e:
        raise _os_error(path, e) from None
    try:
        try:
            _write_all(fd, data)
            os.fsync(fd)
            if os.fstat(fd).st_size != len(data):
                raise OSError(28, "the file came out shorter than what was written")
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except BaseException as e:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(e, OSError):
            raise _os_error(path, e) from None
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
def atomic_output_dir(
    path: str | os.PathLike,
    inputs: Sequence[str | os.PathLike] = (),
    kind: str = "output",
    staging: str | os.PathLike | None = None,
) -> Iterator[Path]:
    """Build an output folder in a temporary sibling and move it into place only on success.

    The path is first checked with :func:`check_output_path` (never an input, never a folder that
    pickplace did not write). The new folder gets :data:`OUTPUT_MARKER` (naming ``kind``); an existing
    folder at ``path`` is replaced only once the new one is complete; on any error the temporary folder
    is removed and the old folder is untouched. ``staging``: build in this folder (on the same file
    system; created if missing, its contents kept) instead of a fresh temporary one, and keep it on an
    error, so that a later run can continue an interrupted one (``bench sweep --resume``).
    """
    path = check_output_path(path, inputs, folder=True)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if staging is None:
            tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent))
        else:
            tmp = Path(staging)
            tmp.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise _os_error(path, e) from None
    try:
        yield tmp
        atomic_write_text(tmp / OUTPUT_MARKER, json.dumps({"kind": kind, "written_by": "pickplace"}) + "\n")
    except BaseException:
        if staging is None:
            shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    try:
        if path.exists():
            old = path.parent / f".{path.name}.old-{os.getpid()}"
            os.replace(path, old)
        os.replace(tmp, path)
    except OSError as e:
        if old is not None and not path.exists():
            os.replace(old, path)
        if staging is None:
            shutil.rmtree(tmp, ignore_errors=True)
        raise _os_error(path, e) from None
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


MAX_YAML_BYTES = 4 << 20
"""The largest YAML file pickplace reads (a workcell or a MotionBenchMaker scene is a few kB)."""
MAX_YAML_NODES = 2_000_000
"""The most nodes a YAML document may hold once its aliases are expanded (an alias bomb is refused)."""


def _expanded_size(node: yaml.Node, memo: dict[int, int]) -> int:
    key = id(node)
    if key in memo:
        return memo[key]
    memo[key] = MAX_YAML_NODES + 1  # a node that contains itself expands without end
    if isinstance(node, yaml.MappingNode):
        n = 1 + sum(_expanded_size(k, memo) + _expanded_size(v, memo) for k, v in node.value)
    elif isinstance(node, yaml.SequenceNode):
        n = 1 + sum(_expanded_size(v, memo) for v in node.value)
    else:
        n = 1
    memo[key] = n = min(n, MAX_YAML_NODES + 1)
    return n


class _BoundedLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # libyaml: 7x faster
    """SafeLoader that refuses documents whose aliases expand past :data:`MAX_YAML_NODES` nodes."""

    def get_single_node(self):  # noqa: D102 - PyYAML hook
        node = super().get_single_node()
        if node is not None and _expanded_size(node, {}) > MAX_YAML_NODES:
            raise yaml.YAMLError(
                f"its aliases expand to more than {MAX_YAML_NODES:,} values (an alias bomb?)"
            )
        return node


def read_yaml(path: str | os.PathLike) -> Any:
    """Read a YAML file safely, raising :class:`InputError` with the file name on any problem.

    Bounded: at most :data:`MAX_YAML_BYTES` bytes, UTF-8, and at most :data:`MAX_YAML_NODES` nodes with
    aliases expanded, so that a hostile file cannot take minutes or gigabytes.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: file not found")
    try:
        if path.stat().st_size > MAX_YAML_BYTES:
            raise InputError(f"{path}: larger than {MAX_YAML_BYTES >> 20} MiB; is this the right file?")
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text (byte {e.start}); save it as UTF-8") from None
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})") from None
    try:
        return yaml.load(text, Loader=_BoundedLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise InputError(
            f"{path}{where}: not valid YAML: {excerpt(str(getattr(e, 'problem', None) or e), 200)}"
        ) from None
    except RecursionError:
        raise InputError(f"{path}: nested too deeply to be a pickplace file") from None


def file_sha256(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes, as hex."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


_COMMAND: contextvars.ContextVar[str | None] = contextvars.ContextVar("pickplace_command", default=None)


@contextlib.contextmanager
def recording_command(command: str) -> Iterator[None]:
    """Within the block, outputs record ``command`` as the command that made them (the demo runs each
    stage in-process and records that stage's own command, not ``pickplace demo``).
    """
    token = _COMMAND.set(command)
    try:
        yield
    finally:
        _COMMAND.reset(token)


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
        "command": _COMMAND.get() or " ".join(sys.argv),
        "versions": versions,
    }
    if inputs:
        rec["inputs"] = {
            k: {"path": str(v), "sha256": file_sha256(v)} if Path(v).is_file() else {"path": str(v)}
            for k, v in inputs.items()
        }
    return rec
