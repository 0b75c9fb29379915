"""lab.assignment's promises on small inline robots, fast enough for mutation testing.

`make mutation MODULE=lab/assignment.py` runs these tests on every mutant of the module (its
tests touch every function, so each must take tens of ms): the models are inline MJCF written
here (or built from a table by :func:`lab.mjcf.mjcf_from_chain`), loaded once per module; no
shipped robot is checked here (tests/test_assignment.py does that, slowly).

Oracles:

- MuJoCo: the joint axes (``data.xanchor``/``data.xaxis``) and link poses of the models. The
  spatial model SPATIAL is built from the table ``SPATIAL_ROWS`` by ``mjcf_from_chain`` (MuJoCo
  computes its axes), so that table, read by the lecture's modified-DH rule, is right;
- the lecture's modified-DH rules applied by hand to the hand-written models (their tables
  are derived in the comments), and the rule's symmetries (z_i flipped: α_{i-1}, α_i + π and
  d_i, θ_i negated; x_i flipped: θ_i + π, row i+1: −α_i, −a_i, θ_{i+1} + π; row 1, d_n and θ_n
  free);
- each wrong table is a right one with one mistake made by hand; the reason expected is the
  message catalog's (:mod:`lab.locale`, area ``assignment``) filled with the numbers the
  mistake changes (the right a, the d offset, the angle between the axes);
- the documented tolerances (``check_table`` 1e-9, ``grade_table`` 1e-6) and the documented
  grading rule (one case per frame B_2 … B_n, passed when it and every frame before are right).
"""

from __future__ import annotations

import math
from fractions import Fraction

import mujoco
import numpy as np
import pytest
from test_assignment import _flip_x, _set  # the table edits both files make
from test_assignment_rules import (  # this folder is on sys.path (rootdir-less import)
    BESIDE,
    BRANCHED,
    X_AXIS_ROBOT,
    X_AXIS_TABLE,
)

from lab.assignment import Verdict, _load, _Mujoco, _num, _row_text, check_table, grade_table
from lab.dh import Chain, DHRow
from lab.grading.plugin import Cases
from lab.locale import say, use
from lab.mjcf import mjcf_from_chain
from lab.rotations import wrap_angle

H = math.pi / 2
ERR = ("position", "direction", "rigidity")


@pytest.fixture(autouse=True)
def _english():
    """The reasons compared are the English ones, rendered by the catalog here too."""
    with use("en"):
        yield


def _worst(e) -> float:
    return max(e[k] for k in ERR)


# ------------------------------------------------------------------------------------ models

#: A spatial RRRPR arm with general twists (not only 0, ±π/2, π: α_3 = 2.5 near π, α_4 = −1),
#: a = 0 in row 4 (whose θ_4 = d_4 = 0.15, in rad and m).
SPATIAL_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (-H, 0.1, 0.2, 0.3), (H, 0.25, 0.05, -0.4),
                         (2.5, 0.0, 0.15, 0.15), (-1.0, 0.1, 0.12, 0.0)])
SPATIAL_TYPES = "RRRPR"

#: Three parallel joints (planar): z_1 through the origin (body at z = 0.1), z_2 0.3 m and z_3
#: 0.55 m along world x. Every x_i points along world x at q = 0: the table is a_1 = 0.3,
#: a_2 = 0.25, all else 0 (d along the parallel axes is free: B_0 is).
PLANAR = """
<mujoco model="planar">
  <worldbody>
    <body name="l1" pos="0 0 0.1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="capsule" size="0.02" fromto="0 0 0 0.3 0 0"/>
      <body name="l2" pos="0.3 0 0">
        <joint name="j2" type="hinge" axis="0 0 1"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0.25 0 0"/>
        <body name="l3" pos="0.25 0 0">
          <joint name="j3" type="hinge" axis="0 0 1"/>
          <geom type="sphere" size="0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
PLANAR_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (0.0, 0.3, 0.0, 0.0), (0.0, 0.25, 0.0, 0.0)])

#: Joint 1 along world x (X_AXIS_ROBOT, its table derived by hand in test_assignment_rules).
X_FIRST = X_AXIS_ROBOT
X_FIRST_ROWS = np.array(X_AXIS_TABLE)

#: Joints 2 (about ŷ) and 3 (about x̂) on ONE body, at (0, 0, 0.2): a universal joint; joint 4
#: about ẑ through (0.3, 0, 0.2). By hand: z_1 = ẑ meets z_2 = ŷ: a_1 = 0, x_1 = ẑ × ŷ = −x̂,
#: α_1 = +π/2; x_2 = ŷ × x̂ = −ẑ, θ_2 = −π/2 (−x̂ about ŷ to −ẑ); α_2 = +π/2 (ŷ about −ẑ to x̂);
#: z_3 = x̂ meets z_4 = ẑ at (0.3, 0, 0.2): a_2 = a_3 = 0, d_3 = 0.3, x_3 = x̂ × ẑ = −ŷ,
#: θ_3 = −π/2 (−ẑ about x̂ to −ŷ), α_3 = +π/2 (x̂ about −ŷ to ẑ).
UJOINT = """
<mujoco model="ujoint">
  <worldbody>
    <body name="l1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
      <body name="cross" pos="0 0 0.2">
        <joint name="j2" type="hinge" axis="0 1 0"/>
        <joint name="j3" type="hinge" axis="1 0 0"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0.3 0 0"/>
        <body name="l4" pos="0.3 0 0">
          <joint name="j4" type="hinge" axis="0 0 1"/>
          <geom type="sphere" size="0.03"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
UJOINT_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (H, 0.0, 0.0, -H), (H, 0.0, 0.3, -H),
                        (H, 0.0, 0.0, 0.5)])          # θ_4 is free (B_4 is the last frame)

#: X_FIRST with joint 3 on world x too, through (0.6, 0, 0.1): z_2 and z_3 both meet z_1 at a
#: right angle, so turning the arm by π about joint 1 maps both onto themselves. By hand: as in
#: X_FIRST α_1 = +π/2, x_1 = −ŷ; x_2 points from axis 2 to axis 3, +x̂, which is x_1 turned by
#: θ_2 = +π/2 about ẑ; a_2 = 0.3.
X_LINE = X_FIRST.replace('<body name="l3" pos="0 0.25 0">', '<body name="l3" pos="0.3 0 0">')
X_LINE_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (H, 0.0, 0.0, H), (0.0, 0.3, 0.0, 0.0)])

#: PLANAR with links of 0.5 m and 1 m, written with x_2 flipped (θ_2 = π, so a_2 = −1).
LONG = PLANAR.replace('pos="0.3 0 0"', 'pos="0.5 0 0"').replace('pos="0.25 0 0"', 'pos="1 0 0"')
LONG_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (0.0, 0.5, 0.0, math.pi), (0.0, -1.0, 0.0, math.pi)])

#: Joint 2 tilted by only 0.3 rad from joint 1: z_1 = ẑ through the origin, z_2 along
#: (0, sin 0.3, cos 0.3) through (0.2, 0, 0.35). By hand: their common normal is along x̂ (ẑ ×
#: z_2 ∥ −x̂), from (0, 0, 0.35) to (0.2, 0, 0.35): a_1 = 0.2, x_1 = +x̂, and Rot_x(α_1) ẑ = z_2
#: gives α_1 = −0.3; B_1 sits 0.35 m above joint 1's anchor (d_2, θ_2 are free: B_2 is last).
TILTED = """
<mujoco model="tilted">
  <worldbody>
    <body name="l1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.05"/>
      <body name="l2" pos="0.2 0 0.35">
        <joint name="j2" type="hinge" axis="0 0.29552020666134 0.955336489125606"/>
        <geom type="sphere" size="0.05"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
TILTED_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (-0.3, 0.2, 0.0, 0.0)])

#: A table whose rows 2 and 3 have the same twist and length (α_1 = α_2, a_1 = a_2): read as
#: a standard-DH table its frame B_2 is right and B_3 the first wrong one.
STD_ROWS = np.array([(0.0, 0.0, 0.0, 0.0), (0.6, 0.2, 0.1, 0.3), (0.6, 0.2, 0.15, -0.4),
                     (-0.8, 0.1, 0.05, 0.2)])

#: Limited and unlimited hinges and slides, for the default configurations.
RANGES = """
<mujoco model="ranges">
  <compiler angle="radian"/>
  <worldbody>
    <body name="l1">
      <joint name="j1" type="hinge" axis="0 0 1" limited="true" range="0.2 0.6"/>
      <geom type="sphere" size="0.05"/>
      <body name="l2" pos="0.3 0 0">
        <joint name="j2" type="slide" axis="1 0 0" limited="true" range="-0.1 0.05"/>
        <geom type="sphere" size="0.05"/>
        <body name="l3" pos="0.3 0 0">
          <joint name="j3" type="hinge" axis="0 1 0"/>
          <geom type="sphere" size="0.05"/>
          <body name="l4" pos="0 0 0.3">
            <joint name="j4" type="slide" axis="0 0 1"/>
            <geom type="sphere" size="0.05"/>
            <body name="l5" pos="0.2 0 0">
              <joint name="j5" type="hinge" axis="0 0 1"/>
              <joint name="j6" type="hinge" axis="1 0 0"/>
              <geom type="sphere" size="0.05"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def _chain(rows, types) -> Chain:
    return Chain([DHRow(alpha=a, a=b, d=c, theta=t, joint="revolute" if j == "R" else "prismatic")
                  for (a, b, c, t), j in zip(rows, types, strict=True)])


SPATIAL_XML = mjcf_from_chain(_chain(SPATIAL_ROWS, SPATIAL_TYPES))


@pytest.fixture(scope="module")
def models():
    """Every model of this file, loaded once: name → (MjModel, its right table)."""
    out = {name: (mujoco.MjModel.from_xml_string(xml), rows) for name, xml, rows in [
        ("planar", PLANAR, PLANAR_ROWS), ("x_first", X_FIRST, X_FIRST_ROWS),
        ("ujoint", UJOINT, UJOINT_ROWS), ("tilted", TILTED, TILTED_ROWS),
        ("x_line", X_LINE, X_LINE_ROWS), ("long", LONG, LONG_ROWS)]}
    out["spatial"] = (mujoco.MjModel.from_xml_string(SPATIAL_XML), SPATIAL_ROWS)
    out["std"] = (mujoco.MjModel.from_xml_string(mjcf_from_chain(_chain(STD_ROWS, "RRRR"))),
                  STD_ROWS)
    return out


@pytest.fixture(scope="module")
def spatial(models):
    return models["spatial"][0]



def _same_row(row, expected, atol=1e-9):
    """Rows equal to ``atol``, the angles α and θ modulo 2π."""
    diff = np.asarray(row, dtype=float) - np.asarray(expected, dtype=float)
    diff[[0, 3]] = wrap_angle(diff[[0, 3]])
    return bool(np.all(np.abs(diff) <= atol))


def _add(t, i, col, delta):
    t = np.array(t, dtype=float)
    t[i, col] += delta
    return t


def _flip_z(t, i):
    """B_i → B_i Rot_x(π) (0-based row i): α_{i-1} + π, −d_i, −θ_i; the next row's α + π."""
    t = np.array(t, dtype=float)
    t[i, 0] += math.pi
    t[i, 2] *= -1
    t[i, 3] *= -1
    if i + 1 < len(t):
        t[i + 1, 0] += math.pi
    return t


# ------------------------------------------------------------------------------ right tables
@pytest.mark.parametrize("name", ["planar", "x_first", "x_line", "long", "ujoint", "tilted",
                                  "spatial"])
def test_a_right_table_agrees_with_mujoco_to_1e_12(models, name):
    """Oracle: MuJoCo's axes and link poses, and the tables derived by hand (or the table the
    model was built from): the verdict is ok and every frame is within 1e-12 of its axis and
    rigid to 1e-12; no z is flipped. (In X_LINE the arm turned by π about joint 1 fits the
    table too, with z_2 and z_3 flipped: of the two readings the joints' own senses are
    reported.)"""
    m, rows = models[name]
    verdict = check_table(m, rows)
    assert verdict == Verdict(True, None, "", None, verdict.errors, None)
    assert len(verdict.errors) == len(rows) == m.njnt
    for e in verdict.errors:
        assert set(e) == {*ERR, "flipped"}
        assert _worst(e) <= 1e-12 and e["flipped"] is False


@pytest.mark.parametrize("variant", ["every z", "z_2", "z_4", "x_2", "x_3", "row 1", "row n"],
                         ids=lambda v: v.replace(" ", "_"))
def test_the_same_frames_written_otherwise_are_accepted(spatial, variant):
    """Oracle: the lecture's link transform: the table with z_i flipped (the joint counted the
    other way: the verdict says which z it took as flipped), x_i flipped, another row 1 (B_0
    is any frame on the base) or another d_n, θ_n (the tool frame) describes the same robot."""
    t = SPATIAL_ROWS
    flipped = {"every z": [True] * 5, "z_2": [False, True, False, False, False],
               "z_4": [False, False, False, True, False]}.get(variant, [False] * 5)
    table = {"every z": np.column_stack([t[:, :2], -t[:, 2:]]), "z_2": _flip_z(t, 1),
             "z_4": _flip_z(t, 3), "x_2": _flip_x(t, 1), "x_3": _flip_x(t, 2),
             "row 1": np.vstack([(0.4, -0.3, 0.25, 1.1), t[1:]]),
             "row n": np.vstack([t[:4], (-1.0, 0.1, -0.3, 2.0)])}[variant]
    verdict = check_table(spatial, table)
    assert verdict.ok, verdict
    assert [e["flipped"] for e in verdict.errors] == flipped
    assert max(_worst(e) for e in verdict.errors) <= 1e-12


def test_a_flipped_first_axis_with_the_rest_as_is():
    """Oracle: the lecture's link transform: in the planar arm (all axes parallel) z_1 flipped
    with α_1 = π turns z_2 back (the joint-1 variable then counts the other way): accepted,
    with z_1 flipped and the others not."""
    verdict = check_table(PLANAR, _flip_z(PLANAR_ROWS, 0))
    assert verdict.ok, verdict
    flipped = [e["flipped"] for e in verdict.errors]
    assert flipped[1] == flipped[2] != flipped[0]


@pytest.mark.parametrize("axis", ["1 0 0", "0 1 0", "0.6 0.8 0", "0.9 0 0.435889894354",
                                  "-1 0 0", "1 1 1", "0 0 -1", "1 1 0", "1 0 1"],
                         ids=lambda a: "axis_" + a.replace(" ", "_").replace(".", "p"))
def test_any_direction_of_joint_1_is_accepted(axis):
    """Oracle: MuJoCo's axes. For joint 1 along many directions (along x, |x| = 0.9 and the
    diagonals, where a helper perpendicular to the axis could degenerate): a one-joint model's
    table is right whatever its row (row 1 is free), and a two-joint model with joint 2
    parallel to joint 1, 0.3 m away, is right with a_1 = 0.3 and wrong with a_1 = 0.31, by
    0.01 m exactly."""
    one = (f'<mujoco><worldbody><body pos="0.1 0.2 0.3"><joint type="hinge" axis="{axis}"/>'
           f'<geom type="sphere" size="0.05"/></body></worldbody></mujoco>')
    for row in [(0.0, 0.0, 0.0, 0.0), (0.3, 0.2, -0.1, 1.0)]:
        verdict = check_table(one, [row])
        assert verdict.ok and _worst(verdict.errors[0]) <= 1e-12, verdict
    v = np.array([float(x) for x in axis.split()])
    v /= np.linalg.norm(v)
    e = np.array([0.0, 0.0, 1.0]) if abs(v[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    off = 0.3 * np.cross(v, e) / np.linalg.norm(np.cross(v, e))       # ⟂ to the axis, 0.3 m
    two = (f'<mujoco><worldbody><body pos="0.1 0.2 0.3"><joint type="hinge" axis="{axis}"/>'
           f'<geom type="sphere" size="0.05"/><body pos="{off[0]} {off[1]} {off[2]}">'
           f'<joint type="hinge" axis="{axis}"/><geom type="sphere" size="0.05"/></body>'
           f'</body></worldbody></mujoco>')
    assert check_table(two, [(0, 0, 0, 0), (0, 0.3, 0, 0)]).ok
    wrong = check_table(two, [(0, 0, 0, 0), (0, 0.31, 0, 0)])
    assert (wrong.ok, wrong.frame) == (False, 2)
    assert wrong.errors[1]["position"] == pytest.approx(0.01, abs=1e-12)


def test_joint_types_given_or_read_from_the_model(spatial):
    """Oracle: the model's joints (RRRPR): "RRRPR", a list of letters or of words give the same
    verdict as the default."""
    default = check_table(spatial, SPATIAL_ROWS)
    for types in ("RRRPR", list("RRRPR"),
                  ["revolute", "revolute", "revolute", "prismatic", "revolute"]):
        assert check_table(spatial, SPATIAL_ROWS, types) == default


def test_the_model_as_text_path_name_or_mjmodel(tmp_path):
    """Oracle: the same model four ways (MJCF text, with leading white space; a path as str and
    as Path; an MjModel) gives the same verdict; a shipped model's name (or its alias
    stanford_arm) loads the shipped file."""
    from lab import robots

    path = tmp_path / "x_first.xml"
    path.write_text(X_FIRST)
    verdicts = [check_table(model, X_FIRST_ROWS) for model in
                (X_FIRST, str(path), path, mujoco.MjModel.from_xml_string(X_FIRST))]
    assert all(v.ok for v in verdicts) and all(v == verdicts[0] for v in verdicts)
    shipped = mujoco.MjModel.from_xml_path(str(robots.model_file("stanford")))
    for name in ("stanford", "stanford_arm"):
        m = _load(name)
        assert m.njnt == shipped.njnt
        np.testing.assert_array_equal(m.jnt_axis, shipped.jnt_axis)
        np.testing.assert_array_equal(m.body_pos, shipped.body_pos)


# ------------------------------------------------------------------------------ tolerances
def test_check_table_default_tolerance_is_1e_9(spatial):
    """Oracle: the documented default tolerance, 1e-9 (m and rad): every entry off by 1e-8
    is wrong by default (and the errors say by about 1e-8), right at tol=1e-7; every entry off
    by 1e-10 is right."""
    off = check_table(spatial, SPATIAL_ROWS + 1e-8)
    assert not off.ok and off.frame is not None
    assert 1e-9 < _worst(off.errors[off.frame - 1]) < 1e-6
    assert check_table(spatial, SPATIAL_ROWS + 1e-8, tol=1e-7).ok
    assert check_table(spatial, SPATIAL_ROWS + 1e-8, tol="1e-7").ok
    assert check_table(spatial, SPATIAL_ROWS + 1e-10).ok


class _Student:
    """The ``student`` fixture's one method: every call answers ``table``."""

    def __init__(self, table):
        self.table = table
        self.calls = []

    def call(self, func, *args):
        self.calls.append((func, args))
        return self.table


@pytest.mark.parametrize(("offset", "tol", "credit"), [
    (0.0, None, 4), (1e-7, None, 4), (1e-5, None, 0), (1e-8, 1e-9, 0), (1e-10, 1e-9, 4)])
def test_grade_table_tolerance(spatial, offset, tol, credit):
    """Oracle: grade_table's documented tolerance 1e-6 (float32 answers pass) and its rule (a
    case per frame B_2 … B_5, passed when it and the frames before are right; a lone pass earns
    nothing): every entry off by 1e-7 gets full marks, off by 1e-5 none; at tol=1e-9 off by
    1e-8 none; the verdict is check_table's at that tolerance (and seed 0)."""
    kw = {} if tol is None else {"tol": tol}
    cases = Cases()
    table = (SPATIAL_ROWS + offset).tolist()
    verdict = grade_table(_Student(table), cases, "arm_dh_table", spatial, **kw)
    assert (cases.credit(), cases.total) == (credit, 4)
    assert verdict == check_table(spatial, table, tol=tol or 1e-6, seed=0)
    assert verdict.ok is (credit == 4)


def test_grade_table_seed_is_check_tables():
    """Oracle: the documented seed: grade_table(seed=s) returns check_table's verdict drawn
    with that seed (the errors at those configurations: B_3's rigidity error, wrong by a_2,
    depends on them)."""
    table = _set(PLANAR_ROWS, 2, 1, 0.3)
    verdict = grade_table(_Student(table), Cases(), "f", PLANAR, seed=3)
    assert verdict == check_table(PLANAR, table, seed=3, tol=1e-6)
    assert verdict.errors != check_table(PLANAR, table, tol=1e-6).errors
    # check_table's default seed is 0 (its signature), as grade_table's
    assert check_table(PLANAR, table).errors == check_table(PLANAR, table, seed=0).errors
    assert check_table(PLANAR, table).errors != check_table(PLANAR, table, seed=1).errors


# ------------------------------------------------------------------------------ the mistakes
def _mistakes():
    """(label, wrong table, mistake, first wrong frame, (catalog key, fields), the row to fix
    (1-based) or (that row, its corrected values) or None) on SPATIAL (rows 0-based in the code,
    1-based in the messages). A row number alone: the corrected row is SPATIAL's own."""
    t = SPATIAL_ROWS
    swap3 = t.copy()
    swap3[2, 1], swap3[2, 2] = t[2, 2], t[2, 1]
    swap4 = t.copy()              # a_3 = 0: the student wrote d_4 as a_3 and 0 as d_4
    swap4[3, 1], swap4[3, 2] = t[3, 2], t[3, 1]
    swap5 = t.copy()              # the last row: a_4, d_5 swapped, and θ_5 (free) = 0.12
    swap5[4, 1:] = (0.12, 0.1, 0.12)
    return [
        ("alpha_2_sign", _set(t, 2, 0, -H), "alpha_sign", 4,
         ("assignment.alpha_sign", {"r": 2, "row": 3, "next": 3}), 3),
        ("alpha_3_sign", _set(t, 3, 0, -2.5), "alpha_sign", 4,
         ("assignment.alpha_sign", {"r": 3, "row": 4, "next": 4}), 4),
        ("alpha_4_sign", _set(t, 4, 0, 1.0), "alpha_sign", 5,
         ("assignment.alpha_sign", {"r": 4, "row": 5, "next": 5}), 5),
        ("a_2_sign", _set(t, 2, 1, -0.25), "a_sign", 3, ("assignment.a_sign", {"k": 3, "prev": 2}),
         3),
        ("a_2_is_0.3", _set(t, 2, 1, 0.3), "a_off", 3,
         ("assignment.a_off", {"k": 3, "prev": 2, "right": "0.25", "given": "0.3"}), 3),
        ("a_4_is_0.13", _set(t, 4, 1, 0.13), "a_off", 5,
         ("assignment.a_off", {"k": 5, "prev": 4, "right": "0.1", "given": "0.13"}), 5),
        ("d_2_plus_0.07", _add(t, 1, 2, 0.07), "d_off", 3,
         ("assignment.d_off", {"k": 3, "prev": 2, "delta": "-0.07"}), 2),
        ("d_3_minus_0.03", _add(t, 2, 2, -0.03), "d_off", 4,
         ("assignment.d_off", {"k": 4, "prev": 3, "delta": "0.03"}), 3),
        ("a_2_d_3_swapped", swap3, "swapped_a_d", 3,
         ("assignment.swapped_a_d", {"k": 3, "prev": 2}), 3),
        ("a_3_is_0_d_4_swapped", swap4, "swapped_a_d", 4,
         ("assignment.swapped_a_d", {"k": 4, "prev": 3}), 4),
        ("a_4_d_5_swapped", swap5, "swapped_a_d", 5,
         ("assignment.swapped_a_d", {"k": 5, "prev": 4}), (5, (-1.0, 0.1, 0.12, 0.12))),
        ("theta_2_minus_half_pi", _add(t, 1, 3, -H), "theta_offset", 3,
         ("assignment.theta_offset", {"k": 3, "prev": 2, "offset": "+π/2"}), 2),
        ("theta_2_plus_half_pi", _add(t, 1, 3, H), "theta_offset", 3,
         ("assignment.theta_offset", {"k": 3, "prev": 2, "offset": "−π/2"}), 2),
        ("theta_3_plus_pi", _add(t, 2, 3, math.pi), "theta_offset", 4,
         ("assignment.theta_offset", {"k": 4, "prev": 3, "offset": "π"}), 3),
        ("alpha_3_plus_0.2", _add(t, 3, 0, 0.2), "not_parallel", 4,
         ("assignment.not_parallel", {"k": 4, "prev": 3,
                                      "angle": f"{math.degrees(0.2):.4g}"}), None),
    ]


@pytest.mark.parametrize("case", _mistakes(), ids=lambda c: c[0])
def test_each_mistake_is_diagnosed_with_its_row(spatial, case):
    """Oracle: a right table (the model's own) with one mistake made by hand: the first wrong
    frame is the first one the mistake moves off its axis (more than 1e-3 off), the reason is
    the catalog's for that mistake with the numbers the mistake changed, and the corrected row
    is the right table's row (so it makes the table right); the frames before are right."""
    _label, table, mistake, frame, (key, fields), row = case
    verdict = check_table(spatial, table)
    assert (verdict.ok, verdict.frame, verdict.mistake) == (False, frame, mistake), verdict
    assert verdict.reason == say(key, **fields)
    assert _worst(verdict.errors[frame - 1]) > 1e-3
    assert all(_worst(e) <= 1e-9 for e in verdict.errors[:frame - 1])
    if row is None:
        assert verdict.expected_row is None
    else:
        row, values = (row, SPATIAL_ROWS[row - 1]) if isinstance(row, int) else row
        r, fixed = verdict.expected_row
        assert r == row and isinstance(fixed, tuple) and all(type(x) is float for x in fixed)
        assert _same_row(fixed, values), fixed
        corrected = np.array(table, dtype=float)
        corrected[r - 1] = fixed
        assert check_table(spatial, corrected).ok


def test_not_parallel_reports_the_angle_between_the_axes(spatial):
    """Oracle: the lecture's link transform: α_3 off by 0.2 rad turns z_4 by 0.2 rad about x_3,
    so z_4 is 0.2 rad from joint 4's axis at every configuration."""
    verdict = check_table(spatial, _add(SPATIAL_ROWS, 3, 0, 0.2))
    assert verdict.errors[3]["direction"] == pytest.approx(0.2, abs=1e-9)


def test_a_standard_dh_table_is_named_as_one(models):
    """Oracle: lab.dh's conversion (the lecture's regrouping): the robot's standard-DH rows
    written as if they were modified ones are diagnosed as a standard-DH table, with no one
    row to fix. For STD_ROWS (α_1 = α_2, a_1 = a_2) B_2 is right and B_3 is the first wrong
    frame, which only the whole conversion (d_2 and θ_2 included) puts right."""
    m, rows = models["std"]
    std = np.array([(r.alpha, r.a, r.d, r.theta)
                    for r in _chain(rows, "RRRR").to_standard().rows])
    verdict = check_table(m, std)
    assert (verdict.ok, verdict.frame, verdict.mistake) == (False, 3, "standard_dh")
    assert verdict.expected_row is None
    assert verdict.reason == say("assignment.standard_dh", k=3, prev=2)


def test_a_parallel_axis_off_sideways_is_a_parallel_offset():
    """Oracle: the planar arm's geometry: θ_2 off by 0.3 rad turns x_2 by 0.3 rad, so O_3 lies
    a_2 = 0.25 m along the turned x_2: z_3 stays parallel to joint 3's axis but 2·0.25·sin(0.15)
    m from it, which no single-entry correction of a, d, α or of θ by ±π/2, π undoes."""
    verdict = check_table(PLANAR, _add(PLANAR_ROWS, 1, 3, 0.3))
    distance = 2 * 0.25 * math.sin(0.15)
    assert (verdict.ok, verdict.frame, verdict.mistake) == (False, 3, "parallel_offset")
    assert verdict.errors[2]["position"] == pytest.approx(distance, abs=1e-12)
    assert verdict.errors[2]["direction"] <= 1e-12
    assert verdict.reason == say("assignment.parallel_offset", k=3, prev=2,
                                 distance=f"{distance:.6g}")
    assert verdict.expected_row is None


def test_a_wrong_frame_is_off_its_axis_and_not_rigid():
    """Oracle: the planar arm's geometry: a_2 = 0.3 instead of 0.25 puts z_3 parallel to joint
    3's axis, 0.05 m away at every configuration, and B_3 then turns about the wrong line, so
    it does not move rigidly with link 3 (its pose in link 3 changes by more than 1e-3); B_1,
    B_2 are right. The diagnosis gives back a_2 = 0.25."""
    verdict = check_table(PLANAR, _set(PLANAR_ROWS, 2, 1, 0.3))
    assert (verdict.frame, verdict.mistake) == (3, "a_off")
    e = verdict.errors[2]
    assert e["position"] == pytest.approx(0.05, abs=1e-12) and e["direction"] <= 1e-12
    assert e["rigidity"] > 1e-3
    assert verdict.expected_row[0] == 3 and _same_row(verdict.expected_row[1], PLANAR_ROWS[2])
    assert verdict.reason == say("assignment.a_off", k=3, prev=2, right="0.25", given="0.3")


def test_x_first_robot_mistake_is_found_with_its_row():
    """Oracle: the X_FIRST table derived by hand: it and its x_1 = +ŷ variant (α_1 = −π/2,
    θ_2 = 0) are right; a_2 = 0.3 is wrong at frame 3 and the diagnosis gives back 0.25."""
    assert check_table(X_FIRST, [(0, 0, 0, 0), (-H, 0, 0, 0), (0, 0.25, 0, 0)]).ok
    wrong = check_table(X_FIRST, _set(X_FIRST_ROWS, 2, 1, 0.3))
    assert (wrong.ok, wrong.frame, wrong.mistake) == (False, 3, "a_off")
    assert wrong.expected_row[0] == 3
    np.testing.assert_allclose(wrong.expected_row[1], X_FIRST_ROWS[2], atol=1e-12)


def test_a_mistake_shows_at_the_configurations_given(spatial):
    """Oracle: MuJoCo's axes at the configurations given (any real numbers: Fractions too): the
    right table is right at them, θ_3 + π/2 is wrong (z_4 off) at q = 0 alone as well as at
    moved joints; the errors are over the configurations given (the rigidity: the change of a
    frame in its link between them, 0 for one configuration)."""
    q = np.array([[0.0] * 5, [0.3, -0.5, 1.0, 0.1, -2.0]])
    assert check_table(spatial, SPATIAL_ROWS, configurations=q).ok
    assert check_table(spatial, SPATIAL_ROWS, configurations=q.tolist()).ok
    # one configuration: nothing moves, so no frame can change in its link (rigidity 0), while
    # the default ones show B_3 of a_2 = 0.3 turning about the wrong line
    wrong = _set(PLANAR_ROWS, 2, 1, 0.3)
    assert check_table(PLANAR, wrong, configurations=[[0.0, 0.0, 0.0]]).errors[2]["rigidity"] == 0
    assert check_table(PLANAR, wrong).errors[2]["rigidity"] > 1e-3
    fractions = [[Fraction(0)] * 5, [Fraction(3, 10), Fraction(-1, 2), 1, Fraction(1, 10), -2]]
    assert check_table(spatial, SPATIAL_ROWS, configurations=fractions).ok
    for configurations in (q, q[:1]):
        verdict = check_table(spatial, _add(SPATIAL_ROWS, 2, 3, H), configurations=configurations)
        assert (verdict.ok, verdict.frame) == (False, 4)


def test_of_two_mistakes_the_first_is_named():
    """Oracle: the module's rule (the first correction that puts the first wrong frame right
    names the mistake): a_2 = 0.3 and a_4 = 0.13 together: B_3 is the first wrong frame, the
    mistake a_2's (row 3 back to SPATIAL's); with that row fixed, B_5 is, for a_4."""
    table = _set(_set(SPATIAL_ROWS, 2, 1, 0.3), 4, 1, 0.13)
    verdict = check_table(SPATIAL_XML, table)
    assert (verdict.frame, verdict.mistake) == (3, "a_off")
    assert verdict.reason == say("assignment.a_off", k=3, prev=2, right="0.25", given="0.3")
    r, row = verdict.expected_row
    assert r == 3 and _same_row(row, SPATIAL_ROWS[2])
    table[r - 1] = row
    after = check_table(SPATIAL_XML, table)
    assert (after.frame, after.mistake, after.expected_row[0]) == (5, "a_off", 5)


def test_a_flipped_axis_that_meets_z_1_is_found():
    """Oracle: the lecture's link transform: in X_FIRST z_2 meets z_1, so frame B_2 alone fits
    either sense of z_2 (turned about z_1); with z_2 flipped in the table (α_1 + π, α_2 + π,
    −d_2, −θ_2) only the flipped sense also puts z_3 on its axis: accepted, z_2 flipped."""
    verdict = check_table(X_FIRST, _flip_z(X_FIRST_ROWS, 1))
    assert verdict.ok, verdict
    assert [e["flipped"] for e in verdict.errors] == [False, True, False]   # z_1 as its joint's
    assert max(_worst(e) for e in verdict.errors) <= 1e-12


def test_a_slightly_tilted_axis_and_the_sign_of_its_twist():
    """Oracle: the TILTED table derived by hand (joint 2 only 0.3 rad from joint 1, B_1 0.35 m
    above joint 1's anchor): right to 1e-12; with α_1 = +0.3 the twist has the wrong sign (α_1 is
    not ±π/2, so its sign is not free): B_2 is wrong, the reason says so, row 2 is given back."""
    verdict = check_table(TILTED, TILTED_ROWS)
    assert verdict.ok and max(_worst(e) for e in verdict.errors) <= 1e-12
    wrong = check_table(TILTED, _set(TILTED_ROWS, 1, 0, 0.3))
    assert (wrong.ok, wrong.frame, wrong.mistake) == (False, 2, "alpha_sign")
    assert wrong.reason == say("assignment.alpha_sign", r=1, row=2, next=2)
    assert wrong.expected_row[0] == 2 and _same_row(wrong.expected_row[1], TILTED_ROWS[1])
    assert _worst(wrong.errors[1]) > 1e-3


@pytest.mark.parametrize(("model", "rows", "row", "value", "right", "mistake"), [
    ("planar", PLANAR_ROWS, 2, -0.25, 0.25, "a_sign"),
    ("ujoint", UJOINT_ROWS, 3, 0.2, 0.0, "a_off"),
    ("x_first", X_FIRST_ROWS, 2, -0.05, -0.25, "a_off"),
    ("long", LONG_ROWS, 2, 1.0, -1.0, "a_sign"),
], ids=["planar_a_2_sign", "ujoint_a_3_not_0", "x_first_a_2_negative", "long_a_2_sign"])
def test_a_wrong_length_on_the_hand_derived_robots(model, rows, row, value, right, mistake):
    """Oracle: the tables derived by hand: a_k changed in row k+1 (d_{k+1} = 0 in each) moves
    z_{k+1} parallel to its axis by the change (a is along x_k, ⟂ to both axes): that frame is
    the first wrong one, that far from the right a, and the mistake is named with it. In
    X_FIRST z_2 meets z_1 at a right angle, so turning the arm by π about joint 1 (B_0 is
    free) makes a_2 = −0.25 right too: the nearer of ±0.25 to the −0.05 given is named."""
    xml = {"planar": PLANAR, "ujoint": UJOINT, "x_first": X_FIRST, "long": LONG}[model]
    verdict = check_table(xml, _set(rows, row, 1, value))
    assert (verdict.ok, verdict.frame, verdict.mistake) == (False, row + 1, mistake)
    k = row + 1
    fields = {"k": k, "prev": k - 1}
    if mistake == "a_off":
        fields.update(right=_num(right), given=_num(value))
    assert verdict.reason == say(f"assignment.{mistake}", **fields)
    e = verdict.errors[row]
    assert e["position"] == pytest.approx(abs(value - right), abs=1e-12)
    if model != "long":   # LONG: its rigidity error (4) is the largest whichever sense of z_1
        assert e["direction"] <= 1e-12      # is taken, so which one is reported is not fixed
    assert verdict.expected_row[0] == k
    assert _same_row(verdict.expected_row[1], _set(rows, row, 1, right)[row])
    assert check_table(xml, _set(rows, row, 1, right)).ok


# ------------------------------------------------------------------------------ grade_table
class _Record:
    """The plugin's ``cases`` fixture, recording each check's fields."""

    def __init__(self):
        self.records = []

    def check(self, ok, **fields):
        self.records.append((ok, fields))


def _keys(m) -> dict[int, np.ndarray]:
    """MuJoCo's axis line of each joint k = 2 … n at q = 0: (anchor, direction)."""
    data = mujoco.MjData(m)
    mujoco.mj_kinematics(m, data)
    return {k: np.concatenate([data.xanchor[k - 1], data.xaxis[k - 1]])
            for k in range(2, m.njnt + 1)}


@pytest.mark.parametrize("k_wrong", [3, 2], ids=["a_2_off", "alpha_1_off"])
def test_grade_table_cases_name_the_first_wrong_frame_and_the_row(spatial, k_wrong):
    """Oracle: grade_table's documented rule and feedback: one case per frame B_2 … B_5 keyed
    by MuJoCo's axis line of that joint at q = 0; the frames before the first wrong one pass
    (no row shown), the first wrong one names the mistake, the frames before it and the row to
    fix as received (never the corrected row), the later ones point at it."""
    table = _set(SPATIAL_ROWS, 2, 1, 0.3) if k_wrong == 3 else _set(SPATIAL_ROWS, 1, 0, 0.2)
    cases, student = _Record(), _Student(table.tolist())
    verdict = grade_table(student, cases, "arm_dh_table", spatial)
    assert student.calls == [("arm_dh_table", ())]
    assert verdict.frame == k_wrong
    keys = _keys(spatial)
    assert [ok for ok, _ in cases.records] == [k < k_wrong for k in range(2, 6)]
    for (ok, fields), k in zip(cases.records, range(2, 6), strict=True):
        assert fields["input"] == say("assignment.input", func="arm_dh_table", k=k)
        assert fields["func"] == "arm_dh_table" and fields["tol"] == 1e-6
        np.testing.assert_allclose(fields["key"], keys[k], atol=1e-12)
        if ok:
            assert fields["got"] is None and fields["note"] is None and fields["mistake"] is None
            continue
        r = verdict.expected_row[0] if verdict.expected_row is not None else k
        np.testing.assert_array_equal(fields["got"], table[r - 1])
        if k > k_wrong:
            assert fields["mistake"] is None
            assert fields["note"] == say("assignment.after", k=k, first=k_wrong)
            continue
        assert fields["mistake"] == say("assignment.mistake", reason=verdict.reason)
        before = "B_1" if k == 2 else f"B_1 … B_{k - 1}"
        note = say("assignment.first_wrong", k=k, before=before, tol="1e-06")
        if verdict.expected_row is not None:
            note += say("assignment.row", r=r, prev=r - 1, yours=_row_text(table[r - 1]))
        assert fields["note"] == note
        if verdict.expected_row is not None:
            assert _row_text(verdict.expected_row[1]) not in note


def test_grade_table_a_right_table_passes_every_case(spatial):
    """Oracle: the documented rule: a right table passes the four cases B_2 … B_5, with no
    row, note or mistake, at the tolerance given."""
    cases = _Record()
    assert grade_table(_Student(SPATIAL_ROWS.tolist()), cases, "f", spatial, tol=1e-8).ok
    assert [ok for ok, _ in cases.records] == [True] * 4
    for _, fields in cases.records:
        assert fields["got"] is fields["note"] is fields["mistake"] is None
        assert fields["tol"] == 1e-8


def test_grade_table_feedback_depends_on_the_numbers_not_their_type():
    """Oracle: the API (rows of real numbers) and the documented feedback: the same wrong table
    as floats, as ints and Fractions, or as a NumPy array gets the same official feedback, the
    row to fix shown as the numbers it holds."""
    table = _set(PLANAR_ROWS, 2, 1, 1.0)
    feedback = []
    ints = [[int(x) if x.is_integer() else x for x in row] for row in table]
    fractions = [[Fraction(x).limit_denominator(1000) for x in row] for row in table]
    for answer in (table.tolist(), ints, fractions, table):
        cases = Cases()
        grade_table(_Student(answer), cases, "f", PLANAR)
        feedback.append(cases.feedback())
    assert "(0, 1, 0, 0)" in feedback[0] and "Fraction" not in feedback[2]
    assert feedback == [feedback[0]] * 4


@pytest.mark.parametrize("answer", [SPATIAL_ROWS[:4].tolist(), 5, [[0, 0, 0]] * 5])
def test_grade_table_an_unusable_answer_fails_every_case(spatial, answer):
    """Oracle: grade_table's documented behaviour for a table that cannot be checked: no
    verdict, every frame's case failed with the answer and check_table's error in the note."""
    with pytest.raises(ValueError) as info:
        check_table(spatial, answer)
    cases = _Record()
    assert grade_table(_Student(answer), cases, "arm", spatial, tol=1e-7) is None
    assert len(cases.records) == 4
    keys = _keys(spatial)
    for (ok, fields), k in zip(cases.records, range(2, 6), strict=True):
        assert ok is False and fields["got"] is answer and fields["tol"] == 1e-7
        assert fields["input"] == say("assignment.input", func="arm", k=k)
        assert fields["func"] == "arm"
        assert fields["note"] == say("assignment.unusable", error=str(info.value))
        np.testing.assert_allclose(fields["key"], keys[k], atol=1e-12)
    real = Cases()
    grade_table(_Student(answer), real, "arm", spatial)
    assert (real.credit(), real.total) == (0, 4)


# ------------------------------------------------------------------------------ bad input
@pytest.mark.parametrize("count", [0, 2, 4, 6])
def test_too_many_or_too_few_rows(count):
    """Oracle: the catalog's message for a table of the wrong length: a ValueError naming the
    joints (3) and the rows received, never an IndexError."""
    with pytest.raises(ValueError) as info:
        check_table(PLANAR, [(0.0, 0.1, 0.0, 0.0)] * count)
    assert str(info.value) == say("assignment.rows.count", n=3, count=count)


@pytest.mark.parametrize(("rows", "key", "fields"), [
    (5, "assignment.rows.not_sequence", {"n": 3, "type": "int"}),
    ([(0, 0, 0, 0), 5, (0, 0, 0, 0)], "assignment.rows.row_not_sequence",
     {"row": 2, "value": "5"}),
    ([(0, 0, 0, 0), (0, 0, 0, 0), (0, 0, 0)], "assignment.rows.row_length",
     {"row": 3, "count": 3}),
    ([(0, 0, 0, 0), (0, 0, 0, 0, 0), (0, 0, 0, 0)], "assignment.rows.row_length",
     {"row": 2, "count": 5}),
    ([(0, 0, 0, 0), (0, 0, "x", 0), (0, 0, 0, 0)], "assignment.rows.not_number",
     {"row": 2, "entry": 3, "value": "'x'"}),
    ([(0, 0, 0, True), (0, 0, 0, 0), (0, 0, 0, 0)], "assignment.rows.not_number",
     {"row": 1, "entry": 4, "value": "True"}),
    ([(0, 0, 0, 0), (0, 1j, 0, 0), (0, 0, 0, 0)], "assignment.rows.not_number",
     {"row": 2, "entry": 2, "value": "1j"}),
    ([(0, 0, 0, 0), (0, 0, 0, 0), (np.complex128(1), 0, 0, 0)], "assignment.rows.not_number",
     {"row": 3, "entry": 1, "value": repr(np.complex128(1))}),
    ([(0, 0, 0, 0), (0, 0, math.nan, 0), (0, 0, 0, 0)], "assignment.rows.not_finite",
     {"row": 2, "entry": 3, "value": "nan"}),
    ([(0, 0, 0, 0), (0, 0, 0, 0), (0, -math.inf, 0, 0)], "assignment.rows.not_finite",
     {"row": 3, "entry": 2, "value": "-inf"}),
])
def test_a_bad_table_is_named_by_its_row_and_entry(rows, key, fields):
    """Oracle: the catalog's messages: what was expected, the 1-based row and entry, and what
    came, as written."""
    with pytest.raises(ValueError) as info:
        check_table(PLANAR, rows)
    assert str(info.value) == say(key, **fields)


def test_numbers_of_any_real_type_are_accepted():
    """Oracle: the docstring (rows of numbers): ints, NumPy floats and ints, float32 and a NumPy
    array are numbers; the table is right."""
    rows = [(0, 0, 0, 0), (np.float32(0), np.float64(0.3), np.int64(0), 0), (0.0, 0.25, 0, 0)]
    assert check_table(PLANAR, rows).ok
    assert check_table(PLANAR, np.array(PLANAR_ROWS)).ok


@pytest.mark.parametrize(("types", "message"), [
    ("RRX", "joint_types must be 'R' or 'P' per joint; got 'X'"),
    (["R", "R", "rev"], "joint_types must be 'R' or 'P' per joint; got 'rev'"),
    ("RR", "joint_types has 2 entries; the model has 3 joints"),
    ("RRRR", "joint_types has 4 entries; the model has 3 joints"),
    ("RPR", "joint_types RPR do not match the model's joints RRR"),
    (["revolute", "revolute", "prismatic"],
     "joint_types RRP do not match the model's joints RRR"),
], ids=["letter", "word", "too_few", "too_many", "mismatch", "mismatch_words"])
def test_bad_joint_types_name_what_was_expected(types, message):
    """Oracle: the API: joint types "R"/"P" (or "revolute"/"prismatic") per joint, matching the
    model's joints (the planar arm: RRR)."""
    with pytest.raises(ValueError) as info:
        check_table(PLANAR, PLANAR_ROWS, types)
    assert str(info.value) == message


@pytest.mark.parametrize("shape", [(4, 3), (3,), (5,), (2, 2, 5), (1, 6), (12,)])
def test_configurations_of_the_wrong_shape(spatial, shape):
    """Oracle: the docstring, configurations of shape (N, n) (n = 5): a (4, 3) array (12 values,
    which could be reshaped) or a flat one is refused, naming the shape expected and the one
    received."""
    with pytest.raises(ValueError) as info:
        check_table(spatial, SPATIAL_ROWS, configurations=np.zeros(shape))
    assert str(info.value) == ("configurations must be finite, of shape (N, 5); got shape "
                               f"{shape}")


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_configurations_must_be_finite(spatial, bad):
    """Oracle: the docstring: finite (N, n) values."""
    q = np.zeros((2, 5))
    q[1, 3] = bad
    with pytest.raises(ValueError) as info:
        check_table(spatial, SPATIAL_ROWS, configurations=q)
    assert str(info.value) == "configurations must be finite, of shape (N, 5); got shape (2, 5)"


@pytest.mark.parametrize("xml", [BRANCHED, BESIDE], ids=["two-branches", "beside-the-arm"])
def test_a_branched_model_is_refused(xml):
    """Oracle: a DH table describes one serial chain; the third joint is on another branch
    (of the arm, or of the world)."""
    with pytest.raises(ValueError) as info:
        check_table(xml, [(0.0, 0.0, 0.0, 0.0)] * 3)
    assert str(info.value) == "the model's joints are not one serial chain"


@pytest.mark.parametrize(("xml", "joint"), [
    ('<mujoco><worldbody><body><joint type="hinge"/><geom size="0.05"/><body pos="0.2 0 0">'
     '<joint type="ball"/><geom size="0.05"/></body></body></worldbody></mujoco>', 1),
    ('<mujoco><worldbody><body><freejoint/><geom size="0.05"/><body pos="0.2 0 0">'
     '<joint type="hinge"/><geom size="0.05"/></body></body></worldbody></mujoco>', 0),
], ids=["ball", "free"])
def test_a_ball_or_free_joint_is_refused(xml, joint):
    """Oracle: a DH table has revolute and prismatic joints only (MuJoCo's hinge and slide)."""
    with pytest.raises(ValueError) as info:
        check_table(xml, [(0.0, 0.0, 0.0, 0.0)] * 2)
    assert str(info.value) == (f"joint {joint} of the model is neither a hinge nor a slide: a "
                               "DH table has revolute and prismatic joints only")


def test_an_unknown_model_name_is_refused():
    """Oracle: lab.robots' names: a name that is no shipped model and no file is refused."""
    with pytest.raises(ValueError, match="no model 'nope'"):
        check_table("nope", PLANAR_ROWS)


# ------------------------------------------------------------------------------ the defaults
def test_the_default_configurations_are_q0_and_four_in_the_ranges():
    """Oracle: check_table's docstring: q = 0 and 4 random configurations within the joint
    ranges (MJCF ``range`` for a limited joint; ±π for an unlimited hinge, ±0.5 m for an
    unlimited slide), drawn with ``seed``: the same seed draws the same ones, another seed
    others, and the draws spread over each range."""
    m = mujoco.MjModel.from_xml_string(RANGES)
    types = ["R", "P", "R", "P", "R", "R"]
    ids = list(range(6))
    q = _Mujoco(m, ids, types, None, 0).q
    assert q.shape == (5, 6)
    np.testing.assert_array_equal(q[0], 0.0)
    lo = np.array([0.2, -0.1, -math.pi, -0.5, -math.pi, -math.pi])
    hi = np.array([0.6, 0.05, math.pi, 0.5, math.pi, math.pi])
    draws = q[1:]
    assert np.all((draws >= lo) & (draws <= hi))
    spread = (draws - lo) / (hi - lo)
    assert spread.min() < 0.2 and spread.max() > 0.8           # 24 draws over the whole range
    assert len(np.unique(draws)) == draws.size                  # no joint left still
    for j in range(6):                                          # each joint both sides of mid
        assert np.ptp(draws[:, j]) > 0.1 * (hi[j] - lo[j])
    np.testing.assert_array_equal(_Mujoco(m, ids, types, None, 0).q, q)
    assert not np.array_equal(_Mujoco(m, ids, types, None, 1).q, q)
    given = np.array([[0.3, 0.0, 1.0, 0.2, 0.1, -0.1]])
    np.testing.assert_array_equal(_Mujoco(m, ids, types, given, 0).q, given)


def test_two_joints_on_one_body_are_checked_rigidly_at_the_second():
    """Oracle: MuJoCo's link poses and the UJOINT table derived by hand: joints 2 and 3 share a
    body, so only B_3 (the frame after both) must move rigidly with it, and it does (1e-12);
    B_2 alone turns with joint 2 only, so the shared body turns about it: the table is right."""
    verdict = check_table(UJOINT, UJOINT_ROWS)
    assert verdict.ok
    assert [e["rigidity"] for e in verdict.errors][1] == 0.0
    assert max(e["rigidity"] for e in verdict.errors) <= 1e-12


def test_the_numbers_in_the_feedback():
    """Oracle: the feedback's number format: 6 significant digits, and 0 for anything below
    1e-12 in size (float noise), either sign."""
    assert _num(0.123456789) == "0.123457"
    assert _num(-0.07) == "-0.07"
    assert _num(3e-13) == "0" and _num(-3e-13) == "0" and _num(-0.0) == "0"
    assert _num(2e-12) == "2e-12" and _num(1e-12) == "1e-12" and _num(np.float32(0.25)) == "0.25"
    assert _num(1.5) == "1.5"
    assert _row_text([0.0, 0.25, -1e-14, math.pi]) == "(0, 0.25, 0, 3.14159)"
    assert _row_text(np.array([1.0])) == "(1)"
