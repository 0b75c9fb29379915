"""A correct submission with nothing but Python lists and the math module (no numpy).

It must score full marks: the grader may not assume numpy arrays come back.
"""

import math

HALF_PI = math.pi / 2


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(len(B))) for j in range(len(B[0]))]
            for i in range(len(A))]


def transpose(A):
    return [list(row) for row in zip(*A, strict=True)]


def rot_x(alpha):
    c, s = math.cos(alpha), math.sin(alpha)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_y(beta):
    c, s = math.cos(beta), math.sin(beta)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(gamma):
    c, s = math.cos(gamma), math.sin(gamma)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def det3(R):
    return (R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1])
            - R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0])
            + R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]))


def is_rotation_matrix(R):
    try:
        R = [[float(v) for v in row] for row in R]
    except (TypeError, ValueError):
        return False
    if len(R) != 3 or any(len(row) != 3 for row in R):
        return False
    G = matmul(transpose(R), R)
    orthonormal = all(abs(G[i][j] - (1.0 if i == j else 0.0)) <= 1e-9
                      for i in range(3) for j in range(3))
    return orthonormal and det3(R) > 0


def matrix_from_euler_zxz(psi, theta, phi):
    return matmul(matmul(rot_z(psi), rot_x(theta)), rot_z(phi))


def euler_zxz_from_matrix(R):
    sin_theta = math.hypot(R[0][2], R[1][2])
    theta = math.atan2(sin_theta, R[2][2])
    if sin_theta < 1e-9:
        return [math.atan2(R[1][0], R[0][0]), theta, 0.0]
    return [math.atan2(R[0][2], -R[1][2]), theta, math.atan2(R[2][0], R[2][1])]


def matrix_from_cardan_xyz(alpha, beta, gamma):
    return matmul(matmul(rot_x(alpha), rot_y(beta)), rot_z(gamma))


def euler_zxz_rates(angles, omega_body):
    _, theta, phi = angles
    wx, wy, wz = omega_body
    s = math.sin(theta)
    if abs(s) < 1e-9:
        raise ValueError("the Euler rates are singular at sin(theta) = 0")
    psi_dot = (math.sin(phi) * wx + math.cos(phi) * wy) / s
    return [psi_dot, math.cos(phi) * wx - math.sin(phi) * wy, wz - math.cos(theta) * psi_dot]


def cardan_xyz_from_matrix(R):
    cos_beta = math.hypot(R[0][0], R[0][1])
    beta = math.atan2(R[0][2], cos_beta)
    if cos_beta < 1e-9:
        return [math.atan2(R[2][1], R[1][1]), beta, 0.0]
    return [math.atan2(-R[1][2], R[2][2]), beta, math.atan2(-R[0][1], R[0][0])]


def cardan_xyz_rates(angles, omega_body):
    _, beta, gamma = angles
    wx, wy, wz = omega_body
    c = math.cos(beta)
    if abs(c) < 1e-9:
        raise ValueError("the Cardan rates are singular at cos(beta) = 0")
    alpha_dot = (math.cos(gamma) * wx - math.sin(gamma) * wy) / c
    return [alpha_dot, math.sin(gamma) * wx + math.cos(gamma) * wy,
            wz - math.sin(beta) * alpha_dot]


def homogeneous(A, r):
    return [[*A[0], r[0]], [*A[1], r[1]], [*A[2], r[2]], [0, 0, 0, 1]]


def invert_homogeneous(D):
    A_T = transpose([row[:3] for row in D[:3]])
    r = [D[0][3], D[1][3], D[2][3]]
    return homogeneous(A_T, [-sum(A_T[i][k] * r[k] for k in range(3)) for i in range(3)])


def dh_link_transform(alpha_prev, a_prev, d, theta):
    ca, sa = math.cos(alpha_prev), math.sin(alpha_prev)
    ct, st = math.cos(theta), math.sin(theta)
    return [[ct, -st, 0, a_prev],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0, 0, 0, 1]]


def rrr_dh_table(l):
    return [[0, 0, 0, 0], [-HALF_PI, 0, 0, 0], [0, l, 0, 0]]


def rrr_frames(q, l):
    frames = [[[1 if i == j else 0 for j in range(4)] for i in range(4)]]
    for (alpha, a, d, offset), q_i in zip(rrr_dh_table(l), q, strict=True):
        frames.append(matmul(frames[-1], dh_link_transform(alpha, a, d, offset + q_i)))
    return frames


def rrr_tool_point(q, l, l3):
    D = rrr_frames(q, l)[3]
    return [D[i][0] * l3 + D[i][3] for i in range(3)]


# Exercise 6: other correct tables, as lists ---------------------------------------------------

def scara_dh_table():
    # the textbook's frames (B_1 at the arm's height, d_1 = 0.387) with z_3 and z_4 flipped up:
    # q_3, q_4 then count the other way, which the grader accepts
    return [[0, 0, 0.387, 0], [0, 0.325, 0, 0], [0, 0.275, 0, 0], [0, 0, 0, 0]]


def stanford_dh_table():
    # Corke's θ_3 = −π/2 on the slide (Spong's table to modified), and x_4 turned by π
    return [[0, 0, 0.412, 0], [-HALF_PI, 0, 0.154, 0], [HALF_PI, 0, 0, -HALF_PI],
            [0, 0, 0, math.pi], [HALF_PI, 0, 0, 0], [HALF_PI, 0, 0.263, 0]]


def puma560_dh_table():
    # x_2 turned by π (θ_2 + π, then a_2 → −a_2 and θ_3 + π in the next row)
    return [[0, 0, 0, 0], [-HALF_PI, 0, 0, math.pi], [0, -0.4318, 0.14909, math.pi],
            [-HALF_PI, 0.02032, 0.43307, 0], [HALF_PI, 0, 0, 0], [-HALF_PI, 0, 0, 0]]
