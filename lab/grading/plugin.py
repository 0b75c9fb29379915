"""The pytest plugin that turns the exercise checks into a score: ``-p lab.grading.plugin``.

A check is a pytest test in ``lab/grading/checks/test_ex<N>_*.py`` (or in an instructor's
``--hidden-dir``), run in the trusted process; it calls the student's functions through the
``student`` fixture and records what it compared through the ``cases`` fixture::

    pytestmark = pytest.mark.exercise(1)

    @pytest.mark.points(2)
    def test_rot_x_matches_mujoco(student, cases):
        for a in (0.0, 0.3, -2.0):
            got = student.call("rot_x", a)
            cases.check(np.allclose(got, rot_x(a), atol=1e-6), input={"alpha": a},
                        expected=rot_x(a), got=got, mistake=diagnose(...),
                        func="rot_x", tol=1e-6)    # a value case: constants earn nothing

Options: ``--submission PATH`` (the file to grade), ``--lab-results PATH`` (the raw results as
JSON), ``--exercise N`` (repeatable), ``--hidden-dir DIR`` (more check files, hidden by
default), ``--no-hidden`` (leave the hidden checks out), ``--lab-limits JSON`` (the fields of
:class:`lab.grading.isolation.sandbox.Limits`).

Markers: ``points(p)`` (required on every check: its maximum score), ``exercise(n)`` (or the
``test_ex<N>_`` file name), ``hidden`` (Gradescope visibility "after_published"; the terminal
report shows its score only; ``hidden(False)`` makes a check of ``--hidden-dir`` visible),
``title(ko="…")`` (the check's Korean title; the English one is its docstring's first line).

Language: every text of the feedback is a message of :mod:`lab.locale` (areas ``report`` and
``checks``) in the language of ``$LAB_LANG`` (the grader's ``--lang`` sets it; Korean by
default), the check's title too (``title(ko=…)`` under ``ko``, the docstring under ``en``). The
sandbox's messages about the student's code (a missing function, a timeout, an import that
failed) are put in that language here.

Scoring: a check scores points × credit / cases, where each case recorded through ``cases``
earns a credit between 0 and 1 by one of three rules, so that a function that ignores its input
(returns a constant, its argument, always True, always raises) earns nothing:

- a **plain** case, ``cases.check(ok, …)`` without ``func=``: 1 when it passed;
- a **value** case, ``cases.check(ok, func=f, key=k, tol=t, …)``: 1 when it passed *and* the
  same function ``f`` passed another case of this check whose answer ``k`` is different, i.e.
  further apart than any one result can be from both within the tolerance ``t``
  (max |k₁ − k₂| > t·max(1, |k₁|) + t·max(1, |k₂|); a string key such as "raises" differs from
  every array). A constant can only be within the tolerance of answers that are all the same,
  so its passes earn nothing; a correct function passes cases with many answers. ``key``
  defaults to ``expected``. A check that tests a *property* (AᵀA = I, D · D⁻¹ = I, a tool point
  consistent with the frames) must fold the value into ``ok`` (the property case passes only
  when the value matches the answer key), since constants have properties too;
- a **predicate** case, ``cases.classify(ok, want=w, func=f, …)`` (``w``: the true class,
  ``ok``: the answer was right): the n cases of ``f`` in the check together earn
  n × max(0, TPR + TNR − 1), TPR the share of ``want=True`` cases answered right, TNR that of
  ``want=False`` (Youden's J). Answering one class only, or at random, earns nothing; a few
  errors cost in proportion to their class. Both classes must be present.

A check scores 0 when it could not run (its setup failed, a
:class:`~lab.grading.isolation.sandbox.StudentError` escaped, ``cases.require`` failed, the
check raised anything but an assertion) or when it failed with no case recorded; full points
when it passed, with or without cases. A check with a failing or an uncredited case fails.

Workers: the visible checks run first, all in one student process; the hidden ones after them,
in a **fresh** process started once the visible one is closed, so that nothing a hidden check
passes to the student's code (recorded in a global or a file) can come back in a visible
check's feedback. The results keep the collection order.

The results file is a JSON list, one entry per check in collection order: ``name``,
``exercise``, ``points``, ``score``, ``status`` ("passed" / "failed"), ``visibility``
("visible" / "after_published"), ``output`` (the feedback). It is written (atomically) right
after collection with every check at 0 ("not run"), and again when the session ends, so a run
that dies leaves the list of its checks behind.
"""

from __future__ import annotations

import inspect
import json
import math
import re
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import pytest

from lab.grading.report import (
    HIDDEN,
    VISIBLE,
    display_width,
    format_points,
    format_value,
    labelled,
    pad,
    write_json_atomic,
)
from lab.locale import current, say

_EXERCISE_FILE = re.compile(r"^test_ex(\d+)(?:_|\.py$)")
_LABELS = ("report.input", "report.expected", "report.received")


@dataclass(frozen=True)
class _Check:
    name: str
    exercise: int
    points: float
    visibility: str


@dataclass(frozen=True)
class _Outcome:
    score: float
    status: str
    output: str


class _State:
    def __init__(self, results_path: Path | None, hidden_dir: Path | None):
        self.results_path = results_path
        self.hidden_dir = hidden_dir
        self.items: list[pytest.Item] = []
        self.collected = False  # the checks collected and validated
        self.outcomes: dict[str, _Outcome | None] = {}  # None: skipped, not scored
        #: The names the submission's left-out imports would have bound (``lab``, ``rot_x``):
        #: a function that uses one fails with a note that it is not there when grading.
        self.excluded_names: frozenset[str] = frozenset()


_STATE = pytest.StashKey[_State]()
_CHECK = pytest.StashKey[_Check]()
_CASES = pytest.StashKey["Cases"]()


# ---------------------------------------------------------------------------- options, markers


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("lab", "the kinematics lab's autograder")
    group.addoption("--submission", metavar="PATH",
                    help="the student's notebook or .py file to grade")
    group.addoption("--lab-results", metavar="PATH",
                    help="write the per-check results (score, feedback) to PATH as JSON")
    group.addoption("--exercise", type=int, action="append", metavar="N",
                    help="run only the checks of exercise N (repeatable)")
    group.addoption("--hidden-dir", metavar="DIR",
                    help="a folder of instructor check files, collected too; their checks "
                    "are hidden unless marked hidden(False)")
    group.addoption("--no-hidden", action="store_true",
                    help="leave out the hidden checks")
    group.addoption("--lab-limits", metavar="JSON",
                    help="the student process's limits, as a JSON object of "
                    "lab.grading.isolation.sandbox.Limits fields")


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers", "points(p): the check's maximum score (required on every check)")
    config.addinivalue_line(
        "markers", "exercise(n): the exercise the check belongs to (default: the N of the "
        "file name test_ex<N>_*.py)")
    config.addinivalue_line(
        "markers", "hidden(flag=True): details shown after the grades are published "
        "(Gradescope visibility after_published); the terminal shows the score only")
    config.addinivalue_line(
        "markers", "title(ko=...): the check's title in Korean, shown under --lang ko (the "
        "English title is the docstring's first line)")
    results = config.getoption("lab_results")
    if results and not config.getoption("submission"):
        raise pytest.UsageError("--lab-results needs --submission PATH: the file to grade")
    hidden = config.getoption("hidden_dir")
    hidden_dir = None
    if hidden:
        hidden_dir = Path(hidden).resolve()
        if not hidden_dir.is_dir():
            raise pytest.UsageError(f"--hidden-dir {hidden!r} is not a folder")
        given = {Path(str(a).split("::")[0]).resolve() for a in config.args}
        if hidden_dir not in given:
            config.args.append(str(hidden_dir))
    config.stash[_STATE] = _State(Path(results).resolve() if results else None, hidden_dir)


# ---------------------------------------------------------------------------- collection


def _number(value) -> bool:
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value))


def _title(item: pytest.Function, errors: list[str]) -> str | None:
    """The ``title(ko="…")`` marker's Korean title (None without the marker)."""
    marker = item.get_closest_marker("title")
    if marker is None:
        return None
    text = marker.kwargs.get("ko")
    if marker.args or set(marker.kwargs) != {"ko"} or not isinstance(text, str) \
            or not text.strip() or "\n" in text.strip():
        errors.append(f"{item.nodeid}: @pytest.mark.title needs one line of text as ko=\"…\"; "
                      f"got title(*{marker.args!r}, **{marker.kwargs!r})")
        return None
    return text.strip().rstrip(".")


def _readable_name(item: pytest.Function, errors: list[str]) -> str:
    """The check's title in the language in use: under ``ko`` its ``title(ko=…)`` marker, else
    (and under ``en``) the docstring's first line, else the function's name without ``test_``;
    with the parameters' id."""
    doc = inspect.getdoc(item.function)
    korean = _title(item, errors)
    if korean is not None and current() == "ko":
        base = korean
    elif doc and doc.strip():
        base = doc.strip().splitlines()[0].rstrip(".")
    else:
        base = item.originalname.removeprefix("test_")
        if item.cls is not None:
            base = f"{item.cls.__name__.removeprefix('Test')}.{base}"
    callspec = getattr(item, "callspec", None)
    if callspec is not None:
        base += f" [{callspec.id}]"
    return base


def _describe(item: pytest.Item, hidden_dir: Path | None, errors: list[str]) -> _Check | None:
    where = item.nodeid
    if not isinstance(item, pytest.Function):
        errors.append(f"{where}: not a test function; a check must be one")
        return None
    marker = item.get_closest_marker("points")
    points = None
    if marker is None:
        errors.append(f"{where}: no @pytest.mark.points(p) marker; every check needs its "
                      f"maximum score")
    elif len(marker.args) != 1 or marker.kwargs or not _number(marker.args[0]) \
            or marker.args[0] <= 0:
        errors.append(f"{where}: @pytest.mark.points needs one positive number; got "
                      f"points{marker.args!r}")
    else:
        points = float(marker.args[0])

    marker = item.get_closest_marker("exercise")
    exercise = None
    if marker is not None:
        if len(marker.args) != 1 or not isinstance(marker.args[0], int) \
                or isinstance(marker.args[0], bool) or marker.args[0] < 0:
            errors.append(f"{where}: @pytest.mark.exercise needs one exercise number; got "
                          f"exercise{marker.args!r}")
        else:
            exercise = marker.args[0]
    else:
        match = _EXERCISE_FILE.match(item.path.name)
        if match:
            exercise = int(match.group(1))
        else:
            errors.append(f"{where}: no exercise: mark it @pytest.mark.exercise(n) or name its "
                          f"file test_ex<N>_*.py")

    marker = item.get_closest_marker("hidden")
    in_hidden_dir = hidden_dir is not None and item.path.resolve().is_relative_to(hidden_dir)
    hidden = in_hidden_dir if marker is None else bool(marker.args[0] if marker.args else True)
    if points is None or exercise is None:
        return None
    name = _readable_name(item, errors)
    return _Check(name, exercise, points, HIDDEN if hidden else VISIBLE)


def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config,
                                  items: list[pytest.Item]) -> None:
    state = config.stash[_STATE]
    errors: list[str] = []
    for item in items:
        check = _describe(item, state.hidden_dir, errors)
        if check is not None:
            item.stash[_CHECK] = check
    if errors:
        raise pytest.UsageError("these checks are not gradable:\n  " + "\n  ".join(errors))
    wanted = set(config.getoption("exercise") or ())
    no_hidden = config.getoption("no_hidden")
    keep, drop = [], []
    for item in items:
        check = item.stash[_CHECK]
        if (wanted and check.exercise not in wanted) or (no_hidden and check.visibility == HIDDEN):
            drop.append(item)
        else:
            keep.append(item)
    if drop:
        config.hook.pytest_deselected(items=drop)
    state.items = list(keep)  # the results keep the collection order
    # run the visible checks first: the hidden ones get a fresh worker after them (``student``)
    items[:] = sorted(keep, key=lambda item: item.stash[_CHECK].visibility == HIDDEN)
    state.collected = True


def pytest_collection_finish(session: pytest.Session) -> None:
    state = session.config.stash[_STATE]
    if session.testsfailed:  # a check file did not import: pytest stops, nothing is graded
        state.collected = False
    # (also called when collection failed: then there is nothing to write)
    if state.results_path is not None and state.collected:
        _write(state, final=False)


# ---------------------------------------------------------------------------- fixtures


@dataclass(frozen=True)
class _Case:
    ok: bool
    func: str | None        # None: a plain case
    key: object = None      # value cases: the answer (a float array or a string)
    tol: float = 0.0
    want: bool | None = None  # predicate cases: the true class


def _default_classes() -> tuple[str, str]:
    return say("report.class_true"), say("report.class_false")


class Cases:
    """The cases one check compares, for partial credit (the ``cases`` fixture).

    ``check(ok, input=, expected=, got=, frame=, mistake=, note=, func=, key=, tol=)`` records
    one case and returns ``ok`` (with ``func``: a value case of that function, credited only
    when the function also passed a case with another answer ``key``, default ``expected``);
    ``classify(ok, want=, func=, classes=, …)`` records one case of a predicate (scored with
    Youden's J over the function's cases); ``require(ok, message)`` fails the whole check (score
    0) unless ``ok``. See the module doc for the rules. The feedback shows the first failing
    case and says why passed cases earned less than full credit.
    """

    def __init__(self) -> None:
        self.records: list[_Case] = []
        self.first_failure: str | None = None
        self.first_failure_index = 0
        self.required: str | None = None
        self._classes: dict[str, tuple[str, str]] = {}

    @property
    def total(self) -> int:
        return len(self.records)

    @property
    def passed(self) -> int:
        return sum(c.ok for c in self.records)

    @property
    def failed(self) -> int:
        return self.total - self.passed

    def check(self, ok, *, input=None, expected=None, got=None, frame=None, mistake=None,
              note=None, func: str | None = None, key=None, tol: float = 1e-6) -> bool:
        ok = _truth(ok, "cases.check")
        if func is None:
            record = _Case(ok, None)
        else:
            record = _Case(ok, str(func), _key(expected if key is None else key), float(tol))
        self._record(record, input, expected, got, frame, mistake, note)
        return ok

    def classify(self, ok, *, want: bool, func: str, input=None, expected=None, got=None,
                 mistake=None, note=None, classes: tuple[str, str] | None = None) -> bool:
        """One case of the predicate ``func``: ``want`` the true class, ``ok`` whether the
        student's answer was right. ``classes`` names the two classes in the feedback
        (for want True, for want False)."""
        ok = _truth(ok, "cases.classify")
        if classes is not None:
            self._classes[str(func)] = (str(classes[0]), str(classes[1]))
        self._record(_Case(ok, str(func), want=bool(want)), input, expected, got, None,
                     mistake, note)
        return ok

    def _record(self, record: _Case, input, expected, got, frame, mistake, note) -> None:
        self.records.append(record)
        if not record.ok and self.first_failure is None:
            self.first_failure_index = self.total
            self.first_failure = _describe_case(input, expected, got, frame, mistake, note)

    def require(self, ok, message: str) -> None:
        if not _truth(ok, "cases.require"):
            self.required = str(message)
            pytest.fail(str(message), pytrace=False)

    # -- scoring ---------------------------------------------------------------------------------

    def _groups(self, predicate: bool) -> dict[str, list[_Case]]:
        groups: dict[str, list[_Case]] = {}
        for c in self.records:
            if c.func is not None and (c.want is not None) == predicate:
                groups.setdefault(c.func, []).append(c)
        return groups

    def _uncredited(self) -> dict[str, int]:
        """{function: its passed value cases that earn nothing (no passed other answer)}."""
        out = {}
        for func, group in self._groups(predicate=False).items():
            passed = [c for c in group if c.ok]
            lone = sum(not any(_differ(c, d) for d in passed) for c in passed)
            if lone:
                out[func] = lone
        return out

    def _youden(self) -> dict[str, tuple[int, int, int, int, Fraction]]:
        """{predicate: (right True cases, True cases, right False cases, False cases, J)}."""
        out = {}
        for func, group in self._groups(predicate=True).items():
            pos = [c for c in group if c.want]
            neg = [c for c in group if not c.want]
            if not pos or not neg:
                raise ValueError(f"the predicate cases of {func} need both classes (want=True "
                                 f"and want=False); got only want={bool(pos)}")
            tp, tn = sum(c.ok for c in pos), sum(c.ok for c in neg)
            j = max(Fraction(0), Fraction(tp, len(pos)) + Fraction(tn, len(neg)) - 1)
            out[func] = (tp, len(pos), tn, len(neg), j)
        return out

    def credit(self) -> Fraction:
        """The cases' credit, between 0 and :attr:`total` (see the module doc)."""
        plain = sum(c.ok for c in self.records if c.func is None)
        values = sum(c.ok for c in self.records if c.func is not None and c.want is None)
        values -= sum(self._uncredited().values())
        predicates = sum(((tp_n + tn_n) * j for _, tp_n, _, tn_n, j in self._youden().values()),
                         Fraction(0))
        return Fraction(plain + values) + predicates

    def feedback(self) -> str:
        lines = []
        if not self.failed:
            if self.total:
                lines.append(say("report.all_passed", total=self.total))
        else:
            lines = [say("report.some_passed", passed=self.passed, total=self.total,
                         index=self.first_failure_index)]
            lines += ["  " + line for line in (self.first_failure or "").splitlines()]
            if self.failed > 1:
                others = self.failed - 1
                lines.append(say("report.more_failed_one" if others == 1
                                 else "report.more_failed_many", count=others))
        for func, lone in self._uncredited().items():
            lines.append(say("report.uncredited_one" if lone == 1 else "report.uncredited_many",
                             count=lone, func=func))
        for func, (tp, p, tn, n, j) in self._youden().items():
            if tp < p or tn < n:
                yes, no = self._classes.get(func) or _default_classes()
                lines.append(say("report.youden", func=func, tp=tp, p=p, tn=tn, n=n, yes=yes,
                                 no=no, j=_fraction(j)))
        return "\n".join(lines)


def _fraction(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def _key(value):
    """A value case's answer for comparing answers: a float array, else its text."""
    if isinstance(value, str) or value is None:
        return value
    try:
        import numpy as np

        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        return repr(value)
    return arr


def _differ(a: _Case, b: _Case) -> bool:
    """Whether no one result can be within the tolerance of both answers."""
    x, y = a.key, b.key
    if isinstance(x, str) or isinstance(y, str) or x is None or y is None:
        return not (isinstance(x, str) and isinstance(y, str) and x == y) and \
            not (x is None and y is None)
    import numpy as np

    if x.shape != y.shape:
        return True
    if x.size == 0:
        return False
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        return not np.array_equal(x, y, equal_nan=True)
    scale_x = max(1.0, float(np.max(np.abs(x))))
    scale_y = max(1.0, float(np.max(np.abs(y))))
    return float(np.max(np.abs(x - y))) > a.tol * scale_x + b.tol * scale_y


def _truth(ok, where: str) -> bool:
    shape = getattr(ok, "shape", ())
    if shape not in ((), (1,)):
        raise TypeError(f"{where}(ok) needs one True or False; got an array of shape {shape} "
                        f"(use np.allclose or .all())")
    return bool(ok)


def _describe_case(input, expected, got, frame, mistake, note) -> str:
    """One case as the feedback shows it: the input, expected and received values one under
    the other (their labels padded to one terminal width, so the values line up), then the
    first frame that differs, the likely mistake and the note."""
    lines = []
    labels = [say(key) for key in _LABELS]
    width = max(map(display_width, labels))
    for label, value in zip(labels, (input, expected, got), strict=True):
        if value is not None:
            lines.append(labelled(pad(label, width), format_value(value)))
    if frame:
        lines.append(say("report.frame", frame=frame))
    if mistake:
        lines.append(say("report.mistake", mistake=mistake))
    if note:
        lines.append(str(note))
    return "\n".join(lines)


@pytest.fixture
def cases(request: pytest.FixtureRequest) -> Cases:
    """The check's case recorder (partial credit); see :class:`Cases`."""
    recorder = Cases()
    request.node.stash[_CASES] = recorder
    return recorder


class _Workers:
    """The student processes of a run: one per phase (visible, then hidden), never shared.

    A check asks for the process of its visibility; when that is not the current one, the
    current process is closed first and a fresh one started, so the hidden checks' inputs never
    reach the process that answers the visible checks (and the other way round). A start-up
    failure is kept and raised again for every check of that phase.
    """

    def __init__(self, config: pytest.Config, session: pytest.Session):
        self.config = config
        self.session = session
        self.phase: str | None = None
        self.process = None
        self.error: BaseException | None = None

    def get(self, phase: str):
        if phase != self.phase:
            self.close()
            self.phase = phase
            self.error = None
            try:
                self.process = self._start()
            except (Exception, pytest.fail.Exception) as exc:
                self.error = exc
        if self.error is not None:
            raise self.error
        return self.process

    def _start(self):
        path = self.config.getoption("submission")
        if not path:
            pytest.fail("no submission to grade: give --submission PATH", pytrace=False)
        from lab.grading.isolation.sandbox import Limits, StudentProcess
        from lab.grading.source import load_submission

        raw = self.config.getoption("lab_limits")
        limits = Limits(**json.loads(raw)) if raw else Limits()
        try:
            submission = load_submission(path)
            self.config.stash[_STATE].excluded_names = frozenset(submission.excluded_names)
            process = StudentProcess(submission, limits)
            process.__enter__()
        except Exception as exc:
            if not _is_student_error(exc):  # the grader's failure, not the student's: stop
                self.session.shouldstop = (f"the grader could not start the student's "
                                           f"process: {type(exc).__name__}: {exc}")
            raise
        return process

    def close(self) -> None:
        process, self.process = self.process, None
        if process is not None:
            process.__exit__(None, None, None)


@pytest.fixture(scope="session")
def _lab_workers(request: pytest.FixtureRequest):
    workers = _Workers(request.config, request.session)
    try:
        yield workers
    finally:
        workers.close()


@pytest.fixture
def student(request: pytest.FixtureRequest, _lab_workers: _Workers):
    """The student's functions in their isolated process: ``student.call("rot_x", 0.3)``.

    One process serves all the visible checks; the hidden checks get a fresh one, started
    after the visible one is closed (see :class:`_Workers`)."""
    check = request.node.stash.get(_CHECK, None)
    return _lab_workers.get(check.visibility if check is not None else VISIBLE)


# ---------------------------------------------------------------------------- scoring


def _is_student_error(exc: BaseException) -> bool:
    from lab.grading.isolation.sandbox import StudentError

    return isinstance(exc, StudentError)


# The sandbox's messages about the student's code (lab.grading.isolation.sandbox,
# lab.grading.isolation.worker), in
# English there: each pattern's fields go into a message of lab.locale; "inner" is translated
# again (the error an import met). A message no pattern knows is shown as it is.
_SANDBOX = [(re.compile(pattern, re.DOTALL), key) for pattern, key in (
    (r"the submission defines no function (?P<func>.+?)\(\)", "report.missing"),
    (r"(?P<func>.+?)\(\) did not finish within (?P<seconds>\S+) s \(an endless loop\?\); it "
     r"was stopped and is not run again", "report.sandbox_timeout"),
    (r"(?P<func>.+?)\(\) wrote more than (?P<mb>\S+) MB of files; it was stopped and is not "
     r"run again", "report.sandbox_disk"),
    (r"the worker process running (?P<func>.+?)\(\) died \((?P<status>.*)\); the function is "
     r"not run again", "report.sandbox_died"),
    (r"the worker's reply to (?P<func>.+?)\(\) was not readable \((?P<why>.*)\); the function "
     r"is not run again", "report.sandbox_unreadable"),
    (r"importing the submission did not finish within (?P<seconds>\S+) s \(an endless loop "
     r"at the top level\?\)", "report.import_timeout"),
    (r"importing the submission wrote more than (?P<mb>\S+) MB of files", "report.import_disk"),
    (r"the worker ended while importing the submission \((?P<status>.*)\)",
     "report.import_died"),
    (r"the submission could not be imported again after a failed call: (?P<inner>.*)",
     "report.import_again"),
    (r"importing the submission failed: (?P<inner>.*)", "report.import_failed"),
    (r"the function returned more than (?P<count>\d+) numbers", "report.too_many_numbers"),
    (r"the function returned (?P<what>.*)", "report.returned"),
    (r"the result cannot be read as an array of numbers \((?P<why>.*)\)", "report.not_numbers"),
    (r"the result is nested too deeply", "report.result_deep"),
    (r"a number too large for a float", "report.number_too_large"),
    (r"SystemExit: (?P<value>.*) \(the code called sys\.exit\)", "report.sys_exit"),
    (r"MemoryError \(a submission may use at most (?P<gb>\S+) GB of memory\)",
     "report.memory"),
)]
#: What an exception's message says when the student's code needs something the grading does
#: not have: a module (``No module named 'lab'``) or a name a left-out import would have bound.
_NO_MODULE = re.compile(r"No module named '(?P<name>[^'.]+)")
_UNDEFINED = re.compile(r"name '(?P<name>\w+)' is not defined")


def _sandbox_text(message: str, depth: int = 0) -> str:
    """A sandbox message in the language in use (see :data:`_SANDBOX`)."""
    for pattern, key in _SANDBOX:
        match = pattern.fullmatch(message)
        if match:
            fields = match.groupdict()
            if "inner" in fields and depth < 3:
                fields["inner"] = _sandbox_text(fields["inner"], depth + 1)
            return say(key, **fields) if fields else say(key)
    return message


def _unavailable_note(message: str, excluded: frozenset[str]) -> str | None:
    """The note for code that uses a module the grading has not (``lab``, ``mujoco``, a
    left-out import's name), or None."""
    import sys

    found = _NO_MODULE.search(message)
    if found and found.group("name") not in sys.stdlib_module_names:
        return say("report.not_in_grading", name=found.group("name"))
    found = _UNDEFINED.search(message)
    if found and found.group("name") in excluded:
        return say("report.not_in_grading", name=found.group("name"))
    return None


def _student_reason(exc, excluded: frozenset[str] = frozenset()) -> str:
    """The text of a :class:`~lab.grading.isolation.sandbox.StudentError` ``exc`` for the
    student, in the language in use."""
    message = exc.message.strip()
    if not message:
        return say("report.code_failed", kind=exc.kind)
    text = _sandbox_text(message)
    note = _unavailable_note(message, excluded)
    return text + (f"\n{note}" if note else "")


def _short(text: str, lines: int = 20) -> str:
    parts = text.strip().splitlines()
    return "\n".join(parts[:lines] + (["…"] if len(parts) > lines else []))


def _error_text(excinfo: pytest.ExceptionInfo, stage: str,
                excluded: frozenset[str] = frozenset()) -> str:
    """``stage``: "start" (the setup failed) or "finish" (the check did)."""
    exc = excinfo.value
    if _is_student_error(exc):
        return _student_reason(exc, excluded)
    if isinstance(exc, pytest.fail.Exception):
        return _short(_sandbox_text(str(exc.msg)))
    return _short(say(f"report.could_not_{stage}", error=f"{excinfo.typename}: {exc}"))


def _case_score(points: float, cases: Cases) -> tuple[float, bool]:
    """(points × credit / cases, whether every case earned its full credit)."""
    credit = cases.credit()
    score = Fraction(points) * credit / cases.total
    return round(min(points, float(score)), 6), credit == cases.total


def _score(check: _Check, cases: Cases | None, excinfo,
           excluded: frozenset[str] = frozenset()) -> _Outcome | None:
    points = check.points
    if excinfo is None:
        if cases is None or not cases.total:
            return _Outcome(points, "passed", cases.feedback() if cases is not None else "")
        try:
            score, full = _case_score(points, cases)
        except ValueError as exc:  # the check's own mistake (a predicate with one class)
            return _Outcome(0.0, "failed", say("report.could_not_finish", error=exc))
        return _Outcome(points if full else score, "passed" if full else "failed",
                        cases.feedback())
    if excinfo.errisinstance(pytest.skip.Exception):
        return None
    exc = excinfo.value
    if _is_student_error(exc):
        return _Outcome(0.0, "failed", _student_reason(exc, excluded))
    if cases is not None and cases.required is not None:
        return _Outcome(0.0, "failed", cases.required)
    if isinstance(exc, (AssertionError, pytest.fail.Exception)):
        message = _error_text(excinfo, "finish", excluded)
        if cases is not None and cases.total:
            try:
                score, full = _case_score(points, cases)
            except ValueError as error:
                return _Outcome(0.0, "failed", say("report.could_not_finish", error=error))
            text = "" if full else cases.feedback()
            return _Outcome(score, "failed", "\n".join(filter(None, [text, message])))
        return _Outcome(0.0, "failed", message)
    return _Outcome(0.0, "failed", _error_text(excinfo, "finish", excluded))


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo):
    report = yield
    check = item.stash.get(_CHECK, None)
    state = item.config.stash.get(_STATE, None)
    if check is None or state is None:
        return report
    if report.when == "setup" and report.failed:
        state.outcomes[item.nodeid] = _Outcome(0.0, "failed", _error_text(
            call.excinfo, "start", state.excluded_names))
    elif report.when == "setup" and report.skipped:
        state.outcomes[item.nodeid] = None
    elif report.when == "call":
        outcome = _score(check, item.stash.get(_CASES, None), call.excinfo,
                         state.excluded_names)
        state.outcomes[item.nodeid] = outcome
        if outcome is not None and outcome.status == "failed" and report.passed:
            report.outcome = "failed"  # a failing case fails the check
            report.longrepr = outcome.output
    return report


# ---------------------------------------------------------------------------- results


def _entries(state: _State, final: bool) -> list[dict]:
    out = []
    for item in state.items:
        check = item.stash[_CHECK]
        if final and item.nodeid in state.outcomes:
            outcome = state.outcomes[item.nodeid]
            if outcome is None:  # skipped: not part of the grade
                continue
        else:
            outcome = _Outcome(0.0, "failed", say("report.not_run"))
        out.append({"name": check.name, "exercise": check.exercise, "points": check.points,
                    "score": min(check.points, max(0.0, outcome.score)),
                    "status": outcome.status, "visibility": check.visibility,
                    "output": outcome.output})
    return out


def _write(state: _State, final: bool) -> None:
    write_json_atomic(_entries(state, final), state.results_path)


def pytest_sessionfinish(session: pytest.Session, exitstatus) -> None:
    state = session.config.stash.get(_STATE, None)
    if state is not None and state.results_path is not None and state.collected \
            and state.items:
        _write(state, final=True)


def pytest_terminal_summary(terminalreporter, exitstatus, config: pytest.Config) -> None:
    state = config.stash.get(_STATE, None)
    if state is None or not state.items:
        return
    entries = _entries(state, final=True)
    score = sum(e["score"] for e in entries)
    top = sum(e["points"] for e in entries)
    terminalreporter.write_line(f"lab score: {format_points(score)}/{format_points(top)} "
                                f"over {len(entries)} check(s)")
