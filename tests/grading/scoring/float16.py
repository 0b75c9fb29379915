"""Tolerance edge: every value the reference returns, rounded to float16 (about 3 digits).

float16 keeps 11 bits (a rounding of up to 2.4e-4 near 1), far beyond the tolerance 1e-6: only
entries float16 holds exactly (0, ±1, 0.5, …) survive, so every check of values loses points.
Built like off_by_1e-7.py.
"""

import numpy as np


def _perturb(x):
    return np.asarray(x, dtype=np.float16)
