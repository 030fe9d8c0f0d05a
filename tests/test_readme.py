"""The README and docs/ stay true: commands run, the verb table matches the CLI, links resolve.

Which README commands run: every line of a ```bash / ```sh / ```console block is split at ``&&``; the
parts that start with ``pickplace`` are classified by their verb. Verbs in ``RUN`` finish in a few
seconds and are run as written, in README order, in one temporary folder (so ``workcell copy`` makes the
file that the next ``workcell check`` reads), with this venv's ``pickplace``. Verbs in ``SKIP`` are not
run, each for the reason given: they need cameras or a robot, read files only an earlier skipped step
makes, or take minutes. A verb in neither fails the test, and the verbs actually run and skipped are
compared with the expected lists, so the test cannot silently run nothing.
"""

from __future__ import annotations

import argparse
import importlib
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = sorted((ROOT / "docs").glob("*.md"))
MAX_README_LINES = 250

RUN = {
    "": "pickplace --help / --version: the parser alone",
    "workcell check": "loads a workcell, about 2 s",
    "workcell copy": "copies a shipped workcell, about 2 s",
    "ik": "one IK solve, about 2 s",
}
SKIP = {
    "demo": "takes minutes (the quick start; CI runs the test command instead)",
    "capture stereo": "needs two cameras",
    "collect": "needs cameras and a robot",
    "session import": "needs images and poses recorded on a rig",
    "calibrate stereo": "needs the images that capture stereo records",
    "calibrate plan-poses": "takes tens of seconds (IK over many candidates)",
    "calibrate handeye": "needs a recorded session",
    "detect": "needs a calibrated rig and images of the cell",
    "roadmap build": "takes tens of seconds",
    "plan": "needs detections.json from detect",
}
EXPECTED_RUN = ["", "workcell check", "ik", "workcell copy", "workcell check"]  # in README order
EXPECTED_SKIPPED = sorted(SKIP)
# the two quick-start commands, byte for byte (CI and the pre-stop hook read the second one)
QUICK_START = [
    "python3 -m venv .venv && . .venv/bin/activate && pip install -e . && pickplace demo",
    "python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[test]' && python -m pytest -q",
]

FENCE = re.compile(
    r"^(?P<indent>[ \t]*)```(?P<info>[^\n`]*)\n(?P<body>.*?)^(?P=indent)```[ \t]*$", re.M | re.S
)
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def code_blocks(text: str) -> list[tuple[str, str]]:
    """``(info, body)`` of every fenced block, the body dedented by the fence's indent."""
    out = []
    for m in FENCE.finditer(text):
        ind = len(m["indent"])
        body = "".join(
            line[ind:] if line[:ind].strip() == "" else line for line in m["body"].splitlines(True)
        )
        out.append((m["info"].strip().lower(), body))
    return out


def shell_commands(text: str) -> list[str]:
    """The commands of the shell blocks: continuation lines joined, ``$ `` prompts and comments dropped."""
    cmds: list[str] = []
    for info, body in code_blocks(text):
        if info not in ("bash", "sh", "shell", "console"):
            continue
        joined = re.sub(r"\\\n\s*", " ", body)
        for line in joined.splitlines():
            line = line.strip()
            if line.startswith("$ "):
                line = line[2:]
            if line and not line.startswith("#"):
                cmds.append(line)
    return cmds


def pickplace_commands(text: str) -> list[str]:
    return [
        p.strip() for c in shell_commands(text) for p in c.split("&&") if p.strip().startswith("pickplace")
    ]


def group_verbs(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    """``{"": top-level parser, "workcell check": ..., "demo": ...}`` of every leaf verb."""
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    leaves: dict[str, argparse.ArgumentParser] = {}
    for name, p in subs[0].choices.items() if subs else []:
        inner = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
        if inner:
            for verb in inner[0].choices:
                leaves[f"{name} {verb}"] = inner[0].choices[verb]
        else:
            leaves[name] = p
    return leaves


def cli_verbs() -> set[str]:
    from pickplace.cli import build_parser

    return set(group_verbs(build_parser()))


def verb_of(cmd: str, verbs: set[str]) -> str:
    """The verb a ``pickplace ...`` command calls: the longest known verb its words start with."""
    words = shlex.split(cmd)[1:]
    for n in (2, 1):
        v = " ".join(words[:n])
        if len(words) >= n and v in verbs:
            return v
    if not words or words[0].startswith("-"):
        return ""  # pickplace --help, --version
    raise AssertionError(f"README command '{cmd}' names no verb of the CLI")


def verb_table(text: str) -> list[tuple[str, str]]:
    """``(verb, library function cell)`` of each row of the table whose header starts with ``| verb |``."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if re.match(r"\|\s*verb\s*\|", line))
    rows = []
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        m = re.fullmatch(r"`pickplace ([^`]+)`", cells[0])
        assert m, f"verb table row does not start with `pickplace VERB`: {line}"
        rows.append((m[1], cells[1]))
    return rows


def pickplace_exe() -> list[str]:
    exe = Path(sys.executable).with_name("pickplace")
    return [str(exe)] if exe.is_file() else [sys.executable, "-m", "pickplace"]


def test_readme_length():
    n = len(README.read_text().splitlines())
    assert n <= MAX_README_LINES, f"README.md has {n} lines; the front page keeps to {MAX_README_LINES}"


def test_quick_start_commands_unchanged():
    blocks = [body for info, body in code_blocks(README.read_text()) if info == "bash"]
    for cmd in QUICK_START:
        assert cmd + "\n" in blocks, f"README lost its quick-start block: {cmd}"


def test_readme_commands_classified():
    verbs = cli_verbs()
    ran, skipped = [], []
    for cmd in pickplace_commands(README.read_text()):
        v = verb_of(cmd, verbs)
        assert v in RUN or v in SKIP, f"'{cmd}': verb '{v}' is neither in RUN nor in SKIP of {__file__}"
        (ran if v in RUN else skipped).append(v)
    assert ran == EXPECTED_RUN
    assert sorted(set(skipped)) == EXPECTED_SKIPPED


def test_readme_short_commands_run(tmp_path):
    verbs = cli_verbs()
    env = {**os.environ, "MPLBACKEND": "Agg"}
    ran = []
    for cmd in pickplace_commands(README.read_text()):
        if verb_of(cmd, verbs) not in RUN:
            continue
        argv = shlex.split(cmd)
        assert not any(ch in cmd for ch in "|;><$"), f"'{cmd}': run commands are plain argv, no shell"
        r = subprocess.run(
            pickplace_exe() + argv[1:], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120
        )
        assert r.returncode == 0, f"'{cmd}' exited {r.returncode}:\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
        assert r.stdout.strip(), f"'{cmd}' printed nothing"
        ran.append(cmd)
    assert len(ran) == len(EXPECTED_RUN)


def test_readme_python_runs(tmp_path):
    blocks = [body for info, body in code_blocks(README.read_text()) if info == "python"]
    assert blocks, "README.md has no Python quick start"
    for code in blocks:
        r = subprocess.run(
            [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120
        )
        assert r.returncode == 0, (
            f"README Python block failed:\n{code}\n{r.stdout[-2000:]}\n{r.stderr[-3000:]}"
        )


def test_verb_table_matches_cli():
    table = verb_table(README.read_text())
    named = [v for v, _ in table]
    assert len(named) == len(set(named)), "a verb appears twice in the README's verb table"
    verbs = cli_verbs() - {""}
    assert not set(named) - verbs, (
        f"README verb table names verbs the CLI lacks: {sorted(set(named) - verbs)}"
    )
    assert not verbs - set(named), (
        f"CLI verbs missing from the README verb table: {sorted(verbs - set(named))}"
    )


def test_verb_table_functions_exist():
    for verb, cell in verb_table(README.read_text()):
        names = re.findall(r"`(pickplace(?:\.\w+)+)`", cell)
        assert names, f"verb table: '{verb}' names no library function"
        for dotted in names:
            mod, _, attr = dotted.rpartition(".")
            assert hasattr(importlib.import_module(mod), attr), f"verb table: {dotted} does not exist"


def anchors(path: Path) -> set[str]:
    """GitHub's heading anchors of a Markdown file: lower case, punctuation dropped, spaces to ``-``."""
    slugs: set[str] = set()
    counts: dict[str, int] = {}
    for h in re.findall(r"^#{1,6}\s+(.+?)\s*#*$", FENCE.sub("", path.read_text()), re.M):
        slug = re.sub(r"[^\w\- ]", "", h.lower()).replace(" ", "-")
        n = counts.get(slug, 0)
        counts[slug] = n + 1
        slugs.add(slug if n == 0 else f"{slug}-{n}")  # GitHub numbers repeated headings
    return slugs


@pytest.mark.parametrize("path", [README, *DOCS], ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_resolve(path):
    text = FENCE.sub("", path.read_text())  # a link inside a code block is not a link
    bad = []
    for t in LINK.findall(text):
        if re.match(r"[a-z]+:", t):
            continue
        file, _, anchor = t.partition("#")
        target = path.parent / file if file else path
        if not target.exists():
            bad.append(f"{t} (no such file)")
        elif anchor and target.suffix == ".md" and anchor not in anchors(target):
            bad.append(f"{t} (no such heading)")
    assert not bad, f"{path.relative_to(ROOT)}: broken links: {bad}"


def test_docs_exist():
    names = {p.name for p in DOCS}
    for n in (
        "README.md",
        "cli.md",
        "formats.md",
        "workcell.md",
        "methods.md",
        "benchmarks.md",
        "conventions.md",
    ):
        assert n in names, f"docs/{n} is missing"


def test_layout_matches_tree():
    """docs/README.md's layout names only real files, and names every module, subpackage and folder."""
    text = (ROOT / "docs" / "README.md").read_text()
    body = next(b for _, b in code_blocks(text[text.index("## Layout") :]))
    tokens = set(re.findall(r"[\w.\-]+(?:/[\w.\-]+)*/?", body))
    named_py = set(re.findall(r"(?<![\w*<>])\w+\.py\b", body))
    try:
        out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    files = [Path(p) for p in out.stdout.split()]
    real_py = {f.name for f in files if f.suffix == ".py"}
    assert not named_py - real_py, f"layout names files that do not exist: {sorted(named_py - real_py)}"
    src_py = {f.name for f in files if f.parts[:2] == ("src", "pickplace") and f.suffix == ".py"}
    assert not src_py - named_py, f"layout does not name these modules: {sorted(src_py - named_py)}"
    packages = {f.parts[2] + "/" for f in files if f.parts[:2] == ("src", "pickplace") and len(f.parts) > 3}
    assert packages <= tokens, f"layout misses subpackages: {sorted(packages - tokens)}"
    top = {f.parts[0] + ("/" if len(f.parts) > 1 else "") for f in files if not f.parts[0].startswith(".")}
    missing = sorted(e for e in top if not any(t == e or t.startswith(e) for t in tokens))
    assert not missing, f"layout misses top-level entries: {missing}"
    test_dirs = {f"tests/{f.parts[1]}" for f in files if f.parts[0] == "tests" and len(f.parts) > 2}
    assert test_dirs <= tokens, f"layout misses test folders: {sorted(test_dirs - tokens)}"
