"""lab.grading.similarity: copies are flagged, independent work is not.

Oracles: constructed copies against independently written code. A copy is made from a source
by what a copier does cheaply (similarity_corpus.disguise: every name it chooses renamed, its
functions shuffled, docstrings and comments gone), or is the source itself; it must be flagged
against that source. Honest code is the grader's corpora, written independently of each other
and of the lab (tests/grading/solutions, variants, and the one-mistake files of wrong/ across
exercises); it must not be flagged. Two identical documents share all their code, so each
scores exactly 1 against the other. Code that every student was given (the starter) or that
most of the class shares is not evidence of copying between two of them.
"""

from __future__ import annotations

import ast
import json
import os
import re
import subprocess
import sys
from html.parser import HTMLParser

import pytest
from similarity_corpus import HERE, SOLUTIONS, VARIANTS, WRONG, disguise, lab_module, part

from lab.grading import similarity
from lab.grading.grader import CHECKS_DIR, exercise_functions
from lab.grading.similarity import THRESHOLD, Match, find_copies, starter_code, write_report
from lab.locale import say, use

FUNCTIONS = exercise_functions(CHECKS_DIR)
#: The exercises whose functions the lab's modules define under the graded names.
ROTATIONS = (1, 2)


def names(exercises) -> frozenset[str]:
    return frozenset().union(*(FUNCTIONS[n] for n in exercises))


def solutions(exercises) -> dict[str, str]:
    """The honest solutions' parts for ``exercises`` (those that have them), by file name."""
    wanted = names(exercises)
    found = {p.name: part(p.read_text(encoding="utf-8"), wanted) for p in SOLUTIONS}
    return {k: v for k, v in found.items() if any(f"def {f}(" in v for f in wanted)}


def test_the_lab_pasted_renamed_and_reordered_is_flagged_against_lab_rotations():
    """Oracle: the paste is lab/rotations.py itself, every name it chooses renamed and its
    functions shuffled; the honest solutions beside it were written without the lab."""
    sources = solutions(ROTATIONS)
    sources["paste.py"] = disguise(lab_module("rotations"), keep=names(ROTATIONS), seed=3)
    assert "def rot_x(" in sources["paste.py"] and "def _input_tol(" not in sources["paste.py"]
    matches = find_copies(sources, exercises=ROTATIONS)
    assert matches["paste.py"].partner == "lab:rotations"
    assert matches["paste.py"].flagged and matches["paste.py"].score >= 0.9
    assert not any(m.flagged for k, m in matches.items() if k != "paste.py"), matches


def test_three_identical_copies_flag_each_other_with_score_one():
    """Oracle: identical documents share all their code (score exactly 1, partner one of the
    other two); the independent solutions in the same class are not flagged."""
    sources = solutions((2,))
    copy = sources.pop("lists_math.py")
    sources.update({name: copy for name in ("kim.py", "lee.py", "park.py")})
    matches = find_copies(sources, exercises=(2,))
    for name in ("kim.py", "lee.py", "park.py"):
        assert matches[name] == Match(score=pytest.approx(1.0), partner=matches[name].partner,
                                      flagged=True)
        assert matches[name].partner in {"kim.py", "lee.py", "park.py"} - {name}
    assert not any(matches[k].flagged for k in sources if k.endswith("math.py") or
                   k in ("solution.py", "float32.py"))


@pytest.mark.parametrize("exercise", sorted(FUNCTIONS))
def test_a_renamed_and_reordered_classmate_is_flagged_and_the_rest_are_not(exercise):
    """Oracle: the copy is solution.py's part for the exercise with its names renamed and its
    functions shuffled (a consistent renaming leaves the tokens as they were: score 1); the
    other solutions are independent of both."""
    sources = solutions((exercise,))
    original = next(iter(sources))  # the first solution that has this exercise
    sources["copy.py"] = disguise(sources[original], keep=names((exercise,)), seed=exercise)
    matches = find_copies(sources, exercises=(exercise,))
    assert matches["copy.py"] == Match(pytest.approx(1.0), original, True)
    assert matches[original].flagged and matches[original].partner == "copy.py"
    honest = [k for k in sources if k not in ("copy.py", original)]
    assert not any(matches[k].flagged for k in honest), matches


@pytest.mark.timeout(120)
def test_the_honest_corpora_are_not_flagged_whole_or_exercise_by_exercise():
    """Oracle: tests/grading/solutions (three styles, and ex78.py) and variants are written
    independently of each other and of the lab; whole files as graded, each exercise's part
    as a class run of that exercise compares them, and each part in the exercise's notebook
    (its released starter code around it)."""
    whole = {p.name: p.read_text(encoding="utf-8") for p in SOLUTIONS + VARIANTS}
    runs = [(whole, tuple(sorted(FUNCTIONS)))]
    runs += [(solutions((n,)), (n,)) for n in sorted(FUNCTIONS)]
    # and as handed in: each part inside the exercise's released notebook code
    for n, given in starter_code(tuple(sorted(FUNCTIONS))).items():
        runs.append(({k: given + "\n" + v for k, v in solutions((n,)).items()}, (n,)))
    assert len(runs) > 1 + len(FUNCTIONS)
    for sources, exercises in runs:
        matches = find_copies(sources, exercises=exercises)
        flagged = {k: m for k, m in matches.items() if m.flagged}
        assert not flagged, (exercises, flagged)
        assert all(0.0 <= m.score < THRESHOLD for m in matches.values())


def _exercise_of(path) -> int:
    defined = {n.name for n in ast.parse(path.read_text(encoding="utf-8")).body
               if isinstance(n, ast.FunctionDef)}
    return min(n for n, graded in FUNCTIONS.items() if graded & defined)


def test_one_mistake_files_of_different_exercises_do_not_flag_each_other():
    """Oracle: the files of wrong/ for different exercises implement different functions, each
    written on its own; a class holds one file of each exercise at a time. (Files of the same
    function are one mistake apart by construction, copies of one another: not asserted.)"""
    by_exercise: dict[int, list] = {}
    for path in WRONG:
        by_exercise.setdefault(_exercise_of(path), []).append(path)
    assert len(by_exercise) >= 4
    for round_ in range(max(map(len, by_exercise.values()))):
        sources = {files[round_ % len(files)].name: files[round_ % len(files)].read_text(
            encoding="utf-8") for files in by_exercise.values()}
        matches = find_copies(sources, exercises=tuple(sorted(FUNCTIONS)))
        assert not any(m.flagged for m in matches.values()), (round_, matches)


def test_starter_code_is_left_out():
    """Oracle: code every student received is shared by construction, not copied. Two
    independent solutions that both carry the same given helper (a whole lab module) share
    mostly that helper: flagged when nothing is left out, not when it is the starter."""
    given = lab_module("transforms")
    sources = {k: given + "\n" + v for k, v in solutions((1,)).items()}
    without = find_copies(sources, exercises=(1,), starter={})
    assert all(m.flagged for m in without.values())
    matches = find_copies(sources, exercises=(1,), starter={1: given})
    assert matches.keys() == sources.keys()
    assert not any(m.flagged for m in matches.values()), matches


def test_the_starter_is_the_student_release_of_the_exercise_notebook():
    """Oracle: lab.grading.release's student version of ex1: the graded functions are there
    as stubs (NotImplementedError), their solutions are not."""
    released = starter_code((1,))
    assert list(released) == [1]
    tree = ast.parse(released[1])
    stubs = {n.name: n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)
             and n.name in FUNCTIONS[1]}
    assert set(stubs) == FUNCTIONS[1]
    for node in stubs.values():
        raises = [n for n in ast.walk(node) if isinstance(n, ast.Raise)]
        assert raises and "NotImplementedError" in ast.unparse(raises[-1])
        assert not any(isinstance(n, ast.Return) for n in ast.walk(node)), node.name


def test_a_lab_installed_without_its_checkout_compares_without_a_starter(monkeypatch, tmp_path):
    """Oracle: the instructor notebooks are not in the wheel (lab.grading.release says where
    they are); without them there is no starter, and copies are still flagged."""
    from lab.grading import release

    monkeypatch.setattr(release, "EXERCISES_DIR", tmp_path / "not-here")
    assert starter_code((1, 2)) == {}
    sources = solutions((1,))
    sources["twin.py"] = sources["lists_math.py"]
    matches = find_copies(sources, exercises=(1,))
    assert matches["twin.py"].flagged and matches["twin.py"].partner == "lists_math.py"
    assert not matches["solution.py"].flagged


def test_code_most_of_the_class_shares_is_left_out():
    """Oracle: code that every student holds (given out of band, not in the starter: one of
    the lab's modules) is not evidence that any two of them copied. Each student's own code is
    independent of the others': a one-mistake file of each exercise, lists_math.py, and a lab
    module about another thing. Most are flagged when the class's common code counts, none
    when it is left out."""
    given = lab_module("sim")
    own = {}
    for path in WRONG:
        own.setdefault(_exercise_of(path), path)
    sources = {p.name: p.read_text(encoding="utf-8") for p in own.values()}
    sources["lists_math.py"] = (HERE / "solutions" / "lists_math.py").read_text(encoding="utf-8")
    sources["lesson.py"] = lab_module("lesson")
    sources = {k: given + "\n" + v for k, v in sources.items()}
    assert len(sources) >= similarity.COMMON_MIN
    exercises = tuple(sorted(FUNCTIONS))
    matches = find_copies(sources, exercises=exercises, starter={})
    assert not any(m.flagged for m in matches.values()), matches
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(similarity, "COMMON_MIN", len(sources) + 1)  # no common code in this class
        counted = find_copies(sources, exercises=exercises, starter={})
    assert sum(m.flagged for m in counted.values()) > len(sources) // 2, counted


def test_most_of_the_class_pasting_the_lab_is_still_flagged_against_the_lab():
    """Oracle: each paste is lab/rotations.py itself, disguised differently (its own renaming
    and order); the lab's code is not excused as the class's common code, however many hold
    it. The honest solutions beside them stay unflagged."""
    sources = solutions(ROTATIONS)
    for seed in range(similarity.COMMON_MIN + len(sources)):
        sources[f"paste{seed}.py"] = disguise(lab_module("rotations"), keep=names(ROTATIONS),
                                              seed=seed)
    assert len(sources) >= similarity.COMMON_MIN
    matches = find_copies(sources, exercises=ROTATIONS)
    pastes = {k: m for k, m in matches.items() if k.startswith("paste")}
    assert all(m.flagged for m in pastes.values()), pastes
    assert all(m.partner == "lab:rotations" or m.partner.startswith("paste")
               for m in pastes.values()), pastes
    assert not any(m.flagged for k, m in matches.items() if not k.startswith("paste")), matches


def test_scores_do_not_depend_on_the_process():
    """Oracle: the same class in another process, with another hash seed (Python's str hash
    is salted per process), gets the same scores as in this one."""
    code = ("import json, sys; sys.path.insert(0, sys.argv[1]); "
            "from similarity_corpus import SOLUTIONS; "
            "from lab.grading.similarity import find_copies; "
            "m = find_copies({p.name: p.read_text() for p in SOLUTIONS}, exercises=[1, 2], "
            "starter={}); print(json.dumps([hash('seed'), {k: v.score for k, v in m.items()}]))")
    seed = "2" if os.environ.get("PYTHONHASHSEED") == "1" else "1"
    out = subprocess.run([sys.executable, "-c", code, str(HERE)], check=True, text=True,
                         env={**os.environ, "PYTHONHASHSEED": seed}, capture_output=True,
                         timeout=120).stdout
    child_hash, child = json.loads(out)
    here = find_copies({p.name: p.read_text() for p in SOLUTIONS}, exercises=[1, 2], starter={})
    assert child_hash != hash("seed")  # the two processes do salt differently
    assert child == {k: v.score for k, v in here.items()} and any(child.values())


@pytest.mark.parametrize(("kwargs", "named"), [
    ({"sources": ["rot_x"], "exercises": (1,)}, "sources"),
    ({"sources": {"a.py": 3}, "exercises": (1,)}, "sources"),
    ({"sources": {"lab:rotations": ""}, "exercises": (1,)}, "lab:"),
    ({"sources": {"a.py": ""}, "exercises": ("1",)}, "exercises"),
    ({"sources": {"a.py": ""}, "exercises": 1}, "exercises"),
    ({"sources": {"a.py": ""}, "exercises": (1,), "starter": ["x"]}, "starter"),
])
def test_bad_input_is_a_value_error_naming_the_argument(kwargs, named):
    """Oracle: the brief's rule for bad input (a ValueError naming the argument)."""
    sources = kwargs.pop("sources")
    with pytest.raises(ValueError, match=re.escape(named)):
        find_copies(sources, **kwargs)


def test_code_that_does_not_parse_and_empty_code_are_compared_without_error():
    """Oracle: identical text shares everything even when it is not Python; an empty
    submission shares nothing (score 0, no partner)."""
    broken = "".join(f"def rot_{axis}(a:\n    return [[1, 0, 0], [0, cos(a), -sin(a)], "
                     f"[0, sin(a), cos(a)]]\n" for axis in "xyz")
    matches = find_copies({"a.py": broken, "b.py": broken, "empty.py": ""}, exercises=(1,),
                          starter={})
    assert matches["a.py"].partner == "b.py" and matches["a.py"].flagged
    assert matches["empty.py"] == Match(0.0, None, False)


class _Page(HTMLParser):
    """The report's marked text per column, its headings, and every attribute value."""

    def __init__(self):
        super().__init__()
        self.marks: list[str] = []
        self.headings: list[str] = []
        self.attributes: list[str] = []
        self.tags: set[str] = set()
        self._in: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.add(tag)
        self.attributes += [v or "" for _, v in attrs]
        self._in.append(tag)
        if tag in ("mark", "h1", "h2"):
            (self.marks if tag == "mark" else self.headings).append("")

    def handle_endtag(self, tag):
        if self._in and self._in[-1] == tag:
            self._in.pop()

    def handle_data(self, data):
        if self._in and self._in[-1] == "mark":
            self.marks[-1] += data
        elif self._in and self._in[-1] in ("h1", "h2"):
            self.headings[-1] += data


@pytest.mark.timeout(60)
def test_the_report_is_self_contained_and_highlights_the_shared_code(tmp_path):
    """Oracle: the paste shares lab/rotations.py's code (its rot_x body is highlighted on both
    sides); an HTML page that names no URL, script, stylesheet file or image loads offline;
    the headings are the locale's (Korean by default); a hostile file name is shown as text."""
    sources = solutions(ROTATIONS)
    sources["<b>paste</b>.py"] = disguise(lab_module("rotations"), keep=names(ROTATIONS), seed=3)
    matches = find_copies(sources, exercises=ROTATIONS)
    report = tmp_path / "similarity.html"
    write_report(report, sources, matches, exercises=ROTATIONS)
    text = report.read_text(encoding="utf-8")
    page = _Page()
    page.feed(text)
    assert not re.search(r"(?i)https?:|//|url\(|@import", " ".join(page.attributes) + text
                         .split("<style>")[1].split("</style>")[0])
    assert not re.search(r"(?i)https?://", text)
    assert not page.tags & {"script", "link", "img", "iframe", "object", "embed"}
    assert page.headings[0] == say("similarity.title", lang="ko")
    assert "<b>paste</b>" not in text and "&lt;b&gt;paste&lt;/b&gt;.py" in text
    pair = [h for h in page.headings if "paste" in h]
    assert pair and "lab:rotations" in pair[0]
    marked = "".join(page.marks)
    lab_rot_x = ast.unparse(next(n for n in ast.parse(lab_module("rotations")).body
                                 if isinstance(n, ast.FunctionDef) and n.name == "rot_x").body[-1])
    assert lab_rot_x.split("(", 1)[1][:30] in marked  # the lab's rot_x body, on its side
    assert marked.count("numpy") + marked.count("np.") >= 20


def test_the_report_speaks_english_when_asked_and_says_when_nothing_is_flagged(tmp_path):
    """Oracle: the locale's English catalog; the honest solutions are not flagged."""
    sources = solutions((3,))
    matches = find_copies(sources, exercises=(3,))
    report = tmp_path / "similarity.html"
    with use("en"):
        write_report(report, sources, matches, exercises=(3,))
        expected = [say("similarity.title"), say("similarity.none", threshold=THRESHOLD)]
    text = report.read_text(encoding="utf-8")
    assert all(line in text for line in expected)
    assert "<mark>" not in text


def test_the_kept_names_follow_the_checks_in_use(tmp_path, monkeypatch):
    """Oracle: the graded names are what the checks in use call (lab.grading.grader
    .exercise_functions of CHECKS_DIR at the time), so a process that graded with other checks
    before (an instructor's own folder, a test's) keeps the lab's names afterwards."""
    from lab.grading import grader

    (tmp_path / "test_ex1_fake.py").write_text(
        "import pytest\n\n@pytest.mark.points(1)\ndef test_double(student):\n"
        "    student.call('double', 1.0)\n", encoding="utf-8")
    with monkeypatch.context() as mp:
        mp.setattr(grader, "CHECKS_DIR", tmp_path)
        assert similarity.graded_names((1,)) == {"double"}
    assert similarity.graded_names((1,)) == FUNCTIONS[1] and "rot_x" in FUNCTIONS[1]
