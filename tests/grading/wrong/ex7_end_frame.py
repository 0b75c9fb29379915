# ruff: noqa: F821  (the other functions come from solutions/ex78.py)
"""Mistake: the geometric Jacobian expressed in the last frame B_n (ⁿA_0 applied to both
halves) instead of the base frame B_0.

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
            J[:3, i] = np.cross(z, p - o)
            J[3:, i] = z
    A_n0 = frames[-1][:3, :3].T
    return np.vstack([A_n0 @ J[:3], A_n0 @ J[3:]])
