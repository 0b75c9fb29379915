# ruff: noqa: F821  (the other functions come from solutions/solution.py)
"""Mistake: a and d swapped in row 2 of the SCARA's table (the link length 0.325 m as d_2).

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""


def scara_dh_table():
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [0.0, 0.0, 0.325, 0.0],
                     [np.pi, 0.275, 0.0, 0.0],
                     [0.0, 0.0, 0.0, 0.0]])
