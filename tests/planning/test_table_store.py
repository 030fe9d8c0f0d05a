"""Distance tables kept on disk (``planning.table_store``): read back equal, named by content,
never read when damaged, and no error where the directory cannot be written.

The MBM Panda's two 2-D tables (its hand against links 5 and 6: always close) are the subject: a
checker built with an empty cache writes them, a second one (the process's own caches cleared)
reads them without building any, and gets the same tables.
"""

import numpy as np
import pytest
from test_collision_kernel import _mbm

import pickplace.planning.collision as C
from pickplace.planning import table_store
from pickplace.planning.collision import CollisionChecker


def _forget_tables() -> None:
    C._SPHERE_CACHE.clear()
    C._WORLD_TABLES.clear()


@pytest.fixture
def panda(tmp_path, monkeypatch):
    monkeypatch.setenv("PICKPLACE_CACHE_DIR", str(tmp_path / "cache"))
    wc = _mbm("panda")
    _forget_tables()
    yield wc.robot
    _forget_tables()
    for o in list(wc.obstacles):
        wc.robot.remove_geometry(o.name)


def _two_d(ch):
    return {int(k): (lo, h, tab, slope) for k, js, lo, h, tab, slope in ch._tables if len(js) == 2}


def test_tables_are_read_back_from_disk_without_building(panda, monkeypatch):
    built = _two_d(CollisionChecker(panda))
    files = sorted(table_store.table_cache_dir().glob("*.npz"))
    assert len(built) >= 1 and len(files) == len(built)
    _forget_tables()

    real = C.CollisionChecker._build_table

    def only_1d(self, k, js, *a, **kw):
        assert len(js) == 1, "a 2-D table was built again"
        return real(self, k, js, *a, **kw)

    monkeypatch.setattr(C.CollisionChecker, "_build_table", only_1d)
    read = _two_d(CollisionChecker(panda))
    assert read.keys() == built.keys()
    for k in built:
        for a, b in zip(built[k], read[k], strict=True):
            assert np.array_equal(a, b)


def test_a_damaged_table_file_is_built_again(panda):
    built = _two_d(CollisionChecker(panda))
    for f in table_store.table_cache_dir().glob("*.npz"):
        f.write_bytes(b"not a table")
    _forget_tables()
    again = _two_d(CollisionChecker(panda))
    for k in built:
        assert np.array_equal(built[k][2], again[k][2])
    assert all(
        table_store.load_table(f.stem, 2) is not None for f in table_store.table_cache_dir().glob("*.npz")
    )


def test_wrong_shapes_are_not_a_table(tmp_path, monkeypatch):
    monkeypatch.setenv("PICKPLACE_CACHE_DIR", str(tmp_path))
    lo, h, tab = np.zeros(2), np.full(2, 0.1), np.ones((4, 5))
    table_store.store_table("good", lo, h, tab, np.zeros((4, 5, 2)))
    assert table_store.load_table("good", 2) is not None and table_store.load_table("good", 1) is None
    table_store.store_table("bad", lo, h, tab, np.zeros((4, 5, 1)))  # slopes for one joint
    table_store.store_table("neg", lo, h, tab, -np.ones((4, 5, 2)))  # a slope bound below zero
    assert table_store.load_table("bad", 2) is None and table_store.load_table("neg", 2) is None
    assert table_store.load_table("missing", 2) is None


def test_names_follow_the_content(panda):
    ch = CollisionChecker(panda)
    k, js = next((int(k), js) for k, js, *_ in ch._tables if len(js) == 2)
    parts = ch._table_parts(k, js)
    assert table_store.table_name(parts) == table_store.table_name(ch._table_parts(k, js))
    for i in range(len(parts)):  # any one part changed: another name
        changed = list(parts)
        changed[i] = changed[i] + b"\x01"
        assert table_store.table_name(changed) != table_store.table_name(parts), i


def test_an_unwritable_directory_only_means_no_caching(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the directory would be")
    monkeypatch.setenv("PICKPLACE_CACHE_DIR", str(blocker))
    table_store.store_table("x", np.zeros(2), np.ones(2), np.ones((2, 2)), np.zeros((2, 2, 2)))
    assert table_store.load_table("x", 2) is None and blocker.read_text().startswith("a file")


def test_no_home_directory_only_means_no_caching(monkeypatch):
    for v in ("PICKPLACE_CACHE_DIR", "XDG_CACHE_HOME"):
        monkeypatch.delenv(v, raising=False)

    def no_home():
        raise RuntimeError("Could not determine home directory.")

    monkeypatch.setattr(table_store.Path, "home", staticmethod(no_home))
    table_store.store_table("x", np.zeros(2), np.ones(2), np.ones((2, 2)), np.zeros((2, 2, 2)))
    assert table_store.load_table("x", 2) is None


def test_a_shape_without_triangles_to_read_is_not_kept(panda, monkeypatch):
    def unreadable(geom):
        raise AttributeError("no triangles")

    monkeypatch.setattr(C, "_triangles", unreadable)
    ch = CollisionChecker(panda)
    assert len(_two_d(ch)) >= 1 and not list(table_store.table_cache_dir().glob("*.npz"))
