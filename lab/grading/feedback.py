"""A student's feedback to hand back: one self-contained HTML page (``--feedback DIR``).

The page holds the terminal report's findings (:func:`lab.grading.report.format_report`), laid
out for reading: the score, which exercises were graded and why (and a flag when the file looks
like another exercise's), the cells that do not parse, then each exercise's checks, ✓ or ✗ with
their points and, for a visible check that lost points, its feedback as the terminal shows it
(the input, the expected and the received value, the first wrong frame, the likely mistake);
a hidden check shows its score only. An untouched notebook gets the one-line report.

Offline: no script, no external file (the style is inline). Every text that comes from the
student (the file name, their output quoted in the feedback) goes through
:func:`lab.grading.report.safe_text` and then :func:`html.escape`.
"""

from __future__ import annotations

from html import escape

from lab.locale import current, say

__all__ = ["feedback_html", "one_line_report", "page"]

_STYLE = """
body { font-family: "Noto Sans KR", "Malgun Gothic", "Apple SD Gothic Neo", sans-serif;
       max-width: 60rem; margin: 2rem auto; padding: 0 1rem; color: #1b1b1b; line-height: 1.5; }
h1 { font-size: 1.4rem; } h2 { font-size: 1.15rem; margin-top: 1.6rem; }
table { border-collapse: collapse; width: 100%; }
th, td { border-bottom: 1px solid #ddd; padding: .35rem .5rem; text-align: left;
         vertical-align: top; }
td.pts { text-align: right; white-space: nowrap; }
.ok { color: #17703a; } .bad { color: #b3261e; }
pre { background: #f6f6f6; padding: .6rem; overflow-x: auto; white-space: pre-wrap;
      margin: .3rem 0 0 0; font-size: .9rem; }
.note { background: #fff6d6; padding: .5rem .7rem; border-left: 4px solid #e2b400; }
img { max-width: 100%; }
"""


def page(title: str, body: str, lang: str | None = None) -> str:
    """A self-contained HTML page (``title`` escaped here; ``body`` is HTML already)."""
    return (f'<!DOCTYPE html>\n<html lang="{lang or current()}">\n<head>\n<meta charset="utf-8">\n'
            f'<meta name="viewport" content="width=device-width, initial-scale=1">\n'
            f"<title>{escape(title)}</title>\n<style>{_STYLE}</style>\n</head>\n<body>\n"
            f"<h1>{escape(title)}</h1>\n{body}\n</body>\n</html>\n")


def _pre(text: str) -> str:
    return f"<pre>{escape(text)}</pre>"


def _checks_html(result) -> str:
    from lab.grading import report

    out = []
    by_exercise: dict[int, list] = {}
    for c in result.checks:
        by_exercise.setdefault(c.exercise, []).append(c)
    for ex in sorted(by_exercise):
        checks = by_exercise[ex]
        got, top = sum(c.score for c in checks), sum(c.points for c in checks)
        heading = say("classrun.feedback_exercise", n=ex, got=report.format_points(got),
                      top=report.format_points(top))
        out.append(f"<h2>{escape(heading)}</h2>")
        out.append(f"<table><tr><th></th><th>{escape(say('classrun.feedback_check'))}</th>"
                   f"<th>{escape(say('classrun.feedback_points'))}</th></tr>")
        for c in checks:
            mark = '<span class="ok">✓</span>' if c.passed else '<span class="bad">✗</span>'
            name = report.safe_text(c.name) + (say("report.hidden") if c.hidden else "")
            detail = ""
            if c.hidden and not c.passed:
                detail = f"<div>{escape(say('report.hidden_note'))}</div>"
            elif not c.passed and c.output:
                detail = _pre(report.safe_text(report._cause(result, c.output),
                                               report.BLOCK_CHARS, lines=True))
            out.append(f"<tr><td>{mark}</td><td>{escape(name)}{detail}</td>"
                       f'<td class="pts">{report.format_points(c.score)}/'
                       f"{report.format_points(c.points)}</td></tr>")
        out.append("</table>")
    return "\n".join(out)


def feedback_html(row) -> str:
    """The feedback page of one class row (:class:`lab.grading.gradebook.ClassRow`), in the
    language in use."""
    from lab.grading import report
    from lab.grading.attempt import not_attempted
    from lab.grading.gradebook import display_name

    name = display_name(row.name)
    title = say("classrun.feedback_title", name=name)
    r = row.result
    if r is None:
        return page(title, f'<p class="note">{escape(say("classrun.feedback_missing"))}</p>')
    score = say("classrun.feedback_score", score=report.format_points(r.score),
                top=report.format_points(r.max_score))
    parts = [f"<p><strong>{escape(score)}</strong></p>"]
    if not_attempted(r):
        parts.append(f'<p class="note">{escape(one_line_report(r))}</p>')
        return page(title, "\n".join(parts))
    head = [*report.broken_lines(r), *report._selection_lines(r), *report._error_lines(r)]
    head = [line for line in head if line.strip()]
    if head:
        parts.append(_pre("\n".join(head)))
    parts.append(_checks_html(r))
    dropped = [line for line in report._dropped_lines(r) if line.strip()]
    if r.dropped and dropped:
        parts.append(_pre("\n".join(dropped)))
    return page(title, "\n".join(parts))


def one_line_report(result) -> str:
    """The whole report of a submission with no attempt (:mod:`lab.grading.attempt`): one
    line naming the functions to write and the score."""
    from lab.grading import report
    from lab.grading.grader import CHECKS_DIR, exercise_functions

    table = exercise_functions(CHECKS_DIR)
    names = sorted({f for c in result.checks for f in table.get(c.exercise, ())})
    shown = ", ".join(f"{n}()" for n in names[:6]) + (" …" if len(names) > 6 else "")
    return say("classrun.not_attempted", name=report.safe_name(result.submission),
               functions=shown, top=report.format_points(result.max_score))
