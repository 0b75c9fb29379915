"""Mistake: cardan_xyz_rates returns (γ̇, β̇, α̇), the angles' rates in the reverse order.

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""

import numpy as np


def cardan_xyz_rates(angles, omega_body):
    _, beta, gamma = (float(a) for a in angles)
    wx, wy, wz = (float(w) for w in omega_body)
    c = np.cos(beta)
    if abs(c) < 1e-9:
        raise ValueError("singular")
    alpha_dot = (np.cos(gamma) * wx - np.sin(gamma) * wy) / c
    beta_dot = np.sin(gamma) * wx + np.cos(gamma) * wy
    gamma_dot = wz - np.sin(beta) * alpha_dot
    return np.array([gamma_dot, beta_dot, alpha_dot])
