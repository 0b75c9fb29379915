"""The grader's language: Korean feedback by default, English with ``--lang en``.

Oracles:

- the message catalogs themselves (``lab/locale/{ko,en}/``): every key the grading modules ask
  for exists in both languages with the same fields; a message is recognised in a report by
  its template (its fields as wildcards), so "the Korean report names the same mistake as the
  English one" means: the Korean feedback holds the Korean template of the very key whose
  English template the English feedback holds;
- (the wrong corpus in both languages is in ``test_checks.py``, which grades it in English
  anyway: :func:`test_checks.test_the_wrong_corpus_is_told_its_mistake_in_korean_too`);
- the reference solution (``solutions/solution.py``), which scores full marks, put in a
  notebook with the self-check imports a student's notebook has (``import lab``, ``from
  lab.rotations import rot_x``): still full marks, the imports reported once;
- terminal widths from ``unicodedata.east_asian_width`` (W and F are two cells), computed here
  independently of the report's own helper.
"""

from __future__ import annotations

import ast
import json
import os
import re
import string
import subprocess
import sys
import unicodedata
from pathlib import Path

import pytest

from lab.grading import report
from lab.grading.grader import CHECKS_DIR, CheckResult, GradeResult, grade
from lab.grading.source import load_submission
from lab.locale import ENV, catalog, use

HERE = Path(__file__).resolve().parent
SOLUTION = HERE / "solutions" / "solution.py"
WRONG = sorted((HERE / "wrong").glob("*.py"))
GRADING = Path(report.__file__).resolve().parent
#: The files whose student-facing text this helper owns (their message keys are checked).
SOURCES = [GRADING / n for n in ("report.py", "plugin.py", "grader.py", "gradescope.py",
                                 "source.py")] + [
    CHECKS_DIR / n for n in ("answers.py", "test_ex1_rotations.py", "test_ex3_homogeneous.py",
                             "test_ex4_dh.py", "test_ex5_rrr.py",
                             "test_ex6_frame_assignment.py")]
HANGUL = re.compile(r"[\uac00-\ud7a3]")


def _width(text: str) -> int:
    """Terminal cells: 2 for East Asian Wide/Fullwidth, 0 for combining marks, else 1."""
    return sum(0 if unicodedata.combining(c) else
               2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)


def _fields(template: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(template) if name}


# ---------------------------------------------------------------------------- the catalogs


def _keys_asked_for() -> set[str]:
    """The message keys of the "report" and "checks" areas that the files in SOURCES name,
    literally or as the f-string prefixes they expand (listed below)."""
    keys = set()
    for path in SOURCES:
        keys.update(re.findall(r"""["']((?:report|checks)\.[\w.\-]*[\w])["']""",
                               path.read_text(encoding="utf-8")))
    return keys


def test_every_key_asked_for_exists_in_both_languages_with_the_same_fields():
    """Oracle: the catalogs. Both languages have the same keys of the areas "report" and
    "checks", the same {fields} per key, and every key the grading modules name is there (the
    keys built in f-strings too: ``report.could_not_{stage}``, ``checks.ex1.matrix.{key}``)."""
    en, ko = catalog("en"), catalog("ko")
    mine = {k for k in en if k.startswith(("report.", "checks."))}
    assert mine == {k for k in ko if k.startswith(("report.", "checks."))}
    for key in mine:
        assert _fields(en[key]) == _fields(ko[key]), key
        assert HANGUL.search(ko[key]) or not re.search(r"[A-Za-z]{4}", en[key]) or \
            ko[key] == en[key], f"{key}: the Korean message has no Hangul"
    built = {f"report.could_not_{stage}" for stage in ("start", "finish")} | {
        f"checks.ex1.matrix.{k}" for k in (
            "identity", "site", "half_turn", "off_1e-12", "scaled", "reflection", "minus",
            "bumped", "shear", "zero", "off_1e-4", "cyclic", "swap")}
    missing = (_keys_asked_for() | built) - mine
    assert not missing, missing


def _check_functions(path: Path) -> list[ast.FunctionDef]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name.startswith("test_")]


def _title(node: ast.FunctionDef) -> str | None:
    for dec in node.decorator_list:
        if (isinstance(dec, ast.Call) and isinstance(dec.func, ast.Attribute)
                and dec.func.attr == "title"):
            assert not dec.args and [k.arg for k in dec.keywords] == ["ko"], node.name
            return ast.literal_eval(dec.keywords[0].value)
    return None


@pytest.mark.parametrize("path", sorted(CHECKS_DIR.glob("test_ex*.py")), ids=lambda p: p.stem)
def test_every_check_has_a_one_line_korean_title(path):
    """Oracle: the marker's form (G_STATUS: ``@pytest.mark.title(ko="…")``, one keyword, one
    line with Hangul), read off the check files' syntax; titles are distinct."""
    titles = {}
    for node in _check_functions(path):
        title = _title(node)
        assert title is not None, f"{path.name}::{node.name} has no @pytest.mark.title(ko=…)"
        assert HANGUL.search(title) and "\n" not in title and len(title) <= 80, node.name
        titles[node.name] = title
    assert len(set(titles.values())) == len(titles), "two checks share a Korean title"


# ---------------------------------------------------------------------------- self-check imports


def _notebook(folder: Path, cells: list[str]) -> Path:
    nb = {"cells": [
        {"cell_type": "markdown", "metadata": {}, "source": src[3:]} if src.startswith("md:") else
        {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
         "source": src} for src in cells],
        "metadata": {}, "nbformat": 4, "nbformat_minor": 5}
    path = folder / "student.ipynb"
    path.write_text(json.dumps(nb, ensure_ascii=False), encoding="utf-8")
    return path


SELF_CHECK = "import numpy as np\nimport lab\nfrom lab.rotations import rot_x\n"


def test_self_check_imports_are_left_out_and_reported_once(tmp_path):
    """Oracle: the reference solution scores full marks; with the notebook's self-check imports
    at the top level (cell 2: ``import lab``, ``from lab.rotations import rot_x``) it still does,
    and the Korean report names both lines, by cell and line, once, with the reason."""
    path = _notebook(tmp_path, ["md:# 연습", SELF_CHECK, SOLUTION.read_text(encoding="utf-8"),
                                "import mujoco\nimport matplotlib.pyplot as plt\n"
                                "import ipywidgets\nfrom IPython.display import display"])
    sub = load_submission(path)
    assert "import lab" not in sub.source and "from lab" not in sub.source
    assert "import numpy as np" in sub.source
    with use("ko"):
        result = grade(path, exercises=[1, 3], lang="ko")
    assert result.full_marks, result.format()
    text = result.format()
    lines = ["셀 2, 2행: import lab", "셀 2, 3행: from lab.rotations import rot_x",
             "셀 4, 1행: import mujoco", "셀 4, 2행: import matplotlib.pyplot as plt",
             "셀 4, 3행: import ipywidgets", "셀 4, 4행: from IPython.display import display"]
    for line in lines:
        assert text.count(line) == 1, text
    assert text.count("자가 점검용 import는 채점에서 제외됩니다") == 1, text
    assert "채점기가 실행하지 않은 부분" not in text  # nothing else was dropped
    summary = result.to_gradescope()["output"]
    assert all(line in summary for line in lines)
    with use("en"):
        assert load_submission(path).excluded[:2] == (
            "cell 2, line 2: import lab", "cell 2, line 3: from lab.rotations import rot_x")
        assert "self-checks" in report.say("report.excluded_head")


def test_a_function_that_uses_lab_fails_alone_and_is_told_why(tmp_path):
    """Oracle: the reference solution, with rot_x replaced by one that calls lab's rot_x (the
    lab is not in the student runtime): rot_x's check scores 0 and its feedback says lab is not
    there when grading; rot_y's and rot_z's checks keep full marks."""
    uses_lab = ("\n\ndef rot_x(alpha):\n    return lab.rotations.rot_x(alpha)\n")
    path = _notebook(tmp_path, [SELF_CHECK, SOLUTION.read_text(encoding="utf-8") + uses_lab])
    result = grade(path, exercises=[1], include_hidden=False, lang="ko")
    by_name = {c.name: c for c in result.checks}
    rot_x_check = next(c for n, c in by_name.items() if n.startswith("rot_x"))
    assert rot_x_check.score == 0
    assert "NameError" in rot_x_check.output and "채점 환경에는 lab이(가) 없습니다" in \
        rot_x_check.output
    for n, c in by_name.items():
        if n.startswith(("rot_y", "rot_z")):
            assert c.score == c.points, c.output


# ---------------------------------------------------------------------------- the command line


def _cli(*args: str, lang: str | None) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != ENV}
    if lang is not None:
        env[ENV] = lang
    return subprocess.run([sys.executable, "-m", "lab", "grade", *args], capture_output=True,
                          text=True, env=env, timeout=600)


def test_the_command_line_speaks_korean_by_default_and_english_when_asked(tmp_path):
    """Oracle: the catalogs' texts and the checks' two titles (``title(ko=…)`` and the
    docstring): no option and no $LAB_LANG gives Korean; ``--lang en`` English (over
    ``$LAB_LANG``); ``--lang ko`` Korean even with ``LAB_LANG=en``."""
    wrong = tmp_path / "wrong.py"
    wrong.write_text(SOLUTION.read_text(encoding="utf-8").replace("[0.0, c, -s]",
                                                                 "[0.0, c, s]"))
    if wrong.read_text() == SOLUTION.read_text():
        pytest.fail("the reference's rot_x row changed: update the replacement")
    korean = _cli(str(wrong), "--exercise", "1", lang=None)
    assert korean.returncode == 1, korean.stderr
    assert "총점: " in korean.stdout and "rot_x(α)가 MuJoCo의 x축 힌지와 일치한다" in korean.stdout
    assert "기댓값:" in korean.stdout and "Expected:" not in korean.stdout
    english = _cli(str(wrong), "--exercise", "1", "--lang", "en", lang="ko")
    assert english.returncode == 1, english.stderr
    assert "Total: " in english.stdout and "rot_x(α) equals MuJoCo's hinge about x" in \
        english.stdout and "총점" not in english.stdout
    again = _cli(str(wrong), "--exercise", "1", "--lang", "ko", lang="en")
    assert "총점: " in again.stdout


def test_a_bad_language_is_refused_with_exit_2(tmp_path):
    """Oracle: the languages there are (ko, en): anything else exits 2 and names both."""
    proc = _cli(str(SOLUTION), "--lang", "xx", lang=None)
    assert proc.returncode == 2 and "--lang" in proc.stderr and "'xx'" in proc.stderr
    assert "ko" in proc.stderr and "en" in proc.stderr and not proc.stdout
    proc = _cli(str(SOLUTION), lang="xx")
    assert proc.returncode == 2 and "LAB_LANG" in proc.stderr and "'xx'" in proc.stderr


# ---------------------------------------------------------------------------- the layout


def _result(names: list[str], lang: str) -> GradeResult:
    checks = [CheckResult(name=n, exercise=1, points=p, score=s, status="passed" if s == p
                          else "failed", visibility=report.VISIBLE, output="")
              for n, p, s in zip(names, (2, 10, 1.5), (2, 3.25, 0), strict=False)]
    return GradeResult(submission=Path("학생.py"), checks=checks, lang=lang)


@pytest.mark.parametrize("lang", ["ko", "en"])
def test_titles_and_points_line_up_in_a_terminal(lang):
    """Oracle: East Asian widths (Hangul two cells each): the score column of every check line
    ends (its "/") in the same terminal column, whatever mix of Hangul and Latin the titles
    have."""
    names = ["rot_x(α)가 MuJoCo의 x축 힌지와 일치한다", "짧은 제목", "a Latin title only"]
    text = _result(names, lang).format()
    rows = [line for line in text.splitlines() if line.startswith(("  ✓", "  ✗"))]
    assert len(rows) == 3
    assert len({_width(row[:row.rindex("/")]) for row in rows}) == 1, "\n".join(rows)


def test_expected_and_received_values_line_up_under_korean_labels():
    """Oracle: East Asian widths: in a failed case the values after 입력:, 기댓값: and 받은 값:
    (5, 7 and 8 terminal cells, padded to one width) and the later rows of a matrix start in
    one terminal column."""
    from lab.grading.plugin import Cases

    with use("ko"):
        cases = Cases()
        cases.check(False, input="rot_z(1.5708)", expected=[[0.0, -1.0], [1.0, 0.0]],
                    got=[[0.0, 1.0], [-1.0, 0.0]], func="rot_z")
        cases.check(True, input="rot_z(0)", expected=[[1.0, 0.0], [0.0, 1.0]],
                    got=[[1.0, 0.0], [0.0, 1.0]], func="rot_z")
        text = cases.feedback()
    lines = text.splitlines()[1:6]
    assert [lines[k].split()[0] for k in (0, 1, 3)] == ["입력:", "기댓값:", "받은"], text
    # where each value starts: the input's text, a matrix's first "[[", a later row's " ["
    starts = {_width(lines[0][:lines[0].index("rot_z")])}
    for line in lines[1:]:
        at = line.index("[[") if "[[" in line else line.index("[") - 1
        starts.add(_width(line[:at]))
    assert len(starts) == 1, text


# ---------------------------------------------------------------------------- the sandbox's words


def _sample(template: str) -> dict[str, str]:
    return {name: "7" if name in ("count", "seconds", "mb", "gb") else f"<{name}>"
            for name in _fields(template)}


def test_every_sandbox_message_is_put_in_the_language_in_use():
    """Oracle: the catalogs and the sandbox's own source. Each English message the plugin
    recognises (its English template, filled with sample fields) comes out as the Korean
    message of the same key with the same fields; the English phrase really is what
    lab/grading/isolation/sandbox.py or worker.py says (its first literal words are in their
    source); an
    unknown message is shown as it is."""
    from lab.grading.plugin import _SANDBOX, _sandbox_text

    sandbox = "".join((GRADING / "isolation" / n).read_text(encoding="utf-8")
                      for n in ("sandbox.py", "worker.py"))
    sandbox = re.sub(r'"\s*\n\s*f?"', "", sandbox)  # implicitly joined string literals
    en, ko = catalog("en"), catalog("ko")
    for _, key in _SANDBOX:
        fields = _sample(en[key])
        with use("ko"):
            assert _sandbox_text(en[key].format(**fields)) == ko[key].format(**fields), key
        with use("en"):
            assert _sandbox_text(en[key].format(**fields)) == en[key].format(**fields), key
        words = max((lit for lit, _, _, _ in string.Formatter().parse(en[key])), key=len)
        assert words.strip(" ().;:") in sandbox, f"{key}: {words!r} is not the sandbox's"
    with use("ko"):
        nested = _sandbox_text("importing the submission failed: SystemExit: 3 (the code called "
                               "sys.exit)")
        assert nested == ko["report.import_failed"].format(
            inner=ko["report.sys_exit"].format(value="3"))
        assert _sandbox_text("ValueError: bad angle") == "ValueError: bad angle"


# ---------------------------------------------------------------------------- the title marker

TITLED = '''
import pytest


@pytest.mark.title(ko="double이 두 배를 돌려준다")
@pytest.mark.points(1)
def test_double(student, cases):
    """double doubles."""
    cases.check(bool(student.call("double", 2.0) == 4.0), input="double(2)")


@pytest.mark.points(1)
def test_plain(student):
    """A check without a Korean title."""
'''


def test_the_title_marker_picks_the_check_name_by_language(tmp_path):
    """Oracle: the marker's definition: under ko a check's name is its ``title(ko=…)``, under
    en its docstring's first line; a check without the marker keeps the docstring in both; a
    malformed marker (not one ko= line) makes the checks ungradable, naming the check."""
    from lab.grading.grader import ChecksError

    checks = tmp_path / "checks"
    checks.mkdir()
    (checks / "test_ex1_titled.py").write_text(TITLED, encoding="utf-8")
    sub = tmp_path / "student.py"
    sub.write_text("def double(x):\n    return 2 * x\n")
    names = {lang: [c.name for c in grade(sub, checks_dir=checks, lang=lang).checks]
             for lang in ("ko", "en")}
    assert names == {"ko": ["double이 두 배를 돌려준다", "A check without a Korean title"],
                     "en": ["double doubles", "A check without a Korean title"]}
    (checks / "test_ex1_titled.py").write_text(
        TITLED.replace('title(ko="double이 두 배를 돌려준다")', 'title("두 배")'),
        encoding="utf-8")
    with pytest.raises(ChecksError, match=r"test_double: @pytest.mark.title needs one line"):
        grade(sub, checks_dir=checks, lang="ko")
