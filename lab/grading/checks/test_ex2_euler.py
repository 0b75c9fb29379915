"""Exercise 2: Z-X-Z Euler angles, Cardan X-Y-Z angles, and the Euler-rate map.

Answer key:

- ``matrix_from_euler_zxz`` / ``matrix_from_cardan_xyz``: the orientation of site K of
  ``models/gimbal_zxz.xml`` / ``models/gimbal_xyz.xml`` (three nested hinges, qpos = the angles);
- ``euler_zxz_from_matrix``: R is the gimbal's K at some angles; the student's angles, set on the
  same gimbal, must give R again (any angles that do are right, which settles the singular
  matrices) and ϑ must lie in [0, π];
- ``euler_zxz_rates``: J_K(q), the body-frame angular Jacobian of site K from ``mj_jacSite``
  rotated into K, must map the student's rates back to ω_K: J_K(q) · rates = ω_K. At sin ϑ = 0
  (ϑ = 0 and ϑ = π, notebooks/errata.md#e4) the map does not exist and the function must raise.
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
from lab.grading.sandbox import StudentError

pytestmark = pytest.mark.exercise(2)

PI = math.pi
#: Exception types accepted as "raised at the singularity": ValueError or an arithmetic error.
#: Only the class name crosses the process boundary, so a subclass the student defines cannot be
#: recognised as a ValueError; any class whose name contains "Singular" (SingularityError,
#: SingularMatrixError, …) is accepted too.
SINGULARITY_ERRORS = frozenset({"ValueError", "ZeroDivisionError", "FloatingPointError",
                                "ArithmeticError"})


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


@pytest.mark.points(3)
def test_matrix_from_euler_zxz(student, cases):
    """matrix_from_euler_zxz equals the Z-X-Z gimbal's site K.

    ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ) at 16 angle sets: quarter turns, ϑ = 0 and π, a negative ϑ,
    random.
    """
    q = np.concatenate([ZXZ_SPECIAL, _angles("matrix_from_euler_zxz", 8, (0.0, PI))])
    _check_matrix(student, cases, "matrix_from_euler_zxz", "zxz", q)


@pytest.mark.points(2)
def test_matrix_from_cardan_xyz(student, cases):
    """matrix_from_cardan_xyz equals the X-Y-Z gimbal's site K.

    ᴵA_K = A_x(α) A_y(β) A_z(γ) at 13 angle sets: quarter turns, β = ±π/2, random.
    """
    special = [(0, 0, 0), (PI / 2, 0, 0), (0, PI / 2, 0), (0, 0, PI / 2), (0.4, PI / 2, -0.3),
               (0.4, -PI / 2, -0.3), (PI / 6, PI / 4, PI / 3)]
    q = np.concatenate([special, _angles("matrix_from_cardan_xyz", 6, (-PI / 2, PI / 2))])
    _check_matrix(student, cases, "matrix_from_cardan_xyz", "xyz", q)


def _check_from_matrix(student, cases, configurations, label: str) -> None:
    """R = K at each configuration; the student's angles must reproduce R, with ϑ in [0, π]."""
    q = np.asarray(configurations, dtype=float)
    for angles, R in zip(q, gimbal_orientation("zxz", q), strict=True):
        got = np.asarray(student.call("euler_zxz_from_matrix", R), dtype=float)
        text = f"euler_zxz_from_matrix(R = K of the gimbal at {label} {_triple(angles)})"
        if got.shape != (3,) or not np.all(np.isfinite(got)):
            cases.check(False, input=text, got=got, func="euler_zxz_from_matrix", key=R,
                        tol=TOL,
                        note=f"Expected three finite angles (ψ, ϑ, φ); got shape {got.shape}.",
                        mistake=diagnose("euler_zxz_from_matrix", (R,), got, R))
            continue
        again = gimbal_orientation("zxz", got)[0]
        err = error(again, R)
        in_range = -TOL <= got[1] <= PI + TOL
        ok = err <= TOL and in_range
        note = None
        if err > TOL:
            note = (f"Your angles {_triple(got)} set on the gimbal give a matrix off R by "
                    f"{err:.3g} ({TOL_TEXT}).")
        elif not in_range:
            note = f"ϑ = {got[1]:.6g} must lie in [0, π]."
        # the answer is R itself (the angles are not unique at gimbal lock)
        cases.check(ok, input=text, expected=R, got=again, note=note,
                    func="euler_zxz_from_matrix", key=R, tol=TOL,
                    mistake=None if ok else diagnose("euler_zxz_from_matrix", (R,), got, R))


def _triple(angles) -> str:
    return "(" + ", ".join(f"{float(a):.6g}" for a in angles) + ")"


@pytest.mark.points(3)
def test_euler_zxz_from_matrix(student, cases):
    """euler_zxz_from_matrix: the angles reproduce R on the gimbal, ϑ in [0, π].

    12 gimbal orientations with sin ϑ ≠ 0, three of them generated with a negative ϑ.
    """
    regular = _angles("euler_zxz_from_matrix", 8, (0.1, PI - 0.1))
    negative = _angles("euler_zxz_from_matrix/negative", 3, (-PI + 0.1, -0.1))
    q = np.concatenate([regular, negative, [(PI / 6, PI / 2, PI / 3)]])
    _check_from_matrix(student, cases, q, "angles")


@pytest.mark.points(2)
def test_euler_zxz_from_matrix_singular(student, cases):
    """euler_zxz_from_matrix at gimbal lock (ϑ = 0 and ϑ = π).

    Only ψ ± φ is determined there: any angles that reproduce the matrix on the gimbal are
    accepted, with ϑ in [0, π].
    """
    q = [(0.7, 0.0, 0.4), (-2.5, 0.0, 1.0), (0.0, 0.0, 0.0), (0.7, PI, 0.4), (2.0, PI, -1.3),
         (-1.0, PI, 0.0)]
    _check_from_matrix(student, cases, q, "the singular angles")


def _check_rates(student, cases, configurations, omegas) -> None:
    for angles, omega in zip(configurations, omegas, strict=True):
        angles = np.asarray(angles, dtype=float)
        omega = np.asarray(omega, dtype=float)
        J = gimbal_body_jacobian("zxz", angles)
        rates = np.linalg.solve(J, omega)            # the rates MuJoCo's Jacobian needs
        got = np.asarray(student.call("euler_zxz_rates", angles, omega), dtype=float)
        text = call_text("euler_zxz_rates", angles, omega)
        if got.shape != (3,):
            cases.check(False, input=text, expected=rates, got=got, func="euler_zxz_rates",
                        tol=TOL,
                        note=f"Expected the three rates (ψ̇, ϑ̇, φ̇); got shape {got.shape}.")
            continue
        # J · rates must give ω back; the residual scales with the size of the rates.
        residual = error(J @ got, omega) / max(1.0, float(np.max(np.abs(rates))))
        ok = residual <= TOL
        cases.check(ok, input=text, expected=rates, got=got, func="euler_zxz_rates", tol=TOL,
                    note=None if ok else (
                        f"MuJoCo's body Jacobian maps your rates to ω_K = {_triple(J @ got)}, "
                        f"not {_triple(omega)} (error {residual:.3g}, {TOL_TEXT})."),
                    mistake=None if ok else diagnose("euler_zxz_rates", (angles, omega), got,
                                                     rates))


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
    _check_rates(student, cases, q, omegas)


_RAISES = ("singular angle sets (raise)", "regular ones (return the rates)")


def _check_raises(student, cases, singular, regular) -> None:
    """Raising as a predicate (``cases.classify``): want=True at the ``singular`` angles (it
    must raise ValueError), want=False at the ``regular`` ones (it must return, whatever the
    value: test_euler_zxz_rates checks that). Youden's J: raising always earns nothing."""
    omega = np.array([0.1, 0.2, 0.3])
    for angles, want in [(a, True) for a in singular] + [(a, False) for a in regular]:
        angles = np.asarray(angles, dtype=float)
        text = call_text("euler_zxz_rates", angles, omega)
        expected = "raises ValueError" if want else "returns the rates"
        try:
            got = student.call("euler_zxz_rates", angles, omega)
        except StudentError as exc:
            if exc.kind != "exception":
                raise
            name = str(exc.exc_type)
            right = exc.raised(*SINGULARITY_ERRORS) or "Singular" in name
            note = None
            if not want:
                note = (f"At sin ϑ = {math.sin(angles[1]):.3g} the rates exist: raise only at "
                        f"sin ϑ = 0 (|sin ϑ| below a small tolerance).")
            elif not right:
                note = f"Raise ValueError at the singularity, not {name}."
            cases.classify(want and right, want=want, func="euler_zxz_rates", classes=_RAISES,
                           input=text, expected=expected, got=f"raised {name}", note=note)
            continue
        cases.classify(not want, want=want, func="euler_zxz_rates", classes=_RAISES,
                       input=text, expected=expected, got=got,
                       note=None if not want else (
                           "At sin ϑ = 0 (ϑ = 0 or π) the rates are unbounded (1/sin ϑ): raise "
                           "ValueError, comparing |sin ϑ| with a small tolerance (sin π is "
                           "1.2e-16, not 0)."))


#: Beside each singular angle set, a regular one (ϑ moved 0.3 away) where it must return.
SINGULAR = [(0.3, 0.0, 0.2), (2.0, 0.0, -2.0), (0.3, PI, 0.2), (-1.0, PI, 0.5)]
REGULAR = [(0.3, 0.3, 0.2), (2.0, -0.3, -2.0), (0.3, PI - 0.3, 0.2), (-1.0, PI + 0.3, 0.5)]


@pytest.mark.points(2)
def test_euler_zxz_rates_singular(student, cases):
    """euler_zxz_rates raises ValueError at sin ϑ = 0 (ϑ = 0 and ϑ = π).

    Errata entry 4 (notebooks/errata.md#e4): the singularity is at ϑ = π too.
    ZeroDivisionError and FloatingPointError are accepted as well. 4 singular angle sets, each
    beside a regular one (ϑ ± 0.3) where it must return instead; scored as a predicate, so
    raising everywhere earns nothing.
    """
    _check_raises(student, cases, SINGULAR, REGULAR)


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
    _check_from_matrix(student, cases, [(0.5, 0.01, -1.2), (-2.2, PI - 0.01, 0.9)],
                       "the nearly singular angles")


@pytest.mark.hidden
@pytest.mark.points(1)
def test_euler_rates_hidden(student, cases):
    """euler_zxz_rates, more inputs.

    It raises at ϑ = −π and 2π (and returns at ϑ = −π + 0.3 and 2π − 0.3), and is right near
    the singularity (ϑ = 0.05) and with ϑ outside [0, π].
    """
    _check_raises(student, cases, [(0.3, -PI, 0.2), (0.3, 2 * PI, 0.2)],
                  [(0.3, -PI + 0.3, 0.2), (0.3, 2 * PI - 0.3, 0.2)])
    _check_rates(student, cases, [(0.2, 0.05, -0.4), (1.0, -2.0, 0.5), (-0.5, 4.0, 2.0)],
                 [(0.01, -0.02, 0.3), (0.5, 0.5, -0.5), (-0.3, 0.8, 0.1)])
