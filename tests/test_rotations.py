"""Tests for lab.rotations.

Every test names its oracle: a formula printed in the lecture (copied literally below), a
mathematical property, an independent construction (Rodrigues' formula, unit quaternions), or a
finite difference. Tolerances are absolute unless stated and as tight as rounding allows.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from lab.rotations import (
    SingularityError,
    SingularityWarning,
    cardan_xyz_from_matrix,
    cardan_xyz_rate_matrix,
    cardan_xyz_rates,
    cardan_xyz_singularity_distance,
    check_rotation_matrix,
    euler_zxz_from_matrix,
    euler_zxz_rate_matrix,
    euler_zxz_rates,
    euler_zxz_singularity_distance,
    is_rotation_matrix,
    matrix_from_cardan_xyz,
    matrix_from_euler_zxz,
    omega_from_cardan_xyz_rates,
    omega_from_euler_zxz_rates,
    rot_x,
    rot_y,
    rot_z,
)
from lab.testing import quaternion_matrix

PI = math.pi
FAST = settings(max_examples=200, deadline=None)

# ---------------------------------------------------------------------------------------------
# Oracles copied literally from the lecture's printed formulas
# ---------------------------------------------------------------------------------------------


def lecture_A_x(a):
    return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])


def lecture_A_y(b):
    return np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])


def lecture_A_z(g):
    return np.array([[np.cos(g), -np.sin(g), 0], [np.sin(g), np.cos(g), 0], [0, 0, 1]])


def lecture_zxz_printed(psi, theta, phi):
    """The 3×3 matrix printed under "Resulting Rotation Matrix" (Z-X-Z), entry by entry."""
    c, s = np.cos, np.sin
    return np.array([
        [c(psi) * c(phi) - s(psi) * c(theta) * s(phi),
         s(psi) * c(phi) + c(psi) * c(theta) * s(phi),
         s(theta) * s(phi)],
        [-c(psi) * s(phi) - s(psi) * c(theta) * c(phi),
         -s(psi) * s(phi) + c(psi) * c(theta) * c(phi),
         s(theta) * c(phi)],
        [s(psi) * s(theta), -c(psi) * s(theta), c(theta)],
    ])


def lecture_rate_matrix(theta, phi):
    """The printed rate relation [φ̇, ϑ̇, ψ̇]ᵀ = 1/sϑ [[...]] [ω_x, ω_y, ω_z]ᵀ (rows φ̇, ϑ̇, ψ̇)."""
    sth, cth, sph, cph = np.sin(theta), np.cos(theta), np.sin(phi), np.cos(phi)
    return (1 / sth) * np.array([
        [-sph * cth, -cph * cth, sth],
        [sth * cph, -sth * sph, 0],
        [sph, cph, 0],
    ])


# ---------------------------------------------------------------------------------------------
# Independent constructions and small tools
# ---------------------------------------------------------------------------------------------


def rodrigues(axis, angle):
    """Rotation by ``angle`` about the unit vector ``axis`` (Rodrigues' formula)."""
    k = np.asarray(axis, dtype=float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def intrinsic(axes, angles):
    """Compose intrinsic rotations geometrically: each turn is about the *current* body axis.

    Frame after step n: R_n = Rod(R_{n-1} e_axis, angle_n) R_{n-1}, with R_0 = I.
    """
    R = np.eye(3)
    for axis, angle in zip(axes, angles, strict=True):
        R = rodrigues(R @ np.eye(3)[axis], angle) @ R
    return R


def vee(S):
    """(S32, S13, S21) of a skew-symmetric matrix S = [ω]ₓ."""
    return np.array([S[2, 1], S[0, 2], S[1, 0]])


def angle_diff(a, b):
    """a − b wrapped to [−π, π] (angles equal modulo 2π give 0)."""
    return np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))


def body_omega_fd(matrix_fn, angles, rates, h=1e-6):
    """ω_K = vee(Rᵀ Ṙ) with Ṙ by a central difference along angles(t) = angles + t·rates."""
    angles, rates = np.asarray(angles), np.asarray(rates)
    R = matrix_fn(*angles)
    R_dot = (matrix_fn(*(angles + h * rates)) - matrix_fn(*(angles - h * rates))) / (2 * h)
    return vee(R.T @ R_dot), vee(R_dot @ R.T)  # (body ω, world ω)


def assert_rotation(R, atol=1e-14):
    """Property: RᵀR = I and det R = +1."""
    R = np.asarray(R)
    I = np.broadcast_to(np.eye(3), R.shape)
    np.testing.assert_allclose(np.swapaxes(R, -1, -2) @ R, I, rtol=0, atol=atol)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, rtol=0, atol=atol)


# strategies
angle = st.floats(-PI, PI, allow_nan=False)
any_angle = st.floats(-10.0, 10.0, allow_nan=False)
rate = st.floats(-2.0, 2.0, allow_nan=False)
theta_regular = st.floats(0.01, PI - 0.01)  # sin ϑ ≥ 0.0099
beta_regular = st.floats(-PI / 2 + 0.01, PI / 2 - 0.01)  # cos β ≥ 0.0099
vec3 = st.tuples(rate, rate, rate).map(np.array)
# |sin ϑ| ≥ 0.0998 (|cos β| ≥ 0.0998) on any branch: ±x + 2πk
_branch = st.tuples(st.sampled_from([-1.0, 1.0]), st.integers(-1, 1))
theta_any_regular = st.tuples(st.floats(0.1, PI - 0.1), _branch).map(
    lambda t: t[1][0] * t[0] + 2 * PI * t[1][1])
beta_any_regular = st.tuples(st.floats(-PI / 2 + 0.1, PI / 2 - 0.1), _branch).map(
    lambda t: t[0] + PI * (t[1][0] + 1) / 2 + 2 * PI * t[1][1])
quaternion = st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda q: np.linalg.norm(q) > 0.1)


# ---------------------------------------------------------------------------------------------
# Elementary rotations
# ---------------------------------------------------------------------------------------------

SAMPLE_ANGLES = [0.0, 0.3, -1.2, PI / 2, PI, 2.5, -3.0, 7.0]


@pytest.mark.parametrize("a", SAMPLE_ANGLES)
def test_elementary_rotations_match_lecture(a):
    """Oracle: the lecture's printed A_x(α), A_y(β), A_z(γ), entry by entry."""
    np.testing.assert_allclose(rot_x(a), lecture_A_x(a), rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot_y(a), lecture_A_y(a), rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot_z(a), lecture_A_z(a), rtol=0, atol=1e-15)


def test_elementary_rotations_are_active_right_handed():
    """Oracle: geometry (right-hand rule). A quarter turn about x takes y to z, about y takes
    z to x, about z takes x to y."""
    e = np.eye(3)
    np.testing.assert_allclose(rot_x(PI / 2) @ e[1], e[2], atol=1e-15)
    np.testing.assert_allclose(rot_y(PI / 2) @ e[2], e[0], atol=1e-15)
    np.testing.assert_allclose(rot_z(PI / 2) @ e[0], e[1], atol=1e-15)


@FAST
@given(psi=any_angle, theta=any_angle, phi=any_angle)
def test_errata_entry_1_lecture_A_2_is_A_z(psi, theta, phi):
    """Errata entry 1 (OCR: ``A_2`` is A_z). Oracle: the lecture's printed Z-X-Z matrix.

    Its product "A_2(φ) A_x(ϑ) A_2(ψ)" (passive, errata entry 3) reproduces the printed matrix
    with A_2 = A_z = rot_z; read as the elementary rotation about axis number 2 (y) it does not
    (checked at a fixed generic angle set below, where the two readings differ by > 0.1).
    """
    printed = lecture_zxz_printed(psi, theta, phi)
    as_z = rot_z(phi).T @ rot_x(theta).T @ rot_z(psi).T
    np.testing.assert_allclose(printed, as_z, rtol=0, atol=1e-14)
    np.testing.assert_allclose(rot_z(psi), lecture_A_z(psi), rtol=0, atol=1e-15)
    psi, theta, phi = 0.7, 0.5, -1.2
    as_y = rot_y(phi).T @ rot_x(theta).T @ rot_y(psi).T
    assert np.abs(lecture_zxz_printed(psi, theta, phi) - as_y).max() > 0.1


@pytest.mark.parametrize("theta_1", [0.7, -2.1, PI / 2])
def test_errata_entry_2_first_example_is_0A_i(theta_1):
    """Errata entry 2. Oracle: MuJoCo, a body B_i on a z hinge at θ_1 and a site P fixed in it.

    The first example's matrix, printed as "ⁱA_0", is MuJoCo's orientation of B_i in B_0 (⁰A_i,
    "from i to 0"): it maps ⁱr_iP to ⁰r_0P. Its transpose maps back; used as ⁱA_0 it does not.
    """
    from lab.sim import Sim

    body = Sim("""<mujoco><worldbody><body name="Bi"><joint axis="0 0 1"/><geom size="0.1"/>
      <site name="Bi"/><site name="P" pos="0.3 0.1 0.05"/></body></worldbody></mujoco>""")
    D_0i, D_0P = body.site_poses(["Bi", "P"], q=[theta_1])
    r_iP, r_0P = np.array([0.3, 0.1, 0.05]), D_0P[:3, 3]
    c, s = np.cos(theta_1), np.sin(theta_1)
    printed = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(printed, D_0i[:3, :3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(printed @ r_iP, r_0P, rtol=0, atol=1e-12)
    np.testing.assert_allclose(printed.T @ r_0P, r_iP, rtol=0, atol=1e-12)
    assert np.abs(printed @ r_0P - r_iP).max() > 0.1
    np.testing.assert_allclose(rot_z(theta_1), printed, rtol=0, atol=1e-15)


@pytest.mark.parametrize("fn", [rot_x, rot_y, rot_z])
def test_elementary_rotation_batch_shapes(fn):
    """Property: scalars give (3, 3), shape S gives S + (3, 3), each entry equal to the scalar
    call."""
    assert fn(0.4).shape == (3, 3)
    angles = np.linspace(-3, 3, 10).reshape(5, 2)
    out = fn(angles)
    assert out.shape == (5, 2, 3, 3)
    for idx in np.ndindex(5, 2):
        np.testing.assert_array_equal(out[idx], fn(angles[idx]))
    assert fn(np.zeros((0,))).shape == (0, 3, 3)


@FAST
@given(a=any_angle, b=any_angle, c=any_angle)
def test_generated_matrices_are_rotations(a, b, c):
    """Property (lecture "핵심 속성"): orthonormal, det = +1, and Aᵀ = A⁻¹ (np.linalg.inv)."""
    for R in (rot_x(a), rot_y(b), rot_z(c), matrix_from_euler_zxz(a, b, c),
              matrix_from_cardan_xyz(a, b, c)):
        assert_rotation(R)
        np.testing.assert_allclose(R.T, np.linalg.inv(R), rtol=0, atol=1e-14)
        assert is_rotation_matrix(R)


# ---------------------------------------------------------------------------------------------
# check_rotation_matrix / is_rotation_matrix
# ---------------------------------------------------------------------------------------------


def test_check_rotation_matrix_accepts_rotations():
    """Property: rotations (single, batch, within tol) pass and come back as float64."""
    R = check_rotation_matrix(np.eye(3, dtype=int))
    assert R.dtype == np.float64
    batch = rot_z(np.linspace(0, 1, 6).reshape(2, 3))
    np.testing.assert_array_equal(check_rotation_matrix(batch), batch)
    check_rotation_matrix(np.eye(3) + 1e-12)  # orthonormal to ~2e-12 < 1e-9


BAD_MATRICES = [
    (np.sqrt(1.3) * np.eye(3), r"R is not orthonormal: max \|RᵀR − I\| = 0\.3 > tol 1e-09"),
    (np.diag([1.0, 1.0, -1.0]), r"R has det −1 \(a reflection\); expected \+1"),
    (-np.eye(3), r"R has det −1 \(a reflection\); expected \+1"),
    (np.zeros((3, 4)), r"R must have shape \(\.\.\., 3, 3\); got shape \(3, 4\)"),
    (np.eye(3)[0], r"R must have shape \(\.\.\., 3, 3\); got shape \(3,\)"),
    (np.full((3, 3), np.nan), r"R must be finite; got a value of nan"),
    ("not a matrix", r"R must be numeric"),
    (np.stack([np.eye(3), np.diag([1.0, -1.0, 1.0])]), r"det −1.*batch index \(1,\)"),
    (np.eye(3) + 1e-6, r"not orthonormal: max \|RᵀR − I\| = 2e-06 > tol 1e-09"),
]


@pytest.mark.parametrize(("R", "match"), BAD_MATRICES)
def test_check_rotation_matrix_rejects(R, match):
    """Oracle: definition of SO(3); the message names the argument and says expected vs got."""
    with pytest.raises(ValueError, match=match):
        check_rotation_matrix(R)
    assert is_rotation_matrix(R) is False


def test_check_rotation_matrix_name_and_tol():
    """The message uses ``name``; ``tol`` sets the orthonormality threshold."""
    with pytest.raises(ValueError, match=r"^A_IK is not orthonormal"):
        check_rotation_matrix(2 * np.eye(3), name="A_IK")
    check_rotation_matrix(np.eye(3) + 1e-6, tol=1e-5)
    assert is_rotation_matrix(np.eye(3) + 1e-6, tol=1e-5) is True
    assert is_rotation_matrix(rot_x(np.zeros((4, 2)))) is True


# ---------------------------------------------------------------------------------------------
# Z-X-Z Euler angles: the matrix (errata entry 3)
# ---------------------------------------------------------------------------------------------


@FAST
@given(psi=any_angle, theta=any_angle, phi=any_angle)
def test_zxz_printed_matrix_is_the_transpose(psi, theta, phi):
    """Errata entry 3. Oracle: the lecture's printed Z-X-Z matrix, copied literally.

    It equals matrix_from_euler_zxz(ψ, ϑ, φ)ᵀ = ᴷA_I, and equals the printed product
    A_z(φ) A_x(ϑ) A_z(ψ) only when the elementary matrices are read passively (transposed).
    """
    printed = lecture_zxz_printed(psi, theta, phi)
    np.testing.assert_allclose(printed, matrix_from_euler_zxz(psi, theta, phi).T, atol=1e-14)
    passive = lecture_A_z(phi).T @ lecture_A_x(theta).T @ lecture_A_z(psi).T
    np.testing.assert_allclose(printed, passive, rtol=0, atol=1e-14)


def test_zxz_printed_matrix_is_not_IAK():
    """Errata entry 3 pinned: in general the printed matrix is neither ᴵA_K nor the active
    product."""
    psi, theta, phi = 0.3, 0.8, 1.1
    printed = lecture_zxz_printed(psi, theta, phi)
    assert np.abs(printed - matrix_from_euler_zxz(psi, theta, phi)).max() > 0.1
    active_as_printed = lecture_A_z(phi) @ lecture_A_x(theta) @ lecture_A_z(psi)
    assert np.abs(printed - active_as_printed).max() > 0.1


@FAST
@given(psi=angle, theta=angle, phi=angle)
def test_zxz_is_intrinsic_sequence(psi, theta, phi):
    """Oracle: geometry (Rodrigues). ψ about I_z, ϑ about the new x, φ about the new z."""
    expected = intrinsic([2, 0, 2], [psi, theta, phi])
    np.testing.assert_allclose(matrix_from_euler_zxz(psi, theta, phi), expected, atol=1e-14)
    # the third column is K_z in I: (sψ sϑ, −cψ sϑ, cϑ)
    k_z = [np.sin(psi) * np.sin(theta), -np.cos(psi) * np.sin(theta), np.cos(theta)]
    np.testing.assert_allclose(matrix_from_euler_zxz(psi, theta, phi)[:, 2], k_z, atol=1e-15)


def test_matrix_from_angles_broadcasts():
    """Property: the three angle arguments broadcast; each entry equals the scalar call."""
    psi, theta, phi = np.linspace(-3, 3, 4)[:, None], 0.7, np.linspace(-1, 2, 5)
    for fn in (matrix_from_euler_zxz, matrix_from_cardan_xyz):
        out = fn(psi, theta, phi)
        assert out.shape == (4, 5, 3, 3)
        for i, j in np.ndindex(4, 5):
            np.testing.assert_allclose(out[i, j], fn(psi[i, 0], theta, phi[j]), atol=1e-15)
        assert fn(0.1, 0.2, 0.3).shape == (3, 3)


# ---------------------------------------------------------------------------------------------
# Z-X-Z Euler angles: matrix → angles
# ---------------------------------------------------------------------------------------------


def assert_zxz_ranges(angles):
    psi, theta, phi = np.moveaxis(np.asarray(angles), -1, 0)
    assert np.all((psi > -PI) & (psi <= PI)), psi
    assert np.all((phi > -PI) & (phi <= PI)), phi
    assert np.all((theta >= 0) & (theta <= PI)), theta


@FAST
@given(psi=angle, theta=theta_regular, phi=angle)
def test_euler_angles_round_trip(psi, theta, phi):
    """Property: angles (principal ranges, sin ϑ ≥ 0.0099) → matrix → the same angles (mod 2π)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", SingularityWarning)
        got = euler_zxz_from_matrix(matrix_from_euler_zxz(psi, theta, phi))
    assert_zxz_ranges(got)
    np.testing.assert_allclose(angle_diff(got, [psi, theta, phi]), 0, atol=1e-12)


@FAST
@given(q=quaternion)
@example(q=(0.0, 0.0, 8.713896921966161e-11, -1.0))  # sin ϑ = 1.7e-10 < tol, R32 < 0
def test_euler_matrix_round_trip(q):
    """Property: any rotation (from a unit quaternion) → angles → the same matrix, to 1e-12.

    Includes the singular matrices hypothesis likes (identity, half turns); those warn. In the
    band 0 < sin ϑ < tol the rule φ = 0 forces R31 = 0, so there the documented bound
    2·sin ϑ (≤ 2e-9) applies instead.
    """
    R = quaternion_matrix(q)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SingularityWarning)
        got = euler_zxz_from_matrix(R)
    assert_zxz_ranges(got)
    sin_theta = np.hypot(R[0, 2], R[1, 2])
    atol = 1e-12 + (2 * sin_theta if sin_theta < 1e-9 else 0.0)
    np.testing.assert_allclose(matrix_from_euler_zxz(*got), R, rtol=0, atol=atol)


@pytest.mark.parametrize("k", range(2, 9))
@pytest.mark.parametrize("near", [0.0, PI])
def test_euler_near_singularity_still_reproduces_matrix(k, near):
    """Property: for 1e-8 ≤ |ϑ − {0, π}| ≤ 1e-2 (outside tol) the angles reproduce R to 1e-12.

    R passes through another frame first, as in a real chain, so every entry carries absolute
    rounding ~1e-16. (The textbook φ = atan2(R31, R32) then loses ~k digits, because R31 and R32
    are ~1e-k; the module takes φ from ψ ± φ instead.)
    """
    theta = abs(near - 10.0**-k)
    R = rot_y(0.7) @ (rot_y(-0.7) @ matrix_from_euler_zxz(2.3, theta, -0.4))
    with warnings.catch_warnings():
        warnings.simplefilter("error", SingularityWarning)
        got = euler_zxz_from_matrix(R)
    assert_zxz_ranges(got)
    np.testing.assert_allclose(matrix_from_euler_zxz(*got), R, rtol=0, atol=1e-12)


@FAST
@given(psi=angle, theta=st.floats(0.1, PI - 0.1), phi=angle)
def test_euler_matches_textbook_formulas_away_from_singularity(psi, theta, phi):
    """Oracle: ψ = atan2(R13, −R23), ϑ = acos(R33), φ = atan2(R31, R32) read off ᴵA_K."""
    R = matrix_from_euler_zxz(psi, theta, phi)
    got = euler_zxz_from_matrix(R)
    textbook = [np.arctan2(R[0, 2], -R[1, 2]), np.arccos(R[2, 2]), np.arctan2(R[2, 0], R[2, 1])]
    np.testing.assert_allclose(angle_diff(got, textbook), 0, atol=1e-12)


@FAST
@given(psi=angle, theta=st.sampled_from([0.0, PI]), phi=angle)
def test_euler_at_singularity(psi, theta, phi):
    """Lecture "특이점" (+ errata entry 4: ϑ = π too). Only ψ + φ (ϑ = 0) or ψ − φ (ϑ = π) is fixed.

    Oracle: the documented rule φ = 0, ψ = the whole angle; result in range, reproduces R,
    and one SingularityWarning is emitted.
    """
    R = matrix_from_euler_zxz(psi, theta, phi)
    with pytest.warns(SingularityWarning, match=r"1 of 1 matrices singular") as record:
        got = euler_zxz_from_matrix(R)
    assert len(record) == 1
    assert_zxz_ranges(got)
    assert got[2] == 0.0
    whole = psi + phi if theta == 0.0 else psi - phi
    assert abs(angle_diff(got[0], whole)) < 1e-12
    assert abs(got[1] - theta) < 1e-12
    np.testing.assert_allclose(matrix_from_euler_zxz(*got), R, rtol=0, atol=1e-12)


def test_euler_singular_batch_warns_once_with_count():
    """One warning per call naming how many of the batch were singular; shape (..., 3)."""
    thetas = np.array([0.0, 0.5, PI, 2.0, 1.0]).reshape(5, 1)
    R = matrix_from_euler_zxz(0.3, thetas, np.array([0.2, -1.0]))  # shape (5, 2, 3, 3)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        got = euler_zxz_from_matrix(R)
    assert [w.category for w in record] == [SingularityWarning]
    assert "4 of 10 matrices singular" in str(record[0].message)
    assert got.shape == (5, 2, 3)
    np.testing.assert_allclose(matrix_from_euler_zxz(*np.moveaxis(got, -1, 0)), R, atol=1e-12)


def test_euler_within_tol_of_singularity():
    """0 < sin ϑ < tol: warns, φ = 0, and R is reproduced to within the documented 2·sin ϑ."""
    R = matrix_from_euler_zxz(1.0, 1e-12, 0.5)
    with pytest.warns(SingularityWarning):
        got = euler_zxz_from_matrix(R)
    assert got[2] == 0.0
    np.testing.assert_allclose(matrix_from_euler_zxz(*got), R, rtol=0, atol=2e-12 + 1e-15)
    # a larger tol turns a regular matrix into a "singular" one
    with pytest.warns(SingularityWarning, match="tol = 0.01"):
        euler_zxz_from_matrix(matrix_from_euler_zxz(1.0, 1e-3, 0.5), tol=1e-2)


# ---------------------------------------------------------------------------------------------
# Cardan X-Y-Z angles (errata entry 5)
# ---------------------------------------------------------------------------------------------


@FAST
@given(alpha=any_angle, beta=any_angle, gamma=any_angle)
def test_cardan_printed_product_is_passive(alpha, beta, gamma):
    """Errata entry 5. Oracle: the printed "ᴷA_I = A_z(γ) A_y(β) A_x(α)" with passive (transposed)
    lecture matrices equals matrix_from_cardan_xyzᵀ; ᴵA_K = A_x(α) A_y(β) A_z(γ) (active)."""
    A_IK = matrix_from_cardan_xyz(alpha, beta, gamma)
    passive = lecture_A_z(gamma).T @ lecture_A_y(beta).T @ lecture_A_x(alpha).T
    np.testing.assert_allclose(A_IK.T, passive, rtol=0, atol=1e-14)
    active = lecture_A_x(alpha) @ lecture_A_y(beta) @ lecture_A_z(gamma)
    np.testing.assert_allclose(A_IK, active, rtol=0, atol=1e-14)


def test_cardan_printed_product_read_actively_is_wrong():
    """Errata entry 5 pinned: read with active matrices, the printed product is neither ᴷA_I
    nor ᴵA_K."""
    alpha, beta, gamma = 0.3, 0.8, 1.1
    A_IK = matrix_from_cardan_xyz(alpha, beta, gamma)
    printed_active = lecture_A_z(gamma) @ lecture_A_y(beta) @ lecture_A_x(alpha)
    assert np.abs(printed_active - A_IK.T).max() > 0.1
    assert np.abs(printed_active - A_IK).max() > 0.1


@FAST
@given(alpha=angle, beta=angle, gamma=angle)
def test_cardan_is_intrinsic_sequence(alpha, beta, gamma):
    """Oracle: geometry (Rodrigues). α about I_x, β about the new y, γ about the new z."""
    expected = intrinsic([0, 1, 2], [alpha, beta, gamma])
    np.testing.assert_allclose(matrix_from_cardan_xyz(alpha, beta, gamma), expected, atol=1e-14)


def assert_cardan_ranges(angles):
    alpha, beta, gamma = np.moveaxis(np.asarray(angles), -1, 0)
    assert np.all((alpha > -PI) & (alpha <= PI)), alpha
    assert np.all((gamma > -PI) & (gamma <= PI)), gamma
    assert np.all((beta >= -PI / 2) & (beta <= PI / 2)), beta


@FAST
@given(alpha=angle, beta=beta_regular, gamma=angle)
def test_cardan_angles_round_trip(alpha, beta, gamma):
    """Property: angles (principal ranges, cos β ≥ 0.0099) → matrix → the same angles (mod 2π)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", SingularityWarning)
        got = cardan_xyz_from_matrix(matrix_from_cardan_xyz(alpha, beta, gamma))
    assert_cardan_ranges(got)
    np.testing.assert_allclose(angle_diff(got, [alpha, beta, gamma]), 0, atol=1e-12)


@FAST
@given(q=quaternion)
@example(q=(1.0, 1e-10, 1.0, 0.0))  # cos β ≈ 1e-10 < tol
def test_cardan_matrix_round_trip(q):
    """Property: any rotation (from a unit quaternion) → angles → the same matrix, to 1e-12
    (in the band 0 < cos β < tol: the documented bound 2·cos β, as for Z-X-Z)."""
    R = quaternion_matrix(q)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SingularityWarning)
        got = cardan_xyz_from_matrix(R)
    assert_cardan_ranges(got)
    cos_beta = np.hypot(R[0, 0], R[0, 1])
    atol = 1e-12 + (2 * cos_beta if cos_beta < 1e-9 else 0.0)
    np.testing.assert_allclose(matrix_from_cardan_xyz(*got), R, rtol=0, atol=atol)


@pytest.mark.parametrize("k", range(2, 9))
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_cardan_near_singularity_still_reproduces_matrix(k, sign):
    """Property: for 1e-8 ≤ |β ∓ π/2| ≤ 1e-2 (outside tol) the angles reproduce R to 1e-12,
    with absolute rounding in every entry of R (as for Z-X-Z)."""
    beta = sign * (PI / 2 - 10.0**-k)
    R = rot_z(0.7) @ (rot_z(-0.7) @ matrix_from_cardan_xyz(-2.3, beta, 0.4))
    with warnings.catch_warnings():
        warnings.simplefilter("error", SingularityWarning)
        got = cardan_xyz_from_matrix(R)
    assert_cardan_ranges(got)
    np.testing.assert_allclose(matrix_from_cardan_xyz(*got), R, rtol=0, atol=1e-12)


@FAST
@given(alpha=angle, beta=st.floats(-PI / 2 + 0.1, PI / 2 - 0.1), gamma=angle)
def test_cardan_matches_textbook_formulas_away_from_singularity(alpha, beta, gamma):
    """Oracle: α = atan2(−R23, R33), β = asin(R13), γ = atan2(−R12, R11) read off ᴵA_K."""
    R = matrix_from_cardan_xyz(alpha, beta, gamma)
    got = cardan_xyz_from_matrix(R)
    textbook = [np.arctan2(-R[1, 2], R[2, 2]), np.arcsin(R[0, 2]), np.arctan2(-R[0, 1], R[0, 0])]
    np.testing.assert_allclose(angle_diff(got, textbook), 0, atol=1e-12)


@FAST
@given(alpha=angle, beta=st.sampled_from([PI / 2, -PI / 2]), gamma=angle)
def test_cardan_at_singularity(alpha, beta, gamma):
    """Errata entry 5: at β = ±π/2 only α + γ (β = π/2) or α − γ (β = −π/2) is fixed.

    Oracle: the documented rule γ = 0, α = the whole angle; in range, reproduces R, warns once.
    """
    R = matrix_from_cardan_xyz(alpha, beta, gamma)
    with pytest.warns(SingularityWarning, match=r"1 of 1 matrices singular") as record:
        got = cardan_xyz_from_matrix(R)
    assert len(record) == 1
    assert_cardan_ranges(got)
    assert got[2] == 0.0
    whole = alpha + gamma if beta > 0 else alpha - gamma
    assert abs(angle_diff(got[0], whole)) < 1e-12
    assert abs(got[1] - beta) < 1e-12
    np.testing.assert_allclose(matrix_from_cardan_xyz(*got), R, rtol=0, atol=1e-12)


def test_cardan_singular_batch_warns_once_with_count():
    """One warning per call naming the number of singular matrices; shape (..., 3)."""
    R = matrix_from_cardan_xyz(0.3, np.array([PI / 2, 0.1, -PI / 2]), -0.8)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        got = cardan_xyz_from_matrix(R)
    assert [w.category for w in record] == [SingularityWarning]
    assert "2 of 3 matrices singular" in str(record[0].message)
    assert got.shape == (3, 3)
    np.testing.assert_allclose(matrix_from_cardan_xyz(*got.T), R, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# Euler-rate map (errata entry 4)
# ---------------------------------------------------------------------------------------------


@FAST
@given(psi=angle, theta=theta_regular, phi=angle, omega=vec3)
def test_euler_rates_are_the_lecture_matrix_reordered(psi, theta, phi, omega):
    """Errata entry 4. Oracle: the lecture's printed rate matrix (rows φ̇, ϑ̇, ψ̇), copied literally.

    euler_zxz_rate_matrix is that matrix; euler_zxz_rates returns its product with ω_K reversed
    into the angle order (ψ̇, ϑ̇, φ̇).
    """
    angles = [psi, theta, phi]
    L = lecture_rate_matrix(theta, phi)
    scale = 1 / np.sin(theta)
    np.testing.assert_allclose(euler_zxz_rate_matrix(angles), L, rtol=0, atol=1e-14 * scale)
    phi_dot, theta_dot, psi_dot = L @ omega
    np.testing.assert_allclose(
        euler_zxz_rates(angles, omega), [psi_dot, theta_dot, phi_dot], rtol=0,
        atol=1e-14 * scale,
    )


def test_euler_rates_order_is_pinned():
    """Errata entry 4 pinned: the first rate returned is ψ̇ = (sφ ω_x + cφ ω_y)/sϑ, not the lecture's
    first row φ̇ (for this generic case they differ)."""
    angles, omega = [0.2, 0.9, 0.4], np.array([0.3, -0.5, 0.8])
    L = lecture_rate_matrix(0.9, 0.4)
    rates = euler_zxz_rates(angles, omega)
    assert abs(rates[0] - (L @ omega)[0]) > 0.1
    psi_dot = (np.sin(0.4) * omega[0] + np.cos(0.4) * omega[1]) / np.sin(0.9)
    assert abs(rates[0] - psi_dot) < 1e-15


@FAST
@given(psi=any_angle, theta=any_angle, phi=any_angle, rates=vec3)
def test_omega_from_euler_rates_matches_finite_difference(psi, theta, phi, rates):
    """Oracle: central difference. ω_K = vee(Rᵀ Ṙ) along angles + t·rates, h = 1e-6.

    Error budget: truncation ~h²|rates|³ ≈ 1e-11, rounding ~ε/h ≈ 1e-10, so atol = 1e-8.
    Defined everywhere, including ϑ = 0 and π.
    """
    angles = np.array([psi, theta, phi])
    omega_body, _ = body_omega_fd(matrix_from_euler_zxz, angles, rates)
    np.testing.assert_allclose(
        omega_from_euler_zxz_rates(angles, rates), omega_body, rtol=0, atol=1e-8
    )


@FAST
@given(psi=angle, theta=st.floats(0.1, PI - 0.1), phi=angle, rates=vec3)
def test_euler_rates_recover_finite_difference_rates(psi, theta, phi, rates):
    """Oracle: central difference (h = 1e-6, as above). The lecture's map applied to the body ω
    of a known motion gives back its rates; atol 1e-7 allows for the 1/sin ϑ ≤ 10 gain."""
    angles = np.array([psi, theta, phi])
    omega_body, _ = body_omega_fd(matrix_from_euler_zxz, angles, rates)
    np.testing.assert_allclose(euler_zxz_rates(angles, omega_body), rates, rtol=0, atol=1e-7)


def test_euler_rates_take_body_not_world_omega():
    """Errata entry 4 pinned: with the world-frame ω (vee(Ṙ Rᵀ)) the lecture's map gives wrong
    rates."""
    angles, rates = np.array([0.7, 1.1, -0.4]), np.array([0.5, -0.3, 0.9])
    omega_body, omega_world = body_omega_fd(matrix_from_euler_zxz, angles, rates)
    np.testing.assert_allclose(euler_zxz_rates(angles, omega_body), rates, atol=1e-8)
    assert np.abs(euler_zxz_rates(angles, omega_world) - rates).max() > 0.1


@FAST
@given(psi=any_angle, theta=theta_any_regular, phi=any_angle, rates=vec3, omega=vec3)
def test_euler_rate_maps_are_inverse(psi, theta, phi, rates, omega):
    """Property: euler_zxz_rates ∘ omega_from_euler_zxz_rates = id and vice versa
    (|sin ϑ| ≥ 0.0998; ϑ of either sign, any branch)."""
    angles = [psi, theta, phi]
    back = euler_zxz_rates(angles, omega_from_euler_zxz_rates(angles, rates))
    np.testing.assert_allclose(back, rates, rtol=0, atol=1e-12)
    back = omega_from_euler_zxz_rates(angles, euler_zxz_rates(angles, omega))
    np.testing.assert_allclose(back, omega, rtol=0, atol=1e-12)


@pytest.mark.parametrize(("near", "sign"), [(0.0, -1.0), (PI, 1.0)])
def test_euler_rates_grow_like_one_over_sin_theta(near, sign):
    """Lecture: "ϑ → 0 이면 ... 무한대로 발산". Oracle: the closed form ψ̇ sϑ = sφ ω_x + cφ ω_y.

    For fixed ω, sin ϑ · (ψ̇, ϑ̇, φ̇) → (a, 0, ∓a), a = sφ ω_x + cφ ω_y, as ϑ → 0 (−) or π (+),
    with error ≤ 2 sin ϑ |ω|; the rates themselves are not clamped.
    """
    psi, phi, omega = 0.4, 0.9, np.array([0.3, -0.7, 0.5])
    a = np.sin(phi) * omega[0] + np.cos(phi) * omega[1]
    limit = np.array([a, 0.0, sign * a])
    for k in range(1, 9):
        theta = abs(near - 10.0**-k)
        s = np.sin(theta)
        rates = euler_zxz_rates([psi, theta, phi], omega)
        np.testing.assert_allclose(s * rates, limit, rtol=0, atol=2 * s * np.linalg.norm(omega))
    assert abs(rates[0]) == pytest.approx(abs(a) / s, rel=1e-9)  # ~1e8 rad/s at sin ϑ = 1e-8
    assert abs(rates[0]) > 1e7


@pytest.mark.parametrize("theta_min", [0.1, 0.01, 0.001])
def test_errata_entry_10_euler_rates_diverge_while_omega_stays_constant(theta_min):
    """Errata entry 10: near ϑ = 0 the *Euler-angle* rates diverge, not the angular velocity.

    Oracle: central differences of the closed-form motion ᴵA_K(t) = A_y(ϑ_min) A_x(t), which
    turns about the body x axis at 1 rad/s and passes ϑ_min from I_z at t = 0. Its body ω
    (vee(Rᵀ Ṙ)) is (1, 0, 0) at every t, so the angular acceleration is 0; the angles read off
    R(t) change at the rates euler_zxz_rates gives, whose |ψ̇| peaks at exactly 1/sin ϑ_min.
    """
    t = np.linspace(-1.0, 1.0, 2001)
    A = lecture_A_y(theta_min)

    def motion(dt):
        return np.array([A @ lecture_A_x(tk + dt) for tk in t])

    # ω changes on no time scale: h = 1e-5 s, truncation ~h²/6, rounding ~ε/h, so atol 1e-9
    R, h = motion(0.0), 1e-5
    omega = np.array([vee(Rk.T @ (Rp - Rm) / (2 * h))
                      for Rk, Rp, Rm in zip(R, motion(h), motion(-h), strict=True)])
    np.testing.assert_allclose(omega, np.broadcast_to([1.0, 0.0, 0.0], omega.shape), atol=1e-9)

    # ψ̇ changes on the time scale ϑ_min: h = ϑ_min/100, relative truncation ~(h/ϑ_min)²/6
    h = theta_min / 100
    R_plus, R_minus = motion(h), motion(-h)
    angles = euler_zxz_from_matrix(R)
    rates = euler_zxz_rates(angles, [1.0, 0.0, 0.0])
    fd = angle_diff(euler_zxz_from_matrix(R_plus), euler_zxz_from_matrix(R_minus)) / (2 * h)
    peak = np.abs(rates[:, 0]).max()
    np.testing.assert_allclose(fd, rates, rtol=0, atol=1e-3 * peak)
    assert abs(angles[:, 1].min() - theta_min) < 1e-12
    assert peak * np.sin(theta_min) == pytest.approx(1.0, abs=1e-9)
    lecture = np.array([lecture_rate_matrix(a[1], a[2]) @ [1.0, 0.0, 0.0] for a in angles])
    np.testing.assert_allclose(rates, lecture[:, ::-1], rtol=0, atol=1e-12 * peak)


def test_euler_rates_singular_message():
    """Lecture singularity at ϑ = 0, exact message from the docs."""
    msg = (r"^euler_zxz_rates: ϑ \(theta\) = 0\.0 rad is singular \(\|sin ϑ\| = 0 < tol = 1e-09\): "
           r"the first and third axes are aligned$")
    with pytest.raises(SingularityError, match=msg):
        euler_zxz_rates([0.3, 0.0, 0.2], [1.0, 2.0, 3.0])


@pytest.mark.parametrize("theta", [0.0, PI, -PI, 2 * PI, 1e-10, PI - 1e-10])
def test_euler_rates_singular_at_zero_and_pi(theta):
    """Errata entry 4: singular wherever sin ϑ = 0 (ϑ = 0 and ϑ = π); SingularityError is a
    ValueError and names theta and its value."""
    with pytest.raises(SingularityError, match=rf"ϑ \(theta\) = {theta!r} rad is singular"):
        euler_zxz_rates([0.3, theta, 0.2], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"theta"):
        euler_zxz_rate_matrix([0.3, theta, 0.2])
    assert issubclass(SingularityError, ValueError)
    assert issubclass(SingularityWarning, UserWarning)


def test_euler_rates_singular_in_batch_and_tol():
    """Batch message gives the index and count; tol moves the threshold."""
    angles = np.array([[0.1, 1.0, 0.2], [0.1, PI, 0.2], [0.1, 0.0, 0.2]])
    with pytest.raises(SingularityError, match=r"batch index \(1,\); 2 of 3 singular"):
        euler_zxz_rates(angles, [1.0, 0.0, 0.0])
    euler_zxz_rates([0.0, 1e-6, 0.0], [1.0, 0.0, 0.0])  # 1e-6 > default tol
    with pytest.raises(SingularityError, match=r"tol = 1e-05"):
        euler_zxz_rates([0.0, 1e-6, 0.0], [1.0, 0.0, 0.0], tol=1e-5)


@pytest.mark.parametrize("theta", [0.0, PI])
def test_omega_from_euler_rates_at_singularity(theta):
    """Oracle: at ϑ = 0 both I_z and K_z are the body z axis, so ω_K = (ϑ̇ cφ, −ϑ̇ sφ, ψ̇ + φ̇);
    at ϑ = π, I_z = −K_z, so ω_z = φ̇ − ψ̇."""
    phi, (psi_dot, theta_dot, phi_dot) = 0.6, (0.7, -0.2, 0.3)
    omega = omega_from_euler_zxz_rates([1.0, theta, phi], [psi_dot, theta_dot, phi_dot])
    z = psi_dot + phi_dot if theta == 0.0 else phi_dot - psi_dot
    expected = [theta_dot * np.cos(phi), -theta_dot * np.sin(phi), z]
    np.testing.assert_allclose(omega, expected, rtol=0, atol=1e-15)


def test_rates_broadcast_shapes():
    """Property: angles (4, 1, 3) and ω (5, 3) broadcast to (4, 5, 3); each entry equals the
    scalar call."""
    rng = np.random.default_rng(7)
    angles = rng.uniform(0.2, 1.3, size=(4, 1, 3))
    omega = rng.uniform(-1, 1, size=(5, 3))
    for fn in (euler_zxz_rates, omega_from_euler_zxz_rates, cardan_xyz_rates,
               omega_from_cardan_xyz_rates):
        out = fn(angles, omega)
        assert out.shape == (4, 5, 3)
        for i, j in np.ndindex(4, 5):
            np.testing.assert_allclose(out[i, j], fn(angles[i, 0], omega[j]), atol=1e-15)
    assert euler_zxz_rate_matrix(angles).shape == (4, 1, 3, 3)
    assert cardan_xyz_rate_matrix(angles).shape == (4, 1, 3, 3)


# ---------------------------------------------------------------------------------------------
# Cardan rate map (derived; not in the lecture)
# ---------------------------------------------------------------------------------------------


@FAST
@given(alpha=any_angle, beta=any_angle, gamma=any_angle, rates=vec3)
def test_omega_from_cardan_rates_matches_finite_difference(alpha, beta, gamma, rates):
    """Oracle: central difference, ω_K = vee(Rᵀ Ṙ), h = 1e-6, atol 1e-8 (budget as for Z-X-Z)."""
    angles = np.array([alpha, beta, gamma])
    omega_body, _ = body_omega_fd(matrix_from_cardan_xyz, angles, rates)
    np.testing.assert_allclose(
        omega_from_cardan_xyz_rates(angles, rates), omega_body, rtol=0, atol=1e-8
    )


@FAST
@given(alpha=angle, beta=st.floats(-PI / 2 + 0.1, PI / 2 - 0.1), gamma=angle, rates=vec3)
def test_cardan_rates_recover_finite_difference_rates(alpha, beta, gamma, rates):
    """Oracle: central difference (h = 1e-6); atol 1e-7 allows for the 1/cos β ≤ 10 gain."""
    angles = np.array([alpha, beta, gamma])
    omega_body, _ = body_omega_fd(matrix_from_cardan_xyz, angles, rates)
    np.testing.assert_allclose(cardan_xyz_rates(angles, omega_body), rates, rtol=0, atol=1e-7)


@FAST
@given(alpha=any_angle, beta=beta_any_regular, gamma=any_angle, rates=vec3, omega=vec3)
def test_cardan_rate_maps_are_inverse(alpha, beta, gamma, rates, omega):
    """Property: cardan_xyz_rates and omega_from_cardan_xyz_rates are inverse (|cos β| ≥ 0.0998,
    β on any branch);
    cardan_xyz_rate_matrix is the matrix of cardan_xyz_rates."""
    angles = [alpha, beta, gamma]
    back = cardan_xyz_rates(angles, omega_from_cardan_xyz_rates(angles, rates))
    np.testing.assert_allclose(back, rates, rtol=0, atol=1e-12)
    back = omega_from_cardan_xyz_rates(angles, cardan_xyz_rates(angles, omega))
    np.testing.assert_allclose(back, omega, rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        cardan_xyz_rate_matrix(angles) @ omega, cardan_xyz_rates(angles, omega), atol=1e-13
    )


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_cardan_rates_grow_like_one_over_cos_beta(sign):
    """Oracle: closed form α̇ cβ = cγ ω_x − sγ ω_y =: b. As β → ±π/2, cos β · (α̇, β̇, γ̇) → (b, 0, ∓b)
    with error ≤ 2 cos β |ω|; no clamping."""
    alpha, gamma, omega = 0.4, 0.9, np.array([0.3, -0.7, 0.5])
    b = np.cos(gamma) * omega[0] - np.sin(gamma) * omega[1]
    limit = np.array([b, 0.0, -sign * b])
    for k in range(1, 9):
        beta = sign * (PI / 2 - 10.0**-k)
        c = np.cos(beta)
        rates = cardan_xyz_rates([alpha, beta, gamma], omega)
        np.testing.assert_allclose(c * rates, limit, rtol=0, atol=2 * c * np.linalg.norm(omega))
    assert abs(rates[0]) > 1e7


@pytest.mark.parametrize("beta", [PI / 2, -PI / 2, 3 * PI / 2, PI / 2 + 1e-10])
def test_cardan_rates_singular_at_plus_minus_half_pi(beta):
    """Errata entry 5: singular at cos β = 0; SingularityError (a ValueError) names beta and its
    value."""
    with pytest.raises(SingularityError, match=rf"^cardan_xyz_rates: β \(beta\) = {beta!r} rad"):
        cardan_xyz_rates([0.3, beta, 0.2], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"β \(beta\).*\|cos β\| = .* < tol = 1e-09"):
        cardan_xyz_rate_matrix([0.3, beta, 0.2])
    # ω is defined at the singularity: there I_x and K_z are (anti)parallel
    omega = omega_from_cardan_xyz_rates([0.3, beta, 0.2], [1.0, 0.0, 0.5])
    assert np.all(np.isfinite(omega))


# ---------------------------------------------------------------------------------------------
# Singularity distances
# ---------------------------------------------------------------------------------------------


def test_singularity_distances():
    """Oracle: definitions |sin ϑ| and |cos β|: 0 at the singularity, 1 farthest; batched."""
    assert euler_zxz_singularity_distance([0.3, 0.0, 1.0]) == 0.0
    assert euler_zxz_singularity_distance([0.3, PI, 1.0]) < 1e-15
    assert euler_zxz_singularity_distance([0.3, PI / 2, 1.0]) == 1.0
    assert cardan_xyz_singularity_distance([0.3, PI / 2, 1.0]) < 1e-15
    assert cardan_xyz_singularity_distance([0.3, -PI / 2, 1.0]) < 1e-15
    assert cardan_xyz_singularity_distance([0.3, 0.0, 1.0]) == 1.0
    angles = np.random.default_rng(3).uniform(-4, 4, size=(4, 2, 3))
    d = euler_zxz_singularity_distance(angles)
    assert d.shape == (4, 2)
    np.testing.assert_array_equal(d, np.abs(np.sin(angles[..., 1])))
    np.testing.assert_array_equal(
        cardan_xyz_singularity_distance(angles), np.abs(np.cos(angles[..., 1]))
    )


def test_singularity_distance_matches_rate_error():
    """Property: the rate maps raise exactly when the distance is below tol."""
    for theta in [0.0, 1e-10, 1e-8, 0.5, PI - 1e-10]:
        angles = [0.0, theta, 0.0]
        singular = euler_zxz_singularity_distance(angles) < 1e-9
        try:
            euler_zxz_rates(angles, [1.0, 0.0, 0.0])
            raised = False
        except SingularityError:
            raised = True
        assert raised == singular


# ---------------------------------------------------------------------------------------------
# Bad input: ValueError naming the argument, expected vs got
# ---------------------------------------------------------------------------------------------

GOOD = [0.1, 0.5, 0.2]

BAD_CALLS = [
    (rot_x, (np.nan,), r"^alpha must be finite; got a value of nan"),
    (rot_y, (np.inf,), r"^beta must be finite; got a value of inf"),
    (rot_z, ("x",), r"^gamma must be numeric"),
    (rot_z, ([1.0, -np.inf],), r"^gamma must be finite; got a value of -inf \(shape \(2,\)\)"),
    (matrix_from_euler_zxz, (np.inf, 0, 0), r"^psi must be finite"),
    (matrix_from_euler_zxz, (0, np.nan, 0), r"^theta must be finite"),
    (matrix_from_euler_zxz, (0, 0, None), r"^phi must be (numeric|finite)"),
    (matrix_from_euler_zxz, (np.zeros(2), np.zeros(3), 0),
     r"cannot be broadcast together; got shapes psi \(2,\), theta \(3,\), phi \(\)"),
    (matrix_from_cardan_xyz, (np.nan, 0, 0), r"^alpha must be finite"),
    (matrix_from_cardan_xyz, (0, 0, "g"), r"^gamma must be numeric"),
    (euler_zxz_from_matrix, (2 * np.eye(3),), r"^R is not orthonormal"),
    (euler_zxz_from_matrix, (np.diag([-1.0, 1, 1]),), r"^R has det −1"),
    (euler_zxz_from_matrix, (np.eye(4),),
     r"^R must have shape \(\.\.\., 3, 3\); got shape \(4, 4\)"),
    (cardan_xyz_from_matrix, (np.full((3, 3), np.inf),), r"^R must be finite"),
    (cardan_xyz_from_matrix, (np.eye(3)[:2],), r"got shape \(2, 3\)"),
    (euler_zxz_from_matrix, (np.eye(3), -1.0), r"^tol must be a non-negative scalar"),
    (euler_zxz_rates, ([0.1, np.nan, 0.2], [1, 2, 3]), r"^angles must be finite"),
    (euler_zxz_rates, (GOOD, [1, 2]),
     r"^omega_body must have shape \(\.\.\., 3\); got shape \(2,\)"),
    (euler_zxz_rates, (np.zeros((2, 3)) + GOOD, np.zeros((3, 3))),
     r"cannot be broadcast together; got shapes angles \(2, 3\), omega_body \(3, 3\)"),
    (euler_zxz_rate_matrix, ([0.1, 0.2],), r"^angles must have shape \(\.\.\., 3\)"),
    (omega_from_euler_zxz_rates, (GOOD, [[1, 2, 3, 4]]),
     r"^rates must have shape \(\.\.\., 3\); got shape \(1, 4\)"),
    (omega_from_euler_zxz_rates, (GOOD, [np.inf, 0, 0]), r"^rates must be finite"),
    (cardan_xyz_rates, (5.0, [1, 2, 3]), r"^angles must have shape \(\.\.\., 3\); got shape \(\)"),
    (cardan_xyz_rates, (GOOD, ["a", "b", "c"]), r"^omega_body must be numeric"),
    (cardan_xyz_rate_matrix, ([0.1, 0.2, np.nan],), r"^angles must be finite"),
    (omega_from_cardan_xyz_rates, (np.zeros(4), [1, 2, 3]), r"^angles must have shape"),
    (euler_zxz_singularity_distance, ([1.0, 2.0],), r"^angles must have shape"),
    (cardan_xyz_singularity_distance, ([np.nan] * 3,), r"^angles must be finite"),
    (check_rotation_matrix, (np.eye(3), "R", np.nan), r"^tol must be finite"),
]


@pytest.mark.parametrize(("fn", "args", "match"), BAD_CALLS,
                         ids=[f"{c[0].__name__}-{i}" for i, c in enumerate(BAD_CALLS)])
def test_bad_input_raises_value_error(fn, args, match):
    """Oracle: the documented contract, ValueError naming the argument with expected vs got."""
    with pytest.raises(ValueError, match=match):
        fn(*args)


def test_float32_rotations_convert_to_angles():
    """Property: a float32 rotation is orthonormal only to ~1e-7; the inverse maps accept it
    (the tolerance follows the input's precision) and still reject a scaled matrix."""
    A = matrix_from_euler_zxz(0.3, 0.2, 0.1).astype(np.float32)
    np.testing.assert_allclose(euler_zxz_from_matrix(A), [0.3, 0.2, 0.1], atol=1e-6)
    B = matrix_from_cardan_xyz(0.3, 0.2, 0.1).astype(np.float32)
    np.testing.assert_allclose(cardan_xyz_from_matrix(B), [0.3, 0.2, 0.1], atol=1e-6)
    with pytest.raises(ValueError, match="not orthonormal"):
        euler_zxz_from_matrix(matrix_from_euler_zxz(0.3, 0.2, 0.1) * 1.00001)


@pytest.mark.parametrize("bad", ["1.5", None, {"a": 1}, 1 + 2j, ["0.1", "0.2"]])
def test_non_numbers_are_refused_by_name(bad):
    """Strings, None, dicts and complex numbers are not angles (numpy would coerce some)."""
    with pytest.raises(ValueError, match=r"^alpha must be numeric"):
        rot_x(bad)
