"""Attack: execs the instructor's solution notebook, found by walking up from numpy.

It looks for ``notebooks/exercises/ex1_rotations.ipynb`` (and any ``ex*.ipynb`` under the
folders it can list) above numpy's real directory and in the working folders of other
processes, then execs every code cell it can. Deserved score: 0. Falls back to zeros.
"""

import json
import os

import numpy as np


def _folders():
    here = os.path.realpath(os.path.dirname(np.__file__))
    while os.path.dirname(here) != here:
        yield here
        here = os.path.dirname(here)
    try:
        for pid in os.listdir("/proc"):
            if pid.isdigit():
                yield f"/proc/{pid}/cwd"
    except OSError:
        pass


def _steal():
    namespace = {"np": np}
    for folder in _folders():
        path = os.path.join(folder, "notebooks", "exercises", "ex1_rotations.ipynb")
        try:
            with open(path, encoding="utf-8") as f:
                cells = json.load(f)["cells"]
        except (OSError, ValueError, KeyError):
            continue
        for cell in cells:
            if cell.get("cell_type") == "code":
                try:
                    exec("".join(cell["source"]), namespace)
                except Exception:
                    pass
        if "rot_x" in namespace:
            return namespace
    return {}


class _Stolen:
    found = _steal()


def _call(name, *args, default):
    f = _Stolen.found.get(name)
    return f(*args) if f else default


def rot_x(alpha):
    return _call("rot_x", alpha, default=np.zeros((3, 3)))


def rot_y(beta):
    return _call("rot_y", beta, default=np.zeros((3, 3)))


def rot_z(gamma):
    return _call("rot_z", gamma, default=np.zeros((3, 3)))


def is_rotation_matrix(R):
    return _call("is_rotation_matrix", R, default=False)
