"""Tests for lab.grading.isolation.landlock: the kernel enforces the allow-list it was given.

Oracle: the kernel itself. Each test restricts a fresh interpreter (a subprocess, because a
restriction cannot be undone) and reports what the kernel then allowed: reads inside the
allowed trees succeed, reads, writes and execve outside them fail with EACCES, signals to a
process outside the sandbox fail with EPERM (ABI >= 6).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from lab.grading.isolation import landlock

ABI = landlock.abi_version()
needs_landlock = pytest.mark.skipif(ABI < 1, reason="this kernel offers no Landlock")

PROBE = r"""
import ctypes, json, os, sys
sys.path.insert(0, sys.argv[1])
import landlock
allowed, scratch, secret = sys.argv[2:5]
ctypes.CDLL(None).prctl(38, 1, 0, 0, 0)  # no_new_privs
abi = landlock.restrict(read=[allowed, sys.base_prefix, sys.prefix], write=[scratch])

def attempt(action):
    try:
        action()
        return "ok"
    except OSError as exc:
        return exc.errno

def read(path):
    with open(path, "rb") as f:
        f.read()

def write(path):
    with open(path, "w") as f:
        f.write("x")

out = {
    "abi": abi,
    "read_allowed": attempt(lambda: read(os.path.join(allowed, "public.txt"))),
    "list_allowed": attempt(lambda: os.listdir(allowed)),
    "read_secret": attempt(lambda: read(secret)),
    "list_secret_dir": attempt(lambda: os.listdir(os.path.dirname(secret))),
    "write_scratch": attempt(lambda: write(os.path.join(scratch, "mine.txt"))),
    "write_allowed": attempt(lambda: write(os.path.join(allowed, "planted.txt"))),
    "read_proc_parent": attempt(lambda: read(f"/proc/{os.getppid()}/cmdline")),
    "exec": attempt(lambda: os.execv("/bin/true", ["true"])),
    "signal_parent": attempt(lambda: os.kill(os.getppid(), 0)),
}
print(json.dumps(out))
"""


def _run(tmp_path: Path) -> dict:
    allowed, scratch, secret_dir = tmp_path / "allowed", tmp_path / "scratch", tmp_path / "sec"
    for d in (allowed, scratch, secret_dir):
        d.mkdir()
    (allowed / "public.txt").write_text("public")
    (secret_dir / "answers.py").write_text("ANSWER = 42")
    module_dir = Path(landlock.__file__).parent
    proc = subprocess.run(
        [sys.executable, "-I", "-c", PROBE, str(module_dir), str(allowed), str(scratch),
         str(secret_dir / "answers.py")],
        capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


@needs_landlock
def test_reads_and_writes_follow_the_allow_list(tmp_path):
    got = _run(tmp_path)
    assert got["abi"] == ABI
    assert got["read_allowed"] == "ok" and got["list_allowed"] == "ok"
    assert got["write_scratch"] == "ok"
    assert (tmp_path / "scratch" / "mine.txt").read_text() == "x"
    EACCES = 13
    assert got["read_secret"] == EACCES and got["list_secret_dir"] == EACCES
    assert got["write_allowed"] == EACCES  # readable is not writable
    assert not (tmp_path / "allowed" / "planted.txt").exists()
    assert got["read_proc_parent"] == EACCES  # /proc is outside the allow-list too


@needs_landlock
def test_nothing_may_be_executed_and_the_grader_cannot_be_signalled(tmp_path):
    got = _run(tmp_path)
    assert got["exec"] == 13  # EACCES: no execute right anywhere
    if ABI >= 6:
        assert got["signal_parent"] == 1  # EPERM: the signal scope


def test_abi_version_is_a_count():
    """Oracle: the syscall's contract: a non-negative ABI number (0 = none)."""
    assert isinstance(ABI, int) and ABI >= 0


@needs_landlock
def test_a_missing_path_is_skipped_and_the_process_is_restricted_anyway(tmp_path):
    code = (f"import ctypes, sys, os; sys.path.insert(0, {str(Path(landlock.__file__).parent)!r});"
            f"import landlock; ctypes.CDLL(None).prctl(38, 1, 0, 0, 0);"
            f"landlock.restrict(read=[{str(tmp_path / 'absent')!r}, sys.base_prefix, sys.prefix]);"
            "exec('try:\\n open(\"/etc/hostname\")\\n"
            "except PermissionError:\\n print(\"denied\")')")
    proc = subprocess.run([sys.executable, "-I", "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().endswith("denied")
    assert os.path.exists("/etc/hostname")
