"""lab.grading.feedback: the per-student HTML pages of ``--feedback DIR`` (issue 17, item 3).

Oracles: the terminal report of the same result (lab.grading.report.format_report: every line
of a lost check's feedback is on the page, in the same words), html.parser reading the page
(well-formed, no script, nothing fetched from outside), and results built here holding
markup in every student-controlled text (it must arrive escaped).
"""

from __future__ import annotations

from html import unescape
from html.parser import HTMLParser
from pathlib import Path

import pytest
from classrun_corpus import mixed_class  # noqa: F401 (a fixture)

from lab import locale
from lab.grading.feedback import feedback_html
from lab.grading.gradebook import ClassRow
from lab.grading.grader import CheckResult, GradeResult

pytestmark = pytest.mark.timeout(300)


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.tags: list[str] = []
        self.sources: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs) -> None:
        self.tags.append(tag)
        self.sources += [v for k, v in attrs if k in ("src", "href") and v]

    def handle_data(self, data) -> None:
        self.text.append(data)


def parse(html: str) -> _Page:
    page = _Page()
    page.feed(html)
    page.close()
    return page


def test_a_page_holds_the_terminal_reports_findings(mixed_class):  # noqa: F811
    """Oracle: format_report of the same result: each line of a lost visible check's feedback
    (the input, the expected and the received value, the likely mistake) is on bob's page;
    the page is Korean, offline (no script, no outside source)."""
    bob = next(row for row in mixed_class.rows if row.name == "bob")
    html = (mixed_class.feedback / "bob.html").read_text(encoding="utf-8")
    page = parse(html)
    assert "script" not in page.tags and page.sources == []
    assert '<html lang="ko">' in html
    text = unescape("".join(page.text))
    with locale.use("ko"):
        terminal = bob.result.format()
    lost = [c for c in bob.result.checks if not c.passed and not c.hidden]
    assert lost, "bob's transposed rot_z loses points"
    finding_lines = [line.strip() for c in lost for line in c.output.splitlines() if line.strip()]
    for line in finding_lines:
        assert line in terminal and line in text, line
    for word in ("기댓값:", "받은 값:", "추정되는 실수:", "전치"):
        assert word in text


def test_missing_and_untouched_students_get_one_sentence(mixed_class):  # noqa: F811
    """Oracle: the class written by classrun_corpus: erin handed nothing in, frank's functions
    are the release's stubs; each page says so in one sentence, with no check table."""
    erin = parse((mixed_class.feedback / "erin.html").read_text(encoding="utf-8"))
    frank = parse((mixed_class.feedback / "frank.html").read_text(encoding="utf-8"))
    assert "제출물이 없어" in "".join(erin.text) and "table" not in erin.tags
    text = "".join(frank.text)
    assert "아직 작성한 함수가 없습니다" in text and "rot_x()" in text and "table" not in frank.tags


def test_student_text_is_escaped():
    """Oracle: the markup written here into the file name, a check's name and its feedback:
    on the page it is text (escaped), never an element."""
    evil = "<script>alert(1)</script><img src=x onerror=alert(2)>"
    result = GradeResult(submission=Path(f"{evil}.py"), checks=[CheckResult(
        name=f"check {evil}", exercise=1, points=2.0, score=0.0, status="failed",
        visibility="visible", output=f"got {evil}")], source="def rot_x(a):\n    return a\n")
    with locale.use("ko"):
        html = feedback_html(ClassRow(evil, result))
    page = parse(html)
    assert "script" not in page.tags and "img" not in page.tags and page.sources == []
    assert html.count("&lt;script&gt;") >= 3
