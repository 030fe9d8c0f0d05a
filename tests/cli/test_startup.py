"""``pickplace --help`` answers at once: building the parser imports none of the heavy libraries.

Every ``cmd_*.py`` imports its library modules inside its handlers; what the parser itself shows
(planner names, the default tree range, the shipped workcells) lives in ``cli/_common.py`` and is
checked here against the library it mirrors.
"""

import json
import re
import subprocess
import sys

HEAVY = ("cv2", "pinocchio", "ompl", "coal", "scipy", "matplotlib")
# measured: 0.14-0.23 s for `pickplace --help` with the imports in the handlers (1.6 s before), on a
# loaded 2-core machine; the limit leaves room for a slower CI runner
IMPORT_LIMIT_S = 0.5


def test_building_the_parser_imports_no_heavy_library_and_is_fast():
    code = (
        "import json, sys, time\n"
        "t0 = time.perf_counter()\n"
        "from pickplace.cli import build_parser\n"
        "build_parser()\n"
        "t = time.perf_counter() - t0\n"
        f"heavy = sorted({{m.split('.')[0] for m in sys.modules}} & set({HEAVY!r}))\n"
        "print(json.dumps({'heavy': heavy, 'seconds': t}))\n"
    )
    best = float("inf")
    for _ in range(3):  # the best of three: other processes on a loaded machine only ever add time
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        out = json.loads(r.stdout)
        assert out["heavy"] == [], "imported while building the parser (move them into the handlers)"
        best = min(best, out["seconds"])
    # wall time of the import and the parser (the cmd_* modules are imported by importlib, which
    # -X importtime does not report)
    assert best < IMPORT_LIMIT_S, f"import + build_parser took {best:.2f} s (best of 3)"


def test_help_imports_are_light_and_fast():
    best = float("inf")
    for _ in range(3):  # the best of three, as above
        r = subprocess.run(
            [sys.executable, "-X", "importtime", "-m", "pickplace.cli", "--help"],
            capture_output=True,
            text=True,
        )
        assert r.returncode == 0 and r.stdout.startswith("usage: pickplace")
        rows = re.findall(r"^import time:\s+\d+ \|\s+(\d+) \|( *)(\S+)$", r.stderr, re.M)
        assert len(rows) > 10, r.stderr[-2000:]
        loaded = {name.split(".")[0] for _, _, name in rows}
        assert not loaded & set(HEAVY), sorted(loaded & set(HEAVY))
        # cumulative times of the top-level imports (one space after the bar) add up to every import
        # of an import statement, interpreter start-up included
        best = min(best, sum(int(us) for us, indent, _ in rows if indent == " ") / 1e6)
    assert best < IMPORT_LIMIT_S, f"imports of `pickplace --help` took {best:.2f} s (best of 3)"


def test_parser_constants_match_the_library():
    from pickplace.calibration.mono import DISTORTION_MODELS
    from pickplace.cli._common import (
        DEFAULT_RANGE_RAD,
        DISTORTION_MODEL_NAMES,
        PLANNER_NAMES,
        SIMPLIFIER_NAMES,
        shipped_workcell_names,
    )
    from pickplace.planning import planners
    from pickplace.workcell import shipped_workcells

    assert PLANNER_NAMES == tuple(sorted(planners.PLANNERS))
    assert DEFAULT_RANGE_RAD == planners.DEFAULT_RANGE_RAD
    assert SIMPLIFIER_NAMES == planners.SIMPLIFIERS
    assert DISTORTION_MODEL_NAMES == tuple(DISTORTION_MODELS)
    assert shipped_workcell_names() == list(shipped_workcells())
