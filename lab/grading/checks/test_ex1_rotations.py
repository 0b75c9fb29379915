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
from lab.locale import say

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


@pytest.mark.title(ko="rot_x(α)가 MuJoCo의 x축 힌지와 일치한다")
@pytest.mark.points(2)
def test_rot_x(student, cases):
    """rot_x(α) equals MuJoCo's hinge about x.

    12 angles: 0, ±π/2, π, π/6, −3π/4 and six random ones in [−π, π].
    """
    _check_elementary(student, cases, "rot_x", ANGLES)


@pytest.mark.title(ko="rot_y(β)가 MuJoCo의 y축 힌지와 일치한다")
@pytest.mark.points(2)
def test_rot_y(student, cases):
    """rot_y(β) equals MuJoCo's hinge about y.

    12 angles: 0, ±π/2, π, π/6, −3π/4 and six random ones in [−π, π].
    """
    _check_elementary(student, cases, "rot_y", ANGLES)


@pytest.mark.title(ko="rot_z(γ)가 MuJoCo의 z축 힌지와 일치한다")
@pytest.mark.points(2)
def test_rot_z(student, cases):
    """rot_z(γ) equals MuJoCo's hinge about z.

    12 angles: 0, ±π/2, π, π/6, −3π/4 and six random ones in [−π, π].
    """
    _check_elementary(student, cases, "rot_z", ANGLES)


@pytest.mark.title(ko="핵심 성질: A_x, A_y, A_z는 정규직교이고 det = +1이며 "
                      "A(x)⁻¹ = Aᵀ = A(−x)이다")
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
            pair = say("checks.versus", a=call_text(func, -angle),
                       b=f"{call_text(func, angle)}ᵀ")
            if A.shape != (3, 3) or inverse.shape != (3, 3):
                for text, key in ((call_text(func, angle), want), (pair, want_neg)):
                    cases.check(False, input=text, got=A, func=func, key=key, tol=TOL,
                                note=say("checks.ex1.shapes", a=A.shape, b=inverse.shape))
                continue
            value = close(A, want)
            gram = float(np.max(np.abs(A.T @ A - np.eye(3))))
            det = float(np.linalg.det(A))
            holds = gram <= TOL and abs(det - 1.0) <= TOL
            ok = holds and value
            note = None
            if not holds:
                note = say("checks.ex1.not_rotation", gram=f"{gram:.3g}", det=f"{det:.6g}",
                           tol=TOL_TEXT)
            elif not value:
                note = say("checks.ex1.property_only", func=func)
            cases.check(ok, input=call_text(func, angle), expected=want, got=A, note=note,
                        func=func, key=want, tol=TOL,
                        mistake=None if ok else diagnose(func, (angle,), A, want))
            holds = float(np.max(np.abs(inverse - A.T))) <= TOL
            value = value and close(inverse, want_neg)
            ok = holds and value
            note = None
            if not holds:
                note = say("checks.ex1.inverse", tol=TOL_TEXT)
            elif not value:
                note = say("checks.ex1.inverse_only")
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
    return [(say(f"checks.ex1.matrix.{key}"), R, want) for key, R, want in (
        ("identity", np.eye(3), True),
        ("site", R1, True),
        ("site", R2, True),
        ("site", R3, True),
        ("half_turn", np.diag([1.0, -1.0, -1.0]), True),
        ("off_1e-12", R1 + 1e-12, True),
        ("scaled", 1.001 * R2, False),
        ("reflection", np.diag([1.0, 1.0, -1.0]), False),
        ("minus", -R3, False),
        ("bumped", bumped, False),
        ("shear", np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), False),
        ("zero", np.zeros((3, 3)), False),
        ("off_1e-4", R4 + 1e-4, False),
    )]


def _check_is_rotation(student, cases, matrices) -> None:
    """Predicate cases (``cases.classify``): the credit is Youden's J over the rotations and
    the other matrices, so answering always True or always False earns nothing."""
    classes = (say("checks.ex1.class_rotations"), say("checks.ex1.class_others"))
    for label, R, want in matrices:
        got = np.asarray(student.call("is_rotation_matrix", R))
        text = f"is_rotation_matrix({label})"
        if got.shape != ():
            cases.classify(False, want=want, func="is_rotation_matrix", classes=classes,
                           input=text, expected=want, got=got, note=say("checks.ex1.one_bool"))
            continue
        said = bool(got)
        ok = said == want
        cases.classify(ok, want=want, func="is_rotation_matrix", classes=classes, input=text,
                       expected=want, got=said,
                       mistake=None if ok else diagnose("is_rotation_matrix", (R,), said, want),
                       note=None if ok else say("checks.ex1.rotation_rule"))


@pytest.mark.title(ko="is_rotation_matrix가 회전 행렬과 그 밖의 행렬을 구별한다")
@pytest.mark.points(2)
def test_is_rotation_matrix(student, cases):
    """is_rotation_matrix tells rotations from other matrices.

    6 rotations: MuJoCo orientations, I, a half turn, one off by 1e-12. 7 other matrices:
    scaled, reflected (det −1), sheared, perturbed (1e-2, 1e-4) and zero matrices. Scored as a
    predicate: points × max(0, TPR + TNR − 1), so one answer for all earns nothing.
    """
    _check_is_rotation(student, cases, _matrix_cases("is_rotation_matrix"))


@pytest.mark.title(ko="기본 회전과 is_rotation_matrix, 추가 입력")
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
        (say("checks.ex1.matrix.cyclic"), np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]]), True),
        (say("checks.ex1.matrix.swap"), np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, 1]]), False),
        ("2·I", 2 * np.eye(3), False),
    ])
