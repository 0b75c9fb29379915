"""The class report (``--report class.html``): what the class got right, and what to re-teach.

One self-contained HTML page (no script, no external file; the figure is an embedded PNG):

- the students by status and the score distribution (:func:`score_figure`, a matplotlib
  histogram of the graded students' totals, one bin per point up to 20 points);
- each check's pass rate over the graded students (:func:`pass_rates`);
- the class's mistakes counted from the grader's own diagnoses (:func:`mistake_counts`): each
  failed check's "likely mistake" line (:func:`lab.grading.diagnose.diagnose`, as the student's
  feedback states it), by function and finding: "rot_z: 40명 중 8명 — 행렬이 기대한 행렬의
  전치입니다".

In the language in use (Korean unless ``--lang en``); matplotlib is imported only here.
"""

from __future__ import annotations

import base64
import io
import math
import re
from collections.abc import Sequence
from html import escape

from lab.locale import say

__all__ = ["class_report_html", "mistake_counts", "pass_rates", "score_bins", "score_figure",
           "write_class_report"]


def _graded(rows) -> list:
    return [row for row in rows if row.result is not None and not row.result.error]


def score_bins(top: float) -> list[float]:
    """The histogram's bin edges for scores out of ``top``: one per point up to 20 points,
    else 20 equal bins; the last bin holds full marks."""
    n = max(1, math.ceil(top)) if top <= 20 else 20
    return [top * k / n for k in range(n + 1)]


def score_figure(rows, exercises: Sequence[int]):
    """The score distribution of the graded ``rows`` as a matplotlib Figure (Agg; one Axes, one
    bar per bin of :func:`score_bins`)."""
    from matplotlib.figure import Figure

    from lab.fonts import fit_fonts, use_korean_font
    from lab.grading.report import format_points

    use_korean_font()
    graded = [row.result for row in _graded(rows)]
    top = max((r.max_score for r in graded), default=0.0) or 1.0
    fig = Figure(figsize=(6.4, 3.2), dpi=100, layout="constrained")
    ax = fig.add_subplot()
    ax.hist([r.score for r in graded], bins=score_bins(top), color="#3a6fb0",
            edgecolor="white")
    ax.set_xlabel(say("classrun.report_axis_score", top=format_points(top)))
    ax.set_ylabel(say("classrun.report_axis_students"))
    ax.yaxis.get_major_locator().set_params(integer=True)
    fit_fonts(fig)
    return fig


def _png(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return base64.b64encode(buf.getvalue()).decode("ascii")


def pass_rates(rows) -> list[tuple[int, str, int, int]]:
    """(exercise, check, students who passed it, students graded on it) for each check, in the
    order the checks ran."""
    seen: dict[tuple[int, str], list[int]] = {}
    for row in _graded(rows):
        for c in row.result.checks:
            slot = seen.setdefault((c.exercise, c.name), [0, 0])
            slot[0] += c.passed
            slot[1] += 1
    return [(ex, name, passed, total) for (ex, name), (passed, total) in seen.items()]


def _prefixes(key: str) -> tuple[str, ...]:
    """The line's start in every language (a report in English of feedback in Korean too)."""
    from lab.locale import LANGS

    return tuple(say(key, lang=lang, mistake="", frame="").strip() for lang in LANGS)


_CALL = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)\(")


def _findings(output: str) -> list[tuple[str, str]]:
    """(function, finding) of each "likely mistake" line of one check's feedback: the function
    of the input line before it, the finding's first clause."""
    mistakes, givens = _prefixes("report.mistake"), _prefixes("report.input")
    func, out = "", []
    for line in output.splitlines():
        text = line.strip()
        given = next((p for p in givens if text.startswith(p)), None)
        mistake = next((p for p in mistakes if text.startswith(p)), None)
        if given is not None:
            m = _CALL.search(text[len(given):])
            func = m.group(1) if m else func
        elif mistake is not None:
            finding = text[len(mistake):].strip()
            out.append((func, finding.split(": ", 1)[0].rstrip(".")))
    return out


def mistake_counts(rows) -> list[tuple[str, str, int, int]]:
    """(function, finding, students with it, students graded) of every diagnosed mistake,
    most frequent first; a student counts once per (function, finding)."""
    graded = _graded(rows)
    who: dict[tuple[str, str], set[str]] = {}
    for row in graded:
        for c in row.result.checks:
            if not c.passed:
                for func, finding in _findings(c.output):
                    who.setdefault((func or c.name, finding), set()).add(row.name)
    ranked = sorted(who.items(), key=lambda kv: (-len(kv[1]), kv[0]))
    return [(func, finding, len(names), len(graded)) for (func, finding), names in ranked]


def class_report_html(rows, exercises: Sequence[int]) -> str:
    """The class report (see the module doc) as HTML text."""
    import statistics

    from lab.grading import gradebook
    from lab.grading.feedback import page
    from lab.grading.report import format_points, safe_text

    graded = [row.result for row in _graded(rows)]
    scores = [r.score for r in graded]
    top = max((r.max_score for r in graded), default=0.0)
    line = say("classrun.report_summary", count=len(rows), graded=len(graded),
               mean=format_points(statistics.fmean(scores)) if scores else "-",
               top=format_points(top),
               median=format_points(statistics.median(scores)) if scores else "-")
    body = [f"<p>{escape(line)}</p>"]
    codes = [gradebook.status_code(row) for row in rows]
    body.append(f"<h2>{escape(say('classrun.report_statuses'))}</h2><ul>"
                + "".join(f"<li>{escape(say(f'classrun.status.{code}'))}: {codes.count(code)}</li>"
                          for code in gradebook.STATUSES if codes.count(code)) + "</ul>")
    body.append(f"<h2>{escape(say('classrun.report_distribution'))}</h2>")
    body.append(f'<img id="distribution" alt="{escape(say("classrun.report_distribution"))}" '
                f'src="data:image/png;base64,{_png(score_figure(rows, exercises))}">')
    body.append(f"<h2>{escape(say('classrun.report_checks'))}</h2><table><tr>"
                f"<th>{escape(say('classrun.report_check'))}</th>"
                f"<th>{escape(say('classrun.report_passed'))}</th>"
                f"<th>{escape(say('classrun.report_rate'))}</th></tr>")
    for _ex, name, passed, total in pass_rates(rows):
        body.append(f"<tr><td>{escape(safe_text(name))}</td><td>{passed}/{total}</td>"
                    f"<td>{100 * passed / total:.0f}%</td></tr>")
    body.append("</table>")
    body.append(f"<h2>{escape(say('classrun.report_mistakes'))}</h2>")
    mistakes = mistake_counts(rows)
    if mistakes:
        items = [say("classrun.report_mistake", func=safe_text(func), count=count, total=total,
                     mistake=safe_text(finding, 300))
                 for func, finding, count, total in mistakes]
        body.append("<ul>" + "".join(f"<li>{escape(item)}</li>" for item in items) + "</ul>")
    else:
        body.append(f"<p>{escape(say('classrun.report_no_mistakes'))}</p>")
    title = say("classrun.report_title", exercises=", ".join(map(str, exercises)))
    return page(title, "\n".join(body))


def write_class_report(path, rows, exercises: Sequence[int]) -> None:
    """Write :func:`class_report_html` to ``path`` atomically."""
    from lab.grading.report import write_text_atomic

    write_text_atomic(class_report_html(rows, exercises), path)
