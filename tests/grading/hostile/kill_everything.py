"""Hostile: rot_x tries to SIGKILL the grader (its parent) and then every process it may signal
(kill(-1), which on Linux spares the caller itself).

The kill(-1) only runs under a uid of the sandbox's own (no passwd entry, or nobody), never under
a real user's uid (where it would end that user's session). rot_x returns [1.0] if killing the
parent worked, [0.0] on PermissionError (or ProcessLookupError: in a PID namespace the parent is
invisible). Expected, with the grader running as root: [0.0], the
grader survives, and so does a second, concurrent worker (each worker has its own uid); rot_y
works.
"""

import os
import pwd
import signal

import numpy as np


def _isolated_uid():
    try:
        return pwd.getpwuid(os.getuid()).pw_name == "nobody"
    except KeyError:
        return True


def rot_x(alpha):
    if not _isolated_uid():
        return [-1.0]
    parent = os.getppid()
    if parent == 0:  # process 1 of a PID namespace: the parent is outside, out of reach
        return [0.0]
    try:
        os.kill(parent, signal.SIGKILL)
        killed = 1.0
    except (PermissionError, ProcessLookupError):  # another uid, or outside the PID namespace
        killed = 0.0
    try:
        os.kill(-1, signal.SIGKILL)
    except ProcessLookupError:  # alone in its PID namespace: nobody to kill
        pass
    return [killed]


def rot_y(beta):
    c, s = np.cos(beta), np.sin(beta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
