"""A class run an instructor can steer: progress, results as each student finishes, resume, stop.

:func:`run_class` is what ``python -m lab grade FOLDER --exercise N …`` does:

1. The students of the folder (:func:`lab.grading.layouts.class_entries`: one file per student,
   one folder per student, Canvas, Moodle, Blackboard, nbgrader); every output path
   (``--csv``, ``--json``, ``--feedback``, ``--report``, ``--similarity-report``) checked before
   anything is graded; the sandbox's probe (official grading refuses when it is not isolated).
2. The students graded ``jobs`` at a time. As each one finishes: a line (a progress bar on a
   terminal, with tqdm; one plain line per student otherwise: the student, the score, the
   status, the seconds), the gradebook rewritten atomically (valid at every moment, the rows
   finished so far and an ``incomplete`` marker row, see :mod:`lab.grading.gradebook`), the
   student's results JSON and feedback page.
3. Beside the gradebook, a hidden *progress file* (``.NAME.progress.jsonl``, one JSON line per
   finished student, appended and fsynced) keeps each finished student's full result, so that
   ``--resume`` grades only the students not yet in the gradebook and still writes the
   similarity check, the feedback and the class report over the whole class. A finished run
   removes it.
4. Ctrl-C (SIGINT) stops the run: no new student is started, the check runs in progress are
   killed (their process groups), the gradebook keeps the finished rows, one line says how to
   resume (the exception :class:`Interrupted`, which the command prints without a traceback).
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time
from collections.abc import Sequence
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import asdict, replace
from pathlib import Path

from lab import locale
from lab.grading import gradebook
from lab.grading.gradebook import ClassRow
from lab.grading.layouts import class_entries
from lab.locale import say

__all__ = ["Interrupted", "class_rows", "progress_path", "run_class", "summary"]

#: How long a stopped run waits for its check runs to die before it gives up on them (s).
STOP_WAIT = 1.2
_POLL = 0.1


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a class run; its text is the one line to print."""


def progress_path(csv_path) -> Path:
    """The progress file of the gradebook at ``csv_path``."""
    p = Path(csv_path)
    return p.with_name(f".{p.name}.progress.jsonl")


# ---------------------------------------------------------------------------- results on disk


def _result_record(name: str, result) -> dict:
    """A finished student's result as one JSON object (what :func:`_result_from` reads)."""
    return {"name": name, "submission": str(result.submission),
            "checks": [asdict(c) for c in result.checks], "dropped": list(result.dropped),
            "execution_time": result.execution_time, "error": result.error,
            "exercises": list(result.exercises) if result.exercises else None,
            "selection": result.selection, "broken": [asdict(b) for b in result.broken],
            "excluded": list(result.excluded), "lang": result.lang, "flag": result.flag,
            "source": result.source}


def _result_from(record: dict):
    from lab.grading.grader import CheckResult, GradeResult
    from lab.grading.source import BrokenCell

    return GradeResult(
        submission=Path(record["submission"]),
        checks=[CheckResult(**c) for c in record["checks"]],
        dropped=tuple(record["dropped"]), execution_time=float(record["execution_time"]),
        error=record["error"], exercises=tuple(record["exercises"]) if record["exercises"]
        else None, selection=record["selection"],
        broken=tuple(BrokenCell(**{**b, "defines": tuple(b["defines"]),
                                   "missing": tuple(b["missing"])}) for b in record["broken"]),
        excluded=tuple(record["excluded"]), lang=record["lang"], flag=record["flag"],
        source=record["source"])


def _read_progress(csv_path) -> dict[str, object]:
    """{name: result} of the students both in the gradebook at ``csv_path`` and in its
    progress file (a line cut short by a crash is skipped)."""
    from lab.grading.grader import _doing

    with _doing("read the gradebook to resume", csv_path):
        try:
            rows, _ = gradebook.read_rows(csv_path)
        except FileNotFoundError:
            return {}
        in_book = {row["student"] for row in rows}
        records: dict[str, object] = {}
        try:
            lines = progress_path(csv_path).read_text(encoding="utf-8").splitlines()
        except FileNotFoundError:
            lines = []
    for line in lines:
        try:
            record = json.loads(line)
            records[record["name"]] = _result_from(record)
        except (ValueError, KeyError, TypeError):
            continue
    from lab.grading.report import csv_cell

    return {name: r for name, r in records.items()
            if csv_cell(gradebook.display_name(name)) in in_book}


def _append_line(path: Path, line: str) -> None:
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600)
    try:
        os.write(fd, line.encode("utf-8"))
        os.fsync(fd)
    finally:
        os.close(fd)


def _file_name(name: str) -> str:
    """A student's name as a file name in an output folder: the name itself (a folder entry's:
    no separator), a hidden one made visible."""
    return "_" + name if name.startswith(".") else name


# ---------------------------------------------------------------------------- progress


class _Progress:
    """On a terminal a tqdm bar with the last finished student (name, score, status,
    seconds) beside it; otherwise one plain line per finished student."""

    def __init__(self, total: int, stream=None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.total, self.k = total, 0
        self.bar = None
        if total and getattr(self.stream, "isatty", lambda: False)():
            try:
                from tqdm import tqdm
            except ImportError:  # a dependency, but a lab installed without it still runs
                return
            self.bar = tqdm(total=total, file=self.stream, dynamic_ncols=True, leave=True,
                            mininterval=0, bar_format="{l_bar}{bar}| {n_fmt}/{total_fmt} "
                            "[{elapsed}<{remaining}]{postfix}")

    def done(self, row: ClassRow, seconds: float) -> None:
        from lab.grading.report import format_points

        self.k += 1
        r = row.result
        score = (f"{format_points(r.score)}/{format_points(r.max_score)}"
                 if r is not None and not r.error else "-")
        line = say("classrun.line", k=self.k, total=self.total,
                   name=gradebook.display_name(row.name),
                   score=score, status=say(f"classrun.status.{gradebook.status_code(row)}"),
                   seconds=f"{seconds:.1f}")
        if self.bar is not None:  # the bar, the last student beside it
            self.bar.set_postfix_str(line.split("] ", 1)[-1], refresh=False)
            self.bar.update(1)
        else:
            print(line, file=self.stream, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


# ---------------------------------------------------------------------------- the run


class _Stop:
    """Ctrl-C while grading: a flag the main loop polls (so no write is cut in half)."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.previous = None

    def __enter__(self) -> _Stop:
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGINT, lambda *_: self.event.set())
        return self

    def __exit__(self, *exc) -> None:
        if self.previous is not None:
            signal.signal(signal.SIGINT, self.previous)


def _kill_running(futures, stop_wait: float = STOP_WAIT) -> None:
    """Kill the check runs in progress (their process groups) until the pool's threads are
    done, at most ``stop_wait`` seconds."""
    from lab.grading import grader

    deadline = time.monotonic() + stop_wait
    while True:
        for proc in list(grader.RUNNING):
            grader._signal_group(proc, signal.SIGKILL)
        if all(f.done() for f in futures) or time.monotonic() > deadline:
            return
        time.sleep(0.02)


class _Writer:
    """The outputs written as each student finishes (the main thread's, one at a time)."""

    def __init__(self, rows: list[ClassRow], exercises, csv_path, json_folder, feedback_dir,
                 total: int) -> None:
        self.rows, self.exercises, self.total = rows, exercises, total
        self.csv = Path(csv_path) if csv_path else None
        self.json_folder = Path(json_folder) if json_folder else None
        self.feedback_dir = Path(feedback_dir) if feedback_dir else None

    def gradebook(self, final: bool = False, compared: bool = False) -> None:
        if self.csv is None:
            return
        from lab.grading.grader import _doing
        from lab.grading.report import write_text_atomic

        order = sorted(self.rows, key=lambda row: (row.name.casefold(), row.name))
        with _doing("write the gradebook", self.csv):
            write_text_atomic(gradebook.gradebook_text(
                order, self.exercises, compared=compared,
                pending=0 if final else self.total - len(self.rows)), self.csv)

    def student(self, row: ClassRow, fresh: bool) -> None:
        """One finished student: the progress line is the caller's; its files here."""
        from lab.grading.grader import _doing
        from lab.grading.report import write_json_atomic, write_text_atomic

        self.rows.append(row)
        if fresh and self.csv is not None and row.result is not None:
            with _doing("write the progress file", progress_path(self.csv)):
                _append_line(progress_path(self.csv),
                             json.dumps(_result_record(row.name, row.result)) + "\n")
        self.gradebook()
        if self.json_folder is not None and row.result is not None:
            out = self.json_folder / f"{_file_name(row.name)}.json"
            with _doing("write the results file", out):
                write_json_atomic(row.result.to_gradescope(), out)
        if self.feedback_dir is not None:
            from lab.grading.feedback import feedback_html

            out = self.feedback_dir / f"{_file_name(row.name)}.html"
            with _doing("write the feedback page", out):
                write_text_atomic(feedback_html(row), out)


def _grade_pending(pending: Sequence, writer: _Writer, progress: _Progress, jobs: int,
                   lang: str, options: dict) -> None:
    """Grade the entries ``pending``, ``jobs`` at a time, handing each to ``writer`` as it
    finishes. Ctrl-C: :class:`Interrupted`."""
    from lab.grading import grader
    from lab.grading.grader import ChecksError, GradeResult, _failure, grade

    halt = grader.STOPPED  # also keeps a thread that is between two steps from a new check run
    halt.clear()

    def one(entry):
        if halt.is_set():
            return None
        start = time.monotonic()
        with locale.use(lang):
            try:
                result = grade(entry.path, lang=lang, **options)
            except ChecksError:
                raise  # the checks are broken or absent: every student would fail alike
            except Exception as exc:  # this student's file, or the machine: an error row
                result = GradeResult(submission=Path(entry.path), error=_failure(exc),
                                     execution_time=time.monotonic() - start, lang=lang)
        return None if halt.is_set() else (result, time.monotonic() - start)

    pool = ThreadPoolExecutor(max_workers=jobs, thread_name_prefix="lab-grade")
    futures = {pool.submit(one, e): e for e in pending}
    left = set(futures)
    try:
        with _Stop() as stop:
            while left:
                done, left = wait(left, timeout=_POLL, return_when=FIRST_COMPLETED)
                for f in sorted(done, key=lambda f: futures[f].name):
                    got = f.result()  # a ChecksError stops the class
                    if got is not None and not stop.event.is_set():
                        entry = futures[f]
                        row = ClassRow(entry.name, got[0], entry.note)
                        writer.student(row, fresh=True)
                        progress.done(row, got[1])
                if stop.event.is_set():
                    raise Interrupted()
    except BaseException:
        halt.set()
        pool.shutdown(wait=False, cancel_futures=True)
        _kill_running(list(futures))
        if all(f.done() for f in futures):  # else the stragglers still start nothing
            halt.clear()
        raise
    pool.shutdown()


def _check_resume(csv_path, resume: bool) -> None:
    if resume and not csv_path:
        raise ValueError(say("classrun.no_csv_to_resume"))


def run_class(target, jobs: int, json_path, csv_path, lang: str, **kwargs) -> tuple[str, bool]:
    """Grade the class folder ``target`` and write the outputs (see the module doc and
    :func:`class_rows`); (the summary to print, whether every submission that was handed in
    could be graded)."""
    _, text, ok = class_rows(target, jobs, json_path, csv_path, lang, **kwargs)
    return text, ok


def class_rows(target, jobs: int, json_path, csv_path, lang: str, *, similarity_report=None,
               feedback_dir=None, report_path=None, resume: bool = False, stream=None,
               **options) -> tuple[list[ClassRow], str, bool]:
    """:func:`run_class` and the class's rows (sorted by name). ``stream``: where the
    progress goes (default: standard error). ``options`` go to
    :func:`lab.grading.grader.grade` (``exercises`` is required)."""
    from lab.grading import grader

    _check_resume(csv_path, resume)
    exercises = sorted(set(options["exercises"]))
    entries = class_entries(target, exercises)
    paths = [e.path for e in entries if e.path is not None]
    csv_out = [Path(csv_path)] if csv_path else []
    folder = Path(json_path) if json_path else None
    html = [Path(similarity_report)] if similarity_report is not None else []
    feedback = Path(feedback_dir) if feedback_dir is not None else None
    class_html = Path(report_path) if report_path is not None else None
    grader._check_outputs(
        [*(("the gradebook", p, False) for p in csv_out),
         *(("the results folder", p, True) for p in ([folder] if folder else [])),
         *(("the similarity report", p, False) for p in html),
         *(("the feedback folder", p, True) for p in ([feedback] if feedback else [])),
         *(("the class report", p, False) for p in ([class_html] if class_html else []))],
        paths)
    similarity = _similarity_module(required=bool(html))
    done = {name: r for name, r in (_read_progress(csv_path) if resume else {}).items()
            if sorted(r.exercises or ()) == exercises}  # another assignment's: graded again
    per_student = [out / f"{_file_name(e.name)}{suffix}" for e in entries
                   for out, suffix in ((folder, ".json"), (feedback, ".html")) if out is not None]
    if not resume:
        grader._remove_stale(csv_out + html + ([class_html] if class_html else [])
                             + [progress_path(p) for p in csv_out] + per_student)
    isolation = grader.verify_isolation(True, siblings=paths, **options)
    for out in [p for p in (folder, feedback) if p is not None]:
        with grader._doing("create the folder", out):
            out.mkdir(parents=True, exist_ok=True)

    start = time.monotonic()
    pending = [e for e in entries if e.path is not None and e.name not in done]
    missing = [e for e in entries if e.path is None]
    writer = _Writer([], exercises, csv_path, folder, feedback, total=len(entries))
    if done:
        print(say("classrun.resumed", done=len(done), left=len(entries) - len(done)),
              file=stream or sys.stderr)
    notes = {e.name: e.note for e in entries}
    writer.rows += [ClassRow(name, replace(r, isolation=isolation), notes.get(name, ""))
                    for name, r in done.items() if name in notes]
    progress = _Progress(len(pending) + len(missing), stream)
    try:
        for e in missing:
            row = ClassRow(e.name, None, e.note, folder=Path(target, e.name).name)
            writer.student(row, fresh=False)
            progress.done(row, 0.0)
        options = dict(options, exercises=exercises)
        _grade_pending(pending, writer, progress, jobs, lang, options)
    except grader.ChecksError:  # the checks are broken: no row of this run is a grade
        progress.close()
        grader._remove_stale(csv_out + [progress_path(p) for p in csv_out] + per_student)
        raise
    except KeyboardInterrupt:
        progress.close()
        graded = sum(1 for row in writer.rows if row.result is not None)
        text = (say("classrun.interrupted", done=len(writer.rows), total=len(entries),
                    csv=csv_path) if csv_path else
                say("classrun.interrupted_nocsv", done=graded, total=len(entries)))
        raise Interrupted(text) from None
    progress.close()
    rows = [replace(row, result=replace(row.result, isolation=isolation))
            if row.result is not None else row for row in writer.rows]
    rows.sort(key=lambda row: (row.name.casefold(), row.name))
    compared = similarity is not None
    if compared:  # it flags; it never changes a score
        rows = _compare(similarity, rows, exercises, html)
    writer.rows = rows
    writer.gradebook(final=True, compared=compared)
    for p in csv_out:
        with grader._doing("remove the progress file", progress_path(p)):
            progress_path(p).unlink(missing_ok=True)
    if class_html is not None:
        from lab.grading.class_report import write_class_report

        with grader._doing("write the class report", class_html):
            write_class_report(class_html, rows, exercises)
    text = summary(rows, time.monotonic() - start, jobs)
    if similarity is None:
        text += "\n" + say("report.similarity_unavailable")
    return rows, text, all(row.result is None or row.result.error is None for row in rows)


def _similarity_keys(rows: Sequence[ClassRow]) -> list[str]:
    """Each row's key in the similarity check: its file's name where that names the student
    (``alice.ipynb``), else the student and the file's name (``bob/ex1.ipynb``: a folder per
    student, an LMS's file name); never one that starts as the lab's own modules' keys do
    (``lab:``)."""
    names = []
    for row in rows:
        file = row.result.submission
        names.append(file.name if row.name in (file.stem, file.name) else f"{row.name}/{file.name}")
    return [f"./{n}" if n.startswith("lab:") else n for n in names]


def _compare(similarity, rows: list[ClassRow], exercises, html: Sequence[Path]
             ) -> list[ClassRow]:
    """The similarity check over the graded rows; the rows with its matches."""
    from lab.grading import grader

    graded = [row for row in rows if row.result is not None]
    keys = _similarity_keys(graded)
    sources, matches = _find_copies(similarity, [row.result for row in graded], keys,
                                           exercises)
    by_name = {row.name: key for row, key in zip(graded, keys, strict=True)}
    out = [replace(row, result=replace(row.result, similarity=matches.get(by_name[row.name]),
                                       similarity_key=by_name[row.name]))
           if row.result is not None else row for row in rows]
    for path in html:
        with grader._doing("write the similarity report", path):
            similarity.write_report(path, sources, matches, exercises=exercises)
    return out


def summary(rows: Sequence[ClassRow], seconds: float, jobs: int) -> str:
    """The class's statistics, the sandbox's verdict, then one line per student (its score,
    status and what the gradebook's notes say)."""
    import statistics

    from lab.grading.report import _isolation_lines, display_width, format_points, pad

    graded = [row.result for row in rows if row.result is not None and not row.result.error]
    head = say("report.class_head", count=len(rows), seconds=f"{seconds:.1f}", jobs=jobs)
    if graded:
        scores = [r.score for r in graded]
        head += say("report.class_points", mean=format_points(statistics.fmean(scores)),
                    top=format_points(max(r.max_score for r in graded)),
                    median=format_points(statistics.median(scores)),
                    full=sum(r.full_marks for r in graded))
    codes = [gradebook.status_code(row) for row in rows]
    for code, key in (("error", "report.class_errors"), ("missing", "classrun.class_missing"),
                      ("not attempted", "classrun.class_not_attempted")):
        if codes.count(code):
            head += say(key, count=codes.count(code))
    flagged = sum(1 for r in graded if r.flag)
    if flagged:
        head += say("report.class_flagged", count=flagged)
    similar = sum(1 for r in graded if getattr(r.similarity, "flagged", False))
    if similar:
        head += say("report.class_similar", count=similar)
    names = [gradebook.display_name(row.name) for row in rows]
    width = max((display_width(n) for n in names), default=7)
    lines = []
    for name, row, code in zip(names, rows, codes, strict=True):
        r = row.result
        score = (f"{format_points(r.score)}/{format_points(r.max_score)}"
                 if code not in ("error", "missing") else "-")
        note = "; ".join(n for n in (gradebook.reason(row), gradebook.notes(row),
                                     r is not None and r.flag and say("report.note_flagged"))
                         if n)
        lines.append(f"  {pad(name, width)}  {score:>9}  {say(f'classrun.status.{code}')}"
                     + (f" ({note})" if note else ""))
    sandbox = _isolation_lines(graded[0]) if graded else []
    return "\n".join([head + ".", *sandbox, *lines])


def _similarity_module(required: bool):
    """:mod:`lab.grading.similarity` when it can run here (it needs copydetect, of the
    instructor's extra), else None; ``required`` (``--similarity-report``): a ValueError
    saying what to install instead of None."""
    import importlib

    try:
        importlib.import_module("copydetect")
        similarity = importlib.import_module("lab.grading.similarity")
    except ModuleNotFoundError as exc:
        if required:
            raise ValueError(f"--similarity-report needs the Python package {exc.name!r} (the "
                             f"lab's instructor extra: pip install 'kinematics-lab[instructor]')"
                             ) from None
        return None
    return similarity


def _find_copies(similarity, results: Sequence, keys: Sequence[str], exercises
                 ) -> tuple[dict[str, str], dict]:
    """({key: graded source} of the results that have one, find_copies' matches of them)."""
    sources = {key: r.source for key, r in zip(keys, results, strict=True)
               if r.error is None and r.source}
    return sources, similarity.find_copies(sources, exercises=sorted(set(exercises)))
