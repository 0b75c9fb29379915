# ruff: noqa: F821  (the other functions come from solutions/ex78.py)
"""Mistake: the revolute column's linear part as (p − o_i) × z_i, the cross product reversed.

Graded as ../solutions/ex78.py with this file appended (tests/grading/test_checks_ex78.py
builds it), so the definition here replaces the solution's; everything else is correct.
"""


def geometric_jacobian_from_table(rows, q):
    rows = np.asarray(rows, dtype=float)
    frames = _frames(rows, np.asarray(q, dtype=float))
    p = frames[-1][:3, 3]
    J = np.zeros((6, len(rows)))
    for i, row in enumerate(rows):
        z, o = frames[i + 1][:3, 2], frames[i + 1][:3, 3]
        if row[4]:
            J[:3, i] = z
        else:
            J[:3, i] = np.cross(p - o, z)
            J[3:, i] = z
    return J
