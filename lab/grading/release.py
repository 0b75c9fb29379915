"""The student versions of the exercise notebooks, and the student pack.

The instructor versions live in ``notebooks/exercises/``. In their code cells each solution is a
block of lines between two marker lines, inside the function it implements::

    def rot_x(alpha):
        \"\"\"The lecture's A_x(alpha).\"\"\"
        ### BEGIN SOLUTION
        c_a, s_a = np.cos(alpha), np.sin(alpha)
        return np.array([[1.0, 0.0, 0.0], [0.0, c_a, -s_a], [0.0, s_a, c_a]])
        ### END SOLUTION

:func:`release` writes the student version of every notebook of that folder: each block, the
markers included, becomes one line at the block's indentation,
``raise NotImplementedError("rot_x: 여기에 코드를 작성하세요")``; code cells lose their outputs and
execution counts; the notebook's metadata keeps only ``kernelspec`` and ``language_info`` and
each cell's metadata loses what a run leaves behind (``execution``, ``ExecuteTime``,
``collapsed``, ``scrolled``). Everything else (markdown, the other code cells, cell ids) is
unchanged. The notebook records the exercise it is for, from its file name ``ex<N>_*.ipynb``:
``metadata["kinematics_lab"] = {"exercise": N}`` (what ``grade`` reads when it is given no
``--exercise``).

What a student sees before acting holds no answer:

- a code cell tagged :data:`REVEAL_TAG` (the reveal after a ``predict`` prompt; the code cell
  right after a cell tagged ``predict`` counts as one) may open with
  the answer as comment lines, ``# 답: …`` and the comment lines that follow it; in the student
  version those lines leave the cell and become a markdown cell placed right after it, the
  answer folded in ``<details><summary>답과 설명 …</summary>`` (read after running), and the
  reveal's input is hidden (``"jupyter": {"source_hidden": true}`` and Colab's
  ``"cellView": "form"``, with a ``#@title`` line), since its checks state what it shows;
- cells tagged :data:`SOLUTION_TAG` (ex6's 풀이 보기: the lab's own tables) are left out;
- an answer comment (:data:`ANSWER_MARK`) anywhere else in a code cell is an error.

:func:`release_solutions` (``release --solutions DIR``) writes the after-deadline versions for
instructors to hand out later: the instructor notebooks cleaned the same way (outputs, run
metadata) with their solutions, answers and solution cells kept.

Errors (``ValueError``, naming the notebook and the cell): a marker without its partner, a
nested BEGIN, a marker line that is not exactly a marker comment, a block outside a function, a
cell that does not parse as Python before or after the replacement; an output folder inside the
source folder is refused. Nothing is written unless every notebook releases cleanly.

Beside the notebooks, :func:`release` copies the exercises' shared pages (:data:`SHARED_PAGES`,
today ``RULES.md``: the rules of every exercise, in Korean, which each exercise links as
``RULES.md``) from the source folder, byte for byte, when they are there.

Every file written here is mode 0644 and every folder created for it 0755, whatever the umask:
each file is written to a temporary file beside it and renamed into place.

The student pack
----------------
:func:`pack` (``python -m lab release --pack DIR [--zip]``) writes a folder that a student uses
without the repository, and optionally a zip of it (``DIR.zip``, holding ``DIR/``)::

    DIR/
      README.md                          for students, in Korean: Jupyter, Colab, grading
      errata.md                          the lab's errata page, notebooks/errata.md (if present)
      01_rotations.ipynb ...             the lecture notebooks, notebooks/0*.ipynb, outputs stripped
      exercises/ex1_rotations.ipynb ...  the student versions, as release writes them
      exercises/RULES.md                 the exercises' shared rules page (if present)
      kinematics_lab-<version>-py3-none-any.whl   the lab, built from the source checkout, as a
                                         student build (:func:`student_wheel`: no check marked
                                         hidden; the README says how many there are)

The layout mirrors ``notebooks/``, so the notebooks' relative links (``errata.md`` from a lecture
notebook, ``../errata.md`` and ``RULES.md`` from an exercise) resolve in the repository and in
the pack alike.
Every notebook of the pack starts (before its first code cell) with :func:`setup_cell`: when
``import lab`` fails, it installs the wheel found beside the notebook or one folder up with
``%pip install``; otherwise it does nothing. It is one top-level ``try`` statement and imports
nothing at the top level, so the grader, which keeps only imports, definitions and constants,
drops it as one statement and runs none of it. The cell is tagged :data:`SETUP_TAG`.

The wheel is built with ``python -m pip wheel --no-deps`` from a copy of the checkout (the
folder holding ``pyproject.toml`` above the ``lab`` package), so the build leaves nothing in
the source tree; a lab installed without its checkout cannot build a pack and says so.
"""

from __future__ import annotations

import ast
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import uuid
import zipfile
from pathlib import Path

import nbformat

from lab.grading.report import format_points, write_bytes_atomic

__all__ = [
    "ANSWER_MARK",
    "EXERCISES_DIR",
    "REVEAL_TAG",
    "SETUP_TAG",
    "SHARED_PAGES",
    "SOLUTION_TAG",
    "STUB",
    "clean_notebook",
    "exercise_number",
    "pack",
    "release",
    "release_notebook",
    "release_solutions",
    "setup_cell",
    "solutions_notebook",
    "source_checkout",
    "student_source",
    "student_wheel",
]

#: The ``lab`` package's folder; the source checkout is its parent (see :func:`source_checkout`).
_PACKAGE_DIR = Path(__file__).resolve().parent.parent
#: The instructor versions of the exercise notebooks.
EXERCISES_DIR = _PACKAGE_DIR.parent / "notebooks" / "exercises"
#: What replaces a solution block (at the block's indentation).
STUB = 'raise NotImplementedError("{name}: 여기에 코드를 작성하세요")'
#: The exercises' shared pages: copied as they are beside the student versions (release, pack)
#: when the instructor folder has them; the exercises link them by these names.
SHARED_PAGES = ("RULES.md",)
#: The tag of the first code cell that :func:`pack` puts in every notebook.
SETUP_TAG = "kinematics-lab-setup"
#: The tag of a predict prompt's reveal cell: its opening answer comment moves after it.
REVEAL_TAG = "reveal"
#: The tag of a cell only the after-deadline (solutions) versions hold.
SOLUTION_TAG = "solution"
#: How an answer comment starts (``# 답: …``); none is left in a student version's code.
ANSWER_MARK = "# 답"
#: The title a hidden reveal shows (Colab's form title; Jupyter shows the folded input).
REVEAL_TITLE = "#@title 확인 셀: 예측을 정한 다음 실행하세요 (코드는 숨겨 두었습니다)"
#: The summary of the folded answer placed after a reveal.
ANSWER_SUMMARY = "답과 설명 (위 셀을 실행한 다음에 열어 보세요)"
#: Released files and the folders created for them.
FILE_MODE, DIR_MODE = 0o644, 0o755

_BEGIN = re.compile(r"^(?P<indent>[ \t]*)#+[ \t]*BEGIN SOLUTION[ \t]*$")
_END = re.compile(r"^[ \t]*#+[ \t]*END SOLUTION[ \t]*$")
_MAGIC = re.compile(r"^[ \t]*[%!]")  # IPython magics and shell escapes: not Python
_NOTEBOOK_METADATA = ("kernelspec", "language_info")
_RUN_METADATA = ("execution", "ExecuteTime", "collapsed", "scrolled")
_EXERCISE_FILE = re.compile(r"ex(?P<n>[0-9]+)_.*\.ipynb")
_METADATA_KEY = "kinematics_lab"  # nb.metadata["kinematics_lab"] = {"exercise": N}
_ANSWER = re.compile(r"^[ \t]*#[ \t]*답[ \t]*[:：]")
_PREDICT_TAG = "predict"  # a predict prompt (markdown); the code cell after it is its reveal


def _parse(source: str, where: str, when: str) -> ast.Module:
    """Parse a code cell, its magic lines blanked (so that line numbers stay)."""
    masked = "\n".join("" if _MAGIC.match(line) else line for line in source.split("\n"))
    try:
        return ast.parse(masked)
    except SyntaxError as exc:
        raise ValueError(f"{where}: does not parse as Python {when} (line {exc.lineno}: "
                         f"{exc.msg})") from None


def _enclosing_function(tree: ast.Module, lineno: int) -> str | None:
    """The name of the innermost function whose body holds line ``lineno`` (1-based)."""
    name, depth = None, -1
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            if node.lineno < lineno <= (node.end_lineno or node.lineno):
                if node.col_offset > depth:  # nested deeper
                    name, depth = node.name, node.col_offset
    return name


def student_source(source: str, where: str = "cell") -> str:
    """The student version of one code cell's source: each solution block replaced by a stub.

    ``where`` names the cell in error messages (e.g. ``"ex1_rotations.ipynb, cell 6"``). A
    source without markers comes back unchanged (the same string).
    """
    lines = source.split("\n")
    blocks: list[tuple[int, int, str]] = []  # (begin, end, indentation), 0-based, inclusive
    begin: int | None = None
    indent = ""
    for k, line in enumerate(lines):
        is_begin, is_end = _BEGIN.match(line), _END.match(line)
        if is_begin:
            if begin is not None:
                raise ValueError(f"{where}: unbalanced solution markers: BEGIN SOLUTION at line "
                                 f"{k + 1} inside the block opened at line {begin + 1}")
            begin, indent = k, is_begin["indent"]
        elif is_end:
            if begin is None:
                raise ValueError(f"{where}: unbalanced solution markers: END SOLUTION at line "
                                 f"{k + 1} without a BEGIN SOLUTION before it")
            blocks.append((begin, k, indent))
            begin = None
        elif "BEGIN SOLUTION" in line or "END SOLUTION" in line:
            raise ValueError(f"{where}: line {k + 1} mentions a solution marker but is not one "
                             f"(a marker is a comment line of its own, '### BEGIN SOLUTION' or "
                             f"'### END SOLUTION'): {line.strip()!r}")
    if begin is not None:
        raise ValueError(f"{where}: unbalanced solution markers: BEGIN SOLUTION at line "
                         f"{begin + 1} has no END SOLUTION")
    if not blocks:
        return source

    tree = _parse(source, where, "(the instructor version)")
    out: list[str] = []
    previous = 0
    for first, last, indent in blocks:
        name = _enclosing_function(tree, first + 1)
        if name is None:
            raise ValueError(f"{where}: the solution block at lines {first + 1}-{last + 1} is not "
                             f"inside a function; only function bodies can be released")
        out.extend(lines[previous:first])
        out.append(indent + STUB.format(name=name))
        previous = last + 1
    out.extend(lines[previous:])
    released = "\n".join(out)
    _parse(released, where, "after its solutions were replaced")
    return released


def exercise_number(name: str) -> int | None:
    """The exercise a notebook is for, from its file name ``ex<N>_*.ipynb``; None otherwise."""
    match = _EXERCISE_FILE.fullmatch(Path(name).name)
    return int(match["n"]) if match else None


def clean_notebook(nb):
    """A copy of ``nb`` (an ``nbformat`` v4 node) as it is handed out: code cells without
    outputs and execution counts, cells without run metadata, the notebook's metadata reduced
    to ``kernelspec`` and ``language_info``."""
    clean = nbformat.from_dict(nb)  # a deep copy
    for cell in clean.cells:
        for key in _RUN_METADATA:
            cell.metadata.pop(key, None)
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
    clean.metadata = nbformat.from_dict(
        {key: nb.metadata[key] for key in _NOTEBOOK_METADATA if key in nb.metadata})
    return clean


def _tags(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def split_answer(source: str) -> tuple[str, str]:
    """(the answer, the rest) of a reveal cell's source: the answer is the opening comment
    block that starts with ``# 답:`` (up to the first line that is not a comment), as text
    without the ``#`` and the ``답:``; ("", source) when the cell does not open with one."""
    lines = source.split("\n")
    if not lines or not _ANSWER.match(lines[0]):
        return "", source
    end = 1
    while end < len(lines) and lines[end].lstrip().startswith("#"):
        end += 1
    text = [re.sub(r"^[ \t]*#[ \t]?", "", line) for line in lines[:end]]
    text[0] = _ANSWER.sub("", lines[0]).strip()
    return "\n".join(text).strip(), "\n".join(lines[end:]).lstrip("\n")


def _hidden_input(cell) -> None:
    """Fold the cell's input: JupyterLab's ``jupyter.source_hidden``, Colab's form view with a
    title line (:data:`REVEAL_TITLE`)."""
    jupyter = dict(cell.metadata.get("jupyter", {}))
    jupyter["source_hidden"] = True
    cell.metadata["jupyter"] = jupyter
    cell.metadata["cellView"] = "form"
    if not cell.source.startswith("#@title"):
        cell.source = REVEAL_TITLE + "\n" + cell.source


def _answer_cell(answer: str, reveal):
    """The markdown cell placed after a reveal: its answer, folded."""
    cell = nbformat.v4.new_markdown_cell(
        f"<details><summary>{ANSWER_SUMMARY}</summary>\n\n{answer}\n\n</details>",
        metadata={"tags": ["answer"]})
    if "id" in reveal:
        cell["id"] = (reveal["id"] + "-answer")[-64:]
    else:
        del cell["id"]
    return cell


def release_notebook(nb, name: str = "notebook"):
    """The student version of a notebook (an ``nbformat`` v4 node; a new node is returned).

    Code cells: solutions replaced (:func:`student_source`), outputs and execution counts
    removed. Every cell: run metadata removed. Cells tagged :data:`SOLUTION_TAG`: left out.
    Reveals (tagged :data:`REVEAL_TAG`, or the code cell right after a markdown cell tagged
    ``predict``): their opening answer comment (:func:`split_answer`)
    moves into a folded markdown cell after them, their input is hidden. The notebook:
    metadata reduced to ``kernelspec`` and ``language_info``, plus
    ``kinematics_lab: {"exercise": N}`` when ``name``, the notebook's file name, is
    ``ex<N>_*.ipynb``. ``name`` also names the notebook in error messages; an answer comment
    left in any other code cell is a ``ValueError``.
    """
    student = clean_notebook(nb)
    cells = []
    for k, cell in enumerate(student.cells):
        if SOLUTION_TAG in _tags(cell):
            continue
        answer = ""
        if cell.cell_type == "code":
            where = f"{name}, cell {k}"
            cell.source = student_source(cell.source, where)
            after_prompt = k > 0 and _PREDICT_TAG in _tags(student.cells[k - 1])
            if REVEAL_TAG in _tags(cell) or after_prompt:
                answer, cell.source = split_answer(cell.source)
                _hidden_input(cell)
            for n, line in enumerate(cell.source.split("\n"), 1):
                if _ANSWER.match(line):
                    raise ValueError(f"{where}: line {n} is an answer comment ({line.strip()!r}) "
                                     f"that a student would see; only the opening comment of a "
                                     f"cell tagged {REVEAL_TAG!r} may hold the answer (it moves "
                                     f"after the cell), or tag the cell {SOLUTION_TAG!r}")
        cells.append(cell)
        if answer:
            cells.append(_answer_cell(answer, cell))
    student.cells = cells
    _record_exercise(student, name)
    return student


def solutions_notebook(nb, name: str = "notebook"):
    """The after-deadline version of an instructor notebook (a new node): cleaned as
    :func:`clean_notebook`, its solutions, answers and solution cells kept, recording its
    exercise as :func:`release_notebook` does."""
    solutions = clean_notebook(nb)
    _record_exercise(solutions, name)
    return solutions


def _record_exercise(nb, name: str) -> None:
    exercise = exercise_number(name)
    if exercise is not None:
        nb.metadata[_METADATA_KEY] = nbformat.from_dict({"exercise": exercise})


def _inside(path: Path, folder: Path) -> bool:
    return path == folder or folder in path.parents


def _notebook_bytes(nb) -> bytes:
    return (nbformat.writes(nb) + "\n").encode("utf-8")


def _make_dirs(folder: Path) -> None:
    """Create ``folder`` and its missing parents, each mode 0755; existing ones are left as
    they are."""
    missing = []
    while not folder.exists() and folder != folder.parent:
        missing.append(folder)
        folder = folder.parent
    for path in reversed(missing):
        try:
            path.mkdir()
        except FileExistsError:
            continue
        os.chmod(path, DIR_MODE)


def _write(target: Path, data: bytes) -> Path:
    """Write a released file: atomically, mode 0644 (:func:`report.write_bytes_atomic`)."""
    return write_bytes_atomic(data, target)


def _exercises_dir(src_dir) -> Path:
    if src_dir is not None:
        src = Path(src_dir).resolve()
        if not src.is_dir():
            raise ValueError(f"the exercise folder {str(src)!r} does not exist")
        return src
    if not EXERCISES_DIR.is_dir():
        raise ValueError(f"the instructor notebooks are not here ({str(EXERCISES_DIR)!r}): this "
                         f"lab is installed without its source checkout; run release from a "
                         f"clone of the lab's repository, or give --src DIR")
    return EXERCISES_DIR.resolve()


def _released(src: Path, version=None) -> list[tuple[str, object]]:
    """(file name, student version) of every notebook in ``src``, sorted by name; every one
    validated before anything is written. ``version``: what makes the version
    (default :func:`release_notebook`)."""
    version = release_notebook if version is None else version
    paths = sorted(src.glob("*.ipynb"))
    if not paths:
        raise ValueError(f"no notebooks (*.ipynb) in {str(src)!r}")
    released = []
    for path in paths:
        student = version(_read_notebook(path), path.name)
        _validate(student, path.name)
        released.append((path.name, student))
    return released


def _read_notebook(path: Path):
    try:
        return nbformat.read(path, as_version=4)
    except Exception as exc:  # bad JSON, not a notebook, unreadable
        raise ValueError(f"{path.name}: cannot be read as a notebook: {exc}") from None


def _validate(nb, name: str) -> None:
    try:
        nbformat.validate(nb)
    except nbformat.ValidationError as exc:
        raise ValueError(f"{name}: the student version is not a valid notebook: "
                         f"{exc.message}") from None


def release(out_dir, src_dir=None) -> list[Path]:
    """Write the student version of every notebook in ``src_dir`` into ``out_dir``.

    ``src_dir`` defaults to :data:`EXERCISES_DIR` (``notebooks/exercises/``); ``out_dir`` is
    created if needed (mode 0755) and must not lie inside ``src_dir``. Existing files of the
    same names are replaced; each file is written mode 0644. The shared pages
    (:data:`SHARED_PAGES`) of ``src_dir`` are copied beside them. Returns the written paths:
    the notebooks sorted by name, then the shared pages. Raises ``ValueError`` for a bad
    folder, no notebooks, or a notebook that cannot be released (see the module docstring);
    nothing is written then.
    """
    return _release(out_dir, src_dir, release_notebook, "the student versions", "--out")


def release_solutions(out_dir, src_dir=None) -> list[Path]:
    """Write the after-deadline version of every notebook in ``src_dir`` into ``out_dir``
    (:func:`solutions_notebook`: solutions, answers and solution cells kept; outputs and run
    metadata stripped), with the shared pages; as :func:`release` otherwise (``release
    --solutions DIR``). For instructors to hand out once the deadline has passed."""
    return _release(out_dir, src_dir, solutions_notebook, "the solution versions",
                    "--solutions")


def _release(out_dir, src_dir, version, what: str, option: str) -> list[Path]:
    src = _exercises_dir(src_dir)
    out = Path(out_dir).resolve()
    if _inside(out, src):
        raise ValueError(f"refusing to write {what} into {str(out)!r}: it is inside "
                         f"the instructor notebooks' folder {str(src)!r}, whose files they would "
                         f"replace or sit beside; choose another {option}")
    released = _released(src, version)
    pages = _shared_pages(src)
    _make_dirs(out)
    written = [_write(out / name, _notebook_bytes(nb)) for name, nb in released]
    return written + [_write(out / page.name, page.read_bytes()) for page in pages]


def _shared_pages(src: Path) -> list[Path]:
    """The shared pages (:data:`SHARED_PAGES`) that the exercise folder ``src`` holds."""
    return [src / name for name in SHARED_PAGES if (src / name).is_file()]


# --- the student pack ------------------------------------------------------------------------

_SETUP_SOURCE = """\
# 준비 셀 (학생용 묶음이 넣은 셀): lab 이 없는 Jupyter·Colab 커널에서도 이 노트북이 돌아가게 합니다.
# lab 이 이미 설치되어 있으면 아무 일도 하지 않습니다. 없으면 이 노트북과 같은 폴더나 한 단계 위
# 폴더에 있는 휠(wheel) 파일을 %pip install 로 설치합니다.
# Colab: 먼저 왼쪽 '파일' 패널(폴더 아이콘)에 휠 파일을 업로드해 노트북 옆(/content)에 두세요.
# 채점기는 이 셀을 실행하지 않습니다 (점수와 상관없습니다).
try:
    import lab  # noqa: F401
except ModuleNotFoundError:
    import importlib
    import os

    _wheel = "WHEEL"
    _found = [p for p in (_wheel, os.path.join(os.pardir, _wheel)) if os.path.isfile(p)]
    if not _found:
        raise FileNotFoundError(f"휠 파일 {_wheel} 이 없습니다: 이 노트북과 같은 폴더나 한 단계 "
                                "위 폴더에 두세요 (Colab: 왼쪽 '파일' 패널에 업로드)") from None
    get_ipython().run_line_magic("pip", f"install {_found[0]}")  # 곧 %pip install <휠 파일>
    importlib.invalidate_caches()
    import lab  # noqa: F401

    print("lab 을 설치했습니다. 커널을 다시 시작하지 않아도 바로 쓸 수 있습니다.")"""
_WHEEL_NAME = re.compile(r"[A-Za-z0-9_.+-]+\.whl")


def setup_cell(wheel_name: str):
    """The first code cell of every notebook in the student pack (a new ``nbformat`` node).

    When ``import lab`` fails it installs ``wheel_name`` (a file name), found in the kernel's
    working folder (the notebook's, in Jupyter; ``/content`` on Colab) or its parent, with
    IPython's ``%pip install``, and then imports lab; when lab is there it does nothing (no
    output). Comments in Korean tell the student what it does and, on Colab, where to upload the
    wheel. It is pure Python in one top-level ``try`` statement, so the grader
    (:mod:`lab.grading.source`) drops it as one statement and keeps nothing of it; it carries
    the tag :data:`SETUP_TAG` and the cell id ``kinematics-lab-setup``.
    """
    if not _WHEEL_NAME.fullmatch(wheel_name):
        raise ValueError(f"not a wheel's file name: {wheel_name!r}")
    return nbformat.v4.new_code_cell(source=_SETUP_SOURCE.replace("WHEEL", wheel_name),
                                     id=SETUP_TAG, metadata={"tags": [SETUP_TAG]})


def _with_setup_cell(nb, wheel_name: str):
    """``nb`` with :func:`setup_cell` before its first code cell (replacing an earlier one)."""
    nb.cells = [c for c in nb.cells if SETUP_TAG not in c.get("metadata", {}).get("tags", [])]
    first = next((k for k, c in enumerate(nb.cells) if c.cell_type == "code"), len(nb.cells))
    cell = setup_cell(wheel_name)
    if (nb.nbformat, nb.nbformat_minor) < (4, 5):  # cell ids came with nbformat 4.5
        del cell["id"]
    nb.cells.insert(first, cell)
    return nb


def source_checkout() -> Path:
    """The lab's source checkout: the folder holding ``pyproject.toml`` (of the project
    ``kinematics-lab``) and ``notebooks/`` above the ``lab`` package. ``ValueError`` when the
    lab runs installed, without one."""
    repo = _PACKAGE_DIR.parent
    try:
        with open(repo / "pyproject.toml", "rb") as f:
            name = tomllib.load(f).get("project", {}).get("name")
    except (OSError, tomllib.TOMLDecodeError):
        name = None
    if name != "kinematics-lab" or not (repo / "notebooks").is_dir():
        raise ValueError(f"a student pack needs the lab's source checkout (the folder with "
                         f"pyproject.toml, lab/ and notebooks/): this lab is installed at "
                         f"{str(_PACKAGE_DIR)!r} without one; clone the lab's repository and run "
                         f"'python -m lab release --pack' there")
    return repo


# Not copied for the wheel's build: hidden files and folders (version control, caches, .venv),
# bytecode, earlier build output (build/ and dist/ at the top) and, wherever found, a venv.
_NOT_SOURCE = re.compile(r"\..*|__pycache__|.*\.egg-info")
_NOT_SOURCE_AT_TOP = ("build", "dist")


def build_wheel(repo: Path, dest: Path, skip: tuple[Path, ...] = ()) -> Path:
    """Build the lab's wheel from the checkout ``repo`` into the folder ``dest``; returns it.

    The build runs ``python -m pip wheel --no-deps`` (with pip's build isolation) on a copy of
    the checkout in a temporary folder, without version control, caches, virtual environments,
    earlier build output and the folders in ``skip`` (the pack being written), so that it
    leaves nothing in the source tree and cannot pick up a stale ``build/``. ``ValueError``
    when pip is missing or the build fails (with pip's last lines)."""
    import importlib.util

    if importlib.util.find_spec("pip") is None:
        raise ValueError(f"building the lab's wheel needs pip in this Python ({sys.executable}); "
                         f"install it with '{sys.executable} -m ensurepip'")
    skipped = {p.resolve() for p in skip}

    def ignore(folder: str, names: list[str]) -> set[str]:
        here = Path(folder)
        top = here.resolve() == repo.resolve()
        return {n for n in names
                if _NOT_SOURCE.fullmatch(n) or (top and n in _NOT_SOURCE_AT_TOP)
                or (here / n).resolve() in skipped or (here / n / "pyvenv.cfg").exists()}

    with tempfile.TemporaryDirectory(prefix="kinematics-lab-wheel-") as tmp:
        src, dist = Path(tmp, "src"), Path(tmp, "dist")
        shutil.copytree(repo, src, symlinks=True, ignore=ignore)
        command = [sys.executable, "-m", "pip", "--no-input", "wheel", "--no-deps", "--quiet",
                   "-w", str(dist), str(src)]
        run = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                             check=False)
        wheels = sorted(dist.glob("*.whl")) if dist.is_dir() else []
        if run.returncode != 0 or len(wheels) != 1:
            tail = "\n".join((run.stderr or run.stdout).strip().splitlines()[-15:])
            raise ValueError(f"building the lab's wheel failed ({' '.join(command[:6])} … "
                             f"{repo}: exit {run.returncode}, {len(wheels)} wheel(s)):\n{tail}")
        _make_dirs(dest)
        return _write(dest / wheels[0].name, wheels[0].read_bytes())


#: The check modules inside the wheel (see :func:`student_wheel`).
_CHECK_MODULE = re.compile(r"lab/grading/checks/[^/]+\.py")


def _hidden_marker(node: ast.expr) -> bool:
    """Whether a decorator or mark is ``pytest.mark.hidden`` (bare, called, or with a true or
    non-constant flag); ``hidden(False)`` marks a check visible."""
    func, args = (node.func, node.args) if isinstance(node, ast.Call) else (node, [])
    if ast.unparse(func) not in ("pytest.mark.hidden", "mark.hidden"):
        return False
    return not (args and isinstance(args[0], ast.Constant) and not args[0].value)


def _marks(value: ast.expr) -> list[ast.expr]:
    return list(value.elts) if isinstance(value, ast.List | ast.Tuple) else [value]


def strip_hidden_checks(source: str, where: str = "check module") -> str | None:
    """A check module's source without its checks marked hidden (``@pytest.mark.hidden``):
    each marked test function or class is cut out, decorators included, with the blank lines
    after it; everything else stays byte for byte. None when the whole module is hidden (its
    ``pytestmark`` holds the mark). ``ValueError`` when the result does not parse."""
    tree = ast.parse(source)
    defs = ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef

    def hidden(node) -> bool:
        return isinstance(node, defs) and any(_hidden_marker(d) for d in node.decorator_list)

    def span(node) -> tuple[int, int]:  # 0-based [first, last) lines, decorators included
        return min([node.lineno, *(d.lineno for d in node.decorator_list)]) - 1, node.end_lineno

    cuts: list[tuple[int, int]] = []
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "pytestmark" for t in node.targets):
            if any(_hidden_marker(m) for m in _marks(node.value)):
                return None
        if hidden(node):
            cuts.append(span(node))
        elif isinstance(node, ast.ClassDef):
            methods = [n for n in node.body if hidden(n)]
            cuts += [span(node)] if methods and len(methods) == len(node.body) else \
                [span(m) for m in methods]
    if not cuts:
        return source
    lines = source.splitlines(keepends=True)
    keep = [True] * len(lines)
    for first, last in cuts:
        while last < len(lines) and not lines[last].strip():
            last += 1
        keep[first:last] = [False] * (last - first)
    stripped = "".join(line for line, k in zip(lines, keep, strict=True) if k)
    stripped = stripped.rstrip("\n") + "\n"
    try:
        ast.parse(stripped)
    except SyntaxError as exc:
        raise ValueError(f"{where}: does not parse once its hidden checks are cut out "
                         f"(line {exc.lineno}: {exc.msg})") from None
    return stripped


def _record_hash(data: bytes) -> str:
    import base64
    import hashlib

    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"sha256={digest}"


def student_wheel(data: bytes) -> bytes:
    """The student build of the lab's wheel (its bytes): every check module
    (``lab/grading/checks/*.py``) without its checks marked hidden
    (:func:`strip_hidden_checks`; a module hidden as a whole is left out), the wheel's RECORD
    rewritten to match (hashes and sizes). Every other entry is copied as it is, with its
    date, mode and compression. The instructors' bundles (Gradescope) and ``--hidden-dir``
    keep the hidden checks; a student who runs the pack's grader sees only the visible ones."""
    import io

    changed: dict[str, bytes | None] = {}
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        infos = z.infolist()
        for info in infos:
            if _CHECK_MODULE.fullmatch(info.filename):
                text = z.read(info).decode("utf-8")
                stripped = strip_hidden_checks(text, info.filename)
                if stripped != text:
                    changed[info.filename] = None if stripped is None else \
                        stripped.encode("utf-8")
        records = [i for i in infos if i.filename.endswith(".dist-info/RECORD")]
        if len(records) != 1:
            raise ValueError(f"not a wheel: {len(records)} .dist-info/RECORD files")
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w") as out:
            for info in infos:
                if info.filename in changed and changed[info.filename] is None:
                    continue
                body = changed.get(info.filename)
                if info is records[0]:
                    body = _rewrite_record(z.read(info).decode("utf-8"), changed).encode()
                out.writestr(info, z.read(info) if body is None else body,
                             compress_type=info.compress_type)
    return buffer.getvalue()


def _rewrite_record(record: str, changed: dict[str, bytes | None]) -> str:
    """The wheel's RECORD with the changed files' hashes and sizes, the dropped files gone."""
    import csv
    import io

    rows = []
    for row in csv.reader(io.StringIO(record)):
        if not row:
            continue
        if row[0] in changed:
            body = changed[row[0]]
            if body is None:
                continue
            row = [row[0], _record_hash(body), str(len(body))]
        rows.append(row)
    text = io.StringIO()
    csv.writer(text, lineterminator="\n").writerows(rows)
    return text.getvalue()


def _title(nb, default: str) -> str:
    """The notebook's title: the first line of its first markdown cell, without the '#'s."""
    for cell in nb.cells:
        if cell.cell_type == "markdown" and cell.source.strip():
            line = cell.source.strip().splitlines()[0]
            return line.lstrip("#").strip() or default
    return default


_EXERCISE_CHECKS = re.compile(r"lab/grading/checks/test_ex(?P<n>[0-9]+)_[^/]*\.py")


def check_points(wheel: bytes) -> dict[int, dict[str, tuple[int, float]]]:
    """What the check modules of a wheel (its bytes) grade, read off their source with ``ast``:
    ``{exercise: {"visible": (checks, points), "hidden": (checks, points)}}``. A check is a
    top-level ``test_*`` function; its points are its ``pytest.mark.points(p)``, its exercise
    the module's ``pytestmark = pytest.mark.exercise(n)`` (else the file name's number), and it
    is hidden when it is marked ``pytest.mark.hidden`` (as :func:`strip_hidden_checks` reads
    it)."""
    import io

    out: dict[int, dict[str, list[float]]] = {}
    with zipfile.ZipFile(io.BytesIO(wheel)) as z:
        for name in sorted(z.namelist()):
            match = _EXERCISE_CHECKS.fullmatch(name)
            if not match:
                continue
            tree = ast.parse(z.read(name).decode("utf-8"))
            exercise, module_hidden = int(match["n"]), False
            for node in tree.body:
                if isinstance(node, ast.Assign) and any(
                        isinstance(t, ast.Name) and t.id == "pytestmark" for t in node.targets):
                    for mark in _marks(node.value):
                        module_hidden |= _hidden_marker(mark)
                        if isinstance(mark, ast.Call) and ast.unparse(mark.func).endswith(
                                "mark.exercise") and mark.args and \
                                isinstance(mark.args[0], ast.Constant):
                            exercise = int(mark.args[0].value)
            for node in tree.body:
                if not (isinstance(node, ast.FunctionDef) and node.name.startswith("test_")):
                    continue
                points = 0.0
                for d in node.decorator_list:
                    if isinstance(d, ast.Call) and ast.unparse(d.func).endswith("mark.points") \
                            and d.args and isinstance(d.args[0], ast.Constant):
                        points = float(d.args[0].value)
                hidden = module_hidden or any(_hidden_marker(d) for d in node.decorator_list)
                kind = out.setdefault(exercise, {"visible": [0, 0.0], "hidden": [0, 0.0]})
                kind["hidden" if hidden else "visible"][0] += 1
                kind["hidden" if hidden else "visible"][1] += points
    return {n: {k: (int(v[0]), v[1]) for k, v in kinds.items()}
            for n, kinds in sorted(out.items())}


def _graded_section(graded: dict[int, dict[str, tuple[int, float]]]) -> str:
    """The README's table of what is graded (from :func:`check_points`)."""
    rows = []
    for n, kinds in graded.items():
        (vc, vp), (hc, hp) = kinds["visible"], kinds["hidden"]
        rows.append(f"| 연습 {n} | {vc}개, {format_points(vp)}점 | {hc}개, {format_points(hp)}점 |")
    return "\n".join(["| 연습 | 이 묶음의 채점기에 있는 검사 | 강사만 가진 숨은 검사 |",
                      "|---|---|---|", *rows])



def student_readme(wheel_name: str, lectures: list[tuple[str, str]],
                   exercises: list[tuple[str, str]], errata: bool, rules: bool = False,
                   graded: dict | None = None) -> str:
    """The pack's README.md, in Korean: what is in it, opening the notebooks in Jupyter or
    Colab, grading one's own notebook, and what the pack holds and what is graded (the lab's
    readable reference functions and ``extract``, no answers and no hidden checks, how the
    instructor grades). ``lectures`` and ``exercises``: (file name, title); ``rules``: whether
    the pack has ``exercises/RULES.md``; ``graded``: :func:`check_points` of the instructor's
    wheel (the table of visible and hidden checks per exercise; left out when None)."""
    rows = [f"| `{name}` | {title} |" for name, title in lectures]
    rows += [f"| `exercises/{name}` | {title} |" for name, title in exercises]
    if rules:
        rows.append("| `exercises/RULES.md` | 연습 문제의 규칙: 어디에 쓰고, 무엇을 써도 되고, "
                    "어떻게 채점하는지 |")
    if errata:
        rows.append("| `errata.md` | 정오표: 강의 자료에서 틀리거나 서로 어긋난 곳과, 이 실습이 "
                    "대신 따르는 것 |")
    rows.append(f"| `{wheel_name}` | `lab` 패키지 (휠 파일): 노트북이 쓰는 기구학 라이브러리, "
                f"MuJoCo 모델, 채점기 (공개 검사만) |")
    first = exercises[0][0] if exercises else "ex1_rotations.ipynb"
    n = exercise_number(first) or 1
    table = "\n".join(rows)
    graded_table = "" if not graded else "\n" + _graded_section(graded) + "\n"
    return f"""\
# 로봇 기구학 실습: 학생용 묶음

강의 「로봇의 언어: 좌표계와 변환 마스터하기」의 실습 자료입니다. 강의 노트북으로 회전 행렬,
오일러 각, 동차 변환, DH 파라미터, 순기구학(forward kinematics)을 따라가며 MuJoCo 로 직접
확인하고, 연습 노트북에서 같은 함수를 직접 구현해 스스로 채점합니다.

| 파일 | 내용 |
|---|---|
{table}

## 노트북 열기

모든 노트북의 첫 코드 셀은 **준비 셀**입니다. `lab` 이 설치되어 있지 않으면 휠 파일을 찾아
`%pip install` 로 설치하고, 이미 설치되어 있으면 아무것도 하지 않습니다. 노트북을 열면 이 셀부터
실행하세요. 채점기는 이 셀을 실행하지 않습니다.

### 내 컴퓨터의 Jupyter

Python 3.11 이상이 필요합니다. 이 폴더에서 터미널을 열고:

```sh
python -m venv .venv
source .venv/bin/activate            # Windows: .venv\\Scripts\\activate
pip install {wheel_name} jupyter
jupyter lab
```

휠을 이렇게 미리 설치해 두면 준비 셀은 아무 일도 하지 않습니다 (`jupyter` 만 설치하고 휠 설치는
준비 셀에 맡겨도 됩니다). 강의 노트북은 이 폴더에, 연습 노트북은 `exercises/` 에 있습니다.

### Google Colab

1. Colab 에서 **파일 → 노트북 업로드** 로 노트북(예: `exercises/{first}`)을 엽니다.
2. 왼쪽 **파일** 패널(폴더 아이콘)에 `{wheel_name}` 을 업로드합니다. 노트북 옆, 즉 `/content`
   에 두면 됩니다.
3. 준비 셀을 실행합니다. 처음에는 MuJoCo 등을 내려받느라 1분쯤 걸릴 수 있습니다.

Colab 의 런타임이 새로 시작되면 업로드한 파일이 지워지므로 2–3 단계를 다시 합니다.

## 연습 문제 풀고 채점하기

연습 노트북에서 `raise NotImplementedError("...: 여기에 코드를 작성하세요")` 줄을 여러분의
코드로 바꾸고, 함수마다 붙은 자가 점검(self-check) 셀로 MuJoCo 와 비교해 봅니다.
함수의 이름과 인자는 바꾸지 마세요. 규칙은 `exercises/RULES.md` 에 한 번 정리되어 있습니다.

노트북을 저장한 뒤, lab 을 설치한 환경(위의 `.venv`)을 켠 터미널에서, **그 노트북이 있는
폴더**(`exercises/`)로 가서 채점합니다:

```sh
python -m lab grade {first}
```

`kinlab grade {first}` 도 같습니다. 채점기는 노트북에 적힌 연습 번호로 그 연습만 채점합니다
(직접 고르려면 `--exercise {n}`). 검사(check)마다 통과/실패와 이유, 그리고 흔한 실수(전치 행렬,
도(degree) 단위, 곱의 순서, standard DH 등)로 보이면 그 이름을 알려 줍니다. 채점기는 노트북에서
import, 함수 정의(def), 상수만 가져오고, 학생 코드는 `numpy` 와 표준 라이브러리만 쓸 수 있는 격리된
프로세스에서 실행합니다. 그러니 최상위에서 `lab` 이나 `mujoco` 를 import 하지 마세요.

Colab 에서는 **파일 → 다운로드 → .ipynb 다운로드** 로 저장한 노트북을 내 컴퓨터에서 채점하거나,
그 파일을 **파일** 패널에 올리고 새 코드 셀에서 `!python -m lab grade {first}` 를 실행합니다
(이 셀은 채점기가 무시합니다).

## 이 묶음에 든 것과 채점되는 것

**이 묶음에는 답이 없습니다.** 연습 노트북의 채점 함수는 비어 있습니다. 예측 문제("예측해 보세요")
아래의 확인 셀은 코드가 접혀 있고, 답과 설명은 그 아래에 접혀 있습니다. 먼저 예측하고, 셀을 실행한
다음 여세요. 힌트는 방법을 알려 줄 뿐 완성된 답을 주지 않습니다. 연습 6의 "풀이 보기"(lab이 모델에서
읽어 낸 표와 그림)는 이 묶음에 없고, 마감 뒤에 강사가 풀이판(solutions)으로 나눠 줍니다.

**이 묶음으로 계산할 수 있는 것.** 숨기지 않았으니 알아 두세요. 휠의 `lab` 패키지에는 강의 노트북이
쓰는 기구학 함수의 참고 구현(`lab.rotations`, `lab.transforms`, `lab.dh` 등)이 들어 있고 누구나 읽을
수 있습니다. `python -m lab extract`는 가지고 있는 MuJoCo 모델에서 강의의 다섯 단계로 맞는 DH 표를
읽어 냅니다. 연습의 목적은 이 함수들을 **직접** 만들어 보는 것입니다. 강사는 제출물을 서로, 그리고
lab의 소스와 비교하는 유사도 검사를 돌릴 수 있고, 옮겨 쓴 코드는 그 보고서에 드러납니다.

**채점되는 것.** 공식 점수는 강사의 채점기가 강사가 정한 연습으로 매깁니다 (노트북에 적힌 연습
번호를 따르지 않습니다). 이 묶음의 채점기에는 **공개 검사**만 있습니다. 강사의 채점기에는 같은 공개
검사에 더해, 여러분이 보지 못한 입력으로 같은 함수를 확인하는 **숨은 검사**(hidden checks)가 있고,
연습 6은 여러분이 보지 못한 로봇(그림과 치수로만 주어지는 모델)의 표로도 채점할 수 있습니다. 그러니
이 묶음에서 만점이어도 공식 점수가 만점이라는 뜻은 아닙니다: 특별한 입력만이 아니라 어떤 입력에서도
맞는 함수를 만드세요.
{graded_table}"""


_PACK_FILES = re.compile(r"README\.md|errata\.md|.*\.ipynb|.*\.whl|\.ipynb_checkpoints")
_PACK_EXERCISE_FILES = re.compile(
    "|".join([r".*\.ipynb", r"\.ipynb_checkpoints", *map(re.escape, SHARED_PAGES)]))


def _is_pack(folder: Path) -> bool:
    """Whether ``folder`` holds nothing but what a pack holds (an earlier pack, or nothing),
    so that replacing it loses nothing else."""
    for entry in folder.iterdir():
        if entry.name == "exercises" and entry.is_dir() and not entry.is_symlink():
            if not all(_PACK_EXERCISE_FILES.fullmatch(e.name) for e in entry.iterdir()):
                return False
        elif not _PACK_FILES.fullmatch(entry.name):
            return False
    return True


def _zip(folder: Path, zip_path: Path) -> Path:
    """Zip ``folder`` as ``<name>/...`` into ``zip_path`` (atomically, mode 0644); the entries
    carry modes 0644 and 0755 and a fixed date, in sorted order."""
    import io

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        entries = [folder, *sorted(folder.rglob("*"))]
        for path in entries:
            name = Path(folder.name, path.relative_to(folder)).as_posix()
            if path.is_dir():
                info = zipfile.ZipInfo(name + "/", date_time=(1980, 1, 1, 0, 0, 0))
                info.external_attr = (0o040000 | DIR_MODE) << 16 | 0x10
                z.writestr(info, b"")
            else:
                info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
                info.external_attr = (0o100000 | FILE_MODE) << 16
                info.compress_type = zipfile.ZIP_DEFLATED
                z.writestr(info, path.read_bytes())
    _make_dirs(zip_path.parent)
    return _write(zip_path, buffer.getvalue())


def pack(out_dir, *, zip_path=None, src_dir=None, notebooks_dir=None, wheel=None) -> list[Path]:
    """Write the student pack into the folder ``out_dir`` (see the module docstring).

    ``notebooks_dir`` (default: the checkout's ``notebooks/``) holds the lecture notebooks
    ``0*.ipynb`` and ``errata.md``; ``src_dir`` (default: its ``exercises/``) the instructor
    exercise notebooks; ``wheel`` an already built wheel of the lab (default: build one from the
    source checkout, :func:`build_wheel`). ``zip_path``: also write a zip of the pack there.

    ``out_dir`` must be new, empty, or an earlier pack (only README.md, errata.md, notebooks,
    wheels and ``exercises/`` with notebooks and the shared pages); it is replaced as a whole,
    once everything is ready. The exercises' shared pages (:data:`SHARED_PAGES`, from
    ``src_dir``) go into ``exercises/`` beside them. Returns the written files (the pack's,
    sorted, then the zip). ``ValueError`` for a folder that is refused, a notebook that cannot
    be released, no source checkout when one is needed, or a failed wheel build; nothing is
    written then.
    """
    out = Path(out_dir).resolve()
    zipped = Path(zip_path).resolve() if zip_path is not None else None
    repo = source_checkout() if notebooks_dir is None or wheel is None else None
    notebooks = Path(notebooks_dir).resolve() if notebooks_dir is not None else repo / "notebooks"
    src = _exercises_dir(src_dir if src_dir is not None else notebooks / "exercises")
    for folder, what in ((notebooks, "the lab's notebooks"), (src, "the instructor notebooks")):
        if _inside(out, folder) or _inside(folder, out):
            raise ValueError(f"refusing to write the student pack into {str(out)!r}: it is inside "
                             f"or around {what}' folder {str(folder)!r}; choose another folder")
    if _inside(Path.cwd().resolve(), out):
        raise ValueError(f"refusing to write the student pack into {str(out)!r}: it is the "
                         f"current folder or holds it, and the pack replaces its folder as a "
                         f"whole; choose a new folder")
    if out.exists() and not (out.is_dir() and not out.is_symlink() and _is_pack(out)):
        raise ValueError(f"refusing to write the student pack into {str(out)!r}: it exists and "
                         f"holds files that are not a student pack's; choose a new or empty "
                         f"folder")
    if zipped is not None and (_inside(zipped, out) or zipped.is_dir()):
        raise ValueError(f"the zip {str(zipped)!r} cannot be inside the pack or a folder")
    if wheel is not None and not (Path(wheel).is_file() and _WHEEL_NAME.fullmatch(
            Path(wheel).name)):
        raise ValueError(f"not a wheel file: {str(wheel)!r}")

    exercises = _released(src)
    pages = _shared_pages(src)
    lectures = []
    for path in sorted(notebooks.glob("0*.ipynb")):
        nb = clean_notebook(_read_notebook(path))
        _validate(nb, path.name)
        lectures.append((path.name, nb))
    errata = notebooks / "errata.md"

    _make_dirs(out.parent)
    staging = Path(tempfile.mkdtemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp"))
    try:
        os.chmod(staging, DIR_MODE)
        if wheel is None:
            built = build_wheel(repo, staging, skip=tuple(p for p in (out, zipped) if p))
        else:
            built = _write(staging / Path(wheel).name, Path(wheel).read_bytes())
        graded = check_points(built.read_bytes())
        _write(built, student_wheel(built.read_bytes()))  # no hidden checks for students
        _make_dirs(staging / "exercises")
        for name, nb in lectures:
            _write(staging / name, _notebook_bytes(_with_setup_cell(nb, built.name)))
        for name, nb in exercises:
            _write(staging / "exercises" / name, _notebook_bytes(_with_setup_cell(nb, built.name)))
        for page in pages:
            _write(staging / "exercises" / page.name, page.read_bytes())
        if errata.is_file():
            _write(staging / "errata.md", errata.read_bytes())
        readme = student_readme(built.name, [(n, _title(nb, n)) for n, nb in lectures],
                                [(n, _title(nb, n)) for n, nb in exercises], errata.is_file(),
                                rules=any(page.name == "RULES.md" for page in pages),
                                graded=graded)
        _write(staging / "README.md", readme.encode("utf-8"))
        _swap_into_place(staging, out)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    written = sorted(p for p in out.rglob("*") if p.is_file())
    if zipped is not None:
        written.append(_zip(out, zipped))
    return written


def _swap_into_place(staging: Path, out: Path) -> None:
    """Rename the finished ``staging`` folder to ``out``; an earlier ``out`` is removed."""
    if not out.exists():
        os.rename(staging, out)
        return
    old = out.with_name(f".{out.name}.{uuid.uuid4().hex}.old")
    os.rename(out, old)
    try:
        os.rename(staging, out)
    except BaseException:
        os.rename(old, out)
        raise
    shutil.rmtree(old, ignore_errors=True)
