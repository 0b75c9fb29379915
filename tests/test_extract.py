"""Tests for lab.extract (MuJoCo model → DH table by the lecture's frame-assignment rules).

Oracles, named in each docstring: **MuJoCo** (the end pose ``site_xpos``/``site_xmat`` or
``xpos``/``xmat`` and the joint axes ``xaxis``/``xanchor`` that ``mj_kinematics`` computes at
``qpos = q``), **the lecture's table** (the RRR case study), a **hand derivation** written in the
docstring for the small inline models, or a **property** (round trips, fixed points, messages).
Tolerances are absolute: 1e-12 m and rad for poses, as the lab asks. For models that branch,
MuJoCo's ``qpos`` is ``qpos0`` with the path's joints (looked up by name in MuJoCo) set to q;
URDF files are compared with MuJoCo's own compilation of the URDF (``MjModel.from_xml_path``).
"""

from __future__ import annotations

import math
import os
import re

import mujoco
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lab import robots, testing
from lab.__main__ import main
from lab.compare import rotation_angle
from lab.dh import Chain, DHRow
from lab.extract import Extraction, chain_from_model, extract
from lab.mjcf import mjcf_from_chain
from lab.sim import Sim

PI = math.pi
TOL = 1e-12
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# ---------------------------------------------------------------------------------------------
# The oracle: MuJoCo itself
# ---------------------------------------------------------------------------------------------


def joint_ids(model: mujoco.MjModel, names) -> list[int]:
    """MuJoCo's ids of the named joints (``#3`` is the unnamed joint 3)."""
    return [int(n[1:]) if n.startswith("#") else
            mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in names]


def mujoco_state(model: mujoco.MjModel, end: str, Q: np.ndarray, joints=None):
    """MuJoCo at each q of Q: the end pose (site, else body) and the world axis and anchor of
    each of ``joints`` (names; default all), straight from MjData (no lab code). ``qpos`` is
    MuJoCo's ``qpos0`` with those joints' entries set to q."""
    data = mujoco.MjData(model)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, end)
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, end)
    jids = list(range(model.njnt)) if joints is None else joint_ids(model, joints)
    adr = [int(model.jnt_qposadr[j]) for j in jids]
    poses = np.zeros((len(Q), 4, 4))
    axes = np.zeros((len(Q), len(jids), 3))
    anchors = np.zeros((len(Q), len(jids), 3))
    for k, q in enumerate(Q):
        data.qpos[:] = model.qpos0
        data.qpos[adr] = q
        mujoco.mj_kinematics(model, data)
        if site >= 0:
            poses[k, :3, :3] = data.site_xmat[site].reshape(3, 3)
            poses[k, :3, 3] = data.site_xpos[site]
        else:
            poses[k, :3, :3] = data.xmat[body].reshape(3, 3)
            poses[k, :3, 3] = data.xpos[body]
        poses[k, 3, 3] = 1.0
        axes[k], anchors[k] = data.xaxis[jids], data.xanchor[jids]
    return poses, axes, anchors


def assert_matches_mujoco(result: Extraction, Q: np.ndarray, tol: float = TOL) -> float:
    """fk(q) = MuJoCo's end pose, and frame B_i's z axis is joint i's axis (direction and line),
    at every q of Q. Returns the largest error seen."""
    chain = result.chain
    poses, axes, anchors = mujoco_state(result.model, result.end, Q, result.joints)
    K = chain.fk(Q)
    pos = np.linalg.norm(K[:, :3, 3] - poses[:, :3, 3], axis=-1)
    rot = rotation_angle(K[:, :3, :3], poses[:, :3, :3])
    assert pos.max() <= tol and rot.max() <= tol, (pos.max(), rot.max())
    F = chain.frames(Q)
    z = F[:, 1:, :3, 2]                              # z_1 … z_n of B_1 … B_n
    o = F[:, 1:, :3, 3]
    z_err = np.linalg.norm(z - axes, axis=-1)
    line_err = np.linalg.norm(np.cross(o - anchors, axes), axis=-1)   # O_i on joint i's line
    assert z_err.max() <= tol, z_err.max()
    assert line_err.max() <= tol, line_err.max()
    return float(max(pos.max(), rot.max(), z_err.max(), line_err.max()))


def random_q(rng, n, N=200):
    Q = rng.uniform(-PI, PI, (N, n))
    Q[: N // 10] = 0.0
    Q[N // 10: N // 5] = rng.choice([-PI, -PI / 2, PI / 2, PI], (N // 5 - N // 10, n))
    return Q


def rows_of(chain: Chain):
    return [(r.alpha, r.a, r.d, r.theta, r.joint) for r in chain.rows]


# ---------------------------------------------------------------------------------------------
# The lecture's RRR
# ---------------------------------------------------------------------------------------------


def test_rrr_table_is_the_lectures(rrr_xml_path):
    """Oracle: the lecture's table ("1단계: RRR 로봇의 DH 파라미터 표") with l = 0.4: rows
    (α, a, d, θ) = (0,0,0,0), (−π/2,0,0,0), (0,0.4,0,0), all revolute, exactly; base = I and tool
    = Trans(0.3, 0, 0) (³r_3P = (l_3, 0, 0)) to 1e-12; and MuJoCo at 200 random q."""
    result = extract(rrr_xml_path, end="P")
    assert rows_of(result.chain) == [
        (0.0, 0.0, 0.0, 0.0, "revolute"),
        (-PI / 2, 0.0, 0.0, 0.0, "revolute"),
        (0.0, 0.4, 0.0, 0.0, "revolute"),
    ]
    assert result.chain.convention == "modified"
    np.testing.assert_allclose(result.chain.base, np.eye(4), rtol=0, atol=TOL)
    np.testing.assert_allclose(result.chain.tool, testing.rigid(np.eye(3), [0.3, 0, 0]),
                               rtol=0, atol=TOL)
    assert result.chain.tool_name == "P" and result.end == "P" and result.end_kind == "site"
    assert result.joints == ("q1", "q2", "q3")
    assert result.chain.table() == robots.rrr().table()
    assert_matches_mujoco(result, random_q(np.random.default_rng(1), 3))


def test_rrr_explanations_name_the_lectures_rules(rrr_xml_path):
    """Property: one sentence per parameter and row, naming the rule that produced it (step 5
    for row 1 and B_n, intersecting axes for z_1, z_2, parallel axes for z_2 ∥ z_3)."""
    result = extract(rrr_xml_path, end="P")
    assert len(result.explanations) == 3
    for row in result.explanations:
        assert list(row) == ["alpha", "a", "d", "theta"]
    assert all("B_0 coincides with B_1 at q_1 = 0 (step 5)" in s
               for s in result.explanations[0].values())
    assert "z_1 and z_2 intersect at (0, 0, 0)" in result.explanations[1]["a"]
    assert "α_1 = -π/2" in result.explanations[1]["alpha"]
    assert "a_2 = 0.4: z_2 ∥ z_3" in result.explanations[2]["a"]
    assert "d_2 = 0" in result.explanations[1]["d"]
    assert "step 5" in result.explanations[2]["d"]
    assert "x_3 = x_2" in result.explanations[2]["theta"]


def test_rrr_every_input_form_and_the_default_end(rrr_xml_path, rrr_xml):
    """Property: a path, MJCF text, an MjModel and a Sim give the same table; with end=None the
    end is the last body, link3 (the frame B_3 itself, so tool = I); end may be a body."""
    model = mujoco.MjModel.from_xml_path(str(rrr_xml_path))
    tables = {chain_from_model(src, "P").table()
              for src in (rrr_xml_path, str(rrr_xml_path), rrr_xml, model, Sim(model))}
    assert tables == {robots.rrr().table()}
    default = extract(rrr_xml_path)
    assert default.end == "link3" and default.end_kind == "body"
    np.testing.assert_allclose(default.chain.tool, np.eye(4), rtol=0, atol=TOL)
    assert_matches_mujoco(default, random_q(np.random.default_rng(2), 3))
    body = extract(rrr_xml_path, "link3", kind="body")
    assert body.end_kind == "body" and body.end == "link3"
    short = extract(rrr_xml_path, "B2")             # joint 3 is beyond the end: ignored
    assert short.joints == ("q1", "q2") and short.ignored == ("q3",)
    assert_matches_mujoco(short, random_q(np.random.default_rng(5), 2))


def test_panda_published_table_round_trip():
    """Oracle: MuJoCo on the MJCF of the Franka Panda's published table (lab.mjcf), and its
    DH numbers: the same |a| and d (d_1 = 0.333 moves into the base, B_0 = B_1), a ≥ 0 along
    the common normal (the published a_4 = −0.0825 becomes +0.0825 with θ_4 = q_4 + π)."""
    panda = robots.panda()
    result = extract(mjcf_from_chain(panda, name="panda"), "flange")
    rows = result.chain.rows
    assert [r.a for r in rows] == [0.0, 0.0, 0.0, 0.0825, 0.0825, 0.0, 0.088]
    assert [r.d for r in rows] == [0.0, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0]
    np.testing.assert_allclose(result.chain.base, testing.rigid(np.eye(3), [0, 0, 0.333]),
                               rtol=0, atol=TOL)
    assert_matches_mujoco(result, random_q(np.random.default_rng(3), 7))


# ---------------------------------------------------------------------------------------------
# Inline models, one per rule
# ---------------------------------------------------------------------------------------------

SKEW = """
<mujoco model="skew">
  <worldbody>
    <body name="l1">
      <joint name="j1" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="l2" pos="0.3 0 0.2">
        <joint name="j2" axis="0 1 0"/>
        <geom size="0.02"/>
        <site name="tip" pos="0 0.1 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

INTERSECTING = """
<mujoco model="intersecting">
  <worldbody>
    <body name="l1">
      <joint name="j1" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="l2" pos="0 0 0.5">
        <joint name="j2" axis="1 1 0"/>
        <geom size="0.02"/>
        <site name="tip" pos="0.2 -0.1 0.3"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

PARALLEL = """
<mujoco model="planar">
  <worldbody>
    <body name="l1">
      <joint name="j1" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="l2" pos="0.4 0 0.1">
        <joint name="j2" axis="0 0 1"/>
        <geom size="0.02"/>
        <body name="l3" pos="0.3 0 0.15">
          <joint name="j3" axis="0 0 -1"/>
          <geom size="0.02"/>
          <site name="tip" pos="0.2 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

COINCIDENT = """
<mujoco model="coincident">
  <worldbody>
    <body name="l1" pos="0.1 0.2 0">
      <joint name="j1" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="l2" pos="0 0 0.3" euler="0 0 0.7">
        <joint name="j2" axis="0 0 1"/>
        <geom size="0.02"/>
        <body name="l3" pos="0.25 0 0.1">
          <joint name="j3" axis="0 1 0"/>
          <geom size="0.02"/>
          <site name="tip" pos="0.1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

# A cylindrical robot: turn about z, lift along z (the same line), reach along x; slides have ref.
PRISMATIC = """
<mujoco model="cylindrical">
  <worldbody>
    <body name="column">
      <joint name="turn" type="hinge" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="carriage" pos="0 0 0.2">
        <joint name="lift" type="slide" axis="0 0 1" ref="0.05" range="-0.5 0.5"/>
        <geom size="0.02"/>
        <body name="arm" pos="0.1 0 0">
          <joint name="reach" type="slide" axis="1 0 0"/>
          <geom size="0.02"/>
          <site name="tip" pos="0.3 0 -0.05"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

# A universal joint (two hinges in one body, the second axis moving with the first), then an elbow.
TWO_JOINTS_ONE_BODY = """
<mujoco model="universal">
  <worldbody>
    <body name="cross" pos="0 0 0.3">
      <joint name="ux" axis="1 0 0"/>
      <joint name="uy" axis="0 1 0"/>
      <geom size="0.02"/>
      <body name="fore" pos="0 0 0.4">
        <joint name="elbow" axis="1 0 0" pos="0 0 -0.05"/>
        <geom size="0.02"/>
        <site name="tip" pos="0 0.05 0.3"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

# The lecture's RRR with ref on joint 2: at qpos = 0 link 2 is turned by −0.3 about z_2.
RRR_REF = """
<mujoco model="rrr_ref">
  <compiler angle="radian"/>
  <worldbody>
    <body name="link1">
      <joint name="q1" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="link2" quat="0.7071067811865476 -0.7071067811865476 0 0">
        <joint name="q2" axis="0 0 1" ref="0.3"/>
        <geom size="0.02"/>
        <body name="link3" pos="0.4 0 0">
          <joint name="q3" axis="0 0 1" ref="-1.1"/>
          <geom size="0.02"/>
          <site name="P" pos="0.3 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def _v(x) -> str:
    return " ".join(repr(float(v)) for v in x)


def scrambled_model(seed: int, n: int = 5) -> str:
    """Bodies at random pos/quat, joints (hinge or slide) at random pos with random axes:
    nothing is DH-aligned."""
    rng = np.random.default_rng(seed)
    xml = ['<mujoco model="scrambled"><worldbody>']
    for k in range(n):
        jtype = "slide" if rng.random() < 0.3 else "hinge"
        xml.append(f'<body name="b{k}" pos="{_v(rng.uniform(-0.4, 0.4, 3))}" '
                   f'quat="{_v(rng.normal(size=4))}">')
        xml.append(f'<joint name="j{k}" type="{jtype}" pos="{_v(rng.uniform(-0.2, 0.2, 3))}" '
                   f'axis="{_v(rng.normal(size=3))}"/><geom size="0.02"/>')
    xml.append(f'<site name="tip" pos="{_v(rng.uniform(-0.3, 0.3, 3))}" '
               f'quat="{_v(rng.normal(size=4))}"/>')
    xml += ["</body>"] * n + ["</worldbody></mujoco>"]
    return "\n".join(xml)


@pytest.mark.parametrize("xml, n", [
    (SKEW, 2), (INTERSECTING, 2), (PARALLEL, 3), (COINCIDENT, 3), (PRISMATIC, 3),
    (TWO_JOINTS_ONE_BODY, 3), (RRR_REF, 3),
    (scrambled_model(1), 5), (scrambled_model(2), 5), (scrambled_model(3, n=8), 8),
], ids=["skew", "intersecting", "parallel", "coincident", "prismatic", "two-joints-one-body",
        "hinge-ref", "scrambled-1", "scrambled-2", "scrambled-8"])
def test_inline_models_match_mujoco(xml, n):
    """Oracle: MuJoCo at 200 random q (plus zeros and multiples of π/2): fk(q) is the end
    site's pose and every frame B_i has z_i = joint i's xaxis with O_i on its line, ≤ 1e-12."""
    result = extract(xml, "tip" if "tip" in xml else "P")
    assert result.chain.n == n
    assert_matches_mujoco(result, random_q(np.random.default_rng(n), n))


def test_skew_pair():
    """Hand derivation: z_1 = world z through 0 and z_2 = world y through (0.3, 0, 0.2) are
    skew; the common normal is the x-parallel segment at height 0.2, so O_1 = (0, 0, 0.2),
    a_1 = 0.3 and α_1 = −π/2 (Rot_x(−π/2) turns z onto y); B_0 = B_1 = Trans(0, 0, 0.2)."""
    result = extract(SKEW, "tip")
    assert rows_of(result.chain) == [(0.0, 0.0, 0.0, 0.0, "revolute"),
                                     (-PI / 2, 0.3, 0.0, 0.0, "revolute")]
    np.testing.assert_allclose(result.chain.base, testing.rigid(np.eye(3), [0, 0, 0.2]),
                               rtol=0, atol=TOL)
    assert "skew" in result.explanations[1]["a"] and "common normal" in result.explanations[1]["a"]


def test_intersecting_pair():
    """Hand derivation: z_1 = world z and z_2 = (1, 1, 0)/√2 meet at (0, 0, 0.5) = O_1; a_1 = 0,
    α_1 = ±π/2; x_1 = ±z_1 × z_2 = ±(−1, 1, 0)/√2 with the default sign (towards world x),
    i.e. x_1 = (1, −1, 0)/√2."""
    result = extract(INTERSECTING, "tip")
    r2 = result.chain.rows[1]
    assert r2.a == 0.0 and abs(r2.alpha) == PI / 2 and r2.d == 0.0 and r2.theta == 0.0
    base = result.chain.base
    np.testing.assert_allclose(base[:3, 3], [0, 0, 0.5], rtol=0, atol=TOL)
    np.testing.assert_allclose(base[:3, 0], np.array([1, -1, 0]) / math.sqrt(2), rtol=0, atol=TOL)
    assert "z_1 and z_2 intersect at (0, 0, 0.5)" in result.explanations[1]["a"]


def test_parallel_axes():
    """Hand derivation: three vertical axes at x = 0, 0.4, 0.7 (the third pointing down):
    a_1 = 0.4, a_2 = 0.3, α_2 = π, and the heights 0.1, 0.15 of the bodies do not appear as
    d_2, d_3 (O_i is where x_{i-1} meets z_i, so d_i = 0): they move into the tool."""
    result = extract(PARALLEL, "tip")
    assert rows_of(result.chain) == [(0.0, 0.0, 0.0, 0.0, "revolute"),
                                     (0.0, 0.4, 0.0, 0.0, "revolute"),
                                     (PI, 0.3, 0.0, 0.0, "revolute")]
    np.testing.assert_allclose(result.chain.base, np.eye(4), rtol=0, atol=TOL)
    assert "parallel axes" in result.explanations[2]["a"]


def test_coincident_axes():
    """Hand derivation: z_1 and z_2 are the same vertical line through (0.1, 0.2); a_1 = α_1 = 0,
    x_1 is free and is taken as x_2 (forced: the common normal to the skew z_3 along y), so
    θ_2 = 0; the common normal of z_2, z_3 is at height 0.4 (0.3 + 0.1), so d_2 = 0.4."""
    result = extract(COINCIDENT, "tip")
    r = result.chain.rows
    assert (r[1].alpha, r[1].a, r[1].theta) == (0.0, 0.0, 0.0)
    assert math.isclose(r[1].d, 0.4, abs_tol=TOL) and math.isclose(r[2].a, 0.25, abs_tol=TOL)
    assert "x direction free" in result.explanations[1]["a"]


def test_prismatic_joints_and_limits():
    """Hand derivation: turn about z, lift along the same line z (coincident axes), reach along
    world x at height 0.2 − 0.05 (ref: qpos = 0 is 0.05 below the default pose), meeting z there;
    joint types revolute, prismatic, prismatic; the lift's range becomes qlim."""
    result = extract(PRISMATIC, "tip")
    chain = result.chain
    assert chain.joint_types == ("revolute", "prismatic", "prismatic")
    assert result.joint_types == ("hinge", "slide", "slide")
    assert chain.rows[1].qlim == (-0.5, 0.5) and chain.rows[0].qlim is None
    r3 = chain.rows[2]
    assert r3.a == 0.0 and abs(r3.alpha) == PI / 2
    assert math.isclose(chain.rows[1].d, 0.15, abs_tol=TOL)   # O_2 at height 0.15
    assert "d_2 = q_2 + 0.15" in result.explanations[1]["d"]


def test_hinge_ref_is_in_theta():
    """Hand derivation: with ref = 0.3 on joint 2, qpos = 0 turns link 2 by −0.3 from its
    default pose, so θ_2 = q_2 − 0.3 (x_1 is fixed by z_1 × z_2); joint 3's ref moves into the
    tool (θ_3 = 0 by step 5). The other parameters are the lecture's."""
    result = extract(RRR_REF, "P")
    r = result.chain.rows
    assert [(x.alpha, x.a, x.d) for x in r] == [(0, 0, 0), (-PI / 2, 0, 0), (0, 0.4, 0)]
    assert math.isclose(r[1].theta, -0.3, abs_tol=TOL) and r[2].theta == 0.0
    assert "q2 + -0.3" in result.chain.table()


# ---------------------------------------------------------------------------------------------
# Round trip: random DH chain → MJCF (lab.mjcf) → extract → MuJoCo
# ---------------------------------------------------------------------------------------------

_SPECIAL_ANGLES = [0.0, PI / 2, -PI / 2, PI]
# Generic angles stay away from 0 and π: nearly parallel axes make the common normal
# ill-conditioned (see lab.extract's docstring).
generic_angle = st.floats(0.2, 2.9).flatmap(lambda x: st.sampled_from([x, -x]))
alpha_st = st.one_of(st.sampled_from(_SPECIAL_ANGLES), generic_angle)
length_st = st.one_of(st.just(0.0), st.floats(0.05, 0.6), st.floats(-0.6, -0.05))
theta_st = st.one_of(st.sampled_from(_SPECIAL_ANGLES), st.floats(-PI, PI))
row_st = st.builds(DHRow, alpha=alpha_st, a=length_st, d=length_st, theta=theta_st,
                   joint=st.sampled_from(["revolute", "revolute", "prismatic"]))


@st.composite
def robots_st(draw):
    rows = draw(st.lists(row_st, min_size=1, max_size=8))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    n = len(rows)
    base = testing.random_rigid(rng, scale=0.5) if draw(st.booleans()) else None
    tool = testing.random_rigid(rng, scale=0.3) if draw(st.booleans()) else None
    body_frames = list(testing.random_rigid(rng, (n,), scale=0.3)) if draw(st.booleans()) \
        else None
    convention = draw(st.sampled_from(["modified", "standard"]))
    chain = Chain(rows, convention=convention, base=base, tool=tool, tool_name="T")
    return chain, body_frames, seed


@settings(max_examples=80, deadline=None)
@given(robots_st())
def test_round_trip_random_chains(robot):
    """Oracle: MuJoCo on the MJCF that lab.mjcf.mjcf_from_chain writes for a random chain
    (1–8 joints, mixed revolute/prismatic, exact zeros, parallel, coincident and intersecting
    axes, both conventions, random base, tool and body frames that are not DH frames): fk and
    every z_i agree at 40 random q to 1e-12, or to ``result.tolerance`` when a value within
    1e-9 of a clean number was snapped (hypothesis finds θ = 1e-12). Property: the extracted
    table is a fixed point (extracting the MJCF of the extracted chain gives the same rows)."""
    chain, body_frames, seed = robot
    end = "T" if chain.tool is not None else f"B{chain.n}"
    xml = mjcf_from_chain(chain, body_frames=body_frames)
    result = extract(xml, end)
    rng = np.random.default_rng(seed)
    tol = TOL if not result.snapped else result.tolerance
    assert_matches_mujoco(result, random_q(rng, chain.n, N=40), tol=tol)
    # The original chain is a second oracle for fk (MuJoCo already agrees with it).
    Q = rng.uniform(-PI, PI, (10, chain.n))
    np.testing.assert_allclose(result.chain.fk(Q), chain.fk(Q) if chain.tool is not None
                               else chain.frames(Q)[:, -1], rtol=0, atol=tol)

    renamed = Chain(result.chain.rows, base=result.chain.base, tool=result.chain.tool,
                    tool_name="T")                   # (B1 … Bn are mjcf_from_chain's own sites)
    again = extract(mjcf_from_chain(renamed), "T")
    for r1, r2 in zip(result.chain.rows, again.chain.rows, strict=True):
        assert r1.joint == r2.joint
        assert abs(r1.a - r2.a) <= 1e-9 and abs(r1.d - r2.d) <= 1e-9
        for x1, x2 in ((r1.alpha, r2.alpha), (r1.theta, r2.theta)):
            assert abs(math.remainder(x1 - x2, 2 * PI)) <= 1e-9, (r1, r2)


def test_single_joint_and_all_prismatic():
    """Oracle: MuJoCo, for the smallest chains (one hinge, one slide, three slides): n = 1 uses
    the default x direction and the whole offset goes into base and tool."""
    rng = np.random.default_rng(7)
    for rows in ([DHRow(alpha=0.3, a=0.2, d=0.1, theta=0.4)],
                 [DHRow(a=0.1, joint="prismatic")],
                 [DHRow(joint="prismatic"), DHRow(alpha=PI / 2, joint="prismatic"),
                  DHRow(alpha=PI / 2, a=0.2, joint="prismatic")]):
        chain = Chain(rows, base=testing.random_rigid(rng), tool=testing.random_rigid(rng),
                      tool_name="T")
        result = extract(mjcf_from_chain(chain, body_frames=list(
            testing.random_rigid(rng, (len(rows),)))), "T")
        assert result.chain.rows[0] == DHRow(joint=rows[0].joint)
        assert_matches_mujoco(result, random_q(rng, len(rows)))


# ---------------------------------------------------------------------------------------------
# Real models: a gripper branch, URDF files, clean numbers
# ---------------------------------------------------------------------------------------------

# MuJoCo Menagerie's Franka Panda (franka_emika_panda/panda.xml), kinematics only: the arm's
# bodies, joints and poses as there (primitive geoms instead of meshes), the hand on link8, two
# finger slides branching off it, plus a site on each fingertip; finger 2 has ref = 0.01.
PANDA_GRIPPER = """
<mujoco model="panda_gripper">
  <default>
    <joint axis="0 0 1"/>
    <geom size="0.03"/>
    <default class="finger"><joint type="slide" axis="0 1 0" range="0 0.04"/></default>
  </default>
  <worldbody>
    <body name="link0">
      <geom size="0.05"/>
      <body name="link1" pos="0 0 0.333">
        <joint name="joint1"/><geom/>
        <body name="link2" quat="1 -1 0 0">
          <joint name="joint2" range="-1.7628 1.7628"/><geom/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <joint name="joint3"/><geom/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <joint name="joint4" range="-3.0718 -0.0698"/><geom/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <joint name="joint5"/><geom/>
                <body name="link6" quat="1 1 0 0">
                  <joint name="joint6" range="-0.0175 3.7525"/><geom/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <joint name="joint7"/><geom/>
                    <body name="link8" pos="0 0 0.107">
                      <body name="hand" quat="0.9238795 0 0 -0.3826834">
                        <geom type="box" size="0.02 0.1 0.03"/>
                        <body name="left_finger" pos="0 0 0.0584">
                          <joint name="finger_joint1" class="finger"/>
                          <geom type="box" size="0.01 0.01 0.02"/>
                          <site name="left_tip" pos="0 0.005 0.045"/>
                        </body>
                        <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                          <joint name="finger_joint2" class="finger" ref="0.01"/>
                          <geom type="box" size="0.01 0.01 0.02"/>
                          <site name="right_tip" pos="0 0.005 0.045"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

ARM = tuple(f"joint{i}" for i in range(1, 8))


def test_gripper_branch_to_the_arms_last_link():
    """Oracles: MuJoCo at 200 random q (qpos0 for the fingers): fk and every frame to 1e-12;
    Franka's published table (the same a and d that test_panda_published_table_round_trip reads
    off lab.robots.panda()); the fingers are listed as ignored, held at qpos0 (0 and ref 0.01)."""
    result = extract(PANDA_GRIPPER, "link7")
    assert result.joints == ARM and result.qpos_adr == tuple(range(7))
    assert result.ignored == ("finger_joint1", "finger_joint2")
    assert result.ignored_types == ("slide", "slide")
    rows = result.chain.rows
    assert [r.a for r in rows] == [0.0, 0.0, 0.0, 0.0825, 0.0825, 0.0, 0.088]
    assert [r.d for r in rows] == [0.0, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0]
    assert result.chain.table() == extract(mjcf_from_chain(robots.panda()), "B7").chain.table()
    assert ("ignored (off the path from the world to the end, held at qpos0): finger_joint1 "
            "(slide) = 0, finger_joint2 (slide) = 0.01") in result.format()
    assert_matches_mujoco(result, random_q(np.random.default_rng(11), 7))


@pytest.mark.parametrize("tip, finger, other, adr", [
    ("left_tip", "finger_joint1", "finger_joint2", (0, 1, 2, 3, 4, 5, 6, 7)),
    ("right_tip", "finger_joint2", "finger_joint1", (0, 1, 2, 3, 4, 5, 6, 8)),
])
def test_gripper_branch_to_a_fingertip(tip, finger, other, adr):
    """Oracle: MuJoCo at 200 random q (the other finger at its qpos0): the path to a fingertip
    site is the arm and that finger's slide (qpos addresses not contiguous for the right one);
    fk, every z_i and O_i agree to 1e-12 (the brief asks 1e-9). Property: the other finger is
    ignored, and ``qpos`` puts q where MuJoCo reads it."""
    result = extract(PANDA_GRIPPER, tip)
    assert result.joints == (*ARM, finger) and result.ignored == (other,)
    assert result.qpos_adr == adr
    assert result.chain.joint_types[-1] == "prismatic"
    assert result.chain.rows[-1].qlim == (0.0, 0.04)
    q = np.arange(1.0, 9.0) / 10
    qpos = result.qpos(q)
    assert list(qpos[list(adr)]) == list(q)
    assert qpos[result.model.jnt_qposadr[joint_ids(result.model, [other])[0]]] == \
        (0.01 if other == "finger_joint2" else 0.0)
    assert assert_matches_mujoco(result, random_q(np.random.default_rng(12), 8)) <= 1e-9


def test_gripper_branch_without_an_end_lists_the_possible_ends():
    """Property: with no end, the branching Panda is refused (ValueError; the CLI exits 2), and
    the message names the branch and every possible end: link7 (the arm up to the branch), each
    finger body and each fingertip site."""
    message = (r"model 'panda_gripper' is not a serial chain: joint 'finger_joint2' \(body "
               r"'right_finger'\) branches off body 'link7', beside joint 'finger_joint1' \(body "
               r"'left_finger'\); give the end \(--site or --body\): possible ends are up to the "
               r"branch, body 'link7'; to the end of a branch, body 'left_finger', 'right_finger'"
               r"; or a site there, 'left_tip', 'right_tip'")
    with pytest.raises(ValueError, match=message):
        extract(PANDA_GRIPPER)


def test_cli_extract_gripper_branch(tmp_path, capsys):
    """Oracle: MuJoCo's check line (exit 0) for the Panda with its gripper, to link7; the
    ignored fingers are printed; without an end, exit 2 naming the possible ends."""
    path = tmp_path / "panda_gripper.xml"
    path.write_text(PANDA_GRIPPER)
    assert main(["extract", str(path), "--body", "link7"]) == 0
    out = capsys.readouterr().out
    assert "finger_joint1 (slide) = 0, finger_joint2 (slide) = 0.01" in out
    assert out.rstrip().splitlines()[-1].startswith("OK: checked against MuJoCo at 100 random q")
    assert main(["extract", str(path)]) == 2
    err = capsys.readouterr().err
    assert "possible ends are up to the branch, body 'link7'" in err


# A 3-link arm in URDF with angles rounded the way URDF files are written (rpy = ±1.57079632679,
# 4.9e-12 rad short of π/2): j1 vertical at height 0.3, j2 0.05 along x and turned by +π/2 (z_2
# horizontal), j3 0.4 along x_2 and 0.2 along y_2 (world up), turned back (z_3 vertical); the
# tool0 link is fixed 0.25 along z_3. Before snapping, d_2 read -9.79e-13 (the brief's debris).
def arm_urdf(*, ready: bool) -> str:
    """``ready``: what MuJoCo needs to compile the file itself (an inertial on every moving link,
    primitive geometry, ``fusestatic="false"`` so that tool0 stays a body); else the file as it
    might come from ROS: a mesh that does not exist, massless links, no ``<mujoco>`` element."""
    inertial = ('<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" '
                'ixz="0" iyz="0"/></inertial>')
    if ready:
        body = inertial + ('<collision><geometry><cylinder radius="0.02" length="0.1"/>'
                           '</geometry></collision>')
    else:
        body = ('<visual><geometry><mesh filename="package://arm3/meshes/link.stl"/></geometry>'
                '</visual><collision><geometry><mesh filename="package://arm3/meshes/link.stl"/>'
                '</geometry></collision>')
    links = "\n  ".join(f'<link name="link{i}">{body}</link>' for i in (1, 2, 3))
    return f"""<?xml version="1.0"?>
<robot name="arm3">
  {'<mujoco><compiler fusestatic="false"/></mujoco>' if ready else ''}
  <link name="base_link"/>
  {links}
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="link1"/><child link="link2"/>
    <origin xyz="0.05 0 0" rpy="1.57079632679 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="j3" type="continuous"><parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0.2 0" rpy="-1.57079632679 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="tool" type="fixed"><parent link="link3"/><child link="tool0"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/></joint>
</robot>
"""


_DEBRIS = re.compile(r"\de-1\d")


def _table_part(text: str) -> str:
    """The printed table, base, tool and explanations (before the list of snapped values)."""
    return text.split("Snapped to clean numbers")[0]


@pytest.mark.parametrize("ready", [True, False], ids=["mujoco-ready", "ros-style"])
def test_urdf_file(tmp_path, ready):
    """Oracles: MuJoCo's own compilation of the MuJoCo-ready URDF file
    (``MjModel.from_xml_path``, no lab code) at 200 random q: fk, every z_i and O_i of the
    snapped table within 1e-9 (and within the reported tolerance); a hand derivation of the table:
    z_1 vertical, z_2 horizontal along −y at (0.05, 0, 0.3): a_1 = 0.05, α_1 = π/2; z_3 vertical
    through (0.45, 0, ·): their common normal runs along x at height 0.3, a_2 = 0.4, d_2 = 0,
    α_2 = −π/2, and the 0.2 moves into the tool (0.2 + 0.25 along z_3). Property: the rounded
    values are snapped (α_1, d_2, α_2) and listed, the table and matrices print without e-1x
    debris, and the residual after snapping is positive (MuJoCo's model is not exactly π/2) and
    reported."""
    (tmp_path / "ready.urdf").write_text(arm_urdf(ready=True))
    path = tmp_path / "arm3.urdf"
    path.write_text(arm_urdf(ready=ready))
    result = extract(path, "tool0")
    assert result.model_name == "arm3" and result.joints == ("j1", "j2", "j3")
    assert result.end_kind == "body"
    assert rows_of(result.chain) == [(0.0, 0.0, 0.0, 0.0, "revolute"),
                                     (PI / 2, 0.05, 0.0, 0.0, "revolute"),
                                     (-PI / 2, 0.4, 0.0, 0.0, "revolute")]
    assert result.chain.rows[0].qlim == (-2.9, 2.9)
    assert any(s.startswith("α_1 = 1.57079632679 → π/2") for s in result.snapped)
    assert any(s.startswith("α_2 = -1.57079632679 → -π/2") for s in result.snapped)
    assert any(s.startswith("d_2 = -9.79") and "→ 0 " in s for s in result.snapped)
    assert len(result.snapped) == 3
    np.testing.assert_allclose(result.chain.tool, testing.rigid(np.eye(3), [0, 0, 0.45]),
                               rtol=0, atol=1e-9)
    text = result.format()
    assert not _DEBRIS.search(_table_part(text)), _table_part(text)
    assert not _DEBRIS.search(result.chain.table())

    oracle = mujoco.MjModel.from_xml_path(str(tmp_path / "ready.urdf"))
    Q = random_q(np.random.default_rng(13), 3)
    poses, axes, anchors = mujoco_state(oracle, "tool0", Q, ("j1", "j2", "j3"))
    K, F = result.chain.fk(Q), result.chain.frames(Q)
    errors = [np.linalg.norm(K[:, :3, 3] - poses[:, :3, 3], axis=-1).max(),
              rotation_angle(K[:, :3, :3], poses[:, :3, :3]).max(),
              np.linalg.norm(F[:, 1:, :3, 2] - axes, axis=-1).max(),
              np.linalg.norm(np.cross(F[:, 1:, :3, 3] - anchors, axes), axis=-1).max()]
    assert max(errors) <= 1e-9 and max(errors) <= result.tolerance, errors
    residual = result.residual(Q)
    assert 1e-13 < residual <= result.tolerance < 1e-9
    assert math.isclose(residual, max(errors), rel_tol=1e-3, abs_tol=1e-15)


def test_urdf_fixed_links_and_bad_files(tmp_path):
    """Property: a URDF that asks MuJoCo to fuse fixed links (its default for URDF) loses the
    tool0 link (the end is then the link it was fused into); URDF text loads like a file; a
    URDF that is not XML, or that MuJoCo refuses, raises ValueError with the reason."""
    fused = arm_urdf(ready=False).replace(
        '<link name="base_link"/>', '<mujoco><compiler fusestatic="true"/></mujoco>'
        '<link name="base_link"/>')
    path = tmp_path / "fused.urdf"
    path.write_text(fused)
    with pytest.raises(ValueError, match="no site or body named 'tool0' in model 'arm3'"):
        extract(path, "tool0")
    assert extract(path).end == "link3"
    text = extract(arm_urdf(ready=False), "tool0")
    assert text.model_name == "arm3" and text.chain.table() == extract(path).chain.table()
    (tmp_path / "bad.urdf").write_text("<robot><link name='a'></robot>")
    with pytest.raises(ValueError, match="does not parse as XML"):
        extract(tmp_path / "bad.urdf")
    (tmp_path / "loop.urdf").write_text(
        "<robot name='r'><link name='a'/><joint name='j' type='revolute'><parent link='a'/>"
        "<child link='missing'/><axis xyz='0 0 1'/></joint></robot>")
    with pytest.raises(ValueError, match="does not compile in MuJoCo"):
        extract(tmp_path / "loop.urdf")
    with pytest.raises(ValueError, match="does not exist"):
        extract(tmp_path / "missing.urdf")


def test_cli_extract_urdf_prints_clean_numbers(tmp_path, capsys):
    """Oracle: MuJoCo's check line, exit 0, with the residual after snapping reported; property:
    the table, base and tool print without e-1x debris (π/2 where the file says 1.57079632679)."""
    path = tmp_path / "arm3.urdf"
    path.write_text(arm_urdf(ready=False))
    assert main(["extract", str(path), "--body", "tool0"]) == 0
    out = capsys.readouterr().out
    assert not _DEBRIS.search(_table_part(out))
    assert "π/2" in out and "1.5708" not in _table_part(out)
    last = out.rstrip().splitlines()[-1]
    assert last.startswith("OK: checked against MuJoCo at 100 random q")
    assert "max frame error after snapping 3 values" in last


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------

TREE = """
<mujoco model="tree">
  <worldbody>
    <body name="trunk">
      <joint name="waist" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="left" pos="0 0.2 0">
        <joint name="left_shoulder" axis="0 1 0"/>
        <geom size="0.02"/>
        <site name="left_hand" pos="0.3 0 0"/>
      </body>
      <body name="right" pos="0 -0.2 0">
        <joint name="right_shoulder" axis="0 1 0"/>
        <geom size="0.02"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

BALL = """
<mujoco model="ball">
  <worldbody>
    <body name="upper">
      <joint name="shoulder" type="ball"/>
      <geom size="0.02"/>
    </body>
  </worldbody>
</mujoco>
"""

# A free-floating base: the free joint is on the path to the hand.
FLOATING = """
<mujoco model="floating">
  <worldbody>
    <body name="base"><freejoint name="float"/><geom size="0.02"/>
      <body name="arm" pos="0 0 0.1"><joint name="j" axis="0 0 1"/><geom size="0.02"/>
        <site name="hand" pos="0.2 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

FREE = """
<mujoco model="free">
  <worldbody>
    <body name="arm"><joint name="j" axis="0 0 1"/><geom size="0.02"/></body>
    <body name="box" pos="1 0 0"><freejoint name="float"/><geom size="0.02"/></body>
  </worldbody>
</mujoco>
"""

NO_JOINTS = """
<mujoco model="statue">
  <worldbody><body name="stone"><geom size="0.1"/><site name="top"/></body></worldbody>
</mujoco>
"""


@pytest.mark.parametrize("xml, end, message", [
    (TREE, None, r"model 'tree' is not a serial chain: joint 'right_shoulder' \(body 'right'\) "
                 r"branches off body 'trunk', beside joint 'left_shoulder' \(body 'left'\); "
                 r"give the end \(--site or --body\): possible ends are up to the branch, body "
                 r"'trunk'; to the end of a branch, body 'left', 'right'; or a site there, "
                 r"'left_hand'$"),
    (BALL, None, r"joint 'shoulder' \(body 'upper'\) is a ball joint on the path"),
    (FLOATING, "hand", r"joint 'float' \(body 'base'\) is a free joint on the path from the "
                       r"world to site 'hand'"),
    ("<mujoco><worldbody><body></mujoco>", None, r"the MJCF text does not parse"),
    (NO_JOINTS, "top", r"no hinge or slide joints on the path from the world to site 'top'"),
    (NO_JOINTS, None, r"model 'statue' has no hinge or slide joints"),
    (SKEW, "nope", r"no site or body named 'nope' in model 'skew'; valid body names: world, l1, "
                   r"l2; valid site names: tip"),
    (SKEW, "tip", None),
])
def test_bad_input_raises_a_clear_valueerror(xml, end, message):
    """Property: each bad model raises ValueError whose message names the offending joint and
    body (or lists the valid names); the last case is the good model, for contrast."""
    if message is None:
        extract(xml, end)
        return
    with pytest.raises(ValueError, match=message):
        extract(xml, end)


UNNAMED = """
<mujoco>
  <worldbody>
    <body pos="0 0 0.1"><joint axis="0 0 1"/><geom size="0.02"/>
      <body pos="0.3 0 0"><joint type="slide" axis="0 1 0"/><geom size="0.02"/></body>
    </body>
    BRANCH
  </worldbody>
</mujoco>
"""


def test_joints_off_the_path_are_ignored():
    """Oracle: MuJoCo (qpos = qpos0 with the path's joints set to q): a tree's left arm, with the
    right shoulder ignored; a free object beside an arm, ignored; the right arm, whose qpos
    addresses (0, 2) are not contiguous."""
    left = extract(TREE, "left_hand")
    assert left.joints == ("waist", "left_shoulder") and left.ignored == ("right_shoulder",)
    assert left.qpos_adr == (0, 1)
    assert_matches_mujoco(left, random_q(np.random.default_rng(8), 2))
    right = extract(TREE, "right")
    assert right.joints == ("waist", "right_shoulder") and right.qpos_adr == (0, 2)
    assert_matches_mujoco(right, random_q(np.random.default_rng(9), 2))
    free = extract(FREE, "arm")
    assert free.ignored == ("float",) and free.ignored_types == ("free",)
    assert "ignored (off the path from the world to the end, held at qpos0): float (free) = " \
           "(1, 0, 0, 1, 0, 0, 0)" in free.format()
    assert_matches_mujoco(free, random_q(np.random.default_rng(10), 1))


def test_unnamed_joints_and_bodies():
    """Oracle: MuJoCo, on a model without names (the end defaults to the last body, called by
    its id, #2); property: a branch of unnamed bodies is reported by ids."""
    result = extract(UNNAMED.replace("BRANCH", ""))
    assert result.end == "#2" and result.joints == ("#0", "#1")
    assert_matches_mujoco(result, random_q(np.random.default_rng(4), 2))
    branch = '<body><joint axis="1 0 0"/><geom size="0.02"/></body>'
    with pytest.raises(ValueError, match=r"joint #2 \(unnamed\) \(body #3 \(unnamed\)\) "
                                         r"branches off the world.*body #2 \(unnamed\), #3"):
        extract(UNNAMED.replace("BRANCH", branch))


def test_bad_files_and_arguments(tmp_path):
    """Property: a missing file, a file that does not parse, a wrong kind and a non-string end
    raise ValueError with the reason."""
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body name='a'></worldbody></mujoco>")
    with pytest.raises(ValueError, match="does not parse as MJCF"):
        extract(bad)
    with pytest.raises(ValueError, match="does not exist"):
        extract(tmp_path / "missing.xml")
    with pytest.raises(ValueError, match="kind must be None, 'site' or 'body'"):
        extract(SKEW, "tip", kind="joint")
    with pytest.raises(ValueError, match="no body named 'tip'"):
        extract(SKEW, "tip", kind="body")
    with pytest.raises(ValueError, match="end must be a site or body name"):
        extract(SKEW, 3)


# ---------------------------------------------------------------------------------------------
# The command line
# ---------------------------------------------------------------------------------------------


def test_cli_extract_rrr(capsys, monkeypatch):
    """Oracle: the lecture's table in the printed output, and MuJoCo's check line (exit 0)."""
    monkeypatch.chdir(ROOT)
    assert main(["extract", "models/rrr.xml", "--site", "P"]) == 0
    out = capsys.readouterr().out
    assert "-π/2" in out and "0.4" in out
    assert robots.rrr().table() in out
    assert "model 'rrr'" in out and "B_0 coincides with B_1" in out
    last = out.rstrip().splitlines()[-1]
    assert last.startswith("OK: checked against MuJoCo at 100 random q")
    assert main(["extract", "models/rrr.xml", "--body", "link3"]) == 0
    assert "end body 'link3'" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["extract", "no/such/model.xml"], "does not exist"),
    (["extract", "models/rrr.xml", "--site", "nope"], "no site named 'nope'"),
    (["extract", "models/rrr.xml", "--site", "P", "--body", "link3"], "either --site or --body"),
])
def test_cli_extract_bad_input_exits_2(argv, message, capsys, monkeypatch):
    """Property: bad input → exit 2 and "error: …" on stderr."""
    monkeypatch.chdir(ROOT)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err


def test_cli_extract_bad_file_exits_2(tmp_path, capsys):
    """Property: an MJCF file that does not parse → exit 2 with MuJoCo's reason."""
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body></mujoco>")
    assert main(["extract", str(bad)]) == 2
    assert "does not parse as MJCF" in capsys.readouterr().err


# ---------------------------------------------------------------------------------------------
# Snapping: clean numbers, and only near them
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", robots.model_names())
def test_the_gallery_extracts_with_nothing_snapped(name):
    """Oracle: the gallery's models are written with clean numbers, so no table value is more
    than float noise away from its clean number: nothing listed as snapped, and the reported
    tolerance is the check's own 1e-12 (plus noise); MuJoCo's frames agree within it at random
    q. An angle read as −π is the clean π (2π away is the same angle: no "by 6.28 rad")."""
    result = extract(robots.model_file(name))
    assert result.snapped == ()
    assert TOL <= result.tolerance < 1.1e-12
    Q = random_q(np.random.default_rng(5), result.chain.n, N=40)
    assert result.residual(Q) <= result.tolerance


def test_the_scara_twist_of_pi_is_no_snap():
    """Oracle: the SCARA's third axis points down (the lecture's table: α_2 = π). atan2 reads
    it as +π or −π; either is π exactly, so the table says π, nothing is snapped and the
    tolerance stays 1e-12."""
    result = extract(robots.model_file("scara"))
    assert result.chain.rows[2].alpha == PI
    assert not any("6.28" in s for s in result.snapped)
    assert result.snap_cost < 1e-15 and result.tolerance == pytest.approx(TOL, rel=1e-3, abs=0)


#: Joints 1 and 2 vertical, 0.3 + 4e-10 apart along x; joint 3 vertical, 0.1235 − 3e-10 from
#: joint 2 along y; joint 4 vertical, 0.05 + 5e-9 from joint 3 along x.
NEAR_GRID = """
<mujoco model="near_grid">
  <worldbody>
    <body name="l1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.02"/>
      <body name="l2" pos="0.3000000004 0 0">
        <joint name="j2" type="hinge" axis="0 0 1"/>
        <geom type="sphere" size="0.02"/>
        <body name="l3" pos="0 0.1234999997 0">
          <joint name="j3" type="hinge" axis="0 0 1"/>
          <geom type="sphere" size="0.02"/>
          <body name="l4" pos="0.050000005 0 0">
            <joint name="j4" type="hinge" axis="0 0 1"/>
            <geom type="sphere" size="0.02"/>
            <site name="tip" pos="0.1 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def test_lengths_near_the_grid_are_snapped_and_the_others_kept():
    """Oracle: the module doc's clean numbers (lengths within 1e-9 s of a multiple of 0.1 mm;
    here s = 1 m) and a hand derivation: the axes are parallel, so a_1, a_2, a_3 are their
    distances, 0.3 + 4e-10 → 0.3 and 0.1235 − 3e-10 → 0.1235 (each listed with its size), while
    0.05 + 5e-9 is 5 × the window away and is kept as it is. The tolerance is the documented
    1e-12 + 2 Σ|δ length|, and MuJoCo's frames agree within it."""
    result = extract(NEAR_GRID, "tip")
    a = [r.a for r in result.chain.rows]
    assert a[1] == 0.3 and a[2] == 0.1235
    assert abs(a[3] - 0.050000005) < 1e-15
    assert len(result.snapped) == 2
    assert result.snapped[0].startswith("a_1 = 0.3000000004 → 0.3 (by 4e-10 m)")
    assert result.snapped[1].startswith("a_2 = 0.1234999997 → 0.1235 (by 3e-10 m)")
    assert result.tolerance == pytest.approx(TOL + 2 * (4e-10 + 3e-10), rel=1e-4)
    Q = random_q(np.random.default_rng(6), 4, N=40)
    assert result.residual(Q) <= result.tolerance
    assert result.residual(Q) > 1e-11          # the snaps do move the frames


def test_axes_just_apart_are_one_line_and_the_snap_is_counted():
    """Oracle: the module doc (parallel axes within 1e-9 s coincide) and MuJoCo's frames: joint
    2 3e-10 m beside joint 1's line is taken as on it (a_1 = 0, x_1 free), which moves every
    later frame by up to that distance; the snap is listed and the reported tolerance covers
    it, so MuJoCo's frames agree within the tolerance."""
    xml = NEAR_GRID.replace('pos="0.3000000004 0 0"', 'pos="0.0000000003 0 0"')
    result = extract(xml, "tip")
    assert result.chain.rows[1].a == 0.0
    assert result.snapped[0] == "z_1 ∥ z_2 at 3e-10 m → the same line (by 3e-10 m)"
    assert len(result.snapped) == 2                     # and a_2, as above
    Q = random_q(np.random.default_rng(7), 4, N=40)
    assert 3e-10 < result.residual(Q) <= result.tolerance
