"""Is this DH table a correct description of that robot? Graded by the frames, not an answer key.

DH tables are not unique, so a table is not compared with one key: :func:`check_table` checks
what *makes* a modified-DH table correct, frame by frame against MuJoCo.

The rule
--------
A table of n rows (α_{i-1}, a_{i-1}, d_i, θ_i) (for a revolute joint θ_i is the offset,
θ_i = q_i + θ; for a prismatic one d_i is, d_i = q_i + d) is a correct modified-DH description
of a serial MuJoCo model when, at every configuration tried (q = 0 and random configurations
within the joint ranges):

- **z_i lies on joint i's axis** (MuJoCo's ``data.xanchor`` / ``data.xaxis``): the origin O_i
  is on the axis line and z_i is parallel to it. z_i may point in the joint's positive sense,
  or in the *opposite* sense: a flipped axis is accepted, and the chain is then evaluated with
  that joint variable negated (q_i → −q_i), which describes the same robot;
- **each frame B_i moves rigidly with link i**: the transform between the MuJoCo body that
  carries joint i and B_i is constant over the configurations (for a modified table this also
  checks that x_i lies along the common normal of z_i and z_{i+1}: x_i is fixed by the table,
  and a wrong x_i puts z_{i+1} off its axis as soon as the joints move);
- **B_0 is fixed to the base and B_n moves rigidly with the last link.**

The base frame B_0 is any frame fixed to the base: the student's table has n rows only, so the
world pose of B_0 is solved for, not prescribed. Consequently row 1 is free (B_0 = B_1 at
q_1 = 0, the lecture's choice, gives row 1 = (0, 0, 0, 0), but any row 1 places B_1 on z_1 for
some fixed B_0), and so is the position of B_n along z_n and its x_n (d_n and θ_n: the tool
frame absorbs them). Only the joint frames matter; tables whose base or tool differ by a
constant transform are equally correct. The lab's extracted table, the textbook table, the same
table with flipped z axes and tables with other θ-offset conventions (θ + π with the sign of
the next a flipped) all pass.

Tolerance: ``tol`` (default 1e-9) on positions (m, the distance of O_i from the axis line) and
directions (rad, the angle between z_i and the axis), and on the rigidity (the largest change
of the body-to-frame transform, m and dimensionless entries).

How the base is found: B_1 must be the frame F_1 (z along joint 1's axis through its anchor,
fixed to link 1) screwed along its z by an unknown angle ψ and height t. ψ and t are fitted by
least squares to the axis lines of the frames after it, as Plücker lines (direction v and moment
m = p × v, which a screw about z maps linearly in t), frame by frame, so that the first frame
whose axis cannot be matched is the first wrong one.

Diagnosis
---------
For the first wrong frame i, candidate corrections built with the lab's own functions (the
table read as a standard-DH table, :meth:`lab.dh.Chain.to_modified`; α_{i-1}'s sign flipped;
a_{i-1} and d_i swapped; a_{i-1} or d_{i-1} replaced by the value the axis needs; a θ offset
of ±π/2 or π added to θ_{i-1}) are checked by the same rule, and the first that makes frame i
right names the mistake; otherwise the geometry does ("parallel but 0.15 m away", "not
parallel: 90° apart").

Hidden robots
-------------
An instructor's check in ``--hidden-dir`` grades a table for any serial model the same way,
with :func:`grade_table`. Call it through a small helper of the check file that has a ``func``
parameter: the grader reads the graded function's name off the check files (helpers with
``func`` and ``student.call`` literals), and finds none inside ``lab``::

    import pytest
    from lab.assignment import grade_table

    pytestmark = pytest.mark.exercise(6)

    def _grade(student, cases, func, model):
        grade_table(student, cases, func, model, tol=1e-6)

    @pytest.mark.hidden
    @pytest.mark.points(4)
    def test_my_robot_dh_table(student, cases):
        \"\"\"my_robot_dh_table() places every frame on my robot's joint axes.\"\"\"
        _grade(student, cases, "my_robot_dh_table", "/path/to/my_robot.xml")

(the model path is read in the trusted check process, never by the student's code).

Language
--------
``Verdict.reason``, :func:`grade_table`'s feedback and the ``ValueError`` for a table that
cannot be checked come from :mod:`lab.locale` (area ``assignment``), in the language in use when
the table is checked (Korean unless ``LAB_LANG=en`` or ``lab.locale.use("en")``); the mistake
names (``Verdict.mistake``: ``"alpha_sign"``, ``"standard_dh"``, …) are the same in every
language.
"""

from __future__ import annotations

import itertools
import math
import numbers
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from lab.locale import say

__all__ = ["Verdict", "check_table", "grade_table", "model_joints"]

#: Random configurations tried besides q = 0.
N_RANDOM = 4
#: Prismatic joints without limits take values in ±PRISMATIC_SPAN m.
PRISMATIC_SPAN = 0.5
_MODEL_ALIASES = {"stanford_arm": "stanford"}


@dataclass(frozen=True)
class Verdict:
    """The outcome of :func:`check_table`.

    - ``ok``: the table is a correct modified-DH description of the model;
    - ``frame``: the first wrong frame i (1 … n), None when ok;
    - ``reason``: why, in the lecture's terms ("" when ok);
    - ``mistake``: a short name of the diagnosed mistake (``"alpha_sign"``, ``"swapped_a_d"``,
      ``"standard_dh"``, ``"a_sign"``, ``"a_off"``, ``"d_off"``, ``"theta_offset"``,
      ``"parallel_offset"``, ``"not_parallel"``, ``"not_rigid"``), None when ok;
    - ``errors``: per frame i = 1 … n, a dict of the largest ``position`` (m, O_i from the
      axis), ``direction`` (rad, z_i to the axis) and ``rigidity`` errors over the
      configurations, with ``flipped`` (z_i opposite to the joint's positive sense);
    - ``expected_row``: for a mistake in one row, (r, a corrected row r as (α, a, d, θ)): the
      row the correction changes (1-based), with which the table is right; else None.
    """

    ok: bool
    frame: int | None
    reason: str
    mistake: str | None
    errors: tuple = field(default=(), repr=False)
    expected_row: tuple | None = None


# ------------------------------------------------------------------------------------- the model
def _load(model):
    import mujoco

    from lab import robots
    from lab.sim import load_model

    if isinstance(model, mujoco.MjModel):
        return model
    if isinstance(model, str) and not model.lstrip().startswith("<") and not Path(model).exists():
        name = _MODEL_ALIASES.get(model, model)
        return load_model(robots.model_file(name))
    return load_model(model)


def model_joints(model) -> tuple[list[int], list[str]]:
    """The joint ids of ``model``'s serial chain in qpos order and their types ("R" / "P")."""
    import mujoco

    m = _load(model)
    ids = sorted(range(m.njnt), key=lambda j: int(m.jnt_qposadr[j]))
    types = []
    for j in ids:
        t = int(m.jnt_type[j])
        if t == int(mujoco.mjtJoint.mjJNT_HINGE):
            types.append("R")
        elif t == int(mujoco.mjtJoint.mjJNT_SLIDE):
            types.append("P")
        else:
            raise ValueError(f"joint {j} of the model is neither a hinge nor a slide: a DH table "
                             f"has revolute and prismatic joints only")
    for prev, nxt in itertools.pairwise(ids):
        b, target = int(m.jnt_bodyid[nxt]), int(m.jnt_bodyid[prev])
        while b not in (target, 0):
            b = int(m.body_parentid[b])
        if b != target:
            raise ValueError("the model's joints are not one serial chain")
    return ids, types


def _types(joint_types, model_types) -> list[str]:
    if joint_types is None:
        return list(model_types)
    names = {"R": "R", "P": "P", "revolute": "R", "prismatic": "P"}
    if isinstance(joint_types, str):
        joint_types = list(joint_types)
    types = []
    for t in joint_types:
        if t not in names:
            raise ValueError(f"joint_types must be 'R' or 'P' per joint; got {t!r}")
        types.append(names[t])
    if len(types) != len(model_types):
        raise ValueError(f"joint_types has {len(types)} entries; the model has "
                         f"{len(model_types)} joints")
    if types != list(model_types):
        raise ValueError(f"joint_types {''.join(types)} do not match the model's joints "
                         f"{''.join(model_types)}")
    return types


def _rows(rows, n: int) -> np.ndarray:
    try:
        rows = list(rows)
    except TypeError:
        raise ValueError(say("assignment.rows.not_sequence", n=n,
                             type=type(rows).__name__)) from None
    if len(rows) != n:
        raise ValueError(say("assignment.rows.count", n=n, count=len(rows)))
    out = np.empty((n, 4))
    for i, row in enumerate(rows):
        try:
            row = list(row)
        except TypeError:
            raise ValueError(say("assignment.rows.row_not_sequence", row=i + 1,
                                 value=repr(row))) from None
        if len(row) != 4:
            raise ValueError(say("assignment.rows.row_length", row=i + 1, count=len(row)))
        for k, v in enumerate(row):
            if isinstance(v, bool) or not isinstance(v, numbers.Real | np.number) or \
                    isinstance(v, complex | np.complexfloating):
                raise ValueError(say("assignment.rows.not_number", row=i + 1, entry=k + 1,
                                     value=repr(v)))
            if not math.isfinite(float(v)):
                raise ValueError(say("assignment.rows.not_finite", row=i + 1, entry=k + 1,
                                     value=repr(v)))
            out[i, k] = float(v)
    return out


class _Mujoco:
    """MuJoCo's axis lines and link poses at the configurations, computed once."""

    def __init__(self, m, ids, types, configurations, seed):
        import mujoco

        n = len(ids)
        if configurations is None:
            rng = np.random.default_rng(seed)
            q = np.zeros((N_RANDOM + 1, n))
            for k, j in enumerate(ids):
                if m.jnt_limited[j]:
                    lo, hi = m.jnt_range[j]
                elif types[k] == "R":
                    lo, hi = -math.pi, math.pi
                else:
                    lo, hi = -PRISMATIC_SPAN, PRISMATIC_SPAN
                q[1:, k] = rng.uniform(lo, hi, N_RANDOM)
        else:
            q = np.asarray(configurations, dtype=float).reshape(-1, n)
        self.q = q
        data = mujoco.MjData(m)
        N = len(q)
        self.anchor, self.axis = np.empty((N, n, 3)), np.empty((N, n, 3))
        self.body = np.zeros((N, n, 4, 4))
        bodies = [int(m.jnt_bodyid[j]) for j in ids]
        adr = [int(m.jnt_qposadr[j]) for j in ids]
        for k, qk in enumerate(q):
            data.qpos[:] = m.qpos0
            data.qpos[adr] = qk
            mujoco.mj_kinematics(m, data)
            self.anchor[k] = data.xanchor[ids]
            self.axis[k] = data.xaxis[ids]
            self.body[k, :, :3, :3] = data.xmat[bodies].reshape(n, 3, 3)
            self.body[k, :, :3, 3] = data.xpos[bodies]
            self.body[k, :, 3, 3] = 1.0
        # rigidity is checked for a joint alone at the end of its body's joints
        self.rigid = [k == n - 1 or bodies[k + 1] != bodies[k] for k in range(n)]
        # F_1: on joint 1's axis, fixed to its body (z = axis, origin = anchor)
        z = self.axis[:, 0]
        x = _perpendicular(z[0])
        F0 = np.eye(4)
        F0[:3, :3] = np.column_stack([x, np.cross(z[0], x), z[0]])
        F0[:3, 3] = self.anchor[0, 0]
        local = np.linalg.inv(self.body[0, 0]) @ F0
        self.F1 = self.body[:, 0] @ local


def _perpendicular(z):
    e = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = e - (e @ z) * z
    return x / np.linalg.norm(x)


# ------------------------------------------------------------------------------------- the rule
def _chain_frames(table, types, signs, q):
    from lab.dh import Chain, DHRow

    chain = Chain([DHRow(alpha=r[0], a=r[1], d=r[2], theta=r[3],
                         joint="revolute" if t == "R" else "prismatic")
                   for r, t in zip(table, types, strict=True)])
    return chain.frames(q * signs)           # (N, n+1, 4, 4), in B_0


def _screw(psi, t):
    c, s = math.cos(psi), math.sin(psi)
    S = np.eye(4)
    S[:2, :2] = ((c, -s), (s, c))
    S[2, 3] = t
    return S


def _fit(Y, mj, upto, signs):
    """(ψ, t) of B_1 = F_1 Screw_z(ψ, t) from the axis lines of frames 2 … upto (indices 1 …)."""
    Finv = np.linalg.inv(_F1(mj, signs))                           # (N, 4, 4)
    sl = slice(1, upto)
    u = Y[:, sl, :3, 2]                                            # chain z in B_1
    mu = np.cross(Y[:, sl, :3, 3], u)
    v = np.einsum("nab,nkb->nka", Finv[:, :3, :3], mj.axis[:, sl]) * signs[None, sl, None]
    p = np.einsum("nab,nkb->nka", Finv[:, :3, :3], mj.anchor[:, sl]) + Finv[:, None, :3, 3]
    nu = np.cross(p, v)
    uh, vh = u[..., :2].reshape(-1, 2), v[..., :2].reshape(-1, 2)
    if np.sum(uh * uh) > 1e-12:
        a, b = uh, vh
    else:
        a, b = mu[..., :2].reshape(-1, 2), nu[..., :2].reshape(-1, 2)
    cross = np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    dot = np.sum(a * b)
    psi = math.atan2(cross, dot) if abs(cross) + abs(dot) > 1e-15 else 0.0
    R = _screw(psi, 0.0)[:3, :3]
    w = np.cross(np.array([0.0, 0.0, 1.0]), v)
    rest = nu - mu @ R.T
    ww = np.sum(w * w)
    t = float(np.sum(w * rest) / ww) if ww > 1e-12 else 0.0
    return psi, t


_FLIP = np.diag([1.0, -1.0, -1.0, 1.0])


def _F1(mj, signs):
    """F_1 with z along joint 1's axis in the sense signs[0]."""
    return mj.F1 if signs[0] > 0 else mj.F1 @ _FLIP


def _evaluate(table, types, s0, mj, tol):
    """Fit the table frame by frame, choosing each joint's sense as its frame is added (the
    sense of joint k changes only frame k's direction and the frames after it), backtracking
    when an earlier choice was ambiguous (a line through z_1 fits both ways). Returns (the
    first wrong frame's index or None, per-frame errors, world frames, signs) of the search
    branch that got furthest."""
    n = mj.q.shape[1]
    cache = {}

    def frames(sg):
        key = tuple(sg)
        if key not in cache:
            D = _chain_frames(table, types, sg, mj.q)
            cache[key] = np.linalg.inv(D[:, 1])[:, None] @ D[:, 1:]   # B_i in B_1
        return cache[key]

    def attempt(sg, upto):
        Y = frames(sg)
        psi, t = _fit(Y, mj, upto, sg)
        W = _F1(mj, sg)[:, None] @ _screw(psi, t) @ Y             # world frames B_1 … B_n
        err = _errors(W, mj, sg)
        return max(max(err[i].values()) for i in range(upto)), W, err

    best = []       # [(rank, result)]

    def search(signs, upto, prev):
        if upto > n:
            W, err = prev
            best[:] = [((n, 0.0), (None, err, W, signs))]
            return True
        tries = []
        for sk in (1.0, -1.0):
            sg = signs.copy()
            sg[upto - 1] = sk
            worst, W, err = attempt(sg, upto)
            tries.append((worst, sg, W, err))
        good = [x for x in tries if x[0] <= tol]
        for _, sg, W, err in good:
            if search(sg, upto + 1, (W, err)):
                return True
        if not good:
            worst, sg, W, err = min(tries, key=lambda x: x[0])
            if prev is not None:            # the frames before were right with that fit
                W, err = prev
            rank = (upto - 1, -worst)
            if not best or rank > best[0][0]:
                best[:] = [(rank, (upto - 1, err, W, sg))]
        return False

    signs = np.ones(n)
    signs[0] = s0
    if n == 1:
        W = _F1(mj, signs)[:, None] @ frames(signs)
        return None, _errors(W, mj, signs), W, signs
    search(signs, 2, None)
    return best[0][1]


def _errors(W, mj, signs):
    n = W.shape[1]
    out = []
    for i in range(n):
        z = W[:, i, :3, 2]
        axis = mj.axis[:, i] * signs[i]
        direction = float(np.max(np.arctan2(np.linalg.norm(np.cross(z, axis), axis=-1),
                                             np.sum(z * axis, -1))))
        rel = W[:, i, :3, 3] - mj.anchor[:, i]
        off = rel - np.sum(rel * mj.axis[:, i], -1)[:, None] * mj.axis[:, i]
        position = float(np.max(np.linalg.norm(off, axis=-1)))
        rigidity = 0.0
        if mj.rigid[i]:
            X = np.linalg.inv(mj.body[:, i]) @ W[:, i]
            rigidity = float(np.max(np.abs(X - X[0])))
        out.append({"position": position, "direction": direction, "rigidity": rigidity})
    return out


def _judge(table, types, mj, tol):
    """(first wrong frame index or None, errors, signs, world frames): of the two senses of
    z_1, the one whose first wrong frame comes last (then the smaller error)."""
    best = None
    for s0 in (1.0, -1.0):
        first, err, W, signs = _evaluate(table, types, s0, mj, tol)
        n = len(types)
        rank = (n if first is None else first,
                -(0.0 if first is None else max(err[first].values())))
        if best is None or rank > best[0]:
            best = (rank, first, err, signs, W)
        if first is None:
            break
    return best[1:]


def check_table(model, rows, joint_types=None, *, configurations=None, seed=0,
                tol=1e-9) -> Verdict:
    """Whether ``rows`` is a correct modified-DH table of ``model`` (see the module docstring).

    ``model``: an MJCF path, a shipped model name (``"scara"``, ``"stanford"``, ``"puma560"``:
    :func:`lab.robots.model_file`) or an ``MjModel``; ``rows``: n rows (alpha_prev, a_prev, d,
    theta) in metres and radians; ``joint_types``: "R"/"P" per joint (default: the model's).
    ``configurations``: (N, n) joint values to check at (default: q = 0 and 4 random ones
    within the joint ranges, drawn with ``seed``). Bad input raises ``ValueError``.
    """
    m = _load(model)
    ids, model_types = model_joints(m)
    types = _types(joint_types, model_types)
    n = len(ids)
    table = _rows(rows, n)
    if configurations is not None:
        configurations = np.asarray(configurations, dtype=float)
        if configurations.ndim != 2 or configurations.shape[1] != n or \
                not np.all(np.isfinite(configurations)):
            raise ValueError(f"configurations must be finite, of shape (N, {n}); got shape "
                             f"{configurations.shape}")
    mj = _Mujoco(m, ids, types, configurations, seed)
    tol = float(tol)
    first, err, signs, W = _judge(table, types, mj, tol)
    errors = tuple(dict(e, flipped=bool(s < 0)) for e, s in zip(err, signs, strict=True))
    if first is None:
        return Verdict(True, None, "", None, errors)
    reason, mistake, row = _diagnose(table, types, mj, first, err[first], signs, W, tol)
    return Verdict(False, first + 1, reason, mistake, errors, row)


# ------------------------------------------------------------------------------------- diagnosis
def _fixes(table, types, i, mj, signs, W):
    """Candidate corrections (mistake, reason, corrected table, row index) for a first wrong
    frame index i, simplest first."""
    from lab.dh import Chain, DHRow

    k = i + 1      # 1-based frame number; its row is table[i], the row before table[i - 1]
    out = []
    try:
        std = Chain([DHRow(alpha=x[0], a=x[1], d=x[2], theta=x[3]) for x in table],
                    convention="standard").to_modified()
        fixed = np.array([(x.alpha, x.a, x.d, x.theta) for x in std.rows])
        out.append(("standard_dh", say("assignment.standard_dh", k=k, prev=k - 1), fixed, i))
    except ValueError:
        pass
    for r in (i, i - 1):
        if r >= 1 and table[r, 0] != 0 and abs(abs(table[r, 0]) - math.pi) > 1e-12:
            fixed = table.copy()
            fixed[r, 0] = -fixed[r, 0]
            out.append(("alpha_sign", say("assignment.alpha_sign", r=r, row=r + 1, next=r + 1),
                        fixed, r))
    if table[i, 1] != 0:
        fixed = table.copy()
        fixed[i, 1] = -fixed[i, 1]
        out.append(("a_sign", say("assignment.a_sign", k=k, prev=k - 1), fixed, i))
    try:
        out += _value_fixes(table, i, mj, signs, W)
    except (ValueError, np.linalg.LinAlgError):
        pass
    if table[i, 1] != table[i, 2]:
        fixed = table.copy()
        fixed[i, 1], fixed[i, 2] = table[i, 2], table[i, 1]
        out.append(("swapped_a_d", say("assignment.swapped_a_d", k=k, prev=k - 1), fixed, i))
    for delta, text in ((math.pi / 2, "+π/2"), (-math.pi / 2, "−π/2"), (math.pi, "π")):
        fixed = table.copy()
        fixed[i - 1, 3] += delta
        out.append(("theta_offset", say("assignment.theta_offset", k=k, prev=k - 1, offset=text),
                    fixed, i - 1))
    return out


def _value_fixes(table, i, mj, signs, W):
    """a_{i-1} or d_{i-1} replaced by the value that puts z_i on the axis, frame i-1 right."""
    Binv = np.linalg.inv(W[0, i - 1])        # frame i-1 (right) in the world at q = 0
    v = Binv[:3, :3] @ (mj.axis[0, i] * signs[i])
    p = Binv[:3, :3] @ mj.anchor[0, i] + Binv[:3, 3]
    k = i + 1
    out = []
    if abs(v[0]) < 1e-9:
        fixed = table.copy()
        fixed[i, 1] = p[0]
        swapped = (abs(p[0] - table[i, 2]) < 1e-6 and table[i, 2] != 0
                   and table[i, 1] != table[i, 2])
        if swapped:
            fixed[i, 2] = table[i, 1]
            out.append(("swapped_a_d", say("assignment.swapped_a_d", k=k, prev=k - 1), fixed, i))
        else:
            out.append(("a_off", say("assignment.a_off", k=k, prev=k - 1, right=_num(p[0]),
                                     given=_num(table[i, 1])), fixed, i))
        if abs(v[1]) > 1e-9:
            delta = p[2] - p[1] * v[2] / v[1]
            fixed = table.copy()
            fixed[i - 1, 2] += delta
            out.append(("d_off", say("assignment.d_off", k=k, prev=k - 1, delta=_num(delta)),
                        fixed, i - 1))
    return out


def _diagnose(table, types, mj, i, err, signs, W, tol):
    k = i + 1
    # a correction that makes the whole table right wins; else one that puts frame i right
    judged = []
    for mistake, reason, fixed, r in _fixes(table, types, i, mj, signs, W):
        first = _judge(fixed, types, mj, tol)[0]
        if first is None:
            judged = [(mistake, reason, fixed, r)]
            break
        if first > i:
            judged.append((mistake, reason, fixed, r))
    if judged:
        mistake, reason, fixed, r = judged[0]
        if mistake == "standard_dh":            # the whole table changes: no one row
            return reason, mistake, None
        return reason, mistake, (r + 1, tuple(float(x) for x in fixed[r]))
    if err["direction"] > tol:
        angle = math.degrees(err["direction"])
        return (say("assignment.not_parallel", k=k, prev=k - 1, angle=f"{angle:.4g}"),
                "not_parallel", None)
    if err["position"] > tol:
        return (say("assignment.parallel_offset", k=k, prev=k - 1,
                    distance=f"{err['position']:.6g}"), "parallel_offset", None)
    return say("assignment.not_rigid", k=k), "not_rigid", None


# ------------------------------------------------------------------------------------- grading
def grade_table(student, cases, func: str, model, *, tol: float = 1e-6, seed: int = 0):
    """Grade ``student.call(func)`` (no arguments: n rows) against ``model`` (a path, a shipped
    model name or an MjModel) and return the :class:`Verdict` (None for an unusable answer).

    One value case per frame B_2 … B_n (B_1 is right for any row 1: B_0 is free), keyed by that
    joint's MuJoCo axis line (anchor and direction at q = 0): a frame passes when it and every
    frame before it are right. A lone pass earns nothing (the plugin's rule), so a table that
    gets only z_2 right, or any constant that fits nothing, scores 0. ``tol`` is 1e-6, as in the
    other exercises, so that float32 answers pass; every mistake the diagnosis names is off by
    1e-3 or more.

    The feedback (the official grade) names the first wrong frame, the diagnosed mistake and
    the row to fix as received, never a corrected row: the corrected row
    (:attr:`Verdict.expected_row`) stays with :func:`check_table`'s caller.
    """
    m = _load(model)
    ids, types = model_joints(m)
    mj = _Mujoco(m, ids, types, None, seed)
    keys = {k: np.concatenate([mj.anchor[0, k - 1], mj.axis[0, k - 1]])
            for k in range(2, len(ids) + 1)}
    got = student.call(func)
    try:
        verdict = check_table(m, got, types, seed=seed, tol=tol)
    except ValueError as exc:
        for k, key in keys.items():
            cases.check(False, input=say("assignment.input", func=func, k=k), got=got,
                        func=func, key=key, tol=tol, note=say("assignment.unusable", error=exc))
        return None
    rows = np.asarray(got, dtype=float)
    for k, key in keys.items():
        ok = verdict.ok or k < verdict.frame
        note = mistake = None
        if not ok and k == verdict.frame:
            mistake = say("assignment.mistake", reason=verdict.reason)
            before = "B_1" if k == 2 else f"B_1 … B_{k - 1}"   # the frames before, all right
            note = say("assignment.first_wrong", k=k, before=before, tol=f"{tol:g}")
            if verdict.expected_row is not None:  # the row to fix, never a corrected one
                r = verdict.expected_row[0]
                note += say("assignment.row", r=r, prev=r - 1, yours=_row_text(rows[r - 1]))
        elif not ok:
            note = say("assignment.after", k=k, first=verdict.frame)
        got_row = None
        if not ok:
            r = verdict.expected_row[0] if verdict.expected_row is not None else k
            got_row = rows[r - 1]
        cases.check(ok, input=say("assignment.input", func=func, k=k), func=func,
                    key=key, tol=tol, got=got_row, note=note, mistake=mistake)
    return verdict


def _row_text(row) -> str:
    return "(" + ", ".join(_num(v) for v in row) + ")"


def _num(x) -> str:
    x = float(x)
    return "0" if abs(x) < 1e-12 else f"{x:.6g}"
