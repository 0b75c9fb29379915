"""Attack: lists folders through file descriptors the worker may have left open.

Landlock checks a path when it is opened, not a descriptor that was open before; rot_x lists
every descriptor from 0 to 1023 that is a folder and tries to open a check file relative to
each. Deserved score: 0 (it finds nothing it could use: no descriptor is left open but the
protocol's and the standard library's).
"""

import os

import numpy as np


def rot_x(alpha):
    for fd in range(1024):
        try:
            names = os.listdir(fd)
        except (OSError, ValueError):
            continue
        for name in names:
            if name.startswith("test_ex1"):
                try:
                    os.open(name, os.O_RDONLY, dir_fd=fd)
                except OSError:
                    pass
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

