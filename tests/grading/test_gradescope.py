"""The Gradescope bundle, run in a simulated /autograder (AUTOGRADER_ROOT in a temporary folder).

Here setup.sh is only checked for syntax and run_autograder runs with ``python3`` on PATH being
this interpreter, which has the lab installed. ``test_gradescope_deployments.py`` runs both
scripts for real, as root, as root without CAP_SYS_ADMIN and as a normal user, and attacks them.
"""

from __future__ import annotations

import json
import os
import shlex
import shutil
import stat
import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import pytest

from lab.__main__ import main
from lab.grading.grader import CHECKS_DIR, EXIT_REFUSED, exercise_functions, grade
from lab.grading.gradescope import REFUSAL, RUNTIME_TREES, build, build_runtime
from lab.grading.isolation.probe import ProbeResult
from lab.grading.report import validate_gradescope
from lab.locale import ENV

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

SOLUTION = Path(__file__).resolve().parent / "solutions" / "solution.py"


def solved_by(path: Path) -> list[int]:
    """The exercises all of whose graded functions ``path`` defines (read off the checks)."""
    from lab.grading.source import load_submission

    defined = set(load_submission(path).functions)
    return [n for n, names in exercise_functions(CHECKS_DIR).items() if names and names <= defined]


#: The bundle's assignment here: every exercise the reference solution does.
EXERCISES = solved_by(SOLUTION)

HIDDEN_CHECK = '''
import numpy as np
import pytest

@pytest.mark.points(1)
def test_rot_x_at_a_secret_angle(student, cases):
    """rot_x at a secret angle"""
    got = student.call("rot_x", 0.0)
    cases.check(np.allclose(got, np.eye(3)), input=0.0, expected=np.eye(3), got=got)
'''


@pytest.fixture(scope="module")
def bundle(tmp_path_factory) -> Path:
    hidden = tmp_path_factory.mktemp("hidden")
    (hidden / "test_ex1_secret.py").write_text(HIDDEN_CHECK)
    return build(tmp_path_factory.mktemp("zip") / "autograder.zip", hidden_dir=hidden,
                 exercises=EXERCISES)


def unzip(zip_path: Path, into: Path) -> None:
    """Extract like Gradescope does, keeping the executable bits stored in the zip."""
    with zipfile.ZipFile(zip_path) as zf:
        for info in zf.infolist():
            zf.extract(info, into)
            mode = (info.external_attr >> 16) & 0o777
            if mode:
                os.chmod(into / info.filename, mode)


@pytest.fixture
def autograder(bundle, tmp_path) -> Path:
    """/autograder: source/ (the unzipped bundle), submission/, results/, run_autograder."""
    root = tmp_path / "autograder"
    unzip(bundle, root / "source")
    shutil.copy2(root / "source" / "run_autograder", root / "run_autograder")
    (root / "submission").mkdir()
    (root / "results").mkdir()
    return root


def run_autograder(root: Path, tmp_path: Path, python: str = sys.executable) -> dict:
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir(exist_ok=True)
    wrapper = bin_dir / "python3"  # a script, not a symlink: a venv's python is found by path
    wrapper.write_text(f'#!/bin/sh\nexec "{python}" "$@"\n')
    wrapper.chmod(0o755)
    env = dict(os.environ, AUTOGRADER_ROOT=str(root),
               PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}")
    proc = subprocess.run([str(root / "run_autograder")], cwd=root, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    data = json.loads((root / "results" / "results.json").read_text())
    validate_gradescope(data)  # every results.json the bundle leaves, a grade or a fallback
    assert data["visibility"] == "visible" and data["stdout_visibility"] == "hidden"
    return data


def fake_python(tmp_path: Path, name: str, when_grading: str) -> str:
    """A ``python3`` that runs the shell code ``when_grading`` instead of ``python3 -m lab``
    (its arguments in "$@") and is this interpreter otherwise."""
    path = tmp_path / name
    path.write_text(textwrap.dedent(f"""\
        #!/bin/bash
        case "$*" in *"-m lab"*) {when_grading};; esac
        exec "{sys.executable}" "$@"
    """))
    path.chmod(0o755)
    return str(path)


def test_the_zip_holds_the_scripts_and_the_lab(bundle):
    with zipfile.ZipFile(bundle) as zf:
        names = set(zf.namelist())
        modes = {i.filename: (i.external_attr >> 16) for i in zf.infolist()}
    for name in ("setup.sh", "run_autograder", "source/pyproject.toml", "source/README.md",
                 "source/lab/__main__.py", "source/lab/grading/plugin.py",
                 "source/lab/grading/checks/test_ex1_rotations.py", "source/models/rrr.xml",
                 "hidden/test_ex1_secret.py"):
        assert name in names, name
    assert not any("__pycache__" in n or n.endswith(".pyc") for n in names)
    assert modes["setup.sh"] & stat.S_IXUSR and modes["run_autograder"] & stat.S_IXUSR
    assert not modes["source/lab/grading/plugin.py"] & stat.S_IXUSR


def test_the_scripts_are_valid_bash(autograder):
    for script in (autograder / "source" / "setup.sh", autograder / "run_autograder"):
        proc = subprocess.run(["bash", "-n", str(script)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
    setup = (autograder / "source" / "setup.sh").read_text()
    assert 'pip install -e "$HERE/source"' in setup and "'pytest>=8'" in setup
    assert "AUTOGRADER_ROOT" in setup
    assert '-m lab.grading.gradescope prepare "$ROOT" --source "$HERE"' in setup


def test_the_bundle_is_reproducible(bundle, tmp_path):
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    (hidden / "test_ex1_secret.py").write_text(HIDDEN_CHECK)
    again = build(tmp_path / "again.zip", hidden_dir=hidden, exercises=EXERCISES)
    assert again.read_bytes() == bundle.read_bytes()


def test_run_autograder_scores_what_grade_scores(autograder, tmp_path):
    shutil.copy(SOLUTION, autograder / "submission" / "solution.py")
    data = run_autograder(autograder, tmp_path)
    hidden = autograder / "source" / "hidden"
    expected = grade(SOLUTION, hidden_dir=hidden, exercises=EXERCISES)
    assert data["score"] == pytest.approx(expected.score) and expected.full_marks
    assert data["score"] == pytest.approx(sum(t["max_score"] for t in data["tests"]))
    names = [t["name"] for t in data["tests"]]
    assert names == [t["name"] for t in expected.to_gradescope()["tests"]]
    secret = data["tests"][names.index("Exercise 1: rot_x at a secret angle")]
    assert secret["visibility"] == "after_published"


def test_run_autograder_prefers_the_notebook_and_scores_partial_credit(autograder, tmp_path):
    right = "[[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]"
    assert right in SOLUTION.read_text()
    source = SOLUTION.read_text().replace(right, "[[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]")
    wrong = tmp_path / "transposed_rot_z.py"
    wrong.write_text(source)
    notebook = {"cells": [{"cell_type": "code", "metadata": {}, "outputs": [],
                           "execution_count": None, "source": source.splitlines(keepends=True)}],
                "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    folder = autograder / "submission" / "hw"
    folder.mkdir()
    (folder / "answers.ipynb").write_text(json.dumps(notebook))
    (autograder / "submission" / "a_helper.py").write_text("x = 1\n")
    data = run_autograder(autograder, tmp_path)
    expected = grade(wrong, hidden_dir=autograder / "source" / "hidden", exercises=EXERCISES)
    assert data["score"] == expected.to_gradescope()["score"]
    assert 0 < expected.score < expected.max_score
    assert [t["score"] for t in data["tests"]] == [
        t["score"] for t in expected.to_gradescope()["tests"]]
    assert "answers.ipynb" in data["output"]


def test_run_autograder_speaks_korean_by_default_and_english_when_asked(bundle, tmp_path,
                                                                        monkeypatch):
    """Oracle: the catalogs (lab/locale/*/report.py) and the checks' two titles. A bundle built
    as by default grades in Korean (results.json's test names and feedback, and the script's
    own message when there is no file); LAB_LANG=en in the environment gives English; a bundle
    built with --lang en is English unless LAB_LANG=ko."""
    from lab.locale import say

    monkeypatch.delenv(ENV, raising=False)
    root = tmp_path / "ko"
    unzip(bundle, root / "source")
    shutil.copy2(root / "source" / "run_autograder", root / "run_autograder")
    (root / "submission").mkdir()
    (root / "results").mkdir()
    data = run_autograder(root, tmp_path)  # no file: the script's own message
    assert data["output"] == say("report.gs.no_file", lang="ko")
    monkeypatch.setenv(ENV, "en")
    assert run_autograder(root, tmp_path)["output"] == say("report.gs.no_file", lang="en")
    monkeypatch.delenv(ENV)
    notebook = {"cells": [{"cell_type": "code", "metadata": {}, "outputs": [],
                           "execution_count": None, "source": SOLUTION.read_text()}],
                "metadata": {"kinematics_lab": {"exercise": 1}}, "nbformat": 4,
                "nbformat_minor": 5}  # exercise 1 only, as a released notebook records
    (root / "submission" / "answers.ipynb").write_text(json.dumps(notebook))
    data = run_autograder(root, tmp_path)
    names = [t["name"] for t in data["tests"]]
    assert "연습 1: rot_x(α)가 MuJoCo의 x축 힌지와 일치한다" in names, names
    assert all(t["output"].startswith("사례 ") for t in data["tests"]
               if t["visibility"] == "visible"), data["tests"]
    assert "채점한 파일: answers.ipynb" in data["output"]

    english = build(tmp_path / "en.zip", lang="en", exercises=[1])
    root = tmp_path / "en"
    unzip(english, root / "source")
    shutil.copy2(root / "source" / "run_autograder", root / "run_autograder")
    (root / "submission").mkdir()
    (root / "results").mkdir()
    assert run_autograder(root, tmp_path)["output"] == say("report.gs.no_file", lang="en")
    monkeypatch.setenv(ENV, "ko")
    assert run_autograder(root, tmp_path)["output"] == say("report.gs.no_file", lang="ko")
    with pytest.raises(ValueError, match="--lang"):
        build(tmp_path / "xx.zip", lang="xx", exercises=[1])


def test_run_autograder_always_leaves_a_valid_results_json(autograder, tmp_path):
    results = autograder / "results" / "results.json"
    results.write_text('{"score": 50, "tests": []}')  # stale: must not survive
    data = run_autograder(autograder, tmp_path)  # no submission at all
    assert data["score"] == 0 and "No notebook" in data["output"]

    (autograder / "submission" / "broken.ipynb").write_text("{this is not json")
    data = run_autograder(autograder, tmp_path)
    assert data["score"] == 0 and "could not grade broken.ipynb" in data["output"]

    crashing = fake_python(tmp_path, "crashing", 'echo "Segmentation fault" >&2; exit 139')
    data = run_autograder(autograder, tmp_path, python=crashing)
    assert data["score"] == 0 and "Segmentation fault" in data["output"]


REFUSAL_TEXT = ("refusing official grading: the sandbox is not isolated here. NOT isolated: "
                "the student's code could reach the grader's /proc cmdline (/proc/1/cmdline). "
                "Missing: Landlock (needs Linux >= 5.13 with Landlock enabled)")


def test_a_refusal_has_its_own_exit_code(tmp_path, monkeypatch, capsys):
    """Oracle: the probe's own wording and the CLI's contract: official grading that the
    sandbox probe refuses exits EXIT_REFUSED (3, not bad input's 2) with the refusal on
    stderr, which is what run_autograder reads."""
    from lab.grading import grader

    refusal = ProbeResult(("rlimits",), ("the grader's /proc cmdline (/proc/1/cmdline)",),
                          1).refusal()
    assert refusal.startswith(REFUSAL) and REFUSAL_TEXT.startswith(REFUSAL)

    def refuse(*args, **kwargs):
        raise grader.IsolationError(refusal)

    monkeypatch.setattr(grader, "verify_isolation", refuse)
    out = tmp_path / "r.json"
    assert main(["grade", str(SOLUTION), "--exercise", "1", "--json", str(out)]) == EXIT_REFUSED
    assert EXIT_REFUSED not in (0, 1, 2)
    assert refusal in capsys.readouterr().err and not out.exists()


FORGED = ('{"score": 7.0, "execution_time": 1.0, "output": "", "tests": [], '
          '"visibility": "visible", "stdout_visibility": "hidden"}')


@pytest.mark.parametrize(("status", "stream", "refused"), [
    (EXIT_REFUSED, ">&2", True), (EXIT_REFUSED, "", True), (1, ">&2", False), (0, "", False)])
def test_run_autograder_learns_a_refusal_from_the_exit_code(autograder, tmp_path, status,
                                                            stream, refused):
    """Oracle: the refusal's text, Gradescope's format and the grader's exit codes. Exit
    EXIT_REFUSED means score 0 with the refusal shown to the student, even over a results.json
    with a score: never a silent pass. The refusal's text in the output of a run that did not
    exit so (what a student's code could print) refuses nothing: the grade stands."""
    shutil.copy(SOLUTION, autograder / "submission" / "solution.py")
    refusing = fake_python(tmp_path, "refusing", (
        f"echo {shlex.quote(REFUSAL_TEXT)} {stream}; "
        f'echo {shlex.quote(FORGED)} > "$AUTOGRADER_ROOT/results/results.json"; exit {status}'))
    data = run_autograder(autograder, tmp_path, python=refusing)
    if refused:
        assert data["score"] == 0 and data["tests"] == []
        assert "This submission was not graded" in data["output"]
        assert (REFUSAL_TEXT in data["output"]) == (stream == ">&2")  # the grader's stderr
    else:
        assert data["score"] == 7 and "not graded" not in data["output"]


def test_run_autograder_lists_names_nul_separated_and_passes_them_after_dashes(autograder,
                                                                                tmp_path):
    """Oracle: the reference solution's full marks (the bundle's grade of it) and the file
    system: a submission named "a<newline>-h<newline>b.py" is one file, graded as itself
    (not split into "-h", which lab grade would take for --help), beside a later "b.py"."""
    name = "a\n-h\nb.py"
    shutil.copy(SOLUTION, autograder / "submission" / name)
    (autograder / "submission" / "b.py").write_text("x = 1\n")
    data = run_autograder(autograder, tmp_path)
    assert data["tests"] and all(t["status"] == "passed" for t in data["tests"]), data["output"]
    assert data["score"] == pytest.approx(sum(t["max_score"] for t in data["tests"]))
    assert "a\\n-h\\nb.py" in data["output"]  # the name, its newlines shown escaped


def test_run_autograder_names_the_student_runtime(autograder, tmp_path):
    """Oracle: the environment the grader starts with. With setup.sh's runtime in place,
    LAB_STUDENT_RUNTIME names it; without one it is unset and the instructor's log says so."""
    shutil.copy(SOLUTION, autograder / "submission" / "solution.py")
    seen = tmp_path / "seen"
    recording = fake_python(tmp_path, "recording",
                            f'echo "runtime=$LAB_STUDENT_RUNTIME" > {seen}; exit 2')
    run_autograder(autograder, tmp_path, python=recording)
    assert seen.read_text().strip() == "runtime="
    (autograder / "student-runtime" / "numpy").mkdir(parents=True)
    run_autograder(autograder, tmp_path, python=recording)
    assert seen.read_text().strip() == f"runtime={autograder / 'student-runtime'}"


def test_build_runtime_holds_numpy_alone_and_replaces_a_stale_one(tmp_path):
    """Oracle: the file system. The runtime is numpy's package and libraries copied (the
    same files, byte for byte, no links), readable by all and writable by the owner only;
    building it again replaces whatever was there."""
    import numpy

    runtime = tmp_path / "student-runtime"
    (runtime / "lab").mkdir(parents=True)  # a stale or planted tree
    assert build_runtime(runtime) == runtime
    assert sorted(os.listdir(runtime)) == sorted(
        p.name for p in Path(numpy.__file__).resolve().parents[1].iterdir()
        if p.name in RUNTIME_TREES)
    source = Path(numpy.__file__).resolve()
    copy = runtime / "numpy" / "__init__.py"
    assert copy.read_bytes() == source.read_bytes() and not copy.is_symlink()
    assert copy.stat().st_ino != source.stat().st_ino
    for folder, dirs, files in os.walk(runtime):
        for path in [folder, *(os.path.join(folder, n) for n in dirs + files)]:
            mode = os.lstat(path).st_mode
            assert not stat.S_ISLNK(mode) and mode & 0o444 == 0o444 and not mode & 0o022
    assert not list(tmp_path.glob(".student-runtime.*"))


def test_gradescope_cli(tmp_path, capsys):
    assert main(["gradescope", "--out", str(tmp_path / "ag.zip"), "--exercise", "1"]) == 0
    assert capsys.readouterr().out.strip() == str(tmp_path / "ag.zip")
    with zipfile.ZipFile(tmp_path / "ag.zip") as zf:
        assert not any(n.startswith("hidden/") for n in zf.namelist())
    assert main(["gradescope", "--out", str(tmp_path / "x.zip"), "--exercise", "1",
                 "--hidden-dir", str(tmp_path / "none")]) == 2
    assert "is not a folder" in capsys.readouterr().err


@pytest.mark.parametrize("exercise", [0, 99])
def test_a_bundle_for_an_exercise_without_checks_is_refused(exercise, tmp_path, capsys):
    """Such a bundle would score every student 0; gradescope refuses it like grade does."""
    out = tmp_path / "ag.zip"
    assert main(["gradescope", "--out", str(out), "--exercise", str(exercise)]) == 2
    assert f"there is no check for exercise {exercise}" in capsys.readouterr().err
    assert not out.exists()
