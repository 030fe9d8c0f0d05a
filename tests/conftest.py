"""Shared fixtures: the real data in ../shared/data (skipped with a reason when absent)."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARED_DATA = ROOT.parent / "shared" / "data"


def shared_data(*parts: str) -> Path:
    """Path under ../shared/data; skips the calling test with a clear reason when it is missing."""
    p = SHARED_DATA.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"real data not found: {p} (the project expects ../shared/data beside it)")
    return p


@pytest.fixture
def data_dir() -> Path:
    return shared_data()


@pytest.fixture(scope="session")
def ur5_table():
    from pickplace.workcell import load_workcell

    return load_workcell("ur5_table")
