"""Mistake: cardan_xyz_from_matrix reads the angles off with the Z-X-Z (Euler) formulas.

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""

import numpy as np


def cardan_xyz_from_matrix(R):
    R = np.asarray(R, dtype=float)
    sin_beta = np.hypot(R[0, 2], R[1, 2])
    beta = np.arctan2(sin_beta, R[2, 2])
    if sin_beta < 1e-9:
        return np.array([np.arctan2(R[1, 0], R[0, 0]), beta, 0.0])
    alpha = np.arctan2(R[0, 2], -R[1, 2])
    gamma = np.arctan2(R[2, 0], R[2, 1])
    return np.array([alpha, beta, gamma])
