"""Tests for lab.grading.isolation.seccomp: the filter's verdict for each system call.

Oracles: classic BPF's semantics as seccomp(2) runs it (a load of a ``seccomp_data`` field,
``jeq``/``jge``/``jset`` with relative forward jumps, a ``ret`` verdict), interpreted here
instruction by instruction for both machines the filter knows; and the kernel itself, for the
machine running the tests (a child process that installs the filter and tries each call).
"""

from __future__ import annotations

import errno
import struct
import subprocess
import sys
from pathlib import Path

import pytest

from lab.grading.isolation import seccomp

ALLOW, KILL = 0x7FFF0000, 0x80000000
PID = 4242
CLONE_THREAD = 0x00010000


def _errno(code: int) -> int:
    return 0x00050000 | code


def _run(program, nr: int, arch: int, args=(0,) * 6) -> int:
    """The verdict of ``program`` for one call (seccomp_data: nr, arch, ip, args)."""
    data = struct.pack("<iIQ6Q", nr, arch, 0, *[a & (2**64 - 1) for a in args])
    acc, pc = 0, 0
    while True:
        code, jt, jf, k = program[pc]
        if code == 0x20:  # ld [k]
            acc = struct.unpack_from("<I", data, k)[0]
            pc += 1
        elif code in (0x15, 0x35, 0x45):  # jeq, jge, jset
            taken = {0x15: acc == k, 0x35: acc >= k, 0x45: bool(acc & k)}[code]
            pc += 1 + (jt if taken else jf)
        elif code == 0x06:
            return k
        else:
            raise AssertionError(f"unexpected opcode {code:#x}")
        assert 0 <= pc < len(program), "a jump out of the program"


@pytest.mark.parametrize("machine", sorted(seccomp._ARCHES))
def test_each_call_gets_its_verdict(machine):
    arch, _, nr = seccomp._ARCHES[machine]
    program = seccomp.program(PID, machine)
    assert all(0 <= jt < 256 and 0 <= jf < 256 for _, jt, jf, _ in program)
    verdict = lambda name, *args: _run(program, nr[name], arch, args + (0,) * (6 - len(args)))  # noqa: E731
    assert verdict("clone", CLONE_THREAD | 0x00000100) == ALLOW  # a thread
    assert verdict("clone", 0x11) == _errno(errno.EPERM)  # fork through clone(SIGCHLD)
    assert verdict("clone3") == _errno(errno.ENOSYS)  # the C library falls back to clone
    for name in ("execve", "execveat", "ptrace", "unshare", "setns", "mount", "bpf",
                 "io_uring_setup", "pidfd_send_signal", "process_vm_writev"):
        assert verdict(name) == _errno(errno.EPERM), name
    assert verdict("socket", 1) == verdict("socket", 2) == _errno(errno.EACCES)
    for name in ("kill", "tkill", "tgkill", "rt_sigqueueinfo", "rt_tgsigqueueinfo"):
        assert verdict(name, PID, 9) == ALLOW, name  # itself (or one of its threads)
        assert verdict(name, PID + 1, 9) == _errno(errno.EPERM), name
        assert verdict(name, -1, 9) == _errno(errno.EPERM), name  # kill(-1)
        assert verdict(name, 0, 9) == _errno(errno.EPERM), name  # its process group
    if machine == "x86_64":
        assert verdict("fork") == verdict("vfork") == _errno(errno.EPERM)
        assert _run(program, 0x40000000 | 57, arch) == _errno(errno.ENOSYS)  # x32's fork
    for harmless in (0, 1, 3, 9, 63, 64, 202):  # read, write, close, mmap, …: not refused
        if harmless not in nr.values():
            assert _run(program, harmless, arch) == ALLOW
    other = next(a for m, (a, _, _) in seccomp._ARCHES.items() if m != machine)
    assert _run(program, nr["clone"], other) == KILL  # another ABI's numbers mean other calls


KERNEL = """\
import os, signal, socket, subprocess, sys, threading
sys.path.insert(0, {folder!r})
import seccomp
seccomp.restrict()
def attempt(action, *args):
    try:
        action(*args)
        return "ok"
    except OSError as exc:
        return exc.errno
out = []
t = threading.Thread(target=out.append, args=("thread",))
t.start(); t.join()
print(out[0], attempt(os.fork), attempt(subprocess.run, ["/bin/true"]),
      attempt(socket.socket), attempt(os.kill, os.getppid(), 0),
      attempt(os.kill, os.getpid(), 0), attempt(signal.pthread_kill, threading.get_ident(), 0))
"""


@pytest.mark.skipif(seccomp._machine() not in seccomp._ARCHES, reason="another machine")
@pytest.mark.timeout(60)
def test_the_kernel_enforces_the_filter():
    folder = str(Path(seccomp.__file__).parent)
    proc = subprocess.run([sys.executable, "-I", "-c", KERNEL.format(folder=folder)],
                          capture_output=True, text=True, timeout=50)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["thread", str(errno.EPERM), str(errno.EPERM),
                                   str(errno.EACCES), str(errno.EPERM), "ok", "ok"]
