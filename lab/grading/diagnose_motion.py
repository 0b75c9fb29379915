"""The likely mistakes of exercises 7 and 8 (the Jacobian, inverse kinematics), for
:func:`lab.grading.diagnose.diagnose`, which registers :data:`HANDLERS`.

As there, each mistake is a model recomputed here with the lab's own functions (the DH frames
of :class:`lab.dh.Chain`, the RRR of :func:`lab.robots.rrr`) at the case's inputs; the first
model that reproduces the student's result, and not the right one, is named:

- the Jacobians (``rrr_jacobian``, ``geometric_jacobian_from_table``): column i built from
  z_{i−1} and o_{i−1} (the standard-DH numbering, notebooks/errata.md#e6), the cross product
  reversed, the Jacobian expressed in the last frame instead of B_0, the angular rows first,
  the joint angles in degrees; for the RRR also the tool offset missing and the transpose;
- ``rrr_ik_all``: the answer's rows compared, as a set (any order, angles modulo 2π), with
  the right solutions and with mistake models: the angles in degrees, atan2's arguments swapped
  (for q_1 or q_3), and one elbow (or one shoulder) branch only; rows repeated;
- ``dls_step``: λ instead of λ², no damping, Jᵀ e alone.

The sentences are keys of :mod:`lab.locale` (areas ``checks_ex7``, ``checks_ex8``). This
module imports :mod:`lab.grading.diagnose` lazily (that module imports this one at its end).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator

import numpy as np

from lab.dh import Chain, DHRow
from lab.robots import rrr

__all__ = ["HANDLERS"]


def _base():
    from lab.grading import diagnose

    return diagnose


def _one(key: str, **fields) -> str:
    base = _base()
    return base._sentence([base.say(key, **fields)])


# ---------------------------------------------------------------------------------------------
# exercise 7: the Jacobians
# ---------------------------------------------------------------------------------------------


def _geometric(frames: np.ndarray, joints, p, *, previous: bool = False,
               reversed_cross: bool = False) -> np.ndarray:
    """The geometric Jacobian (6, n) of the point p from the frames ⁰D_0 … ⁰D_n: column i from
    z_i, o_i of B_i (``previous``: of B_{i−1}), [z × (p − o); z] or [z; 0]."""
    J = np.zeros((6, len(joints)))
    for i, joint in enumerate(joints):
        F = frames[i if previous else i + 1]
        z, o = F[:3, 2], F[:3, 3]
        if joint == "prismatic":
            J[:3, i] = z
        else:
            J[:3, i] = np.cross(p - o, z) if reversed_cross else np.cross(z, p - o)
            J[3:, i] = z
    return J


def _jacobian_models(chain: Chain, q, tool) -> Iterator[tuple[str, Callable]]:
    """(message, model) of the Jacobian mistakes; a model returns (6, n) with p = ⁰D_n tool."""
    q = np.asarray(q, dtype=float)
    revolute = np.array([j == "revolute" for j in chain.joint_types])

    def build(qq, **how):
        frames = chain.frames(qq)
        p = (frames[-1] @ tool)[:3]
        return frames, _geometric(frames, chain.joint_types, p, **how)

    def in_last(J, frames):
        A = frames[-1][:3, :3]
        return np.vstack([A.T @ J[:3], A.T @ J[3:]])

    base = _base()
    yield _one("checks_ex7.z_previous"), lambda: build(q, previous=True)[1]
    yield _one("checks_ex7.cross_reversed"), lambda: build(q, reversed_cross=True)[1]
    yield _one("checks_ex7.end_frame"), lambda: in_last(build(q)[1], build(q)[0])
    yield _one("checks_ex7.angular_first"), lambda: np.roll(build(q)[1], 3, axis=0)
    angles = base.say("diagnose.angles.joints")
    for conv, key in ((np.radians, "diagnose.unit.radians"), (np.degrees, "diagnose.unit.degrees")):
        yield (base._sentence([base.say(key, angles=angles)]),
               lambda conv=conv: build(np.where(revolute, conv(q), q))[1])


def _rrr_jacobian(args, got, expected):
    q, l, l3 = (np.asarray(a, dtype=float) for a in args)
    l, l3 = float(l), float(l3)
    if got.shape != (3, 3):
        return _shape(got, expected)
    chain = rrr(l=l, l3=l3)
    tool = np.array([l3, 0.0, 0.0, 1.0])
    candidates = [(message, lambda model=model: model()[:3])
                  for message, model in _jacobian_models(chain, q, tool)]
    frames = chain.frames(q)
    right = _geometric(frames, chain.joint_types, (frames[-1] @ tool)[:3])[:3]
    candidates += [
        (_one("checks_ex7.tool_missing"),
         lambda: _geometric(frames, chain.joint_types, frames[-1][:3, 3])[:3]),
        (_one("checks_ex7.transposed"), lambda: right.T),
    ]
    return _base()._first_match(got, expected, candidates)


def _table_chain(rows) -> tuple[Chain, np.ndarray]:
    rows = np.asarray(rows, dtype=float)
    chain = Chain([DHRow(alpha=al, a=a, d=d, theta=th,
                         joint="prismatic" if sigma else "revolute")
                   for al, a, d, th, sigma in rows])
    return chain, np.array([0.0, 0.0, 0.0, 1.0])


def _table_jacobian(args, got, expected):
    rows, q = (np.asarray(a, dtype=float) for a in args)
    if got.shape != expected.shape:
        return _shape(got, expected)
    chain, tool = _table_chain(rows)
    return _base()._first_match(got, expected, _jacobian_models(chain, q, tool))


def _shape(got, expected) -> str:
    base = _base()
    return base._sentence([base.say("diagnose.generic.shape", got=got.shape,
                                    expected=np.shape(expected))])


# ---------------------------------------------------------------------------------------------
# exercise 8: every RRR solution, one DLS step
# ---------------------------------------------------------------------------------------------

_EDGE = 1e-9


def _ik(p, l: float, l3: float, *, swap_q1: bool = False, swap_q3: bool = False,
        elbows=(1.0, -1.0), shoulders=(1.0, -1.0)) -> np.ndarray:
    """The RRR's solutions for P = p (the lecture's geometry), or a mistake's: (k, 3)."""
    x, y, z = (float(v) for v in p)
    c3 = (x * x + y * y + z * z - l * l - l3 * l3) / (2 * l * l3)
    if abs(c3) > 1 + _EDGE:
        return np.zeros((0, 3))
    c3 = min(1.0, max(-1.0, c3))
    s3s = [0.0] if abs(c3) >= 1 - _EDGE else [e * math.sqrt(1 - c3 * c3) for e in elbows]
    out = []
    for sign in shoulders:
        q1 = math.atan2(sign * x, sign * y) if swap_q1 else math.atan2(sign * y, sign * x)
        rho = sign * math.hypot(x, y)
        for s3 in s3s:
            q3 = math.atan2(c3, s3) if swap_q3 else math.atan2(s3, c3)
            s, c = math.sin(q3), math.cos(q3)
            q2 = math.atan2(-z, rho) - math.atan2(l3 * s, l + l3 * c)
            out.append([q1, q2, q3])
    return np.array(out).reshape(-1, 3)


def _same(a, b, tol: float) -> bool:
    d = np.asarray(a) - np.asarray(b)
    return bool(np.max(np.abs((d + math.pi) % (2 * math.pi) - math.pi)) <= tol)


def _within(rows: np.ndarray, model: np.ndarray, tol: float) -> bool:
    """Every row of ``rows`` is one of ``model``'s (angles modulo 2π)."""
    return all(any(_same(r, m, tol) for m in model) for r in rows)


def _rrr_ik(args, got, expected):
    """``expected``: the number of solutions (4, 2 or 0)."""
    p, l, l3 = (np.asarray(a, dtype=float) for a in args)
    l, l3 = float(l), float(l3)
    tol = _base().MATCH_TOL
    rows = got.reshape(-1, 3) if got.size else np.zeros((0, 3))
    right = _ik(p, l, l3)
    if not len(rows):
        return _one("checks_ex8.none_found", r=f"{np.linalg.norm(p):.6g}",
                    inner=f"{abs(l - l3):g}", outer=f"{l + l3:g}") if len(right) else None
    models = [
        ("checks_ex8.degrees", lambda: np.degrees(right)),
        ("checks_ex8.atan2_q1", lambda: _ik(p, l, l3, swap_q1=True)),
        ("checks_ex8.atan2_q3", lambda: _ik(p, l, l3, swap_q3=True)),
    ]
    if not _within(rows, right, tol):
        for key, model in models:
            try:
                values = model()
            except Exception:
                continue
            if len(values) and _within(rows, values, tol):
                return _one(key)
        return None
    if len(right) == 4:
        elbows = {math.copysign(1.0, math.sin(r[2])) for r in rows}
        sides = [s for s in (1.0, -1.0)
                 if any(_within([r], _ik(p, l, l3, shoulders=(s,)), tol) for r in rows)]
        if len(elbows) == 1:
            return _one("checks_ex8.one_elbow")
        if len(sides) == 1:
            return _one("checks_ex8.one_shoulder")
    if len(rows) > len(right):
        return _one("checks_ex8.repeated_rows")
    return None


def _dls(args, got, expected):
    J, e, lam = (np.asarray(a, dtype=float) for a in args)
    lam = float(lam)
    if got.shape != expected.shape:
        return _shape(got, expected)
    eye = np.eye(len(J))
    return _base()._first_match(got, expected, [
        (_one("checks_ex8.dls_lambda"), lambda: J.T @ np.linalg.solve(J @ J.T + lam * eye, e)),
        (_one("checks_ex8.dls_undamped"), lambda: np.linalg.pinv(J) @ e),
        (_one("checks_ex8.dls_transpose"), lambda: J.T @ e),
    ])


#: The graded functions of exercises 7 and 8 and their handlers.
HANDLERS: dict[str, Callable] = {
    "rrr_jacobian": _rrr_jacobian,
    "geometric_jacobian_from_table": _table_jacobian,
    "rrr_ik_all": _rrr_ik,
    "dls_step": _dls,
}
