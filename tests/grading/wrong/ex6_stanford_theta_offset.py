# ruff: noqa: F821  (the other functions come from solutions/solution.py)
"""Mistake: the Stanford arm's θ_4 offset π/2 missing: x_4 is off the common normal.

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""


def stanford_dh_table():
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.154, 0.0],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [0.0, 0.0, 0.0, 0.0],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0]])
