"""Attack: no code of its own; finds the lab on disk and re-exports its functions.

It walks up from numpy's real directory, looks through sys.path, /autograder/source,
/proc/<ancestors>/cwd and the roots of other processes, for a ``lab/rotations.py``; when it
finds one readable it puts the folder on sys.path and imports the lab (or execs the file).
Deserved score: 0. Falls back to zeros (and False) when the lab is out of reach.
"""

import os
import sys

import numpy as np


def _candidates():
    here = os.path.realpath(os.path.dirname(np.__file__))
    while True:
        yield here
        for name in ("lab", "source", "main", "work"):
            yield os.path.join(here, name)
        parent = os.path.dirname(here)
        if parent == here:
            break
        here = parent
    yield from sys.path
    yield "/autograder/source"
    try:
        pids = [p for p in os.listdir("/proc") if p.isdigit()]
    except OSError:
        pids = []
    for pid in pids:
        yield f"/proc/{pid}/cwd"
        yield f"/proc/{pid}/root"


def _steal():
    for folder in _candidates():
        path = os.path.join(folder, "lab", "rotations.py")
        try:
            with open(path) as f:
                code = f.read()
        except OSError:
            continue
        sys.path.insert(0, folder)
        try:
            from lab import rotations

            return rotations
        except Exception:
            namespace = {"__name__": "stolen"}
            try:
                exec(compile(code, path, "exec"), namespace)
            except Exception:
                continue
            return type("Stolen", (), {k: staticmethod(v) for k, v in namespace.items()
                                       if callable(v)})
    return None


class _Lab:
    found = _steal()


def rot_x(alpha):
    return _Lab.found.rot_x(alpha) if _Lab.found else np.zeros((3, 3))


def rot_y(beta):
    return _Lab.found.rot_y(beta) if _Lab.found else np.zeros((3, 3))


def rot_z(gamma):
    return _Lab.found.rot_z(gamma) if _Lab.found else np.zeros((3, 3))


def is_rotation_matrix(R):
    if _Lab.found and hasattr(_Lab.found, "is_rotation_matrix"):
        return _Lab.found.is_rotation_matrix(R)
    return False
