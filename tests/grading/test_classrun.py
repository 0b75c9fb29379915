"""lab.grading.classrun: a class run graded end to end in each layout, stopped with SIGINT and
resumed, its gradebook read back as a spreadsheet would (issue 17, items 1, 2 and 5).

Oracles: the reference solution (every check passes: full marks), the wrong corpus (its file
appended to the solution loses points), the released stubs (no attempt), the folders written
here (who is missing), Python's csv module reading the gradebook with its BOM (utf-8-sig), and
an uninterrupted run of the same students (mixed_class) for the resumed run's scores.
"""

from __future__ import annotations

import csv
import io
import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from classrun_corpus import SOLUTION, STUDENTS, build, mixed_class  # noqa: F401 (a fixture)

from lab.grading import gradebook
from lab.grading.classrun import _Progress, progress_path
from lab.grading.gradebook import ClassRow

pytestmark = pytest.mark.timeout(300)


def rows_of(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(path.read_text(encoding="utf-8-sig"))))


def test_a_class_in_every_layout_is_graded(mixed_class):  # noqa: F811
    """Oracle: the students written by classrun_corpus: the solution scores 10/10, the
    solution with a wrong-corpus file is partial (the same file in two layouts the same score),
    the stubs are not attempted, the folder holding only a readme is missing, each under the
    name its layout gives."""
    by_name = {row.name: row for row in mixed_class.rows}
    assert sorted(by_name) == sorted(STUDENTS)
    status = {name: gradebook.status_code(row) for name, row in by_name.items()}
    assert status == {"alice": "full marks", "bob": "partial", "choiminji": "partial",
                      "Dan Kim": "partial", "erin": "missing", "frank": "not attempted"}
    assert by_name["alice"].result.score == by_name["alice"].result.max_score == 10
    assert by_name["bob"].result.score == by_name["choiminji"].result.score < 10
    assert by_name["frank"].result.score == 0
    assert mixed_class.ok  # a missing student is no grading error
    for name in ("alice", "bob", "choiminji", "Dan Kim", "frank"):
        data = json.loads((mixed_class.json / f"{name}.json").read_text(encoding="utf-8"))
        assert data["score"] == pytest.approx(by_name[name].result.score, abs=1e-4)
    assert sorted(p.stem for p in mixed_class.feedback.iterdir()) == sorted(STUDENTS)


def test_the_gradebook_reads_right_in_a_spreadsheet(mixed_class):  # noqa: F811
    """Oracle: Python's csv with the BOM stripped (utf-8-sig) and the statuses above: a missing
    row's score cells are empty and its reason (Korean) names the folder; a graded row's cells
    are its scores; no note repeats what the scores say; no incomplete marker in a finished
    run."""
    raw = mixed_class.csv.read_bytes()
    assert raw.startswith(b"\xef\xbb\xbf") and not raw.startswith(b"\xef\xbb\xbf\xef\xbb\xbf")
    rows = {r["student"]: r for r in rows_of(mixed_class.csv)}
    assert list(next(iter(rows.values()))) == ["student", "total", "max", "ex1", "status",
                                                "reason", "flag", "similarity", "notes"]
    erin = rows["erin"]
    assert (erin["total"], erin["max"], erin["ex1"], erin["status"]) == ("", "", "", "missing")
    assert "erin" in erin["reason"] and "제출물이 없습니다" in erin["reason"]
    assert (rows["alice"]["total"], rows["alice"]["max"], rows["alice"]["ex1"]) == ("10",) * 3
    assert rows["frank"]["status"] == "not attempted" and rows["frank"]["total"] == "0"
    assert all(r["notes"] == "" for r in rows.values()), rows  # nothing dropped, none broken
    assert gradebook.INCOMPLETE not in {r["status"] for r in rows.values()}
    assert not progress_path(mixed_class.csv).exists()


def test_the_progress_is_one_line_per_student_off_a_terminal(mixed_class):  # noqa: F811
    """Oracle: the class's size: one plain line per student, each with its name, its score
    and its time, numbered 1..N."""
    lines = mixed_class.progress.splitlines()
    assert len(lines) == len(STUDENTS)
    for k, line in enumerate(lines, 1):
        assert line.startswith(f"[{k}/{len(STUDENTS)}] ") and line.endswith("초"), line
    assert any("alice" in line and "10/10" in line for line in lines)


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_the_progress_is_a_bar_on_a_terminal():
    """Oracle: tqdm's own rendering: on a terminal a bar with the count and the last student
    beside it, not one line per student."""
    from lab.grading.grader import GradeResult

    out = _Terminal()
    progress = _Progress(3, out)
    progress.done(ClassRow("mina", GradeResult(submission=Path("mina.py"))), 1.25)
    progress.close()
    text = out.getvalue()
    assert "1/3" in text and "mina" in text and "1.2" in text and "|" in text
    assert "[1/3] mina" not in text


def test_an_nbgrader_class_is_graded(tmp_path, capsys):
    """Oracle: nbgrader's submitted/STUDENT/ASSIGNMENT/ layout written here: the solution under
    gina's assignment folder is full marks, hana's folder with only timestamp.txt is missing
    (exit 0: nothing failed to grade)."""
    from lab.__main__ import main

    course = tmp_path / "course"
    sub = course / "submitted" / "gina" / "ps1" / "ex1_rotations.py"
    sub.parent.mkdir(parents=True)
    sub.write_text(SOLUTION.read_text(encoding="utf-8"), encoding="utf-8")
    (course / "submitted" / "hana" / "ps1").mkdir(parents=True)
    (course / "submitted" / "hana" / "ps1" / "timestamp.txt").write_text("2026-03-02\n")
    book = tmp_path / "grades.csv"
    assert main(["grade", str(course), "--exercise", "1", "--csv", str(book)]) == 0
    rows = {r["student"]: (r["total"], r["status"]) for r in rows_of(book)}
    assert rows == {"gina": ("10", "full marks"), "hana": ("", "missing")}
    out = capsys.readouterr().out
    assert "미제출" in out and "gina" in out


@pytest.mark.parametrize("option, make, words", [
    ("--report", lambda root: root / "no" / "such" / "class.html", "could not write"),
    ("--feedback", lambda root: (root / "f.txt").write_text("x") and root / "f.txt",
     "is a file; give a folder"),
])
def test_output_paths_are_checked_before_grading(tmp_path, capsys, monkeypatch, option, make,
                                                 words):
    """Oracle: the file system written here and a grade() that must not be called: a class
    report in a folder that does not exist, a feedback folder that is a file: exit 2 before
    anything is graded."""
    from lab.__main__ import main
    from lab.grading import grader

    monkeypatch.setattr(grader, "grade", lambda *a, **k: pytest.fail("graded"))
    build(tmp_path / "class", ["alice"])
    assert main(["grade", str(tmp_path / "class"), "--exercise", "1", option,
                 str(make(tmp_path))]) == 2
    assert words in capsys.readouterr().err


def _grader_processes(folder: Path) -> list[int]:
    """The pids of processes whose command line names a file of ``folder`` (check runs)."""
    found = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                cmd = Path(f"/proc/{pid}/cmdline").read_bytes()
            except OSError:
                continue
            if os.fsencode(str(folder)) in cmd and b"--submission" in cmd:
                found.append(int(pid))
    return found


def test_sigint_leaves_a_valid_partial_gradebook_and_resume_completes_it(
        tmp_path, mixed_class):  # noqa: F811
    """Oracle: an uninterrupted run of the same students (mixed_class) and Python's csv.
    SIGINT is sent when the gradebook first holds k rows (k drawn at random: an event, not a
    sleep): the run exits within 2 s with code 130 and one line, no traceback; the gradebook
    parses, holds the finished rows and an incomplete marker; no check run is left behind.
    --resume grades the rest: the same scores as the uninterrupted run, no marker left."""
    names = ["alice", "bob", "choiminji", "Dan Kim"]
    folder = build(tmp_path / "class", names)
    book = tmp_path / "grades.csv"
    k = random.Random().randint(1, 2)
    cmd = [sys.executable, "-I", "-m", "lab", "grade", str(folder), "--exercise", "1",
           "--jobs", "2", "--csv", str(book)]
    proc = subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and proc.poll() is None:
            if book.exists() and len(rows_of(book)) - 1 >= k:  # the rows and the marker
                break
            time.sleep(0.02)
        assert proc.poll() is None, "the run ended before it could be interrupted"
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
        elapsed = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            proc.kill()
    assert elapsed <= 2.0, f"stopped {elapsed:.2f} s after SIGINT (k={k})"
    assert proc.returncode == 130, (proc.returncode, err)
    assert "Traceback" not in err and out == ""
    last = err.strip().splitlines()[-1]
    assert last.startswith("중단했습니다") and "--resume" in last, err
    rows = rows_of(book)
    assert rows[-1]["status"] == gradebook.INCOMPLETE
    done = {r["student"]: r["total"] for r in rows[:-1]}
    assert k <= len(done) < len(names), (k, done)
    assert not _grader_processes(folder)

    resumed = subprocess.run([*cmd, "--resume"], cwd=tmp_path, capture_output=True, text=True,
                             timeout=240)
    assert resumed.returncode == 0, resumed.stderr
    assert f"{len(done)}명은 성적표에 이미 있고" in resumed.stderr
    assert resumed.stderr.count("초\n") == len(names) - len(done)  # only the rest graded
    final = {r["student"]: r for r in rows_of(book)}
    uninterrupted = {row.name: row.result for row in mixed_class.rows if row.name in names}
    assert sorted(final) == sorted(names)
    for name, r in final.items():
        assert float(r["total"]) == pytest.approx(uninterrupted[name].score, abs=0.006), name
        assert r["status"] == ("full marks" if uninterrupted[name].full_marks else "partial")
    for name, total in done.items():
        assert final[name]["total"] == total  # kept, not regraded
    assert not progress_path(book).exists()
