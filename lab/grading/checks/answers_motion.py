"""The answer key of exercises 7 and 8 (the Jacobian, inverse kinematics): MuJoCo and geometry.

Used by ``test_ex7_jacobian.py`` and ``test_ex8_ik.py`` (and, being no check file, importable by
the lab's own tests):

- :func:`rrr_jacobian_key`: ``mj_jacSite``'s jacp of the RRR's site P, in B_0;
- :func:`table_jacobian_key`: [jacp; jacr] of site B<n> of the model that
  :func:`lab.mjcf.mjcf_from_chain` builds from a table of rows (α_{i-1}, a_{i-1}, d_i,
  θ_i offset, σ_i), in B_0 (:func:`chain_from_rows` reads such a table);
- :func:`random_tables`, :func:`random_q`: seeded random tables and configurations;
- :func:`solution_count`: how many RRR configurations reach a point (the workspace geometry);
- :func:`dls_key`: the damped least-squares step from its normal equations.

Models are compiled once per process (``functools.cache``), as in :mod:`.answers`.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np

from lab.dh import Chain, DHRow
from lab.grading.checks.answers import rng, rrr_sim
from lab.mjcf import mjcf_from_chain
from lab.robots import RRR_L, RRR_L3
from lab.sim import Sim

__all__ = ["EDGE", "SLIDE", "chain_from_rows", "dls_key", "random_q", "random_tables",
           "rrr_jacobian_key", "rrr_table", "solution_count", "table_jacobian_key"]

H = math.pi / 2
#: Prismatic joints move within ±this (m), so that no link passes through another's frame.
SLIDE = 0.3
#: A target is on the workspace boundary when ‖p‖ is within this of |l − l3| or l + l3 (m).
EDGE = 1e-9


def _in_base(sim: Sim, jac: np.ndarray) -> np.ndarray:
    """A world-frame Jacobian block (3, n) expressed in B_0 (site B0, at the current q)."""
    A_W0 = sim.site_poses(["B0"])[0, :3, :3]
    return A_W0.T @ jac


def rrr_jacobian_key(q, l: float = RRR_L, l3: float = RRR_L3) -> np.ndarray:
    """MuJoCo's jacp of the RRR's site P at q, in B_0: (3, 3)."""
    sim = rrr_sim(l, l3)
    jacp, _ = sim.site_jacobian("P", q=np.asarray(q, dtype=float))
    return _in_base(sim, jacp)


def chain_from_rows(rows) -> Chain:
    """The modified DH chain of a table (n, 5): (α_{i-1}, a_{i-1}, d_i, θ_i offset, σ_i)."""
    return Chain([DHRow(alpha=float(al), a=float(a), d=float(d), theta=float(th),
                        joint="prismatic" if sigma else "revolute",
                        qlim=(-SLIDE, SLIDE) if sigma else None)
                  for al, a, d, th, sigma in np.asarray(rows, dtype=float)])


@cache
def _table_sim(rows: tuple) -> Sim:
    return Sim(mjcf_from_chain(chain_from_rows(np.array(rows)), name="dh_table"))


def table_jacobian_key(rows, q) -> np.ndarray:
    """MuJoCo's [jacp; jacr] of site B<n> of the table's model at q, in B_0: (6, n)."""
    rows = np.asarray(rows, dtype=float)
    sim = _table_sim(tuple(map(tuple, rows)))
    jacp, jacr = sim.site_jacobian(f"B{len(rows)}", q=np.asarray(q, dtype=float))
    return np.vstack([_in_base(sim, jacp), _in_base(sim, jacr)])


def random_tables(name: str, sizes, prismatic: float = 0.3) -> list[np.ndarray]:
    """Random tables (n, 5), one per size: angles in [−π, π], lengths in [−0.5, 0.5] m, each
    row prismatic with probability ``prismatic``."""
    g = rng(name)
    tables = []
    for n in sizes:
        rows = np.column_stack([g.uniform(-math.pi, math.pi, n), g.uniform(-0.5, 0.5, n),
                                g.uniform(-0.5, 0.5, n), g.uniform(-math.pi, math.pi, n),
                                (g.random(n) < prismatic).astype(float)])
        tables.append(rows)
    return tables


def random_q(g: np.random.Generator, rows, bound: float = math.pi) -> np.ndarray:
    """A configuration of the table: angles in ±bound, slides in ±SLIDE."""
    sigma = np.asarray(rows)[:, 4].astype(bool)
    return np.where(sigma, g.uniform(-SLIDE, SLIDE, len(sigma)),
                    g.uniform(-bound, bound, len(sigma)))


def rrr_table(l: float = RRR_L) -> np.ndarray:
    """The lecture's RRR table (exercise 5) with σ = 0 on every row."""
    return np.array([[0.0, 0.0, 0.0, 0.0, 0.0], [-H, 0.0, 0.0, 0.0, 0.0], [0.0, l, 0.0, 0.0, 0.0]])


def solution_count(p, l: float, l3: float) -> int:
    """The number of RRR configurations that reach p (geometry): 4, 2 or 0."""
    r = float(np.linalg.norm(p))
    inner, outer = abs(l - l3), l + l3
    if abs(r - inner) <= EDGE or abs(r - outer) <= EDGE:
        return 2
    return 4 if inner < r < outer else 0


def dls_key(J, e, lam: float) -> np.ndarray:
    """Δq solving (JᵀJ + λ² I) Δq = Jᵀ e (for λ = 0 and a J of full row rank: Jᵀ (J Jᵀ)⁻¹ e,
    the least-norm solution)."""
    J, e = np.asarray(J, dtype=float), np.asarray(e, dtype=float)
    if lam == 0.0:
        return J.T @ np.linalg.solve(J @ J.T, e)
    return np.linalg.solve(J.T @ J + lam * lam * np.eye(J.shape[1]), J.T @ e)
