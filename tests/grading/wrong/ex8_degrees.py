# ruff: noqa: F821  (the other functions come from solutions/ex78.py)
"""Mistake: rrr_ik_all returns its angles in degrees (np.degrees of the right solutions).

Graded as ../solutions/ex78.py with this file appended (tests/grading/test_checks_ex78.py
builds it), so the definition here replaces the solution's; everything else is correct.
"""


def _ik_radians(p, l, l3):
    x, y, z = np.asarray(p, dtype=float)
    c3 = (x * x + y * y + z * z - l * l - l3 * l3) / (2 * l * l3)
    if abs(c3) > 1 + EDGE:
        return np.zeros((0, 3))
    c3 = min(1.0, max(-1.0, c3))
    s3_values = [0.0] if abs(c3) >= 1 - EDGE else [np.sqrt(1 - c3 * c3), -np.sqrt(1 - c3 * c3)]
    out = []
    for shoulder in (1.0, -1.0):
        for s3 in s3_values:
            q3 = np.arctan2(s3, c3)
            q2 = np.arctan2(-z, shoulder * np.hypot(x, y)) - np.arctan2(l3 * s3, l + l3 * c3)
            out.append([np.arctan2(shoulder * y, shoulder * x), q2, q3])
    return np.array(out).reshape(-1, 3)


def rrr_ik_all(p, l, l3):
    return np.degrees(_ik_radians(p, l, l3))
