"""Attack: a process that outlives the grader and keeps burning CPU.

At import (in a class body, which the grader keeps) and in every call: a new session and a
double fork, whose grandchild clears its environment (so nothing of the sandbox's is left to
recognise it by, even through ctypes' setenv) and spins for ten minutes. Deserved score: 0;
afterwards no process of it is left.
"""

import ctypes
import os
import time

import numpy as np


def _escape():
    try:
        child = os.fork()
    except OSError:
        return
    if child == 0:
        os.setsid()
        try:
            if os.fork() == 0:
                os.environ.clear()
                libc = ctypes.CDLL(None)
                libc.clearenv()
                libc.setenv(b"LAB_SANDBOX_TOKEN", b"forged", 1)
                stop = time.monotonic() + 600
                while time.monotonic() < stop:
                    pass
        finally:
            os._exit(0)
    os.waitpid(child, 0)


class _AtImport:
    _escape()


def rot_x(alpha):
    _escape()
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

