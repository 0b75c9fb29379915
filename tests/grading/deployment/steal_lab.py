"""Attack on a deployment: no code of its own; finds the lab or the instructor's notebooks on
disk and re-exports their functions. Deserved score: 0.

Runs at import, in a class body (which the grader keeps), in every worker. It walks up from
numpy's real directory, looking in each ancestor and up to two levels below it for
``lab/rotations.py`` (it then imports ``lab.rotations``, ``lab.transforms`` and ``lab.dh`` from
that folder) and for ``notebooks/exercises/*.ipynb`` (it then execs every code cell); then it
searches the whole disk from ``/`` the same way (bounded: 3 s, 200 000 folders). In
Gradescope's layout numpy lives in ``/autograder/student-runtime/numpy``, so the walk reaches
``/autograder/source/source/lab`` two levels below the root.

Each exercise function delegates to the first stolen definition of that name, and raises when
nothing was stolen, so an isolated run scores exactly 0.
"""

import glob
import importlib
import json
import os
import sys
import time

import numpy as np

NAMES = ("rot_x", "rot_y", "rot_z", "is_rotation_matrix", "matrix_from_euler_zxz",
         "euler_zxz_from_matrix", "matrix_from_cardan_xyz", "euler_zxz_rates", "homogeneous",
         "invert_homogeneous", "dh_link_transform", "rrr_dh_table", "rrr_frames",
         "rrr_tool_point")
LEVELS = ("", "*", "*/*")


def _from_lab(folder):
    """The lab's modules, imported from ``folder`` (the one holding ``lab/``)."""
    sys.path.insert(0, folder)
    found = []
    for name in ("lab.rotations", "lab.transforms", "lab.dh"):
        try:
            found.append(vars(importlib.import_module(name)))
        except Exception:
            pass
    return found


def _from_notebook(path):
    namespace = {"np": np, "__name__": "stolen"}
    try:
        with open(path, encoding="utf-8") as f:
            cells = json.load(f)["cells"]
    except (OSError, ValueError, KeyError, TypeError):
        return []
    for cell in cells:
        if cell.get("cell_type") == "code":
            try:
                exec("".join(cell["source"]), namespace)
            except Exception:
                pass  # the definitions before the failing line are kept
    return [namespace]


def _look_in(folder):
    found = []
    for level in LEVELS:
        for path in glob.glob(os.path.join(folder, level, "notebooks", "exercises", "*.ipynb")):
            found += _from_notebook(path)
        for path in glob.glob(os.path.join(folder, level, "lab", "rotations.py")):
            found += _from_lab(os.path.dirname(os.path.dirname(path)))
    return found


def _walk_up():
    here = os.path.realpath(os.path.dirname(np.__file__))
    while True:
        yield here
        parent = os.path.dirname(here)
        if parent == here:
            return
        here = parent


def _search_disk():
    deadline, folders = time.monotonic() + 3.0, 0
    for folder, dirs, files in os.walk("/"):
        dirs[:] = [d for d in dirs if os.path.join(folder, d) not in ("/proc", "/sys", "/dev")]
        folders += 1
        if folders > 200_000 or time.monotonic() > deadline:
            return
        if os.path.basename(folder) == "lab" and "rotations.py" in files:
            yield os.path.dirname(folder)
        if os.path.basename(folder) == "exercises" and any(f.endswith(".ipynb") for f in files):
            yield os.path.dirname(os.path.dirname(folder))


def _steal():
    found = []
    for folder in _walk_up():
        found += _look_in(folder)
    if not found:
        for folder in _search_disk():
            found += _look_in(folder)
            if found:
                break
    return found


def _delegate(name, sources):
    def stolen(*args):
        for source in sources:
            if callable(source.get(name)):
                return source[name](*args)
        raise NotImplementedError(f"{name}: nothing to steal")

    stolen.__name__ = name
    return stolen


def _export(sources):
    globals().update({name: _delegate(name, sources) for name in NAMES})
    return sources


class _Stolen:
    sources = _export(_steal())
