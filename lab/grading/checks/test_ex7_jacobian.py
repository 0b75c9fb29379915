"""Exercise 7: velocity kinematics, the Jacobian of the RRR's tool point and of a DH table.

Answer key: MuJoCo's ``mj_jacSite`` (:meth:`lab.sim.Sim.site_jacobian`), rotated from the world
frame into B_0 (site ``B0``): J_B0 = ᵂA_B0ᵀ J_W, for the linear part (jacp) and the angular one
(jacr) alike.

- ``rrr_jacobian(q, l, l3)``: jacp of site ``P`` of ``models/rrr.xml`` (l = 0.4, l3 = 0.3) and of
  models generated from :func:`lab.robots.rrr` for other lengths (3 × 3: ⁰ṙ_0P = J q̇);
- ``geometric_jacobian_from_table(rows, q)``: [jacp; jacr] of site ``B<n>`` (the origin and the
  orientation of the last DH frame) of a model built by :func:`lab.mjcf.mjcf_from_chain` from
  the table (6 × n). A row is (α_{i-1}, a_{i-1}, d_i, θ_i offset, σ_i), the table format of
  exercises 4–6 with a fifth entry σ_i = 0 for a revolute joint (θ_i = offset + q_i) and 1 for
  a prismatic one (d_i = d + q_i). The tables are drawn at random (seeded per check), with
  revolute and prismatic rows.

A failed case is named by :func:`lab.grading.diagnose.diagnose` (its ex7 models: z_{i−1}
instead of z_i, the cross product reversed, the Jacobian in the last frame, the angles in
degrees, …; :mod:`lab.grading.diagnose_motion`).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.grading.checks.answers import check_value, rng
from lab.grading.checks.answers_motion import (
    random_q,
    random_tables,
    rrr_jacobian_key,
    rrr_table,
    table_jacobian_key,
)
from lab.robots import RRR_L, RRR_L3, RRR_Q

pytestmark = pytest.mark.exercise(7)

H = math.pi / 2
SPECIAL_Q = [(0.0, 0.0, 0.0), (H, 0.0, 0.0), (0.0, H, 0.0), (0.0, 0.0, H), (-H, -H, -H), RRR_Q]


def _check_rrr(student, cases, q, l: float, l3: float) -> None:
    for qk in np.asarray(q, dtype=float):
        args = (qk, l, l3)
        check_value(cases, "rrr_jacobian", args, student.call("rrr_jacobian", *args),
                    rrr_jacobian_key(qk, l, l3))


def _check_tables(student, cases, tables, name: str, per_table: int = 2,
                  bound: float = math.pi) -> None:
    g = rng(name + "/q")
    for rows in tables:
        for _ in range(per_table):
            q = random_q(g, rows, bound)
            args = (rows, q)
            check_value(cases, "geometric_jacobian_from_table", args,
                        student.call("geometric_jacobian_from_table", *args),
                        table_jacobian_key(rows, q))


@pytest.mark.title(ko="rrr_jacobian(q, l, l3)이 MuJoCo RRR의 site P 자코비안과 일치한다")
@pytest.mark.points(4)
def test_rrr_jacobian(student, cases):
    """rrr_jacobian(q, l, l3) equals MuJoCo's Jacobian of the RRR's site P.

    ⁰ṙ_0P = J q̇, J from mj_jacSite in B_0: 10 configurations of models/rrr.xml (zeros, quarter
    turns, the lecture's q, random) and 4 of a generated model with l = 0.7, l3 = 0.25.
    """
    q = np.concatenate([SPECIAL_Q, rng("rrr_jacobian").uniform(-math.pi, math.pi, (4, 3))])
    _check_rrr(student, cases, q, RRR_L, RRR_L3)
    _check_rrr(student, cases, rng("rrr_jacobian/l").uniform(-math.pi, math.pi, (4, 3)),
               0.7, 0.25)


@pytest.mark.title(ko="geometric_jacobian_from_table(rows, q)가 DH 표로 만든 MuJoCo 모델의 "
                      "자코비안과 일치한다")
@pytest.mark.points(5)
def test_geometric_jacobian_from_table(student, cases):
    """geometric_jacobian_from_table(rows, q) equals MuJoCo's Jacobian of the table's model.

    [jacp; jacr] of the last frame's site B<n>, in B_0: the lecture's RRR table at the
    lecture's q, and it and 7 random tables of 2 to 6 joints (revolute and prismatic rows) each
    at 2 random configurations: 17 cases.
    """
    args = (rrr_table(), np.array(RRR_Q))
    check_value(cases, "geometric_jacobian_from_table", args,
                student.call("geometric_jacobian_from_table", *args), table_jacobian_key(*args))
    tables = [rrr_table(), *random_tables("geometric_jacobian_from_table", (2, 3, 4, 5, 6, 4, 3))]
    _check_tables(student, cases, tables, "geometric_jacobian_from_table")


@pytest.mark.title(ko="자코비안, 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(2)
def test_jacobian_hidden(student, cases):
    """The Jacobian, more inputs.

    rrr_jacobian of a longer RRR (l = 1.3, l3 = 0.5) at angles beyond ±2π and at the
    singular q_3 = 0 and π (3 + 2 cases); geometric_jacobian_from_table on two 7-joint tables
    and an all-prismatic one, at angles beyond ±2π (5 cases).
    """
    q = np.concatenate([rng("jacobian_hidden").uniform(-3 * math.pi, 3 * math.pi, (3, 3)),
                        [(0.4, -0.7, 0.0), (-1.2, 0.3, math.pi)]])
    _check_rrr(student, cases, q, 1.3, 0.5)
    tables = random_tables("jacobian_hidden/tables", (7, 7), prismatic=0.4)
    _check_tables(student, cases, tables, "jacobian_hidden", per_table=2, bound=3 * math.pi)
    slides = random_tables("jacobian_hidden/slides", (3,), prismatic=1.0)
    _check_tables(student, cases, slides, "jacobian_hidden/slides", per_table=1)
