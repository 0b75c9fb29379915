"""lab.grading.layouts: who the students of a class folder are, in each layout instructors get.

Oracle: the naming conventions of the exports, as their documentation describes them:
- Canvas "Download Submissions": flat files ``lastfirst_[late_]USERID_SUBMISSIONID_NAME``
  (a resubmission's original name gets ``-N``);
- Moodle "Download all submissions": one folder per student and plugin,
  ``Full Name_USERID_assignsubmission_file_`` (``…_onlinetext_`` for online text);
- Blackboard: ``ASSIGNMENT_USERNAME_attempt_YYYY-MM-DD-HH-MM-SS_NAME`` plus a ``.txt`` receipt;
- nbgrader: ``submitted/STUDENT/ASSIGNMENT/NAME.ipynb`` with ``timestamp.txt``.
The fixtures are written here in those layouts; no grading runs (fast).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from lab.grading.layouts import class_entries


def touch(root: Path, *names: str) -> None:
    for name in names:
        p = root / name
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text("x = 1\n")


def table(folder, exercises=(1,)) -> dict:
    return {e.name: (e.path.relative_to(folder).as_posix() if e.path else None, e.layout)
            for e in class_entries(folder, exercises)}


def test_one_file_per_student(tmp_path):
    """Oracle: the files written here: each is a student named by its stem; a .txt and a
    hidden file are none; two files of one stem are two students named by their file names."""
    touch(tmp_path, "alice.ipynb", "bob.py", "notes.txt", ".hidden.py", "carl.py", "carl.ipynb")
    assert table(tmp_path) == {"alice": ("alice.ipynb", "file"), "bob": ("bob.py", "file"),
                               "carl.ipynb": ("carl.ipynb", "file"),
                               "carl.py": ("carl.py", "file")}


def test_one_folder_per_student_and_a_missing_one(tmp_path):
    """Oracle: the folders written here: the folder's name is the student, the notebook is
    chosen over a helper .py, Jupyter's checkpoints are skipped, an empty folder is missing."""
    touch(tmp_path, "alice/ex1_rotations.ipynb", "alice/helper.py",
          "alice/.ipynb_checkpoints/ex1_rotations-checkpoint.ipynb", "bob/work/ex1.py",
          "carol/README.txt")
    (tmp_path / "dave").mkdir()
    assert table(tmp_path) == {"alice": ("alice/ex1_rotations.ipynb", "folder"),
                               "bob": ("bob/work/ex1.py", "folder"),
                               "carol": (None, "folder"), "dave": (None, "folder")}
    alice = next(e for e in class_entries(tmp_path, (1,)) if e.name == "alice")
    assert "helper.py" in alice.note


def test_canvas_download(tmp_path):
    """Oracle: Canvas's file names: the student is the lastfirst part; a late flag and a
    resubmission (-1) are the same student, the latest resubmission is graded."""
    touch(tmp_path, "kimminsu_12345_67890_ex1_rotations.ipynb",
          "kimminsu_late_12345_67999_ex1_rotations-1.ipynb",
          "leejiwoo_23456_78901_ex1.py")
    assert table(tmp_path) == {
        "kimminsu": ("kimminsu_late_12345_67999_ex1_rotations-1.ipynb", "canvas"),
        "leejiwoo": ("leejiwoo_23456_78901_ex1.py", "canvas")}


def test_moodle_download(tmp_path):
    """Oracle: Moodle's folder names: the student is the full name before the user id; the
    online-text folder of the same student adds no second row; an empty file folder is
    missing."""
    touch(tmp_path, "Kim Minsu_12345_assignsubmission_file_/ex1_rotations.ipynb",
          "Kim Minsu_12345_assignsubmission_onlinetext_/onlinetext.html",
          "Lee Jiwoo_23456_assignsubmission_file_/ex1.py")
    (tmp_path / "Park Seoyeon_34567_assignsubmission_file_").mkdir()
    assert table(tmp_path) == {
        "Kim Minsu": ("Kim Minsu_12345_assignsubmission_file_/ex1_rotations.ipynb", "moodle"),
        "Lee Jiwoo": ("Lee Jiwoo_23456_assignsubmission_file_/ex1.py", "moodle"),
        "Park Seoyeon": (None, "moodle")}


def test_blackboard_download(tmp_path):
    """Oracle: Blackboard's file names: the student is the user name before ``_attempt_``; the
    receipt .txt is no submission."""
    touch(tmp_path, "Ex1_kimminsu_attempt_2026-03-02-10-15-00_ex1_rotations.ipynb",
          "Ex1_kimminsu_attempt_2026-03-02-10-15-00.txt")
    assert table(tmp_path) == {
        "kimminsu": ("Ex1_kimminsu_attempt_2026-03-02-10-15-00_ex1_rotations.ipynb",
                     "blackboard")}


@pytest.mark.parametrize("give", ["course", "submitted"])
def test_nbgrader_submitted(tmp_path, give):
    """Oracle: nbgrader's exchange layout: submitted/STUDENT/ASSIGNMENT/NAME.ipynb; the course
    folder (with its nbgrader_config.py) or its submitted/ folder may be given; timestamp.txt
    is no submission; the file naming the assignment's exercise is chosen over another
    assignment's."""
    touch(tmp_path, "submitted/kim/ps1/ex1_rotations.ipynb", "submitted/kim/ps1/timestamp.txt",
          "submitted/kim/ps2/ex2_euler.ipynb", "submitted/lee/ps1/timestamp.txt",
          "source/ps1/ex1_rotations.ipynb", "nbgrader_config.py")
    folder = tmp_path / "submitted" if give == "submitted" else tmp_path
    got = {e.name: (e.path.relative_to(tmp_path).as_posix() if e.path else None, e.layout)
           for e in class_entries(folder, (1,))}
    assert got == {"kim": ("submitted/kim/ps1/ex1_rotations.ipynb", "nbgrader"),
                   "lee": (None, "nbgrader")}


def test_not_a_class_folder(tmp_path):
    """Oracle: the folder written here holds neither a submission nor a student folder."""
    touch(tmp_path, "notes.txt")
    with pytest.raises(ValueError, match=r"no \.ipynb or \.py file and no student folder"):
        class_entries(tmp_path)
    with pytest.raises(ValueError, match="is not a folder"):
        class_entries(tmp_path / "notes.txt")
