"""Exercise 6: frame assignment: modified DH tables of the SCARA, Stanford arm and PUMA 560.

Answer key: none. DH tables are not unique, so a table is graded by what makes it correct
(:func:`lab.assignment.check_table`): at q = 0 and at random configurations within the joint
ranges, every frame B_i of the student's chain has z_i on MuJoCo's axis of joint i
(``xanchor``/``xaxis``; the opposite sense is accepted with q_i negated) and moves rigidly with
link i, with B_0 anywhere fixed to the base. The models are the gallery's ``models/scara.xml``,
``models/stanford.xml`` and ``models/puma560.xml``; the functions take no arguments and return
n rows (α_{i-1}, a_{i-1}, d_i, θ_i offset) in metres and radians.

Cases: one value case per frame B_2 … B_n (B_1 is right for any first row), keyed by the
joint's axis line, passing when that frame and all before it are right; a lone pass earns
nothing, so a table whose z_2 alone is right scores 0. The feedback names the first wrong frame
and the diagnosed mistake (:mod:`lab.grading.diagnose`, from lab.assignment's candidate
corrections) with the row to fix as received (never a corrected row).

Hidden robots: an instructor's check in ``--hidden-dir`` calls the same helper with a model
path through a local helper with a ``func`` parameter, as ``_grade`` here (see
:mod:`lab.assignment` for a complete example).
"""

from __future__ import annotations

import pytest

from lab.assignment import grade_table
from lab.grading.checks.answers import TOL

pytestmark = pytest.mark.exercise(6)


def _grade(student, cases, func: str, model) -> None:
    """lab.assignment.grade_table with the exercises' tolerance (a local helper with a ``func``
    parameter, so that the grader's scan of the check files sees which function is graded)."""
    grade_table(student, cases, func, model, tol=TOL)


@pytest.mark.title(ko="scara_dh_table()이 SCARA의 모든 좌표계를 관절 축 위에 놓는다")
@pytest.mark.points(4)
def test_scara_dh_table(student, cases):
    """scara_dh_table() places every frame on the SCARA's joint axes.

    models/scara.xml (RRPR; joint 3 slides down): 3 cases, frames B_2, B_3, B_4.
    """
    _grade(student, cases, "scara_dh_table", "scara")


@pytest.mark.title(ko="stanford_dh_table()이 스탠퍼드 팔의 모든 좌표계를 관절 축 위에 놓는다")
@pytest.mark.points(4)
def test_stanford_dh_table(student, cases):
    """stanford_dh_table() places every frame on the Stanford arm's joint axes.

    models/stanford.xml (RRPRRR, intersecting axes): 5 cases, frames B_2 … B_6.
    """
    _grade(student, cases, "stanford_dh_table", "stanford")


@pytest.mark.title(ko="puma560_dh_table()이 PUMA 560의 모든 좌표계를 관절 축 위에 놓는다")
@pytest.mark.points(4)
def test_puma560_dh_table(student, cases):
    """puma560_dh_table() places every frame on the PUMA 560's joint axes.

    models/puma560.xml (6R, parallel and skew axes): 5 cases, frames B_2 … B_6.
    """
    _grade(student, cases, "puma560_dh_table", "puma560")
