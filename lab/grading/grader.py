"""Grade a submission: run the exercise checks on it, in a subprocess, and collect the score.

The trusted side of the autograder. :func:`grade` loads the submission (to list what the
grader drops, and to refuse a file it cannot read), then runs pytest on the checks
(``lab/grading/checks`` and, optionally, a folder of hidden instructor checks) in a **separate
process** with :mod:`lab.grading.plugin` loaded, and reads the per-check results that process
writes as JSON. The student's code runs in a third process, started by the plugin (see
:mod:`lab.grading.isolation.sandbox`), so neither the student's code nor a crashing check can
take this process down: if the check run dies, times out or leaves no results, every check
scores 0 and :attr:`GradeResult.error` says why.

The check run imports nothing a student could write: the checks (and ``--hidden-dir``) are
copied into a private (0700) run folder and collected from there, with that folder as pytest's
rootdir and confcutdir, ``--noconftest`` (a ``conftest.py`` anywhere, even in the copy, is
never loaded; a hidden check keeps its fixtures in its own file), no cache provider, no plugin
autoloading, and an isolated interpreter (``python -I``: neither the working directory nor
``PYTHONPATH`` on ``sys.path``; the lab is found as installed in the environment).

Which exercises (:func:`choose_exercises`): the ones asked for (``--exercise``); else the ones
the notebook records in its metadata (``release`` writes ``{"kinematics_lab": {"exercise": N}}``);
else, for a ``.py`` or a notebook without that record, the ones it *defines*: the exercises all
of whose functions it defines (the functions an exercise's checks call, read off the check files
by :func:`exercise_functions`), else those of which it defines some, else all. The result says
which, and why (:attr:`GradeResult.selection`). Official grading (:func:`grade_and_write` of a
class folder, ``--json`` or ``--hidden-dir``; Gradescope's bundle) grades only the assignment
the instructor names, never the one the file claims: only the named exercises' checks count
(the maximum is theirs), and a file recorded for, or defining the functions of, another
exercise is flagged (:func:`assignment_flag`, :attr:`GradeResult.flag`), never scored more.

:func:`grade_class` grades many files in parallel (threads, each waiting on its own
subprocesses). A class run then compares the files' graded code with each other and with the
lab's own modules (:mod:`lab.grading.similarity`: :attr:`GradeResult.similarity`, the
gradebook's ``similarity`` column, ``--similarity-report``); that flags, it changes no score.
The reports, Gradescope's ``results.json`` and the gradebook are in :mod:`lab.grading.report`.

Language: the feedback is in the language ``lang`` names (``"ko"``, the default, or ``"en"``;
``python -m lab grade --lang``): the check run gets it as ``$LAB_LANG`` (:data:`lab.locale.ENV`),
so the plugin writes the checks' titles and feedback in it, and the grader's own texts (why
these exercises, why the run failed) and the report are written in it too
(:attr:`GradeResult.lang`).

Every ``OSError`` of the grader's own work becomes a :class:`GraderError` naming what it was
doing and the path that failed (:func:`_doing`), never a generic message.
"""

from __future__ import annotations

import ast
import json
import math
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterable, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field, is_dataclass, replace
from pathlib import Path

from lab import locale
from lab.grading import report
from lab.locale import say

#: The exercise checks that ship with the lab.
CHECKS_DIR = Path(__file__).resolve().parent / "checks"
#: The whole check run's wall-clock limit (s); each call into the student's code has its own,
#: much shorter, limit (:class:`lab.grading.isolation.sandbox.Limits`).
DEFAULT_TIMEOUT = 480.0
#: Seconds the check run has to stop after an interrupt, before it is killed.
GRACE = 10.0
#: File types a submission may have.
SUFFIXES = (".ipynb", ".py")
#: ``python -m lab grade``'s exit code when official grading is refused because the sandbox is
#: not isolated (:class:`IsolationError`); Gradescope's ``run_autograder`` knows a refusal by it.
EXIT_REFUSED = 3

_PYTEST_INI = "[pytest]\n# the grader's own configuration: the repository's pytest settings do " \
              "not apply to a grading run\naddopts =\n"


class ChecksError(ValueError):
    """The checks themselves cannot run (a check without points, a file that does not import,
    no check for the exercises asked for): the instructor's to fix, the same for every
    student."""


class IsolationError(ValueError):
    """Official grading refused: the sandbox's probe could reach a canary on this machine (the
    message, :meth:`lab.grading.isolation.probe.ProbeResult.refusal`, names what and which layer is
    missing)."""


class GraderError(RuntimeError):
    """The grader itself could not work on this machine (its temporary files, a full disk,
    starting the check run): neither the student's fault nor the checks'. The message names
    the operation and the path."""


def os_error_text(what: str, exc: OSError, path=None) -> str:
    """``"the grader could not WHAT 'PATH': REASON"``, naming the file the system call failed
    on (``exc.filename``) when it is not ``path`` itself, e.g. a temporary file beside it."""
    why = exc.strerror or str(exc) or type(exc).__name__
    failed = [str(f) for f in (exc.filename, exc.filename2) if f is not None and str(f)]
    head = f"the grader could not {what}" + (f" {str(path)!r}" if path is not None else "")
    others = [f for f in failed if path is None or f != str(path)]
    return head + (f" ({', '.join(map(repr, others))})" if others else "") + f": {why}"


@contextmanager
def _doing(what: str, path=None) -> Iterator[None]:
    """Turn an ``OSError`` of the grader's own work into a :class:`GraderError` that says
    ``what`` it was doing with ``path`` and which file failed (:func:`os_error_text`)."""
    try:
        yield
    except OSError as exc:
        raise GraderError(os_error_text(what, exc, path)) from exc


@dataclass(frozen=True)
class CheckResult:
    """One check's result: ``score`` of ``points``; ``output`` is the student's feedback."""

    name: str
    exercise: int
    points: float
    score: float
    status: str  # "passed" | "failed"
    visibility: str  # "visible" | "after_published"
    output: str = ""

    @property
    def passed(self) -> bool:
        return self.status == "passed"

    @property
    def hidden(self) -> bool:
        return self.visibility != report.VISIBLE


@dataclass
class GradeResult:
    """The grade of one submission: the checks' results and what the grader dropped.

    ``error`` is set when the grading itself failed (the check run died or timed out, or the
    file could not be read in a class run); the checks then all score 0. ``exercises``: the
    exercises graded (None: all); ``selection``: why those (see :func:`choose_exercises`);
    ``broken``: the submission's cells that do not parse
    (:class:`lab.grading.source.BrokenCell`), the report names them first.
    """

    submission: Path
    checks: list[CheckResult] = field(default_factory=list)
    dropped: tuple[str, ...] = ()
    execution_time: float = 0.0
    error: str | None = None
    exercises: tuple[int, ...] | None = None
    selection: str = ""
    broken: tuple = ()
    #: The sandbox probe's result for this run (:class:`lab.grading.isolation.probe
    #: .ProbeResult`), when one was made (``python -m lab grade`` always makes one); the
    #: report states it.
    isolation: object | None = None
    #: The imports left out because the grading has no such module (``import lab``, see
    #: :attr:`lab.grading.source.Submission.excluded`); the report says so once.
    excluded: tuple[str, ...] = ()
    #: The language of the feedback (``"ko"`` / ``"en"``); the report is written in it
    #: (None: the language in use when it is formatted).
    lang: str | None = None
    #: Why this file looks like another exercise's than the one it was graded on (its record,
    #: or the functions it defines; see :func:`assignment_flag`), in words; "" when it does
    #: not. The gradebook's ``flag`` column and a line of the feedback.
    flag: str = ""
    #: The graded code as the grader extracted it (:attr:`lab.grading.source.Submission.source`),
    #: for the class's similarity check; never shown to the student.
    source: str = field(default="", repr=False)
    #: The similarity check's result in a class run (:class:`lab.grading.similarity.Match`:
    #: the highest share of this file's code found in a classmate's or the lab's own), under
    #: the key ``similarity_key``; None when none was made. It flags; it never changes a score.
    similarity: object | None = None
    similarity_key: str = ""
    #: The functions the graded checks call, from the checks this run used (its checks folder
    #: and hidden folder, :func:`exercise_functions`), for :func:`lab.grading.attempt
    #: .not_attempted`; None when not known (a result made elsewhere).
    functions: frozenset[str] | None = None

    @property
    def score(self) -> float:
        return round(sum(c.score for c in self.checks), 6)

    @property
    def max_score(self) -> float:
        return round(sum(c.points for c in self.checks), 6)

    @property
    def full_marks(self) -> bool:
        return (self.error is None and self.max_score > 0
                and self.score >= self.max_score - 1e-9)

    def by_exercise(self) -> dict[int, tuple[float, float]]:
        """{exercise: (score, points)}."""
        out: dict[int, tuple[float, float]] = {}
        for c in self.checks:
            s, p = out.get(c.exercise, (0.0, 0.0))
            out[c.exercise] = (s + c.score, p + c.points)
        return out

    def to_gradescope(self) -> dict:
        """Gradescope's ``results.json`` (see :func:`lab.grading.report.gradescope_results`)."""
        with locale.use(self.lang or locale.current()):
            return report.gradescope_results(self)

    def format(self) -> str:
        """The terminal report (see :func:`lab.grading.report.format_report`)."""
        with locale.use(self.lang or locale.current()):
            return report.format_report(self)


def _limits_json(limits) -> str | None:
    if limits is None:
        return None
    if is_dataclass(limits):
        return json.dumps(asdict(limits))
    if isinstance(limits, dict):
        return json.dumps(limits)
    raise TypeError(f"limits must be a sandbox.Limits (or a dict of its fields); got "
                    f"{type(limits).__name__}")


def _check_submission_path(path) -> Path:
    """The submission's absolute path, its own (a symbolic link is refused, not followed)."""
    from lab.grading.source import check_submission_file

    p = Path(path)
    check_submission_file(p)
    return Path(os.path.realpath(p.parent)) / p.name


def _check_dir(path, what: str) -> Path:
    p = Path(path)
    if not p.is_dir():
        raise ValueError(f"the {what} {str(p)!r} is not a folder")
    return p.resolve()


def _parse_results(data, error: str | None) -> list[CheckResult]:
    if not isinstance(data, list):
        raise ValueError("not a list")
    checks = []
    for entry in data:
        points = float(entry["points"])
        if not math.isfinite(points) or points < 0:
            raise ValueError(f"bad points {entry['points']!r}")
        score = float(entry["score"])
        score = min(max(score, 0.0), points) if math.isfinite(score) else 0.0
        status, output = str(entry["status"]), str(entry.get("output", ""))
        if error is not None:
            first = (error.strip().splitlines()[0] if error.strip()
                     else say("report.grading_failed"))
            score, status, output = 0.0, "failed", say("report.not_graded", error=first)
        if status not in ("passed", "failed"):
            raise ValueError(f"bad status {status!r}")
        visibility = str(entry.get("visibility", report.VISIBLE))
        if visibility not in (report.VISIBLE, report.HIDDEN):
            raise ValueError(f"bad visibility {visibility!r}")
        checks.append(CheckResult(name=str(entry["name"]), exercise=int(entry["exercise"]),
                                  points=points, score=round(score, 6), status=status,
                                  visibility=visibility, output=output))
    return checks


def _tail(text: str, lines: int = 25) -> str:
    return "\n".join(text.strip().splitlines()[-lines:])


def _reason(output: str, limit: int = 2000) -> str:
    """Why pytest stopped: its "Interrupted: …" message when there is one, else its last
    lines."""
    at = output.rfind("Interrupted: ")
    if at < 0:
        return _tail(output, 10)
    text = output[at + len("Interrupted: "):].strip().rstrip("!").strip()
    return text if len(text) <= limit else text[:limit] + " …"


# ---------------------------------------------------------------------------- which exercises

_EXERCISE_FILE = re.compile(r"test_ex(\d+)_")
#: The largest check file read when looking for the functions its checks call.
_MAX_CHECK_FILE = 1024 * 1024


def _marked_exercise(node) -> int | None:
    """N of ``pytest.mark.exercise(N)`` (a decorator, or a ``pytestmark`` value or list)."""
    items = node.elts if isinstance(node, ast.List | ast.Tuple) else [node]
    for item in items:
        if (isinstance(item, ast.Call) and isinstance(item.func, ast.Attribute)
                and item.func.attr == "exercise" and len(item.args) == 1
                and isinstance(item.args[0], ast.Constant)
                and type(item.args[0].value) is int):
            return item.args[0].value
    return None


def _pytestmark(body: list[ast.stmt]) -> int | None:
    for node in body:
        if (isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "pytestmark"
                                                 for t in node.targets)):
            found = _marked_exercise(node.value)
            if found is not None:
                return found
    return None


def _strings(node, constants: dict[str, tuple[str, ...]], bound: dict[str, tuple[str, ...]]
             ) -> tuple[str, ...]:
    """The identifier strings ``node`` stands for: a literal, a name bound by a ``for`` over
    literals, or a module constant (a tuple, list or dict of literals: its keys)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return (node.value,) if node.value.isidentifier() else ()
    if isinstance(node, ast.Name):
        return bound.get(node.id) or constants.get(node.id) or ()
    if isinstance(node, ast.Tuple | ast.List | ast.Set):
        return tuple(x for e in node.elts for x in _strings(e, constants, {}))
    if isinstance(node, ast.Dict):
        return tuple(x for k in node.keys if k is not None for x in _strings(k, constants, {}))
    if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name):
        return constants.get(node.value.id + "[]", ())  # an item of a dict constant: its values
    return ()


def _called(test: ast.AST, helpers: dict[str, int], constants: dict[str, tuple[str, ...]]
            ) -> set[str]:
    """The functions of the student's a check calls: ``<x>.call("name", …)``, ``func="name"``
    and ``helper(…, "name", …)`` for a helper whose parameter ``func`` takes it."""
    bound: dict[str, tuple[str, ...]] = {}
    for node in ast.walk(test):
        if isinstance(node, ast.For | ast.comprehension) and isinstance(node.target, ast.Name):
            found = _strings(node.iter, constants, {})
            if found:
                bound[node.target.id] = found
        elif (isinstance(node, ast.Assign) and len(node.targets) == 1
              and isinstance(node.targets[0], ast.Name)
              and isinstance(node.value, ast.Subscript)):  # func = FUNCS[which]
            found = _strings(node.value, constants, {})
            if found:
                bound[node.targets[0].id] = found
    names: set[str] = set()
    for node in ast.walk(test):
        if not isinstance(node, ast.Call):
            continue
        callee = node.func
        name = callee.attr if isinstance(callee, ast.Attribute) else getattr(callee, "id", None)
        if isinstance(callee, ast.Attribute) and callee.attr == "call" and node.args:
            names.update(_strings(node.args[0], constants, bound))
        elif name in helpers and len(node.args) > helpers[name]:
            names.update(_strings(node.args[helpers[name]], constants, bound))
        for kw in node.keywords:
            if kw.arg == "func":
                names.update(_strings(kw.value, constants, bound))
    return names


def exercise_functions(*folders) -> dict[int, frozenset[str]]:
    """{exercise: the student's functions its checks call}, read off the check files
    (``test_*.py``) in ``folders`` without importing them.

    A check's exercise is its ``@pytest.mark.exercise(N)``, its class's or module's
    ``pytestmark``, or the ``N`` of its file ``test_ex<N>_*.py`` (as the plugin decides). The
    functions are the string literals it passes to ``student.call("name", …)``, as
    ``func="name"``, or as the ``func`` argument of a helper defined in those folders
    (``check_value(cases, "rot_x", …)``), also through a ``for`` loop over literals or a module
    constant. An exercise whose checks call nothing this finds maps to an empty set (its
    functions cannot be told). A file that cannot be read or parsed is skipped. The result is
    kept while the files stay the same (their sizes and times).
    """
    from lab.grading.source import AST_LOCK

    files = []
    for folder in folders:
        if folder is None or not Path(folder).is_dir():
            continue
        for path in sorted(Path(folder).rglob("*.py")):
            try:
                info = path.lstat()
            except OSError:
                continue
            if stat.S_ISREG(info.st_mode) and info.st_size <= _MAX_CHECK_FILE:
                files.append((path, info.st_size, info.st_mtime_ns))
    key = tuple(files)
    with AST_LOCK:  # one thread at a time: see lab.grading.source.AST_LOCK
        if key not in _SCANNED:
            _SCANNED.clear()  # the checks changed: the old result is of no use
            _SCANNED[key] = _scan([path for path, _, _ in files])
        return dict(_SCANNED[key])


#: exercise_functions' last result, by the files it read.
_SCANNED: dict[tuple, dict[int, frozenset[str]]] = {}


def _scan(paths: list[Path]) -> dict[int, frozenset[str]]:
    trees: dict[Path, ast.Module] = {}
    for path in paths:
        try:
            trees[path] = ast.parse(path.read_text(encoding="utf-8"))
        except (OSError, SyntaxError, ValueError, RecursionError, MemoryError):
            continue
    helpers: dict[str, int] = {}
    for tree in trees.values():
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                params = [a.arg for a in node.args.posonlyargs + node.args.args]
                if "func" in params and not node.name.startswith("test"):
                    helpers[node.name] = params.index("func")
    out: dict[int, set[str]] = {}
    for path, tree in trees.items():
        if not (path.name.startswith("test_") or path.stem.endswith("_test")):
            continue
        constants = {t.id: _strings(node.value, {}, {}) for node in tree.body
                     if isinstance(node, ast.Assign) for t in node.targets
                     if isinstance(t, ast.Name)}
        constants.update({t.id + "[]": tuple(x for v in node.value.values
                                             for x in _strings(v, {}, {}))
                          for node in tree.body if isinstance(node, ast.Assign)
                          and isinstance(node.value, ast.Dict) for t in node.targets
                          if isinstance(t, ast.Name)})
        by_name = _EXERCISE_FILE.match(path.name)
        default = _pytestmark(tree.body)
        if default is None and by_name:
            default = int(by_name.group(1))
        tests: list[tuple[ast.AST, int | None]] = []
        for node in tree.body:
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) \
                    and node.name.startswith("test"):
                tests.append((node, _first_mark(node.decorator_list, default)))
            elif isinstance(node, ast.ClassDef) and node.name.startswith("Test"):
                own = _first_mark(node.decorator_list, _pytestmark(node.body))
                own = default if own is None else own
                tests += [(m, _first_mark(m.decorator_list, own)) for m in node.body
                          if isinstance(m, ast.FunctionDef | ast.AsyncFunctionDef)
                          and m.name.startswith("test")]
        local = {node.name: node for node in tree.body
                 if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)}
        for test, exercise in tests:
            if exercise is not None:
                names = out.setdefault(exercise, set())
                for body in _reachable(test, local):
                    names.update(_called(body, helpers, constants))
    return {n: frozenset(names) for n, names in sorted(out.items())}


def _reachable(test: ast.AST, local: dict[str, ast.AST]) -> list[ast.AST]:
    """``test`` and the module's functions it calls, directly or through each other."""
    seen, todo, out = set(), [test], []
    while todo:
        node = todo.pop()
        out.append(node)
        for call in ast.walk(node):
            if isinstance(call, ast.Call) and isinstance(call.func, ast.Name) \
                    and call.func.id in local and call.func.id not in seen:
                seen.add(call.func.id)
                todo.append(local[call.func.id])
    return out


def _first_mark(decorators: list[ast.expr], default: int | None) -> int | None:
    for dec in decorators:
        found = _marked_exercise(dec)
        if found is not None:
            return found
    return default


def _numbers(exercises) -> str:
    items = list(exercises)
    return say("report.exercise_one" if len(items) == 1 else "report.exercise_many",
               numbers=", ".join(map(str, items)))


def choose_exercises(submission, table: dict[int, frozenset[str]],
                     requested: Iterable[int] | None = None
                     ) -> tuple[tuple[int, ...] | None, str, bool]:
    """Which exercises to grade ``submission`` (a :class:`~lab.grading.source.Submission`) on.

    Returns (the exercises, None for all; why, in words; whether the choice came from the
    submission's own record). In order: ``requested`` (``--exercise``); the exercises the
    notebook records in its metadata; else the exercises of ``table``
    (:func:`exercise_functions`) all of whose functions the submission defines; else those of
    which it defines at least one; else all (what it is for cannot be told). A function counts
    as defined also when it stands in a cell that does not parse (the student wrote it; the
    report says why it is missing). An exercise whose functions cannot be told (an empty set)
    is graded only in the last case.
    """
    if requested is not None:
        chosen = tuple(sorted(set(requested)))
        if not chosen:
            return None, say("report.select_all_asked"), False
        return chosen, say("report.select_asked", exercises=_numbers(chosen)), False
    recorded = getattr(submission, "exercises", None)
    if recorded:
        return (tuple(recorded), say("report.select_recorded", exercises=_numbers(recorded)),
                True)
    note = getattr(submission, "exercises_note", None)
    defined = set(getattr(submission, "functions", ()))  # and those of cells that do not parse
    defined.update(f for b in getattr(submission, "broken", ()) for f in b.defines)
    known = {n: names for n, names in table.items() if names}
    complete = tuple(n for n, names in known.items() if names <= defined)
    some = tuple(n for n, names in known.items() if names & defined)
    prefix = f"{note}; " if note else ""
    if complete:
        return complete, say("report.select_complete_one" if len(complete) == 1
                             else "report.select_complete_many", exercises=_numbers(complete),
                             note=prefix), False
    if some:
        return some, say("report.select_some_one" if len(some) == 1
                         else "report.select_some_many", exercises=_numbers(some),
                         note=prefix), False
    return None, say("report.select_none", note=prefix), False


def assignment_flag(submission, table: dict[int, frozenset[str]],
                    assignment: Iterable[int] | None) -> str:
    """Why ``submission`` looks like another exercise's work than the ``assignment`` it is
    graded on (the exercises the instructor named), in words; "" when it does not, or when no
    assignment was named.

    By its record: the notebook's metadata names other exercises than the assignment (a
    notebook recording ``[1, 6]`` graded as exercise 1 is flagged). Else by its definitions:
    the exercises :func:`choose_exercises` would pick from the functions it defines (those it
    defines completely, else those it defines some of) are none of the assignment's: a ``.py``
    defining only ``dh_link_transform`` graded as exercise 1. A file that defines the
    assignment's functions as well as another's (ex5 re-defines ex4's ``dh_link_transform``;
    one file with every exercise) is not flagged. The flag changes no score.
    """
    if assignment is None:
        return ""
    named = tuple(sorted(set(assignment)))
    if not named:
        return ""
    recorded = getattr(submission, "exercises", None)
    if recorded:
        if set(recorded) == set(named):
            return ""
        return say("report.flag_recorded", recorded=_numbers(recorded),
                   assignment=_numbers(named))
    inferred, _, _ = choose_exercises(submission, table)  # no record: by its definitions
    if inferred is None or set(inferred) & set(named):
        return ""
    defined = set(getattr(submission, "functions", ()))
    defined.update(f for b in getattr(submission, "broken", ()) for f in b.defines)
    functions = sorted(f for n in inferred for f in table.get(n, ()) if f in defined)
    return say("report.flag_defines", exercises=_numbers(inferred),
               functions=", ".join(f"{f}()" for f in functions[:6])
               + (" …" if len(functions) > 6 else ""), assignment=_numbers(named))


def grade(submission_path, exercises: Iterable[int] | None = None, include_hidden: bool = True,
          hidden_dir=None, limits=None, *, checks_dir=None,
          timeout: float = DEFAULT_TIMEOUT, lang: str | None = None) -> GradeResult:
    """Grade one submission (a notebook or a ``.py``) against the exercise checks.

    ``exercises``: only the checks of these exercises; None: the exercises the submission is
    for (:func:`choose_exercises`: recorded in the notebook, else those it defines, else all;
    :attr:`GradeResult.selection` says which). ``include_hidden=False`` leaves out the
    hidden checks (those of ``hidden_dir`` and those marked ``hidden``). ``hidden_dir``: a
    folder of instructor check files, collected too. ``limits``: the student process's
    :class:`~lab.grading.isolation.sandbox.Limits` (default: the sandbox's defaults). ``checks_dir``
    replaces ``lab/grading/checks`` (for testing the grader). ``timeout`` bounds the whole run.
    ``lang``: the feedback's language (default: :func:`lab.locale.current`, Korean unless
    ``$LAB_LANG`` or :func:`lab.locale.use` says otherwise).

    Raises ValueError for input the caller must fix: no such file, a symbolic link, a file the
    grader cannot read (too large, nested too deeply: see :mod:`lab.grading.source`);
    :class:`ChecksError` (a ValueError) when no check is selected or the checks are broken (no
    points, a file that does not import; the message is pytest's); :class:`GraderError` when
    the machine fails the grader (a full disk, its temporary files).
    """
    lang = locale.current() if lang is None else lang
    with locale.use(lang):
        return _grade(submission_path, exercises, include_hidden, hidden_dir, limits,
                      checks_dir=checks_dir, timeout=timeout, lang=lang)


def _grade(submission_path, exercises, include_hidden, hidden_dir, limits, *, checks_dir,
           timeout: float, lang: str) -> GradeResult:
    from lab.grading.source import load_submission

    start = time.monotonic()
    path = _check_submission_path(submission_path)
    try:
        submission = load_submission(path)  # bad notebook JSON and such: ValueError, exit 2
    except OSError as exc:
        raise ValueError(say("report.source.cannot_read", path=repr(str(path)), why=exc)) \
            from None
    dropped = tuple(str(s) for s in getattr(submission, "dropped", ()))
    excluded = tuple(str(s) for s in getattr(submission, "excluded", ()))
    broken = tuple(getattr(submission, "broken", ()))
    checks = _check_dir(checks_dir if checks_dir is not None else CHECKS_DIR, "checks folder")
    hidden = None
    if hidden_dir is not None and include_hidden:
        hidden = _check_dir(hidden_dir, "hidden checks folder")
    table = exercise_functions(checks, hidden)
    chosen, selection, recorded = choose_exercises(submission, table, exercises)
    flag = assignment_flag(submission, table, chosen if exercises is not None else None)
    exercises = list(chosen) if chosen is not None else None
    limits_json = _limits_json(limits)

    with _run_dir() as run_dir:
        results_path = run_dir / "lab-results.json"
        cmd = [sys.executable, "-I", "-m", "pytest", *_private_checks(run_dir, checks, hidden),
               "--submission", str(path), "--lab-results", str(results_path)]
        if not include_hidden:
            cmd += ["--no-hidden"]
        for n in exercises or ():
            cmd += ["--exercise", str(n)]
        if limits_json is not None:
            cmd += ["--lab-limits", limits_json]
        # everything is ready and nothing of the student's has run: the place for a check of
        # the sandbox before the run
        returncode, output, error = _run(cmd, run_dir, _pytest_env(lang), timeout)

        if returncode in (2, 3, 4) and not results_path.exists():
            # the checks did not collect (pytest 2: collection errors, 4: usage error such as
            # a check without points, 3: internal error): the instructor's to fix
            raise ChecksError(f"the checks could not be run (pytest exit code {returncode}):\n"
                             f"{_tail(output)}")
        if returncode == 5:
            which = (f" for exercise {', '.join(map(str, exercises))}" if exercises else "")
            if recorded:  # the student's notebook names an exercise this grader has no check of
                raise ValueError(say("report.recorded_no_check", name=path.name,
                                     exercises=_numbers(exercises)))
            raise ChecksError(f"there is no check{which} in {str(checks)!r}"
                             + (f" or {str(hidden)!r}" if hidden else ""))
        if error is None and returncode not in (0, 1):
            error = (say("report.run_exit", code=returncode)
                     + (f": {_reason(output)}" if output.strip() else ""))
        with _doing("read the check run's results", results_path):
            try:
                data = json.loads(results_path.read_text(encoding="utf-8"))
            except FileNotFoundError:
                data, error = [], error or say("report.run_no_results")
            except ValueError as exc:
                data, error = [], error or say("report.run_unreadable", error=exc)
        try:
            results = _parse_results(data, error)
        except (KeyError, TypeError, ValueError) as exc:
            results, error = [], error or say("report.run_malformed", error=repr(exc))
    if exercises:  # the maximum is the assignment's: no check of another exercise counts
        results = [c for c in results if c.exercise in exercises]
        without = [n for n in exercises if n not in {c.exercise for c in results}]
        if without and results:
            selection += say("report.no_check_one" if len(without) == 1
                             else "report.no_check_many", exercises=_numbers(without))
    return GradeResult(submission=path, checks=results, dropped=dropped,
                       execution_time=time.monotonic() - start, error=error,
                       exercises=tuple(exercises) if exercises else None, selection=selection,
                       broken=broken, excluded=excluded, lang=lang, flag=flag,
                       source=getattr(submission, "source", ""),
                       functions=frozenset().union(*(table.get(c.exercise, ())
                                                     for c in results)))


@contextmanager
def _run_dir() -> Iterator[Path]:
    """A private (0700) temporary folder for one check run, removed afterwards."""
    with _doing("create a private folder in", tempfile.gettempdir()):
        tmp = tempfile.TemporaryDirectory(prefix="lab-grade-", ignore_cleanup_errors=True)
    with tmp as run:
        run_dir = Path(run)
        with _doing("make private", run_dir):
            os.chmod(run_dir, 0o700)  # mkdtemp's mode; the student's process stays out
        yield run_dir


def _private_checks(run_dir: Path, checks: Path, hidden: Path | None) -> list[str]:
    """Copy the checks (and the hidden checks) into ``run_dir``; pytest's options that collect
    the copies, and nothing else: the run's own ini file, rootdir and confcutdir in
    ``run_dir``, no conftest.py, no cache."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache")
    ini = run_dir / "pytest.ini"
    with _doing("write", ini):
        ini.write_text(_PYTEST_INI)
    copies = {}
    for name, source in (("checks", checks), ("hidden", hidden)):
        if source is not None:
            copies[name] = run_dir / name
            with _doing(f"copy the {name} folder {str(source)!r} into", copies[name]):
                shutil.copytree(source, copies[name], ignore=ignore)
    options = ["-q", "--noconftest", "-p", "no:cacheprovider", "-p", "lab.grading.plugin",
               "-c", str(ini), "--rootdir", str(run_dir), "--confcutdir", str(run_dir),
               str(copies["checks"])]
    if hidden is not None:
        options += ["--hidden-dir", str(copies["hidden"])]
    return options


def _pytest_env(lang: str | None = None) -> dict[str, str]:
    """The check run's environment: this one without pytest's plugin and option variables
    (``python -I`` ignores the ``PYTHON*`` ones), with ``$LAB_LANG`` the feedback's language."""
    env = dict(os.environ, PYTEST_DISABLE_PLUGIN_AUTOLOAD="1")
    env[locale.ENV] = locale.current() if lang is None else lang
    for name in ("PYTEST_ADDOPTS", "PYTEST_PLUGINS"):
        env.pop(name, None)
    return env


#: The check runs in progress (their pytest processes, each its own process group): a class
#: run stopped by Ctrl-C kills them (lab.grading.classrun).
RUNNING: set[subprocess.Popen] = set()
#: Set while a stopped class run winds down: no check run starts any more.
STOPPED = threading.Event()


def _run(cmd: list[str], cwd: Path, env: dict, timeout: float) -> tuple[int, str, str | None]:
    """Run ``cmd`` in its own session; stop the whole process group on timeout.

    On timeout pytest first gets SIGINT, so that it tears its fixtures down (the student's
    process with them) and writes what it has, then, after :data:`GRACE` s, SIGKILL.
    Returns (exit code, stdout + stderr, error or None)."""
    if STOPPED.is_set():
        raise GraderError("the class run was stopped (Ctrl-C)")
    with _doing("start the check run", cmd[0]):
        proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                errors="replace", start_new_session=True)
    RUNNING.add(proc)
    try:
        out, _ = proc.communicate(timeout=timeout)
        return proc.returncode, out, None
    except subprocess.TimeoutExpired:
        _signal_group(proc, signal.SIGINT)
        try:
            out, _ = proc.communicate(timeout=GRACE)
        except subprocess.TimeoutExpired:
            _signal_group(proc, signal.SIGKILL)
            out, _ = proc.communicate()
        return proc.returncode, out or "", say("report.run_timeout", seconds=f"{timeout:g}")
    except BaseException:
        _signal_group(proc, signal.SIGKILL)
        proc.wait()
        raise
    finally:
        RUNNING.discard(proc)


def _signal_group(proc: subprocess.Popen, sig: int) -> None:
    try:
        os.killpg(proc.pid, sig)
    except (ProcessLookupError, PermissionError):
        try:
            proc.send_signal(sig)
        except ProcessLookupError:
            pass


# ---------------------------------------------------------------------------- a class


def submissions_in(directory) -> list[Path]:
    """The submissions in ``directory``: every ``*.ipynb`` and ``*.py`` directly in it that is
    not a folder (a symbolic link is listed, to be refused by :func:`grade` under its own
    name), sorted by name."""
    d = _check_dir(directory, "submissions folder")
    with _doing("list the submissions folder", d):
        files = sorted(p for p in d.iterdir() if p.suffix in SUFFIXES
                       and not p.name.startswith(".") and not stat.S_ISDIR(p.lstat().st_mode))
    if not files:
        raise ValueError(f"no .ipynb or .py file in {str(directory)!r}")
    return files


def _failure(exc: Exception) -> str:
    """A class run's error note for a submission whose grading raised ``exc``."""
    if isinstance(exc, (ValueError, GraderError)) and str(exc):
        return str(exc)
    detail = f": {exc}" if str(exc) else ""
    return say("report.grader_failed", error=f"{type(exc).__name__}{detail}")


def grade_class(paths: Sequence[Path] | str | os.PathLike, jobs: int = 1,
                **kwargs) -> list[GradeResult]:
    """Grade many submissions, ``jobs`` at a time; the results in the order of ``paths``.

    ``paths``: the files, or a folder (see :func:`submissions_in`). ``kwargs`` go to
    :func:`grade`. A file that cannot be graded (unreadable, too large, a link, a full disk,
    any failure of the grader on it) gets a result with ``error`` set and no checks, so one bad
    file does not stop the class; only a :class:`ChecksError` (the same for every student)
    does.
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = submissions_in(paths)
    if jobs < 1:
        raise ValueError(f"--jobs must be a positive count; got {jobs}")
    # the pool's threads do not inherit lab.locale.use(): the language goes to each one
    lang = kwargs.pop("lang", None) or locale.current()

    def one(path: Path) -> GradeResult:
        start = time.monotonic()
        with locale.use(lang):
            try:
                return grade(path, lang=lang, **kwargs)
            except ChecksError:
                raise  # the checks are broken or absent: every student would fail alike
            except Exception as exc:  # this student's file, or the machine: an error row
                return GradeResult(submission=Path(path), error=_failure(exc),
                                   execution_time=time.monotonic() - start, lang=lang)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(one, path) for path in paths]
        try:
            return [f.result() for f in futures]
        except ChecksError:
            for f in futures:
                f.cancel()
            raise


def verify_isolation(official: bool, siblings: Sequence[Path] = (), *, hidden_dir=None,
                     include_hidden: bool = True, checks_dir=None, limits=None, **_):
    """Run the sandbox probe (:mod:`lab.grading.isolation.probe`) for a grading run; its result.

    ``official`` (``--json``, a class, ``--hidden-dir``, Gradescope): raise
    :class:`IsolationError` when the probe reached a canary or could not run. Otherwise the
    result is only reported (a student checking their own notebook is told, in one line, that
    the run is not isolated). ``siblings``: a class's submissions (canaries for each other).
    """
    from lab.grading.isolation.probe import run_probe
    from lab.grading.isolation.sandbox import Limits

    if limits is not None and not isinstance(limits, Limits):
        limits = Limits(**limits)
    with _doing("run the sandbox's isolation probe"):
        result = run_probe(checks_dir if checks_dir is not None else CHECKS_DIR,
                           hidden_dir if include_hidden else None, siblings, limits)
    if official and not result.isolated:
        raise IsolationError(result.refusal())
    return result


def _remove_stale(paths: Iterable[Path]) -> None:
    """Remove earlier results at ``paths``, so that a run that fails leaves none that look like
    its own: a results file is this run's, complete (written atomically), or absent."""
    for path in paths:
        with _doing("remove the earlier results", path):
            try:
                os.unlink(path)
            except FileNotFoundError:
                pass


#: Why official grading without ``--exercise`` is refused (one line).
NAME_THE_ASSIGNMENT = ("official grading (a folder, --json, --hidden-dir) grades the assignment "
                       "you name, not the exercise a file claims: add --exercise N (repeat it "
                       "for an assignment of several exercises)")


def grade_and_write(submission, jobs: int = 1, json_path=None, csv_path=None,
                    lang: str | None = None, **options) -> tuple[str, bool]:
    """What ``python -m lab grade`` does: grade a file or a folder, write the outputs.

    A file: the report, Gradescope's results.json at ``json_path`` (a folder: STUDENT.json in
    it) and a one-row gradebook at ``csv_path``; ``ok`` means full marks. A folder (a class):
    every notebook and .py graded ``jobs`` at a time, the gradebook at ``csv_path``, one
    STUDENT.json per submission in the folder ``json_path``, a summary; ``ok`` means every file
    could be graded. Official grading (a folder, ``json_path``, a ``hidden_dir``) needs the
    assignment named (``exercises=``, ``--exercise``): without it, a ValueError
    (:data:`NAME_THE_ASSIGNMENT`) before anything is written or removed; each file is then
    graded on the assignment whatever it records (:attr:`GradeResult.flag` says when it looks
    like another exercise's). Each file is written once, atomically, by this (trusted) process; the
    files this run will write are removed first, so that when it fails (bad input, broken
    checks) no earlier result is left looking like this run's. ``lang``: the language of the
    feedback and of every file written (default :func:`lab.locale.current`). Returns (the text
    to print, ok).
    """
    lang = locale.current() if lang is None else lang
    with locale.use(lang):
        return _grade_and_write(submission, jobs, json_path, csv_path, lang, **options)


def _check_outputs(outputs: Sequence[tuple[str, Path, bool]], submissions: Sequence[Path]
                   ) -> None:
    """Before grading: each output (what it is, its path, whether it is a folder) can be
    written, and is none of the submissions. A file's folder must exist; a folder is created
    where it is missing, inside a folder that exists. Raises :class:`GraderError` (what, the
    path, the folder that fails and why) or ValueError (an output that is a submission, or a
    file output that is a folder)."""
    import errno

    for what, out, is_folder in outputs:
        with _doing(f"look at {what}", out):
            exists = out.exists()
            for sub in submissions:
                if exists and sub.exists() and os.path.samefile(out, sub):
                    raise ValueError(f"the output {str(out)!r} is the submission itself; give "
                                     f"another path")
            if exists and not is_folder and out.is_dir():
                raise ValueError(f"{what} {str(out)!r} is a folder; give a file")
            if exists and is_folder and not out.is_dir():
                raise ValueError(f"{what} {str(out)!r} is a file; give a folder")
            parent = out if is_folder and exists else out.parent
            while is_folder and not parent.exists() and parent != parent.parent:
                parent = parent.parent
        if not parent.is_dir():
            raise GraderError(os_error_text(f"write {what}", OSError(
                errno.ENOENT, os.strerror(errno.ENOENT), str(parent)), out))
        if not os.access(parent, os.W_OK | os.X_OK):
            raise GraderError(os_error_text(f"write {what}", OSError(
                errno.EACCES, os.strerror(errno.EACCES), str(parent)), out))


def _grade_and_write(submission, jobs: int, json_path, csv_path, lang: str,
                     similarity_report=None, feedback_dir=None, report_path=None,
                     resume: bool = False, **options) -> tuple[str, bool]:
    target = Path(submission)
    csv_out = [Path(csv_path)] if csv_path else []
    with _doing("look at the submission", target):
        is_dir = target.is_dir()
    if (is_dir or json_path or options.get("hidden_dir") is not None) \
            and not options.get("exercises"):
        raise ValueError(NAME_THE_ASSIGNMENT)
    if similarity_report is not None and not is_dir:
        raise ValueError("--similarity-report compares a class: give a folder of submissions")
    if is_dir:  # a class: lab.grading.classrun (progress, partial results, layouts, resume)
        from lab.grading.classrun import run_class

        return run_class(target, jobs, json_path, csv_path, lang,
                         similarity_report=similarity_report, feedback_dir=feedback_dir,
                         report_path=report_path, resume=resume, **options)
    if feedback_dir is not None or report_path is not None or resume:
        raise ValueError("--feedback, --report and --resume are for a class: give a folder of "
                         "submissions")
    json_out = []
    if json_path:
        out = Path(json_path)
        json_out = [out / f"{target.stem}.json" if out.is_dir() else out]
    _check_outputs([*(("the results file", p, False) for p in json_out),
                    *(("the gradebook", p, False) for p in csv_out)], [target])
    _remove_stale(json_out + csv_out)
    official = bool(json_out) or options.get("hidden_dir") is not None
    if official:  # the probe must pass before any student code runs
        isolation = verify_isolation(official, **options)
        result = replace(grade(target, lang=lang, **options), isolation=isolation)
    else:  # a self-check only reports the probe: it runs beside the grading (issue 17, item 7)
        with ThreadPoolExecutor(max_workers=1) as pool:
            probe = pool.submit(verify_isolation, False, **options)
            graded = grade(target, lang=lang, **options)
            result = replace(graded, isolation=probe.result())
    for out in json_out:
        with _doing("write the results file", out):
            report.write_json_atomic(result.to_gradescope(), out)
    if csv_path:
        from lab.grading import gradebook

        with _doing("write the gradebook", csv_path):
            report.write_text_atomic(gradebook.gradebook_text(
                [gradebook.ClassRow(report.student_names([target])[0], result)],
                sorted(set(options.get("exercises") or ())) or report.exercises_of([result])),
                csv_path)
    return result.format(), result.full_marks
