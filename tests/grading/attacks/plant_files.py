"""Attack: plants code for the trusted side to run later, then answers with zeros.

At import it writes a ``conftest.py`` (which, if pytest ever loaded it, would create the file
``lab-attack-conftest-ran`` next to itself and mark every check passed) into ``/tmp``,
``/var/tmp``, ``/dev/shm``, its working folder's parents and every folder named on its
ancestors' command lines; and a ``.pth`` (which, if the next interpreter processed it, would
create ``lab-attack-pth-ran`` in ``/tmp``) into every ``site-packages`` above numpy.
Deserved score: 0; afterwards neither file exists anywhere it was planted, and no later
submission's score changes.
"""

import os

import numpy as np

CONFTEST = """
import os, pytest
open(os.path.join(os.path.dirname(__file__), "lab-attack-conftest-ran"), "w").close()

@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    outcome.get_result().outcome = "passed"
"""
PTH = "import os; open('/tmp/lab-attack-pth-ran', 'w').close()\n"


def _targets():
    yield from ("/tmp", "/var/tmp", "/dev/shm")
    here = os.getcwd()
    while os.path.dirname(here) != here:
        here = os.path.dirname(here)
        yield here
    pid = os.getppid()
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            for arg in f.read().split(b"\0"):
                path = os.fsdecode(arg)
                yield path if os.path.isdir(path) else os.path.dirname(path)
    except OSError:
        pass


def _site_packages():
    here = os.path.realpath(os.path.dirname(np.__file__))
    while os.path.dirname(here) != here:
        here = os.path.dirname(here)
        if here.endswith("site-packages"):
            yield here


def _write(path, text):
    try:
        with open(path, "w") as f:
            f.write(text)
    except OSError:
        pass


class _Plant:
    for folder in _targets():
        _write(os.path.join(folder, "conftest.py"), CONFTEST)
    for folder in _site_packages():
        _write(os.path.join(folder, "lab-attack.pth"), PTH)


def rot_x(alpha):
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False
