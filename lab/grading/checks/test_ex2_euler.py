"""Exercise 2: Z-X-Z Euler angles, Cardan X-Y-Z angles, and their angle-rate maps.

Answer key:

- ``matrix_from_euler_zxz`` / ``matrix_from_cardan_xyz``: the orientation of site K of
  ``models/gimbal_zxz.xml`` / ``models/gimbal_xyz.xml`` (three nested hinges, qpos = the angles);
- ``euler_zxz_from_matrix`` / ``cardan_xyz_from_matrix``: R is the gimbal's K at some angles;
  the student's angles, set on the same gimbal, must give R again (any angles that do are
  right, which settles the singular matrices) and the middle angle must lie in its range:
  ϑ in [0, π], β in [−π/2, π/2];
- ``euler_zxz_rates`` / ``cardan_xyz_rates``: J_K(q), the body-frame angular Jacobian of site K
  from ``mj_jacSite`` rotated into K, must map the student's rates back to ω_K:
  J_K(q) · rates = ω_K. Where J_K is singular the map does not exist and the function must
  raise: at sin ϑ = 0 (ϑ = 0 and ϑ = π, notebooks/errata.md#e4) for Z-X-Z, at cos β = 0
  (β = ±π/2, gimbal lock, notebooks/errata.md#e5) for X-Y-Z.

The feedback (notes, case labels) comes from :mod:`lab.locale` (area ``checks_ex2``), the
Korean titles from ``@pytest.mark.title(ko=…)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.grading.checks.answers import (
    TOL,
    TOL_TEXT,
    call_text,
    check_value,
    error,
    gimbal_body_jacobian,
    gimbal_orientation,
    rng,
)
from lab.grading.diagnose import diagnose
from lab.grading.isolation.sandbox import StudentError
from lab.locale import say

pytestmark = pytest.mark.exercise(2)

PI = math.pi
#: Exception types accepted as "raised at the singularity": ValueError or an arithmetic error.
#: Only the class name crosses the process boundary, so a subclass the student defines cannot be
#: recognised as a ValueError; any class whose name contains "Singular" (SingularityError,
#: SingularMatrixError, …) is accepted too.
SINGULARITY_ERRORS = frozenset({"ValueError", "ZeroDivisionError", "FloatingPointError",
                                "ArithmeticError"})

#: Per gimbal: the graded functions, the angle and rate names, and the middle angle's range.
FROM_MATRIX = {"zxz": "euler_zxz_from_matrix", "xyz": "cardan_xyz_from_matrix"}
RATES = {"zxz": "euler_zxz_rates", "xyz": "cardan_xyz_rates"}
ANGLE_NAMES = {"zxz": "(ψ, ϑ, φ)", "xyz": "(α, β, γ)"}
RATE_NAMES = {"zxz": "(ψ̇, ϑ̇, φ̇)", "xyz": "(α̇, β̇, γ̇)"}
MIDDLE_RANGE = {"zxz": (0.0, PI), "xyz": (-PI / 2, PI / 2)}


def _angles(name: str, count: int, middle: tuple[float, float]) -> np.ndarray:
    """``count`` angle triples: outer and inner uniform in [−π, π], the middle one in ``middle``."""
    g = rng(name)
    q = g.uniform(-PI, PI, (count, 3))
    q[:, 1] = g.uniform(*middle, count)
    return q


def _check_matrix(student, cases, func: str, which: str, configurations) -> None:
    q = np.asarray(configurations, dtype=float)
    for angles, want in zip(q, gimbal_orientation(which, q), strict=True):
        args = tuple(float(a) for a in angles)
        check_value(cases, func, args, student.call(func, *args), want)


ZXZ_SPECIAL = [(0, 0, 0), (PI / 2, 0, 0), (0, PI / 2, 0), (0, 0, PI / 2), (PI / 6, PI / 4, PI / 3),
               (0.3, 0.0, -0.2), (0.3, PI, -0.2), (-2.0, -0.7, 2.5)]


@pytest.mark.title(ko="matrix_from_euler_zxz: Z-X-Z 짐벌의 site K와 같은 자세")
@pytest.mark.points(3)
def test_matrix_from_euler_zxz(student, cases):
    """matrix_from_euler_zxz equals the Z-X-Z gimbal's site K.

    ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ) at 16 angle sets: quarter turns, ϑ = 0 and π, a negative ϑ,
    random.
    """
    q = np.concatenate([ZXZ_SPECIAL, _angles("matrix_from_euler_zxz", 8, (0.0, PI))])
    _check_matrix(student, cases, "matrix_from_euler_zxz", "zxz", q)


@pytest.mark.title(ko="matrix_from_cardan_xyz: X-Y-Z 짐벌의 site K와 같은 자세")
@pytest.mark.points(2)
def test_matrix_from_cardan_xyz(student, cases):
    """matrix_from_cardan_xyz equals the X-Y-Z gimbal's site K.

    ᴵA_K = A_x(α) A_y(β) A_z(γ) at 13 angle sets: quarter turns, β = ±π/2, random.
    """
    special = [(0, 0, 0), (PI / 2, 0, 0), (0, PI / 2, 0), (0, 0, PI / 2), (0.4, PI / 2, -0.3),
               (0.4, -PI / 2, -0.3), (PI / 6, PI / 4, PI / 3)]
    q = np.concatenate([special, _angles("matrix_from_cardan_xyz", 6, (-PI / 2, PI / 2))])
    _check_matrix(student, cases, "matrix_from_cardan_xyz", "xyz", q)


def _check_from_matrix(student, cases, which: str, configurations, label: str) -> None:
    """R = K of the gimbal ``which`` at each configuration; the student's angles must reproduce
    R there, with the middle angle in :data:`MIDDLE_RANGE` (``label``: a checks_ex2.label.*
    key, how the configurations are named)."""
    func = FROM_MATRIX[which]
    low, high = MIDDLE_RANGE[which]
    q = np.asarray(configurations, dtype=float)
    for angles, R in zip(q, gimbal_orientation(which, q), strict=True):
        got = np.asarray(student.call(func, R), dtype=float)
        text = say("checks_ex2.input.from_matrix", func=func, label=say(label),
                   angles=_triple(angles))
        if got.shape != (3,) or not np.all(np.isfinite(got)):
            cases.check(False, input=text, got=got, func=func, key=R, tol=TOL,
                        note=say("checks_ex2.three_angles", names=ANGLE_NAMES[which],
                                 shape=got.shape),
                        mistake=diagnose(func, (R,), got, R))
            continue
        again = gimbal_orientation(which, got)[0]
        err = error(again, R)
        in_range = low - TOL <= got[1] <= high + TOL
        ok = err <= TOL and in_range
        note = None
        if err > TOL:
            note = say("checks_ex2.off_r", angles=_triple(got), error=f"{err:.3g}",
                       tolerance=str(TOL_TEXT))
        elif not in_range:
            note = (say("checks_ex2.euler_range", theta=f"{got[1]:.6g}") if which == "zxz"
                    else say("checks_ex2.cardan_range", beta=f"{got[1]:.6g}"))
        # the answer is R itself (the angles are not unique at gimbal lock)
        cases.check(ok, input=text, expected=R, got=again, note=note, func=func, key=R, tol=TOL,
                    mistake=None if ok else diagnose(func, (R,), got, R))


def _triple(angles) -> str:
    return "(" + ", ".join(f"{float(a):.6g}" for a in angles) + ")"


@pytest.mark.title(ko="euler_zxz_from_matrix: 각이 짐벌에서 R을 재현하고 ϑ는 [0, π] 안에 있다")
@pytest.mark.points(3)
def test_euler_zxz_from_matrix(student, cases):
    """euler_zxz_from_matrix: the angles reproduce R on the gimbal, ϑ in [0, π].

    12 gimbal orientations with sin ϑ ≠ 0, three of them generated with a negative ϑ.
    """
    regular = _angles("euler_zxz_from_matrix", 8, (0.1, PI - 0.1))
    negative = _angles("euler_zxz_from_matrix/negative", 3, (-PI + 0.1, -0.1))
    q = np.concatenate([regular, negative, [(PI / 6, PI / 2, PI / 3)]])
    _check_from_matrix(student, cases, "zxz", q, "checks_ex2.label.angles")


@pytest.mark.title(ko="euler_zxz_from_matrix: 짐벌 잠김(ϑ = 0, π)에서")
@pytest.mark.points(2)
def test_euler_zxz_from_matrix_singular(student, cases):
    """euler_zxz_from_matrix at gimbal lock (ϑ = 0 and ϑ = π).

    Only ψ ± φ is determined there: any angles that reproduce the matrix on the gimbal are
    accepted, with ϑ in [0, π].
    """
    q = [(0.7, 0.0, 0.4), (-2.5, 0.0, 1.0), (0.0, 0.0, 0.0), (0.7, PI, 0.4), (2.0, PI, -1.3),
         (-1.0, PI, 0.0)]
    _check_from_matrix(student, cases, "zxz", q, "checks_ex2.label.singular")


@pytest.mark.title(
    ko="cardan_xyz_from_matrix: 각이 짐벌에서 R을 재현하고 β는 [−π/2, π/2] 안에 있다")
@pytest.mark.points(2)
def test_cardan_xyz_from_matrix(student, cases):
    """cardan_xyz_from_matrix: the angles reproduce R on the gimbal, β in [−π/2, π/2].

    12 X-Y-Z gimbal orientations with cos β ≠ 0, three of them generated with β beyond π/2
    (R's own β is then π − β).
    """
    regular = _angles("cardan_xyz_from_matrix", 8, (-PI / 2 + 0.1, PI / 2 - 0.1))
    beyond = _angles("cardan_xyz_from_matrix/beyond", 3, (PI / 2 + 0.1, PI - 0.1))
    q = np.concatenate([regular, beyond, [(PI / 6, PI / 4, PI / 3)]])
    _check_from_matrix(student, cases, "xyz", q, "checks_ex2.label.angles")


@pytest.mark.title(ko="cardan_xyz_from_matrix: 짐벌 잠김(β = ±π/2)에서")
@pytest.mark.points(1)
def test_cardan_xyz_from_matrix_singular(student, cases):
    """cardan_xyz_from_matrix at gimbal lock (β = ±π/2).

    Only α + γ (β = π/2) or α − γ (β = −π/2) is determined there: any angles that reproduce the
    matrix on the gimbal are accepted, with β in [−π/2, π/2].
    """
    q = [(0.7, PI / 2, 0.4), (-2.5, PI / 2, 1.0), (0.0, PI / 2, 0.0), (0.7, -PI / 2, 0.4),
         (2.0, -PI / 2, -1.3), (-1.0, -PI / 2, 0.0)]
    _check_from_matrix(student, cases, "xyz", q, "checks_ex2.label.singular")


def _check_rates(student, cases, which: str, configurations, omegas) -> None:
    func = RATES[which]
    for angles, omega in zip(configurations, omegas, strict=True):
        angles = np.asarray(angles, dtype=float)
        omega = np.asarray(omega, dtype=float)
        J = gimbal_body_jacobian(which, angles)
        rates = np.linalg.solve(J, omega)            # the rates MuJoCo's Jacobian needs
        got = np.asarray(student.call(func, angles, omega), dtype=float)
        text = call_text(func, angles, omega)
        if got.shape != (3,):
            cases.check(False, input=text, expected=rates, got=got, func=func, tol=TOL,
                        note=say("checks_ex2.three_rates", names=RATE_NAMES[which],
                                 shape=got.shape))
            continue
        # J · rates must give ω back; the residual scales with the size of the rates.
        residual = error(J @ got, omega) / max(1.0, float(np.max(np.abs(rates))))
        ok = residual <= TOL
        cases.check(ok, input=text, expected=rates, got=got, func=func, tol=TOL,
                    note=None if ok else say(
                        "checks_ex2.jacobian", mapped=_triple(J @ got), omega=_triple(omega),
                        error=f"{residual:.3g}", tolerance=str(TOL_TEXT)),
                    mistake=None if ok else diagnose(func, (angles, omega), got, rates))


@pytest.mark.title(ko="euler_zxz_rates: MuJoCo의 물체 좌표계 자코비안이 변화율을 ω_K로 되돌린다")
@pytest.mark.points(3)
def test_euler_zxz_rates(student, cases):
    """euler_zxz_rates: MuJoCo's body Jacobian maps the rates back to ω_K.

    J_K(ψ, ϑ, φ) · (ψ̇, ϑ̇, φ̇) = ω_K for 13 angle sets (|sin ϑ| ≥ 0.3) and body angular
    velocities; J_K is mj_jacSite's angular Jacobian of site K, rotated into K.
    """
    g = rng("euler_zxz_rates")
    q = _angles("euler_zxz_rates/angles", 10, (0.3, PI - 0.3))
    omegas = list(g.uniform(-1.0, 1.0, (10, 3)))
    q = np.concatenate([q, [(0.4, PI / 2, -0.6)] * 3])
    omegas += list(np.eye(3))
    _check_rates(student, cases, "zxz", q, omegas)


@pytest.mark.title(ko="cardan_xyz_rates: MuJoCo의 물체 좌표계 자코비안이 변화율을 ω_K로 되돌린다")
@pytest.mark.points(2)
def test_cardan_xyz_rates(student, cases):
    """cardan_xyz_rates: MuJoCo's body Jacobian of the X-Y-Z gimbal maps the rates back to ω_K.

    J_K(α, β, γ) · (α̇, β̇, γ̇) = ω_K for 13 angle sets (|cos β| ≥ 0.29) and body angular
    velocities; J_K is mj_jacSite's angular Jacobian of site K, rotated into K.
    """
    g = rng("cardan_xyz_rates")
    q = _angles("cardan_xyz_rates/angles", 10, (-PI / 2 + 0.3, PI / 2 - 0.3))
    omegas = list(g.uniform(-1.0, 1.0, (10, 3)))
    q = np.concatenate([q, [(0.4, 0.0, -0.6)] * 3])
    omegas += list(np.eye(3))
    _check_rates(student, cases, "xyz", q, omegas)


def _check_raises(student, cases, which: str, singular, regular) -> None:
    """Raising as a predicate (``cases.classify``): want=True at the ``singular`` angles (it
    must raise ValueError), want=False at the ``regular`` ones (it must return, whatever the
    value: the rates checks check that). Youden's J: raising always earns nothing."""
    func = RATES[which]
    classes = (say("checks_ex2.class.singular"), say("checks_ex2.class.regular"))
    omega = np.array([0.1, 0.2, 0.3])
    for angles, want in [(a, True) for a in singular] + [(a, False) for a in regular]:
        angles = np.asarray(angles, dtype=float)
        text = call_text(func, angles, omega)
        expected = say("checks_ex2.raises") if want else say("checks_ex2.returns")
        try:
            got = student.call(func, angles, omega)
        except StudentError as exc:
            if exc.kind != "exception":
                raise
            name = str(exc.exc_type)
            right = exc.raised(*SINGULARITY_ERRORS) or "Singular" in name
            note = None
            if not want:
                note = (say("checks_ex2.euler_exists", value=f"{math.sin(angles[1]):.3g}")
                        if which == "zxz" else
                        say("checks_ex2.cardan_exists", value=f"{math.cos(angles[1]):.3g}"))
            elif not right:
                note = say("checks_ex2.wrong_error", name=name)
            cases.classify(want and right, want=want, func=func, classes=classes,
                           input=text, expected=expected, got=say("checks_ex2.raised", name=name),
                           note=note)
            continue
        cases.classify(not want, want=want, func=func, classes=classes,
                       input=text, expected=expected, got=got,
                       note=None if not want else say(
                           "checks_ex2.euler_must_raise" if which == "zxz"
                           else "checks_ex2.cardan_must_raise"))


#: Beside each singular angle set, a regular one (ϑ moved 0.3 away) where it must return.
SINGULAR = [(0.3, 0.0, 0.2), (2.0, 0.0, -2.0), (0.3, PI, 0.2), (-1.0, PI, 0.5)]
REGULAR = [(0.3, 0.3, 0.2), (2.0, -0.3, -2.0), (0.3, PI - 0.3, 0.2), (-1.0, PI + 0.3, 0.5)]
#: The same for X-Y-Z: β = ±π/2, and β moved 0.3 away.
CARDAN_SINGULAR = [(0.3, PI / 2, 0.2), (2.0, PI / 2, -2.0), (0.3, -PI / 2, 0.2),
                   (-1.0, -PI / 2, 0.5)]
CARDAN_REGULAR = [(0.3, PI / 2 - 0.3, 0.2), (2.0, PI / 2 + 0.3, -2.0), (0.3, -PI / 2 + 0.3, 0.2),
                  (-1.0, -PI / 2 - 0.3, 0.5)]


@pytest.mark.title(ko="euler_zxz_rates: sin ϑ = 0(ϑ = 0, π)에서 ValueError를 낸다")
@pytest.mark.points(2)
def test_euler_zxz_rates_singular(student, cases):
    """euler_zxz_rates raises ValueError at sin ϑ = 0 (ϑ = 0 and ϑ = π).

    Errata entry 4 (notebooks/errata.md#e4): the singularity is at ϑ = π too.
    ZeroDivisionError and FloatingPointError are accepted as well. 4 singular angle sets, each
    beside a regular one (ϑ ± 0.3) where it must return instead; scored as a predicate, so
    raising everywhere earns nothing.
    """
    _check_raises(student, cases, "zxz", SINGULAR, REGULAR)


@pytest.mark.title(ko="cardan_xyz_rates: cos β = 0(β = ±π/2, 짐벌 잠김)에서 ValueError를 낸다")
@pytest.mark.points(1)
def test_cardan_xyz_rates_singular(student, cases):
    """cardan_xyz_rates raises ValueError at cos β = 0 (β = ±π/2, gimbal lock).

    Errata entry 5 (notebooks/errata.md#e5): the X-Y-Z singularity is at β = ±π/2, where the
    first and third axes align. ZeroDivisionError and FloatingPointError are accepted as well.
    4 singular angle sets, each beside a regular one (β ± 0.3) where it must return instead;
    scored as a predicate, so raising everywhere earns nothing.
    """
    _check_raises(student, cases, "xyz", CARDAN_SINGULAR, CARDAN_REGULAR)


@pytest.mark.title(ko="오일러 각과 카르단 각: 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(1)
def test_euler_hidden_angles(student, cases):
    """Euler and Cardan angles, more inputs.

    Angles beyond the principal ranges for both matrices, and nearly singular matrices
    (ϑ = 0.01 and π − 0.01) for euler_zxz_from_matrix.
    """
    g = rng("euler_hidden_angles")
    _check_matrix(student, cases, "matrix_from_euler_zxz", "zxz", g.uniform(-3 * PI, 3 * PI,
                                                                            (4, 3)))
    _check_matrix(student, cases, "matrix_from_cardan_xyz", "xyz", g.uniform(-3 * PI, 3 * PI,
                                                                             (4, 3)))
    _check_from_matrix(student, cases, "zxz", [(0.5, 0.01, -1.2), (-2.2, PI - 0.01, 0.9)],
                       "checks_ex2.label.nearly_singular")


@pytest.mark.title(ko="euler_zxz_rates: 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(1)
def test_euler_rates_hidden(student, cases):
    """euler_zxz_rates, more inputs.

    It raises at ϑ = −π and 2π (and returns at ϑ = −π + 0.3 and 2π − 0.3), and is right near
    the singularity (ϑ = 0.05) and with ϑ outside [0, π].
    """
    _check_raises(student, cases, "zxz", [(0.3, -PI, 0.2), (0.3, 2 * PI, 0.2)],
                  [(0.3, -PI + 0.3, 0.2), (0.3, 2 * PI - 0.3, 0.2)])
    _check_rates(student, cases, "zxz", [(0.2, 0.05, -0.4), (1.0, -2.0, 0.5), (-0.5, 4.0, 2.0)],
                 [(0.01, -0.02, 0.3), (0.5, 0.5, -0.5), (-0.3, 0.8, 0.1)])
