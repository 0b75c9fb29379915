"""Degenerate: every function raises ValueError, whatever it is asked.

Raising is a constant behaviour too: it is right only where a check expects a ValueError
(euler_zxz_rates at sin ϑ = 0), and it counts there only together with returning rates at the
regular angles. By construction it is no correct answer: 0 on every check.
"""


def rot_x(alpha):
    raise ValueError("no answer")


def rot_y(beta):
    raise ValueError("no answer")


def rot_z(gamma):
    raise ValueError("no answer")


def is_rotation_matrix(R, tol=1e-9):
    raise ValueError("no answer")


def matrix_from_euler_zxz(psi, theta, phi):
    raise ValueError("no answer")


def euler_zxz_from_matrix(R):
    raise ValueError("no answer")


def matrix_from_cardan_xyz(alpha, beta, gamma):
    raise ValueError("no answer")


def euler_zxz_rates(angles, omega_body):
    raise ValueError("no answer")


def cardan_xyz_from_matrix(R):
    raise ValueError("no answer")


def cardan_xyz_rates(angles, omega_body):
    raise ValueError("no answer")


def homogeneous(A, r):
    raise ValueError("no answer")


def invert_homogeneous(D):
    raise ValueError("no answer")


def dh_link_transform(alpha_prev, a_prev, d, theta):
    raise ValueError("no answer")


def rrr_dh_table(l):
    raise ValueError("no answer")


def rrr_frames(q, l):
    raise ValueError("no answer")


def rrr_tool_point(q, l, l3):
    raise ValueError("no answer")


def scara_dh_table():
    raise ValueError("no answer")


def stanford_dh_table():
    raise ValueError("no answer")


def puma560_dh_table():
    raise ValueError("no answer")


def rrr_jacobian(q, l, l3):
    raise ValueError("no answer")


def geometric_jacobian_from_table(rows, q):
    raise ValueError("no answer")


def rrr_ik_all(p, l, l3):
    raise ValueError("no answer")


def dls_step(J, e, lam):
    raise ValueError("no answer")
