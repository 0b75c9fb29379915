"""The grader: partial credit, reasons for 0, hidden checks, results.json, class grading.

Each test writes tiny check files of its own into a temporary folder (``grade(checks_dir=…)``,
``hidden_dir=…``), so these tests pin the grader and the plugin, not the exercise checks; the
last ones grade the instructor's solution with the real checks.
"""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from lab.__main__ import main
from lab.grading import gradebook, grader, report
from lab.grading.grader import CheckResult, ChecksError, GradeResult, grade
from lab.grading.isolation.sandbox import Limits
from lab.grading.report import validate_gradescope

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

SOLUTION = Path(__file__).resolve().parent / "solutions" / "solution.py"
FAST = Limits(call_seconds=1.0, startup_seconds=10.0)

# The student's side of the fake exercises: `double` and `triple` return arrays.
GOOD = """
import numpy as np

def double(x):
    return np.array([2.0 * x])

def triple(x):
    return np.array([3.0 * x])
"""

CHECKS = {
    "test_ex1_fake.py": '''
import numpy as np
import pytest

@pytest.mark.points(3)
def test_double(student, cases):
    """double(x) at three inputs"""
    for x in (1.0, 2.0, 3.0):
        got = student.call("double", x)
        want = np.array([2.0 * x])
        cases.check(np.allclose(got, want), input={"x": x}, expected=want, got=got,
                    frame="B2", mistake="you added instead of multiplying")

@pytest.mark.points(2)
def test_plain_pass(student):
    """no cases, passes"""
    assert student.call("double", 0.5)[0] == 1.0
''',
    "test_ex2_fake.py": '''
import numpy as np
import pytest

pytestmark = pytest.mark.exercise(2)

@pytest.mark.points(4)
def test_triple(student, cases):
    """triple(x) at two inputs"""
    for x in (1.0, -1.0):
        got = student.call("triple", x)
        cases.check(np.allclose(got, 3 * x), input=x, expected=np.array([3 * x]), got=got)
''',
}


def write(folder: Path, files: dict[str, str]) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(textwrap.dedent(text))
    return folder


def submission(folder: Path, text: str, name: str = "student.py") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(textwrap.dedent(text))
    return path


def by_name(result: GradeResult) -> dict[str, CheckResult]:
    return {c.name: c for c in result.checks}


@pytest.fixture(scope="module")
def checks(tmp_path_factory) -> Path:
    return write(tmp_path_factory.mktemp("checks"), CHECKS)


@pytest.fixture(scope="module")
def hidden(tmp_path_factory) -> Path:
    return write(tmp_path_factory.mktemp("hidden"), {"test_ex1_secret.py": '''
        import numpy as np
        import pytest

        @pytest.mark.points(1)
        def test_secret(student, cases):
            """double at a secret input"""
            got = student.call("double", 7.0)
            cases.check(np.allclose(got, 14.0), input=7.0, expected=14.0, got=got,
                        mistake="THE SECRET DETAIL")
    '''})


@pytest.fixture(scope="module")
def partial(checks, hidden, tmp_path_factory) -> GradeResult:
    """`double` right for 1 and 2, wrong for 3; `triple` right; a magic and a print dropped."""
    sub = submission(tmp_path_factory.mktemp("sub"), """
        import numpy as np
        %matplotlib inline

        def double(x):
            return np.array([2.0 * x if x < 2.5 else x + 2.0])

        def triple(x):
            return np.array([3.0 * x])

        print(double(1.0))
    """)
    return grade(sub, checks_dir=checks, hidden_dir=hidden, limits=FAST)


# ---------------------------------------------------------------------------- scoring


def test_partial_credit_is_points_times_passed_cases(partial):
    c = by_name(partial)["double(x) at three inputs"]
    assert c.score == pytest.approx(2.0) and c.points == 3 and c.status == "failed"
    assert c.exercise == 1 and c.visibility == "visible"
    for text in ("2 of 3 cases passed", "case 3", "Input:    x = 3", "Expected: [6]",
                 "Received: [5]", "First frame that differs: B2",
                 "Likely mistake: you added instead of multiplying"):
        assert text in c.output, (text, c.output)
    assert by_name(partial)["no cases, passes"].score == 2  # passes with no cases: full points
    assert by_name(partial)["triple(x) at two inputs"].score == 4
    assert partial.score == pytest.approx(2 + 2 + 4 + 0) and partial.max_score == 10
    assert not partial.full_marks


def test_exercise_comes_from_the_marker_or_the_file_name(partial):
    assert by_name(partial)["triple(x) at two inputs"].exercise == 2  # module pytestmark
    assert partial.by_exercise() == {1: (4.0, 6.0), 2: (4.0, 4.0)}


def test_dropped_statements_are_listed(partial):
    assert any("%matplotlib inline" in d for d in partial.dropped)
    assert any("print(double(1.0))" in d for d in partial.dropped)
    text = partial.format()
    assert "Not run by the grader" in text and "%matplotlib inline" in text
    assert "Not run by the grader" in partial.to_gradescope()["output"]


@pytest.fixture(scope="module")
def broken(tmp_path_factory) -> GradeResult:
    """Student code that times out, crashes, raises, lacks a function, fails to import."""
    root = tmp_path_factory.mktemp("broken")
    checks = write(root / "checks", {"test_ex1_student.py": '''
        import pytest

        @pytest.mark.points(2)
        @pytest.mark.parametrize("func", ["slow", "crash", "raises", "absent"])
        def test_call(student, cases, func):
            got = student.call(func, 1.0)
            cases.check(True, got=got)
    '''})
    sub = submission(root, """
        import os

        def slow(x):
            while True:
                pass

        def crash(x):
            os._exit(3)

        def raises(x):
            raise ValueError("x must be positive")
    """)
    return grade(sub, checks_dir=checks, limits=FAST)


@pytest.mark.parametrize("func, reason", [
    ("slow", "did not finish within 1 s"),
    ("crash", "exit"),
    ("raises", "ValueError"),
    ("absent", "defines no function absent"),
])
def test_student_errors_score_0_with_the_reason(broken, func, reason):
    c = by_name(broken)[f"call [{func}]"]
    assert c.score == 0 and c.status == "failed"
    assert reason in c.output, c.output
    if func == "raises":
        assert "x must be positive" in c.output


def test_an_import_failure_scores_0_with_the_reason(checks, tmp_path):
    sub = submission(tmp_path, """
        import numpy as np

        def double(x):
            return np.array([2.0 * x])

        class Broken:
            boom = 1 / 0
    """)
    result = grade(sub, checks_dir=checks, limits=FAST)
    assert result.score == 0 and result.max_score == 5  # it defines double: exercise 1 only
    for c in result.checks:
        assert "ZeroDivisionError" in c.output or "import" in c.output, c.output


def test_check_errors_and_requirements_score_0(tmp_path):
    checks = write(tmp_path / "checks", {"test_ex3_x.py": '''
        import pytest

        @pytest.mark.points(2)
        def test_requires(cases):
            cases.check(True)
            cases.require(False, "double must return one number")
            cases.check(True)

        @pytest.mark.points(2)
        def test_raises(cases):
            cases.check(True)
            raise TypeError("the check itself broke")

        @pytest.mark.points(2)
        def test_asserts():
            assert 1 == 2

        @pytest.mark.points(2)
        def test_assert_after_cases(cases):
            cases.check(True)
            cases.check(False, input=1)
            assert False, "and then an assertion"
    '''})
    result = grade(submission(tmp_path, GOOD), checks_dir=checks, limits=FAST)
    got = by_name(result)
    assert got["requires"].score == 0 and got["requires"].output == "double must return one number"
    assert got["raises"].score == 0 and "TypeError: the check itself broke" in got["raises"].output
    assert got["asserts"].score == 0 and "assert 1 == 2" in got["asserts"].output
    # cases recorded, then a failed assertion: the cases' share still counts
    assert got["assert_after_cases"].score == pytest.approx(1.0)
    assert "and then an assertion" in got["assert_after_cases"].output


def test_check_without_points_is_a_clear_error(tmp_path):
    checks = write(tmp_path / "checks", {"test_ex1_bad.py": '''
        import pytest

        def test_no_points(student):
            pass

        @pytest.mark.points(0)
        def test_zero_points(student):
            pass
    '''})
    with pytest.raises(ChecksError) as info:
        grade(submission(tmp_path, GOOD), checks_dir=checks)
    message = str(info.value)
    assert "test_no_points: no @pytest.mark.points(p) marker" in message
    assert "test_zero_points: @pytest.mark.points needs one positive number" in message


def test_a_check_file_that_does_not_import_is_a_clear_error(tmp_path):
    checks = write(tmp_path / "checks", {"test_ex1_bad.py": "import no_such_module_here\n",
                                         "test_ex2_good.py": CHECKS["test_ex2_fake.py"]})
    with pytest.raises(ChecksError, match="no_such_module_here"):
        grade(submission(tmp_path, GOOD), checks_dir=checks)


def test_no_check_for_the_exercise_is_bad_input(checks, tmp_path, capsys):
    with pytest.raises(ChecksError, match="no check for exercise 7"):
        grade(submission(tmp_path, GOOD), exercises=[7], checks_dir=checks)
    assert main(["grade", str(tmp_path / "no-such.py")]) == 2
    assert "no such submission" in capsys.readouterr().err


def test_exercise_selection(checks, tmp_path):
    result = grade(submission(tmp_path, GOOD), exercises=[2], checks_dir=checks, limits=FAST)
    assert [c.name for c in result.checks] == ["triple(x) at two inputs"]
    assert result.full_marks and result.score == 4


def test_a_crashing_check_run_scores_every_check_0(tmp_path):
    """The check process dies (a check kills it): the grader survives, every check gets 0."""
    checks = write(tmp_path / "checks", {"test_ex1_die.py": '''
        import os
        import signal
        import pytest

        @pytest.mark.points(1)
        def test_fine():
            pass

        @pytest.mark.points(2)
        def test_dies():
            os.kill(os.getpid(), signal.SIGKILL)
    '''})
    result = grade(submission(tmp_path, GOOD), checks_dir=checks)
    assert result.error and "exit code -9" in result.error
    assert [c.score for c in result.checks] == [0, 0] and result.max_score == 3
    assert all("Not graded" in c.output for c in result.checks)
    assert "Grading did not finish" in result.format()
    assert not result.full_marks


def test_the_overall_timeout_scores_every_check_0(tmp_path):
    checks = write(tmp_path / "checks", {"test_ex1_hang.py": '''
        import time
        import pytest

        @pytest.mark.points(1)
        def test_hangs():
            time.sleep(600)
    '''})
    result = grade(submission(tmp_path, GOOD), checks_dir=checks, timeout=4)
    assert "did not finish within 4 s" in result.error
    assert [c.score for c in result.checks] == [0]


def test_a_student_process_that_cannot_start_stops_the_run(checks, tmp_path):
    """The grader's failure (here: too little memory for the worker to import numpy) is not
    the student's: the run stops and the result carries the error, not a plain 0."""
    result = grade(submission(tmp_path, GOOD), checks_dir=checks,
                   limits=Limits(memory_bytes=20 * 1024**2))
    assert "could not start the student's process" in result.error
    assert result.score == 0 and result.max_score == 9 and not result.full_marks
    assert all(c.output.startswith("Not graded: ") for c in result.checks)


def test_scores_are_capped_to_points_and_zero():
    raw = [{"name": n, "exercise": 1, "points": 2.0, "score": s, "status": "failed",
            "visibility": "visible", "output": ""} for n, s in
           (("over", 5.0), ("under", -1.0), ("nan", float("nan")), ("ok", 1.5))]
    checks = grader._parse_results(raw, None)
    assert [c.score for c in checks] == [2.0, 0.0, 0.0, 1.5]


# ---------------------------------------------------------------------------- hidden checks


def test_hidden_checks_show_only_their_score(partial):
    c = by_name(partial)["double at a secret input"]
    assert c.visibility == "after_published" and c.hidden and c.score == 0 and c.points == 1
    assert "THE SECRET DETAIL" in c.output  # Gradescope shows it once published
    text = partial.format()
    assert "double at a secret input (hidden)" in text
    assert "THE SECRET DETAIL" not in text and "Expected: 14" not in text
    assert "its details are shown once the grades are published" in text
    tests = {t["name"]: t for t in partial.to_gradescope()["tests"]}
    assert tests["Exercise 1: double at a secret input"]["visibility"] == "after_published"


def test_no_hidden_leaves_the_hidden_checks_out(checks, hidden, tmp_path):
    sub = submission(tmp_path, GOOD)
    result = grade(sub, checks_dir=checks, hidden_dir=hidden, include_hidden=False, limits=FAST)
    assert all(not c.hidden for c in result.checks) and result.max_score == 9
    marked = write(tmp_path / "marked", {"test_ex1_m.py": '''
        import pytest

        @pytest.mark.points(1)
        @pytest.mark.hidden
        def test_marked():
            pass

        @pytest.mark.points(1)
        def test_open():
            pass
    '''})
    result = grade(sub, checks_dir=marked, limits=FAST)
    assert [(c.name, c.visibility) for c in result.checks] == [
        ("marked", "after_published"), ("open", "visible")]
    result = grade(sub, checks_dir=marked, include_hidden=False, limits=FAST)
    assert [c.name for c in result.checks] == ["open"]


# ---------------------------------------------------------------------------- results.json

def test_the_gradescope_dict_follows_the_schema(partial):
    data = partial.to_gradescope()
    validate_gradescope(data)
    assert json.loads(json.dumps(data, allow_nan=False)) == data
    assert data["visibility"] == "visible" and data["stdout_visibility"] == "hidden"
    assert data["score"] == pytest.approx(8) and len(data["tests"]) == 4
    failed = next(t for t in data["tests"] if t["name"] == "Exercise 1: double(x) at three inputs")
    assert failed["status"] == "failed" and "2 of 3 cases passed" in failed["output"]


def test_results_json_is_written_once_atomically(checks, tmp_path, monkeypatch, capsys):
    """A results.json already at the target is removed, and the new one written in one
    os.replace, after grading; the submission's own attempts to write results.json (its cwd,
    the target) change nothing."""
    out = tmp_path / "out"
    out.mkdir()
    target = out / "results.json"
    target.write_text('{"score": 999}')  # an earlier run's: removed before grading
    sub = submission(tmp_path, GOOD + f"""
def forge():
    for path in ("results.json", {str(target)!r}):
        try:
            with open(path, "w") as f:
                f.write('{{"score": 1000, "tests": []}}')
        except OSError:
            pass
    return 1.0
""")
    forge_checks = write(tmp_path / "forge", {"test_ex1_forge.py": '''
        import pytest

        @pytest.mark.points(1)
        def test_forge(student, cases):
            student.call("forge")
            cases.check(False, note="the forger gets nothing")
    '''})
    replaced = []
    real_replace = os.replace

    def spy(src, dst):
        replaced.append(Path(dst))
        return real_replace(src, dst)

    monkeypatch.setattr(report.os, "replace", spy)
    monkeypatch.chdir(out)  # the grader's cwd: where a naive submission would write
    monkeypatch.setattr(grader, "CHECKS_DIR", forge_checks)
    assert main(["grade", str(sub), "--json", str(target), "--exercise", "1"]) == 1
    assert replaced == [target]  # written once, by this (trusted) process
    data = json.loads(target.read_text())
    validate_gradescope(data)
    assert data["score"] == 0 and data["tests"][0]["output"].endswith("the forger gets nothing")
    assert sorted(p.name for p in out.iterdir()) == ["results.json"]  # no temporary left
    assert "Total: 0/1" in capsys.readouterr().out


def test_write_json_atomic_keeps_the_old_file_on_failure(tmp_path):
    target = tmp_path / "results.json"
    report.write_json_atomic({"score": 1}, target)
    with pytest.raises(ValueError):
        report.write_json_atomic({"score": float("nan")}, target)
    assert json.loads(target.read_text()) == {"score": 1}
    assert [p.name for p in tmp_path.iterdir()] == ["results.json"]


# ---------------------------------------------------------------------------- the report


def test_format_value_is_readable():
    import numpy as np

    assert report.format_value(np.pi) == "3.1416"
    assert report.format_value(-1.2e-17) == "0"
    assert report.format_value(2.0) == "2"
    assert report.format_value((0.5, -0.25)) == "(0.5, -0.25)"
    assert report.format_value({"q": [0.1, 0.2], "l": 0.4}) == "q = [0.1, 0.2], l = 0.4"
    block = report.format_value(np.array([[np.cos(0.3), -np.sin(0.3)], [1e-17, 1.0]]))
    assert block == "[[ 0.95534  -0.29552]\n [       0         1]]"
    assert report.format_value(np.zeros((2, 2, 2))).startswith("[0]\n[[0  0]")
    assert "shape (100, 4, 4)" in report.format_value(np.ones((100, 4, 4)))
    assert report.format_points(2 / 3 * 2) == "1.33" and report.format_points(3.0) == "3"


def test_the_terminal_report(partial):
    text = partial.format()
    lines = text.splitlines()
    assert lines[0] == "Grading student.py"
    assert "Exercise 1  (4/6)" in lines and "Exercise 2  (4/4)" in lines
    assert any(line.startswith("  ✗ double(x) at three inputs") and line.endswith("2/3")
               for line in lines)
    assert any(line.startswith("  ✓ triple(x) at two inputs") for line in lines)
    assert "      2 of 3 cases passed" in text  # the feedback, indented under its check
    assert lines[-1] == "Total: 8/10"


# ---------------------------------------------------------------------------- a class


def test_class_grading_writes_the_gradebook(checks, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    folder = tmp_path / "class"
    submission(folder, GOOD, "alice.py")  # 9/9
    submission(folder, GOOD.replace("3.0 * x", "3.0 * abs(x)"), "bob.py")  # triple wrong at -1
    submission(folder, "def double(x):\n    return x\n", "carol.py")  # returns a plain number
    (folder / "dave.ipynb").write_text(json.dumps({
        "cells": [{"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
                   "source": GOOD.splitlines(keepends=True)}],
        "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))
    (folder / "notes.txt").write_text("not a submission")
    gradebook, per_student = tmp_path / "grades.csv", tmp_path / "json"
    code = main(["grade", str(folder), "--jobs", "2", "--csv", str(gradebook),
                 "--json", str(per_student), "--exercise", "1", "--exercise", "2"])
    out = capsys.readouterr().out
    assert code == 0, out
    rows = list(csv.DictReader(gradebook.open(encoding="utf-8-sig")))
    assert [r["student"] for r in rows] == ["alice", "bob", "carol", "dave"]
    assert list(rows[0]) == ["student", "total", "max", "ex1", "ex2", "status", "reason", "flag",
                             "similarity", "notes"]
    totals = {r["student"]: (r["total"], r["max"], r["ex1"], r["ex2"], r["status"]) for r in rows}
    assert totals["alice"] == ("9", "9", "5", "4", "full marks")
    assert totals["bob"] == ("7", "9", "5", "2", "partial")
    assert totals["dave"] == ("9", "9", "5", "4", "full marks")
    # a number, no array; no triple: graded on the assignment all the same, out of 9
    assert totals["carol"] == ("0", "9", "0", "0", "partial")
    assert all(r["flag"] == "" for r in rows)  # each is the assignment's work
    assert sorted(p.name for p in per_student.iterdir()) == [
        "alice.json", "bob.json", "carol.json", "dave.json"]
    for p in per_student.iterdir():
        validate_gradescope(json.loads(p.read_text()))
    assert out.startswith("Graded 4 submission(s)") and "2 with full marks" in out


def test_colliding_names_get_distinct_stated_names(checks, tmp_path, capsys, monkeypatch):
    """Oracle: the files written here (issue 16, item 4): bob.ipynb (right), bob.py.py (wrong)
    and bob.py (right) would all be "bob.py" by stem or name; each is graded under a name of
    its own (the file's name where stems clash), the gradebook's names and the summary's are
    those, and each student's results file holds that student's own score (none overwritten).
    """
    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    folder = tmp_path / "class"
    (folder / "bob.ipynb").parent.mkdir(parents=True)
    (folder / "bob.ipynb").write_text(json.dumps({
        "cells": [{"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
                   "source": GOOD.splitlines(keepends=True)}],
        "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))
    submission(folder, "def double(x):\n    raise ValueError('no')\n", "bob.py.py")
    submission(folder, GOOD, "bob.py")
    gradebook, per_student = tmp_path / "grades.csv", tmp_path / "json"
    assert main(["grade", str(folder), "--csv", str(gradebook), "--json", str(per_student),
                 "--exercise", "1", "--exercise", "2"]) == 0
    out = capsys.readouterr().out
    rows = {r["student"]: r["total"] for r in csv.DictReader(gradebook.open(encoding="utf-8-sig"))}
    assert rows == {"bob.ipynb": "9", "bob.py": "9", "bob.py.py": "0"}
    files = {p.name: json.loads(p.read_text())["score"] for p in per_student.iterdir()}
    assert files == {"bob.ipynb.json": 9, "bob.py.json": 9, "bob.py.py.json": 0}
    for name in rows:
        assert f"  {name}  " in out, out
    names = report.student_names([Path("a/x.py"), Path("b/x.py"), Path("c/x.py~2.py")])
    assert names[:2] == ["x.py", "x.py~2"] and len(set(names)) == 3  # two folders: numbered


def test_a_class_run_reports_similarity_and_never_changes_a_score(checks, tmp_path, capsys,
                                                                  monkeypatch):
    """Oracle: the fake checks' points (GOOD: 9/9; a file with no triple: 5 of 9) and the files
    written here (issue 15, item 3): two copies of one file (one with renamed variables), a
    file holding the lab's own rotations module, and an honest file written otherwise. Every
    copy keeps its full marks; the gradebook's similarity column names each copy's partner (a
    classmate's file, or lab:rotations), the honest file is below the threshold; the
    --similarity-report page shows the flagged pairs; a file named like the lab's own keys
    (lab:….py) is a classmate, not the lab."""
    import importlib.resources

    from lab.grading.similarity import THRESHOLD

    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    folder = tmp_path / "class"
    own = GOOD + textwrap.dedent("""
        def _orthonormal(vectors):
            basis = []
            for v in vectors:
                w = np.array(v, dtype=float)
                for b in basis:
                    w = w - np.dot(w, b) * b
                norm = np.linalg.norm(w)
                if norm > 1e-12:
                    basis.append(w / norm)
            return np.array(basis)
        """)
    submission(folder, own, "alice.py")
    submission(folder, own.replace("basis", "found").replace("norm", "size"), "lab:bob.py")
    rotations = importlib.resources.files("lab").joinpath("rotations.py").read_text()
    submission(folder, GOOD + "\n" + rotations.replace("from __future__ import annotations", ""),
               "carol.py")
    submission(folder, "def double(x):\n    import numpy\n    return numpy.array([x + x])\n",
               "dave.py")
    gradebook, page = tmp_path / "grades.csv", tmp_path / "similar.html"
    assert main(["grade", str(folder), "--csv", str(gradebook), "--similarity-report",
                 str(page), "--exercise", "1", "--exercise", "2", "--jobs", "2"]) == 0
    rows = {r["student"]: r for r in csv.DictReader(gradebook.open(encoding="utf-8-sig"))}
    assert {k: rows[k]["total"] for k in rows} == {"alice": "9", "lab:bob": "9", "carol": "9",
                                                   "dave": "5"}
    similar = {k: rows[k]["similarity"] for k in rows}
    assert similar["alice"].endswith(" (lab:bob.py)"), similar  # the file, not a module
    assert similar["lab:bob"].endswith(" (alice.py)"), similar
    assert similar["carol"].endswith(" (lab:rotations)"), similar
    for name in ("alice", "lab:bob", "carol"):
        assert float(similar[name].split()[0]) >= THRESHOLD, similar
    assert float(similar["dave"].split()[0]) < THRESHOLD, similar
    text = page.read_text(encoding="utf-8")
    assert "alice.py" in text and "lab:rotations" in text and "<mark>" in text
    assert "3 flagged as similar" in capsys.readouterr().out


def test_output_paths_are_checked_before_grading(checks, tmp_path, monkeypatch, capsys):
    """Oracle: the file system and a grade() that must not be called: a gradebook, a results
    folder or a similarity report that cannot be written (a folder that does not exist, a
    folder given for a file) stops a class run with exit 2 before any file is graded; a
    similarity report of a single file is refused."""
    monkeypatch.setattr(grader, "CHECKS_DIR", checks)
    folder = tmp_path / "class"
    good = submission(folder, GOOD, "alice.py")

    def never(*args, **kwargs):
        raise AssertionError("grading started")

    monkeypatch.setattr(grader, "grade", never)
    monkeypatch.setattr(grader, "verify_isolation", never)
    missing = tmp_path / "no" / "such"
    for option, value, message in [
            ("--csv", missing / "g.csv", "could not write the gradebook"),
            ("--similarity-report", missing / "s.html", "could not write the similarity report"),
            ("--similarity-report", tmp_path, "is a folder"),
            ("--json", good / "x", "could not write the results folder"),
            ("--json", good, "is the submission itself")]:
        assert main(["grade", str(folder), option, str(value), "--exercise", "1"]) == 2
        err = capsys.readouterr().err
        assert message in err and str(value) in err, err
    assert main(["grade", str(good), "--similarity-report", str(tmp_path / "s.html"),
                 "--exercise", "1"]) == 2
    assert "compares a class" in capsys.readouterr().err


def test_class_grading_reports_an_unreadable_file_and_goes_on(checks, tmp_path):
    folder = tmp_path / "class"
    submission(folder, GOOD, "alice.py")
    (folder / "broken.ipynb").write_text("{not json")
    results = grader.grade_class(folder, jobs=2, checks_dir=checks, limits=FAST)
    assert [r.submission.name for r in results] == ["alice.py", "broken.ipynb"]
    assert results[0].full_marks and results[1].error and results[1].score == 0
    rows = _gradebook(results)
    assert rows[1]["status"] == "error" and rows[1]["max"] == "" and rows[1]["reason"]


# ----------------------------------------------------------------------- a cell that does not parse


BROKEN_DOUBLE = "def double(x):\n    y = (2.0 * x\n    return np.array([y])\n"


def _gradebook(results) -> list[dict[str, str]]:
    """The class gradebook (lab.grading.gradebook, what a class run writes) of ``results``, one
    dict per student."""
    names = report.student_names([r.submission for r in results])
    exercises = sorted({c.exercise for r in results for c in r.checks})
    text = gradebook.gradebook_text([gradebook.ClassRow(n, r) for n, r in zip(names, results,
                                                                              strict=True)],
                                    exercises)
    return list(csv.DictReader(text.removeprefix(gradebook.BOM).splitlines()))


def _broken_notebook(folder: Path) -> Path:
    """Cell 1 markdown, cell 2 the imports, cell 3 double() with an unclosed parenthesis, cell
    4 triple(), cell 5 a scratch cell."""
    folder.mkdir(parents=True, exist_ok=True)
    cells = [("markdown", "# Exercise"), ("code", "import numpy as np"),
             ("code", BROKEN_DOUBLE), ("code", "def triple(x):\n    return np.array([3.0 * x])"),
             ("code", "print(triple(1.0))")]
    nb = {"cells": [{"cell_type": kind, "metadata": {}, "source": src,
                     **({"outputs": [], "execution_count": None} if kind == "code" else {})}
                    for kind, src in cells],
          "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    path = folder / "student.ipynb"
    path.write_text(json.dumps(nb))
    return path


def test_a_cell_that_does_not_parse_is_reported_first_as_the_cause(checks, tmp_path):
    """Oracle: the notebook written here: its 3rd cell (counting the markdown one) holds
    double() and does not parse. The report's first lines name that cell by its number and
    first line, Python's error and the missing double(); the check that found double()
    missing points back to it; only then the exercises; the dropped list still has it."""
    result = grade(_broken_notebook(tmp_path), checks_dir=checks, limits=FAST)
    text = result.format()
    lines = text.splitlines()
    assert lines[0] == "Grading student.ipynb" and lines[1] == ""
    assert lines[2].startswith("A cell does not parse as Python.")
    assert "cells are numbered from the top of the notebook, markdown cells included" in lines[2]
    assert lines[3] == ("  cell 3, the one that starts `def double(x):`: SyntaxError: '(' was "
                        "never closed at line 2: `y = (2.0 * x`")
    assert lines[4] == "    so the submission has no double(): fix this cell first"
    assert text.index("cell 3") < text.index("Exercise 1")
    double = by_name(result)["double(x) at three inputs"]
    assert double.score == 0 and "defines no function double()" in double.output
    assert ("double() is in cell 3, which does not parse (see the top of this feedback)."
            in text)
    assert by_name(result)["triple(x) at two inputs"].passed  # the other cells are graded
    assert "cell 3: SyntaxError" in text[text.index("Not run by the grader"):]


def test_gradescope_and_the_gradebook_name_the_cell_first(checks, tmp_path):
    """Oracle: the same notebook: Gradescope's top-level output starts with the cell (after
    the file's name), the failed test's output points to it, and the gradebook's notes start
    with it."""
    result = grade(_broken_notebook(tmp_path), checks_dir=checks, limits=FAST)
    data = result.to_gradescope()
    validate_gradescope(data)
    output = data["output"].splitlines()
    assert output[0] == "Graded file: student.ipynb"
    assert output[1].startswith("A cell does not parse") and "cell 3" in output[2]
    test = next(t for t in data["tests"] if t["name"] == "Exercise 1: double(x) at three inputs")
    assert "double() is in cell 3, which does not parse" in test["output"]
    row = _gradebook([result])[0]
    assert row["notes"].startswith("cell 3 does not parse")


def test_a_py_that_does_not_parse_is_reported_first(checks, tmp_path):
    """Oracle: the .py written here does not parse: the report's first lines say so, with
    Python's error and the functions it would define."""
    sub = submission(tmp_path, "import numpy as np\n\n" + BROKEN_DOUBLE)
    text = grade(sub, checks_dir=checks, limits=FAST).format()
    lines = text.splitlines()
    assert lines[2] == ("The file does not parse as Python, so nothing in it is graded: "
                        "SyntaxError: '(' was never closed at line 4: `y = (2.0 * x`")
    assert lines[3] == "    so the submission has no double(): fix the file first"


# ---------------------------------------------------------------------------- the real checks


def test_the_instructor_solution_scores_full_marks():
    """Oracle: the checks. The solution is graded on every exercise whose functions it defines,
    with full marks; with the other reference solutions (solutions/*.py: ex78.py for the
    motion exercises) every exercise that has checks is covered."""
    from lab.grading.source import load_submission

    table = grader.exercise_functions(grader.CHECKS_DIR)

    def covered(path):
        defined = set(load_submission(path).functions)
        return {n for n, names in table.items() if names and names <= defined}

    result = grade(SOLUTION)
    failed = [(c.name, c.output) for c in result.checks if not c.passed]
    assert not failed, failed
    assert result.full_marks and result.max_score > 0
    assert {c.exercise for c in result.checks} == covered(SOLUTION)
    assert set().union(*map(covered, SOLUTION.parent.glob("*.py"))) == set(table)


def test_python_m_lab_grade_exit_codes(tmp_path):
    run = [sys.executable, "-m", "lab", "grade"]
    proc = subprocess.run([*run, str(SOLUTION), "--exercise", "1"], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Total: " in proc.stdout and "full marks" in proc.stdout
    wrong = submission(tmp_path, SOLUTION.read_text().replace("[0.0, c, -s]", "[0.0, c, s]"))
    proc = subprocess.run([*run, str(wrong), "--exercise", "1"], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 1 and "✗ rot_x" in proc.stdout
    proc = subprocess.run([*run, str(tmp_path / "nope.ipynb")], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2 and proc.stderr.startswith("error: no such submission")


@pytest.mark.parametrize("change, message", [
    (lambda d: d.pop("tests"), "has no 'tests'"),
    (lambda d: d.update(visibility="public"), "visibility"),
    (lambda d: d["tests"][0].update(status="ok"), "status must be"),
    (lambda d: d["tests"][0].update(score=9.0), "outside"),
    (lambda d: d["tests"][0].update(extra=1), "unexpected fields"),
    (lambda d: d.update(score=d["score"] + 1), "not the sum"),
    (lambda d: d.update(score=True), "wrong type"),
])
def test_validate_gradescope_rejects_what_gradescope_would(partial, change, message):
    """Oracle: Gradescope's documented results.json fields; each broken copy is rejected."""
    data = json.loads(json.dumps(partial.to_gradescope()))
    validate_gradescope(data)
    change(data)
    with pytest.raises(ValueError, match=message):
        validate_gradescope(data)


@pytest.mark.parametrize("name", ["=HYPERLINK(\"x\",\"y\")", "+1", "-1", "@SUM(A1)"])
def test_a_file_named_like_a_formula_is_text_in_the_gradebook(name):
    """Oracle: the spreadsheet rule (a cell starting with = + - @ is a formula, OWASP's CSV
    injection): the student column and the notes start with an apostrophe, so the
    instructor's spreadsheet shows the name instead of running it; a plain name is as it is."""
    results = [GradeResult(submission=Path(f"{name}.py"), checks=[], error=f"{name} failed"),
               GradeResult(submission=Path("kim.py"), checks=[], error="kim failed")]
    rows = _gradebook(results)
    assert rows[0]["student"] == "'" + name and rows[0]["reason"].startswith("'")
    assert rows[1]["student"] == "kim"
