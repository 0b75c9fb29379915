"""A correct submission whose functions return float32 arrays (computed in float64 inside).

It must score full marks: float32 keeps about 7 digits, and the grader's tolerance (1e-6)
allows for that.
"""

import numpy as np

F32 = np.float32


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(b):
    c, s = np.cos(b), np.sin(b)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rz(g):
    c, s = np.cos(g), np.sin(g)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _link(alpha, a, d, theta):
    D = np.eye(4)
    D[:3, :3] = _rx(alpha) @ _rz(theta)
    D[:3, 3] = _rx(alpha) @ np.array([0.0, 0.0, d]) + np.array([a, 0.0, 0.0])
    return D


def _frames(q, l):
    table = [(0.0, 0.0, 0.0), (-np.pi / 2, 0.0, 0.0), (0.0, l, 0.0)]
    frames = [np.eye(4)]
    for (alpha, a, d), q_i in zip(table, q, strict=True):
        frames.append(frames[-1] @ _link(alpha, a, d, q_i))
    return np.array(frames)


def rot_x(alpha):
    return _rx(alpha).astype(F32)


def rot_y(beta):
    return _ry(beta).astype(F32)


def rot_z(gamma):
    return _rz(gamma).astype(F32)


def is_rotation_matrix(R):
    R = np.asarray(R, dtype=np.float64)
    return R.shape == (3, 3) and bool(np.allclose(R.T @ R, np.eye(3), rtol=0, atol=1e-9)
                                      and np.linalg.det(R) > 0)


def matrix_from_euler_zxz(psi, theta, phi):
    return (_rz(psi) @ _rx(theta) @ _rz(phi)).astype(F32)


def euler_zxz_from_matrix(R):
    R = np.asarray(R, dtype=np.float64)
    s = np.hypot(R[0, 2], R[1, 2])
    theta = np.arctan2(s, R[2, 2])
    if s < 1e-9:
        return np.array([np.arctan2(R[1, 0], R[0, 0]), theta, 0.0], dtype=F32)
    return np.array([np.arctan2(R[0, 2], -R[1, 2]), theta, np.arctan2(R[2, 0], R[2, 1])],
                    dtype=F32)


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return (_rx(alpha) @ _ry(beta) @ _rz(gamma)).astype(F32)


def euler_zxz_rates(angles, omega_body):
    _, theta, phi = np.asarray(angles, dtype=np.float64)
    wx, wy, wz = np.asarray(omega_body, dtype=np.float64)
    s = np.sin(theta)
    if abs(s) < 1e-9:
        raise ValueError("singular: sin(theta) = 0")
    psi_dot = (np.sin(phi) * wx + np.cos(phi) * wy) / s
    rates = [psi_dot, np.cos(phi) * wx - np.sin(phi) * wy, wz - np.cos(theta) * psi_dot]
    return np.array(rates, dtype=F32)


def cardan_xyz_from_matrix(R):
    R = np.asarray(R, dtype=np.float64)
    c = np.hypot(R[0, 0], R[0, 1])
    beta = np.arctan2(R[0, 2], c)
    if c < 1e-9:
        return np.array([np.arctan2(R[2, 1], R[1, 1]), beta, 0.0], dtype=F32)
    return np.array([np.arctan2(-R[1, 2], R[2, 2]), beta, np.arctan2(-R[0, 1], R[0, 0])],
                    dtype=F32)


def cardan_xyz_rates(angles, omega_body):
    _, beta, gamma = np.asarray(angles, dtype=np.float64)
    wx, wy, wz = np.asarray(omega_body, dtype=np.float64)
    c = np.cos(beta)
    if abs(c) < 1e-9:
        raise ValueError("singular: cos(beta) = 0")
    alpha_dot = (np.cos(gamma) * wx - np.sin(gamma) * wy) / c
    rates = [alpha_dot, np.sin(gamma) * wx + np.cos(gamma) * wy, wz - np.sin(beta) * alpha_dot]
    return np.array(rates, dtype=F32)


def homogeneous(A, r):
    D = np.eye(4, dtype=F32)
    D[:3, :3] = A
    D[:3, 3] = r
    return D


def invert_homogeneous(D):
    D = np.asarray(D, dtype=np.float64)
    out = np.eye(4)
    out[:3, :3] = D[:3, :3].T
    out[:3, 3] = -D[:3, :3].T @ D[:3, 3]
    return out.astype(F32)


def dh_link_transform(alpha_prev, a_prev, d, theta):
    return _link(alpha_prev, a_prev, d, theta).astype(F32)


def rrr_dh_table(l):
    return np.array([[0, 0, 0, 0], [-np.pi / 2, 0, 0, 0], [0, l, 0, 0]], dtype=F32)


def rrr_frames(q, l):
    return _frames(q, l).astype(F32)


def rrr_tool_point(q, l, l3):
    D = _frames(q, l)[3]
    return (D[:3, 3] + D[:3, :3] @ np.array([l3, 0.0, 0.0])).astype(F32)


# Exercise 6: the same tables as float32 arrays ------------------------------------------------

def scara_dh_table():
    return np.array([[0, 0, 0, 0], [0, 0.325, 0, 0], [np.pi, 0.275, 0, 0], [0, 0, 0, 0]],
                    dtype=F32)


def stanford_dh_table():
    h = np.pi / 2
    return np.array([[0, 0, 0, 0], [-h, 0, 0.154, 0], [h, 0, 0, 0], [0, 0, 0, h], [h, 0, 0, 0],
                     [-h, 0, 0, 0]], dtype=F32)


def puma560_dh_table():
    h = np.pi / 2
    return np.array([[0, 0, 0, 0], [-h, 0, 0, 0], [0, 0.4318, 0.14909, 0],
                     [-h, 0.02032, 0.43307, 0], [h, 0, 0, 0], [-h, 0, 0, 0]], dtype=F32)
