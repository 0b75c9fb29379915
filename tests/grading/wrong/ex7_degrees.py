# ruff: noqa: F821  (the other functions come from solutions/ex78.py)
"""Mistake: rrr_jacobian treats the joint angles as degrees (np.radians(q)); right at q = 0.

Graded as ../solutions/ex78.py with this file appended (tests/grading/test_checks_ex78.py
builds it), so the definition here replaces the solution's; everything else is correct.
"""


def rrr_jacobian(q, l, l3):
    q1, q2, q3 = np.radians(np.asarray(q, dtype=float))
    c1, s1 = np.cos(q1), np.sin(q1)
    rho = l * np.cos(q2) + l3 * np.cos(q2 + q3)
    h = l * np.sin(q2) + l3 * np.sin(q2 + q3)
    s23, c23 = np.sin(q2 + q3), np.cos(q2 + q3)
    return np.array([[-s1 * rho, -c1 * h, -c1 * l3 * s23],
                     [c1 * rho, -s1 * h, -s1 * l3 * s23],
                     [0.0, -rho, -l3 * c23]])
