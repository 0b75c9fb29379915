"""The gallery's DH tables against the lecture's closed forms and the published numbers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from lab import robots
from lab.dh import Chain, DHRow

angle = st.floats(-math.pi, math.pi, allow_nan=False)
length = st.floats(0.05, 2.0, allow_nan=False)


def lecture_D_03(q1, q2, q3, l):
    """⁰D_3 of the lecture's case study, written out as printed (errata entry 8: one 4×4 matrix)."""
    c1, s1, c2, s2 = math.cos(q1), math.sin(q1), math.cos(q2), math.sin(q2)
    c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
    return np.array([
        [c1 * c23, -c1 * s23, -s1, l * c1 * c2],
        [s1 * c23, -s1 * s23, c1, l * s1 * c2],
        [-s23, -c23, 0.0, -l * s2],
        [0.0, 0.0, 0.0, 1.0],
    ])


@given(angle, angle, angle, length)
def test_rrr_D_03_is_the_lecture_closed_form(q1, q2, q3, l):
    """Oracle: the lecture's printed ⁰D_3 = ⁰D_1 ¹D_2 ²D_3 of the RRR."""
    D_03 = robots.rrr(l=l).frames([q1, q2, q3])[3]
    np.testing.assert_allclose(D_03, lecture_D_03(q1, q2, q3, l), rtol=0, atol=1e-14)


@given(angle, angle, angle, angle, length)
def test_rrr_r_03_does_not_depend_on_q3(q1, q2, q3, q3_other, l):
    """Oracle: the lecture's ⁰r_03 = [l c1 c2, l s1 c2, −l s2]ᵀ, which has no q3 (errata
    entry 9)."""
    chain = robots.rrr(l=l)
    r_03 = chain.frames([q1, q2, q3])[3, :3, 3]
    expected = [l * math.cos(q1) * math.cos(q2), l * math.sin(q1) * math.cos(q2),
                -l * math.sin(q2)]
    np.testing.assert_allclose(r_03, expected, rtol=0, atol=1e-14)
    np.testing.assert_allclose(chain.frames([q1, q2, q3_other])[3, :3, 3], r_03, atol=1e-14)


@given(angle, angle, angle, length, length)
def test_rrr_tool_point_shows_q3(q1, q2, q3, l, l3):
    """Oracle: ⁰Z_P = ⁰D_3 ³Z_P with ³r_3P = (l_3, 0, 0), from the lecture's closed form."""
    D_0P = robots.rrr(l=l, l3=l3).fk([q1, q2, q3])
    r_0P = lecture_D_03(q1, q2, q3, l) @ np.array([l3, 0.0, 0.0, 1.0])
    np.testing.assert_allclose(D_0P[:, 3], r_0P, rtol=0, atol=1e-14)


def test_rrr_tool_point_moves_with_q3():
    """Property (errata entry 9): P moves when only q3 changes, by a chord of radius l3."""
    chain = robots.rrr(l=0.4, l3=0.3)
    a = chain.fk([0.2, -0.3, 0.0])[:3, 3]
    b = chain.fk([0.2, -0.3, math.pi / 2])[:3, 3]
    assert np.linalg.norm(a - b) == pytest.approx(0.3 * math.sqrt(2), abs=1e-14)


def test_rrr_base_coincides_with_B1_at_q1_zero():
    """Oracle: the lecture's rule "B_0 coincides with B_1 at q_1 = 0"."""
    frames = robots.rrr().frames([0.0, 0.7, -0.2])
    np.testing.assert_array_equal(frames[1], frames[0])


def test_rrr_table_is_the_lecture_table():
    """Oracle: the lecture's DH table (α_0, a_0, d_1) = (0, 0, 0); (−π/2, 0, 0); (0, l, 0)."""
    rows = robots.rrr(l=0.7).rows
    assert [(r.alpha, r.a, r.d, r.theta) for r in rows] == [
        (0.0, 0.0, 0.0, 0.0), (-math.pi / 2, 0.0, 0.0, 0.0), (0.0, 0.7, 0.0, 0.0)]
    assert all(r.joint == "revolute" for r in rows)
    assert robots.rrr().convention == "modified"


def test_errata_entry_6_joint_i_turns_about_z_i(rrr_xml_path):
    """Errata entry 6. Oracle: MuJoCo's joint axes of models/rrr.xml (xaxis, xanchor), at 50
    random configurations.

    With the lecture's table (modified DH) joint i turns about z_i of B_i, through its origin;
    the lecture's step 1 numbering, z_{i-1} = joint i's axis, holds for the same robot's
    standard table (to_standard) and fails for the lecture's own table (z_1 is not joint 2's
    axis). Both tables give the same tool pose.
    """
    from lab.sim import Sim

    sim = Sim(rrr_xml_path)
    modified = robots.rrr()
    standard = modified.to_standard()
    for q in np.random.default_rng(6).uniform(-math.pi, math.pi, size=(50, 3)):
        sim.set_q(q)
        axes, anchors = sim.data.xaxis.copy(), sim.data.xanchor.copy()
        F_mod, F_std = modified.frames(q), standard.frames(q)
        for i in (1, 2, 3):
            np.testing.assert_allclose(F_mod[i, :3, 2], axes[i - 1], atol=1e-12)
            np.testing.assert_allclose(F_std[i - 1, :3, 2], axes[i - 1], atol=1e-12)
            off_axis = np.cross(F_mod[i, :3, 3] - anchors[i - 1], axes[i - 1])
            np.testing.assert_allclose(off_axis, 0.0, atol=1e-12)  # O_i on joint i's line
        assert np.abs(F_mod[1, :3, 2] - axes[1]).max() > 0.5
        np.testing.assert_allclose(modified.fk(q), standard.fk(q), atol=1e-12)


@pytest.mark.parametrize("kwargs, name", [({"l": math.nan}, "l"), ({"l3": math.inf}, "l3"),
                                          ({"l": "long"}, "l")])
def test_rrr_rejects_bad_lengths(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name} must be a finite length"):
        robots.rrr(**kwargs)


def test_panda_table_is_the_published_one():
    """Oracle: the Franka documentation's modified DH table, numbers copied from it."""
    h = math.pi / 2
    published = [  # (a_{i-1}, d_i, α_{i-1})
        (0.0, 0.333, 0.0), (0.0, 0.0, -h), (0.0, 0.316, h), (0.0825, 0.0, h),
        (-0.0825, 0.384, -h), (0.0, 0.0, h), (0.088, 0.0, h)]
    chain = robots.panda()
    assert [(r.a, r.d, r.alpha) for r in chain.rows] == published
    np.testing.assert_array_equal(chain.tool[:3, 3], [0.0, 0.0, 0.107])


def test_panda_home_pose_flange_height():
    """Oracle: at q = 0 the Panda's flange is at x = 0.088, z = 0.333 + 0.316 + 0.384 − 0.107.

    Summing the table by hand: the vertical offsets stack up along the base z axis, and the
    last two α = π/2 turns point the flange down (z axis −z_0).
    """
    D = robots.panda().fk(np.zeros(7))
    np.testing.assert_allclose(D[:3, 3], [0.088, 0.0, 0.333 + 0.316 + 0.384 - 0.107], atol=1e-14)
    np.testing.assert_allclose(D[:3, 2], [0.0, 0.0, -1.0], atol=1e-14)


# ---------------------------------------------------------------------------------------------
# The gallery: published tables, closed forms, the generated models, the command line
# ---------------------------------------------------------------------------------------------

GALLERY_NAMES = ["rrr", "planar_rr", "planar_rrr", "scara", "stanford", "puma560", "panda"]
DEG = math.pi / 180
H = math.pi / 2


def test_gallery_names_and_lookup():
    """Oracle: the list of names the gallery promises; robot() builds a fresh chain of each."""
    assert list(robots.GALLERY) == GALLERY_NAMES
    for name in GALLERY_NAMES:
        chain = robots.robot(name)
        assert isinstance(chain, Chain)
        assert chain is not robots.robot(name)
        assert robots.model_path(name) == robots.MODELS_DIR / f"{name}.xml"
    assert robots.GALLERY["stanford"] is robots.stanford_arm


@pytest.mark.parametrize("bad", ["nope", "", "RRR", None, 3])
def test_unknown_robot_lists_the_valid_names(bad):
    """Oracle: the documented message, naming every valid robot."""
    with pytest.raises(ValueError) as info:
        robots.robot(bad)
    assert str(info.value) == (f"unknown robot {bad!r}; valid names: rrr, planar_rr, "
                               "planar_rrr, scara, stanford, puma560, panda")
    with pytest.raises(ValueError, match="unknown robot"):
        robots.model_path(bad)


def std_rows(chain):
    return [(r.theta, r.d, r.a, r.alpha, r.joint) for r in chain.rows]


def test_planar_rr_table_is_spongs_planar_elbow():
    """Oracle: Spong, Hutchinson, Vidyasagar, planar elbow manipulator, standard DH
    (a_i, α_i, d_i, θ_i) = (a_1, 0, 0, θ_1*), (a_2, 0, 0, θ_2*); illustrative a_1 = 0.5,
    a_2 = 0.4 m by default."""
    chain = robots.planar_rr()
    assert chain.convention == "standard" and chain.tool is None and chain.base is None
    assert std_rows(chain) == [(0.0, 0.0, 0.5, 0.0, "revolute"), (0.0, 0.0, 0.4, 0.0, "revolute")]
    assert std_rows(robots.planar_rr(l1=1.0, l2=2.0)) == [(0.0, 0.0, 1.0, 0.0, "revolute"),
                                                          (0.0, 0.0, 2.0, 0.0, "revolute")]


def test_planar_rrr_table_is_craigs_example_3_3():
    """Oracle: Craig, Example 3.3, modified DH (α_{i-1}, a_{i-1}, d_i, θ_i) = (0, 0, 0, θ_1),
    (0, L_1, 0, θ_2), (0, L_2, 0, θ_3); the end point at (l_3, 0, 0) in B_3 is the tool."""
    chain = robots.planar_rrr(l1=0.7, l2=0.6, l3=0.1)
    assert chain.convention == "modified"
    assert [(r.alpha, r.a, r.d, r.theta) for r in chain.rows] == [
        (0.0, 0.0, 0.0, 0.0), (0.0, 0.7, 0.0, 0.0), (0.0, 0.6, 0.0, 0.0)]
    np.testing.assert_array_equal(chain.tool[:3, 3], [0.1, 0.0, 0.0])
    np.testing.assert_array_equal(chain.tool[:3, :3], np.eye(3))
    assert [r.a for r in robots.planar_rrr().rows] == [0.0, 0.5, 0.4]


def test_scara_table_is_spongs_with_cobra600_numbers():
    """Oracle: Spong et al.'s SCARA table (a_1, 0, 0, θ_1*), (a_2, 180°, 0, θ_2*),
    (0, 0, d_3*, 0), (0, 0, d_4, θ_4*), with the numbers of Corke's Cobra600 model:
    RevoluteDH(d=0.387, a=0.325, qlim=±50°), RevoluteDH(a=0.275, alpha=π, qlim=±88°),
    PrismaticDH(qlim=[0, 0.210]), RevoluteDH()."""
    chain = robots.scara()
    assert chain.convention == "standard" and chain.tool is None
    assert std_rows(chain) == [
        (0.0, 0.387, 0.325, 0.0, "revolute"), (0.0, 0.0, 0.275, math.pi, "revolute"),
        (0.0, 0.0, 0.0, 0.0, "prismatic"), (0.0, 0.0, 0.0, 0.0, "revolute")]
    limits = [r.qlim for r in chain.rows]
    assert limits[0] == pytest.approx((-50 * DEG, 50 * DEG), abs=1e-15)
    assert limits[1] == pytest.approx((-88 * DEG, 88 * DEG), abs=1e-15)
    assert limits[2] == (0.0, 0.210)
    assert limits[3] is None


def test_stanford_table_is_corkes_mdl_stanford():
    """Oracle: Corke's mdl_stanford.m, rows [θ d a α σ]: [0 0.412 0 −π/2 0], [0 0.154 0 π/2 0],
    [−π/2 0 0 0 1], [0 0 0 −π/2 0], [0 0 0 π/2 0], [0 0.263 0 0 0]; qlim ±170° (joints 1, 2,
    4, 6), ±90° (joint 5), [12, 12 + 38] · 0.0254 m (joint 3)."""
    chain = robots.stanford_arm()
    assert chain.convention == "standard" and chain.tool is None
    assert std_rows(chain) == [
        (0.0, 0.412, 0.0, -H, "revolute"), (0.0, 0.154, 0.0, H, "revolute"),
        (-H, 0.0, 0.0, 0.0, "prismatic"), (0.0, 0.0, 0.0, -H, "revolute"),
        (0.0, 0.0, 0.0, H, "revolute"), (0.0, 0.263, 0.0, 0.0, "revolute")]
    limits = [r.qlim for r in chain.rows]
    assert limits[2] == pytest.approx((12 * 0.0254, 50 * 0.0254), abs=1e-15)
    assert limits[2] == pytest.approx((0.3048, 1.27), abs=1e-15)
    for k in (0, 1, 3, 5):
        assert limits[k] == pytest.approx((-170 * DEG, 170 * DEG), abs=1e-15)
    assert limits[4] == pytest.approx((-90 * DEG, 90 * DEG), abs=1e-15)


def test_puma560_table_is_craigs():
    """Oracle: Craig's PUMA 560 link parameters, α_{i-1} = 0, −90°, 0, −90°, 90°, −90°;
    a_{i-1} = 0, 0, a_2, a_3, 0, 0; d_i = 0, 0, d_3, d_4, 0, 0 with a_2 = 431.8 mm,
    a_3 = 20.32 mm, d_3 = 149.09 mm, d_4 = 433.07 mm (17.00, 0.80, ≈5.87, 17.05 in)."""
    chain = robots.puma560()
    assert chain.convention == "modified" and chain.tool is None and chain.base is None
    published = [(0.0, 0.0, 0.0), (-90.0, 0.0, 0.0), (0.0, 431.8, 149.09),
                 (-90.0, 20.32, 433.07), (90.0, 0.0, 0.0), (-90.0, 0.0, 0.0)]
    for row, (alpha_deg, a_mm, d_mm) in zip(chain.rows, published, strict=True):
        assert row.alpha == pytest.approx(alpha_deg * DEG, abs=1e-15)
        assert row.a == pytest.approx(a_mm / 1000, abs=1e-15)
        assert row.d == pytest.approx(d_mm / 1000, abs=1e-15)
        assert row.theta == 0.0 and row.joint == "revolute"
    inch = 0.0254  # a_2, a_3, d_4 are exact inches; d_3 is 5.87 in only to 0.01 mm
    for value, inches in ((chain.rows[2].a, 17.00), (chain.rows[3].a, 0.80),
                          (chain.rows[3].d, 17.05)):
        assert value == pytest.approx(inches * inch, abs=1e-12)
    assert chain.rows[2].d == pytest.approx(5.87 * inch, abs=1e-5)


@given(angle, angle, length, length)
def test_planar_rr_is_spongs_closed_form(q1, q2, l1, l2):
    """Oracle: Spong's ⁰T_2 = A_1 A_2 of the planar elbow, written out:
    [[c12, −s12, 0, a_1 c1 + a_2 c12], [s12, c12, 0, a_1 s1 + a_2 s12], [0, 0, 1, 0]]."""
    c1, s1 = math.cos(q1), math.sin(q1)
    c12, s12 = math.cos(q1 + q2), math.sin(q1 + q2)
    expected = np.array([[c12, -s12, 0, l1 * c1 + l2 * c12], [s12, c12, 0, l1 * s1 + l2 * s12],
                         [0, 0, 1, 0], [0, 0, 0, 1.0]])
    np.testing.assert_allclose(robots.planar_rr(l1, l2).fk([q1, q2]), expected, rtol=0,
                               atol=1e-14)


@given(angle, angle, angle, length, length, length)
def test_planar_rrr_end_point_is_the_sum_of_the_links(q1, q2, q3, l1, l2, l3):
    """Oracle: planar geometry, x = Σ l_i cos(q_1 + … + q_i), y = Σ l_i sin(q_1 + … + q_i),
    z = 0, and the hand turned by q_1 + q_2 + q_3 about z_0."""
    D = robots.planar_rrr(l1, l2, l3).fk([q1, q2, q3])
    sums = [q1, q1 + q2, q1 + q2 + q3]
    x = sum(l * math.cos(s) for l, s in zip((l1, l2, l3), sums, strict=True))
    y = sum(l * math.sin(s) for l, s in zip((l1, l2, l3), sums, strict=True))
    np.testing.assert_allclose(D[:3, 3], [x, y, 0.0], rtol=0, atol=1e-14)
    c, s = math.cos(sums[2]), math.sin(sums[2])
    np.testing.assert_allclose(D[:3, :3], [[c, -s, 0], [s, c, 0], [0, 0, 1]], rtol=0,
                               atol=1e-14)


@given(angle, angle, st.floats(0.0, 0.21), angle, st.floats(0.0, 0.1))
def test_scara_is_spongs_closed_form_and_d3_moves_the_tool_down(q1, q2, d3, q4, step):
    """Oracle: Spong's ⁰T_4 of the SCARA, written out (with d_4 = 0, plus the Cobra's d_1
    along z_0): [[c12 c4 + s12 s4, −c12 s4 + s12 c4, 0, a_1 c1 + a_2 c12],
    [s12 c4 − c12 s4, −s12 s4 − c12 c4, 0, a_1 s1 + a_2 s12], [0, 0, −1, d_1 − d_3 − d_4]]; so
    increasing d_3 moves the tool along −z_0 by exactly that much, without turning it."""
    a1, a2, d1, d4 = 0.325, 0.275, 0.387, 0.0
    c1, s1, c4, s4 = math.cos(q1), math.sin(q1), math.cos(q4), math.sin(q4)
    c12, s12 = math.cos(q1 + q2), math.sin(q1 + q2)
    expected = np.array([
        [c12 * c4 + s12 * s4, -c12 * s4 + s12 * c4, 0, a1 * c1 + a2 * c12],
        [s12 * c4 - c12 * s4, -s12 * s4 - c12 * c4, 0, a1 * s1 + a2 * s12],
        [0, 0, -1, d1 - d3 - d4],
        [0, 0, 0, 1.0],
    ])
    chain = robots.scara()
    D = chain.fk([q1, q2, d3, q4])
    np.testing.assert_allclose(D, expected, rtol=0, atol=1e-14)
    moved = chain.fk([q1, q2, d3 + step, q4])
    np.testing.assert_allclose(moved[:3, 3] - D[:3, 3], [0.0, 0.0, -step], rtol=0, atol=1e-14)
    np.testing.assert_allclose(moved[:3, :3], D[:3, :3], rtol=0, atol=1e-14)


@given(angle, angle, st.floats(0.3048, 1.27), angle, angle, angle, st.floats(-0.2, 0.2))
def test_stanford_d3_extends_along_the_approach_axis(q1, q2, d3, q4, q5, q6, step):
    """Oracle: Spong's Stanford arm, whose wrist centre (standard frame 3) is
    ⁰o_3 = (c1 s2 d_3 − s1 d_2, s1 s2 d_3 + c1 d_2, c2 d_3), here raised by Corke's d_1; the
    prismatic joint slides everything after it along z_2 = (c1 s2, s1 s2, c2), the arm's
    approach axis, by exactly the change of d_3, without turning it; the last frame is d_6
    further along its own z."""
    d1, d2, d6 = 0.412, 0.154, 0.263
    c1, s1, c2, s2 = math.cos(q1), math.sin(q1), math.cos(q2), math.sin(q2)
    chain = robots.stanford_arm()
    F = chain.frames([q1, q2, d3, q4, q5, q6])
    np.testing.assert_allclose(
        F[3, :3, 3], [c1 * s2 * d3 - s1 * d2, s1 * s2 * d3 + c1 * d2, d1 + c2 * d3], rtol=0,
        atol=1e-14)
    z2 = np.array([c1 * s2, s1 * s2, c2])
    np.testing.assert_allclose(F[2, :3, 2], z2, rtol=0, atol=1e-14)
    G = chain.frames([q1, q2, d3 + step, q4, q5, q6])
    for k in (3, 4, 5, 6):
        np.testing.assert_allclose(G[k, :3, 3] - F[k, :3, 3], step * z2, rtol=0, atol=1e-14)
        np.testing.assert_allclose(G[k, :3, :3], F[k, :3, :3], rtol=0, atol=1e-14)
    np.testing.assert_allclose(F[6, :3, 3], F[5, :3, 3] + d6 * F[6, :3, 2], rtol=0, atol=1e-14)


def test_puma560_home_position():
    """Oracle: Craig's PUMA frames at q = 0, written out by hand (as in the transcription
    sangwook236/SWDT test_dh_puma560_craig.m): the upper arm along x_0, d_3 along y_0, the
    forearm pointing down; ⁰D_6 = [[1, 0, 0, a_2 + a_3], [0, −1, 0, d_3], [0, 0, −1, −d_4]]."""
    a2, a3, d3, d4 = 0.4318, 0.02032, 0.14909, 0.43307
    expected = [
        np.eye(4),
        np.eye(4),
        [[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]],
        [[1, 0, 0, a2], [0, 0, 1, d3], [0, -1, 0, 0], [0, 0, 0, 1]],
        [[1, 0, 0, a2 + a3], [0, -1, 0, d3], [0, 0, -1, -d4], [0, 0, 0, 1]],
        [[1, 0, 0, a2 + a3], [0, 0, 1, d3], [0, -1, 0, -d4], [0, 0, 0, 1]],
        [[1, 0, 0, a2 + a3], [0, -1, 0, d3], [0, 0, -1, -d4], [0, 0, 0, 1]],
    ]
    np.testing.assert_allclose(robots.puma560().frames(np.zeros(6)), np.array(expected, float),
                               rtol=0, atol=1e-15)


@given(angle, angle, angle, angle, angle, angle)
def test_puma560_wrist_position_is_craigs_closed_form(q1, q2, q3, q4, q5, q6):
    """Oracle: Craig's closed form of the PUMA's ⁰P_6 (wrist centre):
    p_x = c1 (a_2 c2 + a_3 c23 − d_4 s23) − d_3 s1, p_y = s1 (a_2 c2 + a_3 c23 − d_4 s23) + d_3 c1,
    p_z = −a_3 s23 − a_2 s2 − d_4 c23."""
    a2, a3, d3, d4 = 0.4318, 0.02032, 0.14909, 0.43307
    c1, s1, c2, s2 = math.cos(q1), math.sin(q1), math.cos(q2), math.sin(q2)
    c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
    reach = a2 * c2 + a3 * c23 - d4 * s23
    expected = [c1 * reach - d3 * s1, s1 * reach + d3 * c1, -a3 * s23 - a2 * s2 - d4 * c23]
    D = robots.puma560().fk([q1, q2, q3, q4, q5, q6])
    np.testing.assert_allclose(D[:3, 3], expected, rtol=0, atol=1e-14)


def sample_q(chain, N, rng):
    """Random configurations drawn here: revolute uniform in [−π, π), prismatic inside qlim."""
    q = rng.uniform(-math.pi, math.pi, (N, chain.n))
    for i, row in enumerate(chain.rows):
        if row.joint == "prismatic":
            q[:, i] = rng.uniform(*row.qlim, N)
    return q


@pytest.mark.parametrize("name", GALLERY_NAMES)
def test_gallery_robot_agrees_with_its_model(name):
    """Oracle: MuJoCo's site poses of models/<name>.xml (the hand-written rrr.xml, generated
    files for the others), every frame at 100 random configurations and at q = 0, ≤ 1e-12."""
    from lab.compare import compare

    chain = robots.robot(name)
    q = sample_q(chain, 100, np.random.default_rng(sum(map(ord, name))))
    q[0] = 0.0
    report = compare(chain, robots.MODELS_DIR / f"{name}.xml", q, tol=1e-12)
    assert report.ok, report.format()
    assert report.model_name == name
    assert len(report.frames) == chain.n + 1 + (chain.tool is not None)


def test_lecture_q_and_random_q():
    """Oracle: the documented rules. lecture_q: ±0.3 rad alternating, prismatic mid-range (of
    [0, 0.5] m without limits); random_q: revolute in [−π, π), prismatic inside the limits,
    and for an all-revolute chain exactly rng.uniform(−π, π, (N, n))."""
    np.testing.assert_array_equal(robots.lecture_q(robots.planar_rrr()), [0.3, -0.3, 0.3])
    np.testing.assert_allclose(robots.lecture_q(robots.scara()), [0.3, -0.3, 0.105, -0.3])
    np.testing.assert_allclose(robots.lecture_q(robots.stanford_arm()),
                               [0.3, -0.3, (0.3048 + 1.27) / 2, -0.3, 0.3, -0.3])
    free = Chain([DHRow(joint="prismatic"), DHRow(qlim=(0.5, 1.0))])
    np.testing.assert_array_equal(robots.lecture_q(free), [0.25, 0.5])  # −0.3 clipped to 0.5
    q = robots.random_q(robots.stanford_arm(), 500, np.random.default_rng(0))
    assert q.shape == (500, 6)
    assert np.all((q[:, 2] >= 0.3048) & (q[:, 2] <= 1.27))
    assert np.all((q >= -math.pi) & (q < math.pi))
    qf = robots.random_q(free, 200, np.random.default_rng(1))
    assert np.all((qf[:, 0] >= 0.0) & (qf[:, 0] <= 0.5))
    np.testing.assert_array_equal(robots.random_q(robots.rrr(), 7, np.random.default_rng(3)),
                                  np.random.default_rng(3).uniform(-math.pi, math.pi, (7, 3)))
    for bad in (0, -1, 2.5, True):
        with pytest.raises(ValueError, match="count must be a positive integer"):
            robots.random_q(robots.rrr(), bad, np.random.default_rng(0))
    with pytest.raises(ValueError, match=r"chain must be a lab\.dh\.Chain"):
        robots.lecture_q("rrr")


@pytest.mark.parametrize("name", GALLERY_NAMES)
def test_cli_compare_robot_exits_0(name, capsys):
    """Oracle: MuJoCo, through `python -m lab compare --robot NAME` (in-process): exit 0, the
    table's header names the convention, the last line is the OK summary."""
    from lab.__main__ import main

    assert main(["compare", "--robot", name]) == 0
    out = capsys.readouterr().out
    convention = robots.robot(name).convention
    assert out.startswith(f"DH table of {name!r} ({convention} convention, ")
    assert out.rstrip().splitlines()[-1].startswith("OK: all ")
    assert main(["compare", "--robot", name, "--random", "50", "--seed", "2"]) == 0


def test_cli_compare_robot_default_q_and_model_override(capsys, rrr_xml_path):
    """Oracle: the documented defaults: the RRR keeps the lecture's (π/6, −π/4, π/3); other
    robots use lecture_q; --model overrides the model path (the RRR's model does not fit the
    Panda: exit 2, nq differs)."""
    import json

    from lab.__main__ import main

    assert main(["compare", "--robot", "rrr", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["frames"][0]["worst_q"] == pytest.approx([math.pi / 6, -math.pi / 4, math.pi / 3])
    assert main(["compare", "--robot", "scara", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["frames"][0]["worst_q"] == pytest.approx([0.3, -0.3, 0.105, -0.3])
    assert main(["compare", "--robot", "panda", "--model", str(rrr_xml_path)]) == 2
    assert "the model has nq = 3" in capsys.readouterr().err


def test_cli_compare_unknown_robot_exits_2_listing_the_names(capsys):
    """Oracle: the exit-code contract (2 on bad input) and the message naming the robots."""
    from lab.__main__ import main

    assert main(["compare", "--robot", "r2d2"]) == 2
    err = capsys.readouterr().err
    assert "unknown robot 'r2d2'; valid names: rrr, planar_rr, planar_rrr, scara, stanford, " \
           "puma560, panda" in err
