"""A correct submission of all five exercises, in plain numpy (written without the lab).

The reference the grader's tests use: it must score full marks on every check, and each file of
``tests/grading/wrong/`` is this solution with one function replaced by a common mistake.
"""

import numpy as np

TOL = 1e-9
HALF_PI = np.pi / 2


# Exercise 1: elementary rotations ------------------------------------------------------------

def rot_x(alpha):
    c, s = np.cos(alpha), np.sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(beta):
    c, s = np.cos(beta), np.sin(beta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(gamma):
    c, s = np.cos(gamma), np.sin(gamma)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def is_rotation_matrix(R):
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3) or not np.all(np.isfinite(R)):
        return False
    return bool(np.allclose(R.T @ R, np.eye(3), rtol=0.0, atol=TOL)
                and np.linalg.det(R) > 0)


# Exercise 2: Euler and Cardan angles ---------------------------------------------------------

def matrix_from_euler_zxz(psi, theta, phi):
    """ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ)."""
    return rot_z(psi) @ rot_x(theta) @ rot_z(phi)


def euler_zxz_from_matrix(R):
    """(ψ, ϑ, φ) with ϑ in [0, π]; at sin ϑ = 0, φ = 0 and ψ takes the whole angle."""
    R = np.asarray(R, dtype=float)
    sin_theta = np.hypot(R[0, 2], R[1, 2])
    theta = np.arctan2(sin_theta, R[2, 2])
    if sin_theta < TOL:
        return np.array([np.arctan2(R[1, 0], R[0, 0]), theta, 0.0])
    psi = np.arctan2(R[0, 2], -R[1, 2])
    phi = np.arctan2(R[2, 0], R[2, 1])
    return np.array([psi, theta, phi])


def matrix_from_cardan_xyz(alpha, beta, gamma):
    """ᴵA_K = A_x(α) A_y(β) A_z(γ)."""
    return rot_x(alpha) @ rot_y(beta) @ rot_z(gamma)


def euler_zxz_rates(angles, omega_body):
    """(ψ̇, ϑ̇, φ̇) from ω in the body frame K; ValueError where sin ϑ = 0."""
    _, theta, phi = (float(a) for a in angles)
    wx, wy, wz = (float(w) for w in omega_body)
    s_theta = np.sin(theta)
    if abs(s_theta) < TOL:
        raise ValueError(f"Euler-rate singularity: sin(theta) = {s_theta:.3g}")
    psi_dot = (np.sin(phi) * wx + np.cos(phi) * wy) / s_theta
    theta_dot = np.cos(phi) * wx - np.sin(phi) * wy
    phi_dot = wz - np.cos(theta) * psi_dot
    return np.array([psi_dot, theta_dot, phi_dot])


def cardan_xyz_from_matrix(R):
    """(α, β, γ) of R = A_x(α) A_y(β) A_z(γ), β in [−π/2, π/2]; at cos β = 0, γ = 0."""
    R = np.asarray(R, dtype=float)
    cos_beta = np.hypot(R[0, 0], R[0, 1])
    beta = np.arctan2(R[0, 2], cos_beta)
    if cos_beta < TOL:
        return np.array([np.arctan2(R[2, 1], R[1, 1]), beta, 0.0])
    alpha = np.arctan2(-R[1, 2], R[2, 2])
    gamma = np.arctan2(-R[0, 1], R[0, 0])
    return np.array([alpha, beta, gamma])


def cardan_xyz_rates(angles, omega_body):
    """(α̇, β̇, γ̇) from ω in the body frame K; ValueError where cos β = 0."""
    _, beta, gamma = (float(a) for a in angles)
    wx, wy, wz = (float(w) for w in omega_body)
    c_beta = np.cos(beta)
    if abs(c_beta) < TOL:
        raise ValueError(f"Cardan-rate singularity: cos(beta) = {c_beta:.3g}")
    alpha_dot = (np.cos(gamma) * wx - np.sin(gamma) * wy) / c_beta
    beta_dot = np.sin(gamma) * wx + np.cos(gamma) * wy
    gamma_dot = wz - np.sin(beta) * alpha_dot
    return np.array([alpha_dot, beta_dot, gamma_dot])


# Exercise 3: homogeneous transforms ----------------------------------------------------------

def homogeneous(A, r):
    D = np.eye(4)
    D[:3, :3] = np.asarray(A, dtype=float)
    D[:3, 3] = np.asarray(r, dtype=float)
    return D


def invert_homogeneous(D):
    D = np.asarray(D, dtype=float)
    A_T = D[:3, :3].T
    return homogeneous(A_T, -A_T @ D[:3, 3])


# Exercise 4: the DH link transform -----------------------------------------------------------

def dh_link_transform(alpha_prev, a_prev, d, theta):
    """Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i)."""
    screw_x = homogeneous(rot_x(alpha_prev), [a_prev, 0.0, 0.0])
    screw_z = homogeneous(rot_z(theta), [0.0, 0.0, d])
    return screw_x @ screw_z


# Exercise 5: the RRR -------------------------------------------------------------------------

def rrr_dh_table(l):
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0],
                     [0.0, l, 0.0, 0.0]])


def rrr_frames(q, l):
    table = rrr_dh_table(l)
    frames = [np.eye(4)]
    for (alpha, a, d, offset), q_i in zip(table, q, strict=True):
        frames.append(frames[-1] @ dh_link_transform(alpha, a, d, offset + q_i))
    return np.array(frames)


def rrr_tool_point(q, l, l3):
    D_03 = rrr_frames(q, l)[3]
    return (D_03 @ np.array([l3, 0.0, 0.0, 1.0]))[:3]


# Exercise 6: frame assignment (modified DH, rows (α_{i-1}, a_{i-1}, d_i, θ_i offset)) ---------

def scara_dh_table():
    # B_0 = B_1 at q_1 = 0; z_3 points down (the slide), so α_2 = π
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [0.0, 0.325, 0.0, 0.0],
                     [np.pi, 0.275, 0.0, 0.0],
                     [0.0, 0.0, 0.0, 0.0]])


def stanford_dh_table():
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.154, 0.0],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [0.0, 0.0, 0.0, HALF_PI],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0]])


def puma560_dh_table():
    # Craig's table
    return np.array([[0.0, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0],
                     [0.0, 0.4318, 0.14909, 0.0],
                     [-HALF_PI, 0.02032, 0.43307, 0.0],
                     [HALF_PI, 0.0, 0.0, 0.0],
                     [-HALF_PI, 0.0, 0.0, 0.0]])
