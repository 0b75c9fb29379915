"""lab.lesson: the notebooks' small helpers.

Oracles: arithmetic stated in each docstring (the largest entry-wise difference; adding whole
turns of 2π changes no angle and lands in (−π, π]); the printed lines and raised errors of
check_all against hand-made errors; a stand-in slider panel whose descriptions are read back.
"""

from __future__ import annotations

import math
import sys
from types import SimpleNamespace

import numpy as np
import pytest

from lab.lesson import check_all, label_sliders, max_error, wrap_angle
from lab.locale import use


def test_max_error_is_the_largest_entrywise_difference_and_broadcasts():
    """Oracle: hand arithmetic; a batch (2, 2, 2) against one (2, 2)."""
    assert max_error([1.0, 2.0], [1.0, 2.5]) == 0.5
    batch = np.zeros((2, 2, 2))
    batch[1, 0, 1] = -3.0
    assert max_error(batch, np.eye(2)) == 3.0
    assert math.isnan(max_error([1.0, np.nan], [1.0, 1.0]))  # a check "< tol" then fails


def test_max_error_refuses_shapes_that_do_not_broadcast():
    with pytest.raises(ValueError, match=r"a has shape \(3,\) and b has shape \(2,\)"):
        max_error(np.zeros(3), np.zeros(2))
    with pytest.raises(ValueError, match="no entries"):
        max_error(np.zeros(0), np.zeros(0))


def test_wrap_angle_lands_in_one_turn_without_changing_the_angle():
    """Oracle: the angle's sine and cosine are unchanged (whole turns added) and the result is
    in (−π, π]; π stays π and −π becomes π."""
    angles = np.linspace(-20.0, 20.0, 4001)
    wrapped = wrap_angle(angles)
    assert np.all(wrapped > -math.pi) and np.all(wrapped <= math.pi)
    assert np.abs(np.sin(wrapped) - np.sin(angles)).max() < 1e-12
    assert np.abs(np.cos(wrapped) - np.cos(angles)).max() < 1e-12
    assert wrap_angle(math.pi) == math.pi and wrap_angle(-math.pi) == math.pi
    assert isinstance(wrap_angle(0.5), float) and wrap_angle(0.5) == 0.5


def test_check_all_prints_every_check_and_fails_on_the_ones_above_tol(capsys):
    """Oracle: the Korean lines the locale gives, one per check, all printed before the error
    that names exactly the failing ones (NaN fails)."""
    check_all({"첫째": 1e-16, "둘째": 0.0})
    assert capsys.readouterr().out.splitlines() == ["최대 오차 1.0e-16: 첫째",
                                                    "최대 오차 0.0e+00: 둘째"]
    with pytest.raises(AssertionError, match=r"^허용 오차 1e-12를 넘은 점검: 나쁨, 없음$"):
        check_all({"좋음": 1e-13, "나쁨": 0.5, "없음": float("nan")})
    assert len(capsys.readouterr().out.splitlines()) == 3
    with use("en"), pytest.raises(AssertionError, match="above the tolerance"):
        check_all({"x": 1.0})
    with pytest.raises(ValueError, match="empty"):
        check_all({})


def test_label_sliders_renames_what_the_student_reads_and_refuses_unknown_joints():
    """Oracle: a stand-in panel with two sliders; their descriptions read back."""
    sliders = {"hinge_x": SimpleNamespace(description="hinge_x"),
               "hinge_y": SimpleNamespace(description="hinge_y")}
    panel = SimpleNamespace(sliders=sliders)
    label_sliders(panel, {"hinge_x": "x축 힌지 q_x"})
    assert sliders["hinge_x"].description == "x축 힌지 q_x"
    assert sliders["hinge_y"].description == "hinge_y"
    with pytest.raises(ValueError, match=r"'psi'; the panel's sliders are 'hinge_x', 'hinge_y'"):
        label_sliders(panel, {"psi": "ψ"})
    with pytest.raises(ValueError, match="render_slider"):
        label_sliders(object(), {})


def test_importing_lesson_loads_no_simulator_or_plotting():
    """Oracle: sys.modules after a fresh import in a subprocess (the floors' rule)."""
    import subprocess

    code = ("import sys, lab.lesson; "
            "print(sorted(m for m in ('mujoco', 'matplotlib', 'ipywidgets') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60, check=True).stdout
    assert out.strip() == "[]"
