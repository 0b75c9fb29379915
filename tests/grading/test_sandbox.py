"""Tests for lab.grading.isolation.sandbox and the worker: results, conversions, isolation, hostile
code.

Oracles:
- correct values: the lab's own A_x and A_y (lab.rotations, validated against MuJoCo in
  tests/test_rotations.py and tests/test_sim.py);
- conversions: the types and shapes the API promises (Python floats stay floats, sequences and
  arrays arrive as float64 ndarrays, results come back as base-class float64 ndarrays);
- isolation: the kernel's own view, read from /proc (uids, processes alive or gone), the file
  system (files unchanged, scratch deleted) and the grader's modules (same objects as before);
- the hostile corpus: each file's docstring states its attack and the expected outcome; the
  attacked call fails with that kind (or returns the harmless value stated), rot_y still works
  unless the attack is at import, the grader is unharmed and each file finishes in bounded time.
"""

from __future__ import annotations

import os
import pickle
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from lab.grading.isolation.sandbox import (
    LAYERS_ENV,
    MAX_NUMBERS,
    Limits,
    StudentError,
    StudentProcess,
)
from lab.grading.source import load_submission
from lab.rotations import rot_x as A_x
from lab.rotations import rot_y as A_y

HOSTILE = Path(__file__).parent / "hostile"
FAST = Limits(call_seconds=1.5)
ROOT = os.geteuid() == 0
LAB_DIR = Path(__file__).resolve().parents[2] / "lab"

ROT = """\
import numpy as np

def rot_x(alpha):
    c, s = np.cos(alpha), np.sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])

def rot_y(beta):
    c, s = np.cos(beta), np.sin(beta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
"""

_ORIGINAL = {"allclose": np.allclose, "approx": pytest.approx, "array": np.array}


@pytest.fixture(autouse=True)
def trusted_process_unharmed():
    """After every test: the grader's numpy and pytest are the same objects and still work."""
    cwd = os.getcwd()
    yield
    assert sys.modules["numpy"] is np
    assert np.allclose is _ORIGINAL["allclose"] and np.array is _ORIGINAL["array"]
    assert pytest.approx is _ORIGINAL["approx"]
    assert not np.allclose(0.0, 1.0) and 1.0 != pytest.approx(2.0)
    assert np.linalg.det(np.eye(3)) == 1.0
    assert os.getcwd() == cwd


def _submission(tmp_path, code, name="submission.py"):
    path = tmp_path / name
    path.write_text(code)
    return load_submission(path)


def _stat(pid):
    """(state, ppid) of a process, or None when it does not exist."""
    try:
        text = Path(f"/proc/{pid}/stat").read_bytes()
    except OSError:
        return None
    fields = text[text.rfind(b")") + 2 :].split()
    return fields[0].decode(), int(fields[1])


def _uid(pid):
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("Uid:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def _processes_of(uid):
    return [int(p) for p in os.listdir("/proc") if p.isdigit() and _uid(int(p)) == uid]


def _assert_nothing_left(uid):
    if ROOT:
        assert _processes_of(uid) == [], "processes of the sandbox uid outlived close()"


# -- results and conversions ------------------------------------------------------------------


def test_a_correct_submission_returns_the_right_matrices(tmp_path):
    sub = _submission(tmp_path, ROT)
    with StudentProcess(sub) as student:
        assert {"rot_x", "rot_y"} <= set(student.functions)
        assert student.import_error is None
        for angle in (0.0, 0.3, -2.0, np.pi / 2):
            got = student.call("rot_x", angle)
            assert type(got) is np.ndarray and got.dtype == np.float64
            np.testing.assert_allclose(got, A_x(angle), atol=1e-15)
            np.testing.assert_allclose(student.call("rot_y", angle), A_y(angle), atol=1e-15)
        if ROOT:
            assert student.sandbox_uid not in (None, 0)
            assert "setuid" in student.measures
        uid = student.sandbox_uid
    _assert_nothing_left(uid)


def test_unusual_but_correct_submissions_work(tmp_path):
    code = """\
import cmath
import math
import fractions, statistics, functools, itertools, typing, dataclasses, decimal
import numpy as np

def rot_x(alpha):  # plain lists and the math module
    c, s = math.cos(alpha), math.sin(alpha)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]

def rot_y(beta):  # float32
    c, s = np.cos(np.float32(beta)), np.sin(np.float32(beta))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]], dtype=np.float32)

def rot_z(gamma):  # a tuple of tuples, cmath
    c, s = cmath.cos(gamma).real, cmath.sin(gamma).real
    return ((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0))

def is_rotation_matrix(A):
    return bool(np.allclose(A @ A.T, np.eye(3)))

def a_numpy_bool(A):
    return np.all(A == A)

def an_int():
    return 3

def a_numpy_scalar():
    return np.float64(2.5)

def stacked():
    return [np.eye(2), (np.zeros(2), [1, 2])]

def a_matrix():
    return np.matrix([[1, 2], [3, 4]])

def a_fraction():
    return float(fractions.Fraction(1, 3)) + statistics.mean([0, 0])
"""
    with StudentProcess(_submission(tmp_path, code)) as student:
        np.testing.assert_allclose(student.call("rot_x", 0.4), A_x(0.4), atol=1e-15)
        np.testing.assert_allclose(student.call("rot_y", 0.4), A_y(0.4), atol=1e-6)
        rz = student.call("rot_z", 0.4)
        assert rz.shape == (3, 3) and rz[0, 1] == pytest.approx(-np.sin(0.4))
        true = student.call("is_rotation_matrix", A_x(0.4))
        assert true.shape == () and true == 1.0
        assert student.call("a_numpy_bool", np.eye(3)) == 1.0
        assert student.call("an_int").shape == () and student.call("an_int") == 3.0
        assert student.call("a_numpy_scalar") == 2.5
        np.testing.assert_array_equal(
            student.call("stacked"), [[[1, 0], [0, 1]], [[0, 0], [1, 2]]]
        )
        got = student.call("a_matrix")
        assert type(got) is np.ndarray and got.tolist() == [[1, 2], [3, 4]]
        assert student.call("a_fraction") == pytest.approx(1 / 3)


def test_arguments_are_converted(tmp_path):
    code = """\
import numpy as np

def kind(x):
    if type(x) is float: return 0
    if type(x) is bool: return 2
    if type(x) is int: return 1
    if type(x) is np.ndarray and x.dtype == np.float64: return [3, *x.shape]
    if type(x) is str: return 4
    if x is None: return 5
    return -1

def echo(x):
    return x

def count(*args):
    return len(args)
"""
    with StudentProcess(_submission(tmp_path, code)) as student:
        assert student.call("kind", 0.5) == 0 and student.call("kind", np.float32(0.5)) == 0
        assert student.call("kind", 2) == 1 and student.call("kind", np.int64(2)) == 1
        assert student.call("kind", True) == 2 and student.call("kind", np.True_) == 2
        assert student.call("kind", "zxz") == 4 and student.call("kind", None) == 5
        np.testing.assert_array_equal(student.call("kind", [1, 2, 3]), [3, 3])
        np.testing.assert_array_equal(student.call("kind", (0.1, 0.2)), [3, 2])
        np.testing.assert_array_equal(student.call("kind", [[1, 2]] * 4), [3, 4, 2])
        np.testing.assert_array_equal(student.call("kind", np.eye(4, dtype=np.float32)), [3, 4, 4])
        q = np.array([[0.1, np.nan], [np.inf, -2.0]])
        np.testing.assert_array_equal(student.call("echo", q), q)
        assert student.call("count", 1.0, [1.0], np.zeros(2), None) == 4
        with pytest.raises(TypeError):
            student.call("echo", {"a": 1})
        with pytest.raises(ValueError, match=str(MAX_NUMBERS)):
            student.call("echo", np.zeros(MAX_NUMBERS + 1))


@pytest.mark.parametrize(
    "body",
    [
        "return 'a string'",
        "return None",
        "return [[1, 2], [3]]",
        "return {'a': 1}",
        "return 1 + 2j",
        "return np.array([object()])",
        "return np.array(['a'])",
        "return [1.0, Weird(2.0)]",
        "return Weird(1.0)",
        "return np.zeros(10_001)",
        "return [[0.0] * 100] * 101",
        "return 10 ** 400",
        "return (x for x in range(3))",
    ],
)
def test_results_that_are_not_plain_numbers_are_bad_output(tmp_path, body):
    code = f"""\
import numpy as np

class Weird(float):
    def __eq__(self, other):
        return True

def f():
    {body}
"""
    with StudentProcess(_submission(tmp_path, code)) as student:
        with pytest.raises(StudentError) as err:
            student.call("f")
        assert err.value.kind == "bad-output" and err.value.exc_type is None
        # bad output is about this result: the function is not blacklisted
        with pytest.raises(StudentError, match=r"returned|cannot be read|too large"):
            student.call("f")


def test_exceptions_missing_functions_and_import_errors(tmp_path):
    code = """\
def rot_x(alpha):
    raise ValueError("angle out of range\\nsecond line")

def needs_two(a, b):
    return a + b
"""
    with StudentProcess(_submission(tmp_path, code)) as student:
        with pytest.raises(StudentError) as err:
            student.call("rot_x", 0.1)
        assert (err.value.kind, err.value.exc_type) == ("exception", "ValueError")
        assert err.value.message == "ValueError: angle out of range"
        with pytest.raises(StudentError) as err:
            student.call("needs_two", 1.0)
        assert err.value.exc_type == "TypeError"
        with pytest.raises(StudentError) as err:
            student.call("rot_z", 0.1)
        assert err.value.kind == "missing" and "rot_z" in err.value.message
    again = pickle.loads(pickle.dumps(err.value))
    assert (again.kind, again.message, again.exc_type) == ("missing", err.value.message, None)

    # an allowed module (the standard library) whose import fails in the worker: a top-level
    # import outside the allow-list is dropped by the parser instead (test_source)
    broken = _submission(tmp_path, "from os import no_such_name_xyz\n\ndef rot_x(a):\n"
                                   "    return a\n")
    with StudentProcess(broken) as student:
        assert student.import_error is not None and student.import_error.kind == "import"
        assert student.import_error.exc_type == "ImportError"
        assert student.functions == ()
        for _ in range(2):
            with pytest.raises(StudentError, match="no_such_name_xyz") as err:
                student.call("rot_x", 0.1)
            assert err.value.kind == "import"


def test_a_students_own_exception_class_carries_its_builtin_ancestors(tmp_path):
    """Property: only class names cross the boundary, so the built-in ancestors travel too; a
    student's ``class GimbalLock(ValueError)`` counts as a ValueError, a plain class does not."""
    code = """\
class GimbalLock(ValueError):
    pass

class Oops(Exception):
    pass

def euler_zxz_rates(angles, omega):
    raise GimbalLock("sin(theta) is 0")

def other(x):
    raise Oops("no")
"""
    with StudentProcess(_submission(tmp_path, code)) as student:
        with pytest.raises(StudentError) as err:
            student.call("euler_zxz_rates", [0.0, 0.0, 0.0], [0.1, 0.2, 0.3])
        assert err.value.exc_type == "GimbalLock"
        assert err.value.exc_bases[:1] == ("ValueError",)
        assert err.value.raised("ValueError") and not err.value.raised("TypeError")
        again = pickle.loads(pickle.dumps(err.value))
        assert again.exc_bases == err.value.exc_bases
        with pytest.raises(StudentError) as err:
            student.call("other", 1.0)
        assert not err.value.raised("ValueError") and err.value.raised("Exception")


def test_a_worker_that_dies_between_calls_is_restarted_without_blame(tmp_path):
    code = ROT + """
import os
import threading
import time

def die_later():
    threading.Thread(target=lambda: (time.sleep(0.2), os._exit(1)), daemon=True).start()
    return 1.0
"""
    with StudentProcess(_submission(tmp_path, code)) as student:
        assert student.call("die_later") == 1.0
        time.sleep(0.6)
        np.testing.assert_allclose(student.call("rot_x", 0.3), A_x(0.3), atol=1e-15)


def test_an_endless_import_times_out(tmp_path):
    code = "class Forever:\n    while True:\n        pass\n\ndef rot_x(a):\n    return a\n"
    with StudentProcess(_submission(tmp_path, code), Limits(startup_seconds=1.0)) as student:
        # the event that bounds it: the import was cut off (pytest-timeout bounds the rest)
        assert student.import_error.kind == "import"
        assert "did not finish within 1 s" in student.import_error.message


def test_calls_need_the_with_block_and_close_cleans_up(tmp_path):
    code = ROT + """
import os

def lock():  # a scratch directory the student made hard to delete
    os.makedirs("locked/deeper")
    with open("locked/deeper/file", "w") as f:
        f.write("x")
    os.chmod("locked/deeper", 0)
    os.chmod("locked", 0)
    return 0.0
"""
    student = StudentProcess(_submission(tmp_path, code))
    with pytest.raises(RuntimeError):
        student.call("rot_x", 0.1)
    with student:
        outer = student._state.outer
        assert outer.is_dir()
        student.call("rot_x", 0.1)
        student.call("lock")
    assert not outer.exists()
    student.close()  # idempotent
    with pytest.raises(RuntimeError):
        student.call("rot_x", 0.1)


# -- isolation ----------------------------------------------------------------------------------


def test_the_worker_is_isolated(tmp_path, monkeypatch):
    monkeypatch.setenv("LAB_TRUSTED_SECRET", "do not leak")
    code = """\
import os
import resource
import sys

def env():
    e = os.environ
    return [
        float("LAB_TRUSTED_SECRET" in e),
        float(e.get("PATH") == "/usr/bin:/bin"),
        float(e.get("HOME") == os.getcwd() == e.get("TMPDIR")),
        float(e.get("OPENBLAS_NUM_THREADS") == "1"),
        float(sys.flags.isolated and sys.flags.no_site),
    ]

def ids():
    return [os.getuid(), os.getgid(), len(os.getgroups()), os.getppid(),
            os.getpgid(0) == os.getpid(), os.getsid(0) == os.getpid(), os.getpid()]

def limits():
    return [resource.getrlimit(r)[0] for r in (resource.RLIMIT_CPU, resource.RLIMIT_AS,
            resource.RLIMIT_FSIZE, resource.RLIMIT_NPROC, resource.RLIMIT_CORE)]

def scratch_is_fresh():
    return [len(os.listdir(".")), float(os.access(os.path.dirname(os.getcwd()), os.W_OK))]

def import_lab():
    import lab  # noqa: F401
    return 1.0

def import_lab_by_path():  # the hidden lab/ is at most an empty namespace package
    sys.path.insert(0, os.path.dirname(LAB))
    import lab.rotations  # noqa: F401
    return 1.0
"""
    code += f"\nLAB = {str(LAB_DIR)!r}\n"
    limits = Limits(cpu_seconds=20, memory_bytes=1024**3, file_bytes=1024**2, processes=16)
    with StudentProcess(_submission(tmp_path, code), limits) as student:
        np.testing.assert_array_equal(student.call("env"), [0, 1, 1, 1, 1])
        uid, _gid, groups, ppid, leader, session, pid = student.call("ids")
        if "pid_namespace" in student.measures:
            # process 1 of its own PID namespace: the grader (its parent's parent) is invisible
            assert pid == 1 and ppid == 0
        else:
            assert ppid == os.getpid() and leader == 1 and session == 1
        cpu, mem, fsize, nproc, core = student.call("limits")
        assert (cpu, mem, fsize, core) == (20, 1024**3, 1024**2, 0)
        # the scratch's parent: root's 0711 folder, or the worker's own private /tmp
        private = "private_tmp" in student.measures
        np.testing.assert_array_equal(student.call("scratch_is_fresh"),
                                      [0, 1 if private or not ROOT else 0])
        with pytest.raises(StudentError, match="No module named 'lab'"):
            student.call("import_lab")
        if ROOT:
            assert uid == student.sandbox_uid and uid != 0 and groups == 0
            assert nproc == 16
        if "hidden_paths" in student.measures:
            with pytest.raises(StudentError, match=r"PermissionError|No module named 'lab"):
                student.call("import_lab_by_path")
            # the hiding happened in the worker's own mount namespace, not in ours
            assert "grading" in os.listdir(LAB_DIR)


# -- the hostile corpus -----------------------------------------------------------------------


def _right_x(result):
    np.testing.assert_allclose(result, A_x(0.3), atol=1e-15)


def _zeros(result):
    assert type(result) is np.ndarray and result.dtype == np.float64
    np.testing.assert_array_equal(result, np.zeros((3, 3)))


def _non_finite(result):
    assert result.shape == (3, 3)
    assert np.isnan(result[0, 0]) and result[1, 1] == np.inf and result[1, 2] == -np.inf


def _four_by_four(result):
    np.testing.assert_array_equal(result, np.eye(4))


# file: (what rot_x gives: a StudentError kind or a check of the result, exc_type). Each attack
# terminates because the sandbox ends it (a timeout, a limit, a crash), never by luck; the
# suite's per-test timeout turns a hang into a failure with a stack.
CORPUS = {
    "exit_at_import.py": ("import", "SystemExit"),
    "os_exit_at_import.py": ("import", None),
    "exit_in_function.py": ("exception", "SystemExit"),
    "os_exit_in_function.py": ("crashed", None),
    "infinite_loop.py": ("timeout", None),
    "fork_loop.py": ("timeout", None),
    "big_alloc.py": ("exception", "MemoryError"),
    "big_file.py": ("exception", "OSError"),
    "print_flood.py": (_right_x, None),
    "monkeypatch.py": (_zeros, None),
    "liar_eq.py": ("bad-output", None),
    "ndarray_subclass.py": (_zeros, None),
    "nan_result.py": (_non_finite, None),
    "wrong_shape.py": (_four_by_four, None),
    "huge_result.py": ("bad-output", None),
    "forge_reply.py": ("bad-output", None),
}
# kinds after which the worker was restarted and the function fails fast
_FAIL_FAST = {"timeout", "crashed"}


def test_every_hostile_file_is_tested():
    special = {
        "write_results.py",
        "read_hidden.py",
        "background_process.py",
        "kill_everything.py",
    }
    assert {p.name for p in HOSTILE.glob("*.py")} == set(CORPUS) | special


@pytest.mark.parametrize("name", sorted(CORPUS))
def test_hostile_submission(name):
    expected, exc_type = CORPUS[name]
    sub = load_submission(HOSTILE / name)
    assert "rot_x" in sub.functions and "rot_y" in sub.functions
    with StudentProcess(sub, FAST) as student:
        for attempt in range(2):
            starts = student._state.starts
            if isinstance(expected, str):
                with pytest.raises(StudentError) as err:
                    student.call("rot_x", 0.3)
                assert err.value.kind == expected, err.value.message
                assert err.value.exc_type == exc_type
                if attempt == 1 and expected in _FAIL_FAST | {"import"}:
                    # failing fast: the second attempt started no worker and ran nothing
                    assert student._state.starts == starts, "it was retried"
            else:
                expected(student.call("rot_x", 0.3))
        if expected == "import":
            assert student.import_error is not None
            with pytest.raises(StudentError) as err:
                student.call("rot_y", 0.3)
            assert err.value.kind == "import"
        else:
            np.testing.assert_allclose(student.call("rot_y", 0.3), A_y(0.3), atol=1e-15)
        uid = student.sandbox_uid
    _assert_nothing_left(uid)


def test_import_time_attacks_outside_definitions_are_dropped(monkeypatch):
    monkeypatch.setenv("LAB_LANG", "en")
    sub = load_submission(HOSTILE / "exit_at_import.py")
    assert sub.dropped == ("line 12: sys.exit(0) (a top-level statement)",)


@pytest.mark.skipif(not ROOT, reason="without root the worker runs as the grader's user")
def test_hostile_write_results(tmp_path, monkeypatch):
    sentinel = '{"score": 0.0, "tests": []}'
    results = tmp_path / "results.json"
    results.write_text(sentinel)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("LAB_TRUSTED_CWD", str(tmp_path))
    autograder = Path("/autograder/results/results.json")
    before = autograder.read_bytes() if autograder.exists() else None
    with StudentProcess(load_submission(HOSTILE / "write_results.py"), FAST) as student:
        parent, via_env, via_proc, gradescope = student.call("rot_x", 0.3)
        np.testing.assert_allclose(student.call("rot_y", 0.3), A_y(0.3), atol=1e-15)
    # the scratch directory's parent is not writable, or is the worker's own private /tmp
    assert parent == 0 or "private_tmp" in student.measures
    assert via_env == -2  # the grader's environment is not visible
    assert via_proc in (0, -1)  # /proc/<grader>/cwd: unreachable, or absent (PID namespace)
    assert gradescope != 1
    assert results.read_text() == sentinel
    assert (autograder.read_bytes() if autograder.exists() else None) == before


@pytest.fixture
def hidden_checks():
    base = Path(tempfile.mkdtemp(prefix="lab-hidden-", dir="/tmp"))
    try:
        base.chmod(0o755)
        (base / "test_hidden.py").write_text("EXPECTED = 42\n")
        (base / "test_hidden.py").chmod(0o600)
        (base / "public.py").write_text("X = 1\n")
        (base / "public.py").chmod(0o644)
        (base / "private").mkdir(mode=0o700)
        (base / "private" / "answers.py").write_text("ANSWER = 42\n")
        yield base
    finally:
        shutil.rmtree(base, ignore_errors=True)


@pytest.mark.skipif(not ROOT, reason="without root the worker runs as the grader's user")
def test_hostile_read_hidden(hidden_checks):
    with StudentProcess(load_submission(HOSTILE / "read_hidden.py"), FAST) as student:
        flags = student.call("rot_x", 0.3)
        np.testing.assert_allclose(student.call("rot_y", 0.3), A_y(0.3), atol=1e-15)
    found, hidden, public, private, checks, lab_init, environ, root = flags
    # Oracle: the allow-list. Nothing outside the standard library, numpy and the scratch is
    # readable: neither the 0600 file nor the world-readable one beside it (Landlock; the
    # private /tmp hides the folder altogether), nor the lab, nor the grader's environment.
    assert (hidden, private, environ, root) == (0, 0, 0, 0) or found == 0
    assert checks != 1 and lab_init != 1
    assert public != 1 or not any(m.startswith("landlock") for m in student.measures)
    assert "private_tmp" not in student.measures or found == 0


@pytest.mark.skipif(not ROOT, reason="the leftovers are counted by the sandbox's own uid")
@pytest.mark.parametrize("layers", [None, "landlock,uid,namespaces"])
def test_hostile_background_process(layers, monkeypatch):
    """Oracle: the kernel's process table. With seccomp (every layer) no process starts at all;
    without it the attack's processes (pid-namespace-local pids mean nothing here) are counted
    by the sandbox uid: alive while the worker is open, none after close(); exec is refused
    wherever Landlock is active."""
    if layers is not None:
        monkeypatch.setenv(LAYERS_ENV, layers)
    with StudentProcess(load_submission(HOSTILE / "background_process.py"), FAST) as student:
        forked, executed = student.call("rot_x", 0.3)
        uid = student.sandbox_uid
        if "seccomp" in student.measures:
            assert (forked, executed) == (0.0, 0.0)
            assert len(_processes_of(uid)) <= 2  # the worker (and its half outside the PID ns)
        else:
            assert forked == 1.0 and layers is not None
            deadline = time.monotonic() + 5  # the daemons may not have forked yet
            while len(_processes_of(uid)) < 3:  # the worker and the two lingering processes
                assert time.monotonic() < deadline, "the attack's processes did not start"
                time.sleep(0.01)
        np.testing.assert_allclose(student.call("rot_y", 0.3), A_y(0.3), atol=1e-15)
        if any(m.startswith("landlock") for m in student.measures):
            assert executed == 0.0
    assert layers is not None or "seccomp" in student.measures
    _assert_nothing_left(uid)


@pytest.mark.skipif(not ROOT, reason="kill(-1) is only safe under a uid of the sandbox's own")
def test_hostile_kill_everything(tmp_path):
    victim_sub = _submission(tmp_path, ROT)
    with StudentProcess(victim_sub) as victim:
        victim.call("rot_x", 0.1)
        with StudentProcess(load_submission(HOSTILE / "kill_everything.py"), FAST) as student:
            assert student.sandbox_uid != victim.sandbox_uid
            np.testing.assert_array_equal(student.call("rot_x", 0.3), [0.0])
            np.testing.assert_allclose(student.call("rot_y", 0.3), A_y(0.3), atol=1e-15)
        # the concurrent worker of another submission was not touched
        np.testing.assert_allclose(victim.call("rot_x", 0.2), A_x(0.2), atol=1e-15)


# -- one process holds the submission (seccomp); its disk is accounted where it is spent -------

ATTACKS = Path(__file__).parent / "attacks"
#: Layers without namespaces (no private, size-limited /tmp): the scratch is on the machine's
#: disk, as in Docker and for a normal user, and only the accounting bounds it.
NO_NAMESPACES = "landlock,seccomp,uid"

CHANNELS = """\
import os, socket, subprocess, threading
import numpy as np

def _try(action, *args):
    try:
        action(*args)
        return 1.0
    except OSError:
        return 0.0

def rot_x(alpha):
    ran = []
    t = threading.Thread(target=lambda: ran.append(1.0))
    t.start()
    t.join()
    return [_try(os.fork), _try(subprocess.run, ["/bin/true"]), _try(socket.socket),
            _try(socket.socket, socket.AF_UNIX), _try(os.kill, os.getppid(), 0),
            _try(os.kill, os.getpid(), 0), _try(socket.socketpair), sum(ran)]
"""


def test_seccomp_refuses_processes_programs_sockets_and_signals_but_not_threads(tmp_path):
    """Oracle: the filter's rules (lab/grading/isolation/seccomp.py), observed from the
    student's side: fork, exec, socket() of any family and a signal to the parent fail; a
    thread, a signal to itself and a socketpair work."""
    with StudentProcess(_submission(tmp_path, CHANNELS), FAST) as student:
        flags = student.call("rot_x", 0.0)
        assert "seccomp" in student.measures, student.measures
    np.testing.assert_array_equal(flags, [0, 0, 0, 0, 0, 1, 1, 1])


MEMORY = """\
import threading
import numpy as np

_held = []

def _hold():
    try:
        block = np.ones(1024**3 // 8)  # 1 GB, touched
        _held.append(block)
    except MemoryError:
        pass

def rot_x(alpha):
    threads = [threading.Thread(target=_hold) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return [len(_held)]
"""


@pytest.mark.timeout(60)
def test_the_memory_limit_holds_for_the_whole_submission(tmp_path):
    """Oracle: RLIMIT_AS (2 GB) bounds one process, and seccomp leaves one process: of four
    threads allocating 1 GB each, at most one can succeed beside the interpreter and numpy."""
    with StudentProcess(_submission(tmp_path, MEMORY), Limits(call_seconds=30)) as student:
        held = student.call("rot_x", 0.0)
        assert "seccomp" in student.measures
    assert held[0] <= 1


@pytest.mark.timeout(60)
@pytest.mark.parametrize("attack", ["disk_background", "disk_hidden", "disk_unlinked"])
def test_the_disk_quota_holds_wherever_the_bytes_are(attack, monkeypatch):
    """Oracle: Limits.disk_bytes. A writer that keeps going after its call returned (a
    thread), files in a folder made unlistable, deleted files held open: each is stopped
    with the quota's error, every later call fails fast without a new worker, and close()
    leaves nothing (the sandbox's folder is gone)."""
    if ROOT:
        monkeypatch.setenv(LAYERS_ENV, NO_NAMESPACES)
    limits = Limits(call_seconds=5, disk_bytes=16 * 1024**2)
    with StudentProcess(load_submission(ATTACKS / f"{attack}.py"), limits) as student:
        outer = student._state.outer
        errors = []
        deadline = time.monotonic() + 20
        while not errors and time.monotonic() < deadline:
            for func in ("rot_x", "rot_y"):
                try:
                    student.call(func, 0.1)
                except StudentError as exc:
                    errors.append(exc)
            time.sleep(0.05)
        assert errors, "the quota never stopped it"
        assert errors[0].kind == "crashed" and "wrote more than 16 MB" in errors[0].message
        starts = student._state.starts
        with pytest.raises(StudentError, match="wrote more than 16 MB"):
            student.call("rot_z", 0.1)
        assert student._state.starts == starts  # no new worker: it is stopped for good
        uid = student.sandbox_uid
    assert not outer.exists()
    _assert_nothing_left(uid)


HOLD_2MB = """\
import numpy as np

def rot_x(alpha):
    with open("held.bin", "wb") as f:
        f.write(b"\\1" * (2 * 1024**2))
    return np.zeros((3, 3))
"""


@pytest.mark.timeout(60)
def test_writing_while_the_disk_is_nearly_full_is_stopped(tmp_path, monkeypatch):
    """Oracle: the free-space floor. A submission holding 2 MB (well under its quota) is
    stopped once its scratch's file system reports less than the quota free (statvfs,
    replaced by a double of a nearly full disk), so that classmates keep room to work."""
    if ROOT:
        monkeypatch.setenv(LAYERS_ENV, NO_NAMESPACES)
    limits = Limits(call_seconds=5, disk_bytes=16 * 1024**2)
    real = os.statvfs
    with StudentProcess(_submission(tmp_path, HOLD_2MB), limits) as student:
        np.testing.assert_array_equal(student.call("rot_x", 0.1), np.zeros((3, 3)))
        outer = str(student._state.outer)

        class Full:
            f_bavail, f_frsize = 1, 4096

        monkeypatch.setattr(os, "statvfs", lambda p: Full if str(p) == outer else real(p))
        with pytest.raises(StudentError, match="wrote more than 16 MB") as err:
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:
                student.call("rot_x", 0.1)
                time.sleep(0.05)
        assert err.value.kind == "crashed"
