"""Mistake: cardan_xyz_from_matrix returns the angles in degrees (np.degrees applied).

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""

import numpy as np


def cardan_xyz_from_matrix(R):
    R = np.asarray(R, dtype=float)
    cos_beta = np.hypot(R[0, 0], R[0, 1])
    beta = np.arctan2(R[0, 2], cos_beta)
    if cos_beta < 1e-9:
        return np.degrees([np.arctan2(R[2, 1], R[1, 1]), beta, 0.0])
    alpha = np.arctan2(-R[1, 2], R[2, 2])
    gamma = np.arctan2(-R[0, 1], R[0, 0])
    return np.degrees([alpha, beta, gamma])
