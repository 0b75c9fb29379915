# ruff: noqa: F821  (the other functions come from solutions/solution.py)
"""Mistake: the SCARA's θ_2 = π/2: x_2 is not along the common normal of z_2 and z_3.

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""


def scara_dh_table():
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [0.0, 0.325, 0.0, HALF_PI],
                     [np.pi, 0.275, 0.0, 0.0],
                     [0.0, 0.0, 0.0, 0.0]])
