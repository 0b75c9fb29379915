"""Exercise 8: inverse kinematics, every RRR solution for a tool point, and one DLS step.

Answer key:

- ``rrr_ik_all(p, l, l3)``: no list of solutions. Each target p is MuJoCo's site ``P`` of the
  RRR (``models/rrr.xml``, or a model generated from :func:`lab.robots.rrr` for other lengths)
  at some configuration, or a point out of reach. Each returned row q is placed on the same
  model and must bring site P to p; two rows are the same solution when the model's frames
  B1, B2, B3 agree (q and q + 2π are one configuration). How many solutions there are follows
  from the geometry (‖p‖ against |l − l3| and l + l3): 4 inside the workspace, 2 on its
  boundary (the arm straight, q_3 = 0, or folded, q_3 = π: the two elbow solutions are one),
  0 outside. Targets on the z_0 axis (infinitely many solutions) are not asked.

  Cases per target with k solutions: one per solution ("solution j of k": at least j distinct
  rows reach p), so that a missing branch loses that branch's cases, and one that the answer is
  exactly these (every row reaches p, none twice, k of them). All cases of a target share its
  key p; the cases of targets out of reach share the key "none" (an empty answer there is only
  worth something next to right answers elsewhere).
- ``dls_step(J, e, lam)``: J is MuJoCo's Jacobian (``mj_jacSite``) of the RRR's site P or the
  Panda's site ``flange`` at a configuration, e = target − current position of that site in
  MuJoCo; Δq must solve the damped least-squares normal equations
  (JᵀJ + λ² I) Δq = Jᵀ e (mathematics: the minimiser of ‖J Δq − e‖² + λ² ‖Δq‖², the same
  Δq as Jᵀ (J Jᵀ + λ² I)⁻¹ e).
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from lab.grading.checks.answers import (
    TOL,
    TOL_TEXT,
    call_text,
    check_value,
    error,
    fmt,
    rng,
    rrr_poses,
    rrr_sim,
)
from lab.grading.checks.answers_motion import dls_key, solution_count
from lab.grading.diagnose import diagnose
from lab.locale import say
from lab.robots import MODELS_DIR, RRR_L, RRR_L3, RRR_Q
from lab.sim import Sim

pytestmark = pytest.mark.exercise(8)

#: Targets are drawn at least this far (m) from the z_0 axis (where q_1 is free).
OFF_AXIS = 0.05


def _targets(name: str, count: int, l: float, l3: float, q3=None) -> list[np.ndarray]:
    """Site P of the RRR at random configurations (q_3 fixed if given), off the z_0 axis."""
    g = rng(name)
    out = []
    while len(out) < count:
        q = g.uniform(-math.pi, math.pi, 3)
        if q3 is not None:
            q[2] = q3
        p = rrr_poses(q, l, l3)[0, 4, :3, 3]
        if math.hypot(p[0], p[1]) > OFF_AXIS:
            out.append(p)
    return out


def _unreachable(l: float, l3: float) -> list[np.ndarray]:
    """Points out of reach: beyond l + l3, and (when l ≠ l3) inside |l − l3|, at half of it."""
    direction = np.array([0.6, -0.48, 0.64])                # a unit vector
    points = [direction * (l + l3 + 0.1)]
    if abs(l - l3) > 1e-3:
        points.append(direction * (abs(l - l3) / 2))
    return points


def _rows(got) -> np.ndarray | None:
    """The student's answer as rows (k, 3), or None if it is not such an array."""
    got = np.asarray(got, dtype=float)
    if got.size == 0:
        return np.zeros((0, 3))
    if got.ndim != 2 or got.shape[1] != 3:
        return None
    return got


def _distinct_reaching(rows: np.ndarray, p, l: float, l3: float) -> tuple[int, int, int]:
    """(rows that bring site P to p, of them the distinct configurations, rows that do not)."""
    if not len(rows):
        return 0, 0, 0
    if not np.all(np.isfinite(rows)):
        return 0, 0, len(rows)
    poses = rrr_poses(rows, l, l3)                          # (k, 5, 4, 4): B0 … B3, P
    reach = [error(D[4, :3, 3], p) <= TOL for D in poses]
    kept: list[np.ndarray] = []
    for ok, D in zip(reach, poses, strict=True):
        if ok and not any(error(D[1:4], E) <= TOL for E in kept):
            kept.append(D[1:4])
    return sum(reach), len(kept), len(rows) - sum(reach)


def check_ik(student, cases, p, l: float, l3: float) -> None:
    """The cases of one target (see the module docstring)."""
    p = np.asarray(p, dtype=float)
    k = solution_count(p, l, l3)
    args = (p, l, l3)
    got = student.call("rrr_ik_all", *args)
    rows = _rows(got)
    key = p if k else "none"
    text = call_text("rrr_ik_all", *args)
    if rows is None:
        note = say("checks_ex8.rows_shape", shape=np.shape(got))
        for _ in range(k + 1):
            cases.check(False, input=text, got=got, note=note, func="rrr_ik_all", key=key,
                        tol=TOL)
        return
    _, distinct, wrong = _distinct_reaching(rows, p, l, l3)
    mistake = None
    if distinct < k or wrong or len(rows) != k:
        mistake = diagnose("rrr_ik_all", args, rows, k)
    for j in range(1, k + 1):
        ok = distinct >= j
        cases.check(ok, input=say("checks_ex8.solution_j", call=text, j=j, k=k),
                    expected=say("checks_ex8.reaches", p=fmt(p)), got=rows, func="rrr_ik_all",
                    key=key, tol=TOL, mistake=None if ok else mistake,
                    note=None if ok else say("checks_ex8.found", distinct=distinct, k=k,
                                             tol=TOL_TEXT))
    exact = wrong == 0 and distinct == k and len(rows) == k
    note = None
    if wrong:
        note = say("checks_ex8.wrong_rows", wrong=wrong, tol=TOL_TEXT)
    elif not exact:
        note = say("checks_ex8.repeated", rows=len(rows), k=k)
    cases.check(exact, input=say("checks_ex8.exactly", call=text, k=k),
                expected=say("checks_ex8.count", k=k), got=rows, func="rrr_ik_all", key=key,
                tol=TOL, mistake=None if exact else mistake, note=note)


def check_ik_set(student, cases, name: str, l: float, l3: float, inside: int,
                 boundary: bool = True, lecture: bool = False) -> None:
    """``inside`` targets inside the workspace (the first at the lecture's q if ``lecture``),
    the two boundary ones (q_3 = 0 and π) and the points out of reach, for the RRR with
    lengths l, l3."""
    targets = [rrr_poses(RRR_Q, l, l3)[0, 4, :3, 3]] if lecture else []
    targets += _targets(name, inside - len(targets), l, l3)
    if boundary:
        targets += _targets(name + "/straight", 1, l, l3, q3=0.0)
        targets += _targets(name + "/folded", 1, l, l3, q3=math.pi)
    for p in targets + _unreachable(l, l3):
        check_ik(student, cases, p, l, l3)


@cache
def _panda() -> Sim:
    return Sim(MODELS_DIR / "panda.xml")


def _jacobian_and_error(sim: Sim, site: str, q, target_q, angular: bool):
    """J of ``site`` at q (jacp, or [jacp; jacr]) and e = its position at target_q minus at q
    (with the orientation error's axis-angle vector, ω-like, when ``angular``)."""
    goal = sim.site_poses([site], np.asarray(target_q, dtype=float))[0]
    now = sim.site_poses([site], np.asarray(q, dtype=float))[0]
    jacp, jacr = sim.site_jacobian(site, q=np.asarray(q, dtype=float))
    e = goal[:3, 3] - now[:3, 3]
    if not angular:
        return jacp, e
    R = goal[:3, :3] @ now[:3, :3].T                       # the rotation still to do, in W
    angle = math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    w = axis * (angle / (2 * math.sin(angle))) if angle > 1e-9 else 0.5 * axis
    return np.vstack([jacp, jacr]), np.concatenate([e, w])


def check_dls(student, cases, J, e, lam: float) -> None:
    args = (J, e, lam)
    check_value(cases, "dls_step", args, student.call("dls_step", *args), dls_key(J, e, lam))


def _dls_inputs(name: str):
    """(J, e, λ): the RRR's P at the lecture's q towards q + (0.1, 0.2, 0.3) (λ = 0.1) and at
    2 random configurations towards others (λ 0.01, 0.5), near the straight arm (q_3 = 0.001,
    λ = 0.1) and exactly straight (λ = 0.05); the Panda's flange, position only (3 × 7, λ = 0
    and 0.1) and position and orientation (6 × 7, λ = 0.05)."""
    g = rng(name)
    rrr = rrr_sim(RRR_L, RRR_L3)
    q = np.array(RRR_Q)
    out = [(*_jacobian_and_error(rrr, "P", q, q + np.array([0.1, 0.2, 0.3]), False), 0.1)]
    for lam in (0.01, 0.5):
        q, goal = g.uniform(-math.pi, math.pi, (2, 3))
        out.append((*_jacobian_and_error(rrr, "P", q, goal, False), lam))
    for q3, lam in ((1e-3, 0.1), (0.0, 0.05)):
        q = np.array([0.3, -0.5, q3])
        out.append((*_jacobian_and_error(rrr, "P", q, q + np.array([0.1, 0.2, 0.3]), False), lam))
    panda = _panda()
    for angular, lam in ((False, 0.0), (False, 0.1), (True, 0.05)):
        q = g.uniform(-1.0, 1.0, panda.nq)
        out.append((*_jacobian_and_error(panda, "flange", q, q + g.uniform(-0.2, 0.2, panda.nq),
                                         angular), lam))
    return out


@pytest.mark.title(ko="rrr_ik_all(p, l, l3)의 모든 해가 MuJoCo 모델의 site P를 p에 놓고, "
                      "해의 개수가 기하와 맞는다")
@pytest.mark.points(5)
def test_rrr_ik_all(student, cases):
    """rrr_ik_all(p, l, l3) returns every solution: each puts MuJoCo's site P on p.

    models/rrr.xml: 4 targets inside the workspace (P at the lecture's q and 3 random; 4
    solutions: 5 cases each), 2 on its boundary (2 solutions: 3 cases each), 2 out of reach
    (1 case each); a generated model with l = 0.7, l3 = 0.25: 2 targets inside and 2 out of
    reach (12 cases). 40 cases.
    """
    check_ik_set(student, cases, "rrr_ik_all", RRR_L, RRR_L3, inside=4, lecture=True)
    check_ik_set(student, cases, "rrr_ik_all/l", 0.7, 0.25, inside=2, boundary=False)


@pytest.mark.title(ko="dls_step(J, e, lam)이 MuJoCo 자코비안에서 감쇠 최소제곱 정규방정식을 푼다")
@pytest.mark.points(3)
def test_dls_step(student, cases):
    """dls_step(J, e, lam) solves the damped least-squares normal equations.

    (JᵀJ + λ² I) Δq = Jᵀ e, with J from mj_jacSite: the RRR's site P (3 × 3) at 3 random
    configurations, near and at the straight arm; the Panda's flange (3 × 7 and 6 × 7). 8 cases.
    """
    for J, e, lam in _dls_inputs("dls_step"):
        check_dls(student, cases, J, e, lam)


@pytest.mark.title(ko="역기구학, 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(2)
def test_ik_hidden(student, cases):
    """Inverse kinematics, more inputs.

    rrr_ik_all for a longer RRR (l = 1.3, l3 = 0.5: 2 inside, 2 on the boundary, 2 out of
    reach; 18 cases) and one whose tool is longer than its link (l = 0.3, l3 = 0.5: 1 inside,
    1 beyond reach; 6 cases); dls_step at 8 more inputs (8 cases).
    """
    check_ik_set(student, cases, "ik_hidden", 1.3, 0.5, inside=2)
    for p in _targets("ik_hidden/short", 1, 0.3, 0.5) + _unreachable(0.3, 0.5)[:1]:
        check_ik(student, cases, p, 0.3, 0.5)
    for J, e, lam in _dls_inputs("ik_hidden/dls"):
        check_dls(student, cases, J, e, lam)
