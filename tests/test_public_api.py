"""The public API: a snapshot of every public name, and the checks that keep ``__all__`` honest.

The snapshot (``tests/public_api.txt``) lists ``module.name`` for every name in every module's
``__all__`` plus the lazy top-level names, one per line, sorted. A name added or removed without
updating it fails here; after a deliberate change regenerate it with::

    python tests/test_public_api.py --update
"""

from __future__ import annotations

import ast
import difflib
import importlib
import inspect
import pkgutil
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

import pickplace

SNAPSHOT = Path(__file__).with_name("public_api.txt")
SUBPACKAGES = ("bench", "calibration", "ik", "planning", "servo", "sim", "stages", "vision")
# what 'import pickplace' must not load: the stages' heavy dependencies
HEAVY = ("cv2", "pinocchio", "coal", "ompl", "scipy", "matplotlib", "yourdfpy")


def _without_all(name: str) -> bool:
    """Modules allowed to have no ``__all__``: entry scripts and the CLI's verb modules."""
    last = name.rsplit(".", 1)[-1]
    return last == "__main__" or (name.startswith("pickplace.cli.") and last.startswith("cmd_"))


def modules() -> list[ModuleType]:
    """Every module of the package (``__main__`` modules are not imported: they run the CLI)."""
    names = ["pickplace"] + [
        m.name
        for m in pkgutil.walk_packages(pickplace.__path__, "pickplace.")
        if m.name.rsplit(".", 1)[-1] != "__main__"
    ]
    return [importlib.import_module(n) for n in sorted(names)]


def public_names() -> list[str]:
    """``module.name`` for every name in every public module's ``__all__``, sorted (the snapshot)."""
    out = set()
    for mod in modules():
        if any(part.startswith("_") for part in mod.__name__.split(".")):
            continue  # a private module (cli._common): its names are not public API
        for name in getattr(mod, "__all__", ()):
            out.add(f"{mod.__name__}.{name}")
    return sorted(out)


def _snapshot() -> list[str]:
    return SNAPSHOT.read_text(encoding="utf-8").splitlines() if SNAPSHOT.is_file() else []


def test_public_names_match_the_snapshot():
    now, saved = public_names(), _snapshot()
    if now != saved:
        diff = "\n".join(
            difflib.unified_diff(saved, now, "tests/public_api.txt", "the package now", lineterm="")
        )
        pytest.fail(
            "the public API changed (+ added, - removed):\n"
            f"{diff}\n"
            "if the change is meant, regenerate the snapshot: python tests/test_public_api.py --update",
            pytrace=False,
        )


def test_every_module_declares_all():
    missing = [m.__name__ for m in modules() if not hasattr(m, "__all__") and not _without_all(m.__name__)]
    assert not missing, f"modules without __all__: {missing}"


def test_every_name_in_all_exists():
    bad = [f"{m.__name__}.{n}" for m in modules() for n in getattr(m, "__all__", ()) if not hasattr(m, n)]
    assert not bad, f"names in __all__ that the module does not define: {bad}"


def test_all_has_no_duplicates():
    dups = [
        m.__name__ for m in modules() if len(set(getattr(m, "__all__", ()))) != len(getattr(m, "__all__", ()))
    ]
    assert not dups, f"__all__ lists a name twice in: {dups}"


@pytest.mark.parametrize("sub", SUBPACKAGES)
def test_subpackage_offers_every_public_name_of_its_modules(sub):
    pkg = importlib.import_module(f"pickplace.{sub}")
    missing = []
    for info in pkgutil.iter_modules(pkg.__path__):
        mod = importlib.import_module(f"{pkg.__name__}.{info.name}")
        for name in getattr(mod, "__all__", ()):
            if name not in pkg.__all__:
                missing.append(f"{info.name}.{name}")
            elif getattr(pkg, name) is not getattr(mod, name):
                missing.append(f"{info.name}.{name} (another object of that name)")
    assert not missing, f"pickplace.{sub}.__all__ lacks: {missing}"


def _type_checking_imports() -> dict[str, str]:
    """Name -> module of the imports in ``pickplace/__init__.py``'s ``if TYPE_CHECKING:`` block."""
    tree = ast.parse(inspect.getsource(pickplace))
    out: dict[str, str] = {}
    for node in tree.body:
        if isinstance(node, ast.If) and ast.unparse(node.test) == "TYPE_CHECKING":
            for imp in node.body:
                assert isinstance(imp, ast.ImportFrom) and imp.module
                for alias in imp.names:
                    out[alias.asname or alias.name] = imp.module
    return out


def test_top_level_lazy_names():
    lazy = pickplace._LAZY
    assert _type_checking_imports() == lazy, "the TYPE_CHECKING block and _LAZY must list the same names"
    assert set(pickplace.__all__) == {"__version__", *lazy}
    assert set(lazy) <= set(dir(pickplace))
    for name, module in lazy.items():
        assert getattr(pickplace, name) is getattr(importlib.import_module(module), name), name
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        _ = pickplace.no_such_name


def test_import_pickplace_stays_light():
    code = f"import sys, pickplace; print(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"'import pickplace' imported: {out.stdout.strip()}"


if __name__ == "__main__":
    if sys.argv[1:] == ["--update"]:
        SNAPSHOT.write_text("\n".join(public_names()) + "\n", encoding="utf-8")
        print(f"wrote {SNAPSHOT} ({len(public_names())} names)")
    else:
        print("usage: python tests/test_public_api.py --update   (rewrite tests/public_api.txt)")
        sys.exit(2)
