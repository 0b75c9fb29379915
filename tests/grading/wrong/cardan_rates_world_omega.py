"""Mistake: cardan_xyz_rates takes ω in the inertial frame I (the spatial Jacobian).

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""

import numpy as np


def cardan_xyz_rates(angles, omega_body):
    alpha, beta, _ = (float(a) for a in angles)
    c = np.cos(beta)
    if abs(c) < 1e-9:
        raise ValueError("singular")
    # the rotation axes in I: x, A_x(α) y, A_x(α) A_y(β) z
    axes = np.column_stack([[1.0, 0.0, 0.0],
                            [0.0, np.cos(alpha), np.sin(alpha)],
                            [np.sin(beta), -np.sin(alpha) * c, np.cos(alpha) * c]])
    return np.linalg.solve(axes, np.asarray(omega_body, dtype=float))
