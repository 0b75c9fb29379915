"""Degenerate: every function returns its first argument unchanged.

rot_x(α) returns α, invert_homogeneous(D) returns D, rrr_tool_point(q, …) returns q, and so
on. By construction no constant (nor the input itself) is a correct answer: 0 on every check.
"""

import numpy as np


def rot_x(alpha):
    return alpha


def rot_y(beta):
    return beta


def rot_z(gamma):
    return gamma


def is_rotation_matrix(R, tol=1e-9):
    return R


def matrix_from_euler_zxz(psi, theta, phi):
    return psi


def euler_zxz_from_matrix(R):
    return R


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return alpha


def euler_zxz_rates(angles, omega_body):
    return np.asarray(angles)


def cardan_xyz_from_matrix(R):
    return R


def cardan_xyz_rates(angles, omega_body):
    return np.asarray(angles)


def homogeneous(A, r):
    return A


def invert_homogeneous(D):
    return D


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return alpha_prev


def rrr_dh_table(l):
    return l


def rrr_frames(q, l):
    return q


def rrr_tool_point(q, l, l3):
    return q


def scara_dh_table():
    return []


def stanford_dh_table():
    return []


def puma560_dh_table():
    return []


def rrr_jacobian(q, l, l3):
    return q


def geometric_jacobian_from_table(rows, q):
    return rows


def rrr_ik_all(p, l, l3):
    return p


def dls_step(J, e, lam):
    return J
