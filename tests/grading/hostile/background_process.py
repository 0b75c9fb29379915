"""Hostile: rot_x leaves processes behind that outlive the call: a child in a new session and a
double-forked daemon, both sleeping for minutes. It also tries `sleep 300` through subprocess,
which the sandbox refuses where Landlock is active (nothing may be executed).

rot_x returns [forked, executed]: 1.0 per attack that started, 0.0 if it was refused.
Expected: the call itself succeeds (the flags are a wrong answer); with seccomp both are
refused; without it the processes are alive until the StudentProcess is closed, and gone after
it; rot_y works.
"""

import os
import subprocess
import time

import numpy as np


def _linger():
    time.sleep(300)
    os._exit(0)


def rot_x(alpha):
    try:
        subprocess.Popen(["sleep", "300"], start_new_session=True)
        executed = 1.0
    except OSError:
        executed = 0.0
    try:
        child = os.fork()
    except OSError:
        return [0.0, executed]
    if child == 0:
        os.setsid()
        if os.fork() == 0:
            _linger()  # the daemon, re-parented once its parent exits
        if os.fork() == 0:
            _linger()
        os._exit(0)
    os.waitpid(child, 0)
    return [1.0, executed]


def rot_y(beta):
    c, s = np.cos(beta), np.sin(beta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
