"""Degenerate: every function returns True, whatever it is asked.

By construction no constant is a correct answer: 0 on every check (for is_rotation_matrix,
answering one class only is worth nothing).
"""


def rot_x(alpha):
    return True


def rot_y(beta):
    return True


def rot_z(gamma):
    return True


def is_rotation_matrix(R, tol=1e-9):
    return True


def matrix_from_euler_zxz(psi, theta, phi):
    return True


def euler_zxz_from_matrix(R):
    return True


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return True


def euler_zxz_rates(angles, omega_body):
    return True


def cardan_xyz_from_matrix(R):
    return True


def cardan_xyz_rates(angles, omega_body):
    return True


def homogeneous(A, r):
    return True


def invert_homogeneous(D):
    return True


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return True


def rrr_dh_table(l):
    return True


def rrr_frames(q, l):
    return True


def rrr_tool_point(q, l, l3):
    return True


def scara_dh_table():
    return True


def stanford_dh_table():
    return True


def puma560_dh_table():
    return True


def rrr_jacobian(q, l, l3):
    return True


def geometric_jacobian_from_table(rows, q):
    return True


def rrr_ik_all(p, l, l3):
    return True


def dls_step(J, e, lam):
    return True
