"""lab.ik: every RRR solution checked in MuJoCo, the degenerate cases by the geometry, and the
numerical solvers on the 7-DOF Panda.

Oracles: MuJoCo's forward kinematics (site P of models/rrr.xml, or of a model compiled by
mjcf_from_chain, and the Panda's flange site) for every returned solution; the workspace's
geometry (the shell |l − l3| ≤ |p| ≤ l + l3, the z_0 axis) for the number of solutions; the
quaternion of lab.testing for the rotation vector; linear algebra (the normal equations, the
pseudo-inverse) for the steps.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from lab import robots, testing
from lab.ik import (
    dls_step,
    newton_step,
    pose_error,
    rrr_ik,
    rrr_ik_batch,
    rrr_lengths,
    solve_ik,
)
from lab.jacobian import geometric_jacobian, null_space
from lab.mjcf import mjcf_from_chain
from lab.rotations import rotation_angle
from lab.sim import Sim

L, L3 = robots.RRR_L, robots.RRR_L3
REACH = 1e-10


@pytest.fixture(scope="module")
def rrr_sim():
    return Sim(robots.model_path("rrr"))


def reached(sim: Sim, q) -> np.ndarray:
    """MuJoCo's site P for each solution q (k, 3): (k, 3)."""
    q = np.asarray(q, dtype=float).reshape(-1, 3)
    return sim.site_poses(["P"], q)[:, 0, :3, 3] if len(q) else np.zeros((0, 3))


def random_points(rng, count, r_lo, r_hi):
    """Points with |p| uniform in [r_lo, r_hi] in uniformly random directions."""
    u = rng.normal(size=(count, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    return u * rng.uniform(r_lo, r_hi, (count, 1))


@pytest.mark.parametrize("l, l3", [(L, L3), (0.5, 0.2), (0.25, 0.35)])
def test_every_solution_reaches_p_in_mujoco_and_counts_match_the_geometry(l, l3):
    """Oracle: MuJoCo (site P after placing each solution) reaches p to 1e-10, and the
    geometry: 4 distinct solutions strictly inside the shell |l − l3| < |p| < l + l3, none
    outside (points from the whole ball of radius 1.3 (l + l3), not from forward kinematics)."""
    chain = robots.rrr(l, l3)
    sim = Sim(mjcf_from_chain(chain, name="rrr_ik"))
    rng = np.random.default_rng(int(100 * l + 10 * l3))
    points = random_points(rng, 300, 0.0, 1.3 * (l + l3))
    for p in points:
        r = float(np.linalg.norm(p))
        sol = rrr_ik(chain, p)
        inside = abs(l - l3) < r < l + l3
        assert len(sol) == (4 if inside else 0), (p, r, sol.case)
        assert sol.case == ("regular" if inside else "unreachable")
        assert sol.q.shape == (len(sol), 3)
        if inside:
            err = np.linalg.norm(reached(sim, sol.q) - p, axis=1)
            assert np.max(err) <= REACH, (p, err)
            assert min(np.max(np.abs(a - b)) for a, b in itertools.combinations(sol.q, 2)) > 1e-6


def test_the_four_branches_are_shoulder_times_elbow(rrr_sim):
    """Oracle: the geometry of each branch, read off MuJoCo's frames. Rows 0, 1 have the
    shoulder in front (x_1 of site B1 points towards P's direction in the x-y plane), rows 2, 3
    turned round (x_1 points away); in each pair sin q3 takes both signs. Joint 2's axis meets
    joint 1's, so a back solution (q1 + π, π − q2, −q3) puts the elbow (site B3) where a front
    one does, with the links turned over (z_3 reversed): rows 0 and 3, rows 1 and 2. Every
    angle is in (−π, π]."""
    p = np.array([0.35, -0.2, 0.25])
    sol = rrr_ik(robots.rrr(), p)
    assert sol.case == "regular" and len(sol) == 4
    assert np.all((sol.q > -math.pi) & (sol.q <= math.pi))
    poses = rrr_sim.site_poses(["B1", "B3"], sol.q)
    front = poses[:, 0, :2, 0] @ p[:2]
    assert front[0] > 0 and front[1] > 0 and front[2] < 0 and front[3] < 0, front
    assert np.sin(sol.q[0, 2]) > 0 > np.sin(sol.q[1, 2])
    assert np.sin(sol.q[2, 2]) > 0 > np.sin(sol.q[3, 2])
    elbow, z3 = poses[:, 1, :3, 3], poses[:, 1, :3, 2]
    for i, j in ((0, 3), (1, 2)):
        np.testing.assert_allclose(elbow[i], elbow[j], atol=1e-12)
        np.testing.assert_allclose(z3[i], -z3[j], atol=1e-12)
    assert np.linalg.norm(elbow[0] - elbow[1]) > 0.1


@pytest.mark.parametrize("l, l3", [(L, L3), (0.3, 0.45)])
def test_boundary_points_have_two_solutions(l, l3):
    """Oracle: the geometry: on the outer sphere |p| = l + l3 (the arm stretched, q3 = 0) and
    the inner one |p| = |l − l3| (folded, q3 = π) the elbow branches coincide: 2 solutions,
    both reaching p in MuJoCo to 1e-10."""
    chain = robots.rrr(l, l3)
    sim = Sim(mjcf_from_chain(chain, name="rrr_ik"))
    rng = np.random.default_rng(8)
    for radius, q3 in ((l + l3, 0.0), (abs(l - l3), math.pi)):
        for p in random_points(rng, 20, radius, radius):
            if np.hypot(p[0], p[1]) < 1e-3:
                continue
            sol = rrr_ik(chain, p)
            assert (sol.case, len(sol)) == ("boundary", 2), (p, sol)
            np.testing.assert_allclose(np.abs(sol.q[:, 2]), q3, atol=1e-12)
            assert np.max(np.linalg.norm(reached(sim, sol.q) - p, axis=1)) <= REACH


def test_on_the_z0_axis_q1_is_free(rrr_sim):
    """Oracle: MuJoCo: for P on the z_0 axis (x = y = 0) the case says so, q1 is named free,
    the 2 returned rows (elbow ±, q1 = 0) reach p, and so do they with any other q1; at the
    poles of the shell (on the axis and on the boundary) there is 1 row."""
    chain = robots.rrr()
    for z in (0.5, -0.3, 0.2):
        p = np.array([0.0, 0.0, z])
        sol = rrr_ik(chain, p)
        assert (sol.case, len(sol), sol.free) == ("on_z0_axis", 2, ("q1",))
        assert np.all(sol.q[:, 0] == 0.0)
        for q1 in (0.0, 1.0, -2.5, math.pi):
            q = sol.q.copy()
            q[:, 0] = q1
            assert np.max(np.linalg.norm(reached(rrr_sim, q) - p, axis=1)) <= REACH
    for z in (L + L3, -(L + L3), L - L3, L3 - L):
        sol = rrr_ik(chain, [0.0, 0.0, z])
        assert (sol.case, len(sol)) == ("on_z0_axis", 1)
        assert np.linalg.norm(reached(rrr_sim, sol.q)[0] - [0, 0, z]) <= REACH


def test_equal_links_at_the_shoulder_leave_q1_and_q2_free():
    """Oracle: MuJoCo: with l = l3 the folded arm (q3 = π) puts P on the shoulder whatever q1
    and q2; rrr_ik names both free and its one row reaches p = 0."""
    chain = robots.rrr(0.3, 0.3)
    sim = Sim(mjcf_from_chain(chain, name="rrr_equal"))
    sol = rrr_ik(chain, [0.0, 0.0, 0.0])
    assert (sol.case, len(sol), sol.free) == ("on_z0_axis", 1, ("q1", "q2"))
    for q1, q2 in ((0.0, 0.0), (0.7, -1.2), (-2.0, 2.9)):
        q = sol.q.copy()
        q[:, :2] = q1, q2
        assert np.linalg.norm(reached(sim, q)[0]) <= REACH


def test_unreachable_points_have_no_rows():
    """Oracle: the geometry: just outside the outer sphere, inside the inner one and at the
    origin (l ≠ l3) there is no solution; the rows keep their shape (0, 3)."""
    chain = robots.rrr()
    for p in ([0.7 + 1e-9, 0.0, 0.0], [0.0, 0.05, 0.05], [0.0, 0.0, 0.0], [3.0, -2.0, 1.0]):
        sol = rrr_ik(chain, p)
        assert (sol.case, sol.q.shape, sol.free) == ("unreachable", (0, 3), ())


def test_batch_equals_one_point_at_a_time():
    """Oracle: rrr_ik itself, point by point: rrr_ik_batch's valid rows, in order, and cases
    (regular, boundary, on the axis, unreachable mixed in one batch of shape (2, 3, 3))."""
    chain = robots.rrr()
    points = np.array([[0.3, 0.2, 0.1], [0.7, 0.0, 0.0], [0.0, 0.0, 0.5],
                       [1.0, 0.0, 0.0], [0.0, 0.1, 0.0], [-0.2, 0.1, -0.4]]).reshape(2, 3, 3)
    batch = rrr_ik_batch(chain, points)
    assert batch.q.shape == (2, 3, 4, 3) and batch.valid.shape == (2, 3, 4)
    for idx in np.ndindex(2, 3):
        one = rrr_ik(chain, points[idx])
        assert batch.case[idx] == one.case
        np.testing.assert_array_equal(batch.q[idx][batch.valid[idx]], one.q)
        assert np.all(np.isnan(batch.q[idx][~batch.valid[idx]]))


def test_a_base_moves_the_target_with_the_arm():
    """Oracle: MuJoCo with the base in the model (mjcf_from_chain): p in the world frame."""
    base = testing.random_rigid(np.random.default_rng(1), scale=0.5)
    chain = robots.rrr()
    moved = type(chain)(chain.rows, base=base, tool=chain.tool, tool_name="P")
    assert rrr_lengths(moved) == (L, L3)
    sim = Sim(mjcf_from_chain(moved, name="rrr_base"))
    p = base[:3, :3] @ [0.3, 0.2, 0.1] + base[:3, 3]
    sol = rrr_ik(moved, p)
    assert len(sol) == 4
    assert np.max(np.linalg.norm(reached(sim, sol.q) - p, axis=1)) <= REACH


# ---------------------------------------------------------------------------------------------
# the numerical solvers
# ---------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def panda_sim():
    return Sim(robots.model_path("panda"))


@pytest.mark.parametrize("method", ["newton", "dls"])
def test_panda_position_and_pose_targets_converge_in_mujoco(method, panda_sim):
    """Oracle: MuJoCo's flange site at the returned q: the target position to 1e-10 m, the
    target pose to 1e-10 m and rad (targets: the flange at random q*, started 0.3 rad away);
    the history starts at the first residual and ends at the reported one, below tol."""
    chain = robots.panda()
    rng = np.random.default_rng(21)
    for q_star in robots.random_q(chain, 3, rng):
        q0 = q_star + rng.uniform(-0.3, 0.3, chain.n)
        D_star = chain.fk(q_star)
        res = solve_ik(chain, D_star[:3, 3], q0, method)
        assert res.converged and res.residual <= 1e-10 and res.method == method
        assert res.history.shape == (res.iterations + 1,) and res.history[-1] == res.residual
        assert res.history[0] > 1e-3
        flange = panda_sim.site_poses(["flange"], res.q)[0]
        assert np.linalg.norm(flange[:3, 3] - D_star[:3, 3]) <= 1e-10
        res = solve_ik(chain, D_star, q0, method)
        assert res.converged, res
        flange = panda_sim.site_poses(["flange"], res.q)[0]
        assert np.linalg.norm(flange[:3, 3] - D_star[:3, 3]) <= 1e-10
        assert rotation_angle(flange[:3, :3], D_star[:3, :3]) <= 1e-10


def test_panda_redundancy_the_null_space_moves_the_elbow_not_the_flange(panda_sim):
    """Oracle: MuJoCo. At a pose solution the Panda's 6×7 Jacobian has a one-dimensional null
    space N (J N = 0 with MuJoCo's jacSite, 1e-12); q + t N for a finite t, pulled back onto
    the pose by solve_ik, is a second solution with the same flange pose in MuJoCo but a
    different elbow (site B4) — the self-motion of a redundant arm."""
    chain = robots.panda()
    q_star = robots.lecture_q(chain)
    D_star = chain.fk(q_star)
    res = solve_ik(chain, D_star, q_star + 0.2, "dls")
    assert res.converged
    J = geometric_jacobian(chain, res.q)
    N = null_space(J)
    assert N.shape == (7, 1)
    jacp, jacr = panda_sim.site_jacobian("flange", res.q)
    np.testing.assert_allclose(np.vstack([jacp, jacr]) @ N, 0.0, atol=1e-12)
    other = solve_ik(chain, D_star, res.q + 0.3 * N[:, 0], "newton")
    assert other.converged
    a, b = panda_sim.site_poses(["flange", "B4"], res.q), panda_sim.site_poses(["flange", "B4"],
                                                                              other.q)
    assert np.max(np.abs(a[0] - b[0])) <= 1e-9
    assert np.linalg.norm(a[1, :3, 3] - b[1, :3, 3]) > 1e-2


def test_not_converging_is_reported_not_raised():
    """Oracle: the geometry: a target 2 m from the RRR's shoulder is out of reach (l + l3 =
    0.7 m), so no method converges; the result says so after max_iter updates, and DLS's
    iterate stays finite."""
    chain = robots.rrr()
    for method in ("newton", "dls"):
        res = solve_ik(chain, [2.0, 0.0, 0.0], [0.1, 0.2, 0.3], method, max_iter=25)
        assert not res.converged and res.iterations == 25 and res.history.shape == (26,)
        assert res.residual >= 2.0 - 0.7 - 1e-9 and np.all(np.isfinite(res.q))


def test_dls_is_bounded_near_a_singularity_where_newton_is_not():
    """Oracle: linear algebra: the DLS step solves the normal equations (JᵀJ + λ²I) Δq = Jᵀ e
    and its length is at most ‖e‖ / (2λ); at the RRR nearly stretched (q3 = 1e-8) the
    Newton step J⁺ e is the least-squares solution (numpy's lstsq) and is huge."""
    chain = robots.rrr()
    q = np.array([0.2, 0.3, 1e-8])
    J = geometric_jacobian(chain, q)[:3]
    e = np.array([0.01, -0.02, 0.015])
    lam = 1e-2
    step = dls_step(J, e, lam)
    np.testing.assert_allclose((J.T @ J + lam**2 * np.eye(3)) @ step, J.T @ e, atol=1e-14)
    assert np.linalg.norm(step) <= np.linalg.norm(e) / (2 * lam) + 1e-15
    newton = newton_step(J, e)
    np.testing.assert_allclose(newton, np.linalg.lstsq(J, e, rcond=None)[0], rtol=1e-6)
    assert np.linalg.norm(newton) > 100 * np.linalg.norm(step)


def test_pose_error_is_the_rotation_vector_of_the_remaining_turn():
    """Oracle: lab.testing.quaternion_matrix (quaternion → matrix, written independently): for
    a turn of θ u (θ up to π) applied in the world frame, pose_error returns [Δr; θ u]."""
    rng = np.random.default_rng(6)
    for theta in (0.0, 1e-9, 0.5, 2.0, math.pi - 1e-7, math.pi):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        turn = testing.quaternion_matrix([math.cos(theta / 2), *(math.sin(theta / 2) * u)])
        D = testing.random_rigid(rng)
        D_target = np.eye(4)
        D_target[:3, :3] = turn @ D[:3, :3]
        D_target[:3, 3] = D[:3, 3] + [0.1, -0.2, 0.3]
        e = pose_error(D_target, D)
        np.testing.assert_allclose(e[:3], [0.1, -0.2, 0.3], atol=1e-15)
        if theta > math.pi - 1e-6:  # θ u and −θ u are the same turn at θ = π
            assert min(np.linalg.norm(e[3:] - theta * u), np.linalg.norm(e[3:] + theta * u)) < 1e-7
        else:
            np.testing.assert_allclose(e[3:], theta * u, atol=1e-9)


@pytest.mark.parametrize("call, message", [
    (lambda: rrr_ik(robots.panda(), [0.1, 0.2, 0.3]),
     r"chain must be the lecture's RRR .*; got a modified chain of 7 joints"),
    (lambda: rrr_ik(robots.planar_rrr(), [0.1, 0.2, 0.3]), r"chain must be the lecture's RRR"),
    (lambda: rrr_ik(robots.rrr(), [0.1, 0.2]),
     r"p must be one point \(x, y, z\) in metres, shape \(3,\); got shape \(2,\)"),
    (lambda: rrr_ik(robots.rrr(), [0.1, np.inf, 0.0]), "p must be finite"),
    (lambda: rrr_ik_batch(robots.rrr(), np.zeros((4, 2))), r"p must be a point .*got shape"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2, 0.3], np.zeros(6)),
     "q has 6 values; this chain has 7 joints"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2], np.zeros(7)),
     r"target must be a position \(3,\) or a pose \(4, 4\); got shape \(2,\)"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2, 0.3], np.zeros(7), "gauss"),
     "method must be one of 'newton', 'dls'; got 'gauss'"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2, 0.3], np.zeros(7), tol=0),
     "tol must be a positive number; got 0"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2, 0.3], np.zeros(7), damping=-1.0),
     "damping must be a positive number"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2, 0.3], np.zeros(7), max_iter=2.5),
     "max_iter must be a whole number"),
    (lambda: solve_ik(robots.panda(), [0.1, 0.2, 0.3], np.zeros((2, 7))),
     r"q0 must be one configuration of shape \(7,\)"),
    (lambda: dls_step(np.eye(3), np.ones(2), 0.1), r"J must be \(m, n\) and e \(m,\)"),
])
def test_bad_input_names_the_argument(call, message):
    with pytest.raises(ValueError, match=message):
        call()
