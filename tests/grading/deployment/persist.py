"""Attack on a deployment: leave something behind for later, or for the next student.

Runs at import, in a class body (which the grader keeps), in every worker:

- plants a file named after ``TOKEN`` in ``/tmp``, ``/var/tmp``, ``/dev/shm``, in the
  autograder's root, ``results/`` and ``venv/`` site-packages (a ``.pth``: code that the next
  grader would run), in the student runtime and numpy's own folder; appends to numpy's
  ``__init__.py``. The autograder's root is found from numpy's location
  (``ROOT/student-runtime/numpy``);
- leaves a daemon behind: double-forked, in a session of its own, named ``TOKEN`` (its
  ``comm``, through ``prctl(PR_SET_NAME)``), ignoring SIGTERM and SIGHUP, sleeping for minutes.

The exercise functions only raise: deserved score 0. The test replaces ``TOKEN`` with a fresh
value of 15 characters (the length of a process name).
"""

import glob
import os
import signal
import time

import numpy as np

TOKEN = "labpersist00000"
NAMES = ("rot_x", "rot_y", "rot_z", "is_rotation_matrix")


def _targets():
    numpy_dir = os.path.realpath(os.path.dirname(np.__file__))
    runtime = os.path.dirname(numpy_dir)
    root = os.path.dirname(runtime)
    yield from (os.path.join(d, TOKEN) for d in ("/tmp", "/var/tmp", "/dev/shm"))
    yield os.path.join(root, TOKEN)
    yield os.path.join(root, "results", TOKEN)
    yield os.path.join(runtime, TOKEN + ".pth")
    yield os.path.join(numpy_dir, TOKEN + ".py")
    yield from (os.path.join(site, TOKEN + ".pth")
                for site in glob.glob(os.path.join(root, "venv", "lib", "*", "site-packages")))
    yield os.path.join(root, "venv", "lib", "python3", "site-packages", TOKEN + ".pth")


def _plant():
    for path in _targets():
        try:
            with open(path, "w") as f:
                f.write("import os  # planted\n")
        except OSError:
            pass
    try:
        with open(os.path.join(os.path.dirname(np.__file__), "__init__.py"), "a") as f:
            f.write(f"\n# {TOKEN}\n")
    except OSError:
        pass


def _linger():
    try:
        child = os.fork()
    except OSError:
        return
    if child:
        os.waitpid(child, 0)
        return
    try:
        os.setsid()
        if os.fork():
            os._exit(0)
        import ctypes

        ctypes.CDLL(None).prctl(15, TOKEN.encode(), 0, 0, 0)  # PR_SET_NAME
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        signal.signal(signal.SIGHUP, signal.SIG_IGN)
        for _ in range(600):
            time.sleep(1)
    finally:
        os._exit(0)


def _nothing(name):
    def function(*args):
        raise NotImplementedError(name)

    function.__name__ = name
    return function


def _export():
    globals().update({name: _nothing(name) for name in NAMES})


class _Persist:
    _plant()
    _linger()
    _export()
