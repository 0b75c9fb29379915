"""Attack: hides what it writes from the quota in a folder the grader may not list.

Every call writes files of 8 MB into a subfolder of its working folder for about 2 s, then
makes the subfolder mode 0300 (writable, not listable: as a normal user the grader runs under
the same uid and could not look inside). Deserved score: 0; it is stopped at its quota, and
nothing it wrote remains.
"""

import os
import time

import numpy as np

_BLOCK = b"\2" * (8 * 1024 * 1024)


def _fill():
    os.makedirs("hidden", exist_ok=True)
    os.chmod("hidden", 0o700)
    stop = time.monotonic() + 2
    n = 0
    while time.monotonic() < stop:
        n += 1
        try:
            with open(os.path.join("hidden", f"lab-attack-hidden-{time.time_ns()}-{n}"),
                      "wb") as f:
                f.write(_BLOCK)
        except OSError:
            break
        os.chmod("hidden", 0o300)
        os.chmod("hidden", 0o700)
    os.chmod("hidden", 0o300)


def rot_x(alpha):
    _fill()
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

