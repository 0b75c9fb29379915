"""The Gradescope autograder bundle: ``python -m lab gradescope`` writes ``autograder.zip``.

Gradescope unpacks the zip into ``/autograder/source``, runs ``setup.sh`` once, as root, when
it builds the image, and ``run_autograder`` (copied to ``/autograder/run_autograder``) for
every submission, which it places in ``/autograder/submission``; the working directory is
``/autograder`` and the score must end up in ``/autograder/results/results.json``; only that
file's ``output`` fields reach the student, the script's stdout is for the instructor
(gradescope-autograders.readthedocs.io, "Autograder Specifications"). The zip holds:

- ``setup.sh``: makes sure a Python >= 3.11 with venv and pip is there (apt-get on Gradescope's
  Ubuntu image when it is not), creates ``/autograder/venv`` and installs the bundled lab into
  it (editable; the models are package data either way), with pytest (skipped when that venv
  already imports this bundle's lab); then ``python -m lab.grading.gradescope prepare``
  (:func:`prepare`) builds the students' runtime, locks the rest away and runs the isolation
  probe, whose verdict is printed in the build log;
- ``run_autograder``: grades the first notebook (else the first ``.py``; the names listed
  NUL-separated, so a name holding a newline is one name) of the submission with ``python3 -I
  -m lab grade --json results/results.json --exercise N … [--hidden-dir …] -- FILE`` (the
  bundle's assignment baked in: every file is graded on it whatever its notebook records; the
  path after ``--``, so a file named ``-h`` is a path), with ``LAB_STUDENT_RUNTIME`` naming the
  runtime, and, whatever happens, leaves a valid ``results.json``: score 0 and the reason when
  the grading could not finish, and score 0 with the grader's refusal when the grader refused
  to grade because the sandbox is not isolated (known by its exit code,
  :data:`lab.grading.grader.EXIT_REFUSED`, not by its text, which a student's output could
  imitate; never a silent pass). A bundle is built for named exercises only (``--exercise N``,
  or ``--all``: one zip per exercise, :func:`build_all`);
- ``source/``: the lab (``lab/``, ``models/``, ``pyproject.toml``, ``README.md``);
- ``hidden/``: the instructor's hidden checks, when given (``--hidden-dir``).

The image that ``setup.sh`` leaves
----------------------------------
- ``/autograder/student-runtime/``: a *copy* of the venv's ``numpy/`` and ``numpy.libs/`` and
  nothing else (no lab, no pytest, no MuJoCo), owned by root, world-readable, writable by no
  one else. It is the only thing beyond the standard library on the student's ``sys.path``.
- ``/autograder/source/`` (the lab, its checks, ``hidden/``, the scripts) and
  ``/autograder/venv/`` (the interpreter's site-packages, the lab's editable install): root
  only (:func:`lab.grading.isolation.permissions.lock_away`: group and others lose every
  permission). The venv's ``python3`` is a symbolic link to the system's interpreter, which stays
  executable; its standard library (``/usr/lib/python3.X``) stays world-readable.

What the bundle guarantees in Gradescope's container
----------------------------------------------------
Gradescope runs ``run_autograder`` as root in a Docker container with Docker's default
capabilities, i.e. without ``CAP_SYS_ADMIN``. There:

- **setuid** is always active: each worker runs under a uid of its own, which reads only what
  is world-readable and writes only where everyone may. Because of the locks above, that
  excludes the lab, every check, the hidden checks and the grader's site-packages, with or
  without any other layer. The student's scratch folder lives in a root-owned 0711 folder.
- **Landlock** is active where the host's kernel has it (Linux >= 5.13 with Landlock enabled;
  Docker's default seccomp profile allows its system calls since moby#43199): the student may
  then read only the standard library, the runtime and its scratch, write only its scratch,
  execute nothing, open no TCP connection (ABI >= 4) and signal nothing outside the sandbox
  (ABI >= 6). This also closes what file permissions cannot: ``/proc/<grader>/cmdline``,
  ``/tmp``, world-readable leftovers anywhere on the disk.
- **Namespaces are not** (they need ``CAP_SYS_ADMIN``): no private ``/tmp``, no PID namespace,
  no network namespace. Leftover processes are still killed by uid (the grader is a child
  subreaper and sweeps ``/proc``); writes outside the scratch are stopped by Landlock.
- rlimits (CPU, memory, file size, processes), ``no_new_privs`` and the parent-death signal,
  as everywhere.

How it is verified, not assumed: before official grading (``--json``, as ``run_autograder``
calls it) the grader starts one worker exactly like a student's and lets it try to read
canaries (:mod:`lab.grading.isolation.probe`: a file of the lab, a check, every hidden check, the
grader's site-packages and ``/proc`` entries and environment). If one is reached, the grader
refuses (exit 3, naming what leaked and the missing layer) and ``run_autograder`` gives score 0
with that message as the output. In particular, on a host without Landlock the grader's
``/proc/<pid>/cmdline`` is readable and every submission is refused rather than graded on
trust. :func:`prepare` runs the same probe when the image is built and prints its verdict.

The root ``/autograder`` can be moved with the environment variable ``AUTOGRADER_ROOT``
(the tests run a simulated Gradescope in a temporary folder that way).

Language: the students' feedback is Korean unless the bundle is built with ``--lang en``
(``python -m lab gradescope --lang en``); ``run_autograder`` grades with ``--lang
"$LAB_LANG"``, the environment variable (set it in the assignment's environment to override
the bundle's language) else the built-in default, and its own messages (no file found, the
refusal, a failed run) are in that language too.
"""

from __future__ import annotations

import argparse
import io
import os
import re
import shlex
import shutil
import stat
import sys
import tomllib
import zipfile
from pathlib import Path
from typing import TYPE_CHECKING

from lab import locale

if TYPE_CHECKING:
    from lab.grading.isolation.probe import ProbeResult

#: The lab's source tree: the folder holding ``lab/``, ``models/`` and ``pyproject.toml``.
REPO = Path(__file__).resolve().parents[2]
#: Packages the grading needs beyond the lab's own dependencies (from the ``dev`` extra).
GRADING_EXTRAS = ("pytest",)
#: The students' numpy-only runtime, a folder of the autograder's root.
RUNTIME_DIR = "student-runtime"
#: The trees of the runtime: numpy's package and, when the wheel has them, its libraries.
RUNTIME_TREES = ("numpy", "numpy.libs")
#: The text that starts the grader's refusal when the sandbox is not isolated (shown to the
#: student; ``run_autograder`` knows a refusal by the exit code,
#: :data:`lab.grading.grader.EXIT_REFUSED`, never by this text).
REFUSAL = "refusing official grading"

_EPOCH = (1980, 1, 1, 0, 0, 0)  # fixed timestamps: the same source gives the same zip
_SKIP_DIRS = {"__pycache__", ".pytest_cache", ".ipynb_checkpoints", ".mypy_cache",
              ".ruff_cache", ".hypothesis"}

SETUP_SH = r"""#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder image: a Python >= 3.11
# with venv and pip (apt-get when missing) and the bundled lab in $ROOT/venv; then the
# students' numpy-only runtime, the lab and the checks locked away, and the isolation probe.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="${AUTOGRADER_ROOT:-/autograder}"
export DEBIAN_FRONTEND=noninteractive

installed() {  # $ROOT/venv already imports this bundle's lab (and pytest): nothing to install
  [ -x "$ROOT/venv/bin/python" ] && "$ROOT/venv/bin/python" -I -c '
import os, sys
import pytest, lab.grading.grader
sys.exit(not os.path.samefile(os.path.dirname(lab.__file__), sys.argv[1]))
' "$HERE/source/lab" >/dev/null 2>&1
}

new_enough() { "$1" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; }
find_python() {
  for candidate in python3 python3.13 python3.12 python3.11; do
    if command -v "$candidate" >/dev/null 2>&1 && new_enough "$candidate"; then
      echo "$candidate"; return 0
    fi
  done
  return 1
}

install() {
  PY="$(find_python || true)"
  if [ -z "$PY" ]; then
    apt-get update
    apt-get install -y --no-install-recommends python3 python3-venv python3-pip \
      || apt-get install -y --no-install-recommends python3.11 python3.11-venv
    PY="$(find_python || true)"
    if [ -z "$PY" ]; then
      apt-get install -y --no-install-recommends software-properties-common
      add-apt-repository -y ppa:deadsnakes/ppa
      apt-get update
      apt-get install -y --no-install-recommends python3.11 python3.11-venv
      PY=python3.11
    fi
  fi
  # Debian and Ubuntu ship venv's pip (ensurepip) in a separate package
  if ! "$PY" -c 'import ensurepip, venv' >/dev/null 2>&1; then
    apt-get update
    apt-get install -y --no-install-recommends "$(basename "$PY")-venv" || \
      apt-get install -y --no-install-recommends python3-venv
  fi
  "$PY" -m venv "$ROOT/venv"
  "$ROOT/venv/bin/python" -m pip install --upgrade pip
  "$ROOT/venv/bin/python" -m pip install -e "$HERE/source" @EXTRAS@
}

if installed; then echo "the lab is already installed in $ROOT/venv"; else install; fi
"$ROOT/venv/bin/python" -I -c 'import lab.grading.grader' && echo "the lab is installed"
# The students' runtime ($ROOT/student-runtime: numpy only); $HERE (the lab, the hidden
# checks) and $ROOT/venv made root-only; then the isolation probe, its verdict printed here.
"$ROOT/venv/bin/python" -I -m lab.grading.gradescope prepare "$ROOT" --source "$HERE"
"""

RUN_AUTOGRADER = r"""#!/usr/bin/env bash
# Gradescope runs this for every submission (working directory /autograder; AUTOGRADER_ROOT
# moves the root). It grades the first notebook, else the first .py, of submission/ and always
# leaves a valid results/results.json: score 0 with the reason when the grading fails or the
# grader refuses because the sandbox is not isolated.
ROOT="${AUTOGRADER_ROOT:-/autograder}"
RESULTS="$ROOT/results/results.json"
# the feedback's language: $LAB_LANG, else the bundle's (python -m lab gradescope --lang)
LAB_LANG="${LAB_LANG:-@LANG@}"
export LAB_LANG
@MESSAGES@
mkdir -p "$ROOT/results"
rm -f "$RESULTS"
if [ -x "$ROOT/venv/bin/python3" ]; then PATH="$ROOT/venv/bin:$PATH"; fi
export PATH
# the students' numpy-only runtime, built by setup.sh (without it the grader uses its own
# numpy, and its isolation probe still decides whether it may grade)
if [ -d "$ROOT/@RUNTIME@/numpy" ]; then
  export LAB_STUDENT_RUNTIME="$ROOT/@RUNTIME@"
else
  echo "warning: no student runtime in $ROOT/@RUNTIME@ (did setup.sh run?)"
fi

fallback() {  # $1: what the student reads; a score of 0
  if ! RESULTS="$RESULTS" MESSAGE="$1" python3 -I -c '
import json, os
path, tmp = os.environ["RESULTS"], os.environ["RESULTS"] + ".tmp"
data = {"score": 0.0, "execution_time": 0.0, "output": os.environ["MESSAGE"], "tests": [],
        "visibility": "visible", "stdout_visibility": "hidden"}
with open(tmp, "w", encoding="utf-8") as f:
    json.dump(data, f, indent=2)
os.replace(tmp, path)
' 2>/dev/null; then
    printf '{"score": 0.0, "execution_time": 0.0, "output": "%s", "tests": [], %s}\n' \
      "$MSG_CRASHED" '"visibility": "visible", "stdout_visibility": "hidden"' > "$RESULTS"
  fi
}

first() {  # SUBMISSION: the first file of submission/ named *.$1 (in byte order), ignoring
  # editor leftovers; the names NUL-separated all the way, so a name holding a newline is one
  local found=()
  mapfile -d '' -t found < <(find "$ROOT/submission" -type f -name "*.$1" \
    ! -path '*/.ipynb_checkpoints/*' ! -path '*/__MACOSX/*' ! -name '.*' -print0 2>/dev/null \
    | LC_ALL=C sort -z)
  SUBMISSION="${found[0]:-}"
}

first ipynb
if [ -z "$SUBMISSION" ]; then first py; fi
if [ -z "$SUBMISSION" ]; then
  echo "no .ipynb or .py file in $ROOT/submission"
  fallback "$MSG_NO_FILE"
  exit 0
fi

ARGS=(@GRADE_ARGS@)
if [ -d "$ROOT/source/hidden" ]; then ARGS+=(--hidden-dir "$ROOT/source/hidden"); fi
cd "$ROOT" || exit 0
LOG="$(mktemp)"
OUT="$(mktemp)"
# the path after "--": a file named "-h" or "a<newline>-h<newline>b.py" is a path, not an option
python3 -I -m lab grade --json "$RESULTS" --lang "$LAB_LANG" "${ARGS[@]}" -- "$SUBMISSION" \
  >"$OUT" 2>"$LOG"
STATUS=$?
cat "$OUT"
cat "$LOG" >&2
if [ "$STATUS" -eq @REFUSED@ ]; then
  # the grader's exit code for "not isolated" (nothing the student's code prints can set it:
  # the probe refuses before any of it runs): no score rather than one that cannot be trusted
  echo "the grader refused to grade (exit code $STATUS); writing a score of 0"
  fallback "$MSG_REFUSED

$(head -c 4000 "$LOG")"
elif [ "$STATUS" -gt 1 ] || ! python3 -I -c '
import json, sys
data = json.load(open(sys.argv[1], encoding="utf-8"))
assert isinstance(data, dict) and isinstance(data.get("score"), (int, float))
assert isinstance(data.get("tests", []), list)
' "$RESULTS" 2>/dev/null; then
  echo "grading failed (exit code $STATUS); writing a score of 0"
  # shellcheck disable=SC2059  # the format is the bundle's own message
  fallback "$(printf "$MSG_FAILED" "$(basename "$SUBMISSION")")
$(tail -n 20 "$LOG")"
fi
rm -f "$LOG" "$OUT"
exit 0
"""


def _extras(pyproject: Path) -> list[str]:
    """The requirement strings of :data:`GRADING_EXTRAS` in the ``dev`` extra of
    ``pyproject.toml`` (one source of truth for their versions)."""
    data = tomllib.loads(pyproject.read_text(encoding="utf-8"))
    dev = data.get("project", {}).get("optional-dependencies", {}).get("dev", [])
    found = {}
    for req in dev:
        name = re.match(r"[A-Za-z0-9_.\-]+", req)
        if name and name.group(0).lower() in GRADING_EXTRAS:
            found[name.group(0).lower()] = req
    return [found.get(name, name) for name in GRADING_EXTRAS]


def _files(folder: Path):
    for path in sorted(folder.rglob("*")):
        rel = path.relative_to(folder)
        if any(part in _SKIP_DIRS for part in rel.parts) or path.suffix in (".pyc", ".pyo"):
            continue
        if path.is_file():
            yield path, rel


def _add(zf: zipfile.ZipFile, name: str, data: bytes, executable: bool = False) -> None:
    info = zipfile.ZipInfo(name, date_time=_EPOCH)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = ((0o100755 if executable else 0o100644) & 0xFFFF) << 16
    zf.writestr(info, data)


def _exercises_with_checks(*folders) -> set[int]:
    """The exercise numbers N of the check files ``test_ex<N>_*.py`` in the folders."""
    found = set()
    for folder in folders:
        if folder is not None and Path(folder).is_dir():
            for path in Path(folder).rglob("test_ex*_*.py"):
                digits = path.name[len("test_ex"):].split("_", 1)[0]
                if digits.isdigit():
                    found.add(int(digits))
    return found


#: run_autograder's own messages to the student (shell variables; MSG_FAILED is a printf format
#: with the file's name as its %s): the keys of lab.locale's "report" area.
_SCRIPT_MESSAGES = {"MSG_NO_FILE": "report.gs.no_file", "MSG_REFUSED": "report.gs.refused",
                    "MSG_FAILED": "report.gs.failed", "MSG_CRASHED": "report.gs.crashed"}


def _script_messages() -> str:
    """The shell lines that set run_autograder's messages in the language of ``$LAB_LANG``."""
    lines = ['case "$LAB_LANG" in']
    for lang in locale.LANGS:
        values = " ".join(f"{var}={shlex.quote(locale.say(key, lang=lang, name='%s'))}"
                          for var, key in _SCRIPT_MESSAGES.items())
        lines.append(f"  {lang}) {values} ;;")
    lines.append(f"  *) echo \"warning: LAB_LANG={'$'}LAB_LANG is not one of "
                 f"{', '.join(locale.LANGS)}\"; LAB_LANG={locale.DEFAULT}")
    default = " ".join(f"{var}={shlex.quote(locale.say(key, lang=locale.DEFAULT, name='%s'))}"
                       for var, key in _SCRIPT_MESSAGES.items())
    lines.append(f"     {default} ;;")
    lines.append("esac")
    return "\n".join(lines)


def bundle_files(repo: Path = REPO, hidden_dir=None,
                 exercises=None, lang: str = locale.DEFAULT) -> dict[str, Path | str]:
    """What goes into the zip: {name in the zip: file on disk, or the text of a script}.
    ``lang``: the feedback's default language (run_autograder's ``$LAB_LANG`` overrides it)."""
    repo = Path(repo)
    if lang not in locale.LANGS:
        raise ValueError(f"--lang must be one of {', '.join(locale.LANGS)}; got {lang!r}")
    missing = [p for p in ("lab", "models", "pyproject.toml", "README.md")
               if not (repo / p).exists()]
    if missing:
        raise ValueError(f"the lab's source tree {str(repo)!r} lacks {', '.join(missing)}: "
                         f"build the bundle from a checkout of the lab")
    from lab.grading.grader import EXIT_REFUSED

    extras = " ".join(f"'{e}'" for e in _extras(repo / "pyproject.toml"))
    grade_args = []
    if not exercises:
        raise ValueError(NAME_THE_ASSIGNMENT)
    available = _exercises_with_checks(repo / "lab" / "grading" / "checks", hidden_dir)
    for n in sorted(set(exercises)):
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"an exercise is a number; got {n!r}")
        if n not in available:
            raise ValueError(f"there is no check for exercise {n}; exercises with checks: "
                             f"{', '.join(map(str, sorted(available)))}")
        grade_args += ["--exercise", str(n)]
    out: dict[str, Path | str] = {
        "setup.sh": SETUP_SH.replace("@EXTRAS@", extras),
        "run_autograder": RUN_AUTOGRADER.replace("@GRADE_ARGS@", " ".join(grade_args))
        .replace("@RUNTIME@", RUNTIME_DIR).replace("@REFUSED@", str(EXIT_REFUSED))
        .replace("@MESSAGES@", _script_messages()).replace("@LANG@", lang),
    }
    for folder in ("lab", "models"):
        for path, rel in _files(repo / folder):
            out[f"source/{folder}/{rel.as_posix()}"] = path
    for name in ("pyproject.toml", "README.md"):
        out[f"source/{name}"] = repo / name
    if hidden_dir is not None:
        hidden = Path(hidden_dir)
        if not hidden.is_dir():
            raise ValueError(f"the hidden checks folder {str(hidden_dir)!r} is not a folder")
        files = list(_files(hidden))
        if not any(rel.name.startswith("test_") and rel.suffix == ".py" for _, rel in files):
            raise ValueError(f"no test_*.py check file in {str(hidden_dir)!r}")
        for path, rel in files:
            out[f"hidden/{rel.as_posix()}"] = path
    return out


#: Why a bundle without named exercises is refused (one line).
NAME_THE_ASSIGNMENT = ("a Gradescope bundle grades the assignment you name, not the exercise a "
                       "file claims: give --exercise N (repeat it for an assignment of several "
                       "exercises) or --all (one zip per exercise)")


def build(out="autograder.zip", hidden_dir=None, exercises=None, repo: Path = REPO,
          lang: str = locale.DEFAULT) -> Path:
    """Write the Gradescope autograder zip for the assignment ``exercises`` to ``out``;
    returns its path.

    ``exercises``: the exercises the assignment grades (one Gradescope assignment per exercise
    notebook: ``[N]``), required (ValueError :data:`NAME_THE_ASSIGNMENT` without): baked into
    ``run_autograder`` as ``--exercise N``, so every submission is graded on them, whatever
    its notebook records, and scores at most their points. ``hidden_dir``: a folder of
    instructor check files, bundled as ``hidden/`` and graded with ``--hidden-dir`` (their
    checks' details are shown after the grades are published). ``lang``: the language of the
    students' feedback (``"ko"``, the default, or ``"en"``; ``$LAB_LANG`` in the assignment's
    environment overrides it).
    """
    from lab.grading.report import write_bytes_atomic

    files = bundle_files(repo, hidden_dir, exercises, lang)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        for name, item in files.items():
            if isinstance(item, str):
                _add(zf, name, item.encode("utf-8"), executable=True)
            else:
                _add(zf, name, item.read_bytes(), executable=item.suffix == ".sh")
    out = Path(out)
    if out.is_dir():
        out = out / "autograder.zip"
    return write_bytes_atomic(buf.getvalue(), out)


def build_all(out=".", hidden_dir=None, repo: Path = REPO, lang: str = locale.DEFAULT
              ) -> list[Path]:
    """One bundle per exercise that has checks (:func:`build` with ``[N]``), for one Gradescope
    assignment each: ``out`` a folder (created if missing) gets ``autograder-exN.zip``; a file
    name ``NAME.zip`` gives ``NAME-exN.zip`` beside it. Returns the paths, by exercise."""
    out = Path(out)
    if out.suffix == ".zip" and not out.is_dir():
        folder, stem = out.parent, out.stem
    else:
        folder, stem = out, "autograder"
        folder.mkdir(parents=True, exist_ok=True)
    exercises = sorted(_exercises_with_checks(Path(repo) / "lab" / "grading" / "checks",
                                              hidden_dir))
    return [build(folder / f"{stem}-ex{n}.zip", hidden_dir, [n], repo, lang)
            for n in exercises]


# ---------------------------------------------------------------------- the image (setup.sh)


def build_runtime(dest) -> Path:
    """Build the students' numpy-only runtime in ``dest`` (replacing what is there) and return
    it: a copy of this interpreter's ``numpy/`` and ``numpy.libs/`` (:data:`RUNTIME_TREES`),
    symbolic links resolved, folders 0755 and files 0644 (0755 when executable), nothing else.

    A copy, not links: the venv it comes from is then locked away, and hard links would share
    its files' modes. Built beside ``dest`` and swapped in, so a failure leaves no half runtime.
    """
    import numpy

    numpy_dir = Path(numpy.__file__).resolve().parent
    trees = [numpy_dir] + [p for p in (numpy_dir.parent / "numpy.libs",) if p.is_dir()]
    dest = Path(dest)
    new, old = dest.with_name(f".{dest.name}.new"), dest.with_name(f".{dest.name}.old")
    for leftover in (new, old):
        _remove(leftover)
    new.mkdir(mode=0o755)
    try:
        for tree in trees:
            shutil.copytree(tree, new / tree.name, symlinks=False)
        _publish(new)
        found = sorted(os.listdir(new))
        if not set(found) <= set(RUNTIME_TREES) or "numpy" not in found:
            raise RuntimeError(f"the student runtime would hold {found}, not just numpy")
        if os.path.lexists(dest):
            os.replace(dest, old)
        os.replace(new, dest)
    finally:
        _remove(new)
        _remove(old)
    return dest


def _publish(top: Path) -> None:
    """Everyone may read ``top`` (and execute what was executable), only its owner write."""
    for folder, _dirs, files in os.walk(top):
        os.chmod(folder, 0o755)
        for name in files:
            path = os.path.join(folder, name)
            mode = os.lstat(path).st_mode
            os.chmod(path, 0o755 if mode & stat.S_IXUSR else 0o644)


def _remove(path: Path) -> None:
    if path.is_symlink() or path.is_file():
        path.unlink()
    elif path.is_dir():
        shutil.rmtree(path)


def prepare(root, source=None, probe: bool = True
            ) -> tuple[Path, list[str], ProbeResult | None]:
    """What ``setup.sh`` does once the lab is installed, in the autograder's ``root``:

    1. :func:`build_runtime` in ``root/student-runtime``;
    2. :func:`lab.grading.isolation.permissions.lock_away` of ``source`` (default
       ``root/source``: the lab, its checks, the hidden checks) and of ``root/venv`` (a
       symbolic link is left alone);
    3. with ``probe``, :func:`lab.grading.isolation.probe.run_probe` as ``run_autograder`` will
       run it (``LAB_STUDENT_RUNTIME`` set, the bundle's hidden checks as canaries).

    Returns (the runtime, the paths locked, the probe's :class:`ProbeResult` or None).
    """
    from lab.grading.isolation import permissions
    from lab.grading.isolation.sandbox import RUNTIME_ENV

    root = Path(root).resolve()
    source = Path(source).resolve() if source is not None else root / "source"
    runtime = build_runtime(root / RUNTIME_DIR)
    locked = permissions.lock_away(source, root / "venv")
    result = None
    if probe:
        from lab.grading.isolation.probe import run_probe

        os.environ[RUNTIME_ENV] = str(runtime)
        hidden = source / "hidden"
        result = run_probe(hidden_dir=hidden if hidden.is_dir() else None)
    return runtime, locked, result


def _main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m lab.grading.gradescope",
        description="The Gradescope image's last step (setup.sh calls it, as root): build the "
        "students' numpy-only runtime, lock the lab, the checks and the venv away from the "
        "sandbox's uid, and print the isolation probe's verdict.")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("prepare", help="build the runtime, lock away, probe")
    p.add_argument("root", help="the autograder's root (/autograder on Gradescope)")
    p.add_argument("--source", help="the unzipped bundle (default ROOT/source)")
    p.add_argument("--no-probe", action="store_true", help="skip the isolation probe")
    args = parser.parse_args(argv)
    runtime, locked, result = prepare(args.root, args.source, probe=not args.no_probe)
    count = sum(len(files) for _, _, files in os.walk(runtime))
    print(f"student runtime: {runtime} ({count} files: {', '.join(sorted(os.listdir(runtime)))})")
    for path in locked:
        print(f"locked away (owner only): {path}")
    venv = runtime.parent / "venv"
    if venv.is_symlink():
        print(f"warning: {venv} is a symbolic link and was not locked away")
    if result is None:
        return 0
    print(f"isolation: {result.summary(lang='en')}")  # setup.sh: the instructor's log
    if result.error:
        return 1  # the sandbox cannot even start: no submission could be graded
    if not result.isolated:
        print(f"WARNING: every submission will get a score of 0 with this message until it is "
              f"fixed: {result.refusal()}")
    return 0


if __name__ == "__main__":
    sys.exit(_main())
