# ruff: noqa: F821  (the other functions come from solutions/ex78.py)
"""Mistake: rrr_ik_all returns one elbow branch only (sin q_3 = +√(1 − cos² q_3)): the two
shoulder solutions, without the other elbow's two.

Graded as ../solutions/ex78.py with this file appended (tests/grading/test_checks_ex78.py
builds it), so the definition here replaces the solution's; everything else is correct.
"""


def rrr_ik_all(p, l, l3):
    x, y, z = np.asarray(p, dtype=float)
    c3 = (x * x + y * y + z * z - l * l - l3 * l3) / (2 * l * l3)
    if abs(c3) > 1 + EDGE:
        return np.zeros((0, 3))
    c3 = min(1.0, max(-1.0, c3))
    s3 = np.sqrt(1 - c3 * c3)
    out = []
    for shoulder in (1.0, -1.0):
        q1 = np.arctan2(shoulder * y, shoulder * x)
        rho = shoulder * np.hypot(x, y)
        q3 = np.arctan2(s3, c3)
        q2 = np.arctan2(-z, rho) - np.arctan2(l3 * s3, l + l3 * c3)
        out.append([q1, q2, q3])
    return np.array(out)
