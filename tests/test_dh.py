"""Tests for lab.dh (DH link transforms and serial chains).

Every test names its oracle in its docstring: the lecture's link matrix written out literally,

    ⁱ⁻¹D_i = [[cθ,     −sθ,     0,    a    ],
              [sθ cα,   cθ cα,  −sα,  −sα d ],
              [sθ sα,   cθ sα,   cα,   cα d ],
              [0,       0,       0,    1    ]]   (α = α_{i-1}, a = a_{i-1}, d = d_i, θ = θ_i),

the lecture's RRR table and printed ⁰D_3, a mathematical property, or an independent reference
built here with plain numpy (the 4×4 elementary matrices Rot_x, Trans_x, Rot_z, Trans_z and their
products). The code under test never produces an expected value, except where a test compares
two code paths that must agree (single configuration vs batch). Tolerances are absolute.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lab import dh, testing
from lab.dh import (
    CONVENTIONS,
    JOINT_TYPES,
    Chain,
    DHRow,
    modified_dh_transform,
    standard_dh_transform,
)
from lab.testing import Rot_x, Rot_z, Trans_x, Trans_z

PI = math.pi
FAST = settings(max_examples=150, deadline=None)
I4 = np.eye(4)

# ---------------------------------------------------------------------------------------------
# Independent references (plain numpy, nothing from lab)
# ---------------------------------------------------------------------------------------------


def lecture_link(alpha_prev, a_prev, d, theta):
    """The lecture's printed ⁱ⁻¹D_i ("DH 파라미터로 동차 변환 행렬 만들기"), entry by entry."""
    ca, sa = math.cos(alpha_prev), math.sin(alpha_prev)
    ct, st_ = math.cos(theta), math.sin(theta)
    return np.array([
        [ct, -st_, 0.0, a_prev],
        [st_ * ca, ct * ca, -sa, -sa * d],
        [st_ * sa, ct * sa, ca, ca * d],
        [0.0, 0.0, 0.0, 1.0],
    ])


def modified_by_elementary(alpha_prev, a_prev, d, theta):
    """ⁱ⁻¹D_i = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i), multiplied out here."""
    return Rot_x(alpha_prev) @ Trans_x(a_prev) @ Rot_z(theta) @ Trans_z(d)


def standard_by_elementary(theta, d, a, alpha):
    """ⁱ⁻¹D_i = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i), multiplied out here."""
    return Rot_z(theta) @ Trans_z(d) @ Trans_x(a) @ Rot_x(alpha)


def reference_links(rows, convention, q):
    """Every link transform at one configuration q (n,): θ_i = θ + q_i for a revolute joint,
    d_i = d + q_i for a prismatic one; the lecture's matrix (modified) or the elementary
    product (standard)."""
    links = []
    for row, qi in zip(rows, q, strict=True):
        theta = row.theta + (qi if row.joint == "revolute" else 0.0)
        d = row.d + (qi if row.joint == "prismatic" else 0.0)
        if convention == "modified":
            links.append(lecture_link(row.alpha, row.a, d, theta))
        else:
            links.append(standard_by_elementary(theta, d, row.a, row.alpha))
    return links


def reference_frames(rows, convention, q, base=None):
    """ᵂD_0 = base, ᵂD_i = ᵂD_{i-1} ⁱ⁻¹D_i (the lecture's left-to-right chain)."""
    frames = [I4.copy() if base is None else np.asarray(base, dtype=float)]
    for link in reference_links(rows, convention, q):
        frames.append(frames[-1] @ link)
    return np.array(frames)


def reference_frames_batch(rows, convention, Q, base=None):
    """reference_frames over a batch Q (N, n), vectorized with hand-built link matrices."""
    Q = np.asarray(Q, dtype=float)
    N = Q.shape[0]
    out = np.empty((N, len(rows) + 1, 4, 4))
    out[:, 0] = I4 if base is None else base
    for i, row in enumerate(rows):
        theta = row.theta + (Q[:, i] if row.joint == "revolute" else 0.0)
        d = row.d + (Q[:, i] if row.joint == "prismatic" else 0.0)
        theta, d = np.broadcast_to(theta, (N,)), np.broadcast_to(d, (N,))
        ca, sa, ct, st_ = math.cos(row.alpha), math.sin(row.alpha), np.cos(theta), np.sin(theta)
        L = np.zeros((N, 4, 4))
        if convention == "modified":
            L[:, 0, 0], L[:, 0, 1], L[:, 0, 3] = ct, -st_, row.a
            L[:, 1, 0], L[:, 1, 1], L[:, 1, 2], L[:, 1, 3] = st_ * ca, ct * ca, -sa, -sa * d
            L[:, 2, 0], L[:, 2, 1], L[:, 2, 2], L[:, 2, 3] = st_ * sa, ct * sa, ca, ca * d
        else:  # Rot_z Trans_z Trans_x Rot_x multiplied out by hand
            L[:, 0, 0], L[:, 0, 1], L[:, 0, 2], L[:, 0, 3] = ct, -st_ * ca, st_ * sa, row.a * ct
            L[:, 1, 0], L[:, 1, 1], L[:, 1, 2], L[:, 1, 3] = st_, ct * ca, -ct * sa, row.a * st_
            L[:, 2, 1], L[:, 2, 2], L[:, 2, 3] = sa, ca, d
        L[:, 3, 3] = 1.0
        out[:, i + 1] = out[:, i] @ L
    return out


def random_rigid(rng):
    return testing.random_rigid(rng)


def random_rows(rng, n, prismatic=True):
    """n DH rows with generic parameters, exact zeros and ±π/2 mixed in."""
    special_angles = [0.0, PI / 2, -PI / 2, PI]
    rows = []
    for _ in range(n):
        def angle():
            return float(rng.choice(special_angles)) if rng.random() < 0.4 else rng.uniform(-PI, PI)

        def length():
            return 0.0 if rng.random() < 0.4 else rng.uniform(-1, 1)

        joint = "prismatic" if prismatic and rng.random() < 0.4 else "revolute"
        rows.append(DHRow(alpha=angle(), a=length(), d=length(), theta=angle(), joint=joint))
    return rows


def assert_rigid(D, atol=1e-13):
    """Property: rotation blocks orthonormal with det +1, bottom rows exactly [0 0 0 1]."""
    A = D[..., :3, :3]
    eye = np.broadcast_to(np.eye(3), A.shape)
    np.testing.assert_allclose(np.swapaxes(A, -1, -2) @ A, eye, rtol=0, atol=atol)
    np.testing.assert_allclose(np.linalg.det(A), 1.0, rtol=0, atol=atol)
    np.testing.assert_array_equal(D[..., 3, :], np.broadcast_to([0, 0, 0, 1.0], D.shape[:-1]))


# strategies
special_angle = st.sampled_from([0.0, PI / 2, -PI / 2, PI, -PI])
param_angle = st.one_of(special_angle, st.floats(-PI, PI, allow_nan=False))
param_length = st.one_of(st.just(0.0), st.floats(-1.0, 1.0, allow_nan=False))
joint_value = st.one_of(st.just(0.0), special_angle, st.floats(-4.0, 4.0, allow_nan=False))
dh_row = st.builds(DHRow, alpha=param_angle, a=param_length, d=param_length, theta=param_angle,
                   joint=st.sampled_from(JOINT_TYPES))
quaternion = st.tuples(*[st.floats(-1, 1)] * 4).filter(lambda q: np.linalg.norm(q) > 0.1)
rigid = st.builds(lambda q, r: testing.rigid(testing.quaternion_matrix(q), np.array(r)), quaternion,
                  st.tuples(*[st.floats(-1, 1)] * 3))
maybe_rigid = st.one_of(st.none(), rigid)


@st.composite
def chains(draw, max_rows=8):
    rows = draw(st.lists(dh_row, min_size=1, max_size=max_rows))
    convention = draw(st.sampled_from(CONVENTIONS))
    base, tool = draw(maybe_rigid), draw(maybe_rigid)
    return Chain(rows, convention=convention, base=base, tool=tool), rows, base, tool


def rrr_rows(l=0.4):
    """The lecture's RRR table ("1단계"): α_{i-1} = 0, −π/2, 0; a_{i-1} = 0, 0, l; d = 0."""
    return [
        DHRow(alpha=0.0, a=0.0, d=0.0, theta=0.0),
        DHRow(alpha=-PI / 2, a=0.0, d=0.0, theta=0.0),
        DHRow(alpha=0.0, a=l, d=0.0, theta=0.0),
    ]


# ---------------------------------------------------------------------------------------------
# modified_dh_transform / standard_dh_transform
# ---------------------------------------------------------------------------------------------


@FAST
@given(alpha=param_angle, a=param_length, d=param_length, theta=st.floats(-10, 10))
def test_modified_dh_is_lectures_printed_matrix(alpha, a, d, theta):
    """Oracle: the lecture's printed link matrix, entry by entry, and the product
    Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d) of 4×4 elementary matrices built here."""
    D = modified_dh_transform(alpha, a, d, theta)
    assert D.shape == (4, 4)
    np.testing.assert_allclose(D, lecture_link(alpha, a, d, theta), rtol=0, atol=1e-15)
    np.testing.assert_allclose(D, modified_by_elementary(alpha, a, d, theta), rtol=0, atol=1e-14)
    np.testing.assert_array_equal(D[3], [0.0, 0.0, 0.0, 1.0])


def test_modified_dh_concrete_quarter_turns():
    """Oracle: hand-computed matrices. α = −π/2, d = 0.5 (the RRR's second row plus an offset):
    Rot_x(−π/2) sends the new y, z axes to the old −z, +y, and the origin to 0.5·(+y);
    α = 0, a = 2, θ = π/2: a quarter turn about z with the origin at x = 2."""
    D = modified_dh_transform(-PI / 2, 0.0, 0.5, 0.0)
    expected = np.array([[1, 0, 0, 0], [0, 0, 1, 0.5], [0, -1, 0, 0], [0, 0, 0, 1.0]])
    np.testing.assert_allclose(D, expected, rtol=0, atol=1e-16)
    D = modified_dh_transform(0.0, 2.0, 0.0, PI / 2)
    expected = np.array([[0, -1, 0, 2.0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
    np.testing.assert_allclose(D, expected, rtol=0, atol=1e-16)


@FAST
@given(theta=param_angle, d=param_length, a=param_length, alpha=st.floats(-10, 10))
def test_standard_dh_is_elementary_product(theta, d, a, alpha):
    """Oracle: Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α) of 4×4 elementary matrices built here."""
    D = standard_dh_transform(theta, d, a, alpha)
    assert D.shape == (4, 4)
    np.testing.assert_allclose(D, standard_by_elementary(theta, d, a, alpha), rtol=0, atol=1e-14)
    np.testing.assert_array_equal(D[3], [0.0, 0.0, 0.0, 1.0])


def test_dh_transforms_batched_and_broadcast():
    """Oracle: the lecture's matrix / the elementary product per element of a broadcast
    (3, 1) × (4,) × scalar × (4,) batch; shape (3, 4, 4, 4)."""
    rng = np.random.default_rng(10)
    alpha = rng.uniform(-PI, PI, (3, 1))
    a = 0.25
    d = rng.uniform(-1, 1, 4)
    theta = rng.uniform(-PI, PI, 4)
    Dm = modified_dh_transform(alpha, a, d, theta)
    Ds = standard_dh_transform(theta, d, a, alpha)
    assert Dm.shape == Ds.shape == (3, 4, 4, 4)
    for i, j in np.ndindex(3, 4):
        np.testing.assert_allclose(Dm[i, j], lecture_link(alpha[i, 0], a, d[j], theta[j]),
                                   rtol=0, atol=1e-15)
        np.testing.assert_allclose(Ds[i, j], standard_by_elementary(theta[j], d[j], a, alpha[i, 0]),
                                   rtol=0, atol=1e-14)
    assert modified_dh_transform(np.zeros(0), 0, 0, 0).shape == (0, 4, 4)


def test_standard_and_modified_differ_for_generic_parameters():
    """Property (pins that the convention switch matters): with the same four numbers the two
    conventions give different matrices (both compared to their references), while for
    α = a = 0 both reduce to Rot_z(θ) Trans_z(d)."""
    alpha, a, d, theta = 0.3, 0.5, 0.7, 1.1
    Dm = modified_dh_transform(alpha, a, d, theta)
    Ds = standard_dh_transform(theta, d, a, alpha)
    np.testing.assert_allclose(Dm, modified_by_elementary(alpha, a, d, theta), atol=1e-14)
    np.testing.assert_allclose(Ds, standard_by_elementary(theta, d, a, alpha), atol=1e-14)
    assert np.abs(Dm - Ds).max() > 0.1
    np.testing.assert_allclose(modified_dh_transform(0.0, 0.0, d, theta),
                               Rot_z(theta) @ Trans_z(d), rtol=0, atol=1e-15)
    np.testing.assert_allclose(standard_dh_transform(theta, d, 0.0, 0.0),
                               Rot_z(theta) @ Trans_z(d), rtol=0, atol=1e-15)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("position", range(4))
def test_dh_transforms_reject_non_finite_naming_argument(bad, position):
    """Property: NaN/inf in any argument → ValueError naming that argument and 'finite'."""
    args = [0.1, 0.2, 0.3, 0.4]
    args[position] = bad
    name_m = ("alpha_prev", "a_prev", "d", "theta")[position]
    with pytest.raises(ValueError, match=rf"^{name_m} must be finite"):
        modified_dh_transform(*args)
    name_s = ("theta", "d", "a", "alpha")[position]
    with pytest.raises(ValueError, match=rf"^{name_s} must be finite"):
        standard_dh_transform(*args)
    args[position] = "x"
    with pytest.raises(ValueError, match=rf"^{name_m} must be numeric"):
        modified_dh_transform(*args)


@pytest.mark.parametrize("fn", [modified_dh_transform, standard_dh_transform],
                         ids=["modified", "standard"])
def test_dh_transforms_non_broadcastable_name_the_arguments(fn):
    """Spec (_validate: "bad input gives ValueError: <name> ... instead of a numpy traceback";
    lab.rotations names arguments and shapes): arguments that do not broadcast → ValueError
    naming them.

    KNOWN BUG: np.broadcast_arrays raises its own "shape mismatch: objects cannot be broadcast
    to a single shape. Mismatch is between arg 0 with shape (2,) and arg 1 with shape (3,)",
    which names no argument."""
    with pytest.raises(ValueError) as info:
        fn(np.zeros(2), np.zeros(3), 0.0, 0.0)
    first, second = (("alpha_prev", "a_prev") if fn is modified_dh_transform else ("theta", "d"))
    assert first in str(info.value) and second in str(info.value), str(info.value)


# ---------------------------------------------------------------------------------------------
# DHRow
# ---------------------------------------------------------------------------------------------


def test_dhrow_defaults_and_conversion():
    """Property (dataclass spec): all parameters default to 0.0, joint 'revolute', qlim None;
    ints are stored as floats; the row is frozen."""
    row = DHRow()
    assert (row.alpha, row.a, row.d, row.theta) == (0.0, 0.0, 0.0, 0.0)
    assert row.joint == "revolute" and row.revolute and row.qlim is None
    row = DHRow(alpha=1, a=2, d=3, theta=4, joint="prismatic", qlim=(-1, 2))
    assert all(type(v) is float for v in (row.alpha, row.a, row.d, row.theta))
    assert (row.alpha, row.a, row.d, row.theta) == (1.0, 2.0, 3.0, 4.0)
    assert not row.revolute
    assert row.qlim == (-1.0, 2.0) and all(type(v) is float for v in row.qlim)
    assert type(DHRow(a=np.float32(0.5)).a) is float
    with pytest.raises(AttributeError):
        row.a = 5.0  # frozen


@pytest.mark.parametrize("field", ["alpha", "a", "d", "theta"])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_dhrow_rejects_non_finite_field(field, bad):
    """Property: NaN/inf in a parameter → ValueError naming the field and 'finite'."""
    with pytest.raises(ValueError, match=rf"^DHRow {field} must be finite"):
        DHRow(**{field: bad})


@pytest.mark.parametrize("field", ["alpha", "a", "d", "theta"])
@pytest.mark.parametrize("bad", [None, "abc", [1.0], (1.0, 2.0), object(), 1j],
                         ids=["None", "str", "list", "tuple", "object", "complex"])
def test_dhrow_rejects_non_numeric_field(field, bad):
    """Property: a non-number → ValueError naming the field ('must be a number')."""
    with pytest.raises(ValueError, match=rf"^DHRow {field} must be a number"):
        DHRow(**{field: bad})


@pytest.mark.parametrize("joint", ["spherical", "Revolute", "", None, "R"])
def test_dhrow_rejects_unknown_joint_type(joint):
    """Property: only 'revolute' and 'prismatic' exist; the message lists both and the value."""
    with pytest.raises(ValueError) as info:
        DHRow(joint=joint)
    message = str(info.value)
    assert "joint" in message and "'revolute'" in message and "'prismatic'" in message
    assert repr(joint) in message


@pytest.mark.parametrize(
    "qlim",
    [(1.0, 0.0), (0.5, 0.5), (math.nan, 1.0), (0.0, math.inf), (-math.inf, 0.0)],
    ids=["reversed", "empty", "nan", "inf", "-inf"],
)
def test_dhrow_rejects_bad_qlim_values(qlim):
    """Property: qlim must be finite (lower, upper) with lower < upper → ValueError naming qlim."""
    with pytest.raises(ValueError, match=r"^DHRow qlim must be finite"):
        DHRow(qlim=qlim)


@pytest.mark.parametrize(
    "qlim",
    [(None, 1.0), 5.0, (0.0, 1.0, 2.0), (0.0,), ("lo", "hi")],
    ids=["None-entry", "scalar", "three-values", "one-value", "strings"],
)
def test_dhrow_rejects_malformed_qlim_with_value_error_naming_qlim(qlim):
    """Spec (DHRow's own qlim message "DHRow qlim must be finite (lower, upper)", and the lab's
    rule that bad input gives ValueError naming the argument): a qlim that is not a pair of
    numbers → ValueError naming qlim.

    KNOWN BUG (lab/dh.py, DHRow.__post_init__, `lo, hi = (float(v) for v in self.qlim)`):
    (None, 1.0) and 5.0 raise TypeError; (0, 1, 2), (0,) and ('lo', 'hi') raise a ValueError
    from tuple unpacking / float() that does not mention qlim."""
    try:
        DHRow(qlim=qlim)
    except ValueError as exc:
        assert "qlim" in str(exc), f"ValueError does not name qlim: {exc}"
    except Exception as exc:  # the point is to report the wrong exception type
        pytest.fail(f"DHRow(qlim={qlim!r}) raised {type(exc).__name__}: {exc}, not ValueError")
    else:
        pytest.fail(f"DHRow(qlim={qlim!r}) was accepted")


# ---------------------------------------------------------------------------------------------
# Chain construction
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("rows", [[], (), iter([])], ids=["list", "tuple", "iterator"])
def test_chain_rejects_empty_rows(rows):
    """Property: a chain needs at least one row → ValueError mentioning 'empty'."""
    with pytest.raises(ValueError, match="empty"):
        Chain(rows)


@pytest.mark.parametrize("convention", ["craig", "Modified", "spong", "", None])
def test_chain_rejects_unknown_convention(convention):
    """Property: the message lists every valid convention ('modified', 'standard')."""
    with pytest.raises(ValueError) as info:
        Chain([DHRow()], convention=convention)
    message = str(info.value)
    assert "convention" in message
    for valid in CONVENTIONS:
        assert repr(valid) in message
    assert set(CONVENTIONS) == {"modified", "standard"}


@pytest.mark.parametrize("bad", [(0.0, 0.0, 0.0, 0.0), {"a": 1.0}, None, 3.0])
def test_chain_rejects_non_dhrow_rows(bad):
    """Property: every row must be a DHRow → ValueError naming rows[i] and the type got."""
    with pytest.raises(ValueError, match=re.escape("rows[1] must be a DHRow") + ".*"
                       + type(bad).__name__):
        Chain([DHRow(), bad])


@pytest.mark.parametrize("rows", [None, 5, DHRow()], ids=["None", "int", "bare-row"])
def test_chain_rejects_non_sequence_rows(rows):
    """Property: rows that are not a sequence → ValueError naming rows."""
    with pytest.raises(ValueError, match=r"^rows must be a sequence of DHRow"):
        Chain(rows)


def _bad_transforms():
    scaled = np.diag([2.0, 2.0, 2.0, 1.0])
    reflection = np.diag([1.0, 1.0, -1.0, 1.0])
    bottom = np.eye(4)
    bottom[3] = [0.0, 1.0, 0.0, 1.0]
    nan = np.eye(4)
    nan[0, 3] = np.nan
    return [
        pytest.param(scaled, "orthonormal", id="scaled"),
        pytest.param(reflection, "det", id="reflection"),
        pytest.param(bottom, "bottom row", id="bottom-row"),
        pytest.param(nan, "finite", id="nan"),
        pytest.param(np.eye(3), re.escape("(3, 3)"), id="3x3"),
    ]


@pytest.mark.parametrize(("M", "what"), _bad_transforms())
@pytest.mark.parametrize("which", ["base", "tool"])
def test_chain_rejects_invalid_base_and_tool(M, what, which):
    """Property: base and tool must be rigid transforms → ValueError naming 'base' / 'tool'
    and saying what is wrong."""
    with pytest.raises(ValueError, match=rf"\b{which}\b.*{what}"):
        Chain([DHRow()], **{which: M})


def test_chain_copies_base_and_tool():
    """Property: the chain keeps its own read-only copies; mutating the caller's arrays later
    changes nothing (oracle: the reference chain with the original base/tool)."""
    rng = np.random.default_rng(11)
    rows = random_rows(rng, 3)
    base, tool = random_rigid(rng), random_rigid(rng)
    base0, tool0 = base.copy(), tool.copy()
    chain = Chain(rows, base=base, tool=tool)
    base[:3, 3] += 10.0
    tool[:3, 3] += 10.0
    q = rng.uniform(-1, 1, 3)
    ref = reference_frames(rows, "modified", q, base0)
    np.testing.assert_allclose(chain.frames(q), ref, rtol=0, atol=1e-13)
    np.testing.assert_allclose(chain.fk(q), ref[-1] @ tool0, rtol=0, atol=1e-13)
    np.testing.assert_array_equal(chain.base, base0)
    np.testing.assert_array_equal(chain.tool, tool0)
    with pytest.raises(ValueError):
        chain.base[0, 0] = 5.0  # read-only
    assert Chain(rows).base is None and Chain(rows).tool is None


def test_chain_description():
    """Property: n, len, rows, convention, joint types and frame names B0…Bn as given."""
    rows = [DHRow(), DHRow(joint="prismatic"), DHRow(a=1.0)]
    chain = Chain(rows, convention="standard")
    assert chain.n == len(chain) == 3
    assert chain.rows == tuple(rows)
    assert chain.convention == "standard"
    assert Chain(rows).convention == "modified"  # the lecture's is the default
    assert chain.joint_types == ("revolute", "prismatic", "revolute")
    assert chain.frame_names == ["B0", "B1", "B2", "B3"]


# ---------------------------------------------------------------------------------------------
# frames: shapes, frame 0, the chain rule, single vs batch
# ---------------------------------------------------------------------------------------------


def test_frames_shapes_and_frame_zero():
    """Property: (n,) → (n+1,4,4), (N,n) → (N,n+1,4,4), (A,B,n) → (A,B,n+1,4,4); frame 0 is
    the base (identity by default) in every element; oracle for values: reference_frames."""
    rng = np.random.default_rng(12)
    rows = random_rows(rng, 4)
    base = random_rigid(rng)
    for chain, b in [(Chain(rows), None), (Chain(rows, base=base), base)]:
        expected_base = I4 if b is None else b
        q = rng.uniform(-2, 2, 4)
        F = chain.frames(q)
        assert F.shape == (5, 4, 4)
        np.testing.assert_array_equal(F[0], expected_base)
        Q = rng.uniform(-2, 2, (6, 4))
        F = chain.frames(Q)
        assert F.shape == (6, 5, 4, 4)
        np.testing.assert_array_equal(F[:, 0], np.broadcast_to(expected_base, (6, 4, 4)))
        Q3 = rng.uniform(-2, 2, (2, 3, 4))
        F3 = chain.frames(Q3)
        assert F3.shape == (2, 3, 5, 4, 4)
        for i, j in np.ndindex(2, 3):
            np.testing.assert_allclose(F3[i, j], reference_frames(rows, "modified", Q3[i, j], b),
                                       rtol=0, atol=1e-13)
        assert chain.frames(np.zeros((0, 4))).shape == (0, 5, 4, 4)
        assert chain.fk(np.zeros((0, 4))).shape == (0, 4, 4)


@FAST
@given(data=chains(), qseed=st.integers(0, 2**32 - 1), N=st.sampled_from([1, 2, 5, 17]))
def test_frames_chain_rule_random_chains(data, qseed, N):
    """Oracle: the lecture's chain rule ᵂD_i = ᵂD_{i-1} ⁱ⁻¹D_i with ⁱ⁻¹D_i the lecture's printed
    matrix (modified) or Rot_z Trans_z Trans_x Rot_x (standard) built here, for random chains of
    1–8 rows (mixed joints, exact zeros, ±π/2, random base and tool), single and batch; plus
    single vs batch (two code paths) to 1e-14, fk = frames[-1] @ tool, and rigidity."""
    chain, rows, base, tool = data
    n = len(rows)
    rng = np.random.default_rng(qseed)
    Q = rng.uniform(-4, 4, (N, n))
    Q[rng.random((N, n)) < 0.2] = 0.0
    Q[rng.random((N, n)) < 0.1] = PI / 2
    F_batch = chain.frames(Q)
    K_batch = chain.fk(Q)
    assert F_batch.shape == (N, n + 1, 4, 4) and K_batch.shape == (N, 4, 4)
    ref = reference_frames_batch(rows, chain.convention, Q, base)
    np.testing.assert_allclose(F_batch, ref, rtol=0, atol=1e-13)
    for k in range(N):
        F = chain.frames(Q[k])
        # frames[i] = frames[i-1] @ link_i, link_i from the lecture formula (written here)
        links = reference_links(rows, chain.convention, Q[k])
        np.testing.assert_array_equal(F[0], I4 if base is None else base)
        for i in range(1, n + 1):
            np.testing.assert_allclose(F[i], F[i - 1] @ links[i - 1], rtol=0, atol=1e-13)
        np.testing.assert_allclose(F, ref[k], rtol=0, atol=1e-13)
        np.testing.assert_allclose(F_batch[k], F, rtol=0, atol=1e-14)
        K = chain.fk(Q[k])
        expected_K = ref[k][-1] if tool is None else ref[k][-1] @ tool
        np.testing.assert_allclose(K, expected_K, rtol=0, atol=1e-13)
        np.testing.assert_allclose(K_batch[k], K, rtol=0, atol=1e-14)
    assert_rigid(F_batch)
    assert_rigid(K_batch)


@pytest.mark.parametrize("convention", CONVENTIONS)
@pytest.mark.parametrize("offset", [(-1, 1), (0, 1), (1, 1), (3, 2)],
                         ids=["BLOCK-1", "BLOCK", "BLOCK+1", "2BLOCK+3"])
def test_batch_sizes_straddling_the_block(convention, offset):
    """Oracle: per-configuration single results (the scalar code path) to 1e-14 and the
    vectorized reference chain to 1e-13, for batch sizes around dh._BLOCK (so every block,
    including a partial last one, is computed and written to the right rows); frames and fk,
    with a base and a tool, mixed joints."""
    extra, blocks = offset
    N = blocks * dh._BLOCK + extra
    rng = np.random.default_rng(13 + N)
    rows = random_rows(rng, 5)
    base, tool = random_rigid(rng), random_rigid(rng)
    chain = Chain(rows, convention=convention, base=base, tool=tool)
    Q = rng.uniform(-3, 3, (N, 5))
    F = chain.frames(Q)
    K = chain.fk(Q)
    ref = reference_frames_batch(rows, convention, Q, base)
    np.testing.assert_allclose(F, ref, rtol=0, atol=1e-13)
    np.testing.assert_allclose(K, ref[:, -1] @ tool, rtol=0, atol=1e-13)
    single_F = np.array([chain.frames(q) for q in Q])
    single_K = np.array([chain.fk(q) for q in Q])
    np.testing.assert_allclose(F, single_F, rtol=0, atol=1e-14)
    np.testing.assert_allclose(K, single_K, rtol=0, atol=1e-14)
    # every block boundary row individually (a misplaced block shows up here first)
    for k in sorted({0, dh._BLOCK - 2, dh._BLOCK - 1, dh._BLOCK, N - 1} & set(range(N))):
        np.testing.assert_allclose(F[k], reference_frames(rows, convention, Q[k], base),
                                   rtol=0, atol=1e-13)


def test_frames_all_revolute_and_all_prismatic_batches():
    """Oracle: reference chain; covers the batch path with no prismatic joint (no offsets) and
    with only prismatic joints, and α = a = d = 0 rows (the zero-skipping branches)."""
    rng = np.random.default_rng(14)
    for joints in (["revolute"] * 4, ["prismatic"] * 4):
        rows = [DHRow(alpha=al, a=a, d=d, theta=th, joint=j) for (al, a, d, th), j in zip(
            [(0.0, 0.0, 0.0, 0.0), (PI / 2, 0.0, 0.3, 0.0), (-PI / 2, 0.5, 0.0, 0.2),
             (0.7, -0.4, -0.6, PI)], joints, strict=True)]
        for convention in CONVENTIONS:
            chain = Chain(rows, convention=convention)
            Q = rng.uniform(-2, 2, (9, 4))
            np.testing.assert_allclose(chain.frames(Q),
                                       reference_frames_batch(rows, convention, Q),
                                       rtol=0, atol=1e-13)


def test_frames_base_bottom_row_single_vs_batch():
    """Property: the single and batch paths agree (1e-14) and every frame ᵂD_i, i ≥ 1, has the
    bottom row [0 0 0 1] (errata entry 7), also for a base that the constructor accepts within its
    tolerance (check_transform tol 1e-9) but whose bottom row is not exactly [0 0 0 1].

    KNOWN BUG (lab/dh.py, Chain._frames_batch, `S[1, :, 3, :] = S[0, :, 3, :]` after
    `S[0] = base.T[:, :, None]`): the batch path copies the base's bottom row verbatim into
    every frame, while the single path (_frames_flat) writes exact (0, 0, 0, 1); with base
    bottom row [5e-10, 0, 0, 1 + 5e-10] the two paths differ by 5e-10 in row 3 of every frame.
    """
    base = np.eye(4)
    base[3, 0] = 5e-10
    base[3, 3] = 1.0 + 5e-10
    rows = [DHRow(a=1.0), DHRow(alpha=1.0, d=1.0)]
    chain = Chain(rows, base=base)  # accepted: deviation 5e-10 < tol 1e-9
    q = np.array([0.3, 0.4])
    single = chain.frames(q)
    batch = chain.frames(q[None])[0]
    np.testing.assert_array_equal(single[1:, 3], np.broadcast_to([0, 0, 0, 1.0], (2, 4)))
    np.testing.assert_array_equal(batch[1:, 3], np.broadcast_to([0, 0, 0, 1.0], (2, 4)))
    np.testing.assert_allclose(batch, single, rtol=0, atol=1e-14)


# ---------------------------------------------------------------------------------------------
# q types
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("make", [
    pytest.param(lambda q: q.tolist(), id="list"),
    pytest.param(lambda q: tuple(q.tolist()), id="tuple"),
    pytest.param(lambda q: q.astype(np.int64), id="int64"),
    pytest.param(lambda q: q.astype(np.int32), id="int32"),
    pytest.param(lambda q: [int(v) for v in q], id="list-of-int"),
    pytest.param(lambda q: np.asfortranarray(np.stack([q, q]))[0], id="view"),
])
def test_q_types_give_identical_results(make):
    """Property: the same numbers as list / tuple / int array / strided view give results
    identical (bit for bit) to float64 input; q values are small integers so every type holds
    them exactly. Single and batch (a list of two configurations)."""
    rows = random_rows(np.random.default_rng(15), 3)
    base = random_rigid(np.random.default_rng(16))
    chain = Chain(rows, base=base, tool=random_rigid(np.random.default_rng(17)))
    q = np.array([1.0, -2.0, 0.0])
    expected_F, expected_K = chain.frames(q), chain.fk(q)
    np.testing.assert_allclose(expected_F, reference_frames(rows, "modified", q, base),
                               rtol=0, atol=1e-13)
    np.testing.assert_array_equal(chain.frames(make(q)), expected_F)
    np.testing.assert_array_equal(chain.fk(make(q)), expected_K)
    np.testing.assert_array_equal(chain.link_transforms(make(q)), chain.link_transforms(q))
    # a batch of two takes the batch path: identical to the float64 batch, and equal to the
    # single path to 1e-14 (different code, different rounding)
    batch = [make(q), make(q)]
    float_batch = np.stack([q, q])
    np.testing.assert_array_equal(chain.frames(batch), chain.frames(float_batch))
    np.testing.assert_array_equal(chain.fk(batch), chain.fk(float_batch))
    np.testing.assert_allclose(chain.frames(batch), np.stack([expected_F, expected_F]),
                               rtol=0, atol=1e-14)


def test_q_float32():
    """Property: float32 q is used at its float32 value: identical to the float64 upcast, and
    within 1e-6 of the original float64 q (lengths ≤ 1). Single and batch."""
    rng = np.random.default_rng(18)
    rows = random_rows(rng, 4)
    chain = Chain(rows)
    Q = rng.uniform(-2, 2, (3, 4))
    Q32 = Q.astype(np.float32)
    np.testing.assert_array_equal(chain.frames(Q32), chain.frames(Q32.astype(np.float64)))
    np.testing.assert_array_equal(chain.frames(Q32[0]), chain.frames(Q32[0].astype(np.float64)))
    np.testing.assert_allclose(chain.frames(Q32), reference_frames_batch(rows, "modified", Q),
                               rtol=0, atol=1e-6)
    np.testing.assert_allclose(chain.fk(Q32[1]), reference_frames(rows, "modified", Q[1])[-1],
                               rtol=0, atol=1e-6)
    assert chain.frames(Q32).dtype == np.float64 and chain.fk(Q32[0]).dtype == np.float64


# ---------------------------------------------------------------------------------------------
# fk and out buffers
# ---------------------------------------------------------------------------------------------


def test_fk_is_last_frame_times_tool():
    """Oracle: reference ᵂD_n ⁿD_T (tool) and ᵂD_n (no tool), single and batch."""
    rng = np.random.default_rng(19)
    rows = random_rows(rng, 5)
    tool = random_rigid(rng)
    Q = rng.uniform(-3, 3, (4, 5))
    ref = reference_frames_batch(rows, "standard", Q)
    with_tool = Chain(rows, convention="standard", tool=tool)
    without = Chain(rows, convention="standard")
    np.testing.assert_allclose(with_tool.fk(Q), ref[:, -1] @ tool, rtol=0, atol=1e-13)
    np.testing.assert_allclose(without.fk(Q), ref[:, -1], rtol=0, atol=1e-13)
    np.testing.assert_allclose(with_tool.fk(Q[2]), ref[2, -1] @ tool, rtol=0, atol=1e-13)
    np.testing.assert_allclose(without.fk(Q[2]), ref[2, -1], rtol=0, atol=1e-13)
    np.testing.assert_allclose(with_tool.fk(Q[2]), with_tool.frames(Q[2])[-1] @ tool,
                               rtol=0, atol=1e-14)
    np.testing.assert_array_equal(without.fk(Q[2]), without.frames(Q[2])[-1])
    assert with_tool.fk(Q[2]).shape == (4, 4)


def test_lecture_rrr_printed_0D3():
    """Oracle: the lecture's printed ⁰D_3 for the RRR (errata entry 8: one 4×4 matrix):
    ⁰A_3 = [[c1 c23, −c1 s23, −s1], [s1 c23, −s1 s23, c1], [−s23, −c23, 0]] and
    ⁰r_03 = [l c1 c2, l s1 c2, −l s2]; also B_1 = B_0 at q_1 = 0 (lecture), and the tool point
    P at ³r_3P = (l_3, 0, 0) moves with q_3 (errata entry 9): ⁰Z_P = ⁰D_3 ³Z_P."""
    l, l3 = 0.4, 0.3
    chain = Chain(rrr_rows(l), tool=testing.rigid(np.eye(3), [l3, 0.0, 0.0]))
    for q1, q2, q3 in [(0.3, -0.7, 1.1), (0.0, PI / 2, -PI / 2), (2.0, 1.0, 0.5)]:
        c1, s1, c2, s2 = math.cos(q1), math.sin(q1), math.cos(q2), math.sin(q2)
        c23, s23 = math.cos(q2 + q3), math.sin(q2 + q3)
        D_03 = np.array([
            [c1 * c23, -c1 * s23, -s1, l * c1 * c2],
            [s1 * c23, -s1 * s23, c1, l * s1 * c2],
            [-s23, -c23, 0.0, -l * s2],
            [0.0, 0.0, 0.0, 1.0],
        ])
        F = chain.frames([q1, q2, q3])
        np.testing.assert_allclose(F[3], D_03, rtol=0, atol=1e-15)
        np.testing.assert_allclose(chain.fk([q1, q2, q3])[:3, 3], (D_03 @ [l3, 0, 0, 1.0])[:3],
                                   rtol=0, atol=1e-15)
    np.testing.assert_allclose(chain.frames([0.0, 0.8, -0.3])[1], I4, rtol=0, atol=0)


@pytest.mark.parametrize("batch", [(), (3,), (2, 2)], ids=["single", "N", "AxB"])
def test_out_buffers_filled_and_returned(batch):
    """Property: ``out`` is filled (oracle: the reference chain) and the same object is
    returned, for frames and fk, single and batched; garbage in out is overwritten."""
    rng = np.random.default_rng(20)
    rows = random_rows(rng, 3)
    tool = random_rigid(rng)
    chain = Chain(rows, tool=tool)
    Q = rng.uniform(-2, 2, (*batch, 3))
    ref = reference_frames_batch(rows, "modified", Q.reshape(-1, 3)).reshape(*batch, 4, 4, 4)
    out_F = np.full((*batch, 4, 4, 4), np.nan)
    got = chain.frames(Q, out=out_F)
    assert got is out_F
    np.testing.assert_allclose(out_F, ref, rtol=0, atol=1e-13)
    out_K = np.full((*batch, 4, 4), np.nan)
    got = chain.fk(Q, out=out_K)
    assert got is out_K
    np.testing.assert_allclose(out_K, ref[..., -1, :, :] @ tool, rtol=0, atol=1e-13)
    if not batch:  # also through the list fast path
        out_K2 = np.full((4, 4), np.nan)
        assert chain.fk(Q.tolist(), out=out_K2) is out_K2
        np.testing.assert_array_equal(out_K2, out_K)


@pytest.mark.parametrize("batch", [(), (3,)], ids=["single", "batch"])
def test_out_buffers_rejected(batch):
    """Property: an ``out`` of the wrong shape, dtype, non-C-contiguous, read-only or not an
    array → ValueError mentioning 'out'; nothing is computed into it."""
    chain = Chain(random_rows(np.random.default_rng(21), 3))
    Q = np.zeros((*batch, 3))
    shapes = {"frames": (*batch, 4, 4, 4), "fk": (*batch, 4, 4)}
    for method in ("frames", "fk"):
        fn, shape = getattr(chain, method), shapes[method]
        wrong = (*shape[:-1], 3)
        with pytest.raises(ValueError, match=r"\bout\b.*shape"):
            fn(Q, out=np.empty(wrong))
        with pytest.raises(ValueError, match=r"\bout\b.*shape"):
            fn(Q, out=np.empty((2, *shape)))
        with pytest.raises(ValueError, match=r"\bout\b.*C-contiguous"):
            fn(Q, out=np.empty((*shape[:-1], 8))[..., ::2])
        with pytest.raises(ValueError, match=r"\bout\b.*C-contiguous"):
            fn(Q, out=np.asfortranarray(np.empty(shape)))
        ro = np.empty(shape)
        ro.flags.writeable = False
        with pytest.raises(ValueError, match=r"\bout\b.*writeable"):
            fn(Q, out=ro)
        with pytest.raises(ValueError, match=r"\bout\b.*float64"):
            fn(Q, out=np.empty(shape, dtype=np.float32))
        with pytest.raises(ValueError, match=r"\bout\b"):
            fn(Q, out=np.zeros(shape).tolist())


# ---------------------------------------------------------------------------------------------
# link_transforms
# ---------------------------------------------------------------------------------------------


@FAST
@given(data=chains(), qseed=st.integers(0, 2**32 - 1), batch=st.sampled_from([(), (3,), (2, 2)]))
def test_link_transforms(data, qseed, batch):
    """Oracle: each link equals the lecture's printed matrix (modified) / the elementary
    product (standard) built here; shape (..., n, 4, 4); the left-to-right product of the links
    equals frames[-1] without base, and base @ product with base."""
    chain, rows, base, _ = data
    n = len(rows)
    Q = np.random.default_rng(qseed).uniform(-4, 4, (*batch, n))
    L = chain.link_transforms(Q)
    assert L.shape == (*batch, n, 4, 4)
    F = chain.frames(Q)
    for idx in np.ndindex(*batch):
        expected = reference_links(rows, chain.convention, Q[idx])
        product = I4 if base is None else base
        for i in range(n):
            np.testing.assert_allclose(L[idx][i], expected[i], rtol=0, atol=1e-14)
            product = product @ L[idx][i]
        np.testing.assert_allclose(F[idx][-1], product, rtol=0, atol=1e-13)


# ---------------------------------------------------------------------------------------------
# bad q
# ---------------------------------------------------------------------------------------------


def _chain3():
    return Chain([DHRow(), DHRow(alpha=-PI / 2), DHRow(a=0.4)])


@pytest.mark.parametrize("method", ["frames", "fk", "link_transforms", "check_q"])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("container", ["list", "array", "batch"])
def test_q_non_finite_rejected(method, bad, container):
    """Property: NaN/inf anywhere in q → ValueError naming q and 'finite' (single fast path,
    array path and batch path)."""
    fn = getattr(_chain3(), method)
    q = [0.1, bad, 0.3]
    if container == "array":
        q = np.array(q)
    elif container == "batch":
        q = np.array([[0.0, 0.0, 0.0], q])
    with pytest.raises(ValueError, match=r"^q must be finite"):
        fn(q)


@pytest.mark.parametrize("method", ["frames", "fk", "link_transforms", "check_q"])
def test_q_wrong_length_exact_message(method):
    """Spec: a 3-joint chain given 2 values → exactly "q has 2 values; this chain has 3 joints"
    (list, tuple and array); 4 values likewise."""
    fn = getattr(_chain3(), method)
    for q in ([0.1, 0.2], (0.1, 0.2), np.array([0.1, 0.2])):
        with pytest.raises(ValueError) as info:
            fn(q)
        assert str(info.value) == "q has 2 values; this chain has 3 joints"
    with pytest.raises(ValueError) as info:
        fn([0.0] * 4)
    assert str(info.value) == "q has 4 values; this chain has 3 joints"


@pytest.mark.parametrize("method", ["frames", "fk", "link_transforms", "check_q"])
@pytest.mark.parametrize("shape", [(5, 2), (2, 3, 4), (3, 1)])
def test_q_batch_wrong_width_names_shape(method, shape):
    """Property: a batch whose last axis is not n → ValueError naming q and its shape."""
    with pytest.raises(ValueError, match=r"^q has shape " + re.escape(str(shape))):
        getattr(_chain3(), method)(np.zeros(shape))


@pytest.mark.parametrize("method", ["frames", "fk", "link_transforms", "check_q"])
@pytest.mark.parametrize("q", [0.5, np.float64(0.5), np.array(0.5), 3], ids=str)
def test_q_scalar_rejected(method, q):
    """Property: a scalar q → ValueError naming q and 'scalar'."""
    with pytest.raises(ValueError, match=r"^q must have shape \(3,\).*scalar"):
        getattr(_chain3(), method)(q)


@pytest.mark.parametrize("method", ["frames", "fk", "link_transforms"])
@pytest.mark.parametrize("q", [["a", "b", "c"], [[0.0], 0.0, 0.0], "abc", {"q1": 0.0}], ids=str)
def test_q_non_numeric_rejected(method, q):
    """Property: non-numeric q → ValueError naming q ('numeric')."""
    with pytest.raises(ValueError, match=r"^q must be numeric"):
        getattr(_chain3(), method)(q)


# ---------------------------------------------------------------------------------------------
# rigidity, workspace reuse
# ---------------------------------------------------------------------------------------------


@FAST
@given(data=chains(), qseed=st.integers(0, 2**32 - 1), N=st.integers(1, 40))
def test_every_frame_is_rigid(data, qseed, N):
    """Property: every frame's rotation block is orthonormal with det +1 (1e-13) and every
    bottom row is exactly [0 0 0 1], over random batches of random chains."""
    chain, rows, _, _ = data
    Q = np.random.default_rng(qseed).uniform(-10, 10, (N, len(rows)))
    assert_rigid(chain.frames(Q))
    assert_rigid(chain.fk(Q))
    assert_rigid(chain.frames(Q[0]))


def test_workspace_reuse_does_not_leak_between_calls():
    """Oracle: the vectorized reference chain for each call. Calling frames / fk repeatedly on
    one chain with different batch sizes (larger, smaller, a batch of one, a 3-D batch) gives
    correct results every time, and results already returned are not modified by later calls
    (they are not views of the scratch workspace)."""
    rng = np.random.default_rng(22)
    for convention in CONVENTIONS:
        rows = random_rows(rng, 6)
        base, tool = random_rigid(rng), random_rigid(rng)
        chain = Chain(rows, convention=convention, base=base, tool=tool)
        kept = []
        for N in [dh._BLOCK + 5, 7, 1, 300, 3, dh._BLOCK, 2]:
            Q = rng.uniform(-3, 3, (N, 6))
            ref = reference_frames_batch(rows, convention, Q, base)
            F = chain.frames(Q)
            K = chain.fk(Q)
            np.testing.assert_allclose(F, ref, rtol=0, atol=1e-13)
            np.testing.assert_allclose(K, ref[:, -1] @ tool, rtol=0, atol=1e-13)
            kept.append((F, F.copy(), K, K.copy()))
        Q3 = rng.uniform(-3, 3, (2, 5, 6))
        ref3 = reference_frames_batch(rows, convention, Q3.reshape(-1, 6), base)
        np.testing.assert_allclose(chain.frames(Q3).reshape(-1, 7, 4, 4), ref3, rtol=0,
                                   atol=1e-13)
        for F, F0, K, K0 in kept:
            np.testing.assert_array_equal(F, F0)
            np.testing.assert_array_equal(K, K0)


def test_two_chains_do_not_share_workspace():
    """Property: interleaved batch calls on two chains (different n, conventions) each stay
    correct (oracle: the reference chain)."""
    rng = np.random.default_rng(23)
    rows_a, rows_b = random_rows(rng, 2), random_rows(rng, 7)
    a, b = Chain(rows_a), Chain(rows_b, convention="standard")
    for N in (10, 4, 25):
        Qa, Qb = rng.uniform(-3, 3, (N, 2)), rng.uniform(-3, 3, (N + 1, 7))
        Fa = a.frames(Qa)
        Fb = b.frames(Qb)
        np.testing.assert_allclose(Fa, reference_frames_batch(rows_a, "modified", Qa), atol=1e-13)
        np.testing.assert_allclose(Fb, reference_frames_batch(rows_b, "standard", Qb), atol=1e-13)


# ---------------------------------------------------------------------------------------------
# table
# ---------------------------------------------------------------------------------------------


def test_table_prints_lecture_rrr():
    """Oracle: the lecture's RRR table ("1단계"):
        i  α_{i-1}  a_{i-1}  d_i  θ_i
        1  0        0        0    q1
        2  -π/2     0        0    q2
        3  0        l        0    q3
    (l = 0.4), row by row."""
    table = Chain(rrr_rows(0.4)).table()
    assert "-π/2" in table
    for name in ("q1", "q2", "q3"):
        assert name in table
    lines = table.splitlines()
    assert lines[0].split() == ["i", "α_{i-1}", "a_{i-1}", "d_i", "θ_i"]
    assert [line.split() for line in lines[1:]] == [
        ["1", "0", "0", "0", "q1"],
        ["2", "-π/2", "0", "0", "q2"],
        ["3", "0", "0.4", "0", "q3"],
    ]


def test_table_offsets_prismatic_and_standard():
    """Oracle: hand-written expected cells. A revolute offset prints as 'q1 + π/2', a
    prismatic joint puts q_i in the d column ('q2 + 0.1'), and the standard convention prints
    the columns θ_i, d_i, a_i, α_i."""
    rows = [DHRow(theta=PI / 2), DHRow(d=0.1, alpha=PI, joint="prismatic")]
    lines = Chain(rows).table().splitlines()
    assert "q1 + π/2" in lines[1]
    assert lines[2].split()[:3] == ["2", "π", "0"] and "q2 + 0.1" in lines[2]
    std = Chain(rows, convention="standard").table().splitlines()
    assert std[0].split() == ["i", "θ_i", "d_i", "a_i", "α_i"]
    assert std[2].split() == ["2", "0", "q2", "+", "0.1", "0", "π"]


def test_one_chain_shared_by_threads_gives_each_the_right_frames():
    """Property: a Chain is a value; threads calling it at once (numpy releases the GIL) get
    the same frames as one thread does (oracle: the single-threaded result)."""
    from concurrent.futures import ThreadPoolExecutor

    from lab import robots

    chain = robots.panda()
    rng = np.random.default_rng(7)
    batches = [rng.uniform(-PI, PI, size=(2 * dh._BLOCK + 5, 7)) for _ in range(4)]
    expected = [chain.frames(q) for q in batches]
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda k: chain.frames(batches[k % 4]), range(24)))
    for k, got in enumerate(results):
        np.testing.assert_array_equal(got, expected[k % 4])


@pytest.mark.parametrize("kwargs, field", [
    ({"alpha": "1.5"}, "alpha"), ({"a": True}, "a"), ({"qlim": "12"}, "qlim"),
    ({"qlim": {0: 1, 2: 3}}, "qlim"),
])
def test_dhrow_refuses_strings_booleans_and_odd_qlims(kwargs, field):
    """A DH parameter is a real number and qlim a (lower, upper) pair, nothing coerced."""
    with pytest.raises(ValueError, match=rf"^DHRow {field} must be"):
        DHRow(**kwargs)
