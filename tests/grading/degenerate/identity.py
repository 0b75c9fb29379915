"""Degenerate: every function returns the identity of its kind, and the predicate True.

Matrices: I (3×3 or 4×4), the frames: four 4×4 identities, the DH table: I (3×4), angles and
points: zeros (the identity rotation's angles, the origin), the Euler rates: ω itself (the
identity map). By construction no constant is a correct answer: 0 on every check.
"""

import numpy as np


def rot_x(alpha):
    return np.eye(3)


def rot_y(beta):
    return np.eye(3)


def rot_z(gamma):
    return np.eye(3)


def is_rotation_matrix(R, tol=1e-9):
    return True


def matrix_from_euler_zxz(psi, theta, phi):
    return np.eye(3)


def euler_zxz_from_matrix(R):
    return np.zeros(3)


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return np.eye(3)


def euler_zxz_rates(angles, omega_body):
    return np.array(omega_body, dtype=float)


def cardan_xyz_from_matrix(R):
    return np.zeros(3)


def cardan_xyz_rates(angles, omega_body):
    return np.array(omega_body, dtype=float)


def homogeneous(A, r):
    return np.eye(4)


def invert_homogeneous(D):
    return np.eye(4)


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return np.eye(4)


def rrr_dh_table(l):
    return np.eye(3, 4)


def rrr_frames(q, l):
    return np.stack([np.eye(4)] * 4)


def rrr_tool_point(q, l, l3):
    return np.zeros(3)


def scara_dh_table():
    return np.eye(4)


def stanford_dh_table():
    return np.eye(6, 4)


def puma560_dh_table():
    return np.eye(6, 4)


def rrr_jacobian(q, l, l3):
    return np.eye(3)


def geometric_jacobian_from_table(rows, q):
    return np.eye(6, len(rows))


def rrr_ik_all(p, l, l3):
    return np.zeros((0, 3))                         # the empty set: "no solution"


def dls_step(J, e, lam):
    return e
