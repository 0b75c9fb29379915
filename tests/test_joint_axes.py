"""lab.joint_axes: the joint axes of a MuJoCo model (exercise 6's table and picture).

Oracles: an inline MJCF fixture whose axes are known by construction (a hinge about z at the
origin, a hinge about y 0.5 m along x on it, a slide along x 0.3 m further), moved by the
rotation formula at q_1 = π/2; the gallery's Stanford arm, whose joints 3, 4 and 6 share one
line at q = 0 (the exercise's text); the drawn figure's own artists (lines, texts).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from lab.joint_axes import axes_table, joint_axes, plot_joint_axes
from lab.locale import use

ARM = """
<mujoco model="two_hinges_and_a_slide">
  <worldbody>
    <body name="L1">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.02"/>
      <body name="L2" pos="0.5 0 0">
        <joint name="j2" type="hinge" axis="0 2 0"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02"/>
        <body name="L3" pos="0.3 0 0">
          <joint name="j3" type="slide" axis="1 0 0"/>
          <geom type="box" size="0.05 0.02 0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def _rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_the_axes_are_where_the_model_puts_them_and_move_with_the_joints():
    """Oracle: the fixture's construction: at q = 0 the anchors are the bodies' origins (0, 0,
    0), (0.5, 0, 0), (0.8, 0, 0) and the senses z, y (normalised from "0 2 0"), x; at
    q = (π/2, 0.4, 0.1) the second and third lines are the first ones turned by A_z(π/2) and, for
    the third, by A_y(0.4) about the second anchor; kinds R, R, P."""
    anchors, axes, kinds = joint_axes(ARM)
    assert kinds == ["R", "R", "P"]
    assert np.abs(anchors - [[0, 0, 0], [0.5, 0, 0], [0.8, 0, 0]]).max() < 1e-12
    assert np.abs(axes - np.eye(3)[[2, 1, 0]]).max() < 1e-12
    q = [np.pi / 2, 0.4, 0.1]
    anchors, axes, _ = joint_axes(ARM, q)
    A = _rot_z(np.pi / 2)
    c, s = np.cos(0.4), np.sin(0.4)
    A_y = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    assert np.abs(anchors[1] - A @ [0.5, 0, 0]).max() < 1e-12
    assert np.abs(axes[1] - A @ [0, 1, 0]).max() < 1e-12
    assert np.abs(axes[2] - A @ A_y @ [1, 0, 0]).max() < 1e-12
    assert np.abs(anchors[2] - (anchors[1] + A @ A_y @ [0.3, 0, 0])).max() < 1e-12


def test_a_bad_configuration_names_q():
    """Oracle: the lab's rule for bad input (a ValueError naming the argument, expected vs got)."""
    with pytest.raises(ValueError, match="q has 2 values; this model has 3 joints"):
        joint_axes(ARM, [0.0, 1.0])
    with pytest.raises(ValueError, match="q must be finite"):
        joint_axes(ARM, [0.0, np.nan, 0.0])


def test_the_table_has_one_row_per_joint_in_the_language_in_use():
    """Oracle: joint_axes itself (the same numbers, rounded to 5 decimals) and lab.locale: a
    title naming the joint count and kinds, a header, one row per joint; Korean by default."""
    text = axes_table("stanford", title="스탠퍼드 팔")
    lines = text.splitlines()
    assert lines[0].startswith("스탠퍼드 팔: 관절 6개 (R R P R R R)") and "xanchor" in lines[1]
    anchors, axes, kinds = joint_axes("stanford")
    for i, row in enumerate(lines[2:]):
        numbers = [float(x) for x in row.replace("[", " ").replace("]", " ").split()[2:]]
        assert row.split()[:2] == [str(i + 1), kinds[i]]
        assert np.abs(np.array(numbers) - np.r_[anchors[i], axes[i]]).max() <= 5e-6
    assert len(lines) == 8
    with use("en"):
        assert axes_table(ARM).startswith("two_hinges_and_a_slide: 3 joints (R R P)")


def test_the_picture_draws_each_axis_through_its_anchor_with_its_label_apart():
    """Oracle: the figure's own artists and joint_axes: for the Stanford arm at q = 0 (joints 3,
    4 and 6 on one line) each joint's line passes through its anchor along its sense, the
    slide's dashed and the hinges' solid, and the six labels q1 … q6 sit at distinct places."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    anchors, axes, kinds = joint_axes("stanford")
    fig = plot_joint_axes("stanford", title="스탠퍼드 팔")
    try:
        ax = fig.axes[0]
        lines = ax.get_lines()[1:]          # the first is the links' polyline
        assert len(lines) == 6
        for j, line in enumerate(lines):
            x, y, z = (np.asarray(v, dtype=float) for v in line.get_data_3d())
            ends = np.array([[x[0], y[0], z[0]], [x[-1], y[-1], z[-1]]])
            assert np.abs(ends.mean(axis=0) - anchors[j]).max() < 1e-12
            direction = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
            assert np.abs(direction - axes[j]).max() < 1e-12
            assert (line.get_linestyle() == "--") == (kinds[j] == "P")
        texts = {t.get_text(): np.array(t.get_position_3d()) for t in ax.texts}
        assert sorted(texts) == [f"q{k}" for k in range(1, 7)]
        places = list(texts.values())
        gaps = [np.linalg.norm(a - b) for i, a in enumerate(places) for b in places[i + 1:]]
        assert min(gaps) > 0.01
        assert ax.get_title() == "스탠퍼드 팔"
    finally:
        plt.close(fig)


def test_importing_it_loads_neither_mujoco_nor_matplotlib():
    """Oracle: a fresh interpreter's sys.modules (the lab's rule: import lab stays light)."""
    code = ("import sys, lab.joint_axes; "
            "print(sorted(m for m in ('mujoco', 'matplotlib') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=60).stdout.strip()
    assert out == "[]"
