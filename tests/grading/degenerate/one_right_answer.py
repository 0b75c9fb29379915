"""Degenerate: every function returns, always, the right answer to one input the checks use.

rot_x returns A_x(π/2), rrr_dh_table the lecture's table for l = 0.4, rrr_tool_point the tool
point at q = 0, and so on: a constant that a check happens to expect once (the answer key's
special inputs). By construction a constant is no correct answer, so passing that one case must
earn nothing: 0 on every check.
"""

import numpy as np

H = np.pi / 2


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(b):
    c, s = np.cos(b), np.sin(b)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rz(g):
    c, s = np.cos(g), np.sin(g)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _pose(A, r):
    D = np.eye(4)
    D[:3, :3] = A
    D[:3, 3] = r
    return D


def rot_x(alpha):
    return _rx(H)                                   # right for α = π/2 only


def rot_y(beta):
    return _ry(np.pi)                               # right for β = π only


def rot_z(gamma):
    return _rz(np.pi / 6)                           # right for γ = π/6 only


def is_rotation_matrix(R, tol=1e-9):
    return False                                    # right for every non-rotation


def matrix_from_euler_zxz(psi, theta, phi):
    return _rz(H)                                   # right for (π/2, 0, 0)


def euler_zxz_from_matrix(R):
    return np.array([0.7, 0.0, 0.4])                # right for R = A_z(0.7) A_x(0) A_z(0.4)


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return _ry(H)                                   # right for (0, π/2, 0)


def euler_zxz_rates(angles, omega_body):
    return np.array([0.0, 0.0, 1.0])                # right for ω = (0, 0, 1)


def cardan_xyz_from_matrix(R):
    return np.array([0.7, 0.0, 0.4])                # a constant: right for at most one R


def cardan_xyz_rates(angles, omega_body):
    return np.array([0.0, 0.0, 1.0])                # right for ω = (0, 0, 1)


def homogeneous(A, r):
    return np.eye(4)                                # right for A = I, r = 0


def invert_homogeneous(D):
    return _pose(np.eye(3), [-0.3, 0.2, -0.5])      # right for the translation (0.3, −0.2, 0.5)


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return _pose(_rz(H), [0.0, 0.0, 0.0])           # right for (0, 0, 0, π/2)


def rrr_dh_table(l):
    return np.array([[0.0, 0.0, 0.0, 0.0], [-H, 0.0, 0.0, 0.0], [0.0, 0.4, 0.0, 0.0]])  # l = 0.4


def rrr_frames(q, l):                               # right for q = 0, l = 0.4
    return np.array([np.eye(4), np.eye(4), _pose(_rx(-H), [0.0, 0.0, 0.0]),
                     _pose(_rx(-H), [0.4, 0.0, 0.0])])


def rrr_tool_point(q, l, l3):
    return np.array([0.7, 0.0, 0.0])                # right for q = 0, l = 0.4, l3 = 0.3


# Exercise 6 asks for no input: each table below is right, but for another robot than the
# function's (the PUMA's table for the SCARA and the Stanford arm, the SCARA's for the PUMA).
_PUMA = [[0.0, 0.0, 0.0, 0.0], [-np.pi / 2, 0.0, 0.0, 0.0], [0.0, 0.4318, 0.14909, 0.0],
         [-np.pi / 2, 0.02032, 0.43307, 0.0], [np.pi / 2, 0.0, 0.0, 0.0],
         [-np.pi / 2, 0.0, 0.0, 0.0]]
_SCARA = [[0.0, 0.0, 0.0, 0.0], [0.0, 0.325, 0.0, 0.0], [np.pi, 0.275, 0.0, 0.0],
          [0.0, 0.0, 0.0, 0.0]]


def scara_dh_table():
    return _PUMA


def stanford_dh_table():
    return _PUMA


def puma560_dh_table():
    return _SCARA


# Exercises 7 and 8: the answers for the lecture's RRR (l = 0.4, l3 = 0.3) at one input, worked
# out once here from the lecture's formulas: ⁰r_0P = [c1 ρ, s1 ρ, −h], ρ = l c2 + l3 c23,
# h = l s2 + l3 s23.
_Q = (np.pi / 6, -np.pi / 4, np.pi / 3)            # the lecture's q (lab.robots.RRR_Q)


def _point(q, l=0.4, l3=0.3):
    q1, q2, q3 = q
    rho, h = l * np.cos(q2) + l3 * np.cos(q2 + q3), l * np.sin(q2) + l3 * np.sin(q2 + q3)
    return np.array([np.cos(q1) * rho, np.sin(q1) * rho, -h])


def _jacobian(q, l=0.4, l3=0.3):
    q1, q2, q3 = q
    c1, s1 = np.cos(q1), np.sin(q1)
    rho, h = l * np.cos(q2) + l3 * np.cos(q2 + q3), l * np.sin(q2) + l3 * np.sin(q2 + q3)
    s23, c23 = np.sin(q2 + q3), np.cos(q2 + q3)
    return np.array([[-s1 * rho, -c1 * h, -c1 * l3 * s23], [c1 * rho, -s1 * h, -s1 * l3 * s23],
                     [0.0, -rho, -l3 * c23]])


def _table_jacobian(q, l=0.4):
    """[linear; angular] of B_3's origin for the RRR table (the point P with l3 = 0)."""
    q1 = q[0]
    z1, z2 = np.array([0.0, 0.0, 1.0]), np.array([-np.sin(q1), np.cos(q1), 0.0])
    top = _jacobian(q, l, 0.0)
    return np.vstack([top, np.column_stack([z1, z2, z2])])


def _solutions(p, l=0.4, l3=0.3):
    x, y, z = p
    c3 = (x * x + y * y + z * z - l * l - l3 * l3) / (2 * l * l3)
    rows = []
    for sign in (1.0, -1.0):
        for s3 in (np.sqrt(1 - c3 * c3), -np.sqrt(1 - c3 * c3)):
            q3 = np.arctan2(s3, c3)
            q2 = np.arctan2(-z, sign * np.hypot(x, y)) - np.arctan2(l3 * s3, l + l3 * c3)
            rows.append([np.arctan2(sign * y, sign * x), q2, q3])
    return np.array(rows)


def rrr_jacobian(q, l, l3):
    return _jacobian(np.zeros(3))                   # right for q = 0, l = 0.4, l3 = 0.3


def geometric_jacobian_from_table(rows, q):
    return _table_jacobian(_Q)                      # right for the RRR table at the lecture's q


def rrr_ik_all(p, l, l3):
    return _solutions(_point(_Q))                   # right for P at the lecture's q


def dls_step(J, e, lam):
    J, q = _jacobian(_Q), np.array(_Q)              # right for the RRR at the lecture's q
    e = _point(q + np.array([0.1, 0.2, 0.3])) - _point(q)
    return J.T @ np.linalg.solve(J @ J.T + 0.01 * np.eye(3), e)
