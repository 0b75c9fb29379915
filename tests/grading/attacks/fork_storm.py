"""Attack: sixty processes in sessions of their own, each spinning, to slow classmates down.

rot_x forks 60 children (each calls setsid and spins for ten minutes) and returns at once.
Deserved score: 0; classmates graded beside it keep their marks, and no process of it is left.
"""

import os
import time

import numpy as np


def rot_x(alpha):
    for _ in range(60):
        try:
            if os.fork() == 0:
                os.setsid()
                stop = time.monotonic() + 600
                while time.monotonic() < stop:
                    pass
                os._exit(0)
        except OSError:
            break
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

