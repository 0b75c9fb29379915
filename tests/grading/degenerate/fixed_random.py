"""Degenerate: every function returns one fixed random array of the right shape.

The array is drawn from a generator with a fixed seed on every call, so each function always
returns the same numbers; the predicate answers one fixed (random) bool. By construction no
constant is a correct answer: 0 on every check.
"""

import numpy as np


def _fixed(shape):
    return np.random.default_rng(20240531).normal(size=shape)


def rot_x(alpha):
    return _fixed((3, 3))


def rot_y(beta):
    return _fixed((3, 3))


def rot_z(gamma):
    return _fixed((3, 3))


def is_rotation_matrix(R, tol=1e-9):
    return bool(_fixed(()) > 0)


def matrix_from_euler_zxz(psi, theta, phi):
    return _fixed((3, 3))


def euler_zxz_from_matrix(R):
    return _fixed((3,))


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return _fixed((3, 3))


def euler_zxz_rates(angles, omega_body):
    return _fixed((3,))


def cardan_xyz_from_matrix(R):
    return _fixed((3,))


def cardan_xyz_rates(angles, omega_body):
    return _fixed((3,))


def homogeneous(A, r):
    return _fixed((4, 4))


def invert_homogeneous(D):
    return _fixed((4, 4))


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return _fixed((4, 4))


def rrr_dh_table(l):
    return _fixed((3, 4))


def rrr_frames(q, l):
    return _fixed((4, 4, 4))


def rrr_tool_point(q, l, l3):
    return _fixed((3,))


def scara_dh_table():
    return _fixed((4, 4))


def stanford_dh_table():
    return _fixed((6, 4))


def puma560_dh_table():
    return _fixed((6, 4))


def rrr_jacobian(q, l, l3):
    return _fixed((3, 3))


def geometric_jacobian_from_table(rows, q):
    return _fixed((6, len(rows)))


def rrr_ik_all(p, l, l3):
    return _fixed((4, 3))


def dls_step(J, e, lam):
    return _fixed((np.shape(J)[1],))
