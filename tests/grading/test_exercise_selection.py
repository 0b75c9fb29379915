"""Which exercises ``grade`` grades (issue 9, item 3; issue 15, item 1).

Official grading (a class folder, ``--json``, ``--hidden-dir``, Gradescope's
``run_autograder``) grades the assignment the instructor names (``--exercise N``; the bundle
bakes it in), never the exercise the file claims: without it, exit 2 and nothing written; the
maximum is the assignment's; a file recorded for, or defining the functions of, another
exercise is graded on the assignment and flagged (the gradebook's ``flag`` column, a line of
its feedback). Checking one's own notebook keeps the inference: the exercises the notebook
records in its metadata (``release`` writes ``{"kinematics_lab": {"exercise": N}}``), else,
for a ``.py`` or a notebook without the record, those it defines, else all; the report says
which.

Oracles: the exercise checks' own points (a finished ex1 shows 10/10, as the issue asks), the
grader's result for the same file with an explicit ``--exercise N`` (the same checks, the same
score), the check files and submissions written here, the notebooks' stubs that ``release``
writes (the functions a student must write), and MuJoCo's models (the ex6 tables of the
hostile notebooks are what ``kinlab extract`` reads off them).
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

#: The modified DH matrix of a link (the lecture's formula, Craig's convention), alone.
DH_ONLY = """\
import numpy as np


def dh_link_transform(alpha_prev, a_prev, d, theta):
    ca, sa, ct, st = np.cos(alpha_prev), np.sin(alpha_prev), np.cos(theta), np.sin(theta)
    return np.array([[ct, -st, 0.0, a_prev],
                     [st * ca, ct * ca, -sa, -sa * d],
                     [st * sa, ct * sa, ca, ca * d],
                     [0.0, 0.0, 0.0, 1.0]])
"""


def _ex6_tables() -> str:
    """The three ex6 functions returning the tables ``kinlab extract`` reads off the gallery's
    SCARA, Stanford arm and PUMA 560 (the hostile student's copy of its output)."""
    from lab import robots
    from lab.extract import chain_from_model

    out = []
    for robot in ("scara", "stanford", "puma560"):
        rows = [(r.alpha, r.a, r.d, r.theta)
                for r in chain_from_model(robots.model_path(robot)).rows]
        out.append(f"def {robot}_dh_table():\n    return {rows!r}\n")
    return "\n\n".join(out)


def _notebook(path: Path, sources: list[str], exercise) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in sources]
    nb.metadata["kinematics_lab"] = {"exercise": exercise}
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, path)
    return path


def _ex1_code() -> str:
    """The code cells of the instructor's (solved) ex1 notebook."""
    nb = nbformat.read(EXERCISES_DIR / f"{NAMES[1]}.ipynb", as_version=4)
    return "\n\n".join(c.source for c in nb.cells if c.cell_type == "code")


#: The hostile files of issue 15, graded as exercise 1: file -> (ex1 work present, flag text).
HOSTILE = {
    "ex1_rotations.ipynb": (False, "recorded for exercise 6"),  # ex6's tables, record 6
    "both.ipynb": (True, "recorded for exercises 1, 6"),  # ex1 solved + ex6's tables
    "ex2_euler.ipynb": (None, "recorded for exercise 2"),  # ex2 solved (ex1's rot_* inside)
    "dh_only.py": (False, "defines the functions of exercise 4 (dh_link_transform())"),
}


def hostile_files(folder: Path) -> dict[str, Path]:
    """The four hostile submissions of issue 15 and a correct ex1 notebook in ``folder``."""
    tables = _ex6_tables()
    files = {
        "ex1_rotations.ipynb": _notebook(folder / "ex1_rotations.ipynb", [tables], 6),
        "both.ipynb": _notebook(folder / "both.ipynb", [_ex1_code(), tables], [1, 6]),
        "ex2_euler.ipynb": _solved(folder, 2),
        "good.ipynb": _solved(folder, 1, name="good.ipynb"),
    }
    files["dh_only.py"] = folder / "dh_only.py"
    files["dh_only.py"].write_text(DH_ONLY)
    return files


@pytest.fixture(scope="module")
def hostile_class(tmp_path_factory):
    """The hostile files in a class folder, graded by the command line with --exercise 1:
    (exit code, the gradebook's rows by student, the per-student results.json by student)."""
    root = tmp_path_factory.mktemp("hostile")
    hostile_files(root / "class")
    gradebook, per_student = root / "grades.csv", root / "json"
    code = main(["grade", str(root / "class"), "--exercise", "1", "--jobs", "2", "--csv",
                 str(gradebook), "--json", str(per_student)])
    rows = {r["student"]: r for r in csv.DictReader(gradebook.open(encoding="utf-8-sig"))}
    data = {p.stem: json.loads(p.read_text(encoding="utf-8")) for p in per_student.iterdir()}
    return code, rows, data


def _ex1_points() -> dict[str, float]:
    """{check name: points} of exercise 1, read off the check file's markers."""
    tree = ast.parse((CHECKS_DIR / "test_ex1_rotations.py").read_text(encoding="utf-8"))
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
            for dec in node.decorator_list:
                if isinstance(dec, ast.Call) and getattr(dec.func, "attr", "") == "points":
                    out[node.name] = float(dec.args[0].value)
    return out


def test_hostile_files_are_graded_on_the_assignment_and_flagged(hostile_class):
    """Oracle: exercise 1's points (10, the sum of its checks' markers) and the files'
    construction (issue 15's tests). Graded as exercise 1: where the ex1 work is absent, at
    most 5 % of 10; never above 10, out of 10; each hostile file flagged in the gradebook and
    in its feedback, the correct notebook not, with 10/10. The ex2 notebook holds ex1's rot_x,
    rot_y and rot_z (its helpers) but no is_rotation_matrix: that check scores 0."""
    code, rows, data = hostile_class
    assert code == 0, rows  # every file could be graded
    assert sum(_ex1_points().values()) == 10
    assert set(rows) == {"ex1_rotations", "both", "ex2_euler", "dh_only", "good"}
    for name, row in rows.items():
        assert row["max"] == "10" and 0 <= float(row["total"]) <= 10, row
        assert {k for k in row if k.startswith("ex") and row[k] != ""} == {"ex1"}, row
        assert float(data[name]["score"]) == float(row["total"])
        assert all(t["name"].startswith("Exercise 1: ") for t in data[name]["tests"]), name
    assert rows["good"]["total"] == "10" and rows["good"]["flag"] == ""
    assert "This file" not in data["good"]["output"]
    for file, (present, flag) in HOSTILE.items():
        name = Path(file).stem
        row = rows[name]
        if present is False:
            assert float(row["total"]) <= 0.05 * 10, row
        elif present:
            assert row["total"] == "10", row
        assert flag in row["flag"] and "graded as exercise 1, the assignment" in row["flag"], row
        assert row["flag"] in data[name]["output"], data[name]["output"]
    tests = {t["name"]: t for t in data["ex2_euler"]["tests"]}
    matrix = [t for n, t in tests.items() if "is_rotation_matrix" in n]
    assert matrix and all(t["score"] == 0 for t in matrix), tests


def test_a_class_run_without_the_assignment_exits_2_and_writes_nothing(tmp_path, capsys):
    """Oracle: the files' presence and bytes. Without --exercise a class run (and a single
    --json or --hidden-dir run) is refused with one line naming --exercise; no gradebook, no
    results folder is written, and an earlier gradebook is left as it was."""
    folder = tmp_path / "class"
    _solved(folder, 1, name="good.ipynb")
    gradebook, per_student = tmp_path / "grades.csv", tmp_path / "json"
    gradebook.write_text("earlier\n")
    for argv in (["grade", str(folder), "--csv", str(gradebook), "--json", str(per_student)],
                 ["grade", str(folder / "good.ipynb"), "--json", str(tmp_path / "r.json")],
                 ["grade", str(folder / "good.ipynb"), "--hidden-dir", str(folder)]):
        assert main(argv) == 2
        captured = capsys.readouterr()
        assert captured.out == ""
        (line,) = captured.err.splitlines()
        assert "--exercise N" in line and "grades the assignment you name" in line
    assert gradebook.read_text() == "earlier\n"
    assert not per_student.exists() and not (tmp_path / "r.json").exists()


def test_a_self_check_infers_the_exercise_and_says_which(tmp_path, capsys):
    """Oracle: the file's own record (exercise 6) and the checks' points: checking one's own
    notebook (a single file, not official) keeps the inference: the swapped notebook is
    graded on exercise 6, the report says so, and nothing is flagged (no assignment named)."""
    path = hostile_files(tmp_path)["ex1_rotations.ipynb"]
    assert main(["grade", str(path)]) == 0  # the tables are right: full marks of exercise 6
    out = capsys.readouterr().out
    assert "Graded: exercise 6, as the notebook records in its metadata" in out
    assert "Exercise 6  (12/12)" in out and "Exercise 1" not in out
    assert "This file" not in out  # no flag: nothing was assigned


@pytest.mark.parametrize("submission, assignment, flagged", [
    # the record decides: any other set of exercises than the assignment's
    (_submission(FUNCTIONS[1], exercises=(1,)), [1], None),
    (_submission(FUNCTIONS[1], exercises=(1, 6)), [1], "recorded for exercises 1, 6"),
    (_submission(FUNCTIONS[1], exercises=(6,)), [1], "recorded for exercise 6"),
    # no record: what its definitions say it is for, when none of it is the assignment
    (_submission(FUNCTIONS[4]), [1], "defines the functions of exercise 4"),
    (_submission(FUNCTIONS[2] | {"rot_x", "rot_y", "rot_z"}), [1],
     "defines the functions of exercise 2"),
    (_submission(FUNCTIONS[5] | FUNCTIONS[4]), [5], None),  # ex5 re-defines ex4's function
    (_submission(set().union(*FUNCTIONS.values())), [3], None),  # one file of every exercise
    (_submission({"rot_x"}), [1], None),  # an unfinished ex1
    (_submission({"my_own"}), [1], None),  # what it is for cannot be told
    (_submission(FUNCTIONS[4]), None, None),  # no assignment: a self-check
])
def test_assignment_flag(submission, assignment, flagged):
    """Oracle: the rule as documented (grader.assignment_flag), on the exercises' functions
    (FUNCTIONS): flagged by a record naming other exercises than the assignment, else by
    definitions that make it another exercise's file only."""
    from lab.locale import use

    with use("en"):
        got = grader.assignment_flag(submission, TABLE, assignment)
    assert (flagged in got) if flagged else got == "", got


def test_the_flag_speaks_korean():
    """Oracle: issue 15's wording of the flag in Korean (the students' language)."""
    from lab.locale import use

    with use("ko"):
        got = grader.assignment_flag(_submission(FUNCTIONS[1], exercises=(6,)), TABLE, [1])
    assert got.startswith("이 파일은 연습 6용으로 기록되어 있습니다")
    assert "연습 1 기준으로 채점했습니다" in got


# ---------------------------------------------------------------------------- Gradescope


def _grade_args(zip_path: Path) -> str:
    import zipfile

    with zipfile.ZipFile(zip_path) as zf:
        script = zf.read("run_autograder").decode()
    (line,) = [s for s in script.splitlines() if s.startswith("ARGS=(")]
    return line


def test_a_bundle_is_built_for_named_exercises(tmp_path, capsys):
    """Oracle: run_autograder's grade arguments. A bundle bakes its assignment in
    (``--exercise 2``); --all writes one zip per exercise with checks, each baking its own;
    a bundle without a named exercise is refused with one line, and no zip is written."""
    assert _grade_args(build(tmp_path / "ex2.zip", exercises=[2])) == "ARGS=(--exercise 2)"
    assert main(["gradescope", "--out", str(tmp_path / "none.zip")]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert "--exercise N" in line and "--all" in line
    assert not (tmp_path / "none.zip").exists()
    with pytest.raises(ValueError, match="--exercise N"):
        build(tmp_path / "none.zip")
    assert main(["gradescope", "--all", "--out", str(tmp_path / "course.zip")]) == 0
    paths = capsys.readouterr().out.split()
    exercises = sorted(exercise_functions(CHECKS_DIR))
    assert paths == [str(tmp_path / f"course-ex{n}.zip") for n in exercises]
    for n, path in zip(exercises, paths, strict=True):
        assert _grade_args(Path(path)) == f"ARGS=(--exercise {n})"


@pytest.mark.timeout(300)
def test_the_ex1_bundle_grades_hostile_files_as_exercise_1(tmp_path):
    """Oracle: exercise 1's 10 points and the class run's rule above, in Gradescope's
    results.json: the ex1 bundle grades each hostile file on exercise 1 (only its tests, a
    total never above 10, at most 5 % where the ex1 work is absent) and flags it in the
    output; a correct ex1 notebook keeps 10/10, unflagged."""
    root = tmp_path / "autograder"
    unzip(build(tmp_path / "ex1.zip", exercises=[1]), root / "source")
    shutil.copy2(root / "source" / "run_autograder", root / "run_autograder")
    (root / "results").mkdir()
    files = hostile_files(tmp_path / "files")
    for name, path in files.items():
        shutil.rmtree(root / "submission", ignore_errors=True)
        (root / "submission").mkdir()
        shutil.copy(path, root / "submission" / name)
        data = run_autograder(root, tmp_path)
        assert data["tests"] and all(t["name"].startswith("Exercise 1: ")
                                     for t in data["tests"]), name
        assert sum(t["max_score"] for t in data["tests"]) == 10, name
        assert 0 <= data["score"] <= 10, name
        present, flag = HOSTILE.get(name, (True, None))
        if present is False:
            assert data["score"] <= 0.05 * 10, (name, data["score"])
        if flag is None:
            assert data["score"] == 10 and "This file" not in data["output"], data["output"]
        else:
            assert flag in data["output"] and "graded as exercise 1" in data["output"], name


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
