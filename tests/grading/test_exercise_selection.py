"""Which exercises ``grade`` grades without ``--exercise`` (issue 9, item 3): those the notebook
records in its metadata (``release`` writes ``{"kinematics_lab": {"exercise": N}}``), else, for
a ``.py`` or a notebook without the record, those it defines, else all; in single, class and
Gradescope runs.

Oracles: the exercise checks' own points (a finished ex1 shows 10/10, as the issue asks), the
grader's result for the same file with an explicit ``--exercise N`` (the same checks, the same
score), the check files and submissions written here, and the notebooks' stubs that
``release`` writes (the functions a student must write).
"""

from __future__ import annotations

import ast
import csv
import json
import shutil
from pathlib import Path
from types import SimpleNamespace

import nbformat
import pytest
from test_gradescope import run_autograder, unzip  # this folder is on sys.path

from lab.__main__ import main
from lab.grading import grader
from lab.grading.grader import CHECKS_DIR, choose_exercises, exercise_functions, grade
from lab.grading.gradescope import build
from lab.grading.release import EXERCISES_DIR, release

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

NAMES = {1: "ex1_rotations", 2: "ex2_euler", 3: "ex3_homogeneous", 4: "ex4_dh", 5: "ex5_rrr"}
#: The functions each exercise's checks call: the README's list and the notebooks' stubs.
FUNCTIONS = {
    1: {"rot_x", "rot_y", "rot_z", "is_rotation_matrix"},
    2: {"matrix_from_euler_zxz", "euler_zxz_from_matrix", "matrix_from_cardan_xyz",
        "cardan_xyz_from_matrix", "euler_zxz_rates", "cardan_xyz_rates"},
    3: {"homogeneous", "invert_homogeneous"},
    4: {"dh_link_transform"},
    5: {"rrr_dh_table", "rrr_frames", "rrr_tool_point"},
}


def _solved(folder: Path, n: int, record: bool = True, name: str | None = None) -> Path:
    """The instructor's (solved) notebook of exercise ``n``, with release's record of the
    exercise in its metadata when ``record``."""
    nb = nbformat.read(EXERCISES_DIR / f"{NAMES[n]}.ipynb", as_version=4)
    nb.metadata.pop("kinematics_lab", None)
    if record:
        nb.metadata["kinematics_lab"] = {"exercise": n}
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / (name or f"{NAMES[n]}.ipynb")
    nbformat.write(nb, path)
    return path


def _stubbed(path: Path) -> set[str]:
    """The functions of a released notebook whose body raises NotImplementedError (a stub)."""
    nb = nbformat.read(path, as_version=4)
    out = set()
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        code = "\n".join("" if line.lstrip().startswith(("%", "!")) else line
                         for line in cell.source.splitlines())
        for node in ast.walk(ast.parse(code)):
            if isinstance(node, ast.FunctionDef) and any(
                    isinstance(n, ast.Raise) and "NotImplementedError" in ast.dump(n)
                    for n in ast.walk(node)):
                out.add(node.name)
    return out


@pytest.fixture(scope="module")
def released(tmp_path_factory) -> dict[int, Path]:
    """{exercise: its released notebook}, every notebook ``ex<N>_*.ipynb`` release writes."""
    paths = release(tmp_path_factory.mktemp("release"))
    out = {int(p.name[2:].split("_")[0]): p for p in paths
           if p.name.startswith("ex") and p.name[2:].split("_")[0].isdigit()}
    assert set(NAMES) <= set(out), sorted(out)
    return out


# ---------------------------------------------------------------------------- the rules


def test_the_functions_of_each_exercise_are_read_off_its_checks(released):
    """Oracle: the README's list of functions of exercises 1-5, and for every exercise the
    stubs release writes into its student notebook: what the checks call is what the student
    must write (ex2 and ex5 also have the student re-write helpers of ex1 and ex4, which their
    checks do not call)."""
    table = exercise_functions(CHECKS_DIR)
    assert {n: set(table[n]) for n in FUNCTIONS} == FUNCTIONS
    assert set(table) == set(released)  # one notebook per exercise with checks
    for n, path in released.items():
        assert table[n] and table[n] <= _stubbed(path), path.name


def test_the_scan_follows_every_way_a_check_names_its_exercise_and_functions(tmp_path):
    """Oracle: the check files written here, one per way the plugin decides a check's exercise
    (file name, module pytestmark, a function's marker, a class's marker) and the ways a check
    names the student's function (``student.call``, ``func=``, a helper's ``func`` parameter,
    a loop over a constant, ``func = FUNCS[which]`` of a dict constant: all its values); a check
    calling nothing literal leaves its exercise unknown."""
    files = {
        "test_ex1_name.py": 'def test_a(student):\n    student.call("f1", 1)\n',
        "test_other.py": (
            "import pytest\npytestmark = pytest.mark.exercise(2)\nNAMES = ('f2', 'g2')\n"
            "def _helper(cases, func, x):\n    return func\n"
            "def test_b(student, cases):\n    for name in NAMES:\n"
            "        student.call(name, 1)\n    _helper(cases, 'h2', 1)\n"
            "@pytest.mark.exercise(3)\ndef test_c(student, cases):\n"
            "    cases.check(True, func='f3')\n"
            "@pytest.mark.exercise(4)\nclass TestD:\n    def test_d(self, student):\n"
            "        _check(student)\n"
            "def _check(student):\n    student.call('f4')\n"),
        "test_ex6_dynamic.py": "def test_e(student, which):\n    student.call(which)\n",
        "test_ex5_table.py": (
            "FUNCS = {'a': 'f5', 'b': 'g5'}\n"
            "def _run(student, cases, which):\n    func = FUNCS[which]\n"
            "    cases.check(True, func=func)\n"
            "def test_f(student, cases):\n    _run(student, cases, 'a')\n"),
        "helpers.py": "def test_not_a_check(student):\n    student.call('nope')\n",
    }
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    assert exercise_functions(tmp_path) == {
        1: {"f1"}, 2: {"f2", "g2", "h2"}, 3: {"f3"}, 4: {"f4"}, 5: {"f5", "g5"},
        6: frozenset()}


TABLE = {n: frozenset(f) for n, f in FUNCTIONS.items()} | {6: frozenset()}


def _submission(functions=(), exercises=None, note=None, broken=()):
    return SimpleNamespace(functions=tuple(functions), exercises=exercises,
                           exercises_note=note, broken=broken)


@pytest.mark.parametrize("submission, requested, chosen, why", [
    # --exercise wins over everything
    (_submission(FUNCTIONS[1], exercises=(5,)), [2], (2,), "as asked"),
    # the notebook's record wins over its definitions
    (_submission(FUNCTIONS[1] | FUNCTIONS[5], exercises=(5,)), None, (5,), "records"),
    # all of ex1's functions, and ex1's helpers of ex2's notebook: only ex2 complete
    (_submission(FUNCTIONS[2] | {"rot_x", "rot_y", "rot_z"}), None, (2,), "every function"),
    # ex5's notebook re-defines ex4's only function: both are complete
    (_submission(FUNCTIONS[5] | FUNCTIONS[4]), None, (4, 5), "every function of each"),
    # none complete: those it defines some of
    (_submission({"rot_x", "homogeneous"}), None, (1, 3), "some of"),
    # nothing of any exercise: all (ex6, whose functions cannot be told, included)
    (_submission({"my_own"}), None, None, "none of"),
    # a record that is not a number: by the definitions, the note kept
    (_submission(FUNCTIONS[3], note="its metadata ... records no exercise number"), None, (3,),
     "records no exercise number"),
    # a function in a cell that does not parse still says what the file is for
    (_submission(FUNCTIONS[1] - {"rot_x"},
                 broken=(SimpleNamespace(defines=("rot_x",)),)), None, (1,), "every function"),
])
def test_choose_exercises(submission, requested, chosen, why):
    """Oracle: the rule as documented (--exercise, else the notebook's record, else every
    exercise all of whose functions it defines, else those it defines some of, else all),
    on the exercises' functions (FUNCTIONS) and a sixth exercise whose functions are unknown."""
    got, text, _recorded = choose_exercises(submission, TABLE, requested)
    assert got == chosen and why in text


# ---------------------------------------------------------------------------- single runs


def test_a_finished_ex1_notebook_shows_10_of_10(tmp_path, capsys):
    """Oracle: exercise 1's checks are worth 10 points; the notebook records exercise 1, so the
    run grades exactly those checks (not 10/50 partial), exit 0 for full marks."""
    path = _solved(tmp_path, 1)
    assert main(["grade", str(path)]) == 0
    out = capsys.readouterr().out
    assert "Total: 10/10  — full marks" in out
    assert "Exercise 1  (10/10)" in out and "Exercise 2" not in out
    assert "Graded: exercise 1, as the notebook records in its metadata" in out


@pytest.mark.parametrize("n", [2, 5])
def test_the_record_grades_exactly_what_explicit_exercise_grades(tmp_path, n):
    """Oracle: the same notebook graded with ``--exercise N``: the same checks and scores. The
    ex5 notebook also defines ex4's dh_link_transform, so without the record (a notebook that
    was not released, or its .py export) it is graded on exercises 4 and 5: what it defines."""
    recorded = grade(_solved(tmp_path / "a", n))
    explicit = grade(_solved(tmp_path / "b", n, record=False), exercises=[n])
    assert [(c.name, c.score) for c in recorded.checks] == \
        [(c.name, c.score) for c in explicit.checks]
    assert recorded.full_marks and recorded.exercises == (n,)
    unrecorded = grade(_solved(tmp_path / "c", n, record=False))
    assert unrecorded.exercises == ((4, 5) if n == 5 else (n,))
    assert "defines every function" in unrecorded.selection


def test_a_released_notebook_is_graded_on_its_own_exercise_only(released):
    """Oracle: release's record: the unfinished ex3 (stubs that raise) scores 0 of exercise 3's
    points only; grading it with --exercise 3 gives the same maximum."""
    result = grade(released[3])
    assert result.exercises == (3,) and {c.exercise for c in result.checks} == {3}
    assert result.score == 0 and result.max_score == grade(released[3], exercises=[3]).max_score


def test_a_recorded_exercise_without_checks_is_the_files_error(tmp_path, capsys):
    """Oracle: there is no check for exercise 9 in the lab. The student's record is the
    student's file's problem (exit 2, naming the record and --exercise), not the checks'."""
    path = _solved(tmp_path, 1)
    nb = json.loads(path.read_text())
    nb["metadata"]["kinematics_lab"] = {"exercise": 9}
    path.write_text(json.dumps(nb))
    assert main(["grade", str(path)]) == 2
    err = capsys.readouterr().err
    assert "records exercise 9 in its metadata" in err and "--exercise" in err


# ---------------------------------------------------------------------------- a class


def test_a_class_run_grades_each_notebook_on_its_own_exercise(tmp_path, released, capsys):
    """Oracle: each notebook's exercise graded alone (``--exercise N``): per student the same
    maximum, the other exercises' columns empty. Finished notebooks get full marks; the
    released (unfinished) ones 0; a notebook recording a missing exercise is an error row and
    the others are still graded."""
    folder = tmp_path / "class"
    for n in (1, 3, 5):
        _solved(folder, n, name=f"done{n}.ipynb")
    for n in (2, 4):
        shutil.copy(released[n], folder / f"todo{n}.ipynb")
    bogus = _solved(folder, 1, name="zbogus.ipynb")
    nb = json.loads(bogus.read_text())
    nb["metadata"]["kinematics_lab"] = {"exercise": 9}
    bogus.write_text(json.dumps(nb))
    gradebook = tmp_path / "grades.csv"
    main(["grade", str(folder), "--jobs", "2", "--csv", str(gradebook)])
    summary = capsys.readouterr().out.splitlines()[0]
    # 3 of 5 graded files have full marks: a mean of 60% of each file's own maximum
    assert summary.endswith(": mean 60% of each file's maximum (they were graded on "
                            "different exercises), median 100%, 3 with full marks, 1 could not "
                            "be graded."), summary
    rows = {r["student"]: r for r in csv.DictReader(gradebook.open(encoding="utf-8"))}
    maxima = {n: grade(_solved(tmp_path / "x", n, record=False), exercises=[n]).max_score
              for n in range(1, 6)}
    assert maxima[1] == 10
    for name, n, full in [("done1", 1, True), ("done3", 3, True), ("done5", 5, True),
                          ("todo2", 2, False), ("todo4", 4, False)]:
        row = rows[name]
        assert float(row["max"]) == maxima[n], row
        assert row["status"] == ("full marks" if full else "partial"), row
        assert float(row["total"]) == (maxima[n] if full else 0), row
        assert {k for k in row if k.startswith("ex") and row[k] != ""} == {f"ex{n}"}, row
    assert rows["zbogus"]["status"] == "error"
    assert "records exercise 9" in rows["zbogus"]["notes"]


# ---------------------------------------------------------------------------- Gradescope


def _grade_args(zip_path: Path) -> str:
    import zipfile

    with zipfile.ZipFile(zip_path) as zf:
        script = zf.read("run_autograder").decode()
    (line,) = [s for s in script.splitlines() if s.startswith("ARGS=(")]
    return line


def test_the_bundle_passes_exercise_only_when_it_is_for_some(tmp_path):
    """Oracle: run_autograder's grade arguments: none for a bundle of every exercise (so the
    notebook's record decides), ``--exercise 2`` for a bundle of exercise 2."""
    assert _grade_args(build(tmp_path / "all.zip")) == "ARGS=()"
    assert _grade_args(build(tmp_path / "ex2.zip", exercises=[2])) == "ARGS=(--exercise 2)"


def test_gradescope_grades_the_notebooks_own_exercise(tmp_path):
    """Oracle: the single run of the same notebook (10/10 for a finished ex1): a bundle of
    every exercise gives results.json with exercise 1's tests only, all passed, score 10."""
    root = tmp_path / "autograder"
    unzip(build(tmp_path / "autograder.zip"), root / "source")
    shutil.copy2(root / "source" / "run_autograder", root / "run_autograder")
    (root / "results").mkdir()
    _solved(root / "submission", 1, name="my_work.ipynb")
    data = run_autograder(root, tmp_path)
    assert data["score"] == 10
    assert data["tests"] and all(t["name"].startswith("Exercise 1: ") for t in data["tests"])
    assert all(t["status"] == "passed" for t in data["tests"])
    assert "Graded: exercise 1, as the notebook records in its metadata" in data["output"]


def test_the_class_folder_helper_is_the_same_rule(tmp_path, monkeypatch):
    """Oracle: grade_class passes no exercises on: each file's own choice (this is what the
    class run above relies on, checked here on fake checks in a second)."""
    checks = tmp_path / "checks"
    checks.mkdir()
    (checks / "test_ex1_a.py").write_text(
        "import pytest\n@pytest.mark.points(1)\ndef test_a(student, cases):\n"
        "    got = student.call('one', 1.0)\n    cases.check(got[0] == 1.0, got=got)\n")
    (checks / "test_ex2_b.py").write_text(
        "import pytest\n@pytest.mark.points(1)\ndef test_b(student, cases):\n"
        "    got = student.call('two', 1.0)\n    cases.check(got[0] == 2.0, got=got)\n")
    folder = tmp_path / "class"
    folder.mkdir()
    (folder / "a.py").write_text("import numpy as np\ndef one(x):\n    return np.array([x])\n")
    (folder / "b.py").write_text("import numpy as np\ndef two(x):\n    return np.array([2*x])\n")
    results = grader.grade_class(folder, checks_dir=checks)
    assert [r.exercises for r in results] == [(1,), (2,)]
    assert all(r.full_marks for r in results)
