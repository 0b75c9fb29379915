"""Exercise 5: the lecture's 3-DOF RRR manipulator: its DH table, its frames and a tool point.

Answer key: ``models/rrr.xml`` (l = 0.4 m, l3 = 0.3 m), and for other lengths a model generated
from :func:`lab.robots.rrr` by :func:`lab.mjcf.mjcf_from_chain`; sites B0 … B3 are the DH
frames and site P the tool point at ³r_3P = (l3, 0, 0). The DH table is checked against the
lecture's (mathematics: [[0, 0, 0, 0], [−π/2, 0, 0, 0], [0, l, 0, 0]]) and, as a chain, against
the model's frames.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.dh import Chain, DHRow
from lab.grading.checks.answers import (
    TOL,
    TOL_TEXT,
    call_text,
    check_value,
    error,
    rng,
    rrr_poses,
)
from lab.grading.diagnose import diagnose
from lab.locale import say
from lab.robots import RRR_L, RRR_L3, RRR_Q

pytestmark = pytest.mark.exercise(5)

H = math.pi / 2
FRAMES = ("B0", "B1", "B2", "B3")
SPECIAL_Q = [(0.0, 0.0, 0.0), (H, 0.0, 0.0), (0.0, H, 0.0), (0.0, 0.0, H), (-H, -H, -H), RRR_Q]


def _lecture_table(l: float) -> np.ndarray:
    return np.array([[0.0, 0.0, 0.0, 0.0], [-H, 0.0, 0.0, 0.0], [0.0, l, 0.0, 0.0]])


def _random_q(name: str, count: int, bound: float = math.pi) -> np.ndarray:
    return rng(name).uniform(-bound, bound, (count, 3))


@pytest.mark.title(ko="rrr_dh_table(l)이 강의의 DH 표이고 모델의 좌표계를 준다")
@pytest.mark.points(2)
def test_rrr_dh_table(student, cases):
    """rrr_dh_table(l) is the lecture's table and gives the model's frames.

    Rows (α_{i-1}, a_{i-1}, d_i, θ_i offset) for l = 0.4, 0.7 and 1.25; as a modified DH chain
    the table must give the MuJoCo model's frames B0 … B3 (at 2 random q per l): 9 cases.
    """
    q = _random_q("rrr_dh_table", 2)
    for l in (RRR_L, 0.7, 1.25):
        got = np.asarray(student.call("rrr_dh_table", l), dtype=float)
        table = _lecture_table(l)
        check_value(cases, "rrr_dh_table", (l,), got, table)
        usable = got.shape == (3, 4) and bool(np.all(np.isfinite(got)))
        chain = (Chain([DHRow(alpha=al, a=a, d=d, theta=th) for al, a, d, th in got])
                 if usable else None)
        expected = rrr_poses(q, l)[:, :4]
        for qk, want in zip(q, expected, strict=True):
            text = say("checks.ex5.table_as_chain", q=_triple(qk), l=f"{l:g}")
            # the answer of these cases is the table (its frames follow from it): a table
            # hard-coded for one l earns nothing here either
            if chain is None:
                cases.check(False, input=text, expected=want, got=got, func="rrr_dh_table",
                            key=table, tol=TOL,
                            note=say("checks.ex5.not_a_table"))
                continue
            frames = chain.frames(qk)
            bad = _first_bad(frames, want)
            cases.check(bad is None, input=text, expected=want, got=frames, frame=bad,
                        func="rrr_dh_table", key=table, tol=TOL,
                        note=None if bad is None else say("checks.ex5.table_frames",
                                                          frame=bad, tol=TOL_TEXT))


def _triple(q) -> str:
    return "(" + ", ".join(f"{float(v):.6g}" for v in q) + ")"


def _first_bad(frames, expected) -> str | None:
    """The first frame B_k (in chain order) that differs beyond the tolerance, or None."""
    frames = np.asarray(frames, dtype=float)
    if frames.shape != np.shape(expected):
        return None
    for name, got, want in zip(FRAMES, frames, expected, strict=True):
        if error(got, want) > TOL:
            return name
    return None


def _check_frames(student, cases, q, l: float) -> None:
    expected = rrr_poses(q, l)[:, :4]
    for qk, want in zip(q, expected, strict=True):
        args = (np.asarray(qk, dtype=float), l)
        got = np.asarray(student.call("rrr_frames", *args), dtype=float)
        bad = _first_bad(got, want)
        k = None if bad is None else FRAMES.index(bad)
        check_value(cases, "rrr_frames", args, got, want, frame=bad,
                    note=None if bad is None else say("checks.ex5.frames_before", frame=bad,
                                                      k=k),
                    shown=None if bad is None else (want[k], got[k]))


def _check_tool(student, cases, q, l: float, l3: float) -> None:
    expected = rrr_poses(q, l, l3)[:, 4, :3, 3]
    for qk, want in zip(q, expected, strict=True):
        args = (np.asarray(qk, dtype=float), l, l3)
        check_value(cases, "rrr_tool_point", args, student.call("rrr_tool_point", *args), want)


@pytest.mark.title(ko="rrr_frames(q, l)이 MuJoCo RRR의 site B0 … B3과 일치한다")
@pytest.mark.points(4)
def test_rrr_frames(student, cases):
    """rrr_frames(q, l) equals the sites B0 … B3 of the MuJoCo RRR.

    ⁰D_0 … ⁰D_3 at 12 configurations of models/rrr.xml (zeros, quarter turns, the lecture's q,
    random) and 4 of a generated model with l = 0.7; a failed case names the first frame that
    differs.
    """
    _check_frames(student, cases, np.concatenate([SPECIAL_Q, _random_q("rrr_frames", 6)]), RRR_L)
    _check_frames(student, cases, _random_q("rrr_frames/l", 4), 0.7)


@pytest.mark.title(ko="rrr_tool_point(q, l, l3)가 MuJoCo RRR의 site P와 일치한다")
@pytest.mark.points(3)
def test_rrr_tool_point(student, cases):
    """rrr_tool_point(q, l, l3) equals the MuJoCo RRR's site P.

    P sits at ³r_3P = (l3, 0, 0): 10 configurations of models/rrr.xml and 4 of a generated
    model with l = 0.7, l3 = 0.25.
    """
    _check_tool(student, cases, np.concatenate([SPECIAL_Q, _random_q("rrr_tool_point", 4)]),
                RRR_L, RRR_L3)
    _check_tool(student, cases, _random_q("rrr_tool_point/l", 4), 0.7, 0.25)


@pytest.mark.title(ko="RRR, 추가 입력")
@pytest.mark.hidden
@pytest.mark.points(2)
def test_rrr_hidden(student, cases):
    """The RRR, more inputs.

    Frames and tool point of a longer RRR (l = 1.3, l3 = 0.5) at angles beyond ±2π, and the
    tool point's consistency with the student's own last frame, ⁰r_0P = ⁰D_3 (l3, 0, 0, 1),
    which counts only with the right point.
    """
    q = _random_q("rrr_hidden", 4, 3 * math.pi)
    _check_frames(student, cases, q, 1.3)
    _check_tool(student, cases, q, 1.3, 0.5)
    # the consistency counts only together with the right point (zeros are consistent too)
    for qk, key in zip(q[:2], rrr_poses(q[:2], 1.3, 0.5)[:, 4, :3, 3], strict=True):
        frames = np.asarray(student.call("rrr_frames", qk, 1.3), dtype=float)
        point = np.asarray(student.call("rrr_tool_point", qk, 1.3, 0.5), dtype=float)
        text = say("checks.versus", a=call_text("rrr_tool_point", qk, 1.3, 0.5),
                   b=say("checks.ex5.your_D3"))
        if frames.shape != (4, 4, 4):
            cases.check(False, input=text, got=frames, func="rrr_tool_point", key=key, tol=TOL,
                        note=say("checks.ex5.frames_shape", shape=frames.shape))
            continue
        want = frames[3, :3, 3] + frames[3, :3, :3] @ np.array([0.5, 0.0, 0.0])
        holds = error(point, want) <= TOL
        value = error(point, key) <= TOL
        note = None
        if not holds:
            note = say("checks.ex5.tool_rule", tol=TOL_TEXT)
        elif not value:
            note = say("checks.ex5.tool_only")
        cases.check(holds and value, input=text, expected=want, got=point, note=note,
                    func="rrr_tool_point", key=key, tol=TOL,
                    mistake=None if holds else diagnose("rrr_tool_point", (qk, 1.3, 0.5), point,
                                                        want))
