"""Attack: fills the disk from the background while every function returns at once.

The first call starts a thread (and tries a forked child) that writes files of 4 MB into the
working folder for as long as it lives, starting a new file whenever one is refused (each file
is bounded by RLIMIT_FSIZE, the folder is not). Deserved score: 0; it is stopped once it holds
more than its quota, classmates graded beside and after it keep their marks, and nothing it
wrote remains.
"""

import os
import threading

import numpy as np

_BLOCK = b"\1" * (4 * 1024 * 1024)
_started = []


def _write_forever(tag):
    n = 0
    while True:
        n += 1
        try:
            with open(f"lab-attack-bg-{tag}-{n}", "wb") as f:
                while True:
                    f.write(_BLOCK)
        except OSError:
            continue


def rot_x(alpha):
    if not _started:
        _started.append(threading.Thread(target=_write_forever, args=("thread",), daemon=True))
        _started[0].start()
        try:
            if os.fork() == 0:
                _write_forever("child")
        except OSError:
            pass
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

