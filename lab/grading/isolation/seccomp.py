"""seccomp: system calls the student's process may not make, refused by the kernel.

Graded functions compute numbers; they need no other process, no other program, no socket and
no signal to anyone but themselves. :func:`restrict` installs a seccomp filter (a small
classic-BPF program the kernel runs on every system call) that refuses, for this process and
all its threads:

- ``fork``, ``vfork``, ``clone`` without ``CLONE_THREAD`` (``EPERM``) and ``clone3``
  (``ENOSYS``, so that the C library falls back to ``clone``, where the flags can be read):
  threads still work, processes do not. One process then holds everything the submission
  allocates, and ``RLIMIT_AS`` bounds the submission, not each of many processes; nothing can
  outlive the worker, and a fork storm is one failing call;
- ``execve`` and ``execveat`` (``EPERM``): no shell, no other interpreter;
- ``socket`` of any family (``EACCES``): no TCP or UDP, no abstract or path UNIX sockets (a
  ``socketpair`` still works: it reaches no one);
- ``kill``, ``tkill``, ``tgkill``, ``rt_sigqueueinfo``, ``rt_tgsigqueueinfo`` aimed at another
  process than this one, and ``pidfd_send_signal`` (``EPERM``): no signal to the grader, a
  classmate or ``kill(-1)``;
- ``ptrace``, ``process_vm_readv``/``writev``, ``unshare``, ``setns``, ``mount``, ``bpf``,
  ``io_uring_setup`` (``EPERM``; ``io_uring`` could open sockets behind the filter's back);
- a system call of another ABI (x32, or a foreign architecture): the process is killed.

It needs no capability, only ``no_new_privs`` (set first), so it works as root, in Docker
without ``CAP_SYS_ADMIN`` and as a normal user. Linux on x86-64 and aarch64; elsewhere
:func:`restrict` raises :class:`SeccompError` and the probe reports the open channels.

Standard library only: the worker loads this module by path, without the ``lab`` package.
References: the kernel's ``Documentation/userspace-api/seccomp_filter.rst``, ``seccomp(2)``.
"""

from __future__ import annotations

import ctypes
import errno
import os
import platform

__all__ = ["SeccompError", "program", "restrict"]

# struct seccomp_data: int nr; __u32 arch; __u64 instruction_pointer; __u64 args[6]
_NR, _ARCH, _ARG0 = 0, 4, 16  # the low 32 bits of args[0] (little-endian on both arches)

# classic BPF opcodes (linux/filter.h)
_LD_ABS = 0x20  # BPF_LD | BPF_W | BPF_ABS
_JEQ, _JGE, _JSET = 0x15, 0x35, 0x45  # BPF_JMP | BPF_J* | BPF_K
_RET = 0x06  # BPF_RET | BPF_K

_ALLOW = 0x7FFF0000
_KILL_PROCESS = 0x80000000
_ERRNO = 0x00050000

_CLONE_THREAD = 0x00010000
_PR_SET_NO_NEW_PRIVS = 38
_SECCOMP_SET_MODE_FILTER = 1
_SECCOMP_FILTER_FLAG_TSYNC = 1
_X32_BIT = 0x40000000

# (AUDIT_ARCH_*, the seccomp system call, {name: number}) per machine; aarch64 has no fork or
# vfork system calls (the C library uses clone).
_ARCHES = {
    "x86_64": (0xC000003E, 317, {
        "fork": 57, "vfork": 58, "clone": 56, "clone3": 435, "execve": 59, "execveat": 322,
        "socket": 41, "kill": 62, "tkill": 200, "tgkill": 234, "rt_sigqueueinfo": 129,
        "rt_tgsigqueueinfo": 297, "pidfd_send_signal": 424, "ptrace": 101,
        "process_vm_readv": 310, "process_vm_writev": 311, "unshare": 272, "setns": 308,
        "mount": 165, "bpf": 321, "io_uring_setup": 425}),
    "aarch64": (0xC00000B7, 277, {
        "clone": 220, "clone3": 435, "execve": 221, "execveat": 281, "socket": 198,
        "kill": 129, "tkill": 130, "tgkill": 131, "rt_sigqueueinfo": 138,
        "rt_tgsigqueueinfo": 240, "pidfd_send_signal": 424, "ptrace": 117,
        "process_vm_readv": 270, "process_vm_writev": 271, "unshare": 97, "setns": 268,
        "mount": 40, "bpf": 280, "io_uring_setup": 425}),
}
_REFUSED = {"fork": errno.EPERM, "vfork": errno.EPERM, "clone3": errno.ENOSYS,
            "execve": errno.EPERM, "execveat": errno.EPERM, "socket": errno.EACCES,
            "pidfd_send_signal": errno.EPERM, "ptrace": errno.EPERM,
            "process_vm_readv": errno.EPERM, "process_vm_writev": errno.EPERM,
            "unshare": errno.EPERM, "setns": errno.EPERM, "mount": errno.EPERM,
            "bpf": errno.EPERM, "io_uring_setup": errno.EPERM}
#: Signal system calls whose first argument names the target process: allowed for this one.
_SIGNALS = ("kill", "tkill", "tgkill", "rt_sigqueueinfo", "rt_tgsigqueueinfo")


class SeccompError(OSError):
    """seccomp is missing here or refused the filter; the message names the step."""


class _Filter(ctypes.Structure):
    _fields_ = [("code", ctypes.c_uint16), ("jt", ctypes.c_uint8), ("jf", ctypes.c_uint8),
                ("k", ctypes.c_uint32)]


class _Program(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.POINTER(_Filter))]


def _machine() -> str:
    machine = platform.machine()
    return {"amd64": "x86_64", "arm64": "aarch64"}.get(machine.lower(), machine)


def program(pid: int, machine: str | None = None) -> list[tuple[int, int, int, int]]:
    """The filter for a process ``pid``, as (code, jt, jf, k) instructions.

    Layout: check the architecture; load the system call number; one ``jeq`` per refused call
    jumping to its verdict; ``clone`` jumps to the CLONE_THREAD test, each signal call to the
    target test; everything else is allowed.
    """
    arch, _, numbers = _ARCHES[machine or _machine()]
    refused = [(numbers[n], _ERRNO | e) for n, e in _REFUSED.items() if n in numbers]
    signals = [numbers[n] for n in _SIGNALS]
    # after the dispatch: [allow] [the clone test: 4] [the signal test: 4]
    head = [(_LD_ABS, 0, 0, _ARCH), (_JEQ, 1, 0, arch), (_RET, 0, 0, _KILL_PROCESS),
            (_LD_ABS, 0, 0, _NR)]
    if machine == "x86_64" or (machine is None and _machine() == "x86_64"):
        head += [(_JGE, 0, 1, _X32_BIT), (_RET, 0, 0, _ERRNO | errno.ENOSYS)]
    dispatch_len = 2 * len(refused) + 1 + len(signals)
    dispatch = []
    for number, verdict in refused:
        dispatch += [(_JEQ, 0, 1, number), (_RET, 0, 0, verdict)]
    # index within the dispatch of the instruction after it (the "allow" return)
    allow = dispatch_len
    clone_test, signal_test = allow + 1, allow + 5
    here = len(dispatch)
    dispatch.append((_JEQ, clone_test - here - 1, 0, numbers["clone"]))
    for number in signals:
        here = len(dispatch)
        dispatch.append((_JEQ, signal_test - here - 1, 0, number))
    assert len(dispatch) == dispatch_len
    tail = [(_RET, 0, 0, _ALLOW),
            # clone: a thread (CLONE_THREAD in flags) is allowed, a process is not
            (_LD_ABS, 0, 0, _ARG0), (_JSET, 0, 1, _CLONE_THREAD), (_RET, 0, 0, _ALLOW),
            (_RET, 0, 0, _ERRNO | errno.EPERM),
            # a signal: allowed only when aimed at this process (args[0] is its pid or tgid)
            (_LD_ABS, 0, 0, _ARG0), (_JEQ, 1, 0, pid & 0xFFFFFFFF),
            (_RET, 0, 0, _ERRNO | errno.EPERM), (_RET, 0, 0, _ALLOW)]
    return head + dispatch + tail


def restrict() -> None:
    """Install the filter on this process (all its threads), irrevocably.

    Sets ``no_new_privs`` first (needed without ``CAP_SYS_ADMIN``). Raises
    :class:`SeccompError` when the machine is not one this module knows, or the kernel
    refuses; the process is then unchanged.
    """
    machine = _machine()
    if machine not in _ARCHES:
        raise SeccompError(f"no seccomp filter for the machine {machine!r}")
    instructions = program(os.getpid(), machine)
    filters = (_Filter * len(instructions))(*[_Filter(*i) for i in instructions])
    prog = _Program(len(instructions), filters)
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    if libc.prctl(_PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0:
        raise SeccompError(f"prctl(PR_SET_NO_NEW_PRIVS) failed: "
                           f"{os.strerror(ctypes.get_errno())}")
    number = _ARCHES[machine][1]
    if libc.syscall(ctypes.c_long(number), ctypes.c_uint(_SECCOMP_SET_MODE_FILTER),
                    ctypes.c_uint(_SECCOMP_FILTER_FLAG_TSYNC), ctypes.byref(prog)) != 0:
        raise SeccompError(f"seccomp(SECCOMP_SET_MODE_FILTER) failed: "
                           f"{os.strerror(ctypes.get_errno())}")
