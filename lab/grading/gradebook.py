"""A class run's gradebook: a CSV that a spreadsheet reads right, valid at every moment.

Columns: ``student``, ``total``, ``max``, one ``exN`` per exercise of the assignment, ``status``
(a fixed English code a spreadsheet filters on: :data:`STATUSES`), ``reason`` (why a row has no
score: the error's first line, or that the student handed nothing in), ``flag`` (the file looks
like another exercise's), ``similarity`` (when the class was compared: the highest share and
with whom), ``notes`` (only what the other cells do not say: cells that do not parse,
statements the grader dropped, which of several files was graded).

- UTF-8 with a byte-order mark (Excel reads Korean right); read it back with
  ``encoding="utf-8-sig"``.
- An ``error`` or ``missing`` row has empty score cells (never a 0 the student did not earn, nor
  a maximum borrowed from another row); a notebook with no attempt
  (:mod:`lab.grading.attempt`) is ``not attempted``, not ``partial``.
- While a run is in progress the file holds the rows finished so far and a last row whose status
  is ``incomplete`` (:data:`INCOMPLETE`) saying how many are left; ``--resume`` reads it back
  (:func:`read_rows`). The finished gradebook has no such row.

Every cell a student's file name or code reaches goes through
:func:`lab.grading.report.safe_text` and :func:`lab.grading.report.csv_cell` (no formula).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from lab.locale import say

__all__ = ["INCOMPLETE", "STATUSES", "ClassRow", "display_name", "gradebook_text", "header",
           "read_rows", "status_code"]

#: The status codes of a student's row.
STATUSES = ("full marks", "partial", "not attempted", "error", "missing")
#: The status of the marker row of a gradebook being written.
INCOMPLETE = "incomplete"
#: The byte-order mark that tells a spreadsheet the file is UTF-8.
BOM = "\ufeff"


@dataclass
class ClassRow:
    """One student of a class run: the gradebook's ``name``, the grade (None: nothing to grade,
    a ``missing`` row), and the layout's ``note`` (which file of several was graded)."""

    name: str
    result: object | None = None
    note: str = ""
    folder: str = ""  # the student's folder, for a missing row's reason


def display_name(name: str) -> str:
    """A student's name as shown: a folder entry's name through
    :func:`lab.grading.report.safe_name` (its bytes when they are not UTF-8), one line."""
    from lab.grading.report import safe_name, safe_text

    return safe_text(name) if "/" in name or "\\" in name else safe_name(name)


def status_code(row: ClassRow) -> str:
    """The row's status code (:data:`STATUSES`)."""
    from lab.grading.attempt import not_attempted

    r = row.result
    if r is None:
        return "missing"
    if r.error:
        return "error"
    if r.full_marks:
        return "full marks"
    return "not attempted" if not_attempted(r) else "partial"


def reason(row: ClassRow) -> str:
    """Why the row has no score ("" when it has one), in the language in use."""
    from lab.grading.report import safe_text

    r = row.result
    if r is None:
        return say("classrun.missing_reason", folder=safe_text(row.folder or row.name))
    if r.error:
        first = r.error.strip().splitlines()[0] if r.error.strip() else ""
        return safe_text(first or say("report.status_error"))
    return ""


def notes(row: ClassRow) -> str:
    """What the scores do not say (see the module doc), ``; ``-joined."""
    from lab.grading.report import safe_text

    r, out = row.result, []
    if r is not None:
        broken = getattr(r, "broken", ())
        if broken:
            where = ", ".join(b.where for b in broken[:5])
            out.append(safe_text(say("report.note_broken_one" if len(broken) == 1
                                     else "report.note_broken_many", where=where)))
        if r.dropped:
            out.append(say("report.note_dropped", count=len(r.dropped)))
    if row.note:
        out.append(safe_text(row.note))
    return "; ".join(out)


def header(exercises: Sequence[int], compared: bool) -> list[str]:
    return ["student", "total", "max", *(f"ex{n}" for n in exercises), "status", "reason",
            "flag", *(["similarity"] if compared else []), "notes"]


def _cells(row: ClassRow, exercises: Sequence[int], compared: bool) -> list[str]:
    from lab.grading.report import csv_cell, format_points, safe_text, similarity_text

    r, status = row.result, status_code(row)
    scored = status not in ("error", "missing")
    per = {}
    if scored:
        for n in exercises:
            mine = [c for c in r.checks if c.exercise == n]
            per[n] = format_points(sum(c.score for c in mine)) if mine else ""
    return [csv_cell(display_name(row.name)),
            format_points(r.score) if scored else "", format_points(r.max_score) if scored else "",
            *(per.get(n, "") for n in exercises), status, csv_cell(reason(row)),
            csv_cell(safe_text(getattr(r, "flag", "") or "")) if r is not None else "",
            *([csv_cell(similarity_text(r)) if r is not None else ""] if compared else []),
            csv_cell(notes(row))]


def gradebook_text(rows: Sequence[ClassRow], exercises: Sequence[int], *, compared: bool = False,
                   pending: int = 0) -> str:
    """The gradebook of ``rows`` (in that order) as CSV text, the BOM first. ``pending``: the
    students not graded yet; when there are any, the last row is the :data:`INCOMPLETE`
    marker."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    cols = header(exercises, compared)
    w.writerow(cols)
    for row in rows:
        w.writerow(_cells(row, exercises, compared))
    if pending:
        marker = [""] * len(cols)
        marker[cols.index("status")] = INCOMPLETE
        marker[cols.index("reason")] = say("classrun.incomplete_row", done=len(rows),
                                           total=len(rows) + pending)
        w.writerow(marker)
    return BOM + buf.getvalue()


def read_rows(path) -> tuple[list[dict[str, str]], bool]:
    """The student rows of a gradebook at ``path`` (dicts by column) and whether it was
    finished (no :data:`INCOMPLETE` marker). Raises ValueError when it is not a gradebook."""
    text = Path(path).read_text(encoding="utf-8-sig")
    reader = csv.DictReader(io.StringIO(text))
    if not reader.fieldnames or reader.fieldnames[:3] != ["student", "total", "max"]:
        raise ValueError(f"{str(path)!r} is not a gradebook of the lab (its first columns are "
                         f"not student, total, max)")
    rows, finished = [], True
    for row in reader:
        if row.get("status") == INCOMPLETE:
            finished = False
            continue
        rows.append(row)
    return rows, finished
