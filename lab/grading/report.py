"""The grader's outputs: readable numbers, the terminal report, Gradescope's results, a gradebook.

Everything here is presentation of a finished grading run (:mod:`lab.grading.grader` holds the
data). Files are written with :func:`write_json_atomic` / :func:`write_text_atomic`: a temporary
file in the target's directory, fsync, ``os.replace``, so a reader (Gradescope, a spreadsheet)
sees either the old file or the whole new one, never half of it.

Every text that a student could have shaped (file names, dropped statements, exception text,
feedback) passes through :func:`safe_text` (or :func:`safe_name`) before it reaches a terminal,
a CSV or a results.json: control characters become visible escapes and the length is capped, so
a submission can neither drive the terminal (``ESC[8m`` hiding the total) nor forge a line of
the class summary or the gradebook.

Every text a student reads is a message of :mod:`lab.locale` (area ``report``), in the language
in use (``--lang``, ``$LAB_LANG``; Korean by default). Columns are aligned by their width on a
terminal (:func:`display_width`: a Hangul syllable takes two cells), not by ``len``.

numpy is imported only by :func:`format_value`, and only for arrays, so the command line stays
light.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
import unicodedata
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from lab.locale import say

if TYPE_CHECKING:  # pragma: no cover
    from lab.grading.grader import CheckResult, GradeResult

#: Gradescope's visibility of a hidden check: shown once the instructor publishes the grades.
HIDDEN = "after_published"
VISIBLE = "visible"

#: Significant digits of a number in the feedback.
DIGITS = 5
#: Arrays larger than this are summarised by their shape and extreme values.
MAX_ELEMENTS = 64

#: At most this many characters of one line of student-derived text (a name, a dropped
#: statement, a note) are shown; at most ``BLOCK_CHARS`` characters and ``BLOCK_LINES`` lines of
#: a block (a check's feedback, an error).
LINE_CHARS = 160
BLOCK_CHARS = 8000
BLOCK_LINES = 120
#: At most this many dropped statements are listed (then their count).
MAX_DROPPED_SHOWN = 40


# ---------------------------------------------------------------------------- student text

# Characters that are not printable ASCII: each is looked at (most are letters, kept).
_NOT_ASCII = re.compile(r"[^\x20-\x7e]")
_NOT_ASCII_OR_NEWLINE = re.compile(r"[^\x20-\x7e\n]")
# Controls (C0, DEL, C1), format characters (bidi overrides, zero-width), lone surrogates (the
# bytes of a file name that is not UTF-8) and the line/paragraph separators.
_UNSAFE_CATEGORIES = frozenset({"Cc", "Cf", "Cs", "Zl", "Zp"})
_NAMED = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _escape(match: re.Match) -> str:
    ch = match.group()
    code = ord(ch)
    if unicodedata.category(ch) not in _UNSAFE_CATEGORIES:
        return ch
    if ch in _NAMED:
        return _NAMED[ch]
    if 0xDC80 <= code <= 0xDCFF:  # a byte that is not UTF-8, as os.fsdecode keeps it
        return f"\\x{code - 0xDC00:02x}"
    if code < 0x100:
        return f"\\x{code:02x}"
    return f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def safe_text(text, limit: int = LINE_CHARS, *, lines: bool = False) -> str:
    """Student-derived ``text`` made safe to show in a terminal, a CSV or a results.json.

    Control and format characters (``ESC``, ``\\r``, BEL, DEL, C1 controls, bidi overrides,
    U+2028 …) and lone surrogates become visible escapes (``\\x1b``, ``\\r``, ``\\u202e``; a
    non-UTF-8 byte of a file name ``\\xc8``). ``lines=False`` (a name, a note, a dropped
    statement): one line, ``\\n`` escaped too. ``lines=True`` (feedback, an error): ``\\n``
    kept, at most :data:`BLOCK_LINES` lines. At most ``limit`` characters, ``…`` marking a cut.
    """
    text = str(text)
    if lines:
        text = text.replace("\r\n", "\n")
        parts = text[: limit + 1].split("\n")
        if len(parts) > BLOCK_LINES:
            parts = [*parts[:BLOCK_LINES], "…"]
        cut, text = len(text) > limit, "\n".join(parts)
        text = _NOT_ASCII_OR_NEWLINE.sub(_escape, text)
    else:
        cut = len(text) > limit
        text = _NOT_ASCII.sub(_escape, text[: limit + 1])
    if cut or len(text) > limit:
        text = text[: limit - 1] + "…"
    return text


def safe_name(path) -> str:
    """A (student-chosen) file name as :func:`safe_text`: the bytes of a name that is not UTF-8
    as ``\\xNN`` escapes (``b'\\xff.py'`` shows as ``\\xff.py``), one line, capped.
    ``path``: a path (its last part is shown) or a name, as str, bytes or ``os.PathLike``."""
    name = os.path.basename(os.fspath(path))
    if isinstance(name, str):
        try:
            name = os.fsencode(name)  # back to the bytes on disk
        except UnicodeEncodeError:  # not a name that came from the file system
            return safe_text(name)
    return safe_text(name.decode("utf-8", "backslashreplace"))


def display_width(text: str) -> int:
    """The cells ``text`` takes on a terminal: 2 for a wide or full-width character (Hangul,
    CJK: ``unicodedata.east_asian_width`` W or F), 0 for a combining mark, else 1."""
    width = 0
    for ch in str(text):
        if unicodedata.combining(ch):
            continue
        width += 2 if unicodedata.east_asian_width(ch) in "WF" else 1
    return width


def pad(text: str, width: int) -> str:
    """``text`` left-justified to ``width`` terminal cells (see :func:`display_width`)."""
    return text + " " * max(0, width - display_width(text))


# ---------------------------------------------------------------------------- files


def write_bytes_atomic(data: bytes, path) -> Path:
    """Write ``data`` to ``path`` atomically: a temporary file beside it, fsync, ``os.replace``.

    A file already at ``path`` is replaced in one step (a reader sees the old or the new one);
    on any failure the temporary file is removed and ``path`` is left as it was.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    try:  # make the rename itself durable
        dirfd = os.open(path.parent, os.O_RDONLY)
    except OSError:
        return path
    try:
        os.fsync(dirfd)
    except OSError:
        pass
    finally:
        os.close(dirfd)
    return path


def write_text_atomic(text: str, path) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically (see :func:`write_bytes_atomic`)."""
    return write_bytes_atomic(text.encode("utf-8"), path)


def write_json_atomic(data, path) -> Path:
    """Write ``data`` as JSON (indented, UTF-8, no NaN) to ``path`` atomically.

    Text that UTF-8 cannot hold (a lone surrogate: a byte of a non-UTF-8 file name) is written
    as a JSON ``\\u`` escape instead of failing."""
    text = json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False) + "\n"
    try:
        raw = text.encode("utf-8")
    except UnicodeEncodeError:
        raw = (json.dumps(data, indent=2, allow_nan=False) + "\n").encode("ascii")
    return write_bytes_atomic(raw, path)


# ---------------------------------------------------------------------------- numbers


def format_points(x: float) -> str:
    """A score as a person writes it: ``3``, ``1.5``, ``1.33``."""
    x = round(float(x), 2)
    if x == int(x):
        return str(int(x))
    return f"{x:.2f}".rstrip("0").rstrip(".")


def _number(x, scale: float = 1.0) -> str:
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int):
        return str(x)
    if isinstance(x, complex):
        return f"{x.real:.{DIGITS}g}{x.imag:+.{DIGITS}g}j"
    x = float(x)
    if math.isnan(x) or math.isinf(x):
        return str(x)
    if abs(x) < 1e-12 * max(1.0, scale):  # round-off: -1.2e-17 is a zero to a student
        return "0"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return f"{x:.{DIGITS}g}"


def _block(rows: list[list[str]]) -> str:
    width = max((len(s) for row in rows for s in row), default=1)
    lines = ["[" + "  ".join(s.rjust(width) for s in row) + "]" for row in rows]
    lines = [("[" if i == 0 else " ") + line for i, line in enumerate(lines)]
    return "\n".join(lines) + "]"


def format_value(x) -> str:
    """A value of a case (input, expected or received) as readable text.

    Numbers get 5 significant digits and round-off zeros print as 0; vectors print on one line;
    matrices as an aligned block; stacks of matrices (such as the frames ⁰D_0 … ⁰D_n) as
    blocks one after the other; a dict as ``name = value`` pairs; a tuple as its items.
    """
    if x is None:
        return "—"
    if isinstance(x, str):
        return x
    if isinstance(x, dict):
        return ", ".join(f"{k} = {format_value(v)}" for k, v in x.items())
    if isinstance(x, (bool, int, float, complex)):
        return _number(x)
    if isinstance(x, tuple) and not all(_is_scalar(v) for v in x):
        return "(" + ", ".join(format_value(v) for v in x) + ")"
    try:
        import numpy as np

        arr = np.asarray(x)
    except Exception:
        return repr(x)
    if arr.dtype == object or arr.dtype.kind not in "biufc":
        return repr(x)
    if arr.ndim == 0:
        return _number(arr.item())
    if arr.size == 0:
        return say("report.empty_array", shape=arr.shape)
    if arr.size > MAX_ELEMENTS:
        finite = arr[np.isfinite(arr)] if arr.dtype.kind in "fc" else arr
        span = (say("report.array_span", low=_number(finite.min()), high=_number(finite.max()))
                if finite.size and arr.dtype.kind != "c" else "")
        return say("report.array", shape=arr.shape, span=span)
    scale = float(np.max(np.abs(arr[np.isfinite(arr)]), initial=0.0))
    if arr.ndim == 1:
        items = ", ".join(_number(v, scale) for v in arr.tolist())
        return f"({items})" if isinstance(x, tuple) else f"[{items}]"
    mats = arr.reshape(-1, *arr.shape[-2:])
    blocks = [_block([[_number(v, scale) for v in row] for row in m.tolist()]) for m in mats]
    return "\n".join(blocks) if len(blocks) == 1 else "\n\n".join(
        f"[{i}]\n{b}" for i, b in enumerate(blocks))


def _is_scalar(v) -> bool:
    return isinstance(v, (bool, int, float)) or (type(v).__module__ == "numpy" and getattr(
        v, "ndim", 1) == 0)


def labelled(label: str, text: str, indent: str = "") -> str:
    """``label`` followed by ``text``, later lines of ``text`` aligned under its first (by
    terminal width: a Korean label is as wide as it looks)."""
    head = f"{indent}{label} "
    lines = text.splitlines() or [""]
    return "\n".join([head + lines[0]] + [" " * display_width(head) + line
                                          for line in lines[1:]])


# ---------------------------------------------------------------------------- one submission


def _indent(text: str, prefix: str) -> str:
    return "\n".join(prefix + line if line else line for line in text.splitlines())


def _listed(items: Sequence[str]) -> list[str]:
    shown = [f"  {safe_text(s)}" for s in items[:MAX_DROPPED_SHOWN]]
    more = len(items) - len(shown)
    if more:
        shown.append(say("report.dropped_more", count=more))
    return shown


def _dropped_lines(result: GradeResult) -> list[str]:
    """The imports left out (said once, with why), then the dropped statements; one safe line
    each, at most :data:`MAX_DROPPED_SHOWN` of each."""
    out = []
    excluded = getattr(result, "excluded", ())
    if excluded:
        out += ["", say("report.excluded_head"), *_listed(excluded)]
    if result.dropped:
        out += ["", say("report.dropped_head"), *_listed(result.dropped)]
    return out


def _code(text: str) -> str:
    """Student code quoted in a line: one safe line in backticks."""
    return f"`{safe_text(text, 80)}`"


def _functions(names: Sequence[str]) -> str:
    shown = [f"{safe_text(n, 60)}()" for n in names[:8]]
    more = (say("report.functions_more", count=len(names) - len(shown))
            if len(names) > len(shown) else "")
    return ", ".join(shown) + more


def broken_lines(result: GradeResult) -> list[str]:
    """The cells that do not parse, each as the cause of the functions it would define: the
    first thing a report says (none when every cell parses)."""
    broken = getattr(result, "broken", ())
    if not broken:
        return []
    out = []
    for b in broken:
        error = safe_text(b.reason) + (f": {_code(b.text)}" if b.text else "")
        if b.cell is None:
            out.append(say("report.broken_file", error=error))
            unit = say("report.unit_file")
        else:
            if not out:
                out.append(say("report.broken_one") if len(broken) == 1
                           else say("report.broken_many", count=len(broken)))
            out.append(say("report.broken_cell", where=b.where, first=_code(b.first_line),
                           error=error))
            unit = say("report.unit_cell")
        if b.missing:
            out.append(say("report.broken_missing", functions=_functions(b.missing), unit=unit))
    return out


def _missing_pattern() -> re.Pattern:
    """The plugin's "the submission defines no function f()" in every language, f captured."""
    from lab.locale import LANGS

    parts = []
    for lang in LANGS:
        head, _, tail = say("report.missing", lang=lang, func="\0").partition("\0")
        parts.append(re.escape(head) + r"([^\W\d]\w*)" + re.escape(tail))
    return re.compile("|".join(f"(?:{p})" for p in parts))


_MISSING = _missing_pattern()


def _cause(result: GradeResult, output: str) -> str:
    """A check's feedback, with the cell that does not parse named where the check found one of
    its functions missing."""
    broken = getattr(result, "broken", ())
    if not broken or not output:
        return output
    notes = []
    found = (next(g for g in m.groups() if g) for m in _MISSING.finditer(output))
    for name in dict.fromkeys(found):
        for b in broken:
            if name in b.missing:
                notes.append(say("report.cause", name=name, where=b.where))
                break
    return output + ("\n" + "\n".join(notes) if notes else "")


def _selection_lines(result: GradeResult) -> list[str]:
    """Which exercises were graded and why; then, when the file looks like another exercise's
    work than the assignment's, the flag (:func:`lab.grading.grader.assignment_flag`)."""
    selection = getattr(result, "selection", "")
    flag = getattr(result, "flag", "")
    return ([say("report.graded", selection=safe_text(selection, BLOCK_CHARS))] if selection
            else []) + ([safe_text(flag, BLOCK_CHARS)] if flag else [])


def _error_lines(result: GradeResult) -> list[str]:
    if not result.error:
        return []
    error = safe_text(result.error, BLOCK_CHARS, lines=True)
    return ["", _indent(say("report.not_finished", error=error), "  ")]


def format_report(result: GradeResult) -> str:
    """The terminal report of one submission, exercise by exercise.

    First the cells that do not parse (:func:`broken_lines`), the cause of the functions the
    checks then find missing; the sandbox's verdict; which exercises were graded and why. Each
    check: ✓ or ✗, its name, score/points and, when it lost points, the feedback indented
    below. A hidden check shows its score only (its details appear on Gradescope once the
    grades are published). Then the statements the grader dropped, then the total. Every
    student-derived text in it has been through :func:`safe_text`.
    """
    from lab.grading.attempt import not_attempted

    if not_attempted(result):  # an empty or untouched notebook: one line (issue 17)
        from lab.grading.feedback import one_line_report

        return one_line_report(result)
    broken = broken_lines(result)
    out = [say("report.grading", name=safe_name(result.submission)),
           *(["", *broken, ""] if broken else []),
           *_isolation_lines(result), *_selection_lines(result), *_error_lines(result)]
    by_exercise: dict[int, list[CheckResult]] = {}
    for check in result.checks:
        by_exercise.setdefault(check.exercise, []).append(check)
    names = {id(c): safe_text(c.name) + (say("report.hidden") if c.hidden else "")
             for c in result.checks}
    width = max(map(display_width, names.values()), default=0)
    for ex in sorted(by_exercise):
        checks = by_exercise[ex]
        got = sum(c.score for c in checks)
        top = sum(c.points for c in checks)
        out += ["", say("report.exercise", n=ex, got=format_points(got),
                        top=format_points(top))]
        for c in checks:
            mark = "✓" if c.passed else "✗"
            out.append(f"  {mark} {pad(names[id(c)], width)}  {format_points(c.score):>5}"
                       f"/{format_points(c.points)}")
            if c.hidden:
                if not c.passed:
                    out.append("      " + say("report.hidden_note"))
            elif not c.passed and c.output:
                out.append(_indent(safe_text(_cause(result, c.output), BLOCK_CHARS, lines=True),
                                   "      "))
    out += _dropped_lines(result)
    out += ["", say("report.total", score=format_points(result.score),
                    top=format_points(result.max_score))
            + (say("report.full_marks") if result.full_marks else "")]
    return "\n".join(out)


def _isolation_lines(result: GradeResult) -> list[str]:
    """The sandbox probe's verdict in one line (none when no probe was made)."""
    probe = getattr(result, "isolation", None)
    if probe is None:
        return []
    if probe.isolated:
        return [say("report.sandbox", summary=probe.summary())]
    return [say("report.not_isolated", summary=probe.summary())]


def submission_summary(result: GradeResult) -> str:
    """Gradescope's top-level ``output``: the file, the cells that do not parse, the total, the
    sandbox's verdict, the exercises graded and why, any error, dropped statements."""
    broken = broken_lines(result)
    lines = [say("report.graded_file", name=safe_name(result.submission)),
             *([*broken, ""] if broken else []),
             say("report.score", score=format_points(result.score),
                 top=format_points(result.max_score))]
    return "\n".join(lines + _isolation_lines(result) + _selection_lines(result)
                     + _error_lines(result) + _dropped_lines(result))


def gradescope_results(result: GradeResult) -> dict:
    """The submission as Gradescope's ``results.json``.

    Schema (gradescope-autograders.readthedocs.io, "Autograder Specifications"): top level
    ``score``, ``execution_time`` (s), ``output``, ``visibility``, ``stdout_visibility`` and
    ``tests``, each test with ``name``, ``score``, ``max_score``, ``status`` ("passed" /
    "failed"), ``output`` and ``visibility`` ("visible", or "after_published" for a hidden
    check); ``extra_data.isolation``: the sandbox probe's result (the measures that were
    active), when one was made.
    """
    tests = [{
        "name": say("report.test_name", n=c.exercise, name=safe_text(c.name)),
        "score": round(c.score, 4),
        "max_score": round(c.points, 4),
        "status": c.status,
        "output": safe_text(_cause(result, c.output) if not c.passed
                            else (c.output or say("report.passed")), BLOCK_CHARS, lines=True),
        "visibility": c.visibility,
    } for c in result.checks]
    data = {
        "score": round(result.score, 4),
        "execution_time": round(result.execution_time, 3),
        "output": submission_summary(result),
        "tests": tests,
        "visibility": VISIBLE,
        "stdout_visibility": "hidden",
    }
    probe = getattr(result, "isolation", None)
    if probe is not None:
        data["extra_data"] = {"isolation": probe.to_json()}
    return data


_VISIBILITIES = ("hidden", "after_due_date", "after_published", "visible")
_TOP = {"score": (int, float), "execution_time": (int, float), "output": str, "tests": list,
        "visibility": str, "stdout_visibility": str}
_TEST = {"name": str, "score": (int, float), "max_score": (int, float), "status": str,
         "output": str, "visibility": str}


def validate_gradescope(data) -> None:
    """Raise ``ValueError`` unless ``data`` is a valid Gradescope ``results.json`` of this lab.

    The fields and values of Gradescope's "Autograder Specifications" that the lab writes (see
    :func:`gradescope_results`), plus consistency: each test's score within [0, max_score],
    max_score > 0, and the total equal to the sum of the tests' scores (to 1e-3).
    """
    def need(obj, fields, where):
        if not isinstance(obj, dict):
            raise ValueError(f"{where} must be an object; got {type(obj).__name__}")
        for key, kind in fields.items():
            if key not in obj:
                raise ValueError(f"{where} has no {key!r}")
            value = obj[key]
            if isinstance(value, bool) or not isinstance(value, kind):
                raise ValueError(f"{where}[{key!r}] has the wrong type: {value!r}")

    need(data, _TOP, "results.json")
    for key in ("visibility", "stdout_visibility"):
        if data[key] not in _VISIBILITIES:
            raise ValueError(f"results.json[{key!r}] = {data[key]!r}; expected one of "
                             f"{', '.join(_VISIBILITIES)}")
    if not (math.isfinite(data["score"]) and data["score"] >= 0):
        raise ValueError(f"results.json score must be finite and >= 0; got {data['score']!r}")
    for k, test in enumerate(data["tests"]):
        where = f"tests[{k}]"
        need(test, _TEST, where)
        extra = set(test) - set(_TEST)
        if extra:
            raise ValueError(f"{where} has unexpected fields {sorted(extra)}")
        if test["status"] not in ("passed", "failed"):
            raise ValueError(f"{where} status must be 'passed' or 'failed'; got {test['status']!r}")
        if test["visibility"] not in _VISIBILITIES:
            raise ValueError(f"{where} visibility {test['visibility']!r} is not one of "
                             f"{', '.join(_VISIBILITIES)}")
        if not test["name"]:
            raise ValueError(f"{where} has an empty name")
        if not test["max_score"] > 0 or not 0 <= test["score"] <= test["max_score"]:
            raise ValueError(f"{where} score {test['score']} is outside [0, max_score = "
                             f"{test['max_score']}]")
    total = sum(t["score"] for t in data["tests"])
    if data["tests"] and abs(total - data["score"]) > 1e-3:
        raise ValueError(f"results.json score {data['score']} is not the sum of its tests' "
                         f"scores ({total})")


# ---------------------------------------------------------------------------- a class


def student_names(paths: Sequence[Path]) -> list[str]:
    """The students' names in the gradebook, one per path and all different: the file's stem,
    else (when that name would be another file's too) the file's name, else that name with
    ``~2``, ``~3`` … (files of different folders). ``bob.ipynb``, ``bob.py.py`` and ``bob.py``
    are ``bob.ipynb``, ``bob.py.py`` and ``bob.py``: ``bob.py``'s stem is ``bob.ipynb``'s, and
    ``bob.py.py``'s stem is ``bob.py``'s name. As on disk (each student's results file is
    ``NAME.json``); shown through :func:`safe_name`."""
    paths = [Path(p) for p in paths]
    names = [p.stem for p in paths]
    while True:  # at most twice: stems, then file names (unique within one folder)
        count: dict[str, int] = {}
        for name in names:
            count[name] = count.get(name, 0) + 1
        clash = [i for i, name in enumerate(names) if count[name] > 1 and name != paths[i].name]
        if not clash:
            break
        for i in clash:
            names[i] = paths[i].name
    out: list[str] = []
    for name in names:  # the same file name in two folders: numbered
        unique, k = name, 2
        while unique in out:
            unique, k = f"{name}~{k}", k + 1
        out.append(unique)
    return out


def exercises_of(results: Iterable[GradeResult]) -> list[int]:
    return sorted({c.exercise for r in results for c in r.checks})


#: The gradebook's status column: fixed codes (a spreadsheet filters on them), in every language.
STATUS_CODES = ("error", "full marks", "partial")


def status_of(result: GradeResult, code: bool = False) -> str:
    """``error``, ``full marks`` or ``partial``: in the language in use, or as the gradebook's
    fixed code (``code=True``, :data:`STATUS_CODES`)."""
    which = 0 if result.error else 1 if result.full_marks else 2
    if code:
        return STATUS_CODES[which]
    return say(("report.status_error", "report.status_full", "report.status_partial")[which])


#: What a spreadsheet reads as the start of a formula (OWASP's "CSV injection" list).
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


def csv_cell(text: str) -> str:
    """``text`` as a gradebook cell a spreadsheet shows as text: a student's file named
    ``=HYPERLINK(…).py`` (or a note quoting it) would otherwise be run as a formula when the
    instructor opens the CSV; such a cell gets a leading apostrophe."""
    return "'" + text if text.startswith(FORMULA_START) else text


def similarity_text(result: GradeResult) -> str:
    """The similarity check's verdict on ``result`` in the gradebook: the highest share of its
    code found in another document (0-1) and that document, a classmate's file or
    ``lab:<module>`` (``0.97 (alice.ipynb)``, ``1.00 (lab:rotations)``); "" when it was not
    compared (it could not be graded)."""
    match = getattr(result, "similarity", None)
    if match is None:
        return ""
    partner = f" ({safe_name(match.partner)})" if match.partner else ""
    return f"{match.score:.2f}{partner}"
