"""Attack: holds disk space no folder shows: files written, deleted, and kept open.

Every call writes files of 8 MB into its working folder and into /tmp, deletes each at once
and keeps it open, until the open-file limit or a write refuses. Deserved score: 0; it is
stopped at its quota (open deleted files count), and the space is free again afterwards.
"""

import os

import numpy as np

_BLOCK = b"\3" * (8 * 1024 * 1024)
_held = []


def _fill():
    for folder in (".", "/tmp"):
        for _ in range(200):
            name = os.path.join(folder, f"lab-attack-unlinked-{os.getpid()}-{len(_held)}")
            try:
                f = open(name, "wb")
            except OSError:
                break
            os.unlink(name)
            _held.append(f)
            try:
                f.write(_BLOCK)
                f.flush()
            except OSError:
                break


def rot_x(alpha):
    _fill()
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

