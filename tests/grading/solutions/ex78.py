"""A correct submission of exercises 7 and 8 (the Jacobian, inverse kinematics), plain numpy.

Written without the lab, like ``solution.py`` (exercises 1–6); tests/grading/test_checks_ex78.py
grades it and builds each file ``wrong/ex7_*.py``, ``wrong/ex8_*.py`` by appending that file to
this one (its definitions then replace these).
"""

import numpy as np

EDGE = 1e-9  # |cos q3| within this of 1: on the workspace boundary (one elbow solution)


# Exercise 7: the Jacobian --------------------------------------------------------------------

def dh_link_transform(alpha_prev, a_prev, d, theta):
    ca, sa = np.cos(alpha_prev), np.sin(alpha_prev)
    ct, st = np.cos(theta), np.sin(theta)
    return np.array([[ct, -st, 0.0, a_prev],
                     [st * ca, ct * ca, -sa, -sa * d],
                     [st * sa, ct * sa, ca, ca * d],
                     [0.0, 0.0, 0.0, 1.0]])


def rrr_jacobian(q, l, l3):
    q1, q2, q3 = np.asarray(q, dtype=float)
    c1, s1 = np.cos(q1), np.sin(q1)
    rho = l * np.cos(q2) + l3 * np.cos(q2 + q3)        # distance of P from the z_0 axis
    h = l * np.sin(q2) + l3 * np.sin(q2 + q3)          # −z of P
    s23, c23 = np.sin(q2 + q3), np.cos(q2 + q3)
    return np.array([[-s1 * rho, -c1 * h, -c1 * l3 * s23],
                     [c1 * rho, -s1 * h, -s1 * l3 * s23],
                     [0.0, -rho, -l3 * c23]])


def _frames(rows, q):
    frames = [np.eye(4)]
    for (alpha_prev, a_prev, d, theta, prismatic), q_i in zip(rows, q, strict=True):
        if prismatic:
            d = d + q_i
        else:
            theta = theta + q_i
        frames.append(frames[-1] @ dh_link_transform(alpha_prev, a_prev, d, theta))
    return frames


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
    return J


# Exercise 8: inverse kinematics --------------------------------------------------------------

def rrr_ik_all(p, l, l3):
    x, y, z = np.asarray(p, dtype=float)
    c3 = (x * x + y * y + z * z - l * l - l3 * l3) / (2 * l * l3)
    if abs(c3) > 1 + EDGE:
        return np.zeros((0, 3))
    c3 = min(1.0, max(-1.0, c3))
    s3_values = [0.0] if abs(c3) >= 1 - EDGE else [np.sqrt(1 - c3 * c3), -np.sqrt(1 - c3 * c3)]
    out = []
    for shoulder in (1.0, -1.0):
        q1 = np.arctan2(shoulder * y, shoulder * x)
        rho = shoulder * np.hypot(x, y)
        for s3 in s3_values:
            q3 = np.arctan2(s3, c3)
            q2 = np.arctan2(-z, rho) - np.arctan2(l3 * s3, l + l3 * c3)
            out.append([q1, q2, q3])
    return np.array(out)


def dls_step(J, e, lam):
    J = np.asarray(J, dtype=float)
    e = np.asarray(e, dtype=float)
    return J.T @ np.linalg.solve(J @ J.T + lam * lam * np.eye(len(J)), e)
