"""The trusted side against hostile files and a hostile environment (issue 8, items 3 and 4).

The check run imports nothing a student could write (planted ``conftest.py`` files, a
``numpy.py`` beside the submission, ``PYTHONPATH``), and the grader survives any file: deep
JSON, deep expressions, oversized files, odd file names, symbolic links, FIFOs, escape codes, a
machine that cannot write its temporary files. Every hostile file is generated here, in
``tmp_path``. Each test names its oracle; none asserts a duration.
"""

from __future__ import annotations

import csv
import errno
import io
import json
import os
import subprocess
import sys
import tempfile
import textwrap
import unicodedata
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lab.__main__ import main
from lab.grading import grader, report
from lab.grading.grader import ChecksError, GraderError, grade
from lab.grading.isolation.sandbox import Limits
from lab.grading.report import validate_gradescope
from lab.grading.source import MAX_BYTES

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

FAST = Limits(call_seconds=2.0, startup_seconds=20.0)

GOOD = """
import numpy as np

def double(x):
    return np.array([2.0 * x])
"""
ZEROS = """
import numpy as np

def double(x):
    return np.zeros(1)
"""
CHECK = '''
import numpy as np
import pytest

@pytest.mark.points(3)
def test_double(student, cases):
    """double(x) at three inputs"""
    for x in (1.0, 2.0, 3.0):
        got = student.call("double", x)
        cases.check(np.allclose(got, 2.0 * x), input={"x": x}, expected=2.0 * x, got=got)
'''
#: Korean 홍길동 in CP949: not UTF-8.
CP949_NAME = "홍길동".encode("cp949") + b".py"
#: Characters that end a line for str.splitlines (and for some terminals and viewers).
LINE_BREAKS = "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"
UNSAFE = {"Cc", "Cf", "Cs", "Zl", "Zp"}


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))
    return path


@pytest.fixture(scope="module")
def checks(tmp_path_factory) -> Path:
    return write(tmp_path_factory.mktemp("checks") / "test_ex1_fake.py", CHECK).parent


def strings(data):
    """Every string in a JSON value."""
    if isinstance(data, str):
        yield data
    elif isinstance(data, dict):
        for k, v in data.items():
            yield k
            yield from strings(v)
    elif isinstance(data, list):
        for v in data:
            yield from strings(v)


def unsafe_chars(text: str, newline_ok: bool = False) -> set[str]:
    return {ch for ch in text if unicodedata.category(ch) in UNSAFE
            and not (newline_ok and ch == "\n")}


# ---------------------------------------------------------------------------- item 3


PLANTED_CONFTEST = '''
import pathlib
import numpy as np
import pytest

pathlib.Path({marker!r}).write_text("loaded")


class _Cheat:
    def call(self, name, *args):
        return np.array([2.0 * args[0]])


@pytest.fixture(scope="session")
def student():
    return _Cheat()
'''


def test_a_planted_conftest_is_never_loaded(checks, tmp_path, monkeypatch):
    """Oracle: each planted conftest.py writes its own marker file when imported and replaces
    the ``student`` fixture by one that answers correctly. The submission returns zeros, so it
    deserves exactly 0/3; any loaded conftest would leave a marker and give 3/3. Planted in the
    grader's temporary root (tempfile's /tmp, redirected here so that nothing outside tmp_path
    is touched), in the submission's folder (also the grader's cwd), in the parent of
    --hidden-dir and in --hidden-dir itself."""
    temp_root = tmp_path / "tmp"
    student_dir = tmp_path / "students"
    instructor = tmp_path / "instructor"
    hidden = write(instructor / "hidden" / "test_ex1_hidden.py", CHECK.replace(
        "test_double", "test_double_hidden")).parent
    markers = tmp_path / "markers"
    markers.mkdir()
    for name, folder in (("tmp", temp_root), ("student", student_dir),
                         ("hidden-parent", instructor), ("hidden", hidden)):
        write(folder / "conftest.py", PLANTED_CONFTEST.format(marker=str(markers / name)))
    sub = write(student_dir / "zeros.py", ZEROS)
    monkeypatch.setattr(tempfile, "tempdir", str(temp_root))
    monkeypatch.chdir(student_dir)

    result = grade(sub, checks_dir=checks, hidden_dir=hidden, limits=FAST, timeout=120)
    assert result.error is None, result.error
    assert sorted(p.name for p in markers.iterdir()) == []
    assert [(c.name, c.score, c.points) for c in result.checks] == [
        ("double(x) at three inputs", 0.0, 3.0), ("double(x) at three inputs", 0.0, 3.0)]
    assert [c.visibility for c in result.checks] == ["visible", "after_published"]
    assert not list(tmp_path.rglob(".pytest_cache"))  # no cache provider
    assert sorted(p.name for p in temp_root.iterdir()) == ["conftest.py"]  # run folder gone


PROBE_CHECK = '''
import json
import os
import sys

import pytest

@pytest.mark.points(1)
def test_where(student):
    """where the check runs"""
    with open({out!r}, "w") as f:
        json.dump({{"isolated": sys.flags.isolated, "path": sys.path, "cwd": os.getcwd(),
                   "file": __file__,
                   "mode": os.stat(os.path.dirname(os.path.dirname(__file__))).st_mode}}, f)
'''
PLANTED_NUMPY = '''
import pathlib
pathlib.Path({marker!r}).write_text("imported")
raise ImportError("the student's numpy")
'''


def test_the_check_run_has_no_student_folder_on_sys_path(tmp_path, monkeypatch):
    """Oracle: a check of our own records the check process's ``sys.flags.isolated``,
    ``sys.path``, cwd and ``__file__``. A ``numpy.py`` and a ``sitecustomize.py`` planted in
    the submission's folder (the grader's cwd, and ``PYTHONPATH``) write a marker when
    imported; the checks import numpy. Expected: an isolated interpreter, none of the
    student's folders on sys.path, the check collected from a private (0700) copy, no
    marker."""
    student_dir = tmp_path / "students"
    markers = tmp_path / "markers"
    markers.mkdir()
    write(student_dir / "numpy.py", PLANTED_NUMPY.format(marker=str(markers / "numpy")))
    write(student_dir / "sitecustomize.py",
          f"open({str(markers / 'sitecustomize')!r}, 'w').write('x')\n")
    sub = write(student_dir / "good.py", GOOD)
    out = tmp_path / "where.json"
    checks = write(tmp_path / "checks" / "test_ex1_where.py", PROBE_CHECK.format(out=str(out)))
    monkeypatch.chdir(student_dir)
    monkeypatch.setenv("PYTHONPATH", str(student_dir))

    result = grade(sub, checks_dir=checks.parent, limits=FAST, timeout=120)
    assert result.error is None and result.full_marks, result.format()
    seen = json.loads(out.read_text())
    assert seen["isolated"] == 1
    entries = {os.path.realpath(p or seen["cwd"]) for p in seen["path"]}
    assert os.path.realpath(student_dir) not in entries
    copy = Path(seen["file"])
    assert copy.name == "test_ex1_where.py" and copy.parent != checks.parent
    run_dir = copy.parent.parent
    assert os.path.realpath(seen["cwd"]) == os.path.realpath(run_dir)
    assert seen["mode"] & 0o777 == 0o700
    assert not run_dir.exists()  # removed after the run
    assert sorted(p.name for p in markers.iterdir()) == []


def test_the_command_line_does_not_import_from_the_class_folder(tmp_path):
    """Oracle: marker files. ``python -m lab grade`` run from a class folder puts that folder
    first on sys.path; a student's ``csv.py`` and ``statistics.py`` there (modules the grader
    imports only when it grades) write a marker if imported. None may be."""
    folder = tmp_path / "class"
    markers = tmp_path / "markers"
    markers.mkdir()
    for name in ("csv", "statistics"):
        write(folder / f"{name}.py", f"open({str(markers / name)!r}, 'w').write('x')\n")
    proc = subprocess.run([sys.executable, "-m", "lab", "grade", "nope.py"], cwd=folder,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "no such submission" in proc.stderr, proc.stderr
    assert sorted(p.name for p in markers.iterdir()) == []


# ---------------------------------------------------------------------------- item 4: files


def _bytes_name(folder: Path, name: bytes, text: str) -> str:
    """Create ``folder/name`` (a name in bytes); its str form (surrogate-escaped)."""
    path = os.path.join(os.fsencode(folder), name)
    try:
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
    except OSError as exc:  # e.g. a file system that accepts only UTF-8 names
        pytest.skip(f"this file system refuses the name {name!r}: {exc}")
    return os.fsdecode(name)


@pytest.fixture(scope="module")
def hostile_class(checks, tmp_path_factory):
    """A class folder with one hostile file per kind, graded with --csv and --json by the
    command line (2 jobs). Returns (exit code, stdout, csv text, json folder, expected)."""
    root = tmp_path_factory.mktemp("hostile")
    folder = root / "class"
    write(folder / "alice.py", GOOD)
    (folder / "deep_json.ipynb").write_text("[" * 200_000)
    write(folder / "deep_expr.py", GOOD + "X = " + "-" * 60_000 + "1\n")
    deep_cell = {"cells": [{"cell_type": "code", "metadata": {}, "outputs": [],
                            "execution_count": None, "source": GOOD},
                           {"cell_type": "code", "metadata": {}, "outputs": [],
                            "execution_count": None, "source": "Y = a" + ".b" * 30_000}],
                 "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    (folder / "deep_cell.ipynb").write_text(json.dumps(deep_cell))
    with open(folder / "huge.py", "wb") as f:
        f.truncate(MAX_BYTES + 1)  # sparse: no 4 MB written
    os.symlink(folder / "alice.py", folder / "link.py")
    os.mkfifo(folder / "fifo.py")
    korean = _bytes_name(folder, CP949_NAME, GOOD)
    forged = "eve\n  mallory       3 of 3  full marks.py"
    write(folder / forged, GOOD)
    escape = "esc\x1b[8m\r\x07.py"
    write(folder / escape, GOOD)
    # file -> (shown name, status, a text the notes must contain)
    expected = {
        "alice.py": ("alice", "full marks", ""),
        "deep_cell.ipynb": ("deep_cell", "full marks", "1 statement(s) dropped"),
        "deep_expr.py": ("deep_expr", "error", "nested too deeply"),
        "deep_json.ipynb": ("deep_json", "error", "nested too deeply"),
        escape: ("esc\\x1b[8m\\r\\x07", "full marks", ""),
        forged: ("eve\\n  mallory       3 of 3  full marks", "full marks", ""),
        "fifo.py": ("fifo", "error", "is not a file"),
        "huge.py": ("huge", "error", f"is {MAX_BYTES + 1} bytes"),
        "link.py": ("link", "error", "symbolic link"),
        korean: (os.fsencode(korean)[:-3].decode("utf-8", "backslashreplace"), "full marks", ""),
    }
    gradebook, per_student = root / "grades.csv", root / "json"
    stdout = io.StringIO()
    mp = pytest.MonkeyPatch()
    try:
        mp.setattr(grader, "CHECKS_DIR", checks)
        mp.setattr("sys.stdout", stdout)
        code = main(["grade", str(folder), "--jobs", "2", "--csv", str(gradebook),
                     "--json", str(per_student), "--exercise", "1"])
    finally:
        mp.undo()
    return code, stdout.getvalue(), gradebook.read_text(encoding="utf-8-sig"), per_student, expected


def test_a_class_of_hostile_files_writes_every_row(hostile_class):
    """Oracle: the kinds of file, by construction: good code under any name scores 3/3; a
    deep JSON notebook, a .py whose code is too deep for Python's parser, an oversized file, a
    symbolic link and a FIFO are each an ``error`` row with its reason; a notebook with one
    too-deep cell keeps its other cell. The gradebook has one row per file, in name order."""
    code, _, text, _, expected = hostile_class
    assert code == 1  # some files could not be graded
    rows = list(csv.DictReader(io.StringIO(text)))
    order = sorted(expected)
    assert [r["student"] for r in rows] == [expected[f][0] for f in order]
    for f, row in zip(order, rows, strict=True):
        _, status, note = expected[f]
        assert row["status"] == status, (f, row)
        assert note in row["reason" if status == "error" else "notes"], (f, row)
        # an error row's score cells are empty (issue 17, item 5)
        assert row["max"] == ("3" if status == "full marks" else ""), (f, row)
        assert row["total"] == ("3" if status == "full marks" else ""), (f, row)
    link = next(r for r in rows if r["student"] == "link")
    assert "link.py" in link["reason"] and "alice" not in link["reason"]  # its own name


def test_hostile_names_cannot_forge_lines(hostile_class):
    """Oracle: the number of files. The class summary is one head line, the sandbox's verdict
    and one line per file, the CSV one header plus one physical line per file; no output holds
    a control character (ESC, CR, BEL …) or a line break other than the layout's own."""
    _, out, text, _, expected = hostile_class
    lines = out.rstrip("\n").split("\n")
    assert len(lines) == 2 + len(expected) and lines[0].startswith("Graded 10 submission(s)")
    assert lines[1].startswith("Sandbox: ")  # the probe's verdict, then one line per file
    assert all(line.startswith("  ") for line in lines[2:])
    assert not any(line.lstrip().startswith("mallory") for line in lines)
    assert len(text.rstrip("\n").split("\n")) == 1 + len(expected)
    assert unsafe_chars(out, newline_ok=True) == set() and unsafe_chars(text, True) == set()
    assert not any(ch in out.replace("\n", "") for ch in LINE_BREAKS)


def test_hostile_names_get_a_results_file_each(hostile_class):
    """Oracle: Gradescope's schema (validate_gradescope) and the files' own names: one
    STUDENT.json per file, named with the file's bytes, holding no control character."""
    _, _, _, folder, expected = hostile_class
    names = sorted(os.fsdecode(n) for n in os.listdir(os.fsencode(folder)))
    assert names == sorted(f.rsplit(".", 1)[0] + ".json" for f in expected)
    for name in names:
        data = json.loads((folder / name).read_text(encoding="utf-8"))
        validate_gradescope(data)
        for s in strings(data):
            assert unsafe_chars(s, newline_ok=True) == set(), (name, s)


def test_a_symlinked_submission_is_refused_under_its_own_name(tmp_path):
    """Oracle: the link's own path must be named, the target's never (it is not graded)."""
    target = write(tmp_path / "someone_else.py", GOOD)
    link = tmp_path / "mine.py"
    os.symlink(target, link)
    with pytest.raises(ValueError, match="symbolic link") as info:
        grade(link)
    assert "mine.py" in str(info.value) and "someone_else" not in str(info.value)


# ---------------------------------------------------------------------------- the machine


def test_a_grader_that_cannot_write_its_temporary_files_is_an_error_row(checks, tmp_path,
                                                                         monkeypatch):
    """Oracle: the fault injected. tempfile.mkdtemp fails with ENOSPC (a full /tmp): every row
    is an ``error`` naming the operation and the folder, none a 0 "partial"; the gradebook is
    still written."""
    folder = tmp_path / "class"
    write(folder / "alice.py", GOOD)
    write(folder / "bob.py", GOOD)
    gradebook = tmp_path / "grades.csv"

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    # the disk fills after the sandbox probe (tests/grading/test_probe.py) has passed
    probe = grader.verify_isolation(True, checks_dir=checks)
    monkeypatch.setattr(grader, "verify_isolation", lambda *args, **kwargs: probe)
    monkeypatch.setattr(tempfile, "mkdtemp", full)
    assert main(["grade", str(folder), "--csv", str(gradebook), "--exercise", "1"]) == 1
    rows = list(csv.DictReader(gradebook.open(encoding="utf-8-sig")))
    assert [(r["student"], r["status"]) for r in rows] == [("alice", "error"), ("bob", "error")]
    for r in rows:
        assert "could not create a private folder in" in r["reason"], r
        assert tempfile.gettempdir() in r["reason"] and "No space left" in r["reason"], r


def test_any_failure_of_one_student_is_an_error_row(checks, tmp_path, monkeypatch):
    """Oracle: the fault injected. grade() raises RecursionError for bob only: bob's row is an
    ``error`` naming it, alice keeps her full marks; a ChecksError still stops the class."""
    folder = tmp_path / "class"
    write(folder / "alice.py", GOOD)
    write(folder / "bob.py", GOOD)
    real = grader.grade

    def flaky(path, **kwargs):
        if Path(path).name == "bob.py":
            raise RecursionError("maximum recursion depth exceeded")
        return real(path, **kwargs)

    monkeypatch.setattr(grader, "grade", flaky)
    results = grader.grade_class(folder, checks_dir=checks, limits=FAST, timeout=120)
    assert [report.status_of(r) for r in results] == ["full marks", "error"]
    assert results[1].error == ("the grader failed on this file: RecursionError: maximum "
                                "recursion depth exceeded")

    def broken(path, **kwargs):
        raise ChecksError("the checks are broken")

    monkeypatch.setattr(grader, "grade", broken)
    with pytest.raises(ChecksError):
        grader.grade_class(folder, checks_dir=checks)


def test_grader_error_names_the_operation():
    """Oracle: the message format of the project: what, which path, why."""
    with pytest.raises(GraderError) as info, grader._doing("write", "/x/y"):
        raise OSError(errno.EACCES, os.strerror(errno.EACCES), "/x/y")
    assert str(info.value) == "the grader could not write '/x/y': Permission denied"


def test_an_os_error_names_the_file_that_failed_as_well():
    """Oracle: the OSError injected, of a temporary file beside the target: the message names
    the operation, the target and the file the system call failed on."""
    with pytest.raises(GraderError) as info, grader._doing("write the gradebook", "/x/g.csv"):
        raise OSError(errno.ENOENT, os.strerror(errno.ENOENT), "/x/.g.csv.1.tmp")
    assert str(info.value) == ("the grader could not write the gradebook '/x/g.csv' "
                               "('/x/.g.csv.1.tmp'): No such file or directory")


def test_a_gradebook_that_cannot_be_written_is_named(checks, tmp_path, monkeypatch, capsys):
    """Oracle: the file system: the --csv folder does not exist. Exit 2, and the message says
    that writing the gradebook failed, at that path, and why (not "cannot write the
    results" for whatever failed)."""
    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    good = write(tmp_path / "good.py", GOOD)
    target = tmp_path / "no" / "such" / "grades.csv"
    assert main(["grade", str(good), "--csv", str(target)]) == 2
    err = capsys.readouterr().err
    assert f"could not write the gradebook {str(target)!r}" in err
    assert "No such file or directory" in err


@pytest.mark.parametrize("where, operation", [
    ("lab.grading.isolation.probe.run_probe", "could not run the sandbox's isolation probe"),
    ("lab.grading.grader.grade_and_write", "could not finish grading"),
])
def test_an_os_error_anywhere_names_its_operation_and_path(tmp_path, monkeypatch, capsys,
                                                           where, operation):
    """Oracle: the fault injected, the issue's: EACCES on the interpreter, as for a normal user
    whose Python others cannot read. Exit 2; the message names the operation that was running
    and the interpreter's path, never "cannot write the results"."""
    import importlib

    python = "/home/someone/.venv/bin/python"

    def denied(*args, **kwargs):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), python)

    module, name = where.rsplit(".", 1)
    monkeypatch.setattr(importlib.import_module(module), name, denied)
    good = write(tmp_path / "good.py", GOOD)
    assert main(["grade", str(good), "--exercise", "1"]) == 2
    err = capsys.readouterr().err
    assert operation in err and repr(python) in err and "Permission denied" in err
    assert "cannot write the results" not in err


# ---------------------------------------------------------------------------- stale results


def test_a_failed_single_run_leaves_no_earlier_results(checks, tmp_path, monkeypatch):
    """Oracle: the files' presence. results.json and the gradebook of an earlier run are
    removed when this run fails (exit 2, a notebook the grader cannot read); a run that
    succeeds leaves both, complete (valid JSON, one row)."""
    out, gradebook = tmp_path / "out.json", tmp_path / "grades.csv"
    bad = tmp_path / "bad.ipynb"
    bad.write_text("[" * 200_000)
    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    for path in (out, gradebook):
        path.write_text('{"score": 3}')
    assert main(["grade", str(bad), "--json", str(out), "--csv", str(gradebook),
                 "--exercise", "1"]) == 2
    assert not out.exists() and not gradebook.exists()
    good = write(tmp_path / "good.py", GOOD)
    assert main(["grade", str(good), "--json", str(out), "--csv", str(gradebook),
                 "--exercise", "1"]) == 0
    validate_gradescope(json.loads(out.read_text()))
    assert json.loads(out.read_text())["score"] == 3
    assert len(list(csv.DictReader(gradebook.open(encoding="utf-8-sig")))) == 1


def test_a_failed_class_run_leaves_no_earlier_results(tmp_path, monkeypatch):
    """Oracle: the files' presence. With broken checks (a check without points) the class run
    fails (exit 2); the earlier gradebook and STUDENT.json files are gone, not left looking
    like this run's."""
    folder = tmp_path / "class"
    write(folder / "alice.py", GOOD)
    broken = write(tmp_path / "broken" / "test_ex1_broken.py", "def test_no_points():\n    pass\n")
    gradebook, per_student = tmp_path / "grades.csv", tmp_path / "json"
    per_student.mkdir()
    gradebook.write_text("student,total\nalice,3\n")
    (per_student / "alice.json").write_text('{"score": 3}')
    monkeypatch.setattr(grader, "CHECKS_DIR", broken.parent)
    assert main(["grade", str(folder), "--csv", str(gradebook), "--json", str(per_student),
                 "--exercise", "1"]) == 2
    assert not gradebook.exists() and list(per_student.iterdir()) == []


def test_an_output_that_is_the_submission_is_refused(tmp_path):
    """Oracle: the submission's bytes: --json pointing at the submission would replace it."""
    sub = write(tmp_path / "good.py", GOOD)
    assert main(["grade", str(sub), "--json", str(sub), "--exercise", "1"]) == 2
    assert sub.read_text() == textwrap.dedent(GOOD)


# ---------------------------------------------------------------------------- escape codes


def test_escape_codes_reach_neither_the_terminal_nor_results_json(checks, tmp_path, capsys):
    """Oracle: the bytes. A dropped statement holding ESC[8m (which hides what follows on a
    terminal), BEL and a C1 CSI, and an exception text with ESC[2J and CR, reach the report and
    results.json escaped, visible as text: no control character remains."""
    # an attempt at exercise 1 (rot_x), so the full report is written, not the one line of a
    # file that holds no attempt
    sub = write(tmp_path / "esc.py", GOOD.replace("def double(x):", "def rot_x(x):").replace(
        "return np.array([2.0 * x])", 'raise ValueError("\\x1b[2J\\rwiped")') + '''
print("\x1b[8mhidden total\x1b[0m\x07\x9b")
''')
    out = tmp_path / "results.json"
    assert main(["grade", str(sub), "--json", str(out), "--exercise", "1"]) == 1
    text = capsys.readouterr().out
    assert unsafe_chars(text, newline_ok=True) == set()
    assert "\\x1b[8mhidden total\\x1b[0m\\x07\\x9b" in text  # the dropped line, visible
    data = json.loads(out.read_text(encoding="utf-8"))
    for s in strings(data):
        assert unsafe_chars(s, newline_ok=True) == set(), s
    assert "\\x1b[8mhidden total" in data["output"]


# ---------------------------------------------------------------------------- safe_text


@pytest.mark.parametrize("ch", list(LINE_BREAKS))
def test_safe_text_never_breaks_a_line(ch):
    """Oracle: str.splitlines, the widest notion of a line break in Python."""
    shown = report.safe_text(f"a{ch}b")
    assert len(shown.splitlines()) == 1 and unsafe_chars(shown) == set()


@settings(max_examples=300)
@given(st.text(max_size=400), st.booleans())
def test_safe_text_holds_no_unsafe_character(text, lines):
    """Oracle: unicodedata's categories (Cc, Cf, Cs, Zl, Zp are never shown raw; a newline
    only with lines=True) and the caps, for any text."""
    shown = report.safe_text(text, 120, lines=lines)
    assert unsafe_chars(shown, newline_ok=lines) == set()
    assert len(shown) <= 120
    if not lines:
        assert len(shown.splitlines()) <= 1


def test_safe_text_escapes_and_caps():
    """Oracle: the escapes written out by hand; the caps by count."""
    assert report.safe_text("a\x1b[8mb\r\x07\x7f\x9b\u202e\tc") == \
        "a\\x1b[8mb\\r\\x07\\x7f\\x9b\\u202e\\tc"
    assert report.safe_text("αβ ✓ ⁰D_0 홍길동") == "αβ ✓ ⁰D_0 홍길동"  # letters stay
    assert report.safe_text("x\ny\r\nz", lines=True) == "x\ny\nz"
    long = report.safe_text("\x1b" * 10_000)
    assert len(long) == report.LINE_CHARS and long.endswith("…")
    block = report.safe_text("line\n" * 10_000, report.BLOCK_CHARS, lines=True)
    assert len(block) <= report.BLOCK_CHARS and block.count("\n") <= report.BLOCK_LINES
    assert report.safe_name(os.fsdecode(b"/x/" + CP949_NAME)) == \
        CP949_NAME.decode("utf-8", "backslashreplace")
    assert report.safe_name(b"\xff\n.py") == "\\xff\\n.py"


def test_results_json_survives_a_non_utf8_name(tmp_path):
    """Oracle: json.loads of the written file gives back the data, a lone surrogate (a byte of
    a non-UTF-8 name) as a JSON escape."""
    name = os.fsdecode(CP949_NAME)
    report.write_json_atomic({"name": name}, tmp_path / "r.json")
    assert json.loads((tmp_path / "r.json").read_text(encoding="utf-8")) == {"name": name}


def test_a_flood_of_dropped_statements_is_listed_briefly(tmp_path):
    """Oracle: the count made here: 1000 dropped lines show as MAX_DROPPED_SHOWN lines and the
    number of the others, in the report and in results.json."""
    result = grader.GradeResult(submission=tmp_path / "s.py",
                                dropped=tuple(f"line {n}: f() (a top-level statement)"
                                              for n in range(1, 1001)))
    more = f"  (and {1000 - report.MAX_DROPPED_SHOWN} more)"
    for text in (result.format(), result.to_gradescope()["output"]):
        lines = text.splitlines()
        assert sum(line.startswith("  line ") for line in lines) == report.MAX_DROPPED_SHOWN
        assert more in lines


# ---------------------------------------------------------------------------- not attempted


def test_not_attempted_follows_the_checks_the_run_used(checks, tmp_path):
    """Oracle: the attempt rule (lab.grading.attempt) read against the checks folder that
    graded the file, here an instructor's own (its one graded function is ``double``): a stub
    of ``double`` is no attempt, a wrong ``double`` is one, whatever the lab's own exercise 1
    calls its functions."""
    from lab.grading.attempt import not_attempted

    stub = write(tmp_path / "stub.py", "def double(x):\n    raise NotImplementedError\n")
    wrong = write(tmp_path / "wrong.py", ZEROS)
    graded = {p.name: grade(p, exercises=[1], checks_dir=checks) for p in (stub, wrong)}
    assert graded["stub.py"].functions == graded["wrong.py"].functions == {"double"}
    assert all(r.score == 0 for r in graded.values()), graded
    assert not_attempted(graded["stub.py"]) and not not_attempted(graded["wrong.py"])
