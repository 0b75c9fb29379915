"""lab.jacobian: the geometric Jacobian from the DH frames, held to MuJoCo column by column.

Oracles: MuJoCo's ``mj_jacSite`` / ``mj_jac`` on models compiled from ``mjcf_from_chain`` (60
random chains of both conventions, revolute and prismatic) and on the shipped Panda; a central
finite difference of MuJoCo's site poses; the lecture's RRR formula ⁰r_0P differentiated by hand
(:func:`lab.jacobian.rrr_jacobian`) and its determinant; linear algebra (det, SVD) for the
manipulability and the null space.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from lab import robots, testing
from lab.dh import Chain, DHRow
from lab.jacobian import (
    geometric_jacobian,
    manipulability,
    null_space,
    rrr_det_jacobian,
    rrr_jacobian,
)
from lab.mjcf import mjcf_from_chain
from lab.sim import Sim

TOL = 1e-12
L, L3 = robots.RRR_L, robots.RRR_L3


def random_chain(seed: int) -> tuple[Chain, list | None]:
    """A random chain of 1–7 rows (either convention, ~30 % prismatic joints, DH values that
    are sometimes exactly 0 or ±π/2, optional base and tool) and optional body frames (bodies
    that are not DH frames, as in a model written by hand; the sites do not move)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 8))

    def angle():
        return float(rng.choice([0.0, math.pi / 2, -math.pi / 2, rng.uniform(-math.pi, math.pi)]))

    def length():
        return float(rng.choice([0.0, rng.uniform(-0.5, 0.5)]))

    rows = [DHRow(alpha=angle(), a=length(), d=length(), theta=angle(),
                  joint="prismatic" if rng.random() < 0.3 else "revolute") for _ in range(n)]
    convention = ("modified", "standard")[seed % 2]
    base = testing.random_rigid(rng, scale=0.5) if rng.random() < 0.4 else None
    tool = testing.random_rigid(rng, scale=0.3) if rng.random() < 0.5 else None
    body_frames = list(testing.random_rigid(rng, (n,), 0.2)) if rng.random() < 0.3 else None
    return Chain(rows, convention=convention, base=base, tool=tool), body_frames


def mujoco_jacobian(sim: Sim, site: str, q) -> np.ndarray:
    """[jacp; jacr] of ``mj_jacSite`` at ``site`` (6, nv)."""
    return np.vstack(sim.site_jacobian(site, q))


def assert_columns(J, J_mj, where: str, tol: float = TOL):
    for i in range(J.shape[-1]):
        err = float(np.max(np.abs(J[:, i] - J_mj[:, i])))
        assert err <= tol, f"{where}: column {i + 1} (joint q{i + 1}) differs by {err:.3g}"


def site_names(chain: Chain) -> list[str]:
    return chain.frame_names + ([chain.tool_name] if chain.tool is not None else [])


def point_of(chain: Chain, site: str):
    return "end" if site == chain.tool_name else site


@pytest.mark.timeout(60)
@pytest.mark.parametrize("seed", range(60))
def test_random_chains_match_mj_jacsite_column_by_column(seed):
    """Oracle: MuJoCo's mj_jacSite at every site (B0 … Bn and the tool) of the model that
    mjcf_from_chain compiles from a random chain, at 4 random configurations (one with
    q = 0), column by column to 1e-12, one configuration at a time and as a batch. Both
    conventions: the modified one takes joint i's axis from B_i, the standard one from
    B_{i-1}."""
    chain, body_frames = random_chain(seed)
    sim = Sim(mjcf_from_chain(chain, name="random", body_frames=body_frames))
    rng = np.random.default_rng(1000 + seed)
    qs = robots.random_q(chain, 4, rng)
    qs[0] = 0.0
    for site in site_names(chain):
        batch = geometric_jacobian(chain, qs, point_of(chain, site))  # the vectorized path
        assert batch.shape == (4, 6, chain.n)
        for q, J_batch in zip(qs, batch, strict=True):
            J = geometric_jacobian(chain, q, point_of(chain, site))   # one configuration
            assert J.shape == (6, chain.n)
            J_mj = mujoco_jacobian(sim, site, q)
            where = f"seed {seed} ({chain.convention}, {chain.joint_types}) site {site}"
            assert_columns(J, J_mj, where)
            assert_columns(J_batch, J_mj, where + " (batch)")


def test_panda_matches_mj_jacsite_at_every_frame():
    """Oracle: mj_jacSite on the shipped models/panda.xml at B0 … B7 and the flange, at 10
    random configurations, column by column to 1e-12."""
    chain = robots.panda()
    sim = Sim(robots.model_path("panda"))
    for q in robots.random_q(chain, 10, np.random.default_rng(7)):
        for site in site_names(chain):
            assert_columns(geometric_jacobian(chain, q, point_of(chain, site)),
                           mujoco_jacobian(sim, site, q), f"panda {site}")


@pytest.mark.parametrize("name", ["rrr", "scara", "stanford"])
def test_a_point_fixed_in_the_end_frame_matches_mj_jac(name):
    """Oracle: MuJoCo's mj_jac at a world point on the end body: a point given by its B_n
    coordinates ⁿr_nP moves with B_n. (On the RRR, (l3, 0, 0) is P itself.)"""
    chain = robots.robot(name)
    sim = Sim(robots.model_path(name))
    end_site = sim.site_names.index(f"B{chain.n}")
    body = int(sim.model.site_bodyid[end_site])
    rng = np.random.default_rng(3)
    for q in robots.random_q(chain, 5, rng):
        v = rng.uniform(-0.3, 0.3, 3)
        sim.set_q(q)
        mujoco.mj_comPos(sim.model, sim.data)
        D_0n = chain.frames(q)[-1]
        point = D_0n[:3, :3] @ v + D_0n[:3, 3]
        jacp, jacr = np.zeros((3, sim.model.nv)), np.zeros((3, sim.model.nv))
        mujoco.mj_jac(sim.model, sim.data, jacp, jacr, point, body)
        assert_columns(geometric_jacobian(chain, q, v), np.vstack([jacp, jacr]), name)
    q = np.array(robots.RRR_Q)
    rrr = robots.rrr()
    np.testing.assert_array_equal(geometric_jacobian(rrr, q, [L3, 0.0, 0.0]),
                                  geometric_jacobian(rrr, q, "P"))


@pytest.mark.parametrize("name", ["rrr", "stanford", "panda"])
def test_central_difference_of_mujoco_site_motion(name):
    """Oracle: a central finite difference of MuJoCo's site pose, h = 1e-6: the site's
    position change / 2h for J_v, the rotation vector of A(q + h e_i) A(q − h e_i)ᵀ / 2h for J_ω
    (truncation O(h²) ~ 1e-12, rounding ~ 1e-10: to 1e-8)."""
    chain = robots.robot(name)
    sim = Sim(robots.model_path(name))
    site = chain.tool_name if chain.tool is not None else f"B{chain.n}"
    h = 1e-6
    for q in robots.random_q(chain, 3, np.random.default_rng(11)):
        J = geometric_jacobian(chain, q)
        for i in range(chain.n):
            dq = np.zeros(chain.n)
            dq[i] = h
            plus, minus = sim.site_poses([site], q + dq)[0], sim.site_poses([site], q - dq)[0]
            v = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
            turn = plus[:3, :3] @ minus[:3, :3].T
            omega = np.array([turn[2, 1] - turn[1, 2], turn[0, 2] - turn[2, 0],
                              turn[1, 0] - turn[0, 1]]) / 2 / (2 * h)  # small angle: skew part
            np.testing.assert_allclose(J[:3, i], v, rtol=0, atol=1e-8, err_msg=f"{name} v q{i+1}")
            np.testing.assert_allclose(J[3:, i], omega, rtol=0, atol=1e-8,
                                       err_msg=f"{name} ω q{i+1}")


def test_rrr_analytic_jacobian_equals_the_geometric_one():
    """Oracle: the lecture's ⁰r_0P = [c1 ρ, s1 ρ, −h] differentiated by hand (rrr_jacobian)
    against the geometric construction's linear rows, batched (1000 q, several l, l3), to 1e-12;
    and det J = l l3 sin q3 (l c2 + l3 c23) against numpy's det."""
    rng = np.random.default_rng(5)
    q = rng.uniform(-math.pi, math.pi, (1000, 3))
    for l, l3 in ((L, L3), (0.5, 0.2), (0.3, 0.3)):
        J = rrr_jacobian(q, l, l3)
        assert J.shape == (1000, 3, 3)
        np.testing.assert_allclose(J, geometric_jacobian(robots.rrr(l, l3), q)[:, :3],
                                   rtol=0, atol=TOL)
        np.testing.assert_allclose(rrr_det_jacobian(q, l, l3), np.linalg.det(J),
                                   rtol=0, atol=TOL)


def test_rrr_singular_configurations_lose_rank():
    """Oracle: the rank of MuJoCo's jacp at P (SVD): at sin q3 = 0 (elbow straight or folded)
    and where l c2 + l3 c23 = 0 (P on the z_0 axis) the 3×3 J_v has rank 2, and det J is 0."""
    sim = Sim(robots.model_path("rrr"))
    # P on the z_0 axis: l c2 + l3 c23 = 0; with q3 = π/2 that is l c2 = l3 s2, q2 = atan2(l, l3)
    singular = [(0.3, 0.4, 0.0), (0.3, 0.4, math.pi), (-1.0, math.atan2(L, L3), math.pi / 2)]
    for q in singular:
        jacp, _ = sim.site_jacobian("P", q)
        s = np.linalg.svd(jacp, compute_uv=False)
        assert s[2] < 1e-12 < s[1], (q, s)
        assert abs(rrr_det_jacobian(q, L, L3)) < 1e-12
        assert manipulability(geometric_jacobian(robots.rrr(), q)[:3]) < 1e-12


def test_batches_and_shapes():
    """Oracle: the same function one configuration at a time: a (2, 5, n) batch gives
    (2, 5, 6, n) equal to the loop; a frame before the end has zero columns for the joints
    after it (they do not move it), and B0's Jacobian is zero."""
    chain = robots.panda()
    q = robots.random_q(chain, 10, np.random.default_rng(2)).reshape(2, 5, chain.n)
    J = geometric_jacobian(chain, q)
    assert J.shape == (2, 5, 6, chain.n)
    for idx in np.ndindex(2, 5):
        # one configuration is computed from Chain.frames, a batch column by column: rounding
        np.testing.assert_allclose(J[idx], geometric_jacobian(chain, q[idx]), rtol=0, atol=1e-14)
    J3 = geometric_jacobian(chain, q, "B3")
    assert np.all(J3[..., 3:] == 0.0) and np.any(J3[..., :3] != 0.0)
    assert np.all(geometric_jacobian(chain, q, "B0") == 0.0)
    np.testing.assert_array_equal(geometric_jacobian(chain, q, "flange"), J)
    assert geometric_jacobian(chain, np.zeros((0, chain.n))).shape == (0, 6, chain.n)
    assert geometric_jacobian(chain, np.zeros((3, 0, chain.n))).shape == (3, 0, 6, chain.n)


def test_manipulability_is_the_root_of_det_j_jt():
    """Oracle: numpy's det of J Jᵀ for random (m ≤ n) batches, |det J| for square ones, 0 for
    m > n; and for the RRR's J_v, |l l3 sin q3 (l c2 + l3 c23)|."""
    rng = np.random.default_rng(4)
    for m, n in ((3, 3), (3, 7), (6, 7), (2, 5)):
        J = rng.normal(size=(20, m, n))
        det = np.linalg.det(J @ np.swapaxes(J, 1, 2))
        np.testing.assert_allclose(manipulability(J), np.sqrt(det), rtol=1e-10, atol=0)
    J = rng.normal(size=(4, 3, 3))
    np.testing.assert_allclose(manipulability(J), np.abs(np.linalg.det(J)), rtol=1e-12)
    assert np.all(manipulability(rng.normal(size=(4, 6, 3))) == 0.0)
    q = rng.uniform(-math.pi, math.pi, (50, 3))
    np.testing.assert_allclose(manipulability(rrr_jacobian(q, L, L3)),
                               np.abs(rrr_det_jacobian(q, L, L3)), rtol=1e-9, atol=1e-15)


def test_panda_null_space_is_a_self_motion_in_mujoco():
    """Oracle: MuJoCo. N = null_space(J) of the Panda's 6×7 Jacobian at the flange is one unit
    column with MuJoCo's [jacp; jacr] N = 0 (1e-12); moving q by ε N keeps the flange pose to
    O(ε²) (ε = 1e-4: within 1e-7 m and rad), while a step of ε along any joint moves it."""
    chain = robots.panda()
    sim = Sim(robots.model_path("panda"))
    q = robots.lecture_q(chain)
    N = null_space(geometric_jacobian(chain, q))
    assert N.shape == (7, 1)
    np.testing.assert_allclose(N.T @ N, np.eye(1), atol=1e-12)
    np.testing.assert_allclose(mujoco_jacobian(sim, "flange", q) @ N, 0.0, atol=TOL)
    eps = 1e-4
    D0, D1 = sim.site_poses(["flange"], q)[0], sim.site_poses(["flange"], q + eps * N[:, 0])[0]
    assert np.max(np.abs(D1 - D0)) < 1e-7
    assert np.max(np.abs(sim.site_poses(["flange"], q + eps * np.eye(7)[1])[0] - D0)) > 1e-5
    assert null_space(geometric_jacobian(chain, q)[:3]).shape == (7, 4)


@pytest.mark.parametrize("call, message", [
    (lambda: geometric_jacobian(robots.rrr(), [0.1, 0.2]),
     "q has 2 values; this chain has 3 joints"),
    (lambda: geometric_jacobian(robots.rrr(), [0.1, np.nan, 0.0]), "q must be finite"),
    (lambda: geometric_jacobian(robots.rrr(), [0.1, 0.2, 0.3], "B7"),
     "point must be one of 'end', 'B0', 'B1', 'B2', 'B3', 'P' or a 3-vector in B3; got 'B7'"),
    (lambda: geometric_jacobian(robots.rrr(), [0.1, 0.2, 0.3], [1.0, 2.0]),
     r"point must be a frame name or a 3-vector in B3 \(shape \(3,\)\); got shape \(2,\)"),
    (lambda: geometric_jacobian("rrr", [0.1, 0.2, 0.3]), "chain must be a lab.dh.Chain; got str"),
    (lambda: rrr_jacobian([0.1, 0.2], L, L3), r"q has 2 values; the RRR has 3 joints"),
    (lambda: rrr_jacobian([0.1, 0.2, 0.3], -0.4, L3), "l must be a positive length"),
    (lambda: rrr_det_jacobian([0.1, 0.2, 0.3], L, "0.3"), "l3 must be a positive length"),
    (lambda: manipulability([1.0, 2.0]), r"J must have shape \(m, n\) or \(\.\.\., m, n\)"),
    (lambda: null_space(np.zeros((2, 6, 7))), r"J must be one matrix of shape \(m, n\)"),
])
def test_bad_input_names_the_argument(call, message):
    with pytest.raises(ValueError, match=message):
        call()
