"""The grading plugin's hooks, in process (lab.grading.plugin, ``-p lab.grading.plugin``).

The grader runs the plugin in a pytest subprocess; here pytest's ``pytester`` runs it in this
process, with the options the grader gives it (:func:`lab.grading.grader._private_checks`: the
checks copied into a private run folder, its own ini file, ``--hidden-dir``; then
``--submission``, ``--lab-results``, ``--exercise``, ``--no-hidden``, ``--lab-limits``), on
small inline check files. Most checks use only the ``cases`` fixture (no student process
starts); the tests of the workers replace the sandbox's process by a recording fake, and one
test starts the real sandbox.

Oracles: the module doc of :mod:`lab.grading.plugin` (the results file's fields and when it is
written, the markers and their errors, visibility, selection, the scoring rules, the workers);
the messages of :mod:`lab.locale` (every feedback text is one, in the language of
``$LAB_LANG``; the sandbox's English messages are the ``en`` catalog's, so their ``ko``
translation is the ``ko`` catalog's message with the same fields); the scores by hand from the
rules (points × credit / cases).
"""

from __future__ import annotations

import json
import re
import textwrap
from pathlib import Path
from types import SimpleNamespace
from typing import ClassVar

import pytest

import lab.grading.plugin as plugin  # imported once, before pytester's runs (their snapshot)
from lab.grading import grader, source
from lab.grading.isolation import sandbox
from lab.grading.isolation.sandbox import Limits, StudentError
from lab.grading.report import HIDDEN, VISIBLE
from lab.locale import ENV, say

pytest_plugins = ["pytester"]
pytestmark = pytest.mark.timeout(60)

SUBMISSION = "def f(x):\n    return x\n"


class _Run:
    """One run of the plugin: pytest's result, the results file (None: not written), the run
    folder."""

    def __init__(self, result: pytest.RunResult, run_dir: Path):
        self.result = result
        self.run_dir = run_dir
        path = run_dir / "results.json"
        self.results = json.loads(path.read_text(encoding="utf-8")) if path.exists() else None

    @property
    def out(self) -> str:
        return "\n".join(self.result.outlines)

    @property
    def err(self) -> str:
        return "\n".join(self.result.errlines)

    def by_name(self) -> dict[str, dict]:
        return {e["name"]: e for e in self.results}

    def seen(self, name: str) -> str:
        """A file a check wrote into the run folder."""
        return (self.run_dir / name).read_text(encoding="utf-8")


@pytest.fixture
def grade(pytester: pytest.Pytester, monkeypatch: pytest.MonkeyPatch):
    """``grade(checks, *options, hidden=None, lang="en", submission=SUBMISSION,
    results=True, plugins=())``: write the check files ({name: source}; ``hidden`` those of
    the ``--hidden-dir``) and run the plugin on them in process, as the grader runs it (with
    ``plugins``, objects of more hooks, too)."""
    monkeypatch.setenv("PYTEST_DISABLE_PLUGIN_AUTOLOAD", "1")  # as grader._pytest_env
    count = iter(range(1000))

    def run(checks: dict[str, str], *options: str, hidden: dict[str, str] | None = None,
            lang: str = "en", submission: str | None = SUBMISSION, results: bool = True,
            plugins: tuple = ()) -> _Run:
        root = pytester.path / f"case{next(count)}"
        sources = {"checks": checks, "hidden": hidden}
        for folder, files in sources.items():
            if files is not None:
                (root / folder).mkdir(parents=True)
                for name, text in files.items():
                    (root / folder / name).write_text(textwrap.dedent(text), encoding="utf-8")
        run_dir = root / "run"
        run_dir.mkdir()
        args = grader._private_checks(run_dir, root / "checks",
                                      root / "hidden" if hidden is not None else None)
        if submission is not None:
            (root / "submission.py").write_text(submission, encoding="utf-8")
            args += ["--submission", str(root / "submission.py")]
        if results:
            args += ["--lab-results", str(run_dir / "results.json")]
        monkeypatch.setenv(ENV, lang)
        result = pytester.runpytest_inprocess(
            *args, "-W", "ignore::pytest.PytestAssertRewriteWarning", "--tb=native", *options,
            plugins=list(plugins))
        return _Run(result, run_dir)

    return run


# ---------------------------------------------------------------------------- the results file

RECORDER = """
    import json
    from pathlib import Path

    import pytest


    def _here(request):
        return Path(request.config.getoption("lab_results")).parent


    def _ran(request, name):
        with open(_here(request) / "order.txt", "a", encoding="utf-8") as f:
            f.write(name + "\\n")
"""

FIRST = RECORDER + '''

    @pytest.mark.points(2)
    def test_reads_results(request):
        """Reads the results file."""
        _ran(request, "reads")
        (_here(request) / "at_collection.json").write_text(
            Path(request.config.getoption("lab_results")).read_text(encoding="utf-8"))


    @pytest.mark.points(3)
    def test_fails():
        """Fails with no case."""
        raise AssertionError("the frames differ")
'''


def test_results_are_written_at_collection_all_not_run_and_again_at_the_end(grade):
    """Module doc: the results file, one entry per check in collection order (name, exercise,
    points, score, status, visibility, output), is written right after collection with every
    check at 0 "not run", and again when the session ends; a check that failed with no case
    scores 0, one that passed full points; the terminal's summary line adds them up."""
    run = grade({"test_ex4_first.py": FIRST})
    not_run = say("report.not_run", lang="en")
    assert json.loads(run.seen("at_collection.json")) == [
        {"name": "Reads the results file", "exercise": 4, "points": 2.0, "score": 0.0,
         "status": "failed", "visibility": VISIBLE, "output": not_run},
        {"name": "Fails with no case", "exercise": 4, "points": 3.0, "score": 0.0,
         "status": "failed", "visibility": VISIBLE, "output": not_run}]
    assert run.results == [
        {"name": "Reads the results file", "exercise": 4, "points": 2.0, "score": 2.0,
         "status": "passed", "visibility": VISIBLE, "output": ""},
        {"name": "Fails with no case", "exercise": 4, "points": 3.0, "score": 0.0,
         "status": "failed", "visibility": VISIBLE,
         "output": say("report.could_not_finish", lang="en",
                       error="AssertionError: the frames differ")}]
    assert run.result.ret == 1
    run.result.assert_outcomes(passed=1, failed=1)
    assert "lab score: 2/5 over 2 check(s)" in run.result.outlines


def test_the_not_run_text_follows_lab_lang(grade):
    """Module doc (language): the "not run" text of the results written at collection is the
    locale's message in the language of $LAB_LANG (Korean here); ``--collect-only`` runs
    nothing, so it stays in the final results."""
    run = grade({"test_ex1_first.py": FIRST}, "--collect-only", lang="ko")
    assert [e["output"] for e in run.results] == [say("report.not_run", lang="ko")] * 2
    assert [e["score"] for e in run.results] == [0.0, 0.0]
    assert not (run.run_dir / "order.txt").exists()


def test_a_check_file_that_does_not_import_leaves_no_results(grade):
    """Module doc / pytest_collection_finish: a check file that does not import stops pytest
    before anything is graded, so no results file is written (the grader then reports the
    checks' error); without --lab-results nothing is written either."""
    run = grade({"test_ex1_first.py": FIRST, "test_ex2_broken.py": "import no_such_module\n"})
    assert run.result.ret == 2
    assert run.results is None
    assert not (run.run_dir / "order.txt").exists()
    run = grade({"test_ex1_names.py": NAMES}, results=False)
    run.result.assert_outcomes(passed=7)
    assert sorted(p.name for p in run.run_dir.iterdir()) == ["checks", "pytest.ini"]


def test_no_check_selected_writes_an_empty_list_and_no_summary(grade):
    """Module doc (--exercise): with no check of the exercises asked for, nothing runs; the
    results are the empty list and the terminal has no score line."""
    run = grade({"test_ex1_first.py": FIRST}, "--exercise", "9")
    assert run.result.ret == 5
    assert run.results == []
    assert not any(line.startswith("lab score") for line in run.result.outlines)


# ---------------------------------------------------------------------------- names, visibility

NAMES = '''
    import pytest


    @pytest.mark.points(1)
    @pytest.mark.title(ko="  첫째 검사: X.  ")
    def test_titled():
        """First check: X."""


    @pytest.mark.points(1)
    def test_no_doc():
        pass


    @pytest.mark.points(1)
    @pytest.mark.title(ko="빈 docstring\\n")
    def test_blank_doc():
        """ """


    @pytest.mark.points(1)
    @pytest.mark.parametrize("n", [1, 2], ids=["one", "two"])
    def test_each(n):
        """Each n."""


    class TestFrames:
        @pytest.mark.points(1)
        def test_tool(self):
            pass

        @pytest.mark.points(1)
        @pytest.mark.title(ko="도구 점")
        def test_point(self):
            """Tool point."""
'''


@pytest.mark.parametrize("lang", ["ko", "en"])
def test_a_check_is_named_by_its_title_under_ko_and_its_docstring_under_en(grade, lang):
    """Module doc (markers, language): the title is ``title(ko=…)`` (stripped, no final
    period) under ``ko``, the docstring's first line (no final period) under ``en`` and when
    there is no title; without either, the function's name without ``test_`` (a class's name
    without ``Test`` before it); a parametrized check adds its id."""
    run = grade({"test_ex2_names.py": NAMES}, lang=lang)
    ko = lang == "ko"
    assert [e["name"] for e in run.results] == [
        "첫째 검사: X" if ko else "First check: X", "no_doc", "빈 docstring" if ko else "blank_doc",
        "Each n [one]", "Each n [two]", "Frames.tool", "도구 점" if ko else "Tool point"]
    assert {e["exercise"] for e in run.results} == {2}


VISIBILITY = RECORDER + '''

    @pytest.mark.points(1)
    @pytest.mark.hidden
    def test_h(request):
        _ran(request, "h")


    @pytest.mark.points(1)
    def test_v(request):
        _ran(request, "v")


    @pytest.mark.points(1)
    @pytest.mark.hidden(True)
    def test_h2(request):
        _ran(request, "h2")
'''

OTHER = RECORDER + '''

    pytestmark = pytest.mark.exercise(0)


    @pytest.mark.points(1)
    def test_zero(request):
        _ran(request, "zero")


    @pytest.mark.points(1)
    @pytest.mark.exercise(7)
    def test_seven(request):
        _ran(request, "seven")
'''

IN_HIDDEN = RECORDER + '''

    @pytest.mark.points(1)
    def test_hd(request):
        _ran(request, "hd")


    @pytest.mark.points(1)
    @pytest.mark.hidden(False)
    def test_hv(request):
        _ran(request, "hv")
'''

CHECKS = {"test_ex1_vis.py": VISIBILITY, "test_ex3.py": OTHER, "test_misc.py": OTHER}


def test_visibility_and_the_visible_checks_run_first_in_their_own_order(grade):
    """Module doc: ``hidden`` (or ``hidden(True)``) makes a check "after_published", a check
    of --hidden-dir is hidden unless ``hidden(False)``; the exercise is the marker's (a
    module's pytestmark too, 0 allowed) or the ``test_ex<N>_`` / ``test_ex<N>.py`` file
    name's; the visible checks run first, the hidden after them, and the results keep the
    collection order."""
    run = grade(CHECKS, hidden={"test_ex2_hidden.py": IN_HIDDEN})
    assert [(e["name"], e["exercise"], e["visibility"]) for e in run.results] == [
        ("h", 1, HIDDEN), ("v", 1, VISIBLE), ("h2", 1, HIDDEN),
        ("zero", 0, VISIBLE), ("seven", 7, VISIBLE),
        ("zero", 0, VISIBLE), ("seven", 7, VISIBLE),
        ("hd", 2, HIDDEN), ("hv", 2, VISIBLE)]
    assert run.seen("order.txt").split() == ["v", "zero", "seven", "zero", "seven", "hv",
                                             "h", "h2", "hd"]
    assert all(e["score"] == 1.0 and e["status"] == "passed" for e in run.results)
    assert "lab score: 9/9 over 9 check(s)" in run.result.outlines


def test_exercise_and_no_hidden_select_checks(grade):
    """Module doc (options): ``--exercise N`` (repeatable) keeps the checks of those
    exercises, ``--no-hidden`` leaves the hidden ones out (of the run and of the results);
    pytest reports the others as deselected."""
    run = grade(CHECKS, "--exercise", "1", "--exercise", "2",
                hidden={"test_ex2_hidden.py": IN_HIDDEN})
    assert [e["name"] for e in run.results] == ["h", "v", "h2", "hd", "hv"]
    assert run.seen("order.txt").split() == ["v", "hv", "h", "h2", "hd"]
    run.result.assert_outcomes(passed=5, deselected=4)
    run = grade(CHECKS, "--no-hidden", hidden={"test_ex2_hidden.py": IN_HIDDEN})
    assert [e["name"] for e in run.results] == ["v", "zero", "seven", "zero", "seven", "hv"]
    run.result.assert_outcomes(passed=6, deselected=3)
    spy = _Deselected()
    run = grade(CHECKS, "--exercise", "7", "--no-hidden", plugins=(spy,))
    assert [e["name"] for e in run.results] == ["seven", "seven"]
    run.result.assert_outcomes(passed=2, deselected=5)
    assert spy.names == ["test_h", "test_v", "test_h2", "test_zero", "test_zero"]


class _Deselected:
    """A plugin that records the names of the checks pytest was told were deselected."""

    def __init__(self):
        self.names: list[str] = []

    def pytest_deselected(self, items):
        self.names += [item.name for item in items]


def test_the_hidden_dir_is_collected_once_when_also_given(grade, pytester):
    """Module doc (--hidden-dir: its check files are collected too): given both as
    --hidden-dir and as a path to collect, each of its checks is collected once."""
    run = grade({"test_ex1_vis.py": VISIBILITY}, str(pytester.path / "case0" / "run" / "hidden"),
                hidden={"test_ex2_hidden.py": IN_HIDDEN})
    assert [e["name"] for e in run.results] == ["h", "v", "h2", "hd", "hv"]
    # so too with pytest's --keep-duplicates, and a folder whose path has a space
    spaced = pytester.path / "more checks"
    spaced.mkdir()
    (spaced / "test_ex2_more.py").write_text(
        "import pytest\n\n@pytest.mark.points(1)\ndef test_more():\n    pass\n")
    run = grade({"test_ex1_vis.py": VISIBILITY}, "--keep-duplicates", "--hidden-dir",
                str(spaced), str(spaced))
    assert [(e["name"], e["visibility"]) for e in run.results] == [
        ("h", HIDDEN), ("v", VISIBLE), ("h2", HIDDEN), ("more", HIDDEN)]


def test_option_errors(grade, pytester):
    """Module doc (options): --lab-results needs --submission; --hidden-dir must be a folder;
    both are usage errors (exit code 4) that write nothing."""
    run = grade({"test_ex1_first.py": FIRST}, submission=None)
    assert run.result.ret == 4
    assert "ERROR: --lab-results needs --submission PATH: the file to grade" in run.err
    assert run.results is None
    missing = str(pytester.path / "nowhere")
    run = grade({"test_ex1_first.py": FIRST}, "--hidden-dir", missing)
    assert run.result.ret == 4
    assert f"ERROR: --hidden-dir {missing!r} is not a folder" in run.err
    assert run.results is None


# ---------------------------------------------------------------------------- marker errors

BAD = '''
    import pytest

    nan = float("nan")


    def test_no_points():
        pass


    @pytest.mark.points(0)
    def test_zero():
        pass


    @pytest.mark.points(-1)
    def test_negative():
        pass


    @pytest.mark.points("2")
    def test_text():
        pass


    @pytest.mark.points(True)
    def test_bool():
        pass


    @pytest.mark.points(nan)
    def test_nan():
        pass


    @pytest.mark.points(float("inf"))
    def test_inf():
        pass


    @pytest.mark.points(1, 2)
    def test_two():
        pass


    @pytest.mark.points(p=1)
    def test_keyword():
        pass


    @pytest.mark.points(1)
    @pytest.mark.exercise("1")
    def test_ex_text():
        pass


    @pytest.mark.points(1)
    @pytest.mark.exercise(True)
    def test_ex_bool():
        pass


    @pytest.mark.points(1)
    @pytest.mark.exercise(-1)
    def test_ex_negative():
        pass


    @pytest.mark.points(1)
    @pytest.mark.exercise(1, 2)
    def test_ex_two():
        pass


    @pytest.mark.points(1)
    @pytest.mark.exercise(1.0)
    def test_ex_float():
        pass


    @pytest.mark.points(1)
    @pytest.mark.title("제목")
    def test_title_positional():
        pass


    @pytest.mark.points(1)
    @pytest.mark.title(ko="  ")
    def test_title_blank():
        pass


    @pytest.mark.points(1)
    @pytest.mark.title(ko="한 줄\\n두 줄")
    def test_title_two_lines():
        pass


    @pytest.mark.points(1)
    @pytest.mark.title(ko=3)
    def test_title_number():
        pass


    @pytest.mark.points(1)
    @pytest.mark.title(ko="제목", en="Title")
    def test_title_two_languages():
        pass


    @pytest.mark.title(ko=3)
    def test_no_points_bad_title():
        pass


    @pytest.mark.points(1)
    @pytest.mark.exercise("1")
    @pytest.mark.title(ko=3)
    def test_bad_exercise_bad_title():
        pass


    @pytest.mark.points(1.5)
    @pytest.mark.title(ko="좋은 제목")
    def test_fine():
        pass
'''

NO_EXERCISE = '''
    """A check module.

    >>> 1 + 1
    2
    """
    import pytest


    @pytest.mark.points(1)
    def test_where():
        pass


    @pytest.mark.exercise(1)
    def test_neither():
        pass
'''


def test_every_check_that_is_not_gradable_is_named_and_nothing_runs(grade):
    """Module doc (markers): ``points(p)`` is required, one positive finite number;
    ``exercise(n)`` one whole number >= 0 (or the file name's); ``title(ko="…")`` one line of
    text as ko=; a check must be a test function. Every offence is listed (the check's node id,
    what is wrong, what it got), as one usage error; no check runs and no results file is
    written."""
    run = grade({"test_ex1_bad.py": BAD, "test_nothing.py": NO_EXERCISE}, "--doctest-modules")
    assert run.result.ret == 4
    assert run.results is None
    bad = "checks/test_ex1_bad.py::"
    points = "@pytest.mark.points needs one positive number; got points"
    exercise = "@pytest.mark.exercise needs one exercise number; got exercise"
    title = '@pytest.mark.title needs one line of text as ko="…"; got title'
    expected = [
        "ERROR: these checks are not gradable:",
        f"  {bad}test_no_points: no @pytest.mark.points(p) marker; every check needs its "
        "maximum score",
        f"  {bad}test_zero: {points}(0,)", f"  {bad}test_negative: {points}(-1,)",
        f"  {bad}test_text: {points}('2',)", f"  {bad}test_bool: {points}(True,)",
        f"  {bad}test_nan: {points}(nan,)", f"  {bad}test_inf: {points}(inf,)",
        f"  {bad}test_two: {points}(1, 2)", f"  {bad}test_keyword: {points}()",
        f"  {bad}test_ex_text: {exercise}('1',)", f"  {bad}test_ex_bool: {exercise}(True,)",
        f"  {bad}test_ex_negative: {exercise}(-1,)", f"  {bad}test_ex_two: {exercise}(1, 2)",
        f"  {bad}test_ex_float: {exercise}(1.0,)",
        f"  {bad}test_title_positional: {title}(*('제목',), **{{}})",
        f"  {bad}test_title_blank: {title}(*(), **{{'ko': '  '}})",
        f"  {bad}test_title_two_lines: {title}(*(), **{{'ko': '한 줄\\n두 줄'}})",
        f"  {bad}test_title_number: {title}(*(), **{{'ko': 3}})",
        f"  {bad}test_title_two_languages: {title}(*(), **{{'ko': '제목', 'en': 'Title'}})",
        # a check without points or exercise has its title looked at once these are right
        f"  {bad}test_no_points_bad_title: no @pytest.mark.points(p) marker; every check "
        "needs its maximum score",
        f"  {bad}test_bad_exercise_bad_title: {exercise}('1',)",
        "  checks/test_nothing.py::test_nothing: not a test function; a check must be "
        "one",
        "  checks/test_nothing.py::test_where: no exercise: mark it @pytest.mark.exercise(n) or "
        "name its file test_ex<N>_*.py",
        "  checks/test_nothing.py::test_neither: no @pytest.mark.points(p) marker; every check "
        "needs its maximum score", ""]
    assert run.result.errlines == expected


def test_the_file_name_gives_the_exercise_only_in_its_pattern(grade):
    """Module doc (markers): the exercise is the N of a file named ``test_ex<N>_*.py`` (or
    ``test_ex<N>.py``); ``test_ex3b.py`` names none, so its check is not gradable."""
    check = "import pytest\n\n@pytest.mark.points(1)\ndef test_a():\n    pass\n"
    run = grade({"test_ex12_long.py": check, "test_ex3.py": check})
    assert [e["exercise"] for e in run.results] == [12, 3]
    run = grade({"test_ex3b.py": check})
    assert run.result.ret == 4
    assert "  checks/test_ex3b.py::test_a: no exercise" in run.err


# ---------------------------------------------------------------------------- scoring

RULES = '''
    import pytest

    from lab.grading.isolation.sandbox import StudentError


    @pytest.fixture
    def broken():
        raise RuntimeError("no robot model")


    @pytest.mark.points(2)
    def test_no_cases():
        """no cases"""


    @pytest.mark.points(2)
    def test_all_credited(cases):
        """all credited"""
        cases.check(True, func="f", expected=1.0)
        cases.check(True, func="f", expected=2.0)
        cases.check(True)


    @pytest.mark.points(1)
    def test_uncredited(cases):
        """uncredited"""
        cases.check(True, func="f", expected=1.0)
        cases.check(True, func="f", expected=1.0)
        cases.check(True)


    @pytest.mark.points(4)
    def test_assert_with_cases(cases):
        """assert with cases"""
        cases.check(True)
        cases.check(False)
        cases.check(True)
        raise AssertionError("boom")


    @pytest.mark.points(4)
    def test_assert_all_cases_passed(cases):
        """assert after full cases"""
        cases.check(True)
        raise AssertionError("late")


    @pytest.mark.points(1)
    def test_fail_with_cases(cases):
        """fail with cases"""
        cases.check(True)
        cases.check(False)
        cases.check(False)
        pytest.fail("stopped here", pytrace=False)


    @pytest.mark.points(1)
    def test_fail_no_cases(cases):
        """fail no cases"""
        pytest.fail("nothing compared", pytrace=False)


    @pytest.mark.points(3)
    def test_raises(cases):
        """raises"""
        cases.check(True)
        raise ValueError("bad shape")


    @pytest.mark.points(1)
    def test_skip_call():
        """skip call"""
        pytest.skip("later")


    @pytest.mark.points(1)
    @pytest.mark.skip(reason="not yet")
    def test_skip_marker():
        """skip marker"""


    @pytest.mark.points(2)
    def test_require(cases):
        """require"""
        cases.check(True)
        cases.require(False, "the model did not load")


    @pytest.mark.points(2)
    def test_student_error(cases):
        """student error"""
        cases.check(True)
        raise StudentError("missing", "the submission defines no function rot_x()")


    @pytest.mark.points(2)
    def test_name_error(cases):
        """name error"""
        raise StudentError("exception", "NameError: name 'mujoco' is not defined", "NameError")


    @pytest.mark.points(2)
    def test_one_class(cases):
        """one class"""
        cases.classify(True, want=True, func="p")


    @pytest.mark.points(2)
    def test_one_class_failing(cases):
        """one class failing"""
        cases.classify(True, want=True, func="p")
        raise AssertionError("x")


    @pytest.mark.points(2)
    def test_setup_fails(broken):
        """setup fails"""


    @pytest.mark.points(2)
    def test_student_error_after_require(cases):
        """student error after require"""
        try:
            cases.require(False, "the model did not load")
        except BaseException:
            pass
        raise StudentError("missing", "the submission defines no function rot_y()")
'''


@pytest.mark.parametrize("lang", ["en", "ko"])
def test_the_scoring_rules_of_a_check(grade, lang):
    """Module doc (scoring): points × credit / cases; full points for a check that passed
    with all its cases credited (or with none); a passed check with an uncredited case fails
    with the partial score; one that fails an assertion (or pytest.fail) keeps its cases'
    credit, with the cases' feedback and the failure; 0 when it could not run (its setup
    failed, a StudentError escaped, cases.require failed, it raised anything but an assertion,
    a predicate has one class only) or failed with no case; a skipped check is no part of the
    grade. The texts are the locale's, in the language of $LAB_LANG."""
    run = grade({"test_ex1_rules.py": RULES}, lang=lang)

    def s(key, **fields):
        return say(key, lang=lang, **fields)

    def finish(error):
        return s("report.could_not_finish", error=error)

    one_class = ("the predicate cases of p need both classes (want=True and want=False); got "
                 "only want=True")
    expected = {
        "no cases": (2.0, "passed", ""),
        "all credited": (2.0, "passed", s("report.all_passed", total=3)),
        "uncredited": (0.333333, "failed", s("report.all_passed", total=3) + "\n"
                       + s("report.uncredited_many", count=2, func="f")),
        "assert with cases": (2.666667, "failed", s("report.some_passed", passed=2, total=3,
                                                     index=2)
                              + "\n" + finish("AssertionError: boom")),
        "assert after full cases": (4.0, "failed", finish("AssertionError: late")),
        "fail with cases": (0.333333, "failed",
                            s("report.some_passed", passed=1, total=3, index=2) + "\n"
                            + s("report.more_failed_one", count=1) + "\nstopped here"),
        "fail no cases": (0.0, "failed", "nothing compared"),
        "raises": (0.0, "failed", finish("ValueError: bad shape")),
        "require": (0.0, "failed", "the model did not load"),
        "student error": (0.0, "failed", s("report.missing", func="rot_x")),
        # the student's error escaped last: it is the reason, not the caught require
        "student error after require": (0.0, "failed", s("report.missing", func="rot_y")),
        # no worker started, so no left-out import is known: no note
        "name error": (0.0, "failed", "NameError: name 'mujoco' is not defined"),
        "one class": (0.0, "failed", finish(one_class)),
        "one class failing": (0.0, "failed", finish(one_class)),
        "setup fails": (0.0, "failed", s("report.could_not_start",
                                         error="RuntimeError: no robot model")),
    }
    assert {e["name"]: (e["score"], e["status"], e["output"]) for e in run.results} == expected
    # a passed check whose cases are not all credited fails in pytest's report too
    run.result.assert_outcomes(passed=2, failed=12, skipped=2, errors=1)
    assert "lab score: 11.33/32 over 15 check(s)" in run.result.outlines
    assert s("report.uncredited_many", count=2, func="f") in run.out


def test_the_score_of_a_check_stays_within_its_points(grade):
    """Module doc (results): a check's score is between 0 and its points; with every case
    credited it is exactly its points (not a quotient rounded to 6 digits)."""
    run = grade({"test_ex1_thirds.py": '''
        import pytest


        @pytest.mark.points(1 / 3)
        def test_thirds(cases):
            for k in range(3):
                cases.check(True, func="f", expected=float(k))
    '''})
    assert run.results[0]["score"] == 1 / 3
    assert run.results[0]["status"] == "passed"


# ---------------------------------------------------------------------------- workers

class _FakeProcess:
    """The sandbox's StudentProcess, recording: ``events`` gets ("start", n, limits),
    ("close", n) (closed as a ``with`` block that ended without an exception); ``fail[n]`` is
    raised by the n-th process's ``__enter__`` (none: it starts)."""

    events: ClassVar[list] = []
    fail: ClassVar[dict[int, BaseException]] = {}
    serial: ClassVar[int] = 0

    def __init__(self, submission, limits):
        type(self).serial += 1
        self.n = type(self).serial
        self.submission = submission
        self.limits = limits

    def __enter__(self):
        self.events.append(("start", self.n, self.limits))
        if self.n in self.fail:
            raise self.fail[self.n]
        return self

    def __exit__(self, *exc):
        assert exc == (None, None, None), exc
        self.events.append(("close", self.n))

    def call(self, func, *args):
        if func == "uses_mujoco":
            raise StudentError("exception", "NameError: name 'mujoco' is not defined",
                               "NameError")
        return self.n


def _fake_load(path):
    """lab.grading.source.load_submission, without its parsing process: the submission
    ``path`` with the names of its left-out imports (its lines ``import <name>``)."""
    _FakeProcess.events.append(("load", Path(path).name))
    text = Path(path).read_text(encoding="utf-8")
    return SimpleNamespace(path=path, excluded_names=tuple(re.findall(r"^import (\w+)$", text,
                                                                       re.MULTILINE)))


@pytest.fixture
def fake_process(monkeypatch):
    monkeypatch.setattr(sandbox, "StudentProcess", _FakeProcess)
    monkeypatch.setattr(source, "load_submission", _fake_load)
    monkeypatch.setattr(_FakeProcess, "events", [])
    monkeypatch.setattr(_FakeProcess, "fail", {})
    monkeypatch.setattr(_FakeProcess, "serial", 0)
    return _FakeProcess


WORKER = RECORDER + '''

    @pytest.mark.points(1)
    def test_v1(request, student):
        _ran(request, f"v1:{student.call('f')}")


    @pytest.mark.points(1)
    @pytest.mark.hidden
    def test_h1(request, student):
        _ran(request, f"h1:{student.call('f')}")


    @pytest.mark.points(1)
    def test_v2(request, student, cases):
        _ran(request, f"v2:{student.call('f')}")
        cases.check(True)
        student.call("uses_mujoco")
'''

HIDDEN_WORKER = RECORDER + '''

    @pytest.mark.points(1)
    def test_h2(request, student):
        _ran(request, f"h2:{student.call('f')}")
'''


def test_hidden_checks_get_a_fresh_worker_after_the_visible_one_is_closed(grade, fake_process):
    """Module doc (workers): the visible checks share one student process; the hidden ones
    get a fresh one, started once the visible one is closed; the last one is closed when the
    session ends; the limits are --lab-limits' (JSON of Limits fields). A StudentError's
    message that names a left-out import's name (here ``mujoco``) gets the note that it is
    not there when grading."""
    run = grade({"test_ex1_w.py": WORKER}, "--lab-limits", '{"call_seconds": 2.5}',
                hidden={"test_ex2_w.py": HIDDEN_WORKER},
                submission="import mujoco\n\ndef f(x):\n    return mujoco.x\n")
    limits = Limits(call_seconds=2.5)
    assert fake_process.events == [("load", "submission.py"), ("start", 1, limits),
                                   ("close", 1), ("load", "submission.py"),
                                   ("start", 2, limits), ("close", 2)]
    assert run.seen("order.txt").split() == ["v1:1", "v2:1", "h1:2", "h2:2"]
    reason = say("report.not_in_grading", lang="en", name="mujoco")
    assert run.by_name()["v2"]["output"] == ("NameError: name 'mujoco' is not defined\n"
                                             + reason)
    assert [e["score"] for e in run.results] == [1.0, 1.0, 0.0, 1.0]


def test_the_default_limits_and_one_worker_for_visible_checks_only(grade, fake_process):
    """Module doc (workers): without --lab-limits the worker gets the default Limits; a run of
    visible checks only starts one worker, closed at the end; a name that is not a left-out
    import's gets no note."""
    run = grade({"test_ex1_w.py": WORKER}, "--no-hidden")
    assert fake_process.events == [("load", "submission.py"), ("start", 1, Limits()),
                                   ("close", 1)]
    assert run.by_name()["v2"]["output"] == "NameError: name 'mujoco' is not defined"


@pytest.mark.parametrize("lang", ["en", "ko"])
def test_a_worker_that_cannot_start_fails_every_check_of_its_phase(grade, fake_process, lang):
    """Module doc (workers, language): a start-up failure of the student's code is kept and
    raised again for every check of that phase (one start per phase), its sandbox message in
    the language of $LAB_LANG."""
    message = "importing the submission failed: the submission defines no function g()"
    fake_process.fail = {1: StudentError("import", message), 2: StudentError("import", message)}
    run = grade({"test_ex1_w.py": WORKER}, hidden={"test_ex2_w.py": HIDDEN_WORKER}, lang=lang)
    assert [event[:2] for event in fake_process.events] == [
        ("load", "submission.py"), ("start", 1), ("load", "submission.py"), ("start", 2)]
    text = say("report.import_failed", lang=lang,
               inner=say("report.missing", lang=lang, func="g"))
    assert [(e["score"], e["output"]) for e in run.results] == [(0.0, text)] * 4
    assert not (run.run_dir / "order.txt").exists()
    run.result.assert_outcomes(errors=4)
    # the visible worker's failure is not the hidden phase's: its fresh worker starts
    fake_process.events.clear()
    fake_process.serial = 0
    fake_process.fail = {1: StudentError("import", message)}
    run = grade({"test_ex1_w.py": WORKER}, hidden={"test_ex2_w.py": HIDDEN_WORKER}, lang=lang)
    assert [event[:2] for event in fake_process.events] == [
        ("load", "submission.py"), ("start", 1), ("load", "submission.py"), ("start", 2),
        ("close", 2)]
    assert [(e["name"], e["score"]) for e in run.results] == [("v1", 0.0), ("h1", 1.0),
                                                              ("v2", 0.0), ("h2", 1.0)]
    assert run.seen("order.txt").split() == ["h1:2", "h2:2"]


def test_a_worker_the_grader_cannot_start_stops_the_run(grade, fake_process):
    """Module doc (workers) / _Workers: a start-up failure that is not the student's (the
    grader's own) stops the run after the first check that asked for the worker; the checks
    after it stay "not run"."""
    fake_process.fail = {1: OSError("no user namespaces")}
    run = grade({"test_ex1_w.py": WORKER}, hidden={"test_ex2_w.py": HIDDEN_WORKER})
    assert [event[:2] for event in fake_process.events] == [("load", "submission.py"),
                                                             ("start", 1)]
    not_run = say("report.not_run", lang="en")
    assert [e["output"] for e in run.results] == [
        say("report.could_not_start", lang="en", error="OSError: no user namespaces"),
        not_run, not_run, not_run]
    assert ("Interrupted: the grader could not start the student's process: OSError: no user "
            "namespaces") in run.out


def test_no_submission_fails_a_check_of_the_student(grade, fake_process):
    """Module doc (options: --submission is the file to grade): without it a check that asks
    for the student's functions cannot start, with the reason; no process starts."""
    run = grade({"test_ex1_w.py": WORKER}, "--no-hidden", submission=None, results=False)
    assert fake_process.events == []
    # each check's error report is the reason alone, not the plugin's traceback
    assert run.result.outlines.count("no submission to grade: give --submission PATH") == 2
    assert "plugin.py" not in run.out
    run.result.assert_outcomes(errors=2)
    assert "lab score: 0/2 over 2 check(s)" in run.result.outlines


@pytest.mark.timeout(120)
def test_the_real_sandbox_messages_in_korean(grade):
    """Module doc (language): the sandbox's messages about the student's code (a missing
    function, an exception naming a left-out import) are put in the language in use; the real
    sandbox runs the student's code (one worker, visible checks only)."""
    check = '''
        import pytest


        @pytest.mark.points(1)
        def test_missing(student):
            student.call("rot_x", 0.3)


        @pytest.mark.points(1)
        def test_left_out(student):
            student.call("f", 1.0)
    '''
    run = grade({"test_ex1_real.py": check}, lang="ko",
                submission="from lab import rot_z\n\ndef f(x):\n    return rot_z(x)\n")
    by_name = run.by_name()
    assert by_name["missing"]["output"] == say("report.missing", lang="ko", func="rot_x")
    assert by_name["left_out"]["output"].endswith(
        "\n" + say("report.not_in_grading", lang="ko", name="rot_z"))
    assert [e["score"] for e in run.results] == [0.0, 0.0]


# ---------------------------------------------------------------------------- sandbox texts

#: The sandbox's messages (lab.grading.isolation.sandbox / worker, English: the ``en``
#: catalog's), with sample fields.
SANDBOX_MESSAGES = [
    ("report.missing", {"func": "rot_x"}),
    ("report.sandbox_timeout", {"func": "rot_x", "seconds": "5"}),
    ("report.sandbox_disk", {"func": "dh_table", "mb": "16"}),
    ("report.sandbox_died", {"func": "rot_y", "status": "signal 9"}),
    ("report.sandbox_unreadable", {"func": "rot_z", "why": "bad JSON"}),
    ("report.import_timeout", {"seconds": "15"}),
    ("report.import_disk", {"mb": "64"}),
    ("report.import_died", {"status": "exit code 3"}),
    ("report.too_many_numbers", {"count": "100000"}),
    ("report.returned", {"what": "a str"}),
    ("report.not_numbers", {"why": "could not convert"}),
    ("report.result_deep", {}),
    ("report.number_too_large", {}),
    ("report.sys_exit", {"value": "3"}),
    ("report.memory", {"gb": "2"}),
]


@pytest.mark.parametrize("lang", ["ko", "en"])
def test_each_sandbox_message_is_put_in_the_language_in_use(monkeypatch, lang):
    """Module doc (language): each of the sandbox's English messages (the en catalog's text)
    becomes the catalog's message in the language of $LAB_LANG, fields kept; an import's error
    is translated inside "importing … failed" (up to three levels); a message no pattern knows
    is shown as it is."""
    monkeypatch.setenv(ENV, lang)
    for key, fields in SANDBOX_MESSAGES:
        assert plugin._sandbox_text(say(key, lang="en", **fields)) == say(key, lang=lang,
                                                                          **fields), key
    missing = say("report.missing", lang="en", func="g")
    again = say("report.import_again", lang="en", inner=say("report.import_failed", lang="en",
                                                             inner=missing))
    assert plugin._sandbox_text(again) == say(
        "report.import_again", lang=lang,
        inner=say("report.import_failed", lang=lang, inner=say("report.missing", lang=lang,
                                                                func="g")))
    deep, want = missing, missing
    for _ in range(4):
        deep = say("report.import_failed", lang="en", inner=deep)
        want = say("report.import_failed", lang=lang, inner=want)
    # four nested messages: the recursion stops after three levels, so the fourth's inner
    # message (the missing function) stays in English
    assert plugin._sandbox_text(deep) == want
    assert plugin._sandbox_text("ZeroDivisionError: division by zero") == \
        "ZeroDivisionError: division by zero"
    # a message is matched whole: more text after it is no sandbox message
    assert plugin._sandbox_text(missing + " twice") == missing + " twice"


def test_the_reason_of_a_student_error(monkeypatch):
    """Module doc (language): a StudentError's message in the language in use; an empty one
    says the code failed, with its kind; the note for a module the grading has not (not one
    of the standard library) or a left-out import's name."""
    monkeypatch.setenv(ENV, "en")
    note = say("report.not_in_grading", lang="en", name="mujoco")
    assert plugin._student_reason(StudentError("exception", "  ")) == \
        say("report.code_failed", lang="en", kind="exception")
    assert plugin._student_reason(StudentError("crashed", "")) == \
        say("report.code_failed", lang="en", kind="crashed")
    assert plugin._student_reason(StudentError("exception", " plain words ")) == "plain words"
    failed = "importing the submission failed: ModuleNotFoundError: No module named 'mujoco'"
    assert plugin._student_reason(StudentError("import", failed)) == \
        say("report.import_failed", lang="en",
            inner="ModuleNotFoundError: No module named 'mujoco'") + "\n" + note
    assert plugin._student_reason(
        StudentError("import", "ModuleNotFoundError: No module named 'mujoco.viewer'")) \
        .endswith("\n" + note)
    assert "\n" not in plugin._student_reason(
        StudentError("exception", "ModuleNotFoundError: No module named 'tomllib'"))
    undefined = "NameError: name 'mujoco' is not defined"
    assert plugin._student_reason(StudentError("exception", undefined),
                                  frozenset({"mujoco"})) == undefined + "\n" + note
    assert plugin._student_reason(StudentError("exception", undefined),
                                  frozenset({"lab"})) == undefined


def test_error_texts_are_cut_to_twenty_lines(monkeypatch):
    """Module doc (scoring: a check that raised scores 0, with the error): the error's text
    is at most 20 lines, then "…"; a StudentError gives its reason and a pytest.fail its
    message (a sandbox message translated)."""
    monkeypatch.setenv(ENV, "en")
    long = "\n".join(f"line {k}" for k in range(25))
    try:
        raise ValueError(long)
    except ValueError:
        info = pytest.ExceptionInfo.from_current()
    text = plugin._error_text(info, "start").splitlines()
    assert text == say("report.could_not_start", lang="en",
                       error="ValueError: line 0").splitlines() + [
        f"line {k}" for k in range(1, 20)] + ["…"]
    exact = "\n".join(f"line {k}" for k in range(20))
    try:
        pytest.fail(exact, pytrace=False)
    except pytest.fail.Exception:
        info = pytest.ExceptionInfo.from_current()
    assert plugin._error_text(info, "finish") == exact
    try:
        pytest.fail(say("report.missing", lang="en", func="rot_x"), pytrace=False)
    except pytest.fail.Exception:
        info = pytest.ExceptionInfo.from_current()
    monkeypatch.setenv(ENV, "ko")
    assert plugin._error_text(info, "finish") == say("report.missing", lang="ko", func="rot_x")
    try:
        raise StudentError("exception", "NameError: name 'lab' is not defined")
    except StudentError:
        info = pytest.ExceptionInfo.from_current()
    assert plugin._error_text(info, "finish", frozenset({"lab"})) == (
        "NameError: name 'lab' is not defined\n"
        + say("report.not_in_grading", lang="ko", name="lab"))


def test_relative_paths_are_read_once_at_the_start(grade, pytester):
    """Module doc (options): --hidden-dir DIR and --lab-results PATH are the folder and the file
    as given when the run starts (relative to its working directory): the checks of that folder
    are hidden, and the results land in that file even if a check changes the working
    directory."""
    (pytester.path / "extra").mkdir()
    (pytester.path / "extra" / "test_ex2_more.py").write_text(
        "import pytest\n\n@pytest.mark.points(1)\ndef test_more():\n    pass\n")
    (pytester.path / "elsewhere").mkdir()
    (pytester.path / "elsewhere" / "case0").mkdir()
    check = '''
        import os

        import pytest


        @pytest.mark.points(1)
        def test_moves():
            os.chdir(os.path.join(os.path.dirname(__file__), "..", "..", "..", "elsewhere"))
    '''
    run = grade({"test_ex1_moves.py": check}, "--hidden-dir", "extra", "--lab-results",
                "case0/relative.json", results=False)
    results = json.loads((pytester.path / "case0" / "relative.json").read_text())
    assert [(e["name"], e["visibility"], e["score"]) for e in results] == [
        ("moves", VISIBLE, 1.0), ("more", HIDDEN, 1.0)]
    assert not (pytester.path / "elsewhere" / "case0" / "relative.json").exists()
    run.result.assert_outcomes(passed=2)


def test_the_options_and_markers_are_documented_in_pytest_s_help(pytester, monkeypatch):
    """Module doc (options, markers): ``pytest --help`` lists the lab's options in their own
    group, each with its argument and what it does, and ``pytest --markers`` the four markers
    with their arguments and meaning, as the module doc describes them."""
    monkeypatch.setenv("PYTEST_DISABLE_PLUGIN_AUTOLOAD", "1")
    quiet = ("-W", "ignore::pytest.PytestAssertRewriteWarning")
    helped = " ".join(" ".join(pytester.runpytest_inprocess(
        "-p", "lab.grading.plugin", "--help", *quiet).outlines).split())
    group = helped[helped.index("the kinematics lab's autograder:"):]
    for option, meaning in [
            ("--submission=PATH", "the student's notebook or .py file to grade"),
            ("--lab-results=PATH", "write the per-check results (score, feedback) to PATH as "
                                   "JSON"),
            ("--exercise=N", "run only the checks of exercise N (repeatable)"),
            ("--hidden-dir=DIR", "a folder of instructor check files, collected too; their "
                                 "checks are hidden unless marked hidden(False)"),
            ("--no-hidden", "leave out the hidden checks"),
            ("--lab-limits=JSON", "the student process's limits, as a JSON object of "
                                  "lab.grading.isolation.sandbox.Limits fields")]:
        assert f" {option} {meaning} " in group, option
    markers = pytester.runpytest_inprocess("-p", "lab.grading.plugin", "--markers",
                                           *quiet).outlines
    for marker in [
            "points(p): the check's maximum score (required on every check)",
            "exercise(n): the exercise the check belongs to (default: the N of the file name "
            "test_ex<N>_*.py)",
            "hidden(flag=True): details shown after the grades are published (Gradescope "
            "visibility after_published); the terminal shows the score only",
            "title(ko=...): the check's title in Korean, shown under --lang ko (the English "
            "title is the docstring's first line)"]:
        assert f"@pytest.mark.{marker}" in markers, marker
