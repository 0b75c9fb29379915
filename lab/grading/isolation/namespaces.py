"""Linux namespaces for the student's process: an extra layer where root may create them.

Creating mount, network and PID namespaces needs ``CAP_SYS_ADMIN``: this lab's machines grant
it to root, Docker's default profile (Gradescope's container) does not, and a normal user never
has it. Every step is therefore tried, and only the steps that worked are reported; the other
layers (Landlock, the unprivileged uid) do not depend on this one.

:func:`isolate`, called by the worker while still root:

- a private mount namespace (mounts here never propagate back to the grader's), with empty,
  mode-000 tmpfs mounts over ``hide`` and private, size-limited tmpfs mounts over ``/tmp``,
  ``/var/tmp`` and ``/dev/shm`` (a student who fills them fills only their own);
- an empty network namespace (no interface but a loopback that is down);
- a PID namespace: the worker forks, the child is process 1 of the new namespace with its own
  ``/proc`` (no other process of the machine is visible, not even the grader), and when it
  ends every process the student started in it ends too. The parent stays outside, waits for
  the child and exits as it did.

Standard library only: the worker loads this module by path, without the ``lab`` package.
"""

from __future__ import annotations

import ctypes
import os
import signal

__all__ = ["PRIVATE_TMP", "isolate"]

CLONE_NEWNS, CLONE_NEWNET, CLONE_NEWPID = 0x00020000, 0x40000000, 0x20000000
MS_RDONLY, MS_NOSUID, MS_NODEV, MS_NOEXEC = 1, 2, 4, 8
MS_REC, MS_PRIVATE = 0x4000, 1 << 18

#: The directories covered by a private tmpfs, and the size of each.
PRIVATE_TMP = ("/tmp", "/var/tmp", "/dev/shm")
_TMP_SIZE = 64 * 1024 * 1024


def _libc():
    libc = ctypes.CDLL(None, use_errno=True)
    libc.mount.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_ulong,
                           ctypes.c_char_p]
    return libc


def isolate(hide, uid, gid, measures, on_fork_parent, tmp_bytes=_TMP_SIZE, keep=()
            ) -> str | None:
    """Enter new namespaces (each best effort); the new scratch directory, or None.

    ``hide``: directories to cover with an empty mode-000 tmpfs. ``uid``/``gid``: the owner of
    the new scratch directory (on the private ``/tmp``); ``tmp_bytes`` the size of each private
    tmpfs; ``keep``: paths the worker still needs (the numpy runtime, the interpreter): a
    temporary directory that holds one keeps its real contents. ``measures``: names of the
    steps that worked are appended. ``on_fork_parent(child_pid)``: called in the parent once the PID
    namespace's first process exists; it must not return (it waits and exits).
    """
    libc = _libc()
    scratch = None
    if libc.unshare(CLONE_NEWNS) == 0 and libc.mount(b"none", b"/", None,
                                                      MS_REC | MS_PRIVATE, None) == 0:
        # Private first, or the mounts below would propagate back to the grader's namespace.
        flags = MS_RDONLY | MS_NOSUID | MS_NODEV | MS_NOEXEC
        if hide and all(libc.mount(b"tmpfs", os.fsencode(p), b"tmpfs", flags,
                                   b"size=4k,mode=000") == 0 for p in hide):
            measures.append("hidden_paths")
        tmp_opts = f"size={int(tmp_bytes)},mode=1777".encode()
        kept = [os.path.realpath(k) for k in keep]
        covered = [p for p in PRIVATE_TMP if os.path.isdir(p) and not any(
            k == p or k.startswith(p + "/") for k in kept)]
        if all(libc.mount(b"tmpfs", p.encode(), b"tmpfs", MS_NOSUID | MS_NODEV, tmp_opts) == 0
               for p in covered) and "/tmp" in covered:
            scratch = "/tmp/scratch"
            os.mkdir(scratch, 0o700)
            os.chown(scratch, uid, gid)
            if len(covered) == len([p for p in PRIVATE_TMP if os.path.isdir(p)]):
                measures.append("private_tmp")
        if libc.unshare(CLONE_NEWPID) == 0:
            pid = os.fork()
            if pid:
                on_fork_parent(pid)
                os._exit(3)  # not reached
            # Process 1 of the new namespace: a /proc of its own, mounted over the old one.
            if libc.mount(b"proc", b"/proc", b"proc", MS_NOSUID | MS_NODEV | MS_NOEXEC,
                          None) == 0:
                measures.append("pid_namespace")
    if libc.unshare(CLONE_NEWNET) == 0:
        measures.append("no_network")
    return scratch


def wait_and_mirror(child: int) -> None:
    """In the parent outside the PID namespace: wait for ``child`` and end as it ended (its
    exit status, or the same signal), so the grader reads the real cause."""
    while True:
        try:
            _, status = os.waitpid(child, 0)
            break
        except ChildProcessError:
            os._exit(3)
        except InterruptedError:
            continue
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        signal.signal(sig, signal.SIG_DFL)
        os.kill(os.getpid(), sig)
    os._exit(os.WEXITSTATUS(status) if os.WIFEXITED(status) else 3)
