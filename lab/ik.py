"""Inverse kinematics: every solution of the lecture's RRR in closed form, and a numerical solver.

**The RRR in closed form** (:func:`rrr_ik`). The lecture's table gives the tool point

    ⁰r_0P = [c1 ρ, s1 ρ, −h]ᵀ,  ρ = l c2 + l3 c23,  h = l s2 + l3 s23,

so for a target p = (x, y, z):

- the shoulder: ρ = ±√(x² + y²), q1 = atan2(y, x) for ρ > 0 (P in front of the shoulder) or
  q1 + π for ρ < 0 (the shoulder turned round: x_1 points away from P);
- the elbow: in the arm's plane (ρ, h) with h = −z, the two links l and l3 form a triangle with
  |p|² = x² + y² + z² = l² + l3² + 2 l l3 c3 (the law of cosines), so c3 = (|p|² − l² − l3²) /
  (2 l l3) and q3 = ±atan2(√(1 − c3²), c3) (the two elbow branches);
- then q2 = atan2(h, ρ) − atan2(l3 s3, l + l3 c3).

Two shoulders × two elbows make four solutions inside the workspace, the shell
|l − l3| ≤ |p| ≤ l + l3. Because joint 2's axis meets joint 1's, a back solution
(q1 + π, π − q2, −q3) places the elbow and P where the front one (q1, q2, q3) does, with the
links turned over about the upper arm (their z axes reversed): four joint solutions, two
elbow positions. The degenerate cases are named, never dropped (:class:`IKSolutions`):
on its boundary the elbow branches coincide (s3 = 0); on the z_0 axis (x = y = 0) the shoulder
angle q1 is free, a whole circle of solutions, of which the rows with q1 = 0 are returned;
outside the shell there is none.

**Any chain, numerically** (:func:`solve_ik`): Newton–Raphson with the pseudo-inverse,
Δq = J⁺ e, or damped least squares (Levenberg–Marquardt), Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, with J
from :func:`lab.jacobian.geometric_jacobian` and e the remaining position (or pose) error. For a
redundant arm (the Panda, 7 joints for a 6-D pose) both pick the least-norm step, with no
motion in J's null space; near a singularity J⁺ blows up and DLS stays bounded (‖Δq‖ ≤
‖e‖ / (2λ)).

numpy only (floor 1). Angles in radians, lengths in metres.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

import numpy as np

from lab._validate import finite_array
from lab.dh import Chain
from lab.jacobian import geometric_jacobian
from lab.rotations import wrap_angle
from lab.transforms import check_transform

__all__ = [
    "CASES",
    "METHODS",
    "IKBatch",
    "IKResult",
    "IKSolutions",
    "dls_step",
    "newton_step",
    "pose_error",
    "rrr_ik",
    "rrr_ik_batch",
    "rrr_lengths",
    "solve_ik",
]

#: The cases of :func:`rrr_ik`, with their number of solutions.
CASES = ("regular", "boundary", "on_z0_axis", "unreachable")
#: The methods of :func:`solve_ik`.
METHODS = ("newton", "dls")
#: Relative tolerance (times l + l3) within which p is on the workspace boundary or the z_0 axis.
RRR_TOL = 1e-12


# ---------------------------------------------------------------------------------------------
# the RRR in closed form
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class IKSolutions:
    """Every solution of :func:`rrr_ik` for one tool point.

    - ``q``: (k, 3), one solution per row, radians, each angle in (−π, π]; the rows are the
      shoulder in front (q1 = atan2(y, x)) with sin q3 > 0, then with sin q3 < 0, then the
      shoulder turned round (q1 + π), in the same elbow order; rows of branches that do not
      exist are left out (see ``case``).
    - ``case``: ``"regular"`` (4 rows), ``"boundary"`` (|p| = l + l3, the arm stretched, or
      |p| = |l − l3|, folded: the elbow branches coincide, 2 rows), ``"on_z0_axis"`` (x = y = 0:
      q1 is free and the rows take q1 = 0; 2 rows, 1 if also on the boundary) or
      ``"unreachable"`` (outside the workspace, 0 rows, shape (0, 3)).
    - ``free``: the joints a degenerate case leaves free: ``()``, ``("q1",)`` on the z_0 axis,
      ``("q1", "q2")`` at p = 0 when l = l3 (the arm folded onto its shoulder).
    """

    q: np.ndarray
    case: str
    free: tuple[str, ...] = field(default=())

    def __len__(self) -> int:
        return int(self.q.shape[0])


@dataclass(frozen=True)
class IKBatch:
    """:func:`rrr_ik_batch` for a batch of points p (..., 3).

    ``q`` (..., 4, 3) holds the four branches in :class:`IKSolutions`' order, NaN where a branch
    does not exist; ``valid`` (..., 4) says which exist; ``case`` (...) the case's name.
    """

    q: np.ndarray
    valid: np.ndarray
    case: np.ndarray


def rrr_lengths(chain) -> tuple[float, float]:
    """(l, l3) of a chain that is the lecture's RRR (:func:`lab.robots.rrr`); ValueError else.

    The chain must have the modified table (α_0, a_0, d_1, θ_1) = (0, 0, 0, 0), (−π/2, 0, 0, 0),
    (0, l, 0, 0), three revolute joints, l > 0 and a tool whose origin is ³r_3P = (l3, 0, 0)
    with l3 > 0. A base is allowed.
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    want = ("the lecture's RRR (lab.robots.rrr(l, l3)): modified rows (α, a, d, θ) = "
            "(0, 0, 0, 0), (−π/2, 0, 0, 0), (0, l, 0, 0), revolute, with a tool at "
            "(l3, 0, 0), l > 0, l3 > 0")
    if chain.convention != "modified" or chain.n != 3:
        raise ValueError(f"chain must be {want}; got a {chain.convention} chain of "
                         f"{chain.n} joints")
    expected = ((0.0, 0.0), (-math.pi / 2, 0.0), (0.0, None))
    for i, (row, (alpha, a)) in enumerate(zip(chain.rows, expected, strict=True), start=1):
        ok = (row.revolute and abs(row.alpha - alpha) < 1e-12 and row.d == 0.0
              and row.theta == 0.0 and (row.a > 0.0 if a is None else row.a == a))
        if not ok:
            raise ValueError(f"chain must be {want}; got row {i} = (α {row.alpha:g}, "
                             f"a {row.a:g}, d {row.d:g}, θ {row.theta:g}, {row.joint})")
    tool = chain.tool
    if tool is None or not (tool[0, 3] > 0.0 and tool[1, 3] == 0.0 and tool[2, 3] == 0.0):
        got = "no tool" if tool is None else f"a tool at {tuple(float(v) for v in tool[:3, 3])}"
        raise ValueError(f"chain must be {want}; got {got}")
    return float(chain.rows[2].a), float(tool[0, 3])


def rrr_ik_batch(chain, p) -> IKBatch:
    """Every RRR solution for each tool point of ``p`` (3,) or (..., 3), vectorized.

    The formulas and cases of :func:`rrr_ik`; ``p`` is in the frame of
    :meth:`lab.dh.Chain.fk` (B_0, or the world when the chain has a base).
    """
    l, l3 = rrr_lengths(chain)
    p = finite_array(p, "p")
    if p.ndim == 0 or p.shape[-1] != 3:
        raise ValueError(f"p must be a point (x, y, z) in metres, shape (3,) or (..., 3); got "
                         f"shape {p.shape}")
    if chain.base is not None:
        A, r = chain.base[:3, :3], chain.base[:3, 3]
        p = (p - r) @ A  # ⁰r_0P = ᵂA_0ᵀ (ᵂr_WP − ᵂr_W0)
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    tol = RRR_TOL * (l + l3)
    rho = np.hypot(x, y)
    r = np.sqrt(x * x + y * y + z * z)
    outer, inner = l + l3, abs(l - l3)
    unreachable = (r > outer + tol) | (r < inner - tol)
    at_outer = ~unreachable & (np.abs(r - outer) <= tol)
    at_inner = ~unreachable & ~at_outer & (np.abs(r - inner) <= tol)
    boundary = at_outer | at_inner
    axis = ~unreachable & (rho <= tol)
    c3 = np.clip((r * r - l * l - l3 * l3) / (2 * l * l3), -1.0, 1.0)
    c3 = np.where(at_outer, 1.0, np.where(at_inner, -1.0, c3))
    s3 = np.sqrt(1.0 - c3 * c3)
    s3 = np.where(boundary, 0.0, s3)
    h = -z
    q1_front = np.where(axis, 0.0, np.arctan2(y, x))
    rho_front = np.where(axis, 0.0, rho)
    q = np.empty((*p.shape[:-1], 4, 3))
    for j, (shoulder, elbow) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
        q1 = q1_front if shoulder == 1 else q1_front + np.pi
        q3 = elbow * np.arctan2(s3, c3)
        q2 = np.arctan2(h, shoulder * rho_front) - np.arctan2(elbow * l3 * s3, l + l3 * c3)
        q[..., j, 0], q[..., j, 1], q[..., j, 2] = wrap_angle(q1), wrap_angle(q2), wrap_angle(q3)
    valid = np.empty((*p.shape[:-1], 4), dtype=bool)
    valid[..., 0] = ~unreachable
    valid[..., 1] = ~unreachable & ~boundary
    valid[..., 2] = ~unreachable & ~axis
    valid[..., 3] = ~unreachable & ~axis & ~boundary
    q[~valid] = np.nan
    case = np.where(unreachable, "unreachable",
                    np.where(axis, "on_z0_axis", np.where(boundary, "boundary", "regular")))
    return IKBatch(q=q, valid=valid, case=case)


def rrr_ik(chain, p) -> IKSolutions:
    """Every solution q of the lecture's RRR that puts its tool point P at ``p``.

    ``chain`` is :func:`lab.robots.rrr` (any l, l3 > 0; see :func:`rrr_lengths`), ``p`` the
    point (x, y, z) in metres, in B_0. Returns :class:`IKSolutions`: up to four rows (shoulder
    front/back × elbow sin q3 > 0 / < 0) and the case's name; the degenerate cases (the
    workspace boundary, P on the z_0 axis, an unreachable p) are named there, with how many rows
    each has. "On" means within 1e-12 (l + l3) m.
    """
    p = finite_array(p, "p")
    if p.shape != (3,):
        raise ValueError(f"p must be one point (x, y, z) in metres, shape (3,); got shape "
                         f"{p.shape} (rrr_ik_batch takes many)")
    batch = rrr_ik_batch(chain, p)
    case = str(batch.case)
    free: tuple[str, ...] = ()
    if case == "on_z0_axis":
        l, l3 = rrr_lengths(chain)
        # at p = 0 with l = l3 the folded arm's P sits on joint 2's axis: q2 is free too
        on_shoulder = batch.q[0, 2] == np.pi and abs(l - l3) <= RRR_TOL * (l + l3)
        free = ("q1", "q2") if on_shoulder else ("q1",)
    return IKSolutions(q=batch.q[batch.valid].reshape(-1, 3), case=case, free=free)


# ---------------------------------------------------------------------------------------------
# numerical IK
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class IKResult:
    """What :func:`solve_ik` did.

    - ``q``: (n,) the last iterate (the solution if ``converged``);
    - ``converged``: ``residual <= tol``;
    - ``iterations``: the number of updates Δq made;
    - ``residual``: ‖e(q)‖ at ``q`` (m for a position target; for a pose, the norm of
      [position error m; rotation vector rad], mixed units as in every 6-D IK);
    - ``history``: (iterations + 1,) the residual at q0 and after each update;
    - ``method``: ``"newton"`` or ``"dls"``.
    """

    q: np.ndarray
    converged: bool
    iterations: int
    residual: float
    history: np.ndarray
    method: str


def _rotation_vector(A: np.ndarray) -> np.ndarray:
    """The rotation vector θ u of a rotation matrix (the axis times the angle, θ ∈ [0, π]),
    through its unit quaternion (accurate at every angle, π included)."""
    t = np.trace(A)
    m = np.array([t, A[0, 0], A[1, 1], A[2, 2]])
    k = int(np.argmax(m))
    if k == 0:
        w = 0.5 * math.sqrt(1.0 + t)
        v = np.array([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]]) / (4 * w)
    else:
        i, j, l = k - 1, k % 3, (k + 1) % 3
        v = np.empty(3)
        v[i] = 0.5 * math.sqrt(max(0.0, 1.0 + A[i, i] - A[j, j] - A[l, l]))
        v[j] = (A[j, i] + A[i, j]) / (4 * v[i])
        v[l] = (A[l, i] + A[i, l]) / (4 * v[i])
        w = (A[l, j] - A[j, l]) / (4 * v[i])
    if w < 0:
        w, v = -w, -v
    norm = float(np.linalg.norm(v))
    if norm == 0.0:
        return np.zeros(3)
    return (2.0 * math.atan2(norm, w) / norm) * v


def pose_error(D_target, D) -> np.ndarray:
    """The error (6,) from pose ``D`` to pose ``D_target`` (both 4×4, in the same frame):
    [r* − r; θ u] with θ u the rotation vector of A* Aᵀ (the turn still to make, in that frame).
    """
    D_target = check_transform(D_target, "D_target")
    D = check_transform(D, "D")
    if D_target.shape != (4, 4) or D.shape != (4, 4):
        raise ValueError(f"pose_error takes two 4×4 poses; got shapes {D_target.shape} and "
                         f"{D.shape}")
    return np.concatenate([D_target[:3, 3] - D[:3, 3],
                           _rotation_vector(D_target[:3, :3] @ D[:3, :3].T)])


def newton_step(J, e) -> np.ndarray:
    """The Newton–Raphson step Δq = J⁺ e (the pseudo-inverse: the least-norm, least-squares
    step; J (m, n), e (m,))."""
    J, e = _step_args(J, e)
    return np.linalg.pinv(J) @ e


def dls_step(J, e, damping) -> np.ndarray:
    """The damped-least-squares step Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, λ = ``damping`` > 0.

    It minimises ‖J Δq − e‖² + λ² ‖Δq‖²; its length is at most ‖e‖ / (2λ), however close to a
    singularity J is.
    """
    J, e = _step_args(J, e)
    lam = _positive(damping, "damping")
    m = J.shape[0]
    return J.T @ np.linalg.solve(J @ J.T + lam * lam * np.eye(m), e)


def _step_args(J, e):
    J, e = finite_array(J, "J"), finite_array(e, "e")
    if J.ndim != 2 or e.shape != (J.shape[0],):
        raise ValueError(f"J must be (m, n) and e (m,); got J {J.shape} and e {e.shape}")
    return J, e


def _positive(value, name: str) -> float:
    if (not isinstance(value, numbers.Real) or isinstance(value, bool)
            or not math.isfinite(value) or value <= 0):
        raise ValueError(f"{name} must be a positive number; got {value!r}")
    return float(value)


def solve_ik(chain, target, q0, method: str = "dls", *, damping: float = 1e-2,
             tol: float = 1e-10, max_iter: int = 200) -> IKResult:
    """Solve fk(q) = target for ``chain`` numerically, from ``q0``.

    ``target`` is a position (3,) of the end point (the origin of :meth:`lab.dh.Chain.fk`'s
    frame: the tool's, else B_n's) or a full pose (4, 4) of that frame, in the frame of
    :meth:`~lab.dh.Chain.frames` (B_0 without a base). Each iteration computes the error e
    (r* − r, or :func:`pose_error`) and the Jacobian at the end point
    (:func:`lab.jacobian.geometric_jacobian`; its linear rows for a position) and updates
    q ← q + Δq with

    - ``method="newton"``: Δq = J⁺ e (:func:`newton_step`);
    - ``method="dls"``: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, λ = ``damping`` (:func:`dls_step`),

    until ‖e‖ ≤ ``tol`` or ``max_iter`` updates. Joint limits are not enforced. Returns an
    :class:`IKResult`; not converging is reported there (``converged=False``), not raised.
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    q = chain.check_q(q0).copy()
    if q.ndim != 1:
        raise ValueError(f"q0 must be one configuration of shape ({chain.n},); got shape "
                         f"{q.shape}")
    target = finite_array(target, "target")
    if target.shape == (4, 4):
        target = check_transform(target, "target")
        pose = True
    elif target.shape == (3,):
        pose = False
    else:
        raise ValueError(f"target must be a position (3,) or a pose (4, 4); got shape "
                         f"{target.shape}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(map(repr, METHODS))}; "
                         f"got {method!r}")
    damping = _positive(damping, "damping")
    tol = _positive(tol, "tol")
    if isinstance(max_iter, bool) or not isinstance(max_iter, int | np.integer) or max_iter < 0:
        raise ValueError(f"max_iter must be a whole number ≥ 0; got {max_iter!r}")
    rows = slice(None) if pose else slice(0, 3)
    history = []
    for iteration in range(int(max_iter) + 1):
        D = chain.fk(q)
        e = pose_error(target, D) if pose else target - D[:3, 3]
        residual = float(np.linalg.norm(e))
        history.append(residual)
        if residual <= tol or iteration == max_iter or not math.isfinite(residual):
            break
        J = geometric_jacobian(chain, q)[rows]
        q = q + (newton_step(J, e) if method == "newton" else dls_step(J, e, damping))
    return IKResult(q=q, converged=residual <= tol, iterations=len(history) - 1,
                    residual=residual, history=np.array(history), method=method)
