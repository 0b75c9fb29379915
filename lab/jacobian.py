"""Velocity kinematics: the geometric Jacobian from the DH frames, the RRR's analytic Jacobian.

The Jacobian maps joint rates to the velocity of a point P of the chain and the angular velocity
of the frame P is fixed in,

    [⁰ṙ_0P; ⁰ω] = J(q) q̇,   J = [J_v; J_ω] of shape (6, n),

both expressed in B_0 (in the world frame W of :meth:`lab.dh.Chain.frames` when the chain has a
``base``; that is MuJoCo's world frame, where ``mj_jacSite`` expresses its Jacobians). Column i
comes from joint i's axis, a unit vector z and a point o on it, read off the DH frames:

- revolute: [z × (p − o); z] (a turn about the axis moves P on a circle around it);
- prismatic: [z; 0] (a slide moves every point of the links after it along z).

Which frame carries joint i's axis depends on the DH convention (errata entry 6,
notebooks/errata.md#e6):

- **modified** (the lecture's, Craig): joint i turns about z_i, the z axis of B_i, through
  its origin o_i: ``frames[..., i]``;
- **standard** (Spong, Corke): joint i turns about z_{i-1} through o_{i-1}:
  ``frames[..., i - 1]``.

Taking z_{i-1} in a modified table is the classic mistake (the standard numbering of the
lecture's step 1): it gives the previous joint's axis.

For the lecture's RRR, :func:`rrr_jacobian` differentiates ⁰r_0P = [c1 ρ, s1 ρ, −h]ᵀ (ρ = l c2 +
l3 c23, h = l s2 + l3 s23) by hand; its determinant is l l3 sin q3 (l c2 + l3 c23): the arm is
singular when the elbow is straight or folded (sin q3 = 0) and when P is on the z_0 axis (ρ = 0).

numpy only (floor 1). Angles in radians, lengths in metres, velocities per unit of q̇.
"""

from __future__ import annotations

import numbers

import numpy as np

from lab._validate import finite_array
from lab.dh import Chain

__all__ = [
    "geometric_jacobian",
    "manipulability",
    "null_space",
    "rrr_det_jacobian",
    "rrr_jacobian",
]


def _check_chain(chain) -> Chain:
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    return chain


def _point_spec(chain: Chain, point):
    """``point`` as (frame index k, offset in B_k or None): the point is B_k's origin moved by
    the offset (in B_k coordinates), and its frame (for ω) is B_k."""
    n = chain.n
    if isinstance(point, str):
        if point == "end" or (chain.tool is not None and point == chain.tool_name):
            return n, None if chain.tool is None else chain.tool[:3, 3]
        if point in chain.frame_names:
            return chain.frame_names.index(point), None
        names = ["'end'", *map(repr, chain.frame_names)]
        if chain.tool is not None:
            names.append(repr(chain.tool_name))
        raise ValueError(f"point must be one of {', '.join(names)} or a 3-vector in B{n}; "
                         f"got {point!r}")
    offset = finite_array(point, "point")
    if offset.shape != (3,):
        raise ValueError(f"point must be a frame name or a 3-vector in B{n} (shape (3,)); "
                         f"got shape {offset.shape}")
    return n, offset


def geometric_jacobian(chain: Chain, q, point="end") -> np.ndarray:
    """The geometric Jacobian J(q) = [J_v; J_ω] of a point of ``chain``: shape (..., 6, n).

    ``q`` is one configuration (n,) or a batch (..., n), as for :meth:`lab.dh.Chain.frames`.
    Rows 0–2 map q̇ to the linear velocity of the point, rows 3–5 to the angular velocity of the
    frame it is fixed in, both in B_0 (in the world frame of :meth:`~lab.dh.Chain.frames` if the
    chain has a base). Column i is [z × (p − o); z] for a revolute joint and [z; 0] for a
    prismatic one, where z and o are the unit axis and a point of joint i: z_i and o_i of B_i
    in the modified (lecture) convention, z_{i-1} and o_{i-1} of B_{i-1} in the standard one.

    ``point`` is

    - ``"end"`` (default): the chain's end point, the origin of :meth:`~lab.dh.Chain.fk`'s
      frame: the tool's (the RRR's P, the Panda's flange) if the chain has one, else B_n's;
    - a frame name ``"B0"`` … ``"Bn"`` (that frame's origin; the columns of the joints after it
      are zero) or the chain's ``tool_name`` (the same as ``"end"``);
    - a 3-vector ⁿr_nP: a point fixed in B_n, in B_n coordinates (for the RRR, (l_3, 0, 0) is P).

    The angular rows are those of B_k for ``"Bk"`` and of B_n (the tool frame turns with it)
    otherwise. ``mujoco.mj_jacSite`` at the site of the same name gives ``jacp`` = J_v and
    ``jacr`` = J_ω.
    """
    chain = _check_chain(chain)
    k, offset = _point_spec(chain, point)
    q = chain.check_q(q)
    F = chain.frames(q)                                   # (..., n+1, 4, 4)
    n = chain.n
    if chain.convention == "modified":
        axes = F[..., 1:, :3, :]                          # joint i on B_i
    else:
        axes = F[..., :-1, :3, :]                         # joint i on B_{i-1}
    z, o = axes[..., 2], axes[..., 3]                     # (..., n, 3)
    p = F[..., k, :3, 3]
    if offset is not None:
        p = p + F[..., k, :3, :3] @ offset
    r = p[..., None, :] - o                               # (..., n, 3)
    J = np.zeros((*q.shape[:-1], 6, n))
    revolute = np.array([row.revolute for row in chain.rows])
    # z × r, written out (np.cross is several times slower on small last axes)
    lin = np.empty_like(r)
    lin[..., 0] = z[..., 1] * r[..., 2] - z[..., 2] * r[..., 1]
    lin[..., 1] = z[..., 2] * r[..., 0] - z[..., 0] * r[..., 2]
    lin[..., 2] = z[..., 0] * r[..., 1] - z[..., 1] * r[..., 0]
    lin[..., ~revolute, :] = z[..., ~revolute, :]
    J[..., :3, :] = np.swapaxes(lin, -1, -2)
    J[..., 3:, :] = np.swapaxes(np.where(revolute[:, None], z, 0.0), -1, -2)
    if k < n:  # a frame B_k before the end: joints k+1 … n do not move it
        J[..., k:] = 0.0
    return J


def _rrr_args(q, l, l3):
    q = finite_array(q, "q")
    if q.ndim == 0 or q.shape[-1] != 3:
        got = "a scalar" if q.ndim == 0 else (
            f"{q.shape[0]} values" if q.ndim == 1 else f"shape {q.shape}")
        raise ValueError(f"q has {got}; the RRR has 3 joints (shape (3,) or (..., 3))")
    for name, value in (("l", l), ("l3", l3)):
        if (not isinstance(value, numbers.Real) or isinstance(value, bool)
                or not np.isfinite(value) or value <= 0):
            raise ValueError(f"{name} must be a positive length in metres; got {value!r}")
    return q, float(l), float(l3)


def rrr_jacobian(q, l, l3) -> np.ndarray:
    """The analytic Jacobian ∂(⁰r_0P)/∂q of the lecture's RRR: shape (3, 3) or (..., 3, 3).

    From the DH table (α_0, a_0, d_1) = (0, 0, 0), (α_1, a_1, d_2) = (−π/2, 0, 0),
    (α_2, a_2, d_3) = (0, l, 0) and the tool point ³r_3P = (l_3, 0, 0):

        ⁰r_0P = [c1 ρ, s1 ρ, −h]ᵀ,  ρ = l c2 + l3 c23,  h = l s2 + l3 s23,

    and differentiating each component (∂ρ/∂q2 = −h, ∂h/∂q2 = ρ, ∂ρ/∂q3 = −l3 s23, …):

        J = [[−s1 ρ, −c1 h, −c1 l3 s23],
             [ c1 ρ, −s1 h, −s1 l3 s23],
             [ 0,    −ρ,    −l3 c23   ]].

    It equals the linear rows of :func:`geometric_jacobian` of ``robots.rrr(l, l3)`` at P.
    """
    q, l, l3 = _rrr_args(q, l, l3)
    q1, q2, q3 = q[..., 0], q[..., 1], q[..., 2]
    c1, s1, c2, s2 = np.cos(q1), np.sin(q1), np.cos(q2), np.sin(q2)
    c23, s23 = np.cos(q2 + q3), np.sin(q2 + q3)
    rho, h = l * c2 + l3 * c23, l * s2 + l3 * s23
    J = np.empty((*q.shape[:-1], 3, 3))
    J[..., 0, 0], J[..., 0, 1], J[..., 0, 2] = -s1 * rho, -c1 * h, -c1 * l3 * s23
    J[..., 1, 0], J[..., 1, 1], J[..., 1, 2] = c1 * rho, -s1 * h, -s1 * l3 * s23
    J[..., 2, 0], J[..., 2, 1], J[..., 2, 2] = 0.0, -rho, -l3 * c23
    return J


def rrr_det_jacobian(q, l, l3) -> np.ndarray:
    """det J of :func:`rrr_jacobian`: l l3 sin q3 (l c2 + l3 c23), shape (...) for q (..., 3).

    Zero exactly at the RRR's singularities: sin q3 = 0 (the elbow straight, q3 = 0, or folded,
    q3 = ±π) and l c2 + l3 c23 = 0 (P on the z_0 axis, where q1 does not move it). It does not
    depend on q1.
    """
    q, l, l3 = _rrr_args(q, l, l3)
    q2, q3 = q[..., 1], q[..., 2]
    return l * l3 * np.sin(q3) * (l * np.cos(q2) + l3 * np.cos(q2 + q3))


def manipulability(J) -> np.ndarray:
    """Yoshikawa's manipulability √det(J Jᵀ) of J (m, n) or a batch (..., m, n): shape (...).

    Computed as the product of J's singular values (exact for m ≤ n, and accurate near a
    singularity, where det(J Jᵀ) loses its digits); for a square J it is |det J|. With more rows
    than columns (m > n) J Jᵀ is singular and the measure is 0. It is the volume (up to the
    constant of the unit ball) of the velocity ellipsoid {J q̇ : ‖q̇‖ ≤ 1}.
    """
    J = finite_array(J, "J")
    if J.ndim < 2:
        raise ValueError(f"J must have shape (m, n) or (..., m, n); got shape {J.shape}")
    m, n = J.shape[-2:]
    if m > n:
        return np.zeros(J.shape[:-2])
    return np.prod(np.linalg.svd(J, compute_uv=False), axis=-1)


def null_space(J, rtol: float = 1e-10) -> np.ndarray:
    """An orthonormal basis N (n, n − r) of the null space of one J (m, n): J N = 0.

    The right singular vectors of the singular values below ``rtol`` times the largest (and of
    the n − m missing ones). For the Panda's 6×7 Jacobian away from singularities N is one
    column: the self-motion that turns the elbow while the flange stays still.
    """
    J = finite_array(J, "J")
    if J.ndim != 2:
        raise ValueError(f"J must be one matrix of shape (m, n); got shape {J.shape}")
    if not (isinstance(rtol, numbers.Real) and 0 < rtol < 1):
        raise ValueError(f"rtol must be a number in (0, 1); got {rtol!r}")
    _, s, Vt = np.linalg.svd(J)
    rank = int(np.sum(s > rtol * (s[0] if s.size else 0.0)))
    return Vt[rank:].T.copy()
