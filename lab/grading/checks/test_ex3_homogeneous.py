"""Exercise 3: homogeneous transforms ʲD_i = [[ʲA_i, ʲr_ji], [0 0 0 1]] and their inverse.

Answer key: relative poses of two MuJoCo sites, ʲD_i = (ᵂD_j)⁻¹ ᵂD_i, computed in the trusted
process with :mod:`lab.transforms` from the site poses of ``models/rrr.xml`` (and, hidden,
``models/puma560.xml``) at seeded random configurations. The inverse of ʲD_i is the other
relative pose of the same two sites, ⁱD_j = (ᵂD_i)⁻¹ ᵂD_j, and D · D⁻¹ = I (mathematics).
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from lab.grading.checks.answers import TOL, TOL_TEXT, check_value, relative_pose, rng
from lab.locale import say

pytestmark = pytest.mark.exercise(3)

#: Pairs of sites (j, i) of the RRR whose relative pose ʲD_i is tested.
RRR_PAIRS = [("B0", "P"), ("B1", "B3"), ("B3", "B1"), ("P", "B0"), ("B2", "P"), ("B0", "B2"),
             ("B3", "P"), ("B0", "B0")]


def _poses(model: str, pairs, name: str, nq: int):
    """(j, i, q, ʲD_i, ⁱD_j) for each pair, each at its own random configuration."""
    q = rng(name).uniform(-math.pi, math.pi, (len(pairs), nq))
    return [(j, i, qk, relative_pose(model, j, i, qk), relative_pose(model, i, j, qk))
            for (j, i), qk in zip(pairs, q, strict=True)]


def _check_homogeneous(student, cases, poses) -> None:
    for _, _, _, D_ji, _ in poses:
        A, r = D_ji[:3, :3], D_ji[:3, 3]
        check_value(cases, "homogeneous", (A, r), student.call("homogeneous", A, r), D_ji)


def _check_invert(student, cases, poses) -> None:
    """Per pose: the value ⁱD_j, and the property D · D⁻¹ = I, which counts only together with
    the right value (the identity, returned for any D, has it for D = I)."""
    for j, i, _, D_ji, D_ij in poses:
        got = student.call("invert_homogeneous", D_ji)
        value = check_value(cases, "invert_homogeneous", (D_ji,), got, D_ij,
                            note=say("checks.ex3.inverse_is", i=i, j=j))
        got = np.asarray(got, dtype=float)
        product = D_ji @ got if got.shape == (4, 4) else got
        holds = got.shape == (4, 4) and float(np.max(np.abs(product - np.eye(4)))) <= TOL
        note = None
        if not holds:
            note = say("checks.ex3.identity", tol=TOL_TEXT)
        elif not value:
            note = say("checks.ex3.identity_only")
        cases.check(holds and value, input=say("checks.ex3.product", i=i, j=j),
                    expected=np.eye(4), got=product, note=note, func="invert_homogeneous",
                    key=D_ij, tol=TOL)


@cache
def _rrr_poses():
    return _poses("rrr", RRR_PAIRS, "homogeneous", 3)


@pytest.mark.title(ko="homogeneous(A, r)가 MuJoCo site 사이의 동차 변환 행렬 ʲD_i를 만든다")
@pytest.mark.points(2)
def test_homogeneous(student, cases):
    """homogeneous(A, r) builds MuJoCo's relative poses ʲD_i.

    8 pairs of sites of the RRR, each at its own random configuration.
    """
    _check_homogeneous(student, cases, _rrr_poses())


@pytest.mark.title(ko="invert_homogeneous(ʲD_i)가 ⁱD_j를 주고 D · D⁻¹ = I이다")
@pytest.mark.points(3)
def test_invert_homogeneous(student, cases):
    """invert_homogeneous(ʲD_i) gives ⁱD_j, and D · D⁻¹ = I.

    8 pairs of sites of the RRR (the inverse is the other MuJoCo relative pose), the identity
    and a pure translation; D · D⁻¹ = I counts only with the right inverse.
    """
    extra = np.eye(4)
    extra[:3, 3] = (0.3, -0.2, 0.5)
    simple = [("B0", "B0", None, np.eye(4), np.eye(4)),
              ("B0", "T", None, extra, np.linalg.inv(extra))]
    _check_invert(student, cases, _rrr_poses() + simple)


@pytest.mark.title(ko="동차 변환 행렬, 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(1)
def test_homogeneous_hidden(student, cases):
    """Homogeneous transforms, more inputs.

    Both functions on relative poses of the PUMA 560's sites (another model, 6 joints).
    """
    poses = _poses("puma560", [("B0", "B6"), ("B6", "B2"), ("B3", "B5"), ("B4", "B1")],
                   "homogeneous_hidden", 6)
    _check_homogeneous(student, cases, poses)
    _check_invert(student, cases, poses)
