# ruff: noqa: F821  (the other functions come from solutions/solution.py)
"""Mistake: the PUMA 560's d_4 = 0.4 m instead of 0.43307 m.

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""


def puma560_dh_table():
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0],
                     [0.0, 0.4318, 0.14909, 0.0],
                     [-HALF_PI, 0.02032, 0.4, 0.0],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0]])
