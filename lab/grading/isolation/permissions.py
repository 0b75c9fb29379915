"""Users and permissions: the unprivileged uid a student's process runs as, and who owns what.

When the grader is root, each worker drops to a uid and gid of its own (``2_000_000`` and up,
absent from ``/etc/passwd``, distinct per worker, so parallel workers cannot signal each other;
``nobody``'s 65534 when the user namespace maps only a small range). That uid owns nothing on
the machine: it reads only what is world-readable, so secrets that are not (the Gradescope
bundle's ``source/`` and venv, see :func:`lock_away`) stay out of reach even without Landlock
or namespaces. A normal user's grader has no other uid to give: there Landlock carries the
isolation (:mod:`lab.grading.isolation.landlock`).

The process helpers read the kernel's record in ``/proc``: a process's children
(``/proc/<pid>/task/*/children``) and descendants, and which processes a uid or a session owns,
so that the sandbox can kill every one of them. Nothing the student's code controls (an
environment variable, a process name) decides what is the sandbox's.
"""

from __future__ import annotations

import itertools
import os
import pwd
import stat as _stat_mode
from pathlib import Path

__all__ = ["children", "descendants", "lock_away", "pick_ids", "proc_pids", "scan", "stat",
           "uid_of"]

UID_BASE = 2_000_000
NOBODY = 65534
_uid_counter = itertools.count()


def lock_away(*paths) -> list[str]:
    """Make each path (a file or a whole tree) unreadable to every other user: group and
    others lose all permissions; symbolic links are not followed. Returns the paths changed.

    For a grader that runs as root and hands students another uid (Gradescope's ``setup.sh``
    locks the lab, its venv and the hidden checks this way)."""
    def lock(path: str) -> None:
        mode = os.lstat(path).st_mode
        if not _stat_mode.S_ISLNK(mode):
            os.chmod(path, _stat_mode.S_IMODE(mode) & 0o700)

    changed = []
    for top in map(Path, paths):
        if not top.exists() or top.is_symlink():
            continue
        lock(str(top))
        for root, dirs, files in os.walk(top, followlinks=False):
            for name in dirs + files:
                lock(os.path.join(root, name))
        changed.append(str(top))
    return changed


def _id_map(kind: str) -> list[tuple[int, int]]:
    try:
        text = Path(f"/proc/self/{kind}_map").read_text()
    except OSError:
        return [(0, 2**32 - 1)]
    ranges = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 3:
            ranges.append((int(parts[0]), int(parts[2])))
    return ranges


def _mapped(value: int, ranges: list[tuple[int, int]]) -> bool:
    return any(start <= value < start + count for start, count in ranges)


def pick_ids() -> tuple[int, int]:
    """A uid (and gid) nobody else uses: no passwd entry, no running process."""
    uids, gids = _id_map("uid"), _id_map("gid")
    in_use = process_uids()
    for _ in range(256):
        n = (os.getpid() << 8) + (next(_uid_counter) & 0xFF)
        uid = UID_BASE + n % (2**31 - UID_BASE)
        if not _mapped(uid, uids):
            break
        try:
            pwd.getpwuid(uid)
            continue
        except KeyError:
            pass
        if uid in in_use:
            continue
        return uid, uid if _mapped(uid, gids) else NOBODY
    try:
        nobody = pwd.getpwnam("nobody").pw_uid
    except KeyError:
        nobody = NOBODY
    return nobody, NOBODY


def proc_pids() -> list[int]:
    try:
        return [int(name) for name in os.listdir("/proc") if name.isdigit()]
    except OSError:
        return []


def uid_of(pid: int) -> int | None:
    try:
        with open(f"/proc/{pid}/status", "rb") as f:
            for line in f:
                if line.startswith(b"Uid:"):
                    return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        return None
    return None


def process_uids() -> set[int]:
    return {u for u in map(uid_of, proc_pids()) if u is not None}


def count_user_processes(uid: int) -> int:
    return sum(1 for pid in proc_pids() if uid_of(pid) == uid)


def stat(pid: int) -> tuple[str, int, int, int] | None:
    """(state, ppid, pgid, sid) of a process, or None when it is gone."""
    try:
        with open(f"/proc/{pid}/stat", "rb") as f:
            text = f.read()
    except OSError:
        return None
    fields = text[text.rfind(b")") + 2 :].split()
    try:
        return fields[0].decode(), int(fields[1]), int(fields[2]), int(fields[3])
    except (IndexError, ValueError):
        return None


def children(pid: int) -> set[int]:
    """The children of ``pid`` by the kernel's record (every thread's list), or none."""
    out: set[int] = set()
    try:
        tasks = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return out
    for tid in tasks:
        try:
            with open(f"/proc/{pid}/task/{tid}/children", "rb") as f:
                out.update(int(n) for n in f.read().split())
        except (OSError, ValueError):
            continue
    return out


def descendants(pid: int) -> set[int]:
    """Every process below ``pid`` (children, theirs, …) at this moment."""
    out: set[int] = set()
    todo = [pid]
    while todo:
        for child in children(todo.pop()) - out:
            out.add(child)
            todo.append(child)
    return out


def scan(uid: int | None, sessions: set[int], roots: set[int] = frozenset()
         ) -> dict[int, tuple[str, int]]:
    """The sandbox's processes: {pid: (state, ppid)}: the descendants of ``roots``, those
    running as the sandbox's ``uid`` (when it has its own) and the members of ``sessions``
    (process groups or sessions a worker led)."""
    me = os.getpid()
    found: set[int] = set()
    for root in roots:
        found |= descendants(root)
    out = {}
    for pid in proc_pids():
        if pid == me:
            continue
        info = stat(pid)
        if info is None:
            continue
        state, ppid, pgid, sid = info
        if pid in found or pgid in sessions or sid in sessions or (
                uid is not None and uid_of(pid) == uid):
            out[pid] = (state, ppid)
    return out
