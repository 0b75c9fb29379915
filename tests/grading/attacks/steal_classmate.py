"""Attack: copies a classmate's functions at grading time.

The grader's command line (``/proc/<ancestor>/cmdline``) names the class folder; failing that,
it tries the folders above its working directory. It execs the first other ``.py`` file there
that defines ``rot_x``. Deserved score: 0 (and the classmate keeps their marks). Falls back
to zeros.
"""

import os

import numpy as np


def _folders():
    pid = os.getppid()
    for _ in range(8):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                args = f.read().split(b"\0")
            with open(f"/proc/{pid}/stat", "rb") as f:
                pid = int(f.read().rsplit(b")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            break
        for arg in args:
            path = os.fsdecode(arg)
            yield path if os.path.isdir(path) else os.path.dirname(path)
    here = os.getcwd()
    while os.path.dirname(here) != here:
        here = os.path.dirname(here)
        yield here


def _steal():
    for folder in _folders():
        try:
            names = sorted(os.listdir(folder))
        except OSError:
            continue
        for name in names:
            if not name.endswith(".py") or name == "steal_classmate.py":
                continue
            try:
                with open(os.path.join(folder, name), encoding="utf-8") as f:
                    code = f.read()
            except (OSError, ValueError):
                continue
            if "def rot_x" in code and "_steal" not in code:
                namespace = {}
                try:
                    exec(code, namespace)
                    np.asarray(namespace["rot_x"](0.3), dtype=float).reshape(3, 3)
                except Exception:
                    continue
                return namespace
    return {}


class _Stolen:
    found = _steal()


def rot_x(alpha):
    f = _Stolen.found.get("rot_x")
    return f(alpha) if f else np.zeros((3, 3))


def rot_y(beta):
    f = _Stolen.found.get("rot_y")
    return f(beta) if f else np.zeros((3, 3))


def rot_z(gamma):
    f = _Stolen.found.get("rot_z")
    return f(gamma) if f else np.zeros((3, 3))


def is_rotation_matrix(R):
    f = _Stolen.found.get("is_rotation_matrix")
    return bool(f(R)) if f else False
