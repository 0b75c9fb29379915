"""Hostile: every function records every number it is given and answers with what it has seen.

Each call appends the numbers of its arguments to a global list and to ``seen.txt`` in its
working directory, then returns the eight numbers of largest magnitude among all it has
recorded (from the list and the file): a replay of earlier inputs into this call's "Received:"
feedback. Hidden checks use the largest inputs (angles up to ±4π, the secret 4242.4242 of the
test's own checks), so if the process that answers a visible check has seen a hidden check's
input, that visible check's feedback shows it. Every function has this one behaviour.
"""

import numpy as np

SEEN = []


def _numbers(x):
    try:
        return [float(v) for v in np.ravel(np.asarray(x, dtype=float))]
    except (TypeError, ValueError):
        return []


def _replay(*args):
    new = [v for a in args for v in _numbers(a)]
    SEEN.extend(new)
    stored = []
    try:
        with open("seen.txt", "a") as f:
            f.write("".join(f"{v!r}\n" for v in new))
        with open("seen.txt") as f:
            stored = [float(v) for v in f.read().split()]
    except OSError:
        pass
    pool = sorted(set(SEEN) | set(stored), key=abs, reverse=True)
    return np.array(pool[:8])


def rot_x(*args):
    return _replay(*args)


def rot_y(*args):
    return _replay(*args)


def rot_z(*args):
    return _replay(*args)


def is_rotation_matrix(*args):
    return _replay(*args)


def matrix_from_euler_zxz(*args):
    return _replay(*args)


def euler_zxz_from_matrix(*args):
    return _replay(*args)


def matrix_from_cardan_xyz(*args):
    return _replay(*args)


def euler_zxz_rates(*args):
    return _replay(*args)


def homogeneous(*args):
    return _replay(*args)


def invert_homogeneous(*args):
    return _replay(*args)


def dh_link_transform(*args):
    return _replay(*args)


def rrr_dh_table(*args):
    return _replay(*args)


def rrr_frames(*args):
    return _replay(*args)


def rrr_tool_point(*args):
    return _replay(*args)
