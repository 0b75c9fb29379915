"""A clean tree (issue 9, item 7): what the README's commands write is ignored by git, and
``make lint`` lints the project's own files only, so a class's ``submissions/`` folder cannot
fail ``make test``.

Both tests work on copies in a temporary folder; nothing depends on where the checkout is or
what it is called.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from lab.__main__ import build_parser

ROOT = Path(__file__).resolve().parent.parent
#: What `python -m lab …` writes by default, read off the parser (an output added there later
#: is covered here too): {subcommand: the default of its output option}.
PARSER_DEFAULTS = ("plots", "release", "gradescope")
#: What the README's commands write besides the parser's defaults.
README_OUTPUTS = (
    "submissions/alice.ipynb",  # grade submissions/ …
    "grades.csv",  # grade … --csv grades.csv
    "similar.html",  # grade … --similarity-report similar.html
    "feedback/alice.html",  # grade … --feedback feedback/
    "class.html",  # grade … --report class.html
    ".grades.csv.progress.jsonl",  # an interrupted grade … --csv grades.csv (--resume)
    "autograder-ex1.zip",  # gradescope --all
    "results.json",  # grade … --json results.json
    "rrr.png",  # render (MODEL.png in the working folder)
    "lock.png",  # render … --out lock.png
    "MUJOCO_LOG.TXT",  # the MuJoCo viewer's log
    "student-pack.zip",  # release --pack --zip
    "dist/kinematics_lab-0.1.0-py3-none-any.whl",  # python -m build
    "build/lib/lab/__init__.py",
    "out/anything.txt",
    "lab/__pycache__/dh.cpython-311.pyc",
    "notebooks/.ipynb_checkpoints/01_rotations-checkpoint.ipynb",
)
#: Files of the project that must stay visible to git (the control: an ignore-everything file
#: would pass the first half of the test).
PROJECT_FILES = ("lab/__main__.py", "models/rrr.xml", "notebooks/01_rotations.ipynb",
                 "notebooks/exercises/ex1_rotations.ipynb", "tests/test_tree.py",
                 "tests/grading/solutions/solution.py", "benchmarks/bench_fk.py", "README.md",
                 "Makefile", "pyproject.toml")


def _defaults() -> list[str]:
    parser = build_parser()
    commands = next(a for a in parser._actions if a.dest == "command").choices
    out = []
    for name in PARSER_DEFAULTS:
        for action in commands[name]._actions:
            for value in (action.default, action.const):
                if action.dest in ("out", "pack") and isinstance(value, str):
                    out.append(value)
    return out


def _git(*args, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=60)


@pytest.mark.skipif(shutil.which("git") is None, reason="needs git")
def test_the_commands_outputs_are_ignored_and_the_project_is_not(tmp_path):
    """Oracle: git's own matching (``git check-ignore``) of the repository's .gitignore, in a
    fresh repository: every default output of the CLI (plots/, release/, the student pack,
    autograder.zip) and of the README's commands is ignored; the project's files are not."""
    repo = tmp_path / "repo"
    repo.mkdir()
    assert _git("init", "-q", cwd=repo).returncode == 0
    shutil.copy(ROOT / ".gitignore", repo / ".gitignore")
    defaults = _defaults()
    assert {"figures", "release", "student-pack", "autograder.zip"} <= set(defaults), defaults
    outputs = [f"{d}/x.png" if "." not in d else d for d in defaults] + list(README_OUTPUTS)
    for rel in outputs + list(PROJECT_FILES):
        (repo / rel).parent.mkdir(parents=True, exist_ok=True)
        (repo / rel).write_text("x")
    ignored = subprocess.run(["git", "check-ignore", "--no-index", "--stdin"], cwd=repo,
                             capture_output=True, text=True, timeout=60,
                             input="\n".join(outputs + list(PROJECT_FILES)) + "\n")
    found = set(ignored.stdout.split())
    assert sorted(set(outputs) - found) == []
    assert sorted(set(PROJECT_FILES) & found) == []
    status = _git("status", "--porcelain", "--untracked-files=all", cwd=repo).stdout
    assert sorted(line[3:] for line in status.splitlines()) == sorted([".gitignore",
                                                                       *PROJECT_FILES])


def _lint_command(tree: Path) -> list[str]:
    """The command ``make lint`` runs in ``tree`` (``make -n``: printed, not run), with this
    environment's ruff for the venv's."""
    proc = subprocess.run(["make", "-n", "-s", "lint"], cwd=tree, capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    lines = [line for line in proc.stdout.splitlines() if "ruff check" in line]
    assert len(lines) == 1, proc.stdout
    words = lines[0].split()
    assert words[0].endswith("/ruff") and words[1] == "check", words
    ruff = Path(sys.executable).with_name("ruff")
    return [str(ruff if ruff.exists() else shutil.which("ruff")), *words[1:]]


@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
def test_make_lint_ignores_a_submissions_folder(tmp_path):
    """Oracle: ruff's exit code. In a copy of the tree with students' files in submissions/,
    release/ and student-pack/ (an unused import: ruff's F401), ``make lint``'s own command
    passes, while ``ruff check .`` (the old target) fails on exactly those files, so the
    planted error is one ruff reports."""
    tree = tmp_path / "tree"
    skip = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache", ".ruff_cache",
                                  ".hypothesis", ".ipynb_checkpoints")
    for name in ("lab", "tests", "benchmarks", "models", "notebooks"):
        shutil.copytree(ROOT / name, tree / name, ignore=skip)
    for name in ("pyproject.toml", "Makefile", "README.md"):
        shutil.copy(ROOT / name, tree / name)
    planted = ["submissions/bad.py", "release/bad.py", "student-pack/bad.py"]
    for rel in planted:
        (tree / rel).parent.mkdir(parents=True, exist_ok=True)
        (tree / rel).write_text("import os\n")
    command = _lint_command(tree)
    proc = subprocess.run(command, cwd=tree, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    old = subprocess.run([command[0], "check", ".", "--output-format", "concise"], cwd=tree,
                         capture_output=True, text=True, timeout=120)
    assert old.returncode == 1
    flagged = {line.split(":")[0] for line in old.stdout.splitlines() if "F401" in line}
    assert flagged == set(planted), old.stdout
