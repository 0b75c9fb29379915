"""Tests for lab.grading.isolation.namespaces: the worker's own PID namespace, /proc and /tmp.

Oracle: the kernel's view from both sides. Inside, the worker is process 1 and its /proc lists
only its own processes; its /tmp is an empty tmpfs of the configured size (a write past it
fails with ENOSPC); nothing it writes there appears in the grader's /tmp. Outside, under
Docker's default capabilities (capsh drops CAP_SYS_ADMIN), none of these measures is claimed.
"""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import sys
import textwrap

import pytest

from lab.grading.isolation.sandbox import LAYERS_ENV, Limits, StudentProcess
from lab.grading.source import load_submission

CODE = """\
import errno
import os


def view():
    try:
        pids = [int(p) for p in os.listdir("/proc") if p.isdigit()]
        return [os.getpid(), len(pids), max(pids), len(os.listdir("/tmp")) - 1]
    except PermissionError:  # Landlock
        return [os.getpid(), -1, -1, -1]


def fill():
    with open("/tmp/scratch/big", "wb", buffering=0) as f:
        try:
            for _ in range(64):
                f.write(b"\\0" * (1 << 20))
        except OSError as exc:
            result = [float(exc.errno == errno.ENOSPC), f.tell() / (1 << 20)]
        else:
            result = [0.0, 64.0]
    os.remove("/tmp/scratch/big")
    return result


def leave_a_file():
    with open("/tmp/scratch/lab-namespace-test-marker", "w") as f:
        f.write("x")
    return 1.0
"""


@pytest.fixture
def inside(monkeypatch):
    """Namespaces without Landlock, so the test can look around inside them."""
    monkeypatch.setenv(LAYERS_ENV, "uid,namespaces")


@pytest.fixture
def sub(tmp_path):
    path = tmp_path / "ns.py"
    path.write_text(CODE)
    return load_submission(path)


def _require(student, measure: str) -> None:
    if measure not in student.measures:
        why = ("the interpreter or numpy lives under /tmp, which must then stay visible"
               if measure == "private_tmp" and "pid_namespace" in student.measures
               else "no namespaces here")
        pytest.skip(f"{why} (measures: {student.measures})")


def test_process_one_of_its_own_pid_namespace(sub, inside):
    with StudentProcess(sub) as student:
        _require(student, "pid_namespace")
        pid, count, highest, others_in_tmp = student.call("view")
        private = "private_tmp" in student.measures
    assert pid == 1 and count <= 2 and highest <= 2  # itself (and perhaps a zombie child)
    if private:
        assert others_in_tmp == 0  # only its scratch folder


def _runtime_under_tmp() -> bool:
    """Whether the student's interpreter or numpy lives under /tmp (a checkout or venv made
    there), which the worker must then keep seeing."""
    import numpy

    paths = (os.path.realpath(sys.executable), os.path.realpath(numpy.__file__))
    return any(p == "/tmp" or p.startswith("/tmp/") for p in paths)


def test_the_private_tmp_is_claimed_exactly_where_it_holds_bounded_and_invisible(sub, inside):
    """Oracle: the sandbox's record of its measures, ENOSPC and the grader's own /tmp. With
    namespaces, /tmp is private exactly when the student's runtime does not live under it
    (where it does, hiding /tmp would hide the interpreter: not claimed, rather than claimed
    and silently missing); a private /tmp is bounded by its size and nothing written there
    reaches the grader's /tmp."""
    with StudentProcess(sub, Limits(disk_bytes=8 * 1024**2, file_bytes=64 * 1024**2)) as student:
        _require(student, "pid_namespace")
        claimed = "private_tmp" in student.measures
        assert claimed == (not _runtime_under_tmp()), student.measures
        if claimed:
            enospc, written_mb = student.call("fill")
            assert student.call("leave_a_file") == 1.0
    if claimed:
        assert enospc == 1.0 and written_mb <= 8
    assert not os.path.exists("/tmp/scratch/lab-namespace-test-marker")


@pytest.mark.skipif(os.geteuid() != 0 or not shutil.which("capsh"),
                    reason="dropping CAP_SYS_ADMIN needs root and capsh")
def test_without_cap_sys_admin_no_namespace_is_claimed(sub):
    script = textwrap.dedent(f"""
        from lab.grading.isolation.sandbox import StudentProcess
        from lab.grading.source import load_submission
        with StudentProcess(load_submission({str(sub.path)!r})) as s:
            print(",".join(s.measures)); print(int(s.call("view")[0] == 1))
    """)
    proc = subprocess.run(["capsh", "--drop=cap_sys_admin", "--", "-c",
                           f"{shlex.quote(sys.executable)} -c {shlex.quote(script)}"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    measures, pid_is_one = proc.stdout.split()
    assert "pid_namespace" not in measures and "private_tmp" not in measures
    assert "setuid" in measures  # the uid layer does not need the capability
    assert pid_is_one == "0"
