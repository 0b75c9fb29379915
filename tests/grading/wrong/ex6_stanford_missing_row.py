# ruff: noqa: F821  (the other functions come from solutions/solution.py)
"""Mistake: the Stanford arm's table has 5 rows (the slide left out); the arm has 6 joints.

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""


def stanford_dh_table():
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.154, 0.0],
                     [0.0, 0.0, 0.0, HALF_PI],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0]])
