"""lab.assignment: a DH table is judged by its frames against MuJoCo, not by an answer key.

Oracles:

- MuJoCo: the models' joint axes (``data.xanchor``/``data.xaxis``) and link poses at q = 0 and at
  random configurations;
- the lab's own tables: :func:`lab.extract.chain_from_model` (extracted from the model) and the
  gallery's textbook tables (:mod:`lab.robots`, converted with ``to_modified``);
- the lecture's formulas: tables that describe the same frames by the modified link transform's
  symmetries (z_i flipped: d_i, θ_i negated; x_i flipped: θ_i + π, then a_i, α_i negated and
  θ_{i+1} + π; any row 1, since B_0 is any frame fixed to the base);
- each wrong table is a correct one with one mistake made by hand, and its diagnosis named (in
  English and in Korean, with the same mistake name, frame and corrected row).

The reasons are read in English (the module's fixture pins ``$LAB_LANG=en``); the Korean tests
switch with ``lab.locale.use("ko")``.
"""

from __future__ import annotations

import dataclasses
import math
import re

import mujoco
import numpy as np
import pytest

from lab import robots
from lab.assignment import Verdict, check_table, grade_table, model_joints
from lab.extract import chain_from_model
from lab.locale import use

H = math.pi / 2


@pytest.fixture(autouse=True)
def _english(monkeypatch):
    """The reasons these tests read are the English ones (Korean is the default)."""
    monkeypatch.setenv("LAB_LANG", "en")


ROBOTS = {"scara": robots.scara, "stanford": robots.stanford_arm, "puma560": robots.puma560}


def _rows(chain) -> np.ndarray:
    return np.array([(r.alpha, r.a, r.d, r.theta) for r in chain.rows])


def _extracted(name):
    return _rows(chain_from_model(robots.model_file(name)))


def _textbook(name):
    return _rows(ROBOTS[name]().to_modified())


def _flip_every_z(t):
    """B_i → B_i Rot_x(π) for every i: Rot_x(π) ⁱ⁻¹D_i Rot_x(π) = the row with −d_i, −θ_i."""
    t = t.copy()
    t[:, 2] *= -1
    t[:, 3] *= -1
    return t


def _flip_x(t, i):
    """B_i → B_i Rot_z(π) (x_i, y_i flipped): θ_i + π; row i+1: −α_i, −a_i, θ_{i+1} + π."""
    t = np.array(t, dtype=float)
    t[i, 3] += math.pi
    t[i + 1, 0] *= -1
    t[i + 1, 1] *= -1
    t[i + 1, 3] += math.pi
    return t


def _set(t, i, col, value):
    t = np.array(t, dtype=float)
    t[i, col] = value
    return t


def _swap(t, i):
    t = t.copy()
    t[i, 1], t[i, 2] = t[i, 2], t[i, 1]
    return t


# ------------------------------------------------------------------------------------ accepted
def _valid_tables(name):
    ex, tb = _extracted(name), _textbook(name)
    n = len(ex)
    yield "extracted", ex
    yield "textbook", tb
    yield "every z flipped", _flip_every_z(ex)
    yield "textbook, every z flipped", _flip_every_z(tb)
    for i in range(1, n - 1):
        yield f"x_{i + 1} flipped (θ + π)", _flip_x(ex, i)
    yield "another row 1 (B_0 elsewhere on the base)", _set(_set(ex, 0, 0, 0.3), 0, 2, -0.2)


@pytest.mark.parametrize("name", ROBOTS)
def test_every_valid_table_is_accepted(name):
    """Oracle: lab.extract's and the textbook's tables, and the lecture's symmetries of them,
    describe frames on MuJoCo's joint axes: each is accepted, at q = 0 and 4 random q."""
    tables = list(_valid_tables(name))
    assert len(tables) >= 5
    for label, table in tables:
        verdict = check_table(name, table)
        assert verdict.ok, f"{name}, {label}: frame {verdict.frame}: {verdict.reason}"
        assert verdict.frame is None and verdict.mistake is None and verdict.reason == ""
        assert len(verdict.errors) == len(table)
        for e in verdict.errors:
            assert max(e["position"], e["direction"], e["rigidity"]) <= 1e-9


def test_a_flipped_axis_is_accepted_with_its_joint_variable_negated():
    """Oracle: the lecture's link matrix: z_3 and z_4 of the SCARA pointing up (α_2 = 0 instead
    of π) describe the same robot with q_3, q_4 counted the other way; the verdict says which
    axes it took as flipped (relative to z_1)."""
    table = _set(_extracted("scara"), 2, 0, 0.0)
    verdict = check_table("scara", table)
    assert verdict.ok
    flipped = [e["flipped"] for e in verdict.errors]
    assert flipped[2] != flipped[0] and flipped[3] != flipped[0]


# ------------------------------------------------------------------------------------ rejected
def _wrong_tables(name):
    """(label, table, the mistake's name, the first wrong frame, words of the reason)."""
    ex, tb = _extracted(name), _textbook(name)
    if name == "scara":
        return [
            ("a_1 as d_2", _swap(ex, 1), "swapped_a_d", 2, "a and d swapped in row 2"),
            ("Spong's rows", _rows(robots.scara()), "standard_dh", 2, "standard-DH row"),
            ("a_2 = 0.3", _set(ex, 2, 1, 0.3), "a_off", 3, "0.275 m"),
            ("a_2 = −0.275", _set(ex, 2, 1, -0.275), "a_sign", 3, "a_2 has the wrong sign"),
            ("θ_2 = π/2", _set(ex, 1, 3, H), "theta_offset", 3, "x_2 is not along the common"),
            ("α_2 = π/2", _set(ex, 2, 0, H), "not_parallel", 3, "90°"),
        ]
    if name == "stanford":
        return [
            ("a_1 as d_2", _swap(ex, 1), "swapped_a_d", 2, "a and d swapped in row 2"),
            ("Spong's rows", _rows(robots.stanford_arm()), "standard_dh", 3, "standard-DH"),
            # z_4 is coaxial with z_3, so x_3's error first shows at z_5 (θ_4 can undo it)
            ("θ_3 = 0 (Corke's −π/2 missing)", _set(tb, 2, 3, 0.0), "theta_offset", 5,
             "x_4 is not along the common normal of z_4 and z_5"),
            ("θ_4 = 0", _set(ex, 3, 3, 0.0), "theta_offset", 5, "θ_4 needs +π/2"),
            ("d_2 = 0.2", _set(ex, 1, 2, 0.2), "d_off", 3, "d_2 is off by -0.046 m"),
            ("α_3 = π/2", _set(ex, 3, 0, H), "not_parallel", 4, "not parallel"),
            ("a_2 = 0.1", _set(ex, 2, 1, 0.1), "a_off", 3, "a_2 is off"),
        ]
    return [
        ("α_3 = +π/2", _set(ex, 3, 0, H), "alpha_sign", 5, "α_3 has the wrong sign"),
        ("a_3, d_4 swapped", _swap(ex, 3), "swapped_a_d", 4, "a and d swapped in row 4"),
        ("Spong's rows", _rows(robots.puma560().to_standard()), "standard_dh", 2, "standard-DH"),
        ("a_2 = 0.4", _set(ex, 2, 1, 0.4), "a_off", 3, "0.4318 m"),
        ("d_4 = 0.4", _set(ex, 3, 2, 0.4), "d_off", 5, "d_4 is off by 0.03307 m"),
        ("θ_3 = π/2", _set(ex, 2, 3, H), "theta_offset", 4, "x_3 is not along the common normal"),
        ("α_2 = −π/2", _set(ex, 2, 0, -H), "not_parallel", 3, "not parallel"),
        ("a_3 = −0.02032", _set(ex, 3, 1, -0.02032), "a_sign", 4, "a_3 has the wrong sign"),
    ]


@pytest.mark.parametrize("name", ROBOTS)
def test_each_single_mistake_is_rejected_at_its_frame_and_named(name):
    """Oracle: each table is a correct one with one mistake made by hand; MuJoCo's axes reject
    it at the frame the mistake moves, and the diagnosis names that mistake (≥ 6 kinds)."""
    wrong = _wrong_tables(name)
    assert len({w[2] for w in wrong}) >= 6
    for label, table, mistake, frame, words in wrong:
        verdict = check_table(name, table)
        assert not verdict.ok, f"{name}, {label}: accepted"
        assert (verdict.mistake, verdict.frame) == (mistake, frame), \
            f"{name}, {label}: {verdict.mistake} at {verdict.frame}: {verdict.reason}"
        assert words in verdict.reason, f"{name}, {label}: {verdict.reason}"
        e = verdict.errors[frame - 1]
        assert max(e["position"], e["direction"], e["rigidity"]) > 1e-3
        if verdict.expected_row is not None:
            # the corrected row, put back into the table, makes it right (the same rule)
            r, row = verdict.expected_row
            assert check_table(name, _set_row(table, r - 1, row)).ok, f"{name}, {label}"


#: Each mistake's words in the Korean reason (the lecture's terms).
KOREAN = {"swapped_a_d": "a와 d가 바뀌었습니다", "standard_dh": "표준 DH의 행",
          "a_off": "값이 틀렸습니다", "a_sign": "부호가 틀렸습니다",
          "theta_offset": "공통 수선과 다릅니다", "not_parallel": "평행하지 않고",
          "alpha_sign": "부호가 틀렸습니다", "d_off": "어긋났습니다"}
_NUMBER = re.compile(r"-?\d+\.\d+ m|\d+°|[α-ωa-z]_\d")


@pytest.mark.parametrize("name", ROBOTS)
def test_each_single_mistake_is_named_alike_in_korean(name):
    """Oracle: the same hand-made mistakes as above: in Korean the verdict is the same (the
    mistake's name, the frame, the corrected row, the errors), and the reason says it in the
    lecture's Korean terms, with the same symbols and numbers as the English one (z_2, 0.275 m,
    90°) and no English sentence."""
    for label, table, mistake, _frame, words in _wrong_tables(name):
        english = check_table(name, table)
        with use("ko"):
            korean = check_table(name, table)
        assert (korean.ok, korean.frame, korean.mistake, korean.expected_row, korean.errors) == \
            (english.ok, english.frame, english.mistake, english.expected_row, english.errors)
        assert KOREAN[mistake] in korean.reason, f"{name}, {label}: {korean.reason}"
        for token in _NUMBER.findall(words):
            assert token in korean.reason, f"{name}, {label}: {token!r} not in {korean.reason}"
        assert not re.search(r"\b(the|is|not|of|and|in|row)\b", korean.reason), korean.reason


class _Cases:
    """The plugin's ``cases`` fixture, recording what grade_table checks."""

    def __init__(self):
        self.records = []

    def check(self, ok, **fields):
        self.records.append((ok, fields))


class _Student:
    def __init__(self, table):
        self.table = table

    def call(self, func):
        return self.table


@pytest.mark.parametrize("lang", ["ko", "en"])
def test_grade_table_feedback_is_in_the_language_in_use(lang):
    """Oracle: the rule (frames B_2 … B_n, a frame passes when it and the ones before are
    right) and the hand-made mistake (SCARA, a_1 written as d_2: B_2 is the first wrong frame):
    the inputs, the mistake and the notes are in the language in use, and the mistake names
    the swap."""
    table = _swap(_extracted("scara"), 1)
    cases = _Cases()
    with use(lang):
        verdict = grade_table(_Student(table), cases, "scara_dh_table", "scara")
    assert verdict.mistake == "swapped_a_d" and verdict.frame == 2
    assert [ok for ok, _ in cases.records] == [False, False, False]
    first, after = cases.records[0][1], cases.records[1][1]
    words = {"ko": ("관절 2의 축 위의 좌표계 B_2", "2행에서 a와 d가 바뀌었습니다",
                    "처음으로 틀린 좌표계는 B_2입니다", "처음으로 틀린 좌표계 B_2보다 뒤에"),
             "en": ("frame B_2 on joint 2's axis", "a and d swapped in row 2",
                    "B_2 is the first wrong frame", "comes after the first wrong frame, B_2")}
    inp, mistake, note, later = words[lang]
    assert inp in first["input"] and mistake in first["mistake"] and note in first["note"]
    assert first["mistake"].endswith(".") and later in after["note"]
    assert "(0, 0, 0.325, 0)" in first["note"]        # the row to fix as received, both languages
    assert "(0, 0.325, 0, 0)" not in first["note"]    # never the corrected one


def _texts(fields) -> str:
    """Everything a case record would show a student: its texts and arrays, as text."""
    return " ".join(str(v) for k, v in fields.items() if k != "key")


@pytest.mark.parametrize("name", ROBOTS)
def test_official_feedback_names_the_frame_and_the_mistake_but_no_correct_row(name):
    """Oracle: check_table's corrected row (test_each_single_mistake_is_rejected_at_its_frame
    shows it makes the table right): for every hand-made mistake, grade_table's cases (the
    official feedback) name the first wrong frame and the diagnosed mistake, hold the
    student's row, and neither the corrected row (as the feedback writes rows, or as numbers)
    nor an ``expected`` value, in both languages."""
    from lab.assignment import _row_text

    for label, table, mistake, frame, _words in _wrong_tables(name):
        for lang in ("ko", "en"):
            cases = _Cases()
            with use(lang):
                verdict = grade_table(_Student(table), cases, f"{name}_dh_table", name)
            assert (verdict.mistake, verdict.frame) == (mistake, frame), label
            records = [fields for _, fields in cases.records]
            assert all(fields.get("expected") is None for fields in records), label
            shown = " ".join(_texts(fields) for fields in records)
            assert f"B_{frame}" in shown and verdict.reason in shown, label
            if verdict.expected_row is not None:
                r, row = verdict.expected_row
                assert _row_text(row) not in shown, (label, lang, shown)
                assert _row_text(np.asarray(table)[r - 1]) in shown, (label, lang)


def _set_row(t, i, row):
    t = np.array(t, dtype=float)
    t[i] = row
    return t


def test_the_corrections_are_the_lecture_values():
    """Oracle: the lecture's definitions: a_2 is the distance of z_2 and z_3 (the PUMA's 0.4318 m),
    d_4 the offset along z_4 (0.43307 m)."""
    ex = _extracted("puma560")
    assert check_table("puma560", _set(ex, 2, 1, 0.4)).expected_row[1][1] == pytest.approx(0.4318)
    assert check_table("puma560", _set(ex, 3, 2, 0.4)).expected_row[1][2] == \
        pytest.approx(0.43307)


# ------------------------------------------------------------------------------ against MuJoCo
@pytest.mark.parametrize("name", ROBOTS)
def test_the_extracted_frames_lie_on_mujocos_axes_at_random_configurations(name):
    """Oracle: MuJoCo: the premise of the rule. The extracted chain (with its base) puts z_i on
    joint i's axis (xanchor/xaxis) and moves B_i rigidly with link i, to 1e-9, at 20 random q."""
    m = mujoco.MjModel.from_xml_path(str(robots.model_file(name)))
    ids, _ = model_joints(m)
    chain = chain_from_model(m)
    data = mujoco.MjData(m)
    rng = np.random.default_rng(7)
    lo, hi = m.jnt_range[ids].T
    unlimited = ~m.jnt_limited[ids].astype(bool)
    lo, hi = np.where(unlimited, -math.pi, lo), np.where(unlimited, math.pi, hi)
    first = None
    for q in rng.uniform(lo, hi, (20, len(ids))):
        data.qpos[:] = q
        mujoco.mj_kinematics(m, data)
        frames = chain.frames(q)[1:]
        for k, j in enumerate(ids):
            z, p = frames[k, :3, 2], frames[k, :3, 3]
            axis, anchor = data.xaxis[j], data.xanchor[j]
            assert np.linalg.norm(np.cross(z, axis)) < 1e-9 and z @ axis > 0
            off = (p - anchor) - ((p - anchor) @ axis) * axis
            assert np.linalg.norm(off) < 1e-9
        body = np.zeros((len(ids), 4, 4))
        body[:, :3, :3] = data.xmat[m.jnt_bodyid[ids]].reshape(-1, 3, 3)
        body[:, :3, 3] = data.xpos[m.jnt_bodyid[ids]]
        body[:, 3, 3] = 1
        X = np.linalg.inv(body) @ frames
        first = X if first is None else first
        assert np.max(np.abs(X - first)) < 1e-9
    verdict = check_table(name, _rows(chain), configurations=rng.uniform(lo, hi, (20, len(ids))))
    assert verdict.ok
    assert max(max(e["position"], e["direction"], e["rigidity"]) for e in verdict.errors) < 1e-9


def test_a_mistake_shows_at_random_configurations_too():
    """Oracle: MuJoCo: the PUMA's d_4 = 0.4 is rejected at the configurations given, whichever
    they are, with its position error at B_5 larger than 1e-3 m."""
    table = _set(_extracted("puma560"), 3, 2, 0.4)
    q = np.random.default_rng(3).uniform(-math.pi, math.pi, (6, 6))
    verdict = check_table("puma560", table, configurations=q)
    assert not verdict.ok and verdict.frame == 5
    assert verdict.errors[4]["position"] > 1e-3


def test_the_model_can_be_a_path_a_name_or_an_mjmodel():
    """Oracle: the same model three ways gives the same verdict."""
    path = robots.model_file("stanford")
    m = mujoco.MjModel.from_xml_path(str(path))
    table = _extracted("stanford")
    for model in ("stanford", "stanford_arm", str(path), path, m):
        assert check_table(model, table).ok
    wrong = _set(table, 3, 0, H)
    assert check_table(m, wrong, "RRPRRR").frame == check_table("stanford", wrong).frame == 4


def test_verdict_is_a_frozen_dataclass():
    """Oracle: the API: Verdict(ok, frame, reason, mistake, errors), immutable."""
    verdict = check_table("scara", _extracted("scara"))
    assert isinstance(verdict, Verdict) and dataclasses.is_dataclass(verdict)
    with pytest.raises(dataclasses.FrozenInstanceError):
        verdict.ok = False


# ---------------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(("rows", "words"), [
    ([[0, 0, 0, 0]] * 3, ["expected 4 rows", "got 3"]),
    ([[0, 0, 0]] * 4, ["row 1", "4 numbers", "got 3"]),
    ([[0, 0, 0, "x"]] * 4, ["row 1, entry 4", "number", "'x'"]),
    ([[0, 0, 0, math.nan]] * 4, ["finite"]),
    ([[0, 0, 0, True]] * 4, ["number"]),
    (5, ["sequence of 4 rows"]),
    ([1, 2, 3, 4], ["row 1 must be 4 numbers"]),
])
def test_bad_tables_raise_valueerror_naming_what_was_expected(rows, words):
    """Oracle: the API: ValueError saying what was expected and what came (in English here;
    in Korean below)."""
    with pytest.raises(ValueError) as info:
        check_table("scara", rows)
    for word in words:
        assert word in str(info.value)


@pytest.mark.parametrize(("rows", "words"), [
    ([[0, 0, 0, 0]] * 3, ["행 4개", "3개"]),
    ([[0, 0, 0]] * 4, ["1행", "숫자 4개", "3"]),
    ([[0, 0, 0, "x"]] * 4, ["1행 4번째 값", "숫자", "'x'"]),
    ([[0, 0, 0, math.nan]] * 4, ["유한"]),
    (5, ["행 4개의 시퀀스", "int"]),
])
def test_bad_tables_say_so_in_korean(rows, words):
    """Oracle: the API, in Korean (the default language): the same ValueError, what was
    expected and what came, in Korean."""
    with use("ko"), pytest.raises(ValueError) as info:
        check_table("scara", rows)
    for word in words:
        assert word in str(info.value), str(info.value)


def test_bad_joint_types_models_and_configurations_raise_valueerror():
    """Oracle: the API and the model (SCARA: RRPR)."""
    table = _extracted("scara")
    with pytest.raises(ValueError, match="RRRR do not match the model's joints RRPR"):
        check_table("scara", table, "RRRR")
    with pytest.raises(ValueError, match="3 entries"):
        check_table("scara", table, "RRP")
    with pytest.raises(ValueError, match="'X'"):
        check_table("scara", table, "RRXR")
    with pytest.raises(ValueError, match="no model 'nope'"):
        check_table("nope", table)
    with pytest.raises(ValueError, match="shape"):
        check_table("scara", table, configurations=np.zeros((2, 3)))
    assert check_table("scara", table, ["revolute", "revolute", "prismatic", "revolute"]).ok


def test_importing_the_module_loads_no_mujoco():
    """Property: lab.assignment is on floor 4: it loads MuJoCo only when a table is checked."""
    import subprocess
    import sys

    code = "import sys, lab.assignment; print('mujoco' in sys.modules)"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "False"
