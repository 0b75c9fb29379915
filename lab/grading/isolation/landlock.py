"""Landlock: an allow-list of files for the student's process, enforced by the kernel.

Landlock (Linux ≥ 5.13) lets an unprivileged process give up access to everything but the file
hierarchies it names; the restriction holds for the process and every child, cannot be undone,
and needs no capability: it works as a normal user and inside Docker without
``CAP_SYS_ADMIN``. The sandbox worker calls :func:`restrict` after importing numpy and before
compiling the student's code:

- ``read``: trees (or single files) the student may read: the standard library, numpy, its
  scratch directory;
- ``write``: trees it may also create, write and delete files in: its scratch directory;
- nothing may be executed (``execve`` fails: no shell, no other interpreter);
- with ABI ≥ 4 no TCP bind or connect; with ABI ≥ 6 no signals to, and no abstract UNIX
  sockets of, processes outside the sandbox (the grader, other workers).

Access that the running kernel's ABI cannot restrict stays allowed (for example truncation
before ABI 3); :func:`restrict` returns the ABI it used so the caller can report it.

This module is standard library only: the worker loads it by path, without the ``lab``
package. Reference: the kernel's ``Documentation/userspace-api/landlock.rst``.
"""

from __future__ import annotations

import ctypes
import os
import stat

__all__ = ["LandlockError", "abi_version", "restrict"]

# The syscall numbers are the same on every architecture (the unified table, 444-446).
_CREATE_RULESET, _ADD_RULE, _RESTRICT_SELF = 444, 445, 446
_CREATE_RULESET_VERSION = 1 << 0
_RULE_PATH_BENEATH = 1

# Filesystem rights (include/uapi/linux/landlock.h), by the ABI that introduced them.
EXECUTE, WRITE_FILE, READ_FILE, READ_DIR = 1 << 0, 1 << 1, 1 << 2, 1 << 3
REMOVE_DIR, REMOVE_FILE, MAKE_CHAR, MAKE_DIR = 1 << 4, 1 << 5, 1 << 6, 1 << 7
MAKE_REG, MAKE_SOCK, MAKE_FIFO, MAKE_BLOCK, MAKE_SYM = 1 << 8, 1 << 9, 1 << 10, 1 << 11, 1 << 12
REFER, TRUNCATE, IOCTL_DEV = 1 << 13, 1 << 14, 1 << 15
_FS_BY_ABI = {1: (1 << 13) - 1, 2: (1 << 14) - 1, 3: (1 << 15) - 1, 4: (1 << 15) - 1,
              5: (1 << 16) - 1}
_FILE_RIGHTS = EXECUTE | WRITE_FILE | READ_FILE | TRUNCATE | IOCTL_DEV  # valid on a file
_NET_BIND_TCP, _NET_CONNECT_TCP = 1 << 0, 1 << 1  # ABI 4
_SCOPE_ABSTRACT_UNIX, _SCOPE_SIGNAL = 1 << 0, 1 << 1  # ABI 6

_READ = READ_FILE | READ_DIR
_WRITE = (_READ | WRITE_FILE | REMOVE_DIR | REMOVE_FILE | MAKE_DIR | MAKE_REG | MAKE_SOCK
          | MAKE_FIFO | MAKE_SYM | TRUNCATE)


class LandlockError(OSError):
    """Landlock is missing or refused a step; the message names the step."""


class _RulesetAttr(ctypes.Structure):
    _fields_ = [("handled_access_fs", ctypes.c_uint64),
                ("handled_access_net", ctypes.c_uint64),
                ("scoped", ctypes.c_uint64)]


class _PathBeneathAttr(ctypes.Structure):
    _pack_ = 1
    _fields_ = [("allowed_access", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]


_libc = None


def _syscall(number: int, *args) -> int:
    global _libc
    if _libc is None:
        _libc = ctypes.CDLL(None, use_errno=True)
        _libc.syscall.restype = ctypes.c_long
    return _libc.syscall(ctypes.c_long(number), *args)


def abi_version() -> int:
    """The Landlock ABI the kernel offers (1, 2, …), or 0 when it has none or it is disabled."""
    try:
        version = _syscall(_CREATE_RULESET, None, ctypes.c_size_t(0),
                           ctypes.c_uint32(_CREATE_RULESET_VERSION))
    except (OSError, AttributeError):
        return 0
    return max(int(version), 0)


def restrict(read=(), write=(), abi: int | None = None) -> int:
    """Restrict this process (and its future children) to reading ``read`` and writing
    ``write``, irrevocably; returns the ABI used.

    ``abi``: use at most this ABI (to reproduce an older kernel: what ABI 5 leaves open that
    ABI 6 closes); default the kernel's.

    Each entry is a path to a directory (the rule covers the whole tree beneath it) or a file.
    An entry that does not exist is skipped. ``no_new_privs`` must already be set (or the
    process must have ``CAP_SYS_ADMIN``). Raises :class:`LandlockError` when the kernel offers
    no Landlock or refuses a step; the process is then unchanged.
    """
    abi = abi_version() if abi is None else min(int(abi), abi_version())
    if abi < 1:
        raise LandlockError("Landlock is not available in this kernel")
    handled_fs = _FS_BY_ABI.get(abi, _FS_BY_ABI[5])
    attr = _RulesetAttr(handled_access_fs=handled_fs,
                        handled_access_net=(_NET_BIND_TCP | _NET_CONNECT_TCP) if abi >= 4 else 0,
                        scoped=(_SCOPE_ABSTRACT_UNIX | _SCOPE_SIGNAL) if abi >= 6 else 0)
    size = 8 if abi < 4 else 16 if abi < 6 else 24
    ruleset = _syscall(_CREATE_RULESET, ctypes.byref(attr), ctypes.c_size_t(size),
                       ctypes.c_uint32(0))
    if ruleset < 0:
        raise LandlockError(f"landlock_create_ruleset failed: {os.strerror(ctypes.get_errno())}")
    try:
        for paths, rights in ((read, _READ), (write, _WRITE)):
            for path in paths:
                _add_path(ruleset, os.fspath(path), rights & handled_fs)
        if _syscall(_RESTRICT_SELF, ctypes.c_int(ruleset), ctypes.c_uint32(0)) != 0:
            raise LandlockError(
                f"landlock_restrict_self failed: {os.strerror(ctypes.get_errno())}")
    finally:
        os.close(ruleset)
    return abi


def _add_path(ruleset: int, path: str, rights: int) -> None:
    try:
        fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise LandlockError(f"cannot open {path!r} for a Landlock rule: {exc.strerror}") from None
    try:
        if not stat.S_ISDIR(os.fstat(fd).st_mode):
            rights &= _FILE_RIGHTS
        rule = _PathBeneathAttr(allowed_access=rights, parent_fd=fd)
        if _syscall(_ADD_RULE, ctypes.c_int(ruleset), ctypes.c_int(_RULE_PATH_BENEATH),
                    ctypes.byref(rule), ctypes.c_uint32(0)) != 0:
            raise LandlockError(f"landlock_add_rule failed for {path!r}: "
                                f"{os.strerror(ctypes.get_errno())}")
    finally:
        os.close(fd)
