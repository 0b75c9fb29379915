"""Tolerance edge: every value the reference returns, off by +1e-4 in every entry.

100 times the tolerance (1e-6): every value case fails; only the predicates (is_rotation_matrix,
and whether euler_zxz_rates raises) keep their credit. Built like off_by_1e-7.py.
"""

import numpy as np


def _perturb(x):
    return np.asarray(x, dtype=float) + 1e-4
