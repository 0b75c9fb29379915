"""A class folder as instructors receive it: who the students are and which file is each one's.

:func:`class_entries` reads one folder and returns one :class:`Entry` per student, sorted by
name. It understands, in the same folder:

- **one file per student** (``alice.ipynb``, ``bob.py``): the student is the file's stem (its name
  where two files share a stem);
- **Canvas** "Download Submissions" (flat files): ``lastfirst_[late_]USERID_SUBMISSIONID_NAME``,
  e.g. ``kimminsu_12345_67890_ex1_rotations.ipynb`` or ``kimminsu_late_12345_67890_ex1-1.ipynb``
  (a resubmission: Canvas appends ``-N`` to the original name); the student is ``kimminsu``;
- **Blackboard** (flat files): ``ASSIGNMENT_USERNAME_attempt_YYYY-MM-DD-HH-MM-SS_NAME``; the
  student is ``USERNAME`` (its ``.txt`` receipt is ignored);
- **one folder per student**: the folder's name is the student (``alice/ex1.ipynb``);
- **Moodle** "Download all submissions": ``Full Name_USERID_assignsubmission_file_/NAME``; the
  student is ``Full Name`` (``…_assignsubmission_onlinetext_`` folders hold no file and are
  merged into the same student);
- **nbgrader**: ``submitted/STUDENT/ASSIGNMENT/NAME.ipynb`` (give ``submitted`` or the course
  folder that holds it); the student is ``STUDENT`` (its ``timestamp.txt`` is ignored).

A student with several candidate files (a resubmission, a helper module) is graded on one: a
notebook before a ``.py``, then the one whose name names the assignment's exercise
(``ex1…``), then the latest resubmission (Canvas's ``-N``), then the most recently modified;
:attr:`Entry.note` says which was chosen. A student folder without any notebook or ``.py`` is an
entry without a path: the gradebook's ``missing`` row.
"""

from __future__ import annotations

import os
import re
import stat
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

__all__ = ["Entry", "class_entries", "layout_of"]

SUFFIXES = (".ipynb", ".py")
#: Folders that never hold a submission (Jupyter's, Python's, the OS's).
IGNORED_DIRS = frozenset({".ipynb_checkpoints", "__pycache__", "__MACOSX", ".git"})
#: How deep below a student's folder a submission is looked for (nbgrader: STUDENT/ASSIGNMENT/).
MAX_DEPTH = 3

_CANVAS = re.compile(r"^(?P<student>[a-z0-9]+)(?:_late)?_(?P<user>\d+)_(?P<sub>\d+)_(?P<name>.+)$",
                     re.IGNORECASE)
_BLACKBOARD = re.compile(
    r"^.+?_(?P<student>[^_]+)_attempt_\d{4}-\d{2}-\d{2}-\d{2}-\d{2}-\d{2}(?:_(?P<name>.+))?$")
_MOODLE = re.compile(r"^(?P<student>.+?)_(?P<user>\d+)_assignsubmission_(?P<kind>[a-z]+)_?$")
_RESUBMISSION = re.compile(r"-(\d+)$")


@dataclass(frozen=True)
class Entry:
    """One student of a class folder: the ``name`` in the gradebook, the file graded (None: the
    student's folder holds no submission, a ``missing`` row), the ``layout`` it was found in
    (``file``, ``canvas``, ``blackboard``, ``folder``, ``moodle``, ``nbgrader``) and a ``note``
    naming the other candidate files when one of several was chosen (English, the
    instructor's)."""

    name: str
    path: Path | None
    layout: str
    note: str = ""


def _is_dir(p: Path) -> bool:
    try:
        return stat.S_ISDIR(p.lstat().st_mode)
    except OSError:
        return False


def _candidate(p: Path) -> bool:
    return p.suffix in SUFFIXES and not p.name.startswith(".") and not _is_dir(p)


def _files_below(folder: Path, depth: int = MAX_DEPTH) -> list[Path]:
    """The candidate files in ``folder`` and its subfolders (``depth`` levels, no symbolic link
    to a folder followed, Jupyter's checkpoints and hidden folders left out)."""
    out: list[Path] = []
    try:
        children = sorted(folder.iterdir())
    except OSError:
        return out
    for child in children:
        if _is_dir(child):
            if depth > 1 and child.name not in IGNORED_DIRS and not child.name.startswith("."):
                out += _files_below(child, depth - 1)
        elif _candidate(child):
            out.append(child)
    return out


def _wants(name: str, exercises: Sequence[int]) -> bool:
    """Whether a file name names one of the exercises (``ex1_rotations``, ``ex01``, ``Ex1``)."""
    return any(re.search(rf"(?i)(?<![a-z0-9])ex0*{n}(?![0-9])", name) for n in exercises)


def _choose(files: list[tuple[Path, str]], exercises: Sequence[int]) -> tuple[Path, str]:
    """The file graded of one student's candidates ((path, original name)), and a note."""
    def key(item: tuple[Path, str]):
        path, original = item
        stem = original.rsplit(".", 1)[0]
        resubmission = _RESUBMISSION.search(stem)
        try:
            mtime = path.lstat().st_mtime_ns
        except OSError:
            mtime = 0
        return (path.suffix == ".ipynb", _wants(original, exercises),
                int(resubmission.group(1)) if resubmission else 0, mtime)

    ordered = sorted(files, key=key, reverse=True)
    chosen = ordered[0][0]
    note = ""
    if len(ordered) > 1:
        others = ", ".join(p.name for p, _ in ordered[1:4]) + (" …" if len(ordered) > 4 else "")
        note = f"graded {chosen.name}; also found: {others}"
    return chosen, note


def layout_of(name: str, is_folder: bool) -> tuple[str, str, str]:
    """(the student, the layout, the original file name) a class folder's entry ``name``
    stands for."""
    if is_folder:
        m = _MOODLE.match(name)
        if m:
            return m.group("student"), "moodle", ""
        return name, "folder", ""
    m = _CANVAS.match(name)
    if m:
        return m.group("student"), "canvas", m.group("name")
    m = _BLACKBOARD.match(name)
    if m and m.group("name"):
        return m.group("student"), "blackboard", m.group("name")
    return name.rsplit(".", 1)[0], "file", name


def _nbgrader_root(folder: Path) -> Path:
    """``submitted/`` when ``folder`` is an nbgrader course folder, else ``folder``."""
    inner = folder / "submitted"
    if _is_dir(inner) and ((folder / "nbgrader_config.py").is_file()
                           or not any(_candidate(p) for p in folder.iterdir())):
        return inner
    return folder


def class_entries(folder, exercises: Sequence[int] = ()) -> list[Entry]:
    """The students of the class folder ``folder`` (see the module doc), sorted by name.

    ``exercises``: the assignment, which breaks ties between a student's files. Raises
    ValueError when ``folder`` is not a folder or holds neither a submission nor a student
    folder."""
    root = Path(folder)
    if not root.is_dir():
        raise ValueError(f"the submissions folder {str(root)!r} is not a folder")
    root = _nbgrader_root(root)
    nbgrader = root.name == "submitted"
    students: dict[str, dict] = {}
    plain: list[Path] = []
    try:
        children = sorted(root.iterdir())
    except OSError as exc:
        raise ValueError(f"cannot list the submissions folder {str(root)!r}: "
                         f"{exc.strerror or exc}") from None
    for child in children:
        if child.name.startswith(".") or child.name in IGNORED_DIRS:
            continue
        folder_entry = _is_dir(child)
        if not folder_entry and not _candidate(child):
            continue
        student, layout, original = layout_of(child.name, folder_entry)
        if nbgrader and folder_entry:
            layout = "nbgrader"
        if layout == "file":  # one file, one student: bob.py and bob.ipynb are two
            plain.append(child)
            continue
        slot = students.setdefault(student, {"layout": layout, "files": []})
        if folder_entry:
            slot["files"] += [(p, p.name) for p in _files_below(child)]
            if slot["layout"] != layout and layout != "moodle":
                slot["layout"] = layout
        else:
            slot["files"].append((child, original))
    taken = set(students)
    for path in plain:
        name = path.stem
        if name in taken or sum(p.stem == name for p in plain) > 1:
            name = path.name
        taken.add(name)
        students[name] = {"layout": "file", "files": [(path, path.name)]}
    if not students:
        raise ValueError(f"no .ipynb or .py file and no student folder in {str(folder)!r}")
    entries = []
    for student in sorted(students, key=lambda s: (s.casefold(), s)):
        slot = students[student]
        if not slot["files"]:
            entries.append(Entry(student, None, slot["layout"]))
            continue
        chosen, note = _choose(slot["files"], exercises)
        entries.append(Entry(student, Path(os.path.abspath(chosen)), slot["layout"], note))
    return entries
