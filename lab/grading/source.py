"""A submission's functions, extracted from a notebook or a ``.py`` file.

A student's notebook is a mixture: the functions the exercise asks for, the imports and
constants they need, and everything the student ran while working (``%matplotlib inline``,
``!pip install``, ``print(rot_x(0.1))``, a plot, a cell that no longer parses). The grader needs
only the first kind. :func:`load_submission` keeps, at the top level of each code cell,

- ``import`` and ``from ... import`` statements of the student runtime's modules: the standard
  library and numpy (``from __future__`` imports are moved to the top of the re-emitted module,
  where Python requires them). An import of anything else (``import lab``, ``from lab.rotations
  import rot_x``, ``import mujoco``, ``matplotlib``, ``ipywidgets``, ``IPython``: the
  notebook's self-checks) is not there when grading; it is left out and listed in
  :attr:`Submission.excluded` (the report says once why), so that it does not make the import
  of the whole submission fail;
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
``metadata["kinematics_lab"] = {"exercise": N}`` (N a whole number from 0 to 1 000 000, or a
list of at most :data:`MAX_RECORDED` such numbers);
:attr:`Submission.exercises` holds it (None when there is none, or for a ``.py``), and
:attr:`Submission.exercises_note` says why a record that is not a number was ignored.

Every message is a key of :mod:`lab.locale` (area ``source``): the parsing process, which
imports nothing but the standard library, sends keys and fields; :func:`load_submission`
renders them in the language in use (``dropped``, ``excluded``, a :class:`BrokenCell`'s
``reason``, ``exercises_note`` and the ``ValueError`` messages are text in that language).

This is hygiene and feedback, **not a security boundary**: decorators, default argument values
and class bodies still run when the kept code is imported. Untrusted code is only ever run by
:mod:`lab.grading.isolation.sandbox`, in an isolated worker process.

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
           "RUNTIME_MODULES", "BrokenCell", "Submission", "check_submission_file",
           "load_submission"]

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
#: The top-level modules beyond the standard library that the student's process can import
#: (the student runtime: :mod:`lab.grading.isolation.sandbox`); an import of any other module is
#: left out.
RUNTIME_MODULES = frozenset({"numpy"})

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


# ---------------------------------------------------------------------------- messages
# The parsing process cannot import lab.locale (it runs with the standard library only): it
# sends {"key": …, "fields": {…}} (a field may be such a message too), rendered by the parent.


def _msg(key: str, /, **fields) -> dict:
    return {"key": key, "fields": fields}


def _render(message) -> str:
    """A message of :func:`_msg` as text in the language in use (a str stays as it is)."""
    if not isinstance(message, dict) or "key" not in message:
        return str(message)
    fields = {k: _render(v) for k, v in message.get("fields", {}).items()}
    try:
        from lab.locale import say
    except ImportError:  # the parsing process: never shown, the parent renders the message
        return f"{message['key']} {fields}"
    return say(message["key"], **fields)


class _Failure(ValueError):
    """A ``ValueError`` whose text is a :mod:`lab.locale` message (rendered when shown)."""

    def __init__(self, key: str, /, **fields):
        self.message = _msg(key, **fields)
        super().__init__(key)

    def __str__(self) -> str:
        return _render(self.message)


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
        """``"cell 8"``, or ``"the file"`` for a ``.py`` (in the language in use)."""
        return _render(_msg("report.source.cell", cell=self.cell) if self.cell is not None
                       else _msg("report.source.the_file"))


@dataclass(frozen=True)
class Submission:
    """What the grader runs of a submission.

    ``path`` is the submitted file, ``source`` the kept code re-emitted with :func:`ast.unparse`
    (valid Python), ``functions`` the names of the top-level functions it defines (in order of
    first definition), ``dropped`` one human-readable line per thing left out, e.g.
    ``"cell 3, line 2: %matplotlib inline (a magic)"``; ``broken`` the cells that do not parse
    (also listed in ``dropped``); ``exercises`` the exercises the notebook's metadata records
    (sorted, or None), ``exercises_note`` why a record was ignored (or None); ``excluded``
    the imports left out because the student runtime has no such module (``"cell 2, line 1:
    import lab"``), ``excluded_names`` the names they would have bound (``lab``, ``rot_x``).
    """

    path: Path
    source: str
    functions: tuple[str, ...]
    dropped: tuple[str, ...]
    broken: tuple[BrokenCell, ...] = ()
    exercises: tuple[int, ...] | None = None
    exercises_note: str | None = None
    excluded: tuple[str, ...] = ()
    excluded_names: tuple[str, ...] = ()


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
        raise _Failure("report.source.parse_timeout", name=path.name,
                       seconds=PARSE_LIMITS["seconds"]) from None
    try:
        reply = json.loads(proc.stdout)
        if reply.get("ok") is True:
            return _submission_from_json(path, reply["submission"])
        message = _render(reply["error"])
    except (ValueError, KeyError, TypeError, AttributeError):
        status = (_msg("report.source.status_signal", signal=-proc.returncode)
                  if proc.returncode < 0
                  else _msg("report.source.status_exit", code=proc.returncode))
        message = _render(_msg("report.source.parse_limits", name=path.name,
                               mb=PARSE_LIMITS["memory_bytes"] >> 20,
                               seconds=PARSE_LIMITS["seconds"], status=status))
    raise ValueError(message)


#: The parsing process's limits: address space (bytes) and CPU and wall-clock seconds.
PARSE_LIMITS = {"memory_bytes": 1 << 30, "seconds": 20}
_THIS_FILE = os.path.abspath(__file__)


def _submission_to_json(sub: Submission) -> dict:
    return {"source": sub.source, "functions": list(sub.functions), "dropped": list(sub.dropped),
            "broken": [asdict(b) for b in sub.broken], "exercises": sub.exercises,
            "exercises_note": sub.exercises_note, "excluded": list(sub.excluded),
            "excluded_names": list(sub.excluded_names)}


def _submission_from_json(path: Path, data: dict) -> Submission:
    """The parsing process's reply as a :class:`Submission`, its messages rendered."""
    broken = tuple(BrokenCell(**{k: _render(v) if k == "reason" else
                                 tuple(v) if isinstance(v, list) else v
                                 for k, v in b.items()}) for b in data["broken"])
    exercises = data["exercises"]
    note = data["exercises_note"]
    return Submission(path=path, source=str(data["source"]),
                      functions=tuple(map(str, data["functions"])),
                      dropped=tuple(map(_render, data["dropped"])), broken=broken,
                      exercises=None if exercises is None else tuple(map(int, exercises)),
                      exercises_note=None if note is None else _render(note),
                      excluded=tuple(map(_render, data.get("excluded", ()))),
                      excluded_names=tuple(map(str, data.get("excluded_names", ()))))


def _parse_in_this_process(argv: list[str]) -> int:
    """The parsing process (``python -I -S -B source.py PATH``): limits first, then
    :func:`_load`; one JSON line on stdout. Run apart from the grader because a hostile file
    can exhaust memory, and because CPython 3.11 keeps the AST constructor's recursion depth
    per interpreter: a RecursionError inside it can leave that count off balance, and every
    later parse in the process then fails with "SystemError: AST constructor recursion depth
    mismatch" (python/cpython#106905)."""
    try:
        import resource
    except ImportError:  # not POSIX (Windows): parsed without the limits
        resource = None
    if resource is not None:
        memory = PARSE_LIMITS["memory_bytes"]
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
        cpu = PARSE_LIMITS["seconds"]
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    try:
        reply = {"ok": True, "submission": _submission_to_json(_load(Path(argv[1])))}
    except _Failure as exc:
        reply = {"ok": False, "error": exc.message}
    except ValueError as exc:
        reply = {"ok": False, "error": str(exc)}
    except (MemoryError, RecursionError):
        reply = {"ok": False, "error": _msg("report.source.too_large_to_parse",
                                            name=Path(argv[1]).name)}
    sys.stdout.write(json.dumps(reply))
    return 0


def _load(path: Path) -> Submission:
    suffix = path.suffix.lower()
    text = _read(path, suffix)
    exercises, note = None, None
    if suffix == ".ipynb":
        nb = _notebook(path, text)
        units = _notebook_cells(nb)
        exercises, note = _recorded_exercises(nb)
    else:
        units = [(None, text)]
    code_chars = sum(len(code) for _, code in units)
    if code_chars > MAX_CODE_CHARS:
        raise _Failure("report.source.too_much_code", name=path.name, chars=code_chars,
                       limit=MAX_CODE_CHARS)
    future: list[ast.stmt] = []
    kept: list[ast.stmt] = []
    dropped: list = []
    broken: list[BrokenCell] = []
    excluded: list = []
    excluded_names: list[str] = []
    for cell, code in units:
        try:
            nodes = _parse_unit(cell, code, dropped, broken)
        except _Unparsable as exc:
            raise _Failure("report.source.cannot_be_graded", name=path.name, reason=exc.reason) \
                from None
        for node, line in nodes:
            if isinstance(node, ast.ImportFrom) and node.module == "__future__":
                future.append(node)
            elif isinstance(node, ast.Import | ast.ImportFrom) and _outside_runtime(node):
                excluded.append(_msg("report.source.dropped", where=_where(cell, node.lineno),
                                     text=_snippet(line)))
                inside = [alias for alias in node.names if isinstance(node, ast.Import)
                          and not _outside_runtime(ast.Import(names=[alias]))]
                if inside:  # import os, lab: os is kept
                    kept.append(ast.copy_location(ast.Import(names=inside), node))
                left_out = ast.Import(names=[a for a in node.names if a not in inside]) \
                    if inside else node
                excluded_names.extend(n for n in _bound_names(left_out)
                                      if n not in excluded_names)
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
        excluded=tuple(excluded), excluded_names=tuple(excluded_names),
    )


def _outside_runtime(node: ast.Import | ast.ImportFrom) -> bool:
    """Whether the import names a module the student's process does not have: anything but the
    standard library and :data:`RUNTIME_MODULES` (a relative import too: a submission is one
    module, not a package)."""
    if isinstance(node, ast.ImportFrom):
        if node.level or not node.module:
            return True
        modules = [node.module]
    else:
        modules = [alias.name for alias in node.names]
    return any(m.split(".")[0] not in sys.stdlib_module_names
               and m.split(".")[0] not in RUNTIME_MODULES for m in modules)


def _bound_names(node: ast.Import | ast.ImportFrom) -> list[str]:
    """The names an import binds (``import a.b`` binds ``a``; ``from m import *`` none)."""
    if isinstance(node, ast.Import):
        return [alias.asname or alias.name.split(".")[0] for alias in node.names]
    return [alias.asname or alias.name for alias in node.names if alias.name != "*"]


def _link_error(path: Path) -> ValueError:
    return _Failure("report.source.link", path=str(path))


def check_submission_file(path: Path) -> None:
    """Raise ``ValueError`` unless ``path`` is a regular ``.ipynb`` or ``.py`` file of its own
    (a symbolic link is refused, not followed); the one check the grader and the parser share.
    """
    path = Path(path)
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        raise _Failure("report.source.no_such", path=str(path)) from None
    except OSError as exc:
        raise _Failure("report.source.cannot_read", path=str(path), why=exc.strerror) from None
    if stat.S_ISLNK(info.st_mode):
        raise _link_error(path)
    if not stat.S_ISREG(info.st_mode):
        raise _Failure("report.source.not_a_file", path=str(path))
    if path.suffix.lower() not in (".ipynb", ".py"):
        shown = repr(path.suffix) if path.suffix else _msg("report.source.no_suffix")
        raise _Failure("report.source.bad_suffix", name=path.name, suffix=shown)


def _read(path: Path, suffix: str) -> str:
    """The file's text: a regular file (a symbolic link is not followed), at most
    :data:`MAX_BYTES`, UTF-8."""
    check_submission_file(path)
    try:  # O_NOFOLLOW, O_NONBLOCK: a link or a FIFO swapped in after the lstat is not opened
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise _link_error(path) from None
        raise _Failure("report.source.cannot_read", path=str(path), why=exc.strerror) from None
    with os.fdopen(fd, "rb") as f:
        info = os.fstat(f.fileno())
        if not stat.S_ISREG(info.st_mode):
            raise _Failure("report.source.not_a_file", path=str(path))
        data = f.read(MAX_BYTES + 1) if info.st_size <= MAX_BYTES else b""
        size = max(len(data), info.st_size)  # a file that grows while read is caught too
    if size > MAX_BYTES:
        hint = _msg("report.source.clear_outputs") if suffix == ".ipynb" else ""
        raise _Failure("report.source.too_large", name=path.name, size=size, limit=MAX_BYTES,
                       hint=hint)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _Failure("report.source.not_utf8", name=path.name, detail=str(exc)) from None


def _notebook(path: Path, text: str) -> dict:
    """The notebook's JSON (a dict with a list of cells), or ``ValueError``."""
    try:
        nb = json.loads(text)
    except RecursionError:
        raise _Failure("report.source.json_deep", name=path.name) from None
    except MemoryError:
        raise _Failure("report.source.json_memory", name=path.name) from None
    except ValueError as exc:  # JSONDecodeError, and a number with too many digits
        raise _Failure("report.source.invalid_json", name=path.name, detail=str(exc)) from None
    cells = nb.get("cells") if isinstance(nb, dict) else None
    if not isinstance(cells, list):
        raise _Failure("report.source.no_cells", name=path.name)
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
    return None, _msg("report.source.no_exercise_record", metadata=METADATA_KEY)


def _notebook_cells(nb: dict) -> list[tuple[int, str]]:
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


def _where(cell: int | None, line: int | None) -> dict | str:
    """``cell 3, line 2``, ``cell 3`` or ``line 2`` (a message)."""
    if cell is not None and line is not None:
        return _msg("report.source.cell_line", cell=cell, line=line)
    if cell is not None:
        return _msg("report.source.cell", cell=cell)
    if line is not None:
        return _msg("report.source.line", line=line)
    return ""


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

    def __init__(self, reason, syntax: bool, lineno: int | None = None, text: str = ""):
        super().__init__(reason)
        self.reason, self.syntax, self.lineno, self.text = reason, syntax, lineno, text


def _parse(code: str) -> ast.Module:
    """``ast.parse``, every failure as :class:`_Unparsable`: the parser's recursion and stack
    limits (``RecursionError``, ``MemoryError``) included."""
    try:
        return ast.parse(code)
    except SyntaxError as exc:
        msg = exc.msg or "invalid syntax"
        text = _snippet(exc.text) if isinstance(exc.text, str) else ""
        reason = (_msg("report.source.syntax_at", kind=type(exc).__name__, msg=msg, line=exc.lineno)
                  if exc.lineno else _msg("report.source.syntax", kind=type(exc).__name__, msg=msg))
        raise _Unparsable(reason, syntax=True, lineno=exc.lineno or None, text=text) from None
    except (RecursionError, MemoryError):
        raise _Unparsable(_msg("report.source.parser_deep"), syntax=False) from None
    except ValueError as exc:  # a null byte, in some Python versions
        raise _Unparsable(_msg("report.source.cannot_parse", detail=str(exc)),
                          syntax=False) from None


def _depth_over(node: ast.AST, limit: int) -> bool:
    """Whether ``node``'s syntax tree is more than ``limit`` levels deep (without recursing)."""
    stack = [(node, 1)]
    while stack:
        n, depth = stack.pop()
        if depth > limit:
            return True
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(n))
    return False


def _unemittable(node: ast.stmt) -> dict | None:
    """Why the kept ``node`` cannot be re-emitted as source (a message), or None."""
    if _depth_over(node, MAX_DEPTH):
        return _msg("report.source.why_depth", limit=MAX_DEPTH)
    try:
        ast.unparse(node)
    except (RecursionError, MemoryError):  # pragma: no cover - the depth limit comes first
        return _msg("report.source.why_deep")
    except ValueError:  # an integer beyond sys.get_int_max_str_digits()
        return _msg("report.source.why_long_number")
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


def _skip(cell: int | None, exc: _Unparsable, dropped: list, broken: list[BrokenCell],
          original: str) -> list:
    """Record a cell that does not parse as dropped and broken (``original``: its code as
    written); nothing of it is kept. A whole .py that the grader cannot parse for its own
    limits (not a syntax error) is the file's error: the :class:`_Unparsable` goes on to
    :func:`load_submission`."""
    if cell is None and not exc.syntax:
        raise exc
    dropped.append(_msg("report.source.skipped_cell", where=_where(cell, None), reason=exc.reason)
                   if cell is not None else _msg("report.source.skipped_file", reason=exc.reason))
    broken.append(BrokenCell(cell=cell, first_line=_snippet(original), reason=exc.reason,
                             line=exc.lineno, text=exc.text,
                             defines=_guess_defines(original)))
    return []


def _dropped(where, text: str, why) -> dict:
    return _msg("report.source.dropped_why", where=where, text=text, why=why)


def _parse_unit(cell: int | None, code: str, dropped: list,
                broken: list[BrokenCell]) -> list[tuple[ast.stmt, str]]:
    """Parse one cell (or a whole .py); return its kept top-level nodes (each with its first
    line), record the rest."""
    original = code
    lines = code.splitlines()
    if lines and lines[0].lstrip().startswith("%%"):
        magic = lines[0].strip()
        name = magic[2:].split()[0] if len(magic) > 2 else ""
        if name not in _PYTHON_CELL_MAGICS:
            why = _msg("report.source.why_cell_magic_cell" if cell is not None
                       else "report.source.why_cell_magic_file")
            dropped.append(_dropped(_where(cell, 1), _snippet(magic), why))
            return []
        dropped.append(_dropped(_where(cell, 1), _snippet(magic),
                                _msg("report.source.why_cell_magic_kept")))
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
                reason = ("report.source.why_shell" if line.lstrip().startswith("!")
                          else "report.source.why_magic")
            elif _ASSIGN_MAGIC.match(line):
                reason = "report.source.why_magic"
            elif _HELP_LINE.match(line):
                reason = "report.source.why_help"
            if reason:
                dropped.append(_dropped(_where(cell, n), _snippet(line), _msg(reason)))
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
            kept.append((node, _first_line(lines, node)))
        elif reason:  # "" means a silent no-op
            text = _snippet(_first_line(lines, node))
            dropped.append(_dropped(_where(cell, node.lineno), text, reason))
    return kept


def _drop_reason(node: ast.stmt) -> dict | None:
    """None to keep the node; else why it is dropped (a message)."""
    if isinstance(node, (ast.Import, ast.ImportFrom, *_DEFINITIONS)):
        return None
    if isinstance(node, ast.Pass) or (
        isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)
    ):
        return None
    if isinstance(node, ast.Assign) and all(_plain_target(t) for t in node.targets):
        return None if _constant(node.value) else _msg("report.source.why_statement")
    if isinstance(node, ast.AnnAssign) and _plain_target(node.target):
        return (None if node.value is None or _constant(node.value)
                else _msg("report.source.why_statement"))
    if isinstance(node, ast.If) and _is_main_guard(node.test):
        return _msg("report.source.why_main")
    return _msg("report.source.why_statement")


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
