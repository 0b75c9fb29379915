"""Tests for lab.transforms (homogeneous transforms ʲD_i).

Every test names its oracle in its docstring: the lecture's formula written out literally
(ʲD_i = [[ʲA_i, ʲr_ji], [0 0 0 1]], ʲr_jP = ʲr_ji + ʲA_i ⁱr_iP, ʲZ_P = ʲD_i ⁱZ_P), a mathematical
property, or an independent reference computed in the test with plain numpy (rotations come
from unit quaternions built here, never from the code under test). Tolerances are absolute.
"""

from __future__ import annotations

import inspect
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import lab.transforms as transforms_module
from lab import testing
from lab.testing import quaternion_matrix
from lab.testing import rigid as rigid_by_hand
from lab.transforms import (
    check_transform,
    compose,
    homogeneous,
    invert,
    rotation_of,
    transform_points,
    translation,
    translation_of,
)

FAST = settings(max_examples=150, deadline=None)

# ---------------------------------------------------------------------------------------------
# Independent constructions (plain numpy, nothing from lab)
# ---------------------------------------------------------------------------------------------


def random_rigid(rng, shape=()):
    """A batch of rigid transforms from random unit quaternions and translations in [-2, 2]."""
    return testing.random_rigid(rng, shape, scale=2.0)


quaternion = st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda q: np.linalg.norm(q) > 0.1)
coord = st.floats(-2.0, 2.0, allow_nan=False)
vec3 = st.tuples(coord, coord, coord).map(np.array)
rigid = st.builds(lambda q, r: rigid_by_hand(quaternion_matrix(q), r), quaternion, vec3)

I4 = np.eye(4)
BAD_VALUES = [np.nan, np.inf, -np.inf]


# ---------------------------------------------------------------------------------------------
# homogeneous, translation, rotation_of, translation_of
# ---------------------------------------------------------------------------------------------


@FAST
@given(q=quaternion, r=vec3)
def test_homogeneous_layout_is_lecture_block_matrix(q, r):
    """Oracle: the lecture's ʲD_i = [[ʲA_i, ʲr_ji], [0 0 0 1]] with the bottom row exactly
    [0, 0, 0, 1] (errata entry 7: the printed "[0 1 0]" is debris)."""
    A = quaternion_matrix(q)
    D = homogeneous(A, r)
    assert D.shape == (4, 4)
    assert D.dtype == np.float64
    np.testing.assert_array_equal(D[:3, :3], A)
    np.testing.assert_array_equal(D[:3, 3], r)
    np.testing.assert_array_equal(D[3], [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_array_equal(rotation_of(D), A)
    np.testing.assert_array_equal(translation_of(D), r)


@pytest.mark.parametrize(
    ("A_shape", "r_shape", "lead"),
    [
        ((3, 3), (3,), ()),
        ((5, 3, 3), (3,), (5,)),
        ((3, 3), (2, 7, 3), (2, 7)),
        ((2, 1, 3, 3), (4, 3), (2, 4)),
        ((0, 3, 3), (3,), (0,)),
    ],
)
def test_homogeneous_batched_broadcasts(A_shape, r_shape, lead):
    """Property: leading shapes broadcast (numpy rules); every element has the lecture's
    layout [[A, r], [0 0 0 1]] with the broadcast A and r (compared to np.broadcast_to)."""
    rng = np.random.default_rng(1)
    A = rng.normal(size=A_shape)  # homogeneous() does not require orthonormality
    r = rng.normal(size=r_shape)
    D = homogeneous(A, r)
    assert D.shape == (*lead, 4, 4)
    np.testing.assert_array_equal(D[..., :3, :3], np.broadcast_to(A, (*lead, 3, 3)))
    np.testing.assert_array_equal(D[..., :3, 3], np.broadcast_to(r, (*lead, 3)))
    np.testing.assert_array_equal(D[..., 3, :], np.broadcast_to([0, 0, 0, 1.0], (*lead, 4)))


def test_translation_is_identity_rotation_plus_origin():
    """Oracle: Trans(r) = [[I, r], [0 0 0 1]] written out; batched over (2, 3) origins."""
    r = np.array([0.1, -2.0, 3.5])
    expected = np.array([[1, 0, 0, 0.1], [0, 1, 0, -2.0], [0, 0, 1, 3.5], [0, 0, 0, 1]])
    np.testing.assert_array_equal(translation(r), expected)
    rs = np.arange(18.0).reshape(2, 3, 3)
    T = translation(rs)
    assert T.shape == (2, 3, 4, 4)
    for idx in np.ndindex(2, 3):
        np.testing.assert_array_equal(T[idx], rigid_by_hand(np.eye(3), rs[idx]))
    np.testing.assert_array_equal(translation([1, 2, 3]), rigid_by_hand(np.eye(3), [1, 2, 3]))


@pytest.mark.parametrize("bad", BAD_VALUES)
def test_homogeneous_rejects_non_finite(bad):
    """Property: NaN/inf anywhere → ValueError naming the argument and 'finite'."""
    A = np.eye(3)
    A[1, 2] = bad
    with pytest.raises(ValueError, match=r"A_ji.*finite"):
        homogeneous(A, np.zeros(3))
    r = np.zeros(3)
    r[0] = bad
    with pytest.raises(ValueError, match=r"r_ji.*finite"):
        homogeneous(np.eye(3), r)
    with pytest.raises(ValueError, match=r"^r must be finite"):
        translation(r)


def test_homogeneous_and_translation_reject_wrong_shapes_naming_argument():
    """Property: wrong trailing shapes → ValueError naming the argument and the shape got."""
    with pytest.raises(ValueError, match=r"A_ji.*\(3, 4\)"):
        homogeneous(np.zeros((3, 4)), np.zeros(3))
    with pytest.raises(ValueError, match=r"A_ji.*\(3,\)"):
        homogeneous(np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match=r"r_ji.*\(4,\)"):
        homogeneous(np.eye(3), np.zeros(4))
    with pytest.raises(ValueError, match=r"r_ji.*\(3, 1\)"):
        homogeneous(np.eye(3), np.zeros((3, 1)))  # a column vector is not (..., 3)
    with pytest.raises(ValueError, match=r"^r must have shape.*\(2,\)"):
        translation([1.0, 2.0])
    with pytest.raises(ValueError, match=r"^r must have shape"):
        translation(1.0)
    with pytest.raises(ValueError, match=r"A_ji.*numeric"):
        homogeneous("not a matrix", np.zeros(3))


# ---------------------------------------------------------------------------------------------
# invert
# ---------------------------------------------------------------------------------------------


@FAST
@given(D_ji=rigid)
def test_invert_is_two_sided_inverse(D_ji):
    """Property: ʲD_i ⁱD_j = I and ⁱD_j ʲD_i = I; oracle np.linalg.inv; the inverse is
    [[Aᵀ, −Aᵀ r], [0 0 0 1]] (the lecture's A⁻¹ = Aᵀ) with an exact bottom row."""
    D_ij = invert(D_ji)
    np.testing.assert_allclose(D_ji @ D_ij, I4, rtol=0, atol=1e-14)
    np.testing.assert_allclose(D_ij @ D_ji, I4, rtol=0, atol=1e-14)
    np.testing.assert_allclose(D_ij, np.linalg.inv(D_ji), rtol=0, atol=1e-13)
    A, r = D_ji[:3, :3], D_ji[:3, 3]
    np.testing.assert_array_equal(D_ij[:3, :3], A.T)
    np.testing.assert_allclose(D_ij[:3, 3], -(A.T @ r), rtol=0, atol=1e-15)
    np.testing.assert_array_equal(D_ij[3], [0.0, 0.0, 0.0, 1.0])


@FAST
@given(seed=st.integers(0, 2**32 - 1), shape=st.sampled_from([(1,), (7,), (2, 3), (3, 1, 2)]))
def test_invert_batched(seed, shape):
    """Property: batched invert gives the two-sided inverse of every element; oracle
    np.linalg.inv (batched)."""
    D = random_rigid(np.random.default_rng(seed), shape)
    Dinv = invert(D)
    assert Dinv.shape == D.shape
    eye = np.broadcast_to(I4, D.shape)
    np.testing.assert_allclose(D @ Dinv, eye, rtol=0, atol=1e-14)
    np.testing.assert_allclose(Dinv @ D, eye, rtol=0, atol=1e-14)
    np.testing.assert_allclose(Dinv, np.linalg.inv(D), rtol=0, atol=1e-13)


def test_invert_out_buffer_filled_and_returned():
    """Property: ``out`` is filled with the inverse (oracle np.linalg.inv) and the very same
    object is returned; the input is untouched. Single and batched."""
    rng = np.random.default_rng(2)
    for shape in [(), (5,), (2, 3)]:
        D = random_rigid(rng, shape)
        D_before = D.copy()
        out = np.full((*shape, 4, 4), 12345.0)  # garbage that must be overwritten everywhere
        got = invert(D, out=out)
        assert got is out
        np.testing.assert_allclose(out, np.linalg.inv(D), rtol=0, atol=1e-13)
        np.testing.assert_array_equal(D, D_before)


@pytest.mark.parametrize("out_shape", [(4, 4), (3, 4, 4), (2, 4, 4, 1), (4, 3)])
def test_invert_out_wrong_shape_rejected(out_shape):
    """Property: an ``out`` whose shape differs from D's → ValueError mentioning 'out'."""
    D = random_rigid(np.random.default_rng(3), (2,))
    with pytest.raises(ValueError, match=r"\bout\b"):
        invert(D, out=np.empty(out_shape))


@pytest.mark.parametrize(
    "out",
    [
        pytest.param([[0.0] * 4] * 4, id="list"),
        pytest.param(np.empty((4, 4), dtype=np.float32), id="float32"),
    ],
)
def test_invert_out_not_float64_ndarray_rejected(out):
    """Spec (invert docstring: "``out`` may be a preallocated (..., 4, 4) float64 array";
    _validate: bad input gives ValueError naming the argument): an ``out`` that is not a
    float64 ndarray must be rejected with ValueError mentioning 'out' (Chain.fk does so).

    KNOWN BUG: a list raises AttributeError ('list' object has no attribute 'shape'), and a
    float32 array is silently accepted and filled at single precision."""
    with pytest.raises(ValueError, match=r"\bout\b"):
        invert(np.eye(4), out=out)


def test_invert_never_calls_a_general_inverse(monkeypatch):
    """Spec ("by the transpose, never a general matrix inverse"): with np.linalg.inv, solve,
    pinv and lstsq replaced by functions that raise, invert still works (oracle: the
    transpose formula written here), and its source names none of them."""

    def forbidden(*args, **kwargs):
        raise AssertionError("invert called a general matrix inverse")

    for name in ("inv", "solve", "pinv", "lstsq", "tensorinv", "tensorsolve"):
        monkeypatch.setattr(np.linalg, name, forbidden)
    rng = np.random.default_rng(4)
    D = random_rigid(rng, (3,))
    Dinv = invert(D)
    for k in range(3):
        A, r = D[k, :3, :3], D[k, :3, 3]
        np.testing.assert_allclose(Dinv[k], rigid_by_hand(A.T, -A.T @ r), rtol=0, atol=1e-15)
    monkeypatch.undo()
    code = inspect.getsource(invert).split('"""')[-1]  # the body after the docstring
    assert not re.search(r"linalg|\binv\(|solve|pinv|lstsq", code)


@pytest.mark.parametrize("bad", BAD_VALUES)
def test_invert_rejects_non_finite_and_bad_shape(bad):
    """Property: NaN/inf or a non-(..., 4, 4) D → ValueError naming D_ji."""
    D = np.eye(4)
    D[0, 3] = bad
    with pytest.raises(ValueError, match=r"D_ji.*finite"):
        invert(D)
    with pytest.raises(ValueError, match=r"D_ji.*\(3, 3\)"):
        invert(np.eye(3))
    with pytest.raises(ValueError, match=r"D_ji.*\(4, 4, 3\)"):
        invert(np.zeros((4, 4, 3)))


# ---------------------------------------------------------------------------------------------
# compose
# ---------------------------------------------------------------------------------------------


@FAST
@given(D_01=rigid, D_12=rigid, D_23=rigid)
def test_compose_multiplies_left_to_right(D_01, D_12, D_23):
    """Oracle: the lecture's chain rule ⁰D_3 = ⁰D_1 ¹D_2 ²D_3 (monogram names cancel), computed
    with numpy's @; also compose of one transform is that transform, and the result differs
    from the reversed product (pins the order) when the two do not commute."""
    D_03 = compose(D_01, D_12, D_23)
    np.testing.assert_allclose(D_03, D_01 @ D_12 @ D_23, rtol=0, atol=1e-14)
    np.testing.assert_allclose(compose(D_01, D_12), D_01 @ D_12, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(compose(D_01), D_01)
    reversed_product = D_23 @ D_12 @ D_01
    if np.abs(reversed_product - D_01 @ D_12 @ D_23).max() > 1e-6:
        assert np.abs(D_03 - reversed_product).max() > 1e-7


def test_compose_order_concrete():
    """Oracle: hand-computed product. Trans(1,0,0) then Rot_z(π/2) puts the frame at x = 1;
    Rot_z(π/2) then Trans(1,0,0) puts it at y = 1."""
    T = rigid_by_hand(np.eye(3), [1.0, 0.0, 0.0])
    R = rigid_by_hand(np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), [0, 0, 0])
    np.testing.assert_array_equal(compose(T, R)[:3, 3], [1.0, 0.0, 0.0])
    np.testing.assert_array_equal(compose(R, T)[:3, 3], [0.0, 1.0, 0.0])


def test_compose_batched_broadcasts():
    """Oracle: numpy's broadcasting matmul of the same arrays, (5,4,4)·(4,4)·(2,1,4,4)."""
    rng = np.random.default_rng(5)
    D_01, D_12, D_23 = random_rigid(rng, (5,)), random_rigid(rng), random_rigid(rng, (2, 1))
    D_03 = compose(D_01, D_12, D_23)
    assert D_03.shape == (2, 5, 4, 4)
    for i, j in np.ndindex(2, 5):
        np.testing.assert_allclose(D_03[i, j], D_01[j] @ D_12 @ D_23[i, 0], rtol=0, atol=1e-14)


def test_compose_rejects_no_arguments_and_bad_transforms():
    """Property: compose() → ValueError; a bad k-th transform → ValueError naming transforms[k]."""
    with pytest.raises(ValueError, match="at least one"):
        compose()
    bad = np.eye(4)
    bad[2, 2] = np.nan
    with pytest.raises(ValueError, match=re.escape("transforms[1]") + ".*finite"):
        compose(I4, bad)
    with pytest.raises(ValueError, match=re.escape("transforms[0]") + ".*finite"):
        compose(np.full((4, 4), np.inf))
    with pytest.raises(ValueError, match=re.escape("transforms[2]") + r".*\(3, 3\)"):
        compose(I4, I4, np.eye(3))


# ---------------------------------------------------------------------------------------------
# transform_points
# ---------------------------------------------------------------------------------------------


@FAST
@given(D_ji=rigid, r_iP=vec3)
def test_transform_points_is_lecture_point_formula(D_ji, r_iP):
    """Oracle: the lecture's ʲr_jP = ʲr_ji + ʲA_i ⁱr_iP, and equally ʲZ_P = ʲD_i ⁱZ_P with the
    homogeneous coordinate ⁱZ_P = (ⁱr_iP, 1) built here (last entry of ʲZ_P stays 1)."""
    r_jP = transform_points(D_ji, r_iP)
    assert r_jP.shape == (3,)
    A_ji, r_ji = D_ji[:3, :3], D_ji[:3, 3]
    np.testing.assert_allclose(r_jP, r_ji + A_ji @ r_iP, rtol=0, atol=1e-14)
    Z_iP = np.append(r_iP, 1.0)
    Z_jP = D_ji @ Z_iP
    assert Z_jP[3] == 1.0
    np.testing.assert_allclose(r_jP, Z_jP[:3], rtol=0, atol=1e-14)


def test_transform_points_batched_over_points_and_transforms():
    """Oracle: ʲZ_P = ʲD_i ⁱZ_P per element (homogeneous coordinates appended here), for many
    points through one transform, one point through many, and a (4,1)×(6,) broadcast."""
    rng = np.random.default_rng(6)
    D = random_rigid(rng)
    pts = rng.uniform(-3, 3, (6, 3))
    got = transform_points(D, pts)
    assert got.shape == (6, 3)
    for k in range(6):
        np.testing.assert_allclose(got[k], (D @ np.append(pts[k], 1.0))[:3], rtol=0, atol=1e-14)
    Ds = random_rigid(rng, (4,))
    got = transform_points(Ds, pts[0])
    assert got.shape == (4, 3)
    for m in range(4):
        np.testing.assert_allclose(got[m], (Ds[m] @ np.append(pts[0], 1.0))[:3], atol=1e-14)
    got = transform_points(Ds[:, None], pts)
    assert got.shape == (4, 6, 3)
    for m, k in np.ndindex(4, 6):
        expected = (Ds[m] @ np.append(pts[k], 1.0))[:3]
        np.testing.assert_allclose(got[m, k], expected, rtol=0, atol=1e-14)


def test_transform_points_inverse_round_trip():
    """Property: ⁱD_j (ʲD_i P) = P, using the analytic inverse (Aᵀ, −Aᵀr) written here."""
    rng = np.random.default_rng(7)
    D = random_rigid(rng)
    A, r = D[:3, :3], D[:3, 3]
    D_inv = rigid_by_hand(A.T, -A.T @ r)
    pts = rng.uniform(-3, 3, (10, 3))
    np.testing.assert_allclose(transform_points(D_inv, transform_points(D, pts)), pts,
                               rtol=0, atol=1e-14)


@pytest.mark.parametrize("bad", BAD_VALUES)
def test_transform_points_rejects_bad_input(bad):
    """Property: NaN/inf or wrong trailing shapes → ValueError naming D_ji or r_iP."""
    D = np.eye(4)
    D[1, 1] = bad
    with pytest.raises(ValueError, match=r"D_ji.*finite"):
        transform_points(D, np.zeros(3))
    with pytest.raises(ValueError, match=r"r_iP.*finite"):
        transform_points(I4, [0.0, bad, 0.0])
    with pytest.raises(ValueError, match=r"D_ji.*\(3, 4\)"):
        transform_points(np.zeros((3, 4)), np.zeros(3))
    with pytest.raises(ValueError, match=r"r_iP.*\(4,\)"):
        transform_points(I4, np.array([1.0, 2, 3, 1]))  # homogeneous Z_P is not accepted


# ---------------------------------------------------------------------------------------------
# Non-broadcastable batches
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "names"),
    [
        pytest.param(lambda: homogeneous(np.zeros((2, 3, 3)), np.zeros((3, 3))),
                     ("A_ji", "r_ji"), id="homogeneous"),
        pytest.param(lambda: compose(np.zeros((2, 4, 4)), np.zeros((3, 4, 4))),
                     ("transforms",), id="compose"),
        pytest.param(lambda: transform_points(np.zeros((2, 4, 4)), np.zeros((3, 3))),
                     ("D_ji", "r_iP"), id="transform_points"),
    ],
)
def test_non_broadcastable_batches_name_the_arguments(call, names):
    """Spec (_validate: "bad input gives ValueError: <name> ... instead of a numpy traceback
    from deep inside"; lab.rotations names both arguments and shapes): leading shapes that do
    not broadcast → ValueError naming the arguments.

    KNOWN BUG: these raise numpy's own ValueError ("shape mismatch: objects cannot be
    broadcast…" / "operands could not be broadcast together with remapped shapes…"), which
    names no argument."""
    with pytest.raises(ValueError) as info:
        call()
    message = str(info.value)
    for name in names:
        assert name in message, f"message does not name {name!r}: {message}"


# ---------------------------------------------------------------------------------------------
# check_transform
# ---------------------------------------------------------------------------------------------


@FAST
@given(D=rigid)
def test_check_transform_accepts_rigid_transforms(D):
    """Property: a rigid transform (quaternion rotation, any translation) passes and comes
    back unchanged as float64."""
    got = check_transform(D)
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, D)


def test_check_transform_accepts_batches_and_integer_identity():
    """Property: batches of rigid transforms pass; an int identity comes back as float64."""
    D = random_rigid(np.random.default_rng(8), (3, 2))
    np.testing.assert_array_equal(check_transform(D), D)
    got = check_transform(np.eye(4, dtype=int))
    assert got.dtype == np.float64
    np.testing.assert_array_equal(got, I4)


def test_check_transform_rejects_the_lectures_garbled_bottom_row():
    """Oracle: errata entry 7. The lecture's display shows the bottom row as "[0 1 0] 1", i.e.
    [0 1 0 1]; that is not a homogeneous transform → ValueError mentioning 'bottom row'."""
    D = np.eye(4)
    D[3] = [0.0, 1.0, 0.0, 1.0]
    with pytest.raises(ValueError, match="bottom row"):
        check_transform(D)
    D = np.eye(4)
    D[3, 3] = 2.0  # a projective scale
    with pytest.raises(ValueError, match="bottom row"):
        check_transform(D)
    batch = np.broadcast_to(I4, (3, 4, 4)).copy()
    batch[2, 3, 0] = 1e-3  # one bad element of a batch
    with pytest.raises(ValueError, match="bottom row"):
        check_transform(batch)


def test_check_transform_rejects_non_rotation_blocks():
    """Property: a scaled rotation block (2·A) and a reflection (det −1) are not rigid →
    ValueError naming the rotation block ('orthonormal' / 'det')."""
    A = quaternion_matrix([0.3, -0.2, 0.9, 0.1])
    with pytest.raises(ValueError, match=r"rotation block of D.*orthonormal"):
        check_transform(rigid_by_hand(2.0 * A, [1.0, 2.0, 3.0]))
    with pytest.raises(ValueError, match=r"rotation block of D.*orthonormal"):
        check_transform(rigid_by_hand(A + 1e-6, [0.0, 0.0, 0.0]))
    with pytest.raises(ValueError, match=r"rotation block of D.*det"):
        check_transform(rigid_by_hand(np.diag([1.0, 1.0, -1.0]) @ A, [0.0, 0.0, 0.0]))


def test_check_transform_tolerance():
    """Property: ``tol`` bounds the accepted deviation: a bottom-row entry 1e-7 off passes
    with tol 1e-6 and fails with the default 1e-9."""
    D = np.eye(4)
    D[3, 1] = 1e-7
    check_transform(D, tol=1e-6)
    with pytest.raises(ValueError, match="bottom row"):
        check_transform(D)


@pytest.mark.parametrize("shape", [(3, 3), (4,), (4, 3), (2, 3, 4), ()])
def test_check_transform_rejects_wrong_shape(shape):
    """Property: a non-(..., 4, 4) input → ValueError naming the argument and the shape got."""
    with pytest.raises(ValueError, match=r"^D must have shape.*" + re.escape(str(shape))):
        check_transform(np.zeros(shape))


@pytest.mark.parametrize("bad", BAD_VALUES)
def test_check_transform_rejects_non_finite(bad):
    """Property: NaN/inf anywhere → ValueError naming the argument and 'finite'."""
    D = np.eye(4)
    D[0, 0] = bad
    with pytest.raises(ValueError, match=r"^D must be finite"):
        check_transform(D)
    with pytest.raises(ValueError, match=r"^base must be finite"):
        check_transform(D, name="base")


def test_check_transform_names_the_argument():
    """Property: ``name`` appears in every kind of message."""
    bad_row = np.eye(4)
    bad_row[3, 0] = 1.0
    with pytest.raises(ValueError, match=r"^tool is not a homogeneous transform.*bottom row"):
        check_transform(bad_row, name="tool")
    with pytest.raises(ValueError, match=r"rotation block of tool"):
        check_transform(np.diag([2.0, 1.0, 1.0, 1.0]), name="tool")
    with pytest.raises(ValueError, match=r"^tool must be numeric"):
        check_transform("eye", name="tool")


def test_module_exports():
    """Property: __all__ lists exactly the public functions the lab documents."""
    assert sorted(transforms_module.__all__) == sorted([
        "check_transform", "compose", "homogeneous", "invert", "rotation_of",
        "transform_points", "translation", "translation_of",
    ])
