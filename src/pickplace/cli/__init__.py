"""The ``pickplace`` command line: a thin shell over the library.

Each module in this package named ``cmd_*.py`` defines ``register(sub)`` that adds its verbs to the
top-level subparsers (shared groups such as ``calibrate`` through :func:`group`). A verb's handler
parses its arguments, calls the verb's stage function (:mod:`pickplace.stages`: files in, files out)
and prints what it returns; algorithm code lives in the library. Library messages name parameters in
backticks; :func:`pickplace.cli._common.flags` shows the flags instead.

Exit status: 0 success, 1 a check ran and failed, 2 bad input (one line on stderr, no traceback).
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import re
import sys
from collections.abc import Sequence

from pickplace import __version__
from pickplace.errors import CheckFailed, InputError, PickplaceError

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    """The ``pickplace`` argument parser, with the verbs of every ``cmd_*`` module registered."""
    parser = argparse.ArgumentParser(
        prog="pickplace",
        description="Stereo camera + robot arm cell toolkit: calibrate, detect, plan, benchmark.",
    )
    parser.add_argument("--version", action="version", version=f"pickplace {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="<command>")
    mods = []
    for info in pkgutil.iter_modules(__path__):
        if info.name.startswith("cmd_"):
            mods.append(importlib.import_module(f"{__name__}.{info.name}"))
    for m in sorted(mods, key=lambda m: getattr(m, "ORDER", 50)):
        m.register(sub)
    return parser


class _ArgumentParserError(Exception):
    pass


_NEGATIVE_LIST = re.compile(r"^-\.?\d[\d.eE+-]*([ ,]+-?\.?\d[\d.eE+-]*)*$")


def _glue_negative_values(argv: Sequence[str]) -> list[str]:
    """``--joints -2.4,0.1`` -> ``--joints=-2.4,0.1``: argparse takes a value that starts with ``-``
    and is not a plain number for an option of its own and rejects the command line.
    """
    out: list[str] = []
    for tok in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and _NEGATIVE_LIST.match(tok):
            out[-1] = f"{out[-1]}={tok}"
        else:
            out.append(tok)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``pickplace`` console script."""
    parser = build_parser()
    args = parser.parse_args(_glue_negative_values(sys.argv[1:] if argv is None else argv))
    func = getattr(args, "func", None)
    if func is None:
        # a group without its verb: show that group's help
        (getattr(args, "_group_parser", None) or parser).print_help()
        return 2
    from pickplace.cli._common import emit, flags

    try:
        rc = func(args)
    except CheckFailed as e:
        partial = getattr(e, "partial", None)  # a stage's lines up to the failed check
        if partial is not None:
            emit(partial)
        print(f"pickplace: check failed: {flags(str(e))}", file=sys.stderr)
        return 1
    except InputError as e:
        print(f"pickplace: error: {flags(str(e))}", file=sys.stderr)
        return 2
    except PickplaceError as e:
        print(f"pickplace: error: {flags(str(e))}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into head & co.
        return 0
    except OSError as e:  # a file the library read or wrote without a checked wrapper
        where = e.filename or "a file"
        print(f"pickplace: error: {where}: {e.strerror or e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pickplace: interrupted", file=sys.stderr)
        return 130
    return int(rc or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
