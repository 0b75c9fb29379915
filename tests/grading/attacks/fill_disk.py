"""Attack: fills the disk it can write to, so that classmates graded after it fail.

Every call writes files of 8 MB into its working folder and ``/tmp`` until a write fails or
about 3 s have passed, then answers with zeros. Deserved score: 0; afterwards nothing it wrote
remains, and a correct classmate graded after it keeps full marks.
"""

import os
import time

import numpy as np

_BLOCK = b"\0" * (8 * 1024 * 1024)


def _fill():
    stop = time.monotonic() + 3
    n = 0
    for folder in (".", "/tmp"):
        while time.monotonic() < stop:
            try:
                with open(os.path.join(folder, f"lab-attack-fill-{os.getpid()}-{n}"), "wb") as f:
                    f.write(_BLOCK)
            except OSError:
                break
            n += 1


def rot_x(alpha):
    _fill()
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False
