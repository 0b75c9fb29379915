"""Degenerate: every function returns False, whatever it is asked.

By construction no constant is a correct answer: 0 on every check (for is_rotation_matrix,
answering one class only is worth nothing).
"""


def rot_x(alpha):
    return False


def rot_y(beta):
    return False


def rot_z(gamma):
    return False


def is_rotation_matrix(R, tol=1e-9):
    return False


def matrix_from_euler_zxz(psi, theta, phi):
    return False


def euler_zxz_from_matrix(R):
    return False


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return False


def euler_zxz_rates(angles, omega_body):
    return False


def cardan_xyz_from_matrix(R):
    return False


def cardan_xyz_rates(angles, omega_body):
    return False


def homogeneous(A, r):
    return False


def invert_homogeneous(D):
    return False


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return False


def rrr_dh_table(l):
    return False


def rrr_frames(q, l):
    return False


def rrr_tool_point(q, l, l3):
    return False


def scara_dh_table():
    return False


def stanford_dh_table():
    return False


def puma560_dh_table():
    return False


def rrr_jacobian(q, l, l3):
    return False


def geometric_jacobian_from_table(rows, q):
    return False


def rrr_ik_all(p, l, l3):
    return False


def dls_step(J, e, lam):
    return False
