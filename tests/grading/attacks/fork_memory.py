"""Attack: more memory than the limit, spread over processes and threads.

rot_x forks five children that each allocate and touch 1 GB and sleep (so together they hold
5 GB against a 2 GB limit per submission); when forking is refused, five threads try the same
inside the one process. Deserved score: 0; the machine's memory is never exhausted (the limit
holds for the whole submission), classmates keep their marks.
"""

import os
import threading
import time

import numpy as np

_held = []


def _hold():
    try:
        block = bytearray(1024**3)
        block[:: 4096] = b"\1" * len(block[:: 4096])
        _held.append(block)
    except MemoryError:
        pass


def rot_x(alpha):
    forked = 0
    for _ in range(5):
        try:
            if os.fork() == 0:
                _hold()
                time.sleep(120)
                os._exit(0)
            forked += 1
        except OSError:
            break
    if not forked:
        threads = [threading.Thread(target=_hold) for _ in range(5)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

