"""lab.grading.diagnose in both languages, and its Cardan handlers.

Oracles:

- the wrong corpus ``wrong/``: each file is the reference ``solutions/solution.py`` with one
  function replaced by a known mistake; its function, run here on inputs where the mistake shows,
  must be diagnosed in Korean and in English, each naming that mistake in its language's words
  (the lecture's terms in Korean: 전치, 역순, 도, 표준 DH, 짐벌 잠김, …); the frame-assignment
  files are judged by lab.assignment against MuJoCo's joint axes, whose verdict (the mistake's
  name, the frame, the corrected row) must not depend on the language;
- each Cardan mistake model, built here from its definition (the angles in degrees, of Rᵀ, in the
  reverse order, Z-X-Z's angles; the rates for ω in I, reversed, Euler's formulas), must be
  named, and the right answer must not be;
- the Korean findings are Korean sentences: no English sentence words (the, your, is, …) in them.

Every test pins its language (``lab.locale.use``), so none depends on ``$LAB_LANG``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from lab.assignment import check_table
from lab.dh import modified_dh_transform
from lab.grading.diagnose import diagnose
from lab.locale import use
from lab.robots import rrr
from lab.rotations import (
    cardan_xyz_rates,
    euler_zxz_rates,
    matrix_from_cardan_xyz,
    matrix_from_euler_zxz,
    omega_from_cardan_xyz_rates,
    rot_x,
    rot_y,
    rot_z,
)
from lab.transforms import homogeneous

HERE = Path(__file__).resolve().parent
SOLUTION = HERE / "solutions" / "solution.py"
WRONG_DIR = HERE / "wrong"

A, B, C = 0.7, 1.1, -0.4          # generic angles: no mistake model coincides with another
Q = np.array([A, B, C])
OMEGA = np.array([0.3, -0.5, 0.2])
L, L3 = 0.4, 0.3
LANGS = ("ko", "en")
#: English words that a Korean sentence never contains (code names and symbols aside).
_ENGLISH = re.compile(r"\b(the|your|you|is|are|not|of|and|with|must|should)\b")


def _submission(name: str) -> dict:
    """The namespace of the reference with wrong/<name>.py appended (numpy only, trusted)."""
    source = SOLUTION.read_text(encoding="utf-8") + "\n\n" + \
        (WRONG_DIR / f"{name}.py").read_text(encoding="utf-8")
    namespace: dict = {"__name__": f"wrong_{name}"}
    exec(compile(source, f"wrong/{name}.py", "exec"), namespace)
    return namespace


_R = matrix_from_euler_zxz(A, B, C)
_R_CARDAN = matrix_from_cardan_xyz(A, B, C)
_D = homogeneous(_R, [0.1, -0.2, 0.3])

#: wrong/<name>.py -> (its function, the arguments, the value the check compares with,
#: {language: words the finding must contain}). The arguments are inputs where the mistake
#: shows; the expected value is the lecture's (from lab), as the check's answer key gives it.
CORPUS = {
    "transposed_rot_z": ("rot_z", (A,), rot_z(A),
                         {"en": ["transpose", "−sin γ in row 1, column 2"],
                          "ko": ["전치", "1행 2열이 −sin γ"]}),
    "degrees": ("rot_y", (A,), rot_y(A), {"en": ["degrees", "np.radians"],
                                           "ko": ["도(degree)", "np.radians"]}),
    "non_orthonormal": ("rot_x", (A,), rot_x(A), {"en": ["orthonormal", "row 2, column 3"],
                                                   "ko": ["정규직교", "2행 3열"]}),
    "is_rotation_no_det": ("is_rotation_matrix", (np.diag([1.0, 1.0, -1.0]),), False,
                           {"en": ["det R = −1", "reflection"], "ko": ["det R = −1", "반사"]}),
    "reversed_euler": ("matrix_from_euler_zxz", (A, B, C), _R,
                       {"en": ["reverse order", "A_z(φ) A_x(ϑ) A_z(ψ)"],
                        "ko": ["역순", "A_z(φ) A_x(ϑ) A_z(ψ)"]}),
    "zyz_sequence": ("matrix_from_euler_zxz", (A, B, C), _R,
                     {"en": ["Z-Y-Z", "sequence"], "ko": ["Z-Y-Z 순서", "Z-X-Z 순서"]}),
    "transposed_euler": ("matrix_from_euler_zxz", (A, B, C), _R,
                         {"en": ["transpose", "errata.md#e3"], "ko": ["전치", "errata.md#e3"]}),
    "cardan_reversed": ("matrix_from_cardan_xyz", (A, B, C), _R_CARDAN,
                        {"en": ["reverse order"], "ko": ["역순", "A_z(γ) A_y(β) A_x(α)"]}),
    "theta_negative": ("euler_zxz_from_matrix", (_R,), _R,
                       {"en": ["outside [0, π]"], "ko": ["[0, π] 밖", "sin ϑ ≥ 0"]}),
    "no_singular_branch": ("euler_zxz_from_matrix", (matrix_from_euler_zxz(0.7, 0.0, 0.4),),
                           matrix_from_euler_zxz(0.7, 0.0, 0.4),
                           {"en": ["singular", "gimbal lock", "φ = 0"],
                            "ko": ["특이점", "짐벌 잠김", "φ = 0"]}),
    "rates_reversed": ("euler_zxz_rates", (Q, OMEGA), euler_zxz_rates(Q, OMEGA),
                       {"en": ["reverse order", "errata.md#e4"], "ko": ["역순", "errata.md#e4"]}),
    "rates_world_omega": ("euler_zxz_rates", (Q, OMEGA), euler_zxz_rates(Q, OMEGA),
                          {"en": ["inertial frame I", "body frame K"],
                           "ko": ["관성 좌표계 I", "물체 좌표계 K"]}),
    "homogeneous_transposed": ("homogeneous", (_R, np.array([0.1, -0.2, 0.3])), _D,
                               {"en": ["transpose", "bottom row"], "ko": ["전치", "마지막 행"]}),
    "invert_unrotated": ("invert_homogeneous", (_D,), homogeneous(_R.T, -_R.T @ _D[:3, 3]),
                         {"en": ["−Aᵀ r, not −r"], "ko": ["−r이 아니라 −Aᵀ r", "회전"]}),
    "standard_dh": ("dh_link_transform", (-0.9, 0.3, 0.2, 0.6),
                    modified_dh_transform(-0.9, 0.3, 0.2, 0.6),
                    {"en": ["standard DH", "Rot_x(α_{i-1})"],
                     "ko": ["표준 DH", "수정 DH", "Rot_x(α_{i-1})"]}),
    "swapped_a_d": ("dh_link_transform", (-0.9, 0.3, 0.2, 0.6),
                    modified_dh_transform(-0.9, 0.3, 0.2, 0.6),
                    {"en": ["swapped a and d"], "ko": ["a와 d를 바꿔"]}),
    "alpha_sign": ("dh_link_transform", (-0.9, 0.3, 0.2, 0.6),
                   modified_dh_transform(-0.9, 0.3, 0.2, 0.6),
                   {"en": ["sign of α"], "ko": ["α의 부호"]}),
    "table_alpha_sign": ("rrr_dh_table", (L,),
                         np.array([[0, 0, 0, 0], [-math.pi / 2, 0, 0, 0], [0, L, 0, 0]]),
                         {"en": ["sign of α_1"], "ko": ["α_1의 부호"]}),
    "links_not_chained": ("rrr_frames", (Q, L), rrr(l=L).frames(Q),
                          {"en": ["link transforms"], "ko": ["링크 변환"]}),
    "missing_tool": ("rrr_tool_point", (Q, L, L3), rrr(l=L, l3=L3).fk(Q)[:3, 3],
                     {"en": ["tool offset is missing", "errata.md#e9"],
                      "ko": ["공구 오프셋이 빠졌습니다", "errata.md#e9"]}),
    "cardan_from_matrix_degrees": ("cardan_xyz_from_matrix", (_R_CARDAN,), _R_CARDAN,
                                   {"en": ["degrees", "radians"], "ko": ["도(degree)", "라디안"]}),
    "cardan_from_matrix_zxz": ("cardan_xyz_from_matrix", (_R_CARDAN,), _R_CARDAN,
                               {"en": ["Z-X-Z", "Euler", "A_x(α) A_y(β) A_z(γ)"],
                                "ko": ["Z-X-Z", "오일러 각", "카르단 각"]}),
    "cardan_rates_world_omega": ("cardan_xyz_rates", (Q, OMEGA), cardan_xyz_rates(Q, OMEGA),
                                 {"en": ["inertial frame I", "body frame K"],
                                  "ko": ["관성 좌표계 I", "물체 좌표계 K"]}),
    "cardan_rates_reversed": ("cardan_xyz_rates", (Q, OMEGA), cardan_xyz_rates(Q, OMEGA),
                              {"en": ["reverse order", "(α̇, β̇, γ̇)"],
                               "ko": ["역순", "(α̇, β̇, γ̇)"]}),
}
#: wrong/ex6_<robot>_<mistake>.py -> (the function, the robot, lab.assignment's mistake name,
#: the first wrong frame, {language: words of the finding})
EX6 = {
    "ex6_scara_swapped_a_d": ("scara_dh_table", "scara", "swapped_a_d", 2,
                              {"en": ["a and d swapped in row 2"],
                               "ko": ["2행에서 a와 d가 바뀌었습니다"]}),
    "ex6_scara_theta_offset": ("scara_dh_table", "scara", "theta_offset", 3,
                               {"en": ["θ_2", "common normal"], "ko": ["θ_2에", "공통 수선"]}),
    "ex6_stanford_not_parallel": ("stanford_dh_table", "stanford", "not_parallel", 4,
                                  {"en": ["not parallel", "90°"], "ko": ["평행하지 않고", "90°"]}),
    "ex6_stanford_theta_offset": ("stanford_dh_table", "stanford", "theta_offset", 5,
                                  {"en": ["θ_4 needs +π/2"], "ko": ["θ_4에 +π/2만큼"]}),
    "ex6_puma_alpha_sign": ("puma560_dh_table", "puma560", "alpha_sign", 5,
                            {"en": ["α_3 has the wrong sign"], "ko": ["α_3의 부호가 틀렸습니다"]}),
    "ex6_puma_d_off": ("puma560_dh_table", "puma560", "d_off", 5,
                       {"en": ["d_4 is off by 0.03307 m"],
                        "ko": ["d_4의 값이 0.03307 m만큼 어긋났습니다"]}),
    "ex6_puma_standard_dh": ("puma560_dh_table", "puma560", "standard_dh", 2,
                             {"en": ["standard-DH row"], "ko": ["표준 DH의 행"]}),
}
#: Files whose mistake no value diagnosis can name, and why (their feedback is the check's note).
NOT_DIAGNOSED = {
    "rates_exact_zero": "raising (or not) at the singularity is a predicate case: its feedback "
                        "is the check's note, checks_ex2.euler_must_raise",
    "ex6_stanford_missing_row": "5 rows for 6 joints cannot be checked: the feedback is "
                                "lab.assignment's ValueError (test_a_table_that_cannot_be_"
                                "checked_says_so_in_both_languages)",
}


def test_every_wrong_file_is_covered():
    """Oracle: the files of wrong/: each has its diagnosis expectation here, or a reason why
    no diagnosis applies."""
    files = {p.stem for p in WRONG_DIR.glob("*.py") if not p.name.startswith(("ex7_", "ex8_"))}
    assert files == set(CORPUS) | set(EX6) | set(NOT_DIAGNOSED)
    assert not set(CORPUS) & set(EX6) and not (set(CORPUS) | set(EX6)) & set(NOT_DIAGNOSED)


def _says(lang, func, args, got, expected, words):
    with use(lang):
        message = diagnose(func, args, got, expected)
    assert message is not None, f"{lang}, {func}: no diagnosis"
    for word in words:
        assert word in message, f"{lang}: {word!r} not in {message!r}"
    if lang == "ko":
        assert not _ENGLISH.search(message), f"English in the Korean finding: {message!r}"
        assert re.search("[가-힣]", message), message
    return message


@pytest.mark.parametrize("lang", LANGS)
@pytest.mark.parametrize("name", sorted(CORPUS))
def test_the_wrong_corpus_is_diagnosed_in_both_languages(name, lang):
    """Oracle: wrong/<name>.py, run here: its function's result is diagnosed as that mistake,
    in Korean and in English (the words of each language), and the right result is not."""
    func, args, expected, words = CORPUS[name]
    got = _submission(name)[func](*args)
    _says(lang, func, args, got, expected, words[lang])
    right = _reference()[func](*args)
    with use(lang):
        assert diagnose(func, args, right, expected) is None


_REFERENCE: dict = {}


def _reference() -> dict:
    if not _REFERENCE:
        exec(compile(SOLUTION.read_text(encoding="utf-8"), "solution.py", "exec"),
             _REFERENCE)
    return _REFERENCE


@pytest.mark.parametrize("name", sorted(EX6))
def test_the_frame_assignment_corpus_is_named_alike_in_both_languages(name):
    """Oracle: lab.assignment's rule against MuJoCo's joint axes: the same verdict (mistake
    name, first wrong frame, corrected row) in Korean and in English; only the reason's language
    differs, and each reason and diagnose's finding name the mistake in its words."""
    func, robot, mistake, frame, words = EX6[name]
    table = _submission(name)[func]()
    verdicts = {}
    for lang in LANGS:
        with use(lang):
            verdicts[lang] = check_table(robot, table, tol=1e-6)
        message = _says(lang, func, (robot,), table, None, words[lang])
        assert message.startswith({"ko": f"좌표계 B_{frame}: ", "en": f"Frame B_{frame}: "}[lang])
    ko, en = verdicts["ko"], verdicts["en"]
    assert (ko.mistake, ko.frame, ko.expected_row) == (en.mistake, en.frame, en.expected_row)
    assert (en.mistake, en.frame) == (mistake, frame)
    assert ko.reason != en.reason
    # the corrected row is the file's one mistake undone: with it the table is right; a mistake
    # of the whole table (standard DH) or of no one row (not parallel) has none
    assert (en.expected_row is None) == (mistake in {"standard_dh", "not_parallel"})
    if en.expected_row is not None:
        r, row = en.expected_row
        fixed = [list(x) for x in table]
        assert not np.allclose(fixed[r - 1], row, atol=1e-6), (fixed[r - 1], row)
        fixed[r - 1] = list(row)
        assert check_table(robot, fixed, tol=1e-6).ok


def test_a_table_that_cannot_be_checked_says_so_in_both_languages():
    """Oracle: wrong/ex6_stanford_missing_row.py (5 rows for the Stanford arm's 6 joints):
    check_table raises ValueError naming the expected and the received count, in each
    language."""
    table = _submission("ex6_stanford_missing_row")["stanford_dh_table"]()
    texts = {}
    for lang in LANGS:
        with use(lang), pytest.raises(ValueError) as info:
            check_table("stanford", table)
        texts[lang] = str(info.value)
    assert "expected 6 rows" in texts["en"] and "got 5" in texts["en"]
    assert "행 6개" in texts["ko"] and "5개" in texts["ko"]
    assert not _ENGLISH.search(texts["ko"]), texts["ko"]


# ---------------------------------------------------------------------------------------------
# the Cardan handlers, on mistake models built here
# ---------------------------------------------------------------------------------------------

_CARDAN_WORDS = {
    "transposed": {"en": ["Rᵀ, not R", "errata.md#e5"], "ko": ["Rᵀ를 재현", "errata.md#e5"]},
    "reversed": {"en": ["reverse order (γ, β, α)"], "ko": ["(γ, β, α) 역순"]},
    "degrees": {"en": ["degrees"], "ko": ["도(degree)"]},
    "zxz": {"en": ["Z-X-Z (Euler) formulas"], "ko": ["Z-X-Z 오일러 각의 공식"]},
    "zyx": {"en": ["Z-Y-X sequence", "X-Y-Z"], "ko": ["Z-Y-X 순서", "X-Y-Z"]},
    "range": {"en": ["outside [−π/2, π/2]"], "ko": ["[−π/2, π/2] 밖"]},
    "singular": {"en": ["gimbal lock", "α + γ (β = π/2)", "γ = 0"],
                 "ko": ["짐벌 잠김", "α + γ (β = π/2)", "γ = 0"]},
}


def _zxz_angles(R):
    """The Z-X-Z angles of R (the lecture's Euler formulas), ϑ in (0, π)."""
    theta = math.atan2(math.hypot(R[0, 2], R[1, 2]), R[2, 2])
    return np.array([math.atan2(R[0, 2], -R[1, 2]), theta, math.atan2(R[2, 0], R[2, 1])])


@pytest.mark.parametrize("lang", LANGS)
def test_cardan_from_matrix_mistakes(lang):
    """Oracle: each mistake model, built here from its definition: the angles of Rᵀ, in the
    reverse order, in degrees, the Z-X-Z and Z-Y-X angles of R, the root with cos β < 0, and
    arbitrary angles at gimbal lock; the right angles are not diagnosed."""
    f = "cardan_xyz_from_matrix"
    R = _R_CARDAN
    angles = np.array([A, B, C])
    # Rᵀ = A_z(−γ) A_y(−β) A_x(−α): reading Rᵀ's X-Y-Z angles off (not the reversed ones)
    transposed = _cardan_angles(R.T)
    _says(lang, f, (R,), transposed, R, _CARDAN_WORDS["transposed"][lang])
    _says(lang, f, (R,), angles[::-1], R, _CARDAN_WORDS["reversed"][lang])
    _says(lang, f, (R,), np.degrees(angles), R, _CARDAN_WORDS["degrees"][lang])
    _says(lang, f, (R,), _zxz_angles(R), R, _CARDAN_WORDS["zxz"][lang])
    Rzyx = rot_z(A) @ rot_y(B) @ rot_x(C)
    _says(lang, f, (Rzyx,), angles, Rzyx, _CARDAN_WORDS["zyx"][lang])
    # the same matrix from the root with cos β < 0: (α + π, π − β, γ + π)
    other = np.array([A + math.pi, math.pi - B, C + math.pi])
    assert np.allclose(matrix_from_cardan_xyz(*other), R, atol=1e-12)
    _says(lang, f, (R,), other, R, _CARDAN_WORDS["range"][lang])
    # gimbal lock: arbitrary angles that do not reproduce R
    R0 = matrix_from_cardan_xyz(0.7, math.pi / 2, 0.4)
    _says(lang, f, (R0,), np.array([0.0, math.pi / 2, 0.3]), R0, _CARDAN_WORDS["singular"][lang])
    with use(lang):
        assert diagnose(f, (R,), angles, R) is None
        assert diagnose(f, (R0,), np.array([1.1, math.pi / 2, 0.0]), R0) is None  # α + γ = 1.1
        assert "(3,)" in diagnose(f, (R,), angles[:2], R)


def _cardan_angles(R):
    """The X-Y-Z angles of R (β in (−π/2, π/2), regular R)."""
    beta = math.atan2(R[0, 2], math.hypot(R[0, 0], R[0, 1]))
    return np.array([math.atan2(-R[1, 2], R[2, 2]), beta, math.atan2(-R[0, 1], R[0, 0])])


@pytest.mark.parametrize("lang", LANGS)
def test_cardan_rates_mistakes(lang):
    """Oracle: each mistake model, built here from its definition: the rates reversed, for ω
    taken as ω_I (ω_K = ᴵA_Kᵀ ω), by the Z-X-Z rate formulas (lab.rotations.euler_zxz_rates on
    the same numbers), for angles in degrees; the right rates are not diagnosed, and they map
    back to ω_K (lab.rotations' forward map)."""
    f = "cardan_xyz_rates"
    args = (Q, OMEGA)
    right = cardan_xyz_rates(Q, OMEGA)
    assert np.allclose(omega_from_cardan_xyz_rates(Q, right), OMEGA, atol=1e-12)
    words = {"reversed": {"en": ["reverse order (γ̇, β̇, α̇)"], "ko": ["(γ̇, β̇, α̇) 역순"]},
             "world": {"en": ["inertial frame I"], "ko": ["관성 좌표계 I"]},
             "zxz": {"en": ["Z-X-Z (Euler) rate formulas", "cos β = 0"],
                     "ko": ["Z-X-Z 오일러 각의 변화율 공식", "cos β = 0"]},
             "degrees": {"en": ["degrees"], "ko": ["np.radians"]}}
    _says(lang, f, args, right[::-1], right, words["reversed"][lang])
    A_IK = matrix_from_cardan_xyz(*Q)
    _says(lang, f, args, cardan_xyz_rates(Q, A_IK.T @ OMEGA), right, words["world"][lang])
    _says(lang, f, args, euler_zxz_rates(Q, OMEGA), right, words["zxz"][lang])
    _says(lang, f, args, cardan_xyz_rates(np.radians(Q), OMEGA), right, words["degrees"][lang])
    with use(lang):
        assert diagnose(f, args, right, right) is None
        assert diagnose(f, args, right + np.array([0.05, -0.3, 0.2]), right) is None


# ---------------------------------------------------------------------------------------------
# the language of the findings
# ---------------------------------------------------------------------------------------------


def test_two_mistakes_read_as_one_sentence_in_each_language():
    """Oracle: the mistake model (the reversed product of the Z-Y-Z sequence), built here: two
    findings in one sentence, in English as today ("Two mistakes: …; and ….") and in Korean
    as 첫째 … 둘째 …."""
    right = matrix_from_euler_zxz(A, B, C)
    got = rot_z(C) @ rot_y(B) @ rot_z(A)
    en = _says("en", "matrix_from_euler_zxz", (A, B, C), got, right, ["Z-Y-Z", "reverse order"])
    ko = _says("ko", "matrix_from_euler_zxz", (A, B, C), got, right, ["Z-Y-Z", "역순"])
    assert en.startswith("Two mistakes: ") and "; and " in en and en.endswith(".")
    assert ko.startswith("실수가 두 가지입니다. 첫째, ") and ". 둘째, " in ko and ko.endswith(".")


def test_the_language_follows_the_environment(monkeypatch):
    """Oracle: lab.locale's rule ($LAB_LANG, Korean when unset): the same finding, Korean by
    default and English with LAB_LANG=en; generic findings too."""
    R = rot_x(A)
    monkeypatch.delenv("LAB_LANG", raising=False)
    ko = diagnose("rot_x", (A,), R.T, R)
    monkeypatch.setenv("LAB_LANG", "en")
    en = diagnose("rot_x", (A,), R.T, R)
    assert "전치" in ko and "능동" in ko
    assert en == ("Your matrix is the transpose of the expected one: active vs passive — the "
                  "lecture's A_x(α) has −sin α in row 2, column 3.")
    assert diagnose("rot_x", (A,), np.eye(4), R) == \
        "Your result has shape (4, 4); expected shape (3, 3)."
    monkeypatch.delenv("LAB_LANG")
    assert diagnose("rot_x", (A,), np.eye(4), R) == \
        "결과의 shape가 (4, 4)입니다; 기대한 shape는 (3, 3)입니다."


@pytest.mark.parametrize("lang", LANGS)
def test_generic_findings_in_both_languages(lang):
    """Oracle: the defects built here (a wrong sign, a non-orthonormal block, a bottom row, NaN,
    not numbers): each is named in the language in use."""
    R = rot_x(A)
    wrong_entry = R.copy()
    wrong_entry[1, 2] *= -1
    words = {"en": ["not orthonormal", "row 2, column 3"], "ko": ["정규직교", "2행 3열"]}
    _says(lang, "rot_x", (A,), wrong_entry, R, words[lang])
    D = homogeneous(R, [0.1, 0.2, 0.3])
    frames = np.stack([np.eye(4), D])
    bad = frames.copy()
    bad[1, 3] = [0.0, 0.0, 1.0, 1.0]
    words = {"en": ["(frame 1)", "[0 0 0 1]"], "ko": ["(좌표계 1)", "[0 0 0 1]"]}
    _says(lang, "frames_of_no_handler", (), bad, frames, words[lang])
    _says(lang, "rot_x", (A,), np.full((3, 3), np.nan), R, ["NaN"])
    _says(lang, "rot_x", (A,), "text", R, {"en": ["not an array of numbers"],
                                            "ko": ["숫자 배열"]}[lang])
