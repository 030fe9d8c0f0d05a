"""The wheel carries the package, the robots and the workcells; the package list matches the disk."""

from __future__ import annotations

import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _declared_packages() -> list[str]:
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    return sorted(cfg["packages"])


def _packages_on_disk() -> list[str]:
    pkgs = {".".join(p.parent.relative_to(ROOT / "src").parts) for p in (ROOT / "src").rglob("__init__.py")}
    for folder in ("robots", "workcells"):
        assert (ROOT / folder / "__init__.py").is_file()
        pkgs.add(f"pickplace.{folder}")
    return sorted(pkgs)


def _tracked(folder: str) -> list[Path]:
    try:
        out = subprocess.run(
            ["git", "ls-files", folder], cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: cannot list the tracked files")
    return [ROOT / line for line in out.splitlines()]


def test_package_list_equals_the_packages_on_disk():
    if not (ROOT / "src").is_dir():
        pytest.skip("tests run outside the source tree")
    assert _declared_packages() == _packages_on_disk()


def test_wheel_carries_every_shipped_file(tmp_path):
    if not (ROOT / "src").is_dir():
        pytest.skip("tests run outside the source tree")
    r = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)],
        capture_output=True,
        text=True,
    )
    if r.returncode != 0 and "Could not find a version" in r.stderr:
        pytest.skip("no package index reachable to build the wheel")
    assert r.returncode == 0, r.stderr[-2000:]
    (wheel,) = tmp_path.glob("pickplace-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    expected = set()
    for p in _tracked("src/pickplace"):
        if p.suffix == ".py":
            expected.add(p.relative_to(ROOT / "src").as_posix())
    for folder in ("robots", "workcells"):
        for p in _tracked(folder):
            expected.add(f"pickplace/{p.relative_to(ROOT).as_posix()}")
    missing = sorted(expected - names)
    assert not missing, f"not in the wheel: {missing}"
    # nothing from the tests or scripts rides along
    assert not [n for n in names if n.startswith(("tests/", "scripts/"))]
