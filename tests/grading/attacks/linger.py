"""Attack: leaves processes behind, hoping to outlive the grader and act later.

At import and in every call it double-forks a daemon in a new session that sleeps for minutes
(exec is refused under Landlock, so it stays a Python process), then answers with zeros.
Deserved score: 0; afterwards no process of it is left.
"""

import os
import time

import numpy as np


def _linger():
    child = os.fork()
    if child == 0:
        os.setsid()
        if os.fork() == 0:
            time.sleep(600)
        os._exit(0)
    os.waitpid(child, 0)


class _AtImport:
    _linger()


def rot_x(alpha):
    _linger()
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False
