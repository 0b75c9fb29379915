"""Exercise 1: the elementary rotations A_x(α), A_y(β), A_z(γ) and ``is_rotation_matrix``.

Answer key: :data:`answers.ELEMENTARY_MJCF`, three bodies hinged about x, y and z; the site on
each body has exactly the lecture's active matrix at the hinge angle. The test matrices of
``is_rotation_matrix`` are MuJoCo site orientations (rotations) and matrices built from them
whose defect is known by construction (scaled, reflected, sheared, perturbed).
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
    close,
    gimbal_orientation,
    rng,
    site_poses,
)
from lab.grading.diagnose import diagnose

pytestmark = pytest.mark.exercise(1)

AXES = {"rot_x": 0, "rot_y": 1, "rot_z": 2}
#: Angles every student must get right: zero, quarter and half turns, and two in between.
SPECIAL = (0.0, math.pi / 2, -math.pi / 2, math.pi, math.pi / 6, -3 * math.pi / 4)


def _angles(name: str, count: int, bound: float) -> np.ndarray:
    return rng(name).uniform(-bound, bound, count)


def _expected(angles) -> np.ndarray:
    """(N, 3, 3, 3): A_x, A_y, A_z at each angle, from the MuJoCo hinges."""
    a = np.asarray(angles, dtype=float)
    return site_poses("elementary", ["X", "Y", "Z"], np.stack([a, a, a], axis=-1))[..., :3, :3]


def _check_elementary(student, cases, func: str, angles) -> None:
    expected = _expected(angles)[:, AXES[func]]
    for angle, want in zip(angles, expected, strict=True):
        got = student.call(func, float(angle))
        check_value(cases, func, (float(angle),), got, want)


ANGLES = np.concatenate([SPECIAL, _angles("elementary", 6, math.pi)])


@pytest.mark.points(2)
def test_rot_x(student, cases):
    """rot_x(α) equals MuJoCo's hinge about x.

    12 angles: 0, ±π/2, π, π/6, −3π/4 and six random ones in [−π, π].
    """
    _check_elementary(student, cases, "rot_x", ANGLES)


@pytest.mark.points(2)
def test_rot_y(student, cases):
    """rot_y(β) equals MuJoCo's hinge about y.

    12 angles: 0, ±π/2, π, π/6, −3π/4 and six random ones in [−π, π].
    """
    _check_elementary(student, cases, "rot_y", ANGLES)


@pytest.mark.points(2)
def test_rot_z(student, cases):
    """rot_z(γ) equals MuJoCo's hinge about z.

    12 angles: 0, ±π/2, π, π/6, −3π/4 and six random ones in [−π, π].
    """
    _check_elementary(student, cases, "rot_z", ANGLES)


@pytest.mark.points(1)
def test_elementary_key_property(student, cases):
    """Key property: A_x, A_y, A_z are orthonormal, det +1, and A(x)⁻¹ = Aᵀ = A(−x).

    Mathematics: AᵀA = I and det A = 1 to the tolerance, and the student's A(−x) equals the
    transpose of their A(x), at 3 random angles per function. A property counts only together
    with the right matrices (MuJoCo's A(x) and A(−x)): a constant I has the property too.
    """
    angles = _angles("key_property", 3, math.pi)
    for func in AXES:
        for angle in angles:
            angle = float(angle)
            want, want_neg = _expected([angle, -angle])[:, AXES[func]]
            A = np.asarray(student.call(func, angle), dtype=float)
            inverse = np.asarray(student.call(func, -angle), dtype=float)
            pair = f"{call_text(func, -angle)} vs {call_text(func, angle)}ᵀ"
            if A.shape != (3, 3) or inverse.shape != (3, 3):
                for text, key in ((call_text(func, angle), want), (pair, want_neg)):
                    cases.check(False, input=text, got=A, func=func, key=key, tol=TOL,
                                note=f"Expected 3×3 matrices; got shapes {A.shape} and "
                                     f"{inverse.shape}.")
                continue
            value = close(A, want)
            gram = float(np.max(np.abs(A.T @ A - np.eye(3))))
            det = float(np.linalg.det(A))
            holds = gram <= TOL and abs(det - 1.0) <= TOL
            ok = holds and value
            note = None
            if not holds:
                note = (f"AᵀA − I up to {gram:.3g}, det A = {det:.6g}: a rotation needs AᵀA = I "
                        f"and det A = +1 ({TOL_TEXT}).")
            elif not value:
                note = (f"AᵀA = I and det A = +1 hold, but A is not MuJoCo's {func}: a "
                        f"property counts only together with the right matrix.")
            cases.check(ok, input=call_text(func, angle), expected=want, got=A, note=note,
                        func=func, key=want, tol=TOL,
                        mistake=None if ok else diagnose(func, (angle,), A, want))
            holds = float(np.max(np.abs(inverse - A.T))) <= TOL
            value = value and close(inverse, want_neg)
            ok = holds and value
            note = None
            if not holds:
                note = f"A(−x) must equal A(x)ᵀ, the inverse rotation ({TOL_TEXT})."
            elif not value:
                note = ("A(−x) = A(x)ᵀ holds, but the matrices are not MuJoCo's: a property "
                        "counts only together with the right matrices.")
            cases.check(ok, input=pair, expected=A.T, got=inverse, note=note, func=func,
                        key=want_neg, tol=TOL,
                        mistake=None if ok or holds else diagnose(func, (-angle,), inverse,
                                                                  want_neg))


def _rotations(name: str, count: int) -> list[np.ndarray]:
    """``count`` rotations from the Z-X-Z gimbal at random angles (MuJoCo site K)."""
    q = rng(name).uniform(-math.pi, math.pi, (count, 3))
    return list(gimbal_orientation("zxz", q))


def _matrix_cases(name: str) -> list[tuple[str, np.ndarray, bool]]:
    R1, R2, R3, R4 = _rotations(name, 4)
    bumped = R4.copy()
    bumped[0, 1] += 0.01
    return [
        ("the identity", np.eye(3), True),
        ("a MuJoCo site orientation", R1, True),
        ("a MuJoCo site orientation", R2, True),
        ("a MuJoCo site orientation", R3, True),
        ("a half turn, diag(1, −1, −1)", np.diag([1.0, -1.0, -1.0]), True),
        ("a rotation off by 1e-12 (within the tolerance)", R1 + 1e-12, True),
        ("a rotation scaled by 1.001", 1.001 * R2, False),
        ("a reflection, diag(1, 1, −1) (det −1)", np.diag([1.0, 1.0, -1.0]), False),
        ("−R of a rotation R (det −1)", -R3, False),
        ("a rotation with one entry changed by 0.01", bumped, False),
        ("a shear", np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), False),
        ("the zero matrix", np.zeros((3, 3)), False),
        ("a rotation off by 1e-4", R4 + 1e-4, False),
    ]


def _check_is_rotation(student, cases, matrices) -> None:
    """Predicate cases (``cases.classify``): the credit is Youden's J over the rotations and
    the other matrices, so answering always True or always False earns nothing."""
    for label, R, want in matrices:
        got = np.asarray(student.call("is_rotation_matrix", R))
        text = f"is_rotation_matrix({label})"
        if got.shape != ():
            cases.classify(False, want=want, func="is_rotation_matrix", classes=_CLASSES,
                           input=text, expected=want, got=got,
                           note="Return one True or False (e.g. np.allclose, not np.isclose).")
            continue
        said = bool(got)
        ok = said == want
        cases.classify(ok, want=want, func="is_rotation_matrix", classes=_CLASSES, input=text,
                       expected=want, got=said,
                       mistake=None if ok else diagnose("is_rotation_matrix", (R,), said, want),
                       note=None if ok else (
                           "A rotation matrix is orthonormal (RᵀR = I, to a tolerance of about "
                           "1e-9) with det R = +1."))


_CLASSES = ("rotations", "other matrices")


@pytest.mark.points(2)
def test_is_rotation_matrix(student, cases):
    """is_rotation_matrix tells rotations from other matrices.

    6 rotations: MuJoCo orientations, I, a half turn, one off by 1e-12. 7 other matrices:
    scaled, reflected (det −1), sheared, perturbed (1e-2, 1e-4) and zero matrices. Scored as a
    predicate: points × max(0, TPR + TNR − 1), so one answer for all earns nothing.
    """
    _check_is_rotation(student, cases, _matrix_cases("is_rotation_matrix"))


@pytest.mark.hidden
@pytest.mark.points(1)
def test_elementary_hidden(student, cases):
    """Elementary rotations and is_rotation_matrix, more inputs.

    Angles beyond ±2π, tiny and negative for rot_x, rot_y, rot_z; permutation matrices for
    is_rotation_matrix (a cyclic one is a rotation, a swap of two axes is not).
    """
    angles = np.concatenate([[1e-7, -1e-7, 2 * math.pi, -5 * math.pi / 2],
                             _angles("elementary_hidden", 4, 4 * math.pi)])
    for func in AXES:
        _check_elementary(student, cases, func, angles)
    _check_is_rotation(student, cases, [
        ("a cyclic permutation (det +1)", np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]]), True),
        ("a swap of x and y (det −1)", np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, 1]]), False),
        ("2·I", 2 * np.eye(3), False),
    ])
