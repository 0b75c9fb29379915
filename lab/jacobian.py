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

import math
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

    One configuration is computed from :meth:`~lab.dh.Chain.frames`, a batch by a vectorized
    kernel (:class:`_Batch`); a batch's result is a view whose batch axis is last in memory
    (``np.ascontiguousarray`` gives C order).
    """
    chain = _check_chain(chain)
    k, offset = _point_spec(chain, point)
    q = chain.check_q(q)
    if q.ndim == 1:
        return _jacobian_one(chain, q, k, offset)
    flat = q.reshape(-1, chain.n)
    J = np.empty((6, chain.n, flat.shape[0]))
    _Batch(chain, k, offset).fill(flat, J)
    # the batch axis last, as it was computed: a view of shape (..., 6, n), no transposing copy
    return np.moveaxis(J.reshape(6, chain.n, *q.shape[:-1]), (0, 1), (-2, -1))


def _jacobian_one(chain: Chain, q: np.ndarray, k: int, offset) -> np.ndarray:
    """One configuration, straight from the frames ⁰D_0 … ⁰D_n of :meth:`Chain.frames`."""
    F = chain.frames(q)                                   # (n+1, 4, 4)
    n = chain.n
    axes = F[1:, :3] if chain.convention == "modified" else F[:-1, :3]  # joint i: B_i / B_{i-1}
    z, o = axes[..., 2], axes[..., 3]                     # (n, 3)
    p = F[k, :3, 3] if offset is None else F[k, :3, 3] + F[k, :3, :3] @ offset
    revolute = np.array([row.revolute for row in chain.rows])
    J = np.zeros((6, n))
    J[:3] = np.where(revolute[:, None], np.cross(z, p - o), z).T
    J[3:] = np.where(revolute[:, None], z, 0.0).T
    J[:, k:] = 0.0                                        # joints after B_k do not move it
    return J


# Batches are computed in blocks of this many configurations, so that the scratch columns stay
# in cache (as in lab.dh).
_BLOCK = 2048
# cos α or sin α below this is taken as 0 (cos(π/2) is 6e-17 in floating point): a change of
# at most 1e-16 m per metre, far below MuJoCo's agreement with the DH frames (~1e-15).
_EXACT = 1e-15


class _Batch:
    """The Jacobians of a batch, column by column in structure-of-arrays form.

    Every frame is kept as its four columns x, y, z (the rotation's) and p (the origin), each of
    shape (3, N), and updated link by link with the formulas of :meth:`lab.dh.Chain._frames_batch`:

    - modified: with v = cα y + sα z and z' = cα z − sα y: x' = cθ x + sθ v,
      y' = cθ v − sθ x, p' = p + a x + d z' (joint i on the new frame B_i);
    - standard: with x' = cθ x + sθ y and v = cθ y − sθ x: y' = cα v + sα z,
      z' = cα z − sα v, p' = p + d z + a x' (joint i on the old frame B_{i-1}).

    cθ and sθ come from one tangent of the half angle, t = tan(θ/2): cθ = (1 − t²)/(1 + t²),
    sθ = 2t/(1 + t²) (numpy's float64 tangent is vectorized, its sine and cosine are not).
    """

    def __init__(self, chain: Chain, k: int, offset):
        rows = chain.rows
        self.n, self.k, self.offset = chain.n, k, offset
        self.modified = chain.convention == "modified"
        self.revolute = np.array([r.revolute for r in rows])
        self.theta0 = np.array([r.theta for r in rows])
        self.d0 = np.array([r.d for r in rows])
        self.links = [(r.a, math.cos(r.alpha), math.sin(r.alpha)) for r in rows]
        self.base = np.eye(4) if chain.base is None else chain.base

    def fill(self, q: np.ndarray, J: np.ndarray) -> None:
        """J[:, :, m] = the Jacobian at q[m], for q (N, n) and J (6, n, N)."""
        n, B = self.n, min(_BLOCK, q.shape[0])
        if B == 0:
            return
        self.scratch = {name: np.empty((*shape, B)) for name, shape in (
            ("angle", (n,)), ("c", (n,)), ("s", (n,)), ("d", (n,)), ("Z", (3, n)), ("O", (3, n)),
            ("R", (3, n)), ("frames", (2, 4, 3)), ("end", (4, 3)), ("v", (3,)), ("tmp", (3,)),
            ("row", (n,)))}
        for start in range(0, q.shape[0], B):
            block = q[start:start + B]
            self._block(block, J[:, :, start:start + block.shape[0]])

    def _buf(self, name: str, N: int) -> np.ndarray:
        return self.scratch[name][..., :N]

    def _cos_sin(self, q: np.ndarray):
        N = q.shape[0]
        angle, c, s = self._buf("angle", N), self._buf("c", N), self._buf("s", N)
        np.add(q.T, self.theta0[:, None], out=angle)
        angle[~self.revolute] = self.theta0[~self.revolute, None]
        np.multiply(angle, 0.5, out=angle)
        np.tan(angle, out=angle)                          # t = tan(θ/2)
        np.multiply(angle, angle, out=c)
        np.add(c, 1.0, out=c)
        np.divide(2.0, c, out=c)                          # 2 / (1 + t²)
        np.multiply(angle, c, out=s)                      # sθ = 2t / (1 + t²)
        np.subtract(c, 1.0, out=c)                        # cθ = (1 − t²) / (1 + t²)
        d = None
        if not self.revolute.all():
            d = self._buf("d", N)
            np.add(q.T, self.d0[:, None], out=d)
            d[self.revolute] = self.d0[self.revolute, None]
        return c, s, d

    def _block(self, q: np.ndarray, out: np.ndarray) -> None:
        N, k = q.shape[0], self.k
        c, s, offsets = self._cos_sin(q)
        Z, O, tmp, v = self._buf("Z", N), self._buf("O", N), self._buf("tmp", N), self._buf("v", N)
        frames, end = self._buf("frames", N), self._buf("end", N)
        frames[0] = self.base[:3, :, None].transpose(1, 0, 2)   # columns x, y, z, p of ᵂD_0
        if k == 0:
            end[...] = frames[0]
        for i, (a, ca, sa) in enumerate(self.links):
            (x, y, z, p), (x1, y1, z1, p1) = frames[i % 2], frames[(i + 1) % 2]
            d = self.d0[i] if offsets is None else offsets[i]
            if self.modified:
                _turn_x(y, z, ca, sa, v, z1, tmp)          # v = cα y + sα z, z' = cα z − sα y
                _axpy(p, a, x, p1, tmp)                    # p' = p + a x + d z'
                _axpy(p1, d, z1, p1, tmp)
                _rotate(x, v, c[i], s[i], x1, y1, tmp)     # x' = cθ x + sθ v, y' = cθ v − sθ x
                Z[:, i], O[:, i] = z1, p1
            else:
                Z[:, i], O[:, i] = z, p
                _rotate(x, y, c[i], s[i], x1, v, tmp)      # x' = cθ x + sθ y, v = cθ y − sθ x
                _turn_x(v, z, ca, sa, y1, z1, tmp)         # y' = cα v + sα z, z' = cα z − sα v
                _axpy(p, d, z, p1, tmp)                    # p' = p + d z + a x'
                _axpy(p1, a, x1, p1, tmp)
            if i + 1 == k:
                end[...] = frames[(i + 1) % 2]
        point = end[3]
        if self.offset is not None:                       # p + A_0k ᵏr_kP
            for j in range(3):
                _axpy(point, self.offset[j], end[j], point, tmp)
        R = self._buf("R", N)
        np.subtract(point[:, None, :], O, out=R)          # p − o_i, (3, n, N)
        row = self._buf("row", N)
        for j, (a, b) in enumerate(((1, 2), (2, 0), (0, 1))):   # (z × r)_j = z_a r_b − z_b r_a
            np.multiply(Z[a], R[b], out=out[j])
            np.multiply(Z[b], R[a], out=row)
            np.subtract(out[j], row, out=out[j])
        out[3:] = Z
        prismatic = ~self.revolute
        if prismatic.any():
            out[:3, prismatic] = Z[:, prismatic]
            out[3:, prismatic] = 0.0
        out[:, k:] = 0.0                                   # joints after B_k do not move it


def _axpy(y, a, x, out, tmp) -> None:
    """out = y + a x for (3, N) columns; a is a number (skipped when 0) or an (N,) row."""
    if np.ndim(a) == 0 and a == 0.0:
        if out is not y:
            out[...] = y
        return
    np.multiply(x, a, out=tmp)
    np.add(y, tmp, out=out)


def _rotate(u, w, c, s, out_u, out_w, tmp) -> None:
    """out_u = c u + s w, out_w = c w − s u, for (3, N) columns and (N,) rows (or numbers)
    c, s."""
    np.multiply(u, c, out=out_u)
    np.multiply(w, s, out=tmp)
    np.add(out_u, tmp, out=out_u)
    np.multiply(w, c, out=out_w)
    np.multiply(u, s, out=tmp)
    np.subtract(out_w, tmp, out=out_w)


def _signed_copy(src, positive: bool, out) -> None:
    """out = src or −src."""
    if positive:
        np.copyto(out, src)
    else:
        np.negative(src, out=out)


def _turn_x(u, w, ca, sa, out_u, out_w, tmp) -> None:
    """out_u = cα u + sα w, out_w = cα w − sα u for (3, N) columns and numbers cα, sα; the
    quarter and half turns of most DH tables (α = 0, ±π/2, π) cost a copy, not a product."""
    if abs(sa) < _EXACT:                                  # α = 0 or π: (±u, ±w)
        _signed_copy(u, ca > 0, out_u)
        _signed_copy(w, ca > 0, out_w)
        return
    if abs(ca) < _EXACT:                                  # α = ±π/2: (±w, ∓u)
        _signed_copy(w, sa > 0, out_u)
        _signed_copy(u, sa < 0, out_w)
        return
    _rotate(u, w, ca, sa, out_u, out_w, tmp)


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
