"""Exercise 4: the modified (lecture) DH link transform.

    ⁱ⁻¹D_i = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i)

Answer key: for each parameter set (α_{i-1}, a_{i-1}, d_i), a one-row chain
``Chain([DHRow(alpha, a, d)])`` is turned into a MuJoCo model by :func:`lab.mjcf.mjcf_from_chain`
(compiled once per set); its hinge is θ_i, and the pose of site B1 relative to site B0 is
⁰D_1. The parameter sets include zeros, α = ±π/2 and π, negative lengths and random values.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.grading.checks.answers import check_value, dh_link_pose, rng

pytestmark = pytest.mark.exercise(4)

H = math.pi / 2
#: (α_{i-1}, a_{i-1}, d_i) sets with a MuJoCo model each.
SPECIAL = [(0.0, 0.0, 0.0), (-H, 0.0, 0.0), (H, 0.3, 0.0), (H, 0.0, 0.25), (-H, 0.4, 0.2),
           (0.0, 0.4, 0.0), (math.pi, 0.1, -0.2)]


def _random_sets(name: str, count: int) -> list[tuple[float, float, float]]:
    g = rng(name)
    return [(float(g.uniform(-math.pi, math.pi)), float(g.uniform(-0.5, 0.5)),
             float(g.uniform(-0.5, 0.5))) for _ in range(count)]


def _check(student, cases, parameter_sets, thetas) -> None:
    for (alpha, a, d), theta in zip(parameter_sets, thetas, strict=True):
        args = (alpha, a, d, float(theta))
        got = student.call("dh_link_transform", *args)
        check_value(cases, "dh_link_transform", args, got, dh_link_pose(*args))


@pytest.mark.title(ko="dh_link_transform이 링크 하나짜리 MuJoCo 모델의 ⁰D_1과 일치한다")
@pytest.mark.points(5)
def test_dh_link_transform(student, cases):
    """dh_link_transform equals ⁰D_1 of a one-link MuJoCo model.

    dh_link_transform(α_{i-1}, a_{i-1}, d_i, θ_i) for 10 parameter sets (zeros, α = ±π/2 and
    π, random), each at θ = 0, π/2 and a random angle.
    """
    sets = SPECIAL + _random_sets("dh_link_transform", 3)
    g = rng("dh_link_transform/theta")
    thetas = [(0.0, H, float(g.uniform(-math.pi, math.pi))) for _ in sets]
    _check(student, cases, [s for s in sets for _ in range(3)], np.ravel(thetas))


@pytest.mark.title(ko="dh_link_transform, 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(1)
def test_dh_link_transform_hidden(student, cases):
    """dh_link_transform, more inputs.

    Five more parameter sets, with negative lengths, α beyond ±π and θ beyond ±2π.
    """
    sets = [*_random_sets("dh_link_transform_hidden", 3), (-2.5, -0.3, 0.7), (4.0, 0.2, -0.6)]
    g = rng("dh_link_transform_hidden/theta")
    _check(student, cases, sets, g.uniform(-3 * math.pi, 3 * math.pi, len(sets)))
