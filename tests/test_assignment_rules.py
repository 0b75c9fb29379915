"""lab.assignment's promises at their edges (exercise 6: a DH table judged by its frames).

Oracles:

- MuJoCo: the models' joint axes and link poses (inline MJCF written here by hand, the shipped
  models, and models built from a table with :func:`lab.mjcf.mjcf_from_chain`, whose joint
  axes MuJoCo computes);
- the lecture's modified-DH rules, applied by hand to the hand-written models (the tables in
  the docstrings);
- the documented tolerances: ``check_table``'s 1e-9 (m and rad) and ``grade_table``'s 1e-6;
- the message catalog (:mod:`lab.locale`, area ``assignment``) for the bad-input errors.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab import robots
from lab.assignment import check_table, grade_table
from lab.dh import Chain, DHRow
from lab.extract import chain_from_model
from lab.grading.plugin import Cases
from lab.locale import say, use
from lab.mjcf import mjcf_from_chain

H = math.pi / 2
SHIPPED = ("scara", "stanford", "puma560")


@pytest.fixture(autouse=True)
def _english():
    """The messages compared are the English ones (the catalog's, rendered here too)."""
    with use("en"):
        yield


def _extracted(name: str) -> np.ndarray:
    return np.array([(r.alpha, r.a, r.d, r.theta)
                     for r in chain_from_model(robots.model_file(name)).rows])


class _Student:
    """The ``student`` fixture's one method, answering every call with ``table``."""

    def __init__(self, table):
        self.table = table

    def call(self, func, *args):
        return self.table


# ---------------------------------------------------------------------------- tolerances


@pytest.mark.parametrize("name", SHIPPED)
def test_check_table_default_tolerance_is_one_nanometre(name):
    """Oracle: the documented default tolerance, 1e-9 m and rad. Every entry off by 1e-8 puts
    some frame about 1e-8 off its axis: wrong by default, right at tol=1e-7; every entry off by
    1e-10 is within it."""
    table = _extracted(name)
    assert check_table(name, table).ok
    off = check_table(name, table + 1e-8)
    assert not off.ok and off.frame is not None
    assert check_table(name, table + 1e-8, tol=1e-7).ok
    assert check_table(name, table + 1e-10).ok


@pytest.mark.parametrize("name", SHIPPED)
def test_grade_table_tolerance_is_1e_6(name):
    """Oracle: grade_table's documented tolerance 1e-6 (float32 answers pass). Every entry off
    by 1e-7: full marks; off by 1e-5 (10 × the tolerance): no frame after B_1 passes, so no
    credit; the exact table: full marks. One case per frame B_2 … B_n."""
    table = _extracted(name)
    n = len(table)
    for offset, credit in [(0.0, n - 1), (1e-7, n - 1), (1e-5, 0)]:
        cases = Cases()
        verdict = grade_table(_Student((table + offset).tolist()), cases, "f", name)
        assert (cases.credit(), cases.total) == (credit, n - 1), (offset, verdict)
        assert verdict.ok is (credit > 0)


# ---------------------------------------------------------------------------- unusual axes

#: Joint 1 along world x, through (0, 0, 0.1); joint 2 along world z through (0.3, 0, 0.1);
#: joint 3 along z through (0.3, 0.25, 0.1). By the lecture's rules: z_1 = x̂ and z_2 = ẑ meet
#: at (0.3, 0, 0.1), so a_1 = 0, x_1 = z_1 × z_2 = −ŷ and α_1 = +π/2 (x̂ turned about −ŷ is ẑ);
#: x_2 points from axis 2 to axis 3, +ŷ at q = 0, which is x_1 turned by θ_2 = π; a_2 = 0.25.
X_AXIS_ROBOT = """
<mujoco model="x_first">
  <worldbody>
    <body name="l1" pos="0 0 0.1">
      <joint name="j1" type="hinge" axis="1 0 0"/>
      <geom type="capsule" size="0.02" fromto="0 0 0 0.3 0 0"/>
      <body name="l2" pos="0.3 0 0">
        <joint name="j2" type="hinge" axis="0 0 1"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0 0.25 0"/>
        <body name="l3" pos="0 0.25 0">
          <joint name="j3" type="hinge" axis="0 0 1"/>
          <geom type="capsule" size="0.02" fromto="0 0 0 0.1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
X_AXIS_TABLE = [(0.0, 0.0, 0.0, 0.0), (H, 0.0, 0.0, math.pi), (0.0, 0.25, 0.0, 0.0)]


def test_a_robot_whose_first_joint_is_along_world_x():
    """Oracle: the table derived by hand above (MuJoCo gives the axes). It is right, and so is
    it with x_1 = +ŷ (α_1 = −π/2, θ_2 = 0); a_2 = 0.3 is wrong at frame 3, and the diagnosis
    gives back a_2 = 0.25."""
    assert check_table(X_AXIS_ROBOT, X_AXIS_TABLE).ok
    assert check_table(X_AXIS_ROBOT, [(0.0, 0.0, 0.0, 0.0), (-H, 0.0, 0.0, 0.0),
                                      (0.0, 0.25, 0.0, 0.0)]).ok
    wrong = check_table(X_AXIS_ROBOT, [*X_AXIS_TABLE[:2], (0.0, 0.3, 0.0, 0.0)])
    assert (wrong.ok, wrong.frame, wrong.mistake) == (False, 3, "a_off")
    assert wrong.expected_row[0] == 3
    np.testing.assert_allclose(wrong.expected_row[1], X_AXIS_TABLE[2], atol=1e-12)


@pytest.mark.parametrize("axis", ["1 0 0", "0 1 0", "0.6 0.8 0", "0.9 0 0.435889894354",
                                  "-1 0 0", "1 1 0", "1 0 1", "0 1 1", "0 0 -1", "1 1 1"])
def test_any_direction_of_joint_1_is_accepted(axis):
    """Oracle: MuJoCo's axes and the lab's extracted table (:func:`lab.extract.chain_from_model`),
    for joint 1 along many directions, including those where a helper perpendicular to the axis
    could degenerate (along x, along |x| = 0.9, along the diagonals): a one-joint model's table
    (0, 0, 0, 0) and a two-joint model's extracted table are right; the second with a_1 changed
    by 0.01 is not."""
    one = (f'<mujoco><worldbody><body pos="0.1 0.2 0.3"><joint type="hinge" axis="{axis}"/>'
           f'<geom type="sphere" size="0.05"/></body></worldbody></mujoco>')
    verdict = check_table(one, [(0.0, 0.0, 0.0, 0.0)])
    assert verdict.ok, verdict
    assert verdict.errors[0]["direction"] <= 1e-9 and verdict.errors[0]["position"] <= 1e-9
    second = "1 0 0" if axis == "0 0 -1" else "0 0 1"
    two = (f'<mujoco><worldbody><body pos="0.1 0.2 0.3"><joint type="hinge" axis="{axis}"/>'
           f'<geom type="sphere" size="0.05"/><body pos="0.3 -0.2 0.25">'
           f'<joint type="hinge" axis="{second}"/><geom type="sphere" size="0.05"/>'
           f'<site name="tip" pos="0.1 0.1 0"/></body></body></worldbody></mujoco>')
    table = np.array([(r.alpha, r.a, r.d, r.theta) for r in chain_from_model(two).rows])
    assert check_table(two, table).ok
    table[1, 1] += 0.01
    assert check_table(two, table).frame == 2


#: Frames 1 and 2 not parallel (α_1 = π/2), so d_2 is fixed by the common normal of z_2 and z_3.
def _tilted(twist: float) -> list[tuple[float, float, float, float]]:
    return [(0.0, 0.0, 0.0, 0.0), (H, 0.3, 0.1, 0.2), (twist, 0.2, 0.05, 0.0)]


@pytest.mark.parametrize("twist", [0.6, -1.1, 2.5, H])
def test_d_off_is_diagnosed_on_a_tilted_axis(twist):
    """Oracle: the model built from the table (MuJoCo's axes); by the lecture's rules d_2 is
    the distance along z_2 from x_1 to the common normal x_2 of z_2 and z_3. Moving it by 0.07
    keeps B_2 on axis 2 and puts z_3 off axis 3, for any twist α_2 (not only 0, ±π/2, π): frame
    3 is the first wrong one, the mistake is d_off and the corrected row 2 is the true one."""
    rows = _tilted(twist)
    xml = mjcf_from_chain(Chain([DHRow(alpha=a, a=b, d=c, theta=t) for a, b, c, t in rows]))
    assert check_table(xml, rows).ok
    wrong = [list(r) for r in rows]
    wrong[1][2] += 0.07
    verdict = check_table(xml, wrong)
    assert (verdict.ok, verdict.frame, verdict.mistake) == (False, 3, "d_off")
    assert verdict.expected_row[0] == 2
    np.testing.assert_allclose(verdict.expected_row[1], rows[1], atol=1e-9)
    assert check_table(xml, [rows[0], verdict.expected_row[1], rows[2]]).ok


# ---------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("count", [0, 2, 4, 6])
def test_too_many_or_too_few_rows(count):
    """Oracle: the catalog's message for a table of the wrong length: a ValueError naming the
    joints (3) and the rows received, never an IndexError."""
    rows = (X_AXIS_TABLE * 2)[:count]
    with pytest.raises(ValueError) as info:
        check_table(X_AXIS_ROBOT, rows)
    assert str(info.value) == say("assignment.rows.count", n=3, count=count)


def test_too_many_rows_through_grade_table_are_an_unusable_answer():
    """Oracle: grade_table's documented behaviour for a table that cannot be checked: no
    verdict, every frame's case failed (score 0), the error in the feedback."""
    cases = Cases()
    assert grade_table(_Student([*X_AXIS_TABLE, (0.0, 0.0, 0.0, 0.0)]), cases, "f",
                       X_AXIS_ROBOT) is None
    assert (cases.credit(), cases.total, cases.passed) == (0, 2, 0)
    assert say("assignment.rows.count", n=3, count=4) in cases.feedback()


BRANCHED = """
<mujoco model="branched">
  <worldbody>
    <body name="base">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
      <body name="left" pos="0.2 0 0">
        <joint name="j2" type="hinge" axis="0 0 1"/>
        <geom type="sphere" size="0.05"/>
      </body>
      <body name="right" pos="-0.2 0 0">
        <joint name="j3" type="hinge" axis="0 0 1"/>
        <geom type="sphere" size="0.05"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


#: A static body first, then a two-joint arm, then a third joint on a body of its own beside
#: them (a second branch from the world).
BESIDE = """
<mujoco model="beside">
  <worldbody>
    <body name="table"><geom type="box" size="0.2 0.2 0.01"/></body>
    <body name="l1" pos="0 0 0.1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
      <body name="l2" pos="0.2 0 0">
        <joint name="j2" type="hinge" axis="0 0 1"/>
        <geom type="sphere" size="0.05"/>
      </body>
    </body>
    <body name="other" pos="1 0 0">
      <joint name="j3" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
"""


@pytest.mark.timeout(60)
@pytest.mark.parametrize("xml", [BRANCHED, BESIDE], ids=["two-branches", "beside-the-arm"])
def test_a_branched_model_is_refused(xml):
    """Oracle: a DH table describes one serial chain; the third joint is on another branch
    (of the arm, or of the world)."""
    with pytest.raises(ValueError) as info:
        check_table(xml, [(0.0, 0.0, 0.0, 0.0)] * 3)
    assert str(info.value) == "the model's joints are not one serial chain"


def test_a_ball_joint_is_refused():
    """Oracle: a DH table has revolute and prismatic joints only (MuJoCo's hinge and slide)."""
    xml = ('<mujoco><worldbody><body><joint name="j1" type="hinge"/><geom size="0.05"/>'
           '<body pos="0.2 0 0"><joint name="b" type="ball"/><geom size="0.05"/></body>'
           '</body></worldbody></mujoco>')
    with pytest.raises(ValueError) as info:
        check_table(xml, [(0.0, 0.0, 0.0, 0.0)] * 2)
    assert str(info.value) == ("joint 1 of the model is neither a hinge nor a slide: a DH table "
                               "has revolute and prismatic joints only")


def test_a_bad_entry_is_named_by_its_row_and_entry():
    """Oracle: the catalog's messages, 1-based row and entry, the value as written."""
    rows = [list(r) for r in X_AXIS_TABLE]
    rows[1][2] = math.nan
    with pytest.raises(ValueError) as info:
        check_table(X_AXIS_ROBOT, rows)
    assert str(info.value) == say("assignment.rows.not_finite", row=2, entry=3, value="nan")
    rows[1] = 5
    with pytest.raises(ValueError) as info:
        check_table(X_AXIS_ROBOT, rows)
    assert str(info.value) == say("assignment.rows.row_not_sequence", row=2, value="5")


@pytest.mark.parametrize("shape", [(4, 3), (3,), (4,), (2, 2, 4), (1, 5)])
def test_configurations_of_the_wrong_shape(shape):
    """Oracle: the docstring, configurations of shape (N, n); the SCARA has n = 4 joints. A
    (4, 3) array (12 values, which could be reshaped to (3, 4)) is refused, naming the shape
    expected and the one received."""
    table = _extracted("scara")
    with pytest.raises(ValueError) as info:
        check_table("scara", table, configurations=np.zeros(shape))
    text = str(info.value)
    assert "configurations" in text and "(N, 4)" in text and str(shape) in text


def test_configurations_must_be_finite_and_are_used():
    """Oracle: the docstring (finite (N, n) values to check at). NaN is refused; the table is
    right at the configurations given, as at the default ones."""
    table = _extracted("scara")
    q = np.zeros((2, 4))
    q[1, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        check_table("scara", table, configurations=q)
    assert check_table("scara", table,
                       configurations=[[0.0, 0.0, 0.0, 0.0], [0.3, -0.2, 0.05, 1.0]]).ok
