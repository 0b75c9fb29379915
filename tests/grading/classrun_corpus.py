"""A small class in every layout at once, graded once per test session (issue 17).

``mixed_class`` builds a class folder whose students come in the layouts a class run reads
(lab.grading.layouts), each holding the reference solution or the solution with one file of the
wrong corpus appended (as the corpus tests do), and grades it on exercise 1 with the real
checks, 2 jobs, writing every output: the gradebook, the results folder, the feedback pages and
the class report. test_classrun, test_feedback_html and test_class_report read the same run.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
SOLUTION = HERE / "solutions" / "solution.py"
WRONG = HERE / "wrong"

#: The exercise-1 stubs as the release leaves them: an untouched notebook's functions.
STUBS = "".join(f'def {name}(*args):\n    """{name}"""\n    raise NotImplementedError('
                f'"{name}: 여기에 코드를 작성하세요")\n\n\n'
                for name in ("rot_x", "rot_y", "rot_z", "is_rotation_matrix"))

#: student -> (the path under the class folder, the wrong-corpus file appended or None, the
#: layout lab.grading.layouts must find). "" as the text: the folder holds no submission.
STUDENTS = {
    "alice": ("alice.py", None, "file"),
    "bob": ("bob/ex1_rotations.py", "transposed_rot_z", "folder"),
    "choiminji": ("choiminji_12345_67890_ex1_rotations.py", "transposed_rot_z", "canvas"),
    "Dan Kim": ("Dan Kim_23456_assignsubmission_file_/ex1.py", "degrees", "moodle"),
    "erin": ("erin/readme.txt", "", "folder"),
    "frank": ("frank.py", "stubs", "file"),
}


def student_text(wrong: str | None) -> str:
    if wrong == "stubs":
        return STUBS
    text = SOLUTION.read_text(encoding="utf-8")
    if wrong:
        text += "\n\n" + (WRONG / f"{wrong}.py").read_text(encoding="utf-8")
    return text


def build(folder: Path, students=None) -> Path:
    """Write the class folder (``students``: a subset of :data:`STUDENTS` by name)."""
    for name in students or STUDENTS:
        rel, wrong, _ = STUDENTS[name]
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("not a submission\n" if wrong == "" else student_text(wrong),
                        encoding="utf-8")
    return folder


@dataclass
class GradedClass:
    root: Path
    folder: Path
    csv: Path
    json: Path
    feedback: Path
    report: Path
    rows: list
    text: str
    ok: bool
    progress: str = ""


#: The graded class, once per session: each test module that imports the fixture holds a
#: fixture of its own, and all of them return this one run.
_GRADED: list[GradedClass] = []


@pytest.fixture(scope="session")
def mixed_class(tmp_path_factory) -> GradedClass:
    """:data:`STUDENTS` graded on exercise 1 (in Korean, 2 jobs), every output written (once
    per session, see :data:`_GRADED`)."""
    if not _GRADED:
        _GRADED.append(_grade_mixed_class(tmp_path_factory))
    return _GRADED[0]


def _grade_mixed_class(tmp_path_factory) -> GradedClass:
    from lab import locale
    from lab.grading.classrun import class_rows

    root = tmp_path_factory.mktemp("mixed_class")
    folder = build(root / "class")
    out = GradedClass(root, folder, root / "grades.csv", root / "json", root / "feedback",
                      root / "class.html", [], "", False)
    stream = io.StringIO()
    with locale.use("ko"):
        out.rows, out.text, out.ok = class_rows(
            folder, 2, out.json, out.csv, "ko", feedback_dir=out.feedback,
            report_path=out.report, exercises=[1], stream=stream)
    out.progress = stream.getvalue()
    return out
