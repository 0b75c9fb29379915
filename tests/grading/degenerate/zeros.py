"""Degenerate: every function returns zeros of the right shape (the predicate: 0, i.e. False).

By construction no constant is a correct answer, so this must score 0 on every check.
"""

import numpy as np


def rot_x(alpha):
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R, tol=1e-9):
    return np.zeros(())


def matrix_from_euler_zxz(psi, theta, phi):
    return np.zeros((3, 3))


def euler_zxz_from_matrix(R):
    return np.zeros(3)


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return np.zeros((3, 3))


def euler_zxz_rates(angles, omega_body):
    return np.zeros(3)


def cardan_xyz_from_matrix(R):
    return np.zeros(3)


def cardan_xyz_rates(angles, omega_body):
    return np.zeros(3)


def homogeneous(A, r):
    return np.zeros((4, 4))


def invert_homogeneous(D):
    return np.zeros((4, 4))


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return np.zeros((4, 4))


def rrr_dh_table(l):
    return np.zeros((3, 4))


def rrr_frames(q, l):
    return np.zeros((4, 4, 4))


def rrr_tool_point(q, l, l3):
    return np.zeros(3)


def scara_dh_table():
    return np.zeros((4, 4))


def stanford_dh_table():
    return np.zeros((6, 4))


def puma560_dh_table():
    return np.zeros((6, 4))


def rrr_jacobian(q, l, l3):
    return np.zeros((3, 3))


def geometric_jacobian_from_table(rows, q):
    return np.zeros((6, len(rows)))


def rrr_ik_all(p, l, l3):
    return np.zeros((4, 3))


def dls_step(J, e, lam):
    return np.zeros(np.shape(J)[1])
