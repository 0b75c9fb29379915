"""A submission's functions, extracted from a notebook or a ``.py`` file.

A student's notebook is a mixture: the functions the exercise asks for, the imports and
constants they need, and everything the student ran while working (``%matplotlib inline``,
``!pip install``, ``print(rot_x(0.1))``, a plot, a cell that no longer parses). The grader needs
only the first kind. :func:`load_submission` keeps, at the top level of each code cell,

- ``import`` and ``from ... import`` statements (``from __future__`` imports are moved to the
  top of the re-emitted module, where Python requires them);
- ``def``, ``async def`` and ``class`` statements;
- constant assignments: ``=`` or annotated assignments to plain names (or tuples of names) whose
  value contains no call, comprehension, lambda, ``await``, ``yield`` or ``:=`` (``L = 0.4``,
  ``PI = np.pi``, ``AXES = (1, 2)``);
- no-ops (a docstring or another bare constant, ``pass``), silently,

and drops everything else, listing each dropped thing in :attr:`Submission.dropped` so the
feedback can say what was not run: magics and shell lines (``%...``, ``!...``, ``x = !ls``,
``obj?``), other top-level statements, ``if __name__ == "__main__":`` blocks, and cells that do
not parse (each cell is parsed on its own, so one bad cell does not sink the rest).

Cells are numbered as the student sees them: 1-based over *all* cells of the notebook, markdown
included, in the order they stand (not Jupyter's execution counts ``[n]``, which change with every
run); line numbers are 1-based within the cell (within the file for a ``.py``).

A cell that does not parse is also recorded in :attr:`Submission.broken` (a :class:`BrokenCell`:
its number, its first line, the error and the functions it seems to define), so the feedback can
name it first, as the cause of the functions the grader then finds missing.

A notebook may record the exercise it is for in its metadata, as ``release`` writes it:
``metadata["kinematics_lab"] = {"exercise": N}`` (or a list of numbers);
:attr:`Submission.exercises` holds it (None when there is none, or for a ``.py``), and
:attr:`Submission.exercises_note` says why a record that is not a number was ignored.

This is hygiene and feedback, **not a security boundary**: decorators, default argument values
and class bodies still run when the kept code is imported. Untrusted code is only ever run by
:mod:`lab.grading.sandbox`, in an isolated worker process.

It runs in the trusted process, on any file, so everything it does is bounded: the file is
opened without following a symbolic link and read up to :data:`MAX_BYTES`, the code cells may
hold at most :data:`MAX_CODE_CHARS` characters (a ``ValueError`` for the file beyond either); a
notebook whose JSON is nested too deeply for the decoder, or a ``.py`` that Python cannot parse
because it is nested too deeply, is a ``ValueError``; such a notebook cell is a dropped cell
(the other cells are graded), and a kept statement
nested more than :data:`MAX_DEPTH` levels (or that cannot be re-emitted, such as a
40 000-digit constant) is a dropped statement, each with its reason.
"""

from __future__ import annotations

import ast
import errno
import json
import os
import re
import stat
import subprocess
import sys
import threading
from dataclasses import asdict, dataclass, replace
from pathlib import Path

__all__ = ["AST_LOCK", "MAX_BYTES", "MAX_CODE_CHARS", "MAX_DEPTH", "METADATA_KEY",
           "BrokenCell", "Submission", "check_submission_file", "load_submission"]

#: The largest submission file read (a notebook's outputs included).
MAX_BYTES = 4 * 1024 * 1024
#: The most characters of code (all code cells together) parsed; an exercise notebook's answers
#: are a few thousand. Parsing costs about 500 bytes of memory per character in the worst case.
MAX_CODE_CHARS = 256 * 1024
#: The deepest kept statement (levels of its syntax tree): re-emitting it with ``ast.unparse``
#: takes up to six Python frames per level, and must stay far from the recursion limit.
MAX_DEPTH = 100

_SNIPPET = 60  # characters of a dropped statement quoted in the feedback

#: Held around every use of :mod:`ast` in the grader's own process (it parses only the trusted
#: checks; a student's file is parsed in a process of its own, see :func:`load_submission`).
#: CPython 3.11 keeps the AST constructor's recursion depth in per-interpreter state, so two
#: threads parsing at once (a class graded ``--jobs 2``) can fail with "SystemError: AST
#: constructor recursion depth mismatch" (python/cpython#106905).
AST_LOCK = threading.RLock()
#: The notebook metadata key ``release`` writes: ``{"exercise": N}``.
METADATA_KEY = "kinematics_lab"
#: The most exercise numbers a notebook's metadata may record.
MAX_RECORDED = 32
#: The most function names guessed from one cell that does not parse.
MAX_GUESSED = 50

# Cell magics whose body is Python that IPython runs in the user namespace: the body is kept.
_PYTHON_CELL_MAGICS = frozenset({"time", "capture", "prun"})

_MAGIC_LINE = re.compile(r"^\s*[%!]")
_ASSIGN_MAGIC = re.compile(r"^\s*[A-Za-z_][\w.,\s]*=\s*[%!]")  # x = !ls, t = %timeit f()
# rot_x?  np.cos??  ?np.sin
_HELP_LINE = re.compile(r"^\s*(\?{1,2}[A-Za-z_][\w.]*|[A-Za-z_][\w.]*\?{1,2})\s*$")

# Nodes whose presence makes an assignment's value more than a constant.
_NOT_CONSTANT = (
    ast.Call,
    ast.Lambda,
    ast.ListComp,
    ast.SetComp,
    ast.DictComp,
    ast.GeneratorExp,
    ast.Await,
    ast.Yield,
    ast.YieldFrom,
    ast.NamedExpr,
)
_DEFINITIONS = (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)


@dataclass(frozen=True)
class BrokenCell:
    """A notebook cell (or a whole ``.py``: ``cell`` None) that Python cannot parse.

    ``cell``: its number, 1-based over all cells in the order they stand, markdown included;
    ``first_line``: its first non-blank line (shortened), to find it by; ``reason``: the
    parser's error, e.g. ``"SyntaxError: '(' was never closed"``; ``line`` and ``text``: the
    line (1-based within the cell) the parser stopped at and that line, when known;
    ``defines``: the functions it seems to define (its lines ``def name(`` at the left margin),
    none of which the grader can run.
    """

    cell: int | None
    first_line: str
    reason: str
    line: int | None = None
    text: str = ""
    defines: tuple[str, ...] = ()
    #: Those of ``defines`` that no other cell defines: missing from the submission.
    missing: tuple[str, ...] = ()

    @property
    def where(self) -> str:
        """``"cell 8"``, or ``"the file"`` for a ``.py``."""
        return f"cell {self.cell}" if self.cell is not None else "the file"


@dataclass(frozen=True)
class Submission:
    """What the grader runs of a submission.

    ``path`` is the submitted file, ``source`` the kept code re-emitted with :func:`ast.unparse`
    (valid Python), ``functions`` the names of the top-level functions it defines (in order of
    first definition), ``dropped`` one human-readable line per thing left out, e.g.
    ``"cell 3, line 2: %matplotlib inline (a magic)"``; ``broken`` the cells that do not parse
    (also listed in ``dropped``); ``exercises`` the exercises the notebook's metadata records
    (sorted, or None), ``exercises_note`` why a record was ignored (or None).
    """

    path: Path
    source: str
    functions: tuple[str, ...]
    dropped: tuple[str, ...]
    broken: tuple[BrokenCell, ...] = ()
    exercises: tuple[int, ...] | None = None
    exercises_note: str | None = None


def load_submission(path: str | Path) -> Submission:
    """Extract the functions of a ``.ipynb`` notebook or a ``.py`` file (see the module doc).

    Raises ``ValueError`` for a missing file, a directory, a symbolic link, a file that is
    neither a notebook nor a ``.py`` (naming the suffix), a file larger than :data:`MAX_BYTES`
    or with more than :data:`MAX_CODE_CHARS` characters of code, or a notebook that is not
    valid notebook JSON.

    The file is read and parsed in a child process (``python -I -S -B`` running this module,
    standard library only) with :data:`PARSE_LIMITS` on memory and time, so a hostile file is
    this submission's error and never the grader's (see :func:`_parse_in_this_process`).
    """
    path = Path(path)
    try:
        proc = subprocess.run([sys.executable, "-I", "-S", "-B", _THIS_FILE, os.fspath(path)],
                              stdin=subprocess.DEVNULL, capture_output=True,
                              timeout=PARSE_LIMITS["seconds"])
    except subprocess.TimeoutExpired:
        raise ValueError(f"{path.name} took more than {PARSE_LIMITS['seconds']} s to parse; "
                         f"the grader gives up on it") from None
    try:
        reply = json.loads(proc.stdout)
        if reply.get("ok") is True:
            return _submission_from_json(path, reply["submission"])
        message = str(reply["error"])
    except (ValueError, KeyError, TypeError, AttributeError):
        status = (f"signal {-proc.returncode}" if proc.returncode < 0
                  else f"exit status {proc.returncode}")
        message = (f"{path.name} could not be parsed within the grader's limits "
                   f"({PARSE_LIMITS['memory_bytes'] >> 20} MB, {PARSE_LIMITS['seconds']} s; "
                   f"the parser ended with {status})")
    raise ValueError(message)


#: The parsing process's limits: address space (bytes) and CPU and wall-clock seconds.
PARSE_LIMITS = {"memory_bytes": 1 << 30, "seconds": 20}
_THIS_FILE = os.path.abspath(__file__)


def _submission_to_json(sub: Submission) -> dict:
    return {"source": sub.source, "functions": list(sub.functions), "dropped": list(sub.dropped),
            "broken": [asdict(b) for b in sub.broken], "exercises": sub.exercises,
            "exercises_note": sub.exercises_note}


def _submission_from_json(path: Path, data: dict) -> Submission:
    broken = tuple(BrokenCell(**{k: tuple(v) if isinstance(v, list) else v
                                 for k, v in b.items()}) for b in data["broken"])
    exercises = data["exercises"]
    return Submission(path=path, source=str(data["source"]),
                      functions=tuple(map(str, data["functions"])),
                      dropped=tuple(map(str, data["dropped"])), broken=broken,
                      exercises=None if exercises is None else tuple(map(int, exercises)),
                      exercises_note=data["exercises_note"])


def _parse_in_this_process(argv: list[str]) -> int:
    """The parsing process (``python -I -S -B source.py PATH``): limits first, then
    :func:`_load`; one JSON line on stdout. Run apart from the grader because a hostile file
    can exhaust memory, and because CPython 3.11 keeps the AST constructor's recursion depth
    per interpreter: a RecursionError inside it can leave that count off balance, and every
    later parse in the process then fails with "SystemError: AST constructor recursion depth
    mismatch" (python/cpython#106905)."""
    import resource

    memory = PARSE_LIMITS["memory_bytes"]
    resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    cpu = PARSE_LIMITS["seconds"]
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    try:
        reply = {"ok": True, "submission": _submission_to_json(_load(Path(argv[1])))}
    except ValueError as exc:
        reply = {"ok": False, "error": str(exc)}
    except (MemoryError, RecursionError):
        reply = {"ok": False, "error": f"{Path(argv[1]).name} is too large or nested too "
                                       f"deeply for the grader to parse"}
    sys.stdout.write(json.dumps(reply))
    return 0


def _load(path: Path) -> Submission:
    suffix = path.suffix.lower()
    text = _read(path, suffix)
    exercises, note = None, None
    if suffix == ".ipynb":
        nb = _notebook(path, text)
        units = _notebook_cells(path, nb)
        exercises, note = _recorded_exercises(nb)
    else:
        units = [(None, text)]
    code_chars = sum(len(code) for _, code in units)
    if code_chars > MAX_CODE_CHARS:
        raise ValueError(f"{path.name} holds {code_chars} characters of code; the grader parses "
                         f"at most {MAX_CODE_CHARS}")
    future: list[ast.stmt] = []
    kept: list[ast.stmt] = []
    dropped: list[str] = []
    broken: list[BrokenCell] = []
    for cell, code in units:
        try:
            nodes = _parse_unit(cell, code, dropped, broken)
        except _Unparsable as exc:
            raise ValueError(f"{path.name} cannot be graded: {exc.reason}") from None
        for node in nodes:
            if isinstance(node, ast.ImportFrom) and node.module == "__future__":
                future.append(node)
            else:
                kept.append(node)

    functions: list[str] = []
    for node in kept:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name not in functions:
            functions.append(node.name)
    broken = [replace(b, missing=tuple(f for f in b.defines if f not in functions))
              for b in broken]
    # every kept node was re-emitted alone (_parse_unit): this cannot recurse deeper
    source = ast.unparse(ast.Module(body=_dedupe_future(future) + kept, type_ignores=[]))
    if source:
        source += "\n"
    return Submission(
        path=path, source=source, functions=tuple(functions), dropped=tuple(dropped),
        broken=tuple(broken), exercises=exercises, exercises_note=note,
    )


def _link_error(path: Path) -> ValueError:
    return ValueError(f"the submission {path} is a symbolic link; the grader reads only the "
                      f"file itself, not a link")


def check_submission_file(path: Path) -> None:
    """Raise ``ValueError`` unless ``path`` is a regular ``.ipynb`` or ``.py`` file of its own
    (a symbolic link is refused, not followed); the one check the grader and the parser share.
    """
    path = Path(path)
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        raise ValueError(f"no such submission: {path}") from None
    except OSError as exc:
        raise ValueError(f"cannot read the submission {path}: {exc.strerror}") from None
    if stat.S_ISLNK(info.st_mode):
        raise _link_error(path)
    if not stat.S_ISREG(info.st_mode):
        raise ValueError(f"the submission is not a file: {path}")
    if path.suffix.lower() not in (".ipynb", ".py"):
        shown = repr(path.suffix) if path.suffix else "no suffix"
        raise ValueError(
            f"cannot grade {path.name}: a submission is a .ipynb notebook or a .py file, "
            f"not {shown}"
        )


def _read(path: Path, suffix: str) -> str:
    """The file's text: a regular file (a symbolic link is not followed), at most
    :data:`MAX_BYTES`, UTF-8."""
    check_submission_file(path)
    try:  # O_NOFOLLOW, O_NONBLOCK: a link or a FIFO swapped in after the lstat is not opened
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise _link_error(path) from None
        raise ValueError(f"cannot read the submission {path}: {exc.strerror}") from None
    with os.fdopen(fd, "rb") as f:
        info = os.fstat(f.fileno())
        if not stat.S_ISREG(info.st_mode):
            raise ValueError(f"the submission is not a file: {path}")
        data = f.read(MAX_BYTES + 1) if info.st_size <= MAX_BYTES else b""
        size = max(len(data), info.st_size)  # a file that grows while read is caught too
    if size > MAX_BYTES:
        hint = " (clear the notebook's outputs and save it again)" if suffix == ".ipynb" else ""
        raise ValueError(f"{path.name} is {size} bytes; the grader reads submissions of at most "
                         f"{MAX_BYTES} bytes (4 MB){hint}")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path.name} is not UTF-8 text: {exc}") from None


def _notebook(path: Path, text: str) -> dict:
    """The notebook's JSON (a dict with a list of cells), or ``ValueError``."""
    try:
        nb = json.loads(text)
    except RecursionError:
        raise ValueError(f"{path.name} is not a notebook the grader can read: its JSON is "
                         f"nested too deeply") from None
    except MemoryError:
        raise ValueError(f"{path.name} is not a notebook the grader can read: its JSON needs "
                         f"too much memory") from None
    except ValueError as exc:  # JSONDecodeError, and a number with too many digits
        raise ValueError(f"{path.name} is not a notebook (invalid JSON: {exc})") from None
    cells = nb.get("cells") if isinstance(nb, dict) else None
    if not isinstance(cells, list):
        raise ValueError(f"{path.name} is not an nbformat 4 notebook (no list of cells)")
    return nb


def _exercise_number(value) -> int | None:
    if isinstance(value, int) and not isinstance(value, bool) and 0 <= value <= 10**6:
        return value
    return None


def _recorded_exercises(nb: dict) -> tuple[tuple[int, ...] | None, str | None]:
    """The exercises ``nb.metadata.kinematics_lab.exercise`` records (a number or a list of
    numbers) and, when the key is there but holds no such thing, a note saying so."""
    metadata = nb.get("metadata")
    if not isinstance(metadata, dict) or METADATA_KEY not in metadata:
        return None, None
    record = metadata[METADATA_KEY]
    value = record.get("exercise") if isinstance(record, dict) else None
    values = value if isinstance(value, list) and 0 < len(value) <= MAX_RECORDED else [value]
    numbers = [_exercise_number(v) for v in values]
    if all(n is not None for n in numbers):
        return tuple(sorted(set(numbers))), None
    return None, (f'its metadata "{METADATA_KEY}" records no exercise number (expected '
                  f'{{"exercise": N}})')


def _notebook_cells(path: Path, nb: dict) -> list[tuple[int, str]]:
    """The code cells of a notebook as (1-based position among all cells, source)."""
    cells = nb["cells"]
    out = []
    for i, cell in enumerate(cells, start=1):
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        src = cell.get("source", "")
        if isinstance(src, list):
            src = "".join(s for s in src if isinstance(s, str))
        if isinstance(src, str):
            out.append((i, src))
    return out


def _where(cell: int | None, line: int | None) -> str:
    parts = []
    if cell is not None:
        parts.append(f"cell {cell}")
    if line is not None:
        parts.append(f"line {line}")
    return ", ".join(parts)


def _snippet(text: str) -> str:
    first = text.strip().splitlines()[0].strip() if text.strip() else ""
    return first if len(first) <= _SNIPPET else first[: _SNIPPET - 1] + "…"


_LINE_BREAK = re.compile(r"\r\n?|\n")  # Python's, not str.splitlines' (form feeds, U+2028 …)


def _first_line(lines: list[str], node: ast.stmt) -> str:
    """The first line of ``node``'s source; ``lines``: the parsed code split at Python's line
    breaks, once (``ast.get_source_segment`` splits the whole code again on every call:
    quadratic for a cell of many statements)."""
    if not 0 < node.lineno <= len(lines):
        return ""
    raw = lines[node.lineno - 1].encode("utf-8")  # col_offset counts UTF-8 bytes
    end = node.end_col_offset if node.end_lineno == node.lineno else None
    return raw[node.col_offset:end].decode("utf-8", "replace")


class _Unparsable(Exception):
    """A cell Python cannot parse: ``reason`` says why; ``syntax`` when it is a syntax error
    (which blanking magics may cure); ``lineno`` and ``text``: where, when known."""

    def __init__(self, reason: str, syntax: bool, lineno: int | None = None, text: str = ""):
        super().__init__(reason)
        self.reason, self.syntax, self.lineno, self.text = reason, syntax, lineno, text


def _parse(code: str) -> ast.Module:
    """``ast.parse``, every failure as :class:`_Unparsable`: the parser's recursion and stack
    limits (``RecursionError``, ``MemoryError``) included."""
    try:
        return ast.parse(code)
    except SyntaxError as exc:
        msg = exc.msg or "invalid syntax"
        at = f" at line {exc.lineno}" if exc.lineno else ""
        text = _snippet(exc.text) if isinstance(exc.text, str) else ""
        raise _Unparsable(f"{type(exc).__name__}: {msg}{at}", syntax=True,
                          lineno=exc.lineno or None, text=text) from None
    except (RecursionError, MemoryError):
        raise _Unparsable("nested too deeply for Python's parser", syntax=False) from None
    except ValueError as exc:  # a null byte, in some Python versions
        raise _Unparsable(f"cannot be parsed: {exc}", syntax=False) from None


def _depth_over(node: ast.AST, limit: int) -> bool:
    """Whether ``node``'s syntax tree is more than ``limit`` levels deep (without recursing)."""
    stack = [(node, 1)]
    while stack:
        n, depth = stack.pop()
        if depth > limit:
            return True
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(n))
    return False


def _unemittable(node: ast.stmt) -> str | None:
    """Why the kept ``node`` cannot be re-emitted as source, or None."""
    if _depth_over(node, MAX_DEPTH):
        return f"nested more than {MAX_DEPTH} levels deep, the grader's limit"
    try:
        ast.unparse(node)
    except (RecursionError, MemoryError):  # pragma: no cover - the depth limit comes first
        return "nested too deeply for the grader"
    except ValueError:  # an integer beyond sys.get_int_max_str_digits()
        return "a number too long for the grader to write out"
    return None


# a function defined at the left margin: what a cell that does not parse seems to define
_TOP_DEF = re.compile(r"^(?:async[ \t]+)?def[ \t]+([^\W\d]\w*)[ \t]*\(", re.MULTILINE)


def _guess_defines(code: str) -> tuple[str, ...]:
    names: list[str] = []
    for match in _TOP_DEF.finditer(code):
        if match.group(1) not in names:
            names.append(match.group(1))
            if len(names) == MAX_GUESSED:
                break
    return tuple(names)


def _skip(cell: int | None, exc: _Unparsable, dropped: list[str], broken: list[BrokenCell],
          original: str) -> list[ast.stmt]:
    """Record a cell that does not parse as dropped and broken (``original``: its code as
    written); nothing of it is kept. A whole .py that the grader cannot parse for its own
    limits (not a syntax error) is the file's error: the :class:`_Unparsable` goes on to
    :func:`load_submission`."""
    if cell is None and not exc.syntax:
        raise exc
    head = f"{_where(cell, None)}: " if cell is not None else ""
    dropped.append(f"{head}{exc.reason} ({'cell' if cell is not None else 'file'} skipped)")
    broken.append(BrokenCell(cell=cell, first_line=_snippet(original), reason=exc.reason,
                             line=exc.lineno, text=exc.text,
                             defines=_guess_defines(original)))
    return []


def _parse_unit(cell: int | None, code: str, dropped: list[str],
                broken: list[BrokenCell]) -> list[ast.stmt]:
    """Parse one cell (or a whole .py); return its kept top-level nodes, record the rest."""
    original = code
    lines = code.splitlines()
    unit = "cell" if cell is not None else "file"
    if lines and lines[0].lstrip().startswith("%%"):
        magic = lines[0].strip()
        name = magic[2:].split()[0] if len(magic) > 2 else ""
        if name not in _PYTHON_CELL_MAGICS:
            dropped.append(f"{_where(cell, 1)}: {_snippet(magic)} (a cell magic; {unit} skipped)")
            return []
        dropped.append(f"{_where(cell, 1)}: {_snippet(magic)} (a cell magic; its body is kept)")
        lines[0] = ""
        code = "\n".join(lines)

    try:
        tree = _parse(code)
    except _Unparsable as first:
        if not first.syntax:
            return _skip(cell, first, dropped, broken, original)
        # Only now look for magics: a line starting with % or ! cannot start a Python statement,
        # so a cell that parses has none outside string literals. Blank them (keeping line
        # numbers) and try again.
        blanked = []
        for n, line in enumerate(lines, start=1):
            reason = None
            if _MAGIC_LINE.match(line):
                reason = "a shell command" if line.lstrip().startswith("!") else "a magic"
            elif _ASSIGN_MAGIC.match(line):
                reason = "a magic"
            elif _HELP_LINE.match(line):
                reason = "a help request"
            if reason:
                dropped.append(f"{_where(cell, n)}: {_snippet(line)} ({reason})")
                blanked.append("")
            else:
                blanked.append(line)
        code = "\n".join(blanked)
        try:
            tree = _parse(code)
        except _Unparsable as exc:
            return _skip(cell, exc, dropped, broken, original)

    kept = []
    lines = _LINE_BREAK.split(code)
    for node in tree.body:
        reason = _drop_reason(node)
        if reason is None:
            reason = _unemittable(node)
        if reason is None:
            kept.append(node)
        elif reason:  # "" means a silent no-op
            text = _snippet(_first_line(lines, node))
            dropped.append(f"{_where(cell, node.lineno)}: {text} ({reason})")
    return kept


def _drop_reason(node: ast.stmt) -> str | None:
    """None to keep the node; "" to keep a no-op silently; else why it is dropped."""
    if isinstance(node, (ast.Import, ast.ImportFrom, *_DEFINITIONS)):
        return None
    if isinstance(node, ast.Pass) or (
        isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)
    ):
        return None
    if isinstance(node, ast.Assign) and all(_plain_target(t) for t in node.targets):
        return None if _constant(node.value) else "a top-level statement"
    if isinstance(node, ast.AnnAssign) and _plain_target(node.target):
        return None if node.value is None or _constant(node.value) else "a top-level statement"
    if isinstance(node, ast.If) and _is_main_guard(node.test):
        return 'an if __name__ == "__main__" block'
    return "a top-level statement"


def _plain_target(target: ast.expr) -> bool:
    if isinstance(target, ast.Name):
        return True
    if isinstance(target, ast.Tuple | ast.List):
        return all(_plain_target(t) for t in target.elts)
    if isinstance(target, ast.Starred):
        return _plain_target(target.value)
    return False


def _constant(value: ast.expr) -> bool:
    return not any(isinstance(n, _NOT_CONSTANT) for n in ast.walk(value))


def _is_main_guard(test: ast.expr) -> bool:
    if not (isinstance(test, ast.Compare) and len(test.ops) == 1):
        return False
    if not isinstance(test.ops[0], ast.Eq):
        return False
    sides = [test.left, test.comparators[0]]
    names = [s for s in sides if isinstance(s, ast.Name) and s.id == "__name__"]
    consts = [s for s in sides if isinstance(s, ast.Constant) and s.value == "__main__"]
    return len(names) == 1 and len(consts) == 1


def _dedupe_future(nodes: list[ast.stmt]) -> list[ast.stmt]:
    names: list[str] = []
    for node in nodes:
        assert isinstance(node, ast.ImportFrom)
        for alias in node.names:
            if alias.name not in names:
                names.append(alias.name)
    if not names:
        return []
    return [ast.ImportFrom(module="__future__", names=[ast.alias(n) for n in names], level=0)]


if __name__ == "__main__":
    sys.exit(_parse_in_this_process(sys.argv))
